"""Figures and numbers of docs/flexible-identification.md (seed 000's mode build-up).

Run: ``OPENBLAS_NUM_THREADS=1 python docs/examples/mode_buildup_figures.py`` (about five
minutes on two cores). Writes into ``docs/figures/``: the parameter evolution over the build-up
(seed 000 Fig. 5 analogue) without and with turbulence (output error, and filter error), and
the residuals of the rigid and the final model; prints the tables of the page.

Truth: Waszak–Schmidt with all four modes dynamic, RK4 at 5 ms (the surface position
interpolated linearly between its samples), 150 m/s at 3000 m; two 6 s
records at 50 Hz (3-2-1-1 and doublet of 1.5° elevator) through a first-order actuator
(τ = 0.05 s, surface position measured), white noise on q, θ, n_z, α. Estimated: CZα, Cmα,
Cmq, Cmδe from 20 % off the truth. Build-up: rigid, the four modes quasi-static one by one,
then dynamic one by one. The same records with light Dryden turbulence (u and w gusts,
unmeasured) go through rigid and + quasi-static mode1 by output error, and through the whole
build-up by filter error (Dryden forming-filter states, one shared gust intensity), started
from the rigid output-error estimate.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
from numpy.typing import NDArray
from scipy.signal import lfilter

from flexflight import RK4, TrimCondition, build_system, catalog, simulate, trim
from flexflight.assembly.options import ModeSelection, ModeTreatment
from flexflight.assembly.system import System
from flexflight.identify.structures.aircraft_model import AircraftModel, read_derivatives
from flexflight.identify.structures.parameterized_model import ManeuverRecord
from flexflight.identify.time_domain.extended_filter import (
    GustShaping,
    estimate_filter_error_nonlinear,
)
from flexflight.identify.time_domain.filter_error import FilterErrorResult
from flexflight.identify.time_domain.output_error import OutputErrorResult, estimate_output_error
from flexflight.report.buildup_plots import parameter_evolution, residual_figure
from flexflight.report.plots import save_figure
from flexflight.simulate.disturbances import turbulence
from flexflight.simulate.inputs import doublet, three_two_one_one
from flexflight.studies.seed000.mode_buildup import BuildupResult, mode_buildup
from flexflight.trim import TrimPoint

FloatArray = NDArray[np.float64]

FIGURES = Path(__file__).resolve().parents[1] / "figures"
SPEED, ALTITUDE = 150.0, 3000.0
CONDITION = TrimCondition.level(speed=SPEED, altitude=ALTITUDE)
PARAMETERS = ("CZ:alpha", "Cm:alpha", "Cm:q", "Cm:control:elevator")
OUTPUTS = ("q", "theta", "nz", "alpha")
UNITS = {"q": "rad/s", "theta": "rad", "nz": "g", "alpha": "rad"}
NOISE = np.array([np.radians(0.1), np.radians(0.05), 0.005, np.radians(0.05)])
FINE, SAMPLE, DURATION, ACTUATOR_LAG = 0.005, 0.02, 6.0, 0.05
AMPLITUDE = np.radians(1.5)
MODES = ("mode1", "mode2", "mode3", "mode4")
TURBULENCE_SEED = 100
"""Offset of the turbulence seeds from the sensor-noise seeds (independent streams)."""


def record(
    truth: System,
    point: TrimPoint,
    name: str,
    command: FloatArray,
    seed: int,
    gusts: bool,
    turbulence_seed: int,
) -> ManeuverRecord:
    """Truth response to a command through the actuator, sampled with sensor noise (seed
    ``seed``); the turbulence draws from ``turbulence_seed``."""
    times = np.arange(0.0, DURATION + FINE / 2, FINE)
    decay = np.exp(-FINE / ACTUATOR_LAG)
    position = lfilter([1 - decay], [1, -decay], command)
    inputs = {"elevator": position}
    if gusts:
        # The atmosphere draws from a stream of its own: seeded with ``seed`` like the sensor
        # noise below, the u gust's driving noise was the sensor noise itself (the same normal
        # numbers), a process-measurement noise correlation no real flight has.
        gust = turbulence(times, SPEED, ALTITUDE, "light", seed=turbulence_seed)
        inputs |= {k: gust[k] for k in ("gust_u", "gust_w")}
    history = simulate(
        truth, point, DURATION, inputs, method=RK4(FINE, input_hold="linear"), limits=False
    )
    kept = np.arange(0, times.size, round(SAMPLE / FINE))
    outputs = np.column_stack([history.signal(o)[kept] for o in OUTPUTS])
    outputs += np.random.default_rng(seed).normal(0.0, 1.0, outputs.shape) * NOISE
    return ManeuverRecord(name, times[kept], position[kept, None], outputs, ("elevator",), OUTPUTS)


def campaign(
    truth: System,
    point: TrimPoint,
    gusts: bool,
    seeds: tuple[tuple[int, int], tuple[int, int]] = (
        (1, 1 + TURBULENCE_SEED),
        (2, 2 + TURBULENCE_SEED),
    ),
) -> list[ManeuverRecord]:
    """The 3-2-1-1 and the doublet; ``seeds`` are (sensor noise, turbulence) of each."""
    fine = np.arange(0.0, DURATION + FINE / 2, FINE)
    commands = {
        "3211": three_two_one_one(fine, AMPLITUDE, 1.0, 0.5),
        "doublet": doublet(fine, -AMPLITUDE, 1.0, 1.0),
    }
    return [
        record(truth, point, name, command, noise, gusts, stream)
        for (name, command), (noise, stream) in zip(commands.items(), seeds, strict=True)
    ]


def step_model(final: bool = False) -> AircraftModel:
    """The build-up's +qs mode1 model (``final``: its last step, all four modes dynamic, the
    truth's structure), compiled."""
    selection = (
        ModeSelection(ModeTreatment.DYNAMIC)
        if final
        else ModeSelection(ModeTreatment.OFF, {"mode1": ModeTreatment.QUASI_STATIC})
    )
    system = build_system(catalog.load("waszak-schmidt"), None, selection)
    return AircraftModel(
        system, trim(system, CONDITION).point, PARAMETERS, ("elevator",), OUTPUTS, compiled=True
    )


def turbulent_step(
    seeds: tuple[tuple[int, int], tuple[int, int]] | None = None,
    final: bool = False,
) -> tuple[AircraftModel, list[ManeuverRecord], NDArray[np.float64]]:
    """:func:`step_model`, the turbulent records flown by the truth (``seeds`` as
    :func:`campaign`; None: the docs records) and the true θ [file units]."""
    truth_system = build_system(catalog.load("waszak-schmidt"))
    truth = read_derivatives(truth_system, PARAMETERS)
    point = trim(truth_system, CONDITION)
    records = (
        campaign(truth_system, point, True)
        if seeds is None
        else campaign(truth_system, point, True, seeds)
    )
    return step_model(final), records, np.array([truth[n] for n in PARAMETERS])


def fit_turbulent_step(
    model: AircraftModel,
    records: list[ManeuverRecord],
    progress: Callable[[int, float], None] | None = None,
) -> tuple[OutputErrorResult, FilterErrorResult]:
    """Output error from ``model.start`` (20 iterations at most), then the Dryden filter
    error from its estimate (15 at most), one gust intensity for u and w estimated (the
    Dryden turbulence at 3000 m is isotropic): the fit of the docs, the validation test,
    the bench and the Monte Carlo."""
    oe = estimate_output_error(model, records, max_iterations=20)
    fe = estimate_filter_error_nonlinear(
        model,
        records,
        oe.estimate,
        process_noise_inputs=["gust_u", "gust_w"],
        gusts=GustShaping.dryden(SPEED, ALTITUDE),
        shared_intensity=True,
        max_iterations=15,
        progress=progress,
    )
    return oe, fe


def estimate_table(result: BuildupResult, truth: dict[str, float]) -> str:
    """Markdown: estimate ± CR per step and derivative, and the gap to the truth in bounds."""
    header = "| step | " + " | ".join(PARAMETERS) + " |"
    lines = [header, "|---|" + "---:|" * len(PARAMETERS)]
    lines.append("| truth | " + " | ".join(f"{truth[n]:.4f}" for n in PARAMETERS) + " |")
    for step in result.steps:
        cells = []
        for name in PARAMETERS:
            value, bound = step.estimate[name], step.cramer_rao[name]
            cells.append(f"{value:.4f} ± {bound:.4f} ({(value - truth[name]) / bound:+.1f} σ)")
        lines.append(f"| {step.label} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def main() -> None:
    """Run both build-ups, write the figures and print the tables."""
    begin = time.perf_counter()
    aircraft = catalog.load("waszak-schmidt")
    truth_system = build_system(aircraft)
    point = trim(truth_system, CONDITION)
    truth = read_derivatives(truth_system, PARAMETERS)
    start = {name: 1.2 * value for name, value in truth.items()}
    clock = time.perf_counter()

    def progress(message: str) -> None:
        print(f"{time.perf_counter() - clock:7.1f} s  {message}", flush=True)

    runs = {
        "calm": (campaign(truth_system, point, gusts=False), MODES, MODES),
        "light turbulence": (campaign(truth_system, point, gusts=True), ("mode1",), ()),
    }
    print(f"truth simulation {time.perf_counter() - begin:.1f} s")
    results = {}
    for label, (records, modes, dynamic) in runs.items():
        results[label] = mode_buildup(
            aircraft,
            None,
            CONDITION,
            records,
            PARAMETERS,
            modes,
            inputs=("elevator",),
            outputs=OUTPUTS,
            dynamic=dynamic,
            start=start,
            max_iterations=15,
            compiled=True,
            progress=progress,
        )
        print(f"\n## {label}\n\n{estimate_table(results[label], truth)}\n")
        print(results[label].table() + "\n")
    # the turbulent records through the whole build-up by filter error, started from the
    # rigid output-error estimate (output error first, then filter error)
    gusty_records = runs["light turbulence"][0]
    filtered = mode_buildup(
        aircraft,
        None,
        CONDITION,
        gusty_records,
        PARAMETERS,
        MODES,
        inputs=("elevator",),
        outputs=OUTPUTS,
        dynamic=MODES,
        start=results["light turbulence"].steps[0].estimate,
        max_iterations=15,
        compiled=True,
        process_noise_inputs=("gust_u", "gust_w"),
        shared_intensity=True,
        progress=progress,
    )
    print(f"\n## light turbulence, filter error\n\n{estimate_table(filtered, truth)}\n")
    print(filtered.table() + "\n")
    title = "Waszak–Schmidt, 150 m/s at 3000 m, 3-2-1-1 + doublet"
    calm, gusty = results["calm"], results["light turbulence"]
    save_figure(parameter_evolution(calm, truth, title=title), FIGURES / "buildup_evolution")
    save_figure(
        parameter_evolution(gusty, truth, title=f"{title}, light turbulence (unmeasured)"),
        FIGURES / "buildup_turbulence_evolution",
    )
    save_figure(
        parameter_evolution(
            filtered,
            truth,
            title="Waszak–Schmidt, 150 m/s at 3000 m, light turbulence: filter error",
        ),
        FIGURES / "buildup_turbulence_filter_evolution",
    )
    save_figure(
        residual_figure(calm, title=f"{title}: residuals", units=UNITS),
        FIGURES / "buildup_residuals",
    )
    print(f"total {time.perf_counter() - begin:.1f} s")


if __name__ == "__main__":
    main()
