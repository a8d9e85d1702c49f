"""Filter error of the nonlinear aircraft: compiled against numpy predictor (issue 16 item 5).

Case: seed 000's turbulent build-up step (+qs mode1, ``docs/examples/mode_buildup_figures.py``
``campaign(gusts=True)``: two 6 s maneuvers at 50 Hz), Dryden forming-filter states
(``estimate_filter_error_nonlinear(gusts=GustShaping.dryden(V, h), shared_intensity=True)``,
the fit of the docs). The same
:class:`~flexflight.identify.time_domain.extended_filter.AircraftDynamics` with the model's
``compiled`` flag on (per sample, one ``rk4_outputs_compiled`` call of one block of up to 16
SIMD lanes per distinct θ row) and off (the numpy RK4 batched over the rows), in one process:

* **one innovations pass**: the 33-row sensitivity batch of one maneuver (nominal, ± each of
  4 θ, 1 σ, 7 initial states and 4 biases; 9 distinct θ), its linearization and the
  filter over 301 samples, with a fixed gain;
* **a fit**: output error from the model's values, then the filter error from that
  estimate, run to convergence with the compiled predictor (at most 15 iterations), and
  for both predictors the same fit capped at ``--iterations`` (the two take the same steps:
  their innovations agree to round-off), so the ratio compares equal work.

Numba's first call (disk cache or compilation) is timed apart. Usage::

    OPENBLAS_NUM_THREADS=1 .venv/bin/python bench/filter_error_nonlinear.py \
        [--write docs/performance.md]
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
from report_sections import machine_lines, publish

from flexflight.identify.structures.aircraft_model import AircraftModel
from flexflight.identify.structures.parameterized_model import ManeuverRecord
from flexflight.identify.time_domain.extended_filter import (
    AircraftDynamics,
    GustShaping,
    GustStartModel,
    estimate_filter_error_nonlinear,
)
from flexflight.identify.time_domain.filter_error import FilterErrorResult
from flexflight.identify.time_domain.output_error import MeasurementProblem, estimate_output_error

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "docs" / "examples"))
from mode_buildup_figures import (
    ALTITUDE,
    OUTPUTS,
    PARAMETERS,
    SPEED,
    turbulent_step,
)

NOISE = ("gust_u", "gust_w")
GUSTS = GustShaping.dryden(SPEED, ALTITUDE)


def dynamics(model: AircraftModel, records: list[ManeuverRecord]) -> AircraftDynamics:
    """The predictor of the fit, with the Dryden gust states."""
    problem = MeasurementProblem(
        GustStartModel(model, NOISE, GUSTS), records, None, (), None, True, "central", "bench"
    )
    return AircraftDynamics(model, problem, NOISE, GUSTS)


LOCAL = len(PARAMETERS) + 1 + 7 + len(OUTPUTS)
"""Unknowns of one maneuver: θ, the shared σ, the free initial (4 rigid, 3 gust) states, biases."""
ROWS = 1 + 2 * LOCAL


def one_pass(predictor: AircraftDynamics, model: AircraftModel) -> tuple[float, np.ndarray]:
    """Wall time [s] and innovations of one sensitivity pass (ROWS rows) of the first
    maneuver."""
    theta = np.tile(model.start, (ROWS, 1))
    for j in range(len(PARAMETERS)):  # the ± rows of θ; the others share the nominal θ
        theta[1 + j, j] *= 1 + 1e-5
        theta[1 + LOCAL + j, j] *= 1 - 1e-5
    initial = np.zeros((ROWS, 7))
    bias = np.zeros((ROWS, len(OUTPUTS)))
    gain = np.random.default_rng(1).normal(0.0, 0.01, (ROWS, 7, len(OUTPUTS)))
    begin = time.perf_counter()
    nu = predictor.innovations(0, theta, initial, bias, lambda lin: gain)
    return time.perf_counter() - begin, nu


def fit(
    model: AircraftModel, records: list[ManeuverRecord], start: np.ndarray, iterations: int
) -> tuple[float, FilterErrorResult]:
    """Wall time [s] and result of the filter error from ``start``."""
    begin = time.perf_counter()
    result = estimate_filter_error_nonlinear(
        model, records, start, process_noise_inputs=NOISE, gusts=GUSTS,
        shared_intensity=True, max_iterations=iterations,
    )  # fmt: skip
    return time.perf_counter() - begin, result


def main(argv: list[str] | None = None) -> int:
    """Time both predictors, print the table and write the report section when asked."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--write", type=Path, help="write the section to this markdown file")
    parser.add_argument("--iterations", type=int, default=2, help="iterations of the capped fit")
    args = parser.parse_args(argv)
    load_begin = os.getloadavg()[0]
    fast, records, _ = turbulent_step()
    plain = replace(fast, compiled=False)
    first_call, _ = one_pass(dynamics(fast, records[:1]), fast)
    t_fast, nu_fast = one_pass(dynamics(fast, records), fast)
    t_plain, nu_plain = one_pass(dynamics(plain, records), plain)
    agreement = float(np.max(np.abs(nu_fast - nu_plain)) / np.max(np.abs(nu_plain)))
    oe = estimate_output_error(fast, records, max_iterations=20)
    t_full, full = fit(fast, records, oe.estimate, 15)
    t_cap_fast, capped_fast = fit(fast, records, oe.estimate, args.iterations)
    t_cap_plain, capped_plain = fit(plain, records, oe.estimate, args.iterations)
    difference = float(
        np.max(np.abs(capped_fast.estimate - capped_plain.estimate) / capped_plain.cramer_rao)
    )
    lines = [
        "## Filter error of the nonlinear aircraft: compiled predictor "
        "(`bench/filter_error_nonlinear.py`)",
        "",
        *machine_lines(),
        "",
        "Seed 000's turbulent +qs mode1 step, Dryden gust states, one shared gust intensity, "
        "2 × 301 samples; "
        "`AircraftDynamics` with `AircraftModel(compiled=True)` (per sample, one "
        "`rk4_outputs_compiled` call of one SIMD block per distinct θ row) against "
        "`compiled=False` (numpy RK4 batched over the rows), same process, one run each. "
        "Before each call was made one block, the compiled pass took 2.2–2.5 s here "
        "(numba's thread pool started for every multi-block call on the loaded cores).",
        "",
        "| what | numpy [s] | compiled [s] | ratio |",
        "|---|---:|---:|---:|",
        f"| one innovations pass: {ROWS} rows (9 distinct θ), linearization + 301 samples | "
        f"{t_plain:.2f} | {t_fast:.3f} | {t_plain / t_fast:.1f} |",
        f"| filter-error fit capped at {args.iterations} iterations (same steps) | "
        f"{t_cap_plain:.1f} | {t_cap_fast:.1f} | {t_cap_plain / t_cap_fast:.1f} |",
        f"| filter-error fit to convergence ({full.iterations} iterations, converged "
        f"{full.converged}) | – | {t_full:.1f} | – |",
        "",
        f"Numba's first call (disk cache or compilation) before the table: {first_call:.2f} s. "
        f"Innovations of the two predictors agree to {agreement:.1e} of the largest; the "
        f"capped fits' estimates to {difference:.1e} Cramér–Rao bounds.",
        f"One-minute load average at the start and the end: {load_begin:.2f}, "
        f"{os.getloadavg()[0]:.2f} (other work on the 2 cores when above about 1).",
    ]
    report = "\n".join(lines)
    publish(report, args.write, "filter-error-nonlinear")
    return 0 if difference < 1e-3 and agreement < 1e-9 else 1


if __name__ == "__main__":
    sys.exit(main())
