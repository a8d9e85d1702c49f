"""Output error of a nonlinear model file, 11 parameters, 3 × 60 s at 50 Hz: batched
sensitivities against a plain per-parameter loop (issue 16 point 8).

The model is ``docs/examples/data/longitudinal_model.yaml`` (rigid longitudinal equations in
wind axes with V/V0 terms and a measured thrust; 4 states, 6 outputs, 11 free parameters);
three 60 s maneuvers (3-2-1-1, doublet, thrust step, elevator pulse) are simulated from trim
with the truth of ``make_longitudinal_log.py`` and its sensor noise, and fitted from ±10 %
starts with every initial state free and biases on a_x, a_z (15 + 2 unknowns per maneuver,
central differences: 31 trajectories per maneuver and iteration).

* **batched**: :class:`~flexflight.identify.structures.nonlinear_model.NonlinearModel` as
  loaded — one compiled RK4 (``expression_tape``) per maneuver and iteration for the nominal
  and all 30 perturbed rows together;
* **per-parameter loop**: the same model and estimator, but every row of the batch
  integrated by its own call (one simulation per perturbed parameter, a Python loop).

A second table times one sensitivity evaluation (31 rows, one 60 s maneuver) on the compiled
and on the numpy path. Numba's first call (load from its disk cache, or compile) is timed
apart. Usage::

    .venv/bin/python bench/output_error_model_file.py [--write docs/performance.md]
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
from report_sections import machine_lines, publish

from flexflight.identify.structures.nonlinear_model import NonlinearModel
from flexflight.identify.structures.nonlinear_model_file import load_nonlinear_model
from flexflight.identify.structures.parameterized_model import ManeuverRecord
from flexflight.identify.time_domain.output_error import OutputErrorResult, estimate_output_error

DATA = Path(__file__).resolve().parents[1] / "docs" / "examples" / "data"
sys.path.insert(0, str(DATA))
from make_longitudinal_log import NOISE, TRUTH, trim  # noqa: E402

AIM = 2.0  # [s] batched estimate
RATE, DURATION = 50.0, 60.0  # [Hz], [s]


@dataclass(frozen=True)
class LoopModel:
    """The model with every row of a batch simulated by its own call."""

    batched: NonlinearModel

    def __getattr__(self, name: str) -> object:
        return getattr(self.batched, name)

    def simulate(
        self, theta: np.ndarray, initial: np.ndarray, record: ManeuverRecord
    ) -> np.ndarray:
        theta = np.atleast_2d(theta)
        initial = np.broadcast_to(initial, (theta.shape[0], np.shape(initial)[-1]))
        return np.concatenate(
            [
                self.batched.simulate(t[None], x[None], record)
                for t, x in zip(theta, initial, strict=True)
            ]
        )


def maneuvers(model: NonlinearModel) -> list[ManeuverRecord]:
    """Three 60 s maneuvers from trim at 120 m/s with the sensor noise of the docs log."""
    truth = model.with_values(TRUTH)
    x_trim, u_trim = trim(truth, 120.0)
    t = np.arange(0.0, DURATION, 1.0 / RATE)
    rng = np.random.default_rng(8)
    a = np.radians(1.5)
    records = []
    for k in range(3):
        elevator = np.full(t.size, u_trim[0])
        thrust = np.full(t.size, u_trim[1])
        shift = 1.0 + k
        for start, width, level in ((2, 3, a), (5, 2, -a), (7, 1, a), (8, 1, -a), (20, 2, a),
                                    (22, 2, -a), (50, 3, -a)):  # fmt: skip
            elevator[(t >= start + shift) & (t < start + shift + width)] += level
        thrust[(t >= 30 + shift) & (t < 45 + shift)] += 2500.0 * (1 - 2 * (k == 1))
        u = np.column_stack([elevator, thrust])
        empty = ManeuverRecord(f"m{k + 1}", t, u, np.zeros((t.size, 0)), model.input_names, ())
        y = truth.simulate(truth.start, x_trim, empty)[0]
        z = y + rng.normal(size=y.shape) * np.array([NOISE[n] for n in model.output_names])
        records.append(ManeuverRecord(f"m{k + 1}", t, u, z, model.input_names, model.output_names))
    return records


def estimate(
    model: object,
    records: list[ManeuverRecord],
    start: np.ndarray,
    base: NonlinearModel,
    sensitivity: str = "central",
) -> tuple[float, float, OutputErrorResult]:
    """Wall and CPU time [s] of one estimate, and the estimate."""
    begin, cpu = time.perf_counter(), time.process_time()
    result = estimate_output_error(
        model, records, start,  # type: ignore[arg-type]
        free_initial=base.initial_names, biases=["ax", "az"],
        initial={r.name: base.initial_values(r) for r in records}, bounds=base.bounds,
        sensitivity=sensitivity,  # type: ignore[arg-type]
    )  # fmt: skip
    return time.perf_counter() - begin, time.process_time() - cpu, result


def one_evaluation(
    model: object, record: ManeuverRecord, rows: np.ndarray, x0: np.ndarray
) -> float:
    begin = time.perf_counter()
    model.simulate(rows, x0, record)  # type: ignore[attr-defined]
    return time.perf_counter() - begin


def main(argv: list[str] | None = None) -> int:
    """Run both paths, print the tables and write the report section when asked."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--write", type=Path, help="write the section to this markdown file")
    args = parser.parse_args(argv)

    model = load_nonlinear_model(DATA / "longitudinal_model.yaml").model
    probe = ManeuverRecord(
        "probe", np.arange(3) * 0.02, np.tile([0.0, 6000.0], (3, 1)), np.zeros((3, 0)),
        model.input_names, (),
    )  # fmt: skip
    begin = time.perf_counter()
    model.simulate(model.start, np.array([120.0, 0.03, 0.0, 0.03]), probe)
    first_call = time.perf_counter() - begin
    records = maneuvers(model)
    truth = np.array([TRUTH[n] for n in model.parameter_names])
    start = truth * np.where(np.arange(truth.size) % 2 == 0, 1.1, 0.9)
    rows = np.tile(start, (31, 1))
    x0 = model.initial_values(records[0])
    t_batched, c_batched, fast = estimate(model, records, start, model)
    t_loop, c_loop, slow = estimate(LoopModel(model), records, start, model)
    t_forward, c_forward, forward = estimate(model, records, start, model, "forward")
    difference = float(np.max(np.abs(fast.estimate - slow.estimate) / fast.cramer_rao))
    within = int(np.sum(np.abs(fast.estimate - truth) < 2 * fast.cramer_rao))
    numpy_model = replace(model, compiled=False)
    single = {
        "compiled, batched": one_evaluation(model, records[0], rows, x0),
        "compiled, per-row loop": one_evaluation(LoopModel(model), records[0], rows, x0),
        "numpy closures, batched": one_evaluation(numpy_model, records[0], rows, x0),
    }
    lines = [
        "## Output error of a nonlinear model file, 11 parameters, 3 × 60 s at 50 Hz "
        "(`bench/output_error_model_file.py`)",
        "",
        *machine_lines(),
        "",
        "`docs/examples/data/longitudinal_model.yaml` (4 states, 6 outputs, 11 free "
        f"parameters), 3 × {int(DURATION * RATE)} samples, Levenberg–Marquardt from ±10 % "
        "starts, all initial states and the a_x, a_z biases free, central differences "
        "(31 trajectories per maneuver and iteration).",
        "",
        "| path | wall [s] | CPU [s] | iterations | converged | speed-up (CPU) |",
        "|---|---:|---:|---:|---|---:|",
        f"| batched: one compiled RK4 of all rows per maneuver and iteration | {t_batched:.2f} | "
        f"{c_batched:.2f} | {fast.iterations} | {fast.converged} | {c_loop / c_batched:.1f} |",
        f"| per-parameter loop: one simulation per row | {t_loop:.2f} | {c_loop:.2f} | "
        f"{slow.iterations} | {slow.converged} | 1.0 |",
        f"| batched, forward differences (Jategaonkar's δ = 10⁻⁶, 16 rows) | {t_forward:.2f} | "
        f"{c_forward:.2f} | {forward.iterations} | {forward.converged} | "
        f"{c_loop / c_forward:.1f} |",
        "",
        f"Aim for the batched estimate: under {AIM:g} s — wall {t_batched:.2f} s "
        f"({'met' if t_batched < AIM else 'not met'}), CPU time of the process "
        f"{c_batched:.2f} s ({'met' if c_batched < AIM else 'not met'}; the CPU time is what "
        "the run costs on an idle core when the machine is shared). Numba's first call "
        f"(disk cache or compilation) before it: {first_call:.2f} s.",
        f"Largest difference of the batched and the loop estimates: {difference:.1e} "
        "Cramér–Rao bounds (forward against central: "
        f"{np.max(np.abs(forward.estimate - fast.estimate) / fast.cramer_rao):.1e}); "
        f"{within} of {truth.size} estimates within 2 bounds of the truth.",
        "",
        "One sensitivity evaluation (31 rows, one 60 s maneuver):",
        "",
        "| path | wall [s] |",
        "|---|---:|",
        *[f"| {name} | {seconds:.3f} |" for name, seconds in single.items()],
        "",
        "One run each. One-minute load average during the run: "
        f"{os.getloadavg()[0]:.2f} (other work on the machine when above about 1).",
    ]
    report = "\n".join(lines)
    publish(report, args.write, "output-error-model-file")
    return 0 if difference < 1e-2 else 1


if __name__ == "__main__":
    sys.exit(main())
