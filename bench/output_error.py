"""Output error with 20 parameters on three 60 s maneuvers at 50 Hz: batched against naive.

The model is a rigid short period (α, q) with two structural modes (η1, η2) coupled both
ways, two inputs (elevator, flap) and outputs α, q, η1, η2 (modal strain measurements);
20 free parameters, simulated data with 5 % white noise, start at ±20 % of the truth.

* **batched**: :func:`flexflight.identify.time_domain.output_error.estimate_output_error` on a
  :class:`~flexflight.identify.structures.parameterized_model.LinearStructureModel` — one
  ``LinearStructure.simulate`` per maneuver and iteration for the nominal and all 40
  perturbed parameter vectors;
* **naive**: the same estimator (same algorithm, same steps) on a model that simulates every
  row on its own with ``scipy.signal.lsim`` (linear input interpolation, i.e. the same exact
  first-order-hold discretization), one simulation per parameter per iteration.

The script checks that both give the same estimate. Usage::

    .venv/bin/python bench/output_error.py [--write docs/performance.md]
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from report_sections import machine_lines, publish
from scipy import signal

from flexflight.identify.structures.linear_structure import LinearStructure, Parameter
from flexflight.identify.structures.parameterized_model import LinearStructureModel, ManeuverRecord
from flexflight.identify.time_domain.output_error import OutputErrorResult, estimate_output_error

AIM = 10.0  # [s] batched estimate
RATE = 50.0  # [Hz]
DURATION = 60.0  # [s]
TRUTH = {
    "Z_a": -1.0, "Z_de": -0.1, "Z_df": -0.3, "Z_e1": -0.05,
    "M_a": -3.0, "M_q": -1.2, "M_de": -5.0, "M_df": 1.0, "M_e1": -0.3, "M_e2": 0.2,
    "w1": 8.0, "z1": 0.05, "X1_a": 20.0, "X1_q": 5.0, "X1_de": 30.0,
    "w2": 15.0, "z2": 0.04, "X2_a": -10.0, "X2_q": 8.0, "X2_df": 40.0,
}  # fmt: skip


def structure() -> LinearStructure:
    """Short period + two modes, 20 free parameters."""
    return LinearStructure(
        states=("alpha", "q", "eta1", "eta1_dot", "eta2", "eta2_dot"),
        inputs=("de", "df"),
        outputs=("alpha", "q", "eta1", "eta2"),
        parameters=tuple(Parameter(k, v) for k, v in TRUTH.items()),
        F={
            ("alpha", "alpha"): "Z_a",
            ("alpha", "q"): 1.0,
            ("alpha", "eta1"): "Z_e1",
            ("q", "alpha"): "M_a",
            ("q", "q"): "M_q",
            ("q", "eta1"): "M_e1",
            ("q", "eta2"): "M_e2",
            ("eta1", "eta1_dot"): 1.0,
            ("eta1_dot", "eta1"): lambda p: -(p["w1"] ** 2),
            ("eta1_dot", "eta1_dot"): lambda p: -2 * p["z1"] * p["w1"],
            ("eta1_dot", "alpha"): "X1_a",
            ("eta1_dot", "q"): "X1_q",
            ("eta2", "eta2_dot"): 1.0,
            ("eta2_dot", "eta2"): lambda p: -(p["w2"] ** 2),
            ("eta2_dot", "eta2_dot"): lambda p: -2 * p["z2"] * p["w2"],
            ("eta2_dot", "alpha"): "X2_a",
            ("eta2_dot", "q"): "X2_q",
        },
        G={
            ("alpha", "de"): "Z_de",
            ("alpha", "df"): "Z_df",
            ("q", "de"): "M_de",
            ("q", "df"): "M_df",
            ("eta1_dot", "de"): "X1_de",
            ("eta2_dot", "df"): "X2_df",
        },
        H0={("alpha", "alpha"): 1.0, ("q", "q"): 1.0, ("eta1", "eta1"): 1.0, ("eta2", "eta2"): 1.0},
    )


@dataclass(frozen=True)
class NaiveModel:
    """The same model, every parameter vector simulated on its own with ``lsim``."""

    batched: LinearStructureModel

    @property
    def parameter_names(self) -> tuple[str, ...]:
        return self.batched.parameter_names

    @property
    def initial_names(self) -> tuple[str, ...]:
        return self.batched.initial_names

    @property
    def input_names(self) -> tuple[str, ...]:
        return self.batched.input_names

    @property
    def output_names(self) -> tuple[str, ...]:
        return self.batched.output_names

    @property
    def start(self) -> np.ndarray:
        return self.batched.start

    def simulate(
        self, theta: np.ndarray, initial: np.ndarray, record: ManeuverRecord
    ) -> np.ndarray:
        out = []
        for row, x0 in zip(theta, initial, strict=True):
            model = self.batched.structure.linear_model(row)
            system = signal.StateSpace(model.A, model.B, model.C, model.D)
            _, y, _ = signal.lsim(system, record.inputs, record.times, X0=x0, interp=True)
            out.append(np.asarray(y).reshape(record.times.size, -1))
        return np.array(out)


def maneuvers(seed: int = 0) -> list[ManeuverRecord]:
    """Three 60 s multisine maneuvers (0.05–4 Hz) with 5 % white noise on every output."""
    rng = np.random.default_rng(seed)
    t = np.arange(0.0, DURATION, 1.0 / RATE)
    model = LinearStructureModel(structure())
    records = []
    for k in range(3):
        frequencies = 2 * np.pi * np.geomspace(0.05, 4.0, 24)
        phases = rng.uniform(0, 2 * np.pi, (2, frequencies.size))
        u = np.stack(
            [0.02 * np.sin(np.outer(t, frequencies) + phases[j]).sum(axis=1) / 5 for j in range(2)],
            axis=1,
        )
        y = model.structure.simulate(model.start, t, u)[0]
        z = y + 0.05 * y.std(axis=0) * rng.normal(size=y.shape)
        records.append(
            ManeuverRecord(f"multisine_{k + 1}", t, u, z, model.input_names, model.output_names)
        )
    return records


def timed(
    model: object, records: list[ManeuverRecord], start: np.ndarray
) -> tuple[float, OutputErrorResult]:
    begin = time.perf_counter()
    result = estimate_output_error(model, records, start)  # type: ignore[arg-type]
    return time.perf_counter() - begin, result


def main(argv: list[str] | None = None) -> int:
    """Run both paths, print the table and write the report section when asked."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--write", type=Path, help="write the section to this markdown file")
    args = parser.parse_args(argv)

    records = maneuvers()
    batched = LinearStructureModel(structure())
    signs = np.where(np.arange(len(TRUTH)) % 2 == 0, 1.2, 0.8)
    start = batched.start * signs
    t_batched, fast = timed(batched, records, start)
    t_naive, slow = timed(NaiveModel(batched), records, start)
    difference = np.max(np.abs(fast.estimate - slow.estimate) / fast.cramer_rao)
    truth = batched.start
    within = int(np.sum(np.abs(fast.estimate - truth) < 2 * fast.cramer_rao))
    lines = [
        "## Output error, 20 parameters, three 60 s maneuvers at 50 Hz (`bench/output_error.py`)",
        "",
        *machine_lines(),
        "",
        "Short period + two structural modes (6 states, 2 inputs, 4 outputs), 20 free "
        f"parameters, 3 × {int(DURATION * RATE)} samples, Levenberg–Marquardt from ±20 % "
        "starts, central-difference sensitivities (41 simulations per maneuver and iteration).",
        "",
        "| path | wall [s] | iterations | converged | speed-up |",
        "|---|---:|---:|---|---:|",
        f"| batched: one `LinearStructure.simulate` per maneuver and iteration | {t_batched:.2f} | "
        f"{fast.iterations} | {fast.converged} | {t_naive / t_batched:.1f} |",
        f"| naive: one `scipy.signal.lsim` per parameter vector | {t_naive:.2f} | "
        f"{slow.iterations} | {slow.converged} | 1.0 |",
        "",
        f"Aim for the batched estimate: under {AIM:g} s — "
        f"{'met' if t_batched < AIM else 'not met'} ({t_batched:.2f} s).",
        f"Largest difference of the two estimates: {difference:.1e} Cramér–Rao bounds; "
        f"{within} of 20 estimates within 2 bounds of the truth.",
        "One run each. One-minute load average during the run: "
        f"{os.getloadavg()[0]:.2f} (other work on the machine when above about 1); "
        f"OPENBLAS_NUM_THREADS={os.environ.get('OPENBLAS_NUM_THREADS', 'unset')}.",
    ]
    report = "\n".join(lines)
    publish(report, args.write, "output-error")
    return 0 if difference < 1e-2 else 1


if __name__ == "__main__":
    sys.exit(main())
