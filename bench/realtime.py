"""Real-time factor of the nonlinear RK4 simulation of Geri (mAEWing1) at 200 Hz.

Measures, in one process and on the same input histories:

* the naive per-step Python loop (four unbatched ``System.rhs`` calls a step,
  the reference numpy path),
* the numpy path: ``simulate(..., method=RK4(0.005))`` end to end, and the
  bare integrator ``core.integrators.rk4`` with ``System.rhs``,
* the compiled (numba) RK4 ``flexflight.assembly.compiled.compiled_rk4``,
  one thread and all of numba's threads (batches in blocks of ``LANES`` runs, SIMD
  over the runs), and ``compiled_rk4_outputs`` with the outputs compiled (in the step
  loop for blocks of runs, after the integration with the samples as lanes for a single
  run), and simulate() with an output selection (``outputs=``, what an envelope or
  Monte Carlo batch stores) beside simulate() with all outputs,
* the per-call cost of the one-lane compiled derivative and outputs (single runs, the
  piloted engine), in thread CPU time,
* JSBSim running its own ``scripts/737_cruise.xml`` with output disabled, as
  fast as it goes (no real-time pacing), at the script's own step.

Each figure is the best of at least ``--repeats`` timings, repeated further
until one second has been timed (at most 200 timings), so that millisecond
figures are not at the mercy of one preemption. The JIT compile is done in
a fresh numba cache directory and reported separately, never inside a
timing. Usage::

    .venv/bin/python bench/realtime.py [--write docs/performance.md]
"""

from __future__ import annotations

import argparse
import collections
import contextlib
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray
from report_sections import machine_lines, write_section

FloatArray = NDArray[np.float64]
STEP = 0.005  # [s], 200 Hz
TRIM_SPEED = 23.0  # [m/s]
TRIM_ALTITUDE = 305.0  # [m]
DOUBLET_START = 1.0  # [s]
DOUBLET_WIDTH = 0.5  # [s]
DOUBLET_AMPLITUDE = np.deg2rad(2.0)  # [rad], single run; the batch spans 0.5 to 4 deg
JSBSIM_SCRIPT = "scripts/737_cruise.xml"
MIN_TIMED = 1.0  # [s] of timed calls per figure
MAX_CALLS = 200
SELECTED_OUTPUTS = ("alpha", "q", "nz", "nz_acc_tip_left_fwd", "nz_acc_tip_right_fwd")
"""The outputs of the selection rows: a gust or ride Monte Carlo's signals."""
KERNEL_CALLS = 20_000  # calls per timing of the one-lane kernels


@dataclass(frozen=True)
class Timing:
    """Best-of-n wall time of one method.

    Parameters
    ----------
    method
        What was timed.
    runs
        Runs integrated together.
    simulated
        Simulated time of each run [s].
    wall
        Best wall time of the whole call [s].
    calls
        Timings the best was taken from.
    step
        Integration step [s].
    family
        Methods of one family share the single-run reference of the
        "cost per run" column.
    """

    method: str
    runs: int
    simulated: float
    wall: float
    calls: int
    step: float
    family: str

    @property
    def wall_per_run(self) -> float:
        """Wall time per run [s]."""
        return self.wall / self.runs

    @property
    def realtime_factor(self) -> float:
        """Simulated seconds per wall second, per run [-]."""
        return self.simulated / self.wall_per_run


def best_of(repeats: int, call: Callable[[], float]) -> tuple[float, int]:
    """Best of the wall times [s] that ``call`` returns, and the number of calls.

    At least ``repeats`` calls, then more until ``MIN_TIMED`` seconds were
    timed, at most ``MAX_CALLS``.
    """
    walls: list[float] = []
    while len(walls) < repeats or (sum(walls) < MIN_TIMED and len(walls) < MAX_CALLS):
        walls.append(call())
    return min(walls), len(walls)


def best_in_turns(repeats: int, calls: list[Callable[[], float]]) -> list[tuple[float, int]]:
    """:func:`best_of` of each of ``calls``, timed in turns: each round times once every call
    that has fewer than ``repeats`` timings or, below ``MAX_CALLS``, fewer than ``MIN_TIMED``
    seconds timed, so that the calls see the same machine load while all of them are timed.
    Returns the best wall time [s] and the number of timings of each. Each call is made once
    first, untimed (a kernel it compiles or loads is not its cost)."""
    for call in calls:
        call()
    walls: list[list[float]] = [[] for _ in calls]

    def needs_more(wall: list[float]) -> bool:
        return len(wall) < repeats or (sum(wall) < MIN_TIMED and len(wall) < MAX_CALLS)

    while any(needs_more(wall) for wall in walls):
        for wall, call in zip(walls, calls, strict=True):
            if needs_more(wall):
                wall.append(call())
    return [(min(wall), len(wall)) for wall in walls]


def timed(function: Callable[[], object]) -> Callable[[], float]:
    """``function`` wrapped to return its wall time [s]."""

    def run() -> float:
        start = time.perf_counter()
        function()
        return time.perf_counter() - start

    return run


@contextlib.contextmanager
def silenced() -> Iterator[None]:
    """Send the process's stdout and stderr (C++ prints included) to /dev/null."""
    sys.stdout.flush()
    sys.stderr.flush()
    saved = os.dup(1), os.dup(2)
    with open(os.devnull, "w") as null:
        os.dup2(null.fileno(), 1)
        os.dup2(null.fileno(), 2)
        try:
            yield
        finally:
            os.dup2(saved[0], 1)
            os.dup2(saved[1], 2)
            os.close(saved[0])
            os.close(saved[1])


def naive_loop(system: Any, times: FloatArray, x0: FloatArray, u: FloatArray) -> FloatArray:
    """RK4 as a plain per-step Python loop, four unbatched ``System.rhs`` calls a step."""
    states = np.empty((times.size, x0.size))
    states[0] = x = x0
    for k in range(times.size - 1):
        t, dt = float(times[k]), float(times[k + 1] - times[k])
        k1 = system.rhs(t, x, u[k])
        k2 = system.rhs(t + dt / 2, x + dt / 2 * k1, u[k])
        k3 = system.rhs(t + dt / 2, x + dt / 2 * k2, u[k])
        k4 = system.rhs(t + dt, x + dt * k3, u[k])
        states[k + 1] = x = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return states


def jsbsim_run() -> tuple[float, float, float]:
    """Run JSBSim's 737 cruise script to its end; (wall [s], simulated [s], dt [s])."""
    import jsbsim

    with silenced():
        fdm = jsbsim.FGFDMExec(jsbsim.get_default_root_dir())
        fdm.set_debug_level(0)
        fdm.load_script(JSBSIM_SCRIPT)
        fdm.disable_output()
        fdm.run_ic()
        start = time.perf_counter()
        while fdm.run():
            pass
        wall = time.perf_counter() - start
    return wall, float(fdm.get_sim_time()), float(fdm.get_delta_t())


def cache_load_seconds(cache_dir: str) -> float:
    """Wall time [s] of a new process importing numba and loading the cached kernels."""
    code = (
        "import time, numpy as np;"
        "from flexflight import catalog; from flexflight.assembly.system import build_system;"
        "s = build_system(catalog.load('mAEWing1'));"
        "x = np.zeros((1, len(s.states))); x[0, 0] = 20.0; x[0, 6] = 1.0; x[0, 12] = -300.0;"
        "u = np.zeros((2, 1, len(s.inputs))); t = time.perf_counter();"
        "from flexflight.assembly import compiled;"
        "compiled.compiled_rk4(s, np.array([0.0, 0.005]), x, u);"
        "print(time.perf_counter() - t)"
    )
    env = {**os.environ, "NUMBA_CACHE_DIR": cache_dir}
    result = subprocess.run(
        [sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True
    )
    return float(result.stdout.strip())


def simd_counts(dispatcher: Any) -> dict[str, int]:
    """Double-precision multiply/add/subtract/divide instructions in the machine code of a
    freshly compiled numba ``dispatcher``: scalar (``sd``) and packed over 2, 4 or 8 lanes
    (``pd`` on xmm, ymm, zmm registers), memory operands included (the register is the
    destination, the last operand in AT&T syntax)."""
    asm = "\n".join(dispatcher.inspect_asm().values())
    found = re.findall(r"\bv(?:mul|add|sub|div)(sd|pd)\s+[^\n]*?%([xyz])mm\d+\s*$", asm, re.M)
    counts = collections.Counter(
        "scalar" if kind == "sd" else f"packed {reg}mm" for kind, reg in found
    )
    return dict(sorted(counts.items()))


def one_lane_costs(
    compiled: Any, system: Any, state: FloatArray, inputs: FloatArray
) -> list[float]:
    """Thread CPU time per call [s] of the one-lane compiled derivative and outputs at
    ``state`` [n_x] and ``inputs`` [n_u]: best of 7 timings of a compiled loop of
    ``KERNEL_CALLS`` calls each (no Python between the calls)."""
    import numba

    kernels = compiled._compiled(1)
    derivative, outputs = kernels._derivative_lanes, kernels._outputs_lanes

    @numba.njit
    def loop(
        p: Any,
        x: Any,
        u: Any,
        out: Any,
        work: Any,
        scratch: Any,
        iscratch: Any,
        status: Any,
        y: Any,
        n: int,
        with_outputs: bool,
    ) -> None:
        for _ in range(n):
            if with_outputs:
                outputs(p, x, out, work, y)
            else:
                derivative(p, x, u, out, work, scratch, iscratch, status)

    p = compiled.compiled_parameters(system.params)
    n_work, n_scratch, n_iscratch = kernels._workspace_sizes(p)
    x = np.ascontiguousarray(state[:, None])
    arrays = (
        p,
        x,
        np.ascontiguousarray(inputs[:, None]),
        np.empty_like(x),
        np.empty((n_work, 1)),
        np.empty(n_scratch),
        np.empty(n_iscratch, dtype=np.int64),
        np.empty(1, dtype=np.int64),
        np.empty((compiled.output_count(p), 1)),
    )
    costs = []
    for with_outputs in (False, True):
        loop(*arrays, 1, False)  # compile; the workspace of a derivative for the outputs
        walls = []
        for _ in range(7):
            start = time.thread_time()
            loop(*arrays, KERNEL_CALLS, with_outputs)
            walls.append(time.thread_time() - start)
        costs.append(min(walls) / KERNEL_CALLS)
    return costs


def table(timings: list[Timing], naive: Timing, jsbsim: Timing) -> list[str]:
    """Markdown table rows of the timings."""
    single = {t.family: t for t in timings if t.runs == 1}
    lines = [
        "| method | runs | step [s] | simulated per run [s] | wall [s] (best of n) "
        "| real-time factor per run"
        " | cost per run vs single run of the method | speed-up per run vs naive loop"
        " | real-time factor vs JSBSim |",
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for t in timings:
        lines.append(
            f"| {t.method} | {t.runs} | {t.step:.6g} | {t.simulated:.6g} "
            f"| {t.wall:#.4g} ({t.calls}) "
            f"| {t.realtime_factor:,.0f} | {t.wall_per_run / single[t.family].wall_per_run:.3g} "
            f"| {naive.wall_per_run / t.wall_per_run:,.1f} "
            f"| {t.realtime_factor / jsbsim.realtime_factor:.3g} |"
        )
    return lines


def main(argv: list[str] | None = None) -> int:
    """Run the benchmark, print the table and optionally write the report."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--write", type=Path, help="write the markdown report to this path")
    parser.add_argument("--repeats", type=int, default=3, help="timings per figure (best kept)")
    parser.add_argument("--duration", type=float, default=10.0, help="simulated time [s]")
    parser.add_argument("--batch", type=int, default=64, help="runs in the batch")
    parser.add_argument(
        "--section", default="realtime", help="section of the report page to (re)write"
    )
    args = parser.parse_args(argv)

    cache_dir = tempfile.mkdtemp(prefix="flexflight-numba-")
    os.environ["NUMBA_CACHE_DIR"] = cache_dir  # before numba is imported: a cold compile
    try:
        return measure(args, cache_dir)
    finally:
        shutil.rmtree(cache_dir, ignore_errors=True)


def measure(args: argparse.Namespace, cache_dir: str) -> int:
    """Time every method, print the table and write the report when asked."""

    import jsbsim
    import numba

    from flexflight import catalog
    from flexflight.assembly import compiled
    from flexflight.assembly.system import build_system
    from flexflight.core.integrators import rk4
    from flexflight.simulate.inputs import doublet
    from flexflight.simulate.simulate import RK4, simulate
    from flexflight.trim import TrimCondition, trim

    system = build_system(catalog.load("mAEWing1"))
    point = trim(system, TrimCondition.level(TRIM_SPEED, TRIM_ALTITUDE))
    times = np.arange(0.0, args.duration + STEP / 2, STEP)
    amplitudes = np.deg2rad(np.linspace(0.5, 4.0, args.batch))
    single_input = doublet(times, DOUBLET_AMPLITUDE, DOUBLET_START, DOUBLET_WIDTH)
    batch_input = doublet(times, 1.0, DOUBLET_START, DOUBLET_WIDTH)[:, None] * amplitudes
    method = RK4(STEP)

    def run_simulate(values: FloatArray) -> Any:
        return simulate(system, point, args.duration, {"midboard": values}, method=method)

    system.outputs.indices(SELECTED_OUTPUTS)  # the selection rows' outputs exist

    single = run_simulate(single_input)
    batch = run_simulate(batch_input)
    x1, u1 = single.states[0], single.inputs
    xb, ub = batch.states[0], batch.inputs
    simulated = float(times[-1])

    start = time.perf_counter()
    compiled_single = compiled.compiled_rk4(system, times, x1, u1)
    compile_seconds = time.perf_counter() - start
    compiled_batch = compiled.compiled_rk4(system, times, xb, ub)
    deviation = max(
        float(np.max(np.abs(compiled_single - single.states))),
        float(np.max(np.abs(compiled_batch - batch.states))),
    )
    load_seconds = cache_load_seconds(cache_dir)
    threads = numba.get_num_threads()

    repeats = args.repeats
    load_before = os.getloadavg()[0]
    naive = Timing(
        "naive per-step Python loop, 4 unbatched System.rhs a step",
        1,
        simulated,
        *best_of(repeats, timed(lambda: naive_loop(system, times, x1[0], u1[:, 0]))),
        STEP,
        "naive",
    )
    timings = [naive]
    for values, runs in ((single_input, 1), (batch_input, args.batch)):
        wall, calls = best_of(repeats, timed(lambda values=values: run_simulate(values)))
        label = "numpy: simulate(RK4(0.005))"
        timings.append(Timing(label, runs, simulated, wall, calls, STEP, "sim"))
    for x0, u, runs in ((x1, u1, 1), (xb, ub, args.batch)):
        wall, calls = best_of(repeats, timed(lambda x0=x0, u=u: rk4(system.rhs, times, x0, u)))
        label = "numpy: rk4(System.rhs) only"
        timings.append(Timing(label, runs, simulated, wall, calls, STEP, "rk4"))
    # the compiled rows are timed in turns, so that their ratios see the same machine load
    compiled_method = RK4(STEP, compiled=True)
    compiled_rows: list[tuple[str, int, str, int, Callable[[], object]]] = []
    for x0, u, count in ((x1, u1, 1), (xb, ub, 1), (xb, ub, threads)):
        label = f"compiled: compiled_rk4, {count} thread{'s' if count > 1 else ''}"
        compiled_rows.append(
            (
                label,
                x0.shape[0],
                "compiled",
                count,
                lambda x0=x0, u=u: compiled.compiled_rk4(system, times, x0, u),
            )
        )
    for values, runs in ((single_input, 1), (batch_input, args.batch)):
        label = "compiled: simulate(RK4(0.005, compiled=True)), outputs included"
        compiled_rows.append(
            (
                label,
                runs,
                "compiled-sim",
                threads,
                lambda values=values: simulate(
                    system, point, args.duration, {"midboard": values}, method=compiled_method
                ),
            )
        )
    for x0, u, count in ((x1, u1, 1), (xb, ub, 1), (xb, ub, threads)):
        label = (
            f"compiled: compiled_rk4_outputs (outputs compiled), "
            f"{count} thread{'s' if count > 1 else ''}"
        )
        compiled_rows.append(
            (
                label,
                x0.shape[0],
                "compiled-out",
                count,
                lambda x0=x0, u=u: compiled.compiled_rk4_outputs(system, times, x0, u),
            )
        )

    for values, runs in ((single_input, 1), (batch_input, args.batch)):
        label = (
            f"compiled: simulate(RK4(0.005, compiled=True)), outputs={len(SELECTED_OUTPUTS)} "
            "selected"
        )
        compiled_rows.append(
            (
                label,
                runs,
                "compiled-sim-selected",
                threads,
                lambda values=values: simulate(
                    system,
                    point,
                    args.duration,
                    {"midboard": values},
                    method=compiled_method,
                    outputs=SELECTED_OUTPUTS,
                ),
            )
        )

    def on_threads(count: int, function: Callable[[], object]) -> Callable[[], float]:
        def run() -> float:
            numba.set_num_threads(count)
            return timed(function)()

        return run

    walls = best_in_turns(repeats, [on_threads(row[3], row[4]) for row in compiled_rows])
    for (label, runs, family, _, _), (wall, calls) in zip(compiled_rows, walls, strict=True):
        timings.append(Timing(label, runs, simulated, wall, calls, STEP, family))
    numba.set_num_threads(threads)
    derivative_cost, outputs_cost = one_lane_costs(compiled, system, x1[0], u1[0, 0])
    output_walls = [
        best_of(repeats, timed(lambda h=h: system.output(0.0, h.states, h.inputs)))[0]
        for h in (single, batch)
    ]

    jsbsim_runs: list[tuple[float, float, float]] = []

    def run_jsbsim() -> float:
        jsbsim_runs.append(jsbsim_run())
        return jsbsim_runs[-1][0]

    wall, calls = best_of(repeats, run_jsbsim)
    _, jsbsim_simulated, jsbsim_step = jsbsim_runs[0]
    jsbsim_timing = Timing(
        f"JSBSim {jsbsim.__version__}: {JSBSIM_SCRIPT} (737, output off)",
        1,
        jsbsim_simulated,
        wall,
        calls,
        jsbsim_step,
        "jsbsim",
    )
    timings.append(jsbsim_timing)
    load_after = os.getloadavg()[0]

    rows = table(timings, naive, jsbsim_timing)
    compiled_one = timings[5]
    compiled_many_1 = timings[6]  # compiled_rk4, batch, one thread
    compiled_many = timings[7]  # compiled_rk4, batch, all threads
    sim_one, sim_many = timings[1], timings[2]
    compiled_sim_one, compiled_sim_many = timings[8], timings[9]
    fused_one, fused_many_1, fused_many = timings[10], timings[11], timings[12]
    selected_one, selected_many = timings[13], timings[14]
    outputs_mb = times.size * args.batch * len(system.outputs) * 8 / 1e6
    selected_mb = times.size * args.batch * len(SELECTED_OUTPUTS) * 8 / 1e6
    batch_gain = compiled_one.wall_per_run / compiled_many.wall_per_run
    simd = simd_counts(compiled._compiled(compiled.LANES)._derivative_lanes)
    simd_one = simd_counts(compiled._compiled(1)._derivative_lanes)
    notes = [
        f"- Aircraft: Geri (catalog `mAEWing1`), {len(system.states)} states, "
        f"{len(system.inputs)} inputs, {len(system.dynamic_modes)} dynamic modes; trimmed level "
        f"at {TRIM_SPEED} m/s, {TRIM_ALTITUDE} m; {args.duration:g} s at 200 Hz "
        f"({times.size - 1} RK4 steps); doublet on `midboard` from {DOUBLET_START} s, "
        f"{DOUBLET_WIDTH} s each way, {np.rad2deg(DOUBLET_AMPLITUDE):g} deg (single run) or "
        f"0.5 to 4 deg (batch of {args.batch}).",
        "- Every method integrates the same applied input histories (those returned by "
        "simulate(), after actuator limits) from the same trim state.",
        f"- Compiled vs numpy states, largest absolute difference over both runs: "
        f"{deviation:.2e} (SI units).",
        f"- Wall times are the best of n timings in this one process (n in the table: at least "
        f"{repeats}, more until {MIN_TIMED:g} s was timed, at most {MAX_CALLS}); the compiled "
        "rows are timed in turns (one call of each that still needs timings per round), so "
        "that they see the same load. The numpy "
        "simulate() rows "
        "include input shaping, actuator limits and the outputs (System.output over the "
        "trajectory); the rk4 and compiled_rk4 rows are the integration alone; "
        "simulate(RK4(compiled=True)) is the compiled integration with the compiled outputs "
        "(compiled_rk4_outputs: in the step loop for blocks of 16 runs, after the integration "
        "with the samples as the 16 lanes for a single run) plus input shaping and actuator "
        "limits. Every timed call is made once, untimed, before the timings.",
        f"- System.output over the whole trajectory, which simulate() evaluates after the "
        f"integration: {output_walls[0] * 1e3:.3g} ms for one run, "
        f"{output_walls[1] * 1e3:.3g} ms for {args.batch} runs.",
        f"- JIT compile excluded from the table: the first compiled call, with an empty numba "
        f"cache, took {compile_seconds:.2f} s; a new process importing numba and loading the "
        f"cached kernels took {load_seconds:.2f} s for its first call.",
        f"- One-minute load average of the machine {load_before:.2f} before and "
        f"{load_after:.2f} after the timings (other work ran beside this benchmark when "
        "the load exceeds about 1).",
        f"- Compiled batch runs are independent and split over numba's threads "
        f"(`numba.set_num_threads`); {threads} available here. Single-run compiled figures use "
        "one run, so one thread.",
        f"- JSBSim runs its own script ({jsbsim_simulated:.4g} s at dt = {jsbsim_step:.6g} s, "
        "its trim "
        "included) with data output disabled and console output discarded; its real-time "
        "factor is at its own rate and aircraft, not at 200 Hz Geri.",
        f"- Aim 1, at least 1000x real time for one run: compiled "
        f"{compiled_one.realtime_factor:,.0f}x "
        f"({'met' if compiled_one.realtime_factor >= 1000 else 'not met'}); numpy simulate() "
        f"{sim_one.realtime_factor:,.0f}x.",
        f"- Aim 2, at least 20x cheaper per run in the batch of {args.batch}: numpy simulate() "
        f"{sim_one.wall_per_run / sim_many.wall_per_run:.1f}x cheaper per run than its single "
        f"run; compiled ({threads} threads) "
        f"{compiled_one.wall_per_run / compiled_many.wall_per_run:.1f}x cheaper per run than "
        f"its single run and {sim_one.wall_per_run / compiled_many.wall_per_run:,.0f}x cheaper "
        "than the numpy single run.",
        f"- Issue 15.6, batch of {args.batch} at least 4x cheaper per run than one compiled "
        f"run (compiled_rk4): {batch_gain:.2f}x on "
        f"{threads} threads ({'met' if batch_gain >= 4 else 'not met'}), "
        f"{compiled_one.wall_per_run / compiled_many_1.wall_per_run:.2f}x on 1 thread. The batch "
        f"runs in blocks of {compiled.LANES} runs with the run axis innermost; double-precision "
        f"arithmetic instructions in the machine code of the {compiled.LANES}-lane derivative: "
        f"{simd}; of the one-lane derivative (single runs): {simd_one}. Vector math library "
        f"(SVML) in use by numba: {numba.config.USING_SVML}.",
        f"- Issue 15.6, simulate() with outputs within 1.5x of the integration alone: "
        f"simulate(RK4(compiled=True)) over compiled_rk4, one run "
        f"{compiled_sim_one.wall / compiled_one.wall:.2f}x, {args.batch} runs "
        f"{compiled_sim_many.wall / compiled_many.wall:.2f}x; compiled_rk4_outputs over "
        f"compiled_rk4, one run {fused_one.wall / compiled_one.wall:.2f}x, {args.batch} runs "
        f"{fused_many.wall / compiled_many.wall:.2f}x ({threads} threads), "
        f"{fused_many_1.wall / compiled_many_1.wall:.2f}x (1 thread).",
        f"- Output selection, simulate(..., outputs={list(SELECTED_OUTPUTS)}) over "
        f"compiled_rk4: one run {selected_one.wall / compiled_one.wall:.2f}x, {args.batch} runs "
        f"{selected_many.wall / compiled_many.wall:.2f}x; its outputs array of {args.batch} "
        f"runs is {selected_mb:.3g} MB instead of {outputs_mb:.3g} MB for all "
        f"{len(system.outputs)} outputs (every output is still evaluated, only these stored).",
        f"- One-lane compiled kernels (single runs; the piloted engine's "
        f"derivative_compiled), thread CPU time per call at the trim state, best of 7 loops "
        f"of {KERNEL_CALLS:,} calls: derivative {derivative_cost * 1e9:.0f} ns, outputs "
        f"{outputs_cost * 1e9:.0f} ns.",
    ]
    print("\n".join(rows))
    print()
    print("\n".join(notes))
    if args.write is not None:
        write_report(args.write, args.section, rows, notes)
    return 0


def write_report(path: Path, section: str, rows: list[str], notes: list[str]) -> None:
    """Write this benchmark's ``section`` of the performance page atomically."""
    import numba
    import numpy

    body = "\n".join(
        [
            "## Real-time factor of the nonlinear simulation (`bench/realtime.py`)"
            + ("" if section == "realtime" else f", section `{section}`"),
            "",
            *machine_lines(),
            f"- numpy {numpy.__version__}, numba {numba.__version__}",
            "",
            *rows,
            "",
            "Real-time factor: simulated seconds per wall second, per run. Cost per run: wall "
            "time per run over that of the single run of the same method. Speed-up vs the "
            "naive loop: its wall time per run over this method's.",
            "",
            "### Notes",
            "",
            *notes,
        ]
    )
    write_section(path, section, body)


if __name__ == "__main__":
    raise SystemExit(main())
