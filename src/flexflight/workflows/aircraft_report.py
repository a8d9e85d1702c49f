"""The report of one aircraft at one flight condition: every table and plot of the
foundation and analysis steps, for the rigid, quasi-static and dynamic models.

:func:`aircraft_report` trims and linearizes each model, computes its modes, simulates a pitch
doublet, residualizes and truncates the elastic modes and sweeps the flutter speed over the
trimmable range; :mod:`flexflight.report.aircraft_report` renders each result.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable

import numpy as np

from flexflight.analysis.response.frequency import frequency_responses
from flexflight.analysis.response.reduction import (
    StepResponse,
    derivative_table,
    residualize,
    step_response,
    truncate,
)
from flexflight.analysis.stability.flutter import UntrimmedSpeedsWarning, flutter_sweep
from flexflight.analysis.stability.modes import ModalResult, modes
from flexflight.assembly.options import ModeSelection
from flexflight.assembly.system import System, build_system
from flexflight.linearize import LinearModel, linearize
from flexflight.model.aircraft import Aircraft
from flexflight.report import aircraft_report as render
from flexflight.report.html import Section
from flexflight.simulate import TimeHistory, simulate
from flexflight.simulate.inputs import doublet
from flexflight.trim import TrimCondition, TrimPoint, default_controls, trim

Progress = Callable[[str], None]
VARIANTS = {
    "rigid": ModeSelection.rigid(),
    "quasi-static": ModeSelection.quasi_static(),
    "dynamic": ModeSelection.dynamic(),
}
DOUBLET = (np.deg2rad(1.0), 1.0, 0.5)
"""Pitch doublet: amplitude [rad], start [s], half-width [s]."""
BODE_FREQUENCIES = np.logspace(-1, 2.5, 500)
"""Frequency grid of the report's Bode diagrams [rad/s]."""
FLUTTER_POINTS = 121
"""Speeds of the flutter sweep."""


def response_station(aircraft: Aircraft) -> str:
    """The station whose load factor the report shows: the pilot, else the first sensor."""
    for kind in ("pilot", "accelerometer", "iru"):
        for station in aircraft.stations:
            if station.kind == kind:
                return station.name
    return aircraft.stations[0].name if aircraft.stations else ""


def aircraft_report(
    aircraft: Aircraft,
    condition: TrimCondition,
    *,
    mass_case: str | None = None,
    speed_range: tuple[float, float] = (0.6, 1.8),
    progress: Progress | None = None,
) -> list[Section]:
    """Sections of the report of ``aircraft`` at ``condition`` (level flight).

    ``speed_range`` gives the flutter sweep as factors on the condition's speed; ``progress``
    receives a line before each step.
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
        name: simulate(system, trims[name], 6.0, {pitch: lambda t: doublet(t, *DOUBLET)})
        for name, system in systems.items()
    }
    where = f"{condition.speed:.4g} m/s, {condition.altitude:.4g} m"
    sections = [
        render.summary_section(aircraft, systems[full].mass_case),
        render.trim_section(trims),
        render.modes_section(results, models, where),
        render.frequency_section(
            frequency_responses(models, pitch, ["q", nz], BODE_FREQUENCIES), pitch, nz, where
        ),
        render.doublet_section(
            histories,
            pitch,
            nz,
            where,
            f"±1 deg doublet on {pitch}, 0.5 s each side from t = 1 s, nonlinear RK4 at 200 Hz.",
        ),
    ]
    if aircraft.elastic is not None:
        say("residualize and truncate the elastic modes")
        sections.append(_reduction(models, pitch, nz, where))
        say("flutter sweep")
        sections.append(_flutter(systems["dynamic"], condition, speed_range))
    return sections


def _reduction(models: dict[str, LinearModel], pitch: str, nz: str, where: str) -> Section:
    full = models["dynamic"]
    elastic = [n.removeprefix("eta_") for n in full.states.names if n.startswith("eta_")]
    elastic = [n for n in elastic if not n.startswith("dot_")]
    reduced = {
        "rigid": models["rigid"],
        "residualized": residualize(full, elastic),
        "truncated": truncate(full, elastic),
        "full order": full,
    }
    table = derivative_table(
        {k: reduced[k] for k in ("rigid", "residualized", "full order")}, [pitch]
    )
    times = np.linspace(0.0, 5.0, 501)
    steps: dict[str, StepResponse] = {
        label: step_response(model, pitch, ["q", nz], times=times, amplitude=-np.deg2rad(1.0))
        for label, model in reduced.items()
    }
    return render.reduction_section(table, steps, pitch, nz, where)


def _flutter(system: System, condition: TrimCondition, speed_range: tuple[float, float]) -> Section:
    speeds = np.linspace(
        speed_range[0] * condition.speed, speed_range[1] * condition.speed, FLUTTER_POINTS
    )
    with warnings.catch_warnings():  # the section's note says which speeds were left out
        warnings.simplefilter("ignore", UntrimmedSpeedsWarning)
        result = flutter_sweep(system, speeds, condition.altitude)
    untrimmed = result.diagnostics["untrimmed_speeds"]
    note = ""
    if untrimmed:
        note = (
            f" Level trim fails at {len(untrimmed)} of {speeds.size} speeds "
            f"({untrimmed[0]:.4g} to {untrimmed[-1]:.4g} m/s: control or throttle limits); "
            "they are left out of the sweep."
        )
    return render.flutter_section(result, list(result.speeds), condition.altitude, note)
