"""The report of one aircraft at one flight condition: every table and plot of the
foundation and analysis steps, for the rigid, quasi-static and dynamic models."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from flexflight.analysis.response.reduction import (
    derivative_table,
    residualize,
    step_response,
    truncate,
)
from flexflight.analysis.stability.flutter import flutter_sweep
from flexflight.analysis.stability.modes import ModalResult, modes
from flexflight.assembly.options import ModeSelection
from flexflight.assembly.system import System, build_system
from flexflight.linearize import LinearModel, linearize
from flexflight.model.aircraft import Aircraft
from flexflight.report.figures import mode_shapes
from flexflight.report.flutter_plots import root_locus_figure, vf_figure, vg_figure
from flexflight.report.frequency_plots import step_comparison
from flexflight.report.html import Section, Table
from flexflight.report.plots import bode, eigenvalue_map, time_histories
from flexflight.simulate import TimeHistory, simulate
from flexflight.simulate.inputs import doublet
from flexflight.trim import TrimCondition, TrimPoint, default_controls, trim, trim_many

Progress = Callable[[str], None]
VARIANTS = {
    "rigid": ModeSelection.rigid(),
    "quasi-static": ModeSelection.quasi_static(),
    "dynamic": ModeSelection.dynamic(),
}


def response_station(aircraft: Aircraft) -> str:
    """The station whose load factor the report shows: the pilot, else the first sensor."""
    for kind in ("pilot", "accelerometer", "iru"):
        for station in aircraft.stations:
            if station.kind == kind:
                return station.name
    return aircraft.stations[0].name if aircraft.stations else ""


def aircraft_sections(
    aircraft: Aircraft,
    condition: TrimCondition,
    *,
    mass_case: str | None = None,
    speed_range: tuple[float, float] = (0.6, 1.8),
    progress: Progress | None = None,
) -> list[Section]:
    """Sections of the report of ``aircraft`` at ``condition`` (level flight).

    ``speed_range`` gives the flutter sweep as factors on the condition's speed.
    """
    say = progress or (lambda _: None)
    systems: dict[str, System] = {}
    trims: dict[str, TrimPoint] = {}
    models: dict[str, LinearModel] = {}
    results: dict[str, ModalResult] = {}
    variants = VARIANTS if aircraft.elastic is not None else {"rigid": ModeSelection.rigid()}
    for name, selection in variants.items():
        say(f"trim and linearize the {name} model")
        systems[name] = build_system(aircraft, mass_case, selection)
        trims[name] = trim(systems[name], condition)
        models[name] = linearize(systems[name], trims[name])
        results[name] = modes(models[name])
    full = list(variants)[-1]
    pitch = default_controls(systems[full])[0]
    station = response_station(aircraft)
    nz = f"nz_{station}" if station else "nz"
    say("simulate the doublet responses")
    histories: dict[str, TimeHistory] = {
        name: simulate(
            system, trims[name], 6.0, {pitch: lambda t: doublet(t, np.deg2rad(1.0), 1.0, 0.5)}
        )
        for name, system in systems.items()
    }
    where = f"{condition.speed:.4g} m/s, {condition.altitude:.4g} m"
    extra = []
    if aircraft.elastic is not None:
        say("residualize and truncate the elastic modes")
        extra.append(_reduction_section(models, pitch, nz, where))
        say("flutter sweep")
        extra.append(_flutter_section(systems["dynamic"], condition, speed_range))
    return [
        _summary(aircraft, systems[full]),
        _trim_section(trims),
        _modes_section(results, models, where),
        Section(
            f"Frequency response {pitch} to q and {nz}",
            (f"Bode diagrams of the linear models at {where}.",),
            figures=(
                bode(models, pitch, "q", np.logspace(-1, 2.5, 500), title=f"q / {pitch}, {where}"),
                bode(models, pitch, nz, np.logspace(-1, 2.5, 500), title=f"{nz} / {pitch}"),
            ),
        ),
        Section(
            f"{pitch} doublet",
            (f"±1 deg doublet on {pitch}, 0.5 s each side from t = 1 s, nonlinear RK4 at 200 Hz.",),
            figures=(time_histories(histories, ["q", nz, "alpha"], title=where),),
        ),
        *extra,
    ]


def _summary(aircraft: Aircraft, system: System) -> Section:
    rows = [
        ("reference area [m^2]", aircraft.reference.area),
        ("span [m]", aircraft.reference.span),
        ("mean chord [m]", aircraft.reference.chord),
        ("mass case", system.mass_case),
        ("mass [kg]", aircraft.mass_case(system.mass_case).mass),
        ("controls", ", ".join(c.name for c in aircraft.controls)),
        ("stations", ", ".join(s.name for s in aircraft.stations)),
    ]
    notes = tuple(f"Note: {n}" for n in aircraft.provenance.notes)
    return Section(
        "Aircraft",
        (aircraft.description, f"Source: {aircraft.provenance.source}", *notes),
        (Table(("quantity", "value"), rows),),
    )


def _trim_section(trims: dict[str, TrimPoint]) -> Section:
    names = sorted({n for tp in trims.values() for n in tp.variables}, key=_trim_order)
    rows = [(name, *(tp.variables.get(name, "") for tp in trims.values())) for name in names]
    rows.append(("max residual [SI]", *(tp.max_residual for tp in trims.values())))
    rows.append(("evaluations", *(tp.iterations for tp in trims.values())))
    return Section(
        "Trim",
        ("Unknowns in SI (rad, throttle 0-1, η dimensionless).",),
        (Table(("unknown", *trims), rows),),
    )


def _trim_order(name: str) -> tuple[int, str]:
    return (2 if name.startswith("eta_") else 0 if name in ("alpha", "beta", "phi") else 1, name)


def _modes_section(
    results: dict[str, ModalResult], models: dict[str, LinearModel], where: str
) -> Section:
    tables = []
    for name, result in results.items():
        rows = [
            (
                m.label,
                f"{m.eigenvalue.real:.5g} {m.eigenvalue.imag:+.5g}j",
                m.frequency,
                m.damping,
                m.time_constant,
            )
            for m in result.modes
            if m.frequency > 1e-9
        ]
        tables.append(Table((f"{name} mode", "eigenvalue [1/s]", "ω [rad/s]", "ζ", "τ [s]"), rows))
    full = list(results.values())[-1]
    labels = [m.label for m in full.modes if m.frequency > 1e-9]
    elastic = [label for label in labels if "elastic" in label][:2]
    rigid = [label for label in ("short period", "dutch roll") if label in labels]
    shown = (rigid + elastic) or labels[-3:]
    return Section(
        "Modes",
        ("Labels from participation factors; τ = −1/Re λ.",),
        tables,
        (
            eigenvalue_map(models, title=f"eigenvalues, {where}"),
            mode_shapes(full, shown, title="normalized eigenvectors"),
        ),
    )


def _reduction_section(models: dict[str, LinearModel], pitch: str, nz: str, where: str) -> Section:
    full = models["dynamic"]
    modes_all = [n.removeprefix("eta_") for n in full.states.names if n.startswith("eta_")]
    modes_all = [n for n in modes_all if not n.startswith("dot_")]
    reduced = {
        "rigid": models["rigid"],
        "residualized": residualize(full, modes_all),
        "truncated": truncate(full, modes_all),
        "full order": full,
    }
    table = derivative_table(
        {k: reduced[k] for k in ("rigid", "residualized", "full order")}, [pitch]
    )
    rows = [
        (name, unit, *(float(v) for v in values))
        for name, unit, values in zip(table.names, table.units, table.values, strict=True)
    ]
    times = np.linspace(0.0, 5.0, 501)
    steps = {
        label: step_response(model, pitch, ["q", nz], times=times, amplitude=-np.deg2rad(1.0))
        for label, model in reduced.items()
    }
    return Section(
        "Reduced-order models",
        (
            "Every elastic mode residualized (static condensation, seed 003 eqs 11-13) or "
            "truncated; derivatives are entries of A and B (seed 003 Table 7 analogue).",
        ),
        (Table(("derivative", "unit", *table.models), rows),),
        (step_comparison(steps, ["q", nz], title=f"-1 deg {pitch} step, {where}"),),
    )


def _flutter_section(
    system: System, condition: TrimCondition, speed_range: tuple[float, float]
) -> Section:
    speeds = np.linspace(speed_range[0] * condition.speed, speed_range[1] * condition.speed, 121)
    trims = trim_many(
        system, [TrimCondition.level(v, condition.altitude) for v in speeds], raise_on_failure=False
    )
    ok = np.array([tp.converged for tp in trims])
    # the contiguous trimmable block around the report's own speed
    centre = int(np.argmin(np.abs(speeds - condition.speed)))
    low, high = centre, centre
    while low > 0 and ok[low - 1]:
        low -= 1
    while high < speeds.size - 1 and ok[high + 1]:
        high += 1
    limit_note = ""
    if not ok.all():
        limit_note = (
            f" Level trim fails outside {speeds[low]:.4g}-{speeds[high]:.4g} m/s "
            "(control or throttle limits), so the sweep covers that range."
        )
    speeds = speeds[low : high + 1]
    result = flutter_sweep(system, speeds, condition.altitude)
    rows = [
        (o.type, o.mode, o.speed, o.frequency, "rigid-body" if o.rigid_body else "elastic")
        for o in result.onsets
    ]
    return Section(
        "Flutter and divergence sweep",
        (
            f"Re-trimmed level flight from {speeds[0]:.4g} to {speeds[-1]:.4g} m/s at "
            f"{condition.altitude:.4g} m; eigenvalues tracked by eigenvector correlation and "
            "continuity, onsets refined by Brent's method."
            + limit_note
            + ("" if rows else " No onset in this range."),
        ),
        (Table(("type", "mode", "speed [m/s]", "frequency [rad/s]", "kind"), rows),),
        (vg_figure(result), vf_figure(result), root_locus_figure(result)),
    )
