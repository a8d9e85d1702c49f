"""Sections of the aircraft report: tables and figures of computed results.

:func:`flexflight.workflows.aircraft_report.aircraft_report` computes the results (trims,
linear models, modes, responses, reduced models, the flutter sweep) and renders them here.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from flexflight.analysis.response.frequency import FrequencyResponse
from flexflight.analysis.response.reduction import DerivativeTable, StepResponse
from flexflight.analysis.stability.flutter import FlutterResult
from flexflight.analysis.stability.modes import ModalResult
from flexflight.linearize import LinearModel
from flexflight.model.aircraft import Aircraft
from flexflight.report.figures import mode_shapes
from flexflight.report.flutter_plots import root_locus_figure, vf_figure, vg_figure
from flexflight.report.frequency_plots import step_comparison
from flexflight.report.html import Section, Table
from flexflight.report.plots import bode, eigenvalue_map, time_histories
from flexflight.simulate import TimeHistory
from flexflight.trim import TrimPoint


def summary_section(aircraft: Aircraft, mass_case: str) -> Section:
    """Reference geometry, mass, controls, stations and provenance notes."""
    rows = [
        ("reference area [m^2]", aircraft.reference.area),
        ("span [m]", aircraft.reference.span),
        ("mean chord [m]", aircraft.reference.chord),
        ("mass case", mass_case),
        ("mass [kg]", aircraft.mass_case(mass_case).mass),
        ("controls", ", ".join(c.name for c in aircraft.controls)),
        ("stations", ", ".join(s.name for s in aircraft.stations)),
    ]
    notes = tuple(f"Note: {n}" for n in aircraft.provenance.notes)
    return Section(
        "Aircraft",
        (aircraft.description, f"Source: {aircraft.provenance.source}", *notes),
        (Table(("quantity", "value"), rows),),
    )


def trim_section(trims: Mapping[str, TrimPoint]) -> Section:
    """The solved unknowns, residuals and evaluations of each model's trim."""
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


def modes_section(
    results: Mapping[str, ModalResult], models: Mapping[str, LinearModel], where: str
) -> Section:
    """Labelled eigenvalues of each model, the eigenvalue map and the main eigenvectors."""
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


def frequency_section(
    responses: Mapping[str, FrequencyResponse], pitch: str, nz: str, where: str
) -> Section:
    """Bode diagrams of q and the load factor ``nz`` for the pitch control ``pitch``."""
    return Section(
        f"Frequency response {pitch} to q and {nz}",
        (f"Bode diagrams of the linear models at {where}.",),
        figures=(
            bode(responses, "q", title=f"q / {pitch}, {where}"),
            bode(responses, nz, title=f"{nz} / {pitch}"),
        ),
    )


def doublet_section(
    histories: Mapping[str, TimeHistory], pitch: str, nz: str, where: str, description: str
) -> Section:
    """Time histories of q, ``nz`` and α after the pitch doublet ``description``."""
    return Section(
        f"{pitch} doublet",
        (description,),
        figures=(time_histories(dict(histories), ["q", nz, "alpha"], title=where),),
    )


def reduction_section(
    table: DerivativeTable,
    steps: Mapping[str, StepResponse],
    pitch: str,
    nz: str,
    where: str,
) -> Section:
    """The derivative table and the step responses of the reduced-order models."""
    rows = [
        (name, unit, *(float(v) for v in values))
        for name, unit, values in zip(table.names, table.units, table.values, strict=True)
    ]
    return Section(
        "Reduced-order models",
        (
            "Every elastic mode residualized (static condensation, seed 003 eqs 11-13) or "
            "truncated; derivatives are entries of A and B (seed 003 Table 7 analogue).",
        ),
        (Table(("derivative", "unit", *table.models), rows),),
        (step_comparison(dict(steps), ["q", nz], title=f"-1 deg {pitch} step, {where}"),),
    )


def flutter_section(
    result: FlutterResult, speeds: Sequence[float], altitude: float, note: str
) -> Section:
    """Onsets of a re-trimmed flutter sweep over ``speeds`` [m/s] at ``altitude`` [m], with
    the V-g, V-f and root-locus figures; ``note`` says where level trim failed."""
    rows = [
        (o.type, o.mode, o.speed, o.frequency, "rigid-body" if o.rigid_body else "elastic")
        for o in result.onsets
    ]
    return Section(
        "Flutter and divergence sweep",
        (
            f"Re-trimmed level flight from {speeds[0]:.4g} to {speeds[-1]:.4g} m/s at "
            f"{altitude:.4g} m; eigenvalues tracked by eigenvector correlation and "
            "continuity, onsets refined by Brent's method."
            + note
            + ("" if rows else " No onset in this range."),
        ),
        (Table(("type", "mode", "speed [m/s]", "frequency [rad/s]", "kind"), rows),),
        (vg_figure(result), vf_figure(result), root_locus_figure(result)),
    )
