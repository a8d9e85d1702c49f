"""Envelope throughput: a trim + modes + flutter-margin study of Geri and of the regional jet.

For each aircraft, one study (level trim, modes, least elastic damping at V and 1.15 V) over
a speed-altitude grid where every point trims, run in one process in these ways:

* **batched in-process call** (the baseline): :func:`flexflight.envelope.tasks.evaluate` on
  one task holding every point — one ``trim_many`` and ``linearize_many`` over the whole grid,
  no store, no chunking, no pool;
* **engine, in process**: :func:`flexflight.envelope.run_study` without an executor, with the
  study's chunking and with one chunk (the Zarr store written as results arrive);
* **local pool, 1 and 2 workers**: ``run_study`` on :func:`flexflight.envelope.backends.executor`
  ("local");
* **LocalCluster, 2 workers**: ``run_study`` on a ``dask.distributed`` LocalCluster of two
  single-threaded worker processes (``Client.get_executor()``).

The aircraft is loaded once, before any clock starts, and given to the study as an object (every
configuration would read the same file). The in-process configurations are timed first,
before any pool or cluster exists (the LocalCluster's scheduler runs in this process and
takes its share of the interpreter), then the local pools, then the LocalCluster alone,
each started and warm before its clock starts (start-up printed separately). Each
figure is the best of ``--repeats`` rounds that run every configuration of its phase in turn
(wall time, and the CPU time of this process: the in-process overhead is judged on it), so
the first run imports the task code in the cluster's workers (the local pool's workers fork
from a server that has imported it).
Points per second per core divide by the worker processes used. Usage::

    OPENBLAS_NUM_THREADS=1 .venv/bin/python bench/envelope.py [--write docs/performance.md]
"""

from __future__ import annotations

import argparse
import gc
import os
import shutil
import sys
import tempfile
import time
from collections.abc import Callable
from concurrent.futures import Executor
from pathlib import Path
from typing import Any

import numpy as np
from report_sections import machine_lines, write_section

AIM_OVERHEAD = 0.05
AIM_SCALING = 1.8


def _study(name: str, aircraft: str, altitudes: list[float], speeds: list[float]) -> Any:
    """The study with the aircraft loaded once (its file is read before any clock starts)."""
    from flexflight import catalog
    from flexflight.model.study import Axis, FlutterAnalysis, ModesAnalysis, Study

    return Study(
        name,
        catalog.load(aircraft),
        (Axis("altitude", tuple(altitudes)), Axis("speed", tuple(speeds))),
        (ModesAnalysis(), FlutterAnalysis()),
    )


def studies(points: int) -> dict[str, Any]:
    """Geri below its flutter onset and the regional jet (reference mass case, flexible)."""
    per = max(points // 4, 2)
    return {
        "Geri (mAEWing1)": _study(
            "geri", "mAEWing1", [0.0, 100.0, 200.0, 300.0], list(np.linspace(18.0, 26.0, per))
        ),
        "regional jet (reference)": _study(
            "rj",
            "regional-jet-reference",
            [3000.0, 6000.0, 9000.0, 11000.0],
            list(np.linspace(150.0, 190.0, per)),
        ),
    }


def interleaved(
    functions: list[Callable[[], Any]], repeats: int
) -> tuple[list[float], list[float], list[float]]:
    """Best wall time [s], best CPU time of this process [s] (every thread, the store's
    included; a pool's workers are not counted) and the one-minute load average at the best
    wall time, of each function, called in turn ``repeats`` rounds: a change of the machine's
    load during the run touches every configuration alike."""
    walls = [float("inf")] * len(functions)
    cpus = [float("inf")] * len(functions)
    loads = [0.0] * len(functions)
    for _ in range(repeats):
        for k, function in enumerate(functions):
            gc.collect()  # the garbage of the previous configuration is not this one's cost
            start, cpu = time.perf_counter(), time.process_time()
            function()
            wall, cpu = time.perf_counter() - start, time.process_time() - cpu
            cpus[k] = min(cpus[k], cpu)
            if wall < walls[k]:
                walls[k], loads[k] = wall, os.getloadavg()[0]
    return walls, cpus, loads


def _warm(executor: Executor, workers: int) -> None:
    """Start every worker process (one half-second task per worker, held together); the
    first of the best-of runs imports the task code where the pool has not preloaded it."""
    futures = [executor.submit(time.sleep, 0.5) for _ in range(workers)]
    for f in futures:
        f.result()


def _engine(
    study: Any, root: Path, executor: Executor | None = None, chunk: int | None = None
) -> None:
    """``run_study`` into a new folder under ``root``; every point must succeed. The folders
    are removed after all timings (deleting a store is not the engine's work)."""
    from flexflight.envelope import run_study

    run = run_study(study, tempfile.mkdtemp(dir=root), executor=executor, chunk_size=chunk)
    assert run.complete and run.failed == 0, run


Configuration = tuple[str, Callable[[], Any], int]
"""Row label, the timed call and the worker processes it uses."""


def in_process(study: Any, root: Path) -> list[Configuration]:
    """The batched call (the baseline) and the engine in this process."""
    from flexflight.envelope.engine import plan
    from flexflight.envelope.tasks import evaluate

    ready = plan(study)
    n = ready.layout.size
    (whole,) = ready.tasks(chunk_size=n)
    result = evaluate(whole)
    assert not any(result.errors), set(result.errors)
    c = study.chunk_size
    return [
        ("batched in-process call (baseline)", lambda: evaluate(whole), 1),
        (f"engine in process, chunks of {c}", lambda: _engine(study, root), 1),
        (f"engine in process, one chunk of {n}", lambda: _engine(study, root, None, n), 1),
    ]


def pools(study: Any, root: Path, executors: dict[str, Executor]) -> list[Configuration]:
    """The engine on the local pools of 1 and 2 workers."""
    c = study.chunk_size
    return [
        (f"local pool, 1 worker, chunks of {c}", lambda: _engine(study, root, executors["one"]), 1),
        (
            f"local pool, 2 workers, chunks of {c}",
            lambda: _engine(study, root, executors["two"]),
            2,
        ),
    ]


def cluster(study: Any, root: Path, executor: Executor) -> list[Configuration]:
    """The engine on the LocalCluster of 2 workers."""
    name = f"LocalCluster, 2 workers, chunks of {study.chunk_size}"
    return [(name, lambda: _engine(study, root, executor), 2)]


Timed = tuple[list[Configuration], tuple[list[float], list[float], list[float]]]


def report(label: str, study: Any, timed: Timed) -> tuple[list[str], str]:
    """Table rows and the note of one study from its timed configurations (in-process ones
    first, then the pooled ones)."""
    configurations, (walls, cpus, loads) = timed
    n = int(np.prod([len(a.values) for a in study.axes]))
    rows = [
        f"| {label} | {name} | {n} | {wall:.3f} | {cpu:.3f} | {n / wall:.1f} | "
        f"{n / wall / cores:.1f} | {wall / walls[0]:.3f} | {cpu / cpus[0]:.3f} | {load:.1f} |"
        for (name, _, cores), wall, cpu, load in zip(
            configurations, walls, cpus, loads, strict=True
        )
    ]
    t_batch, t_engine, t_engine_one, t_pool1, t_pool2, t_cluster = walls
    chunked, whole_chunk = cpus[1] / cpus[0] - 1.0, cpus[2] / cpus[0] - 1.0
    scaling = t_pool1 / t_pool2

    def judged(value: float, aim: float, above: bool) -> str:
        return "met" if (value >= aim if above else value < aim) else "not met"

    note = (
        f"{label}: engine overhead over the batched call in CPU time {chunked:+.1%} in the "
        f"study's chunks of {study.chunk_size} (aim < {AIM_OVERHEAD:.0%}: "
        f"{judged(chunked, AIM_OVERHEAD, False)}), {whole_chunk:+.1%} in one chunk; in wall "
        f"time {t_engine / t_batch - 1.0:+.1%} and {t_engine_one / t_batch - 1.0:+.1%}; "
        f"2 local workers against 1: {scaling:.3f}x (aim >= {AIM_SCALING}x: "
        f"{judged(scaling, AIM_SCALING, True)}); LocalCluster of 2 against 1 local worker: "
        f"{t_pool1 / t_cluster:.3f}x."
    )
    return rows, note


def _timed(configurations: list[Configuration], repeats: int) -> Timed:
    return configurations, interleaved([function for _, function, _ in configurations], repeats)


def _joined(first: Timed, second: Timed) -> Timed:
    (a, (wa, ca, la)), (b, (wb, cb, lb)) = first, second
    return a + b, (wa + wb, ca + cb, la + lb)


def main(argv: list[str] | None = None) -> int:
    """Run every configuration, print the table and write the section when asked."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--points", type=int, default=64, help="points of each study")
    parser.add_argument("--repeats", type=int, default=3, help="timings of each configuration")
    parser.add_argument("--write", type=Path, help="write the section to this markdown file")
    args = parser.parse_args(argv)

    from distributed import Client, LocalCluster

    from flexflight.envelope import backends

    load_before = os.getloadavg()[0]
    rows: list[str] = []
    notes: list[str] = []
    chosen = studies(args.points)
    root = Path(tempfile.mkdtemp(prefix="flexflight-envelope-bench-"))
    # one phase per backend, nothing else alive: the LocalCluster's scheduler runs in this
    # process (a share of the interpreter) and its workers beat on the cores
    local = {label: _timed(in_process(s, root), args.repeats) for label, s in chosen.items()}
    start = time.perf_counter()
    with backends.executor("local", workers=1) as one:
        _warm(one, 1)
        startup_pool1 = time.perf_counter() - start
        start = time.perf_counter()
        with backends.executor("local", workers=2) as two:
            _warm(two, 2)
            startup_pool2 = time.perf_counter() - start
            executors = {"one": one, "two": two}
            pooled = {
                label: _timed(pools(s, root, executors), args.repeats)
                for label, s in chosen.items()
            }
    start = time.perf_counter()
    with (
        LocalCluster(
            n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
            silence_logs=50,
        ) as local_cluster,
        Client(local_cluster) as client,
    ):  # fmt: skip
        cluster_executor = client.get_executor()
        _warm(cluster_executor, 2)
        startup_cluster = time.perf_counter() - start
        clustered = {
            label: _timed(cluster(s, root, cluster_executor), args.repeats)
            for label, s in chosen.items()
        }
    for label, study in chosen.items():
        timed = _joined(_joined(local[label], pooled[label]), clustered[label])
        found, note = report(label, study, timed)
        rows += found
        notes.append(note)
    shutil.rmtree(root, ignore_errors=True)
    load_after = os.getloadavg()[0]
    header = [
        "| aircraft | configuration | points | wall [s] | CPU [s] | points/s | points/s/core | "
        "wall / baseline | CPU / baseline | load |",
        "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    body = [
        "## Envelope studies, trim + modes + flutter margin (`bench/envelope.py`)",
        "",
        *machine_lines(),
        "",
        f"Best of {args.repeats} interleaved rounds; in process, then the local pools, then "
        "the LocalCluster, each phase with no other backend alive; pools and cluster started "
        "and warm before timing "
        f"(start-up: local pool of 1 {startup_pool1:.1f} s, of 2 {startup_pool2:.1f} s, "
        f"LocalCluster of 2 {startup_cluster:.1f} s).",
        "",
        *header,
        *rows,
        "",
        *notes,
        "Configurations of a phase run in turn, round after round; wall and CPU are the best "
        "of the rounds, CPU the time of this process (its threads included, a pool's workers not), "
        "load the one-minute load average at the best wall time. "
        f"One-minute load average {load_before:.2f} before and {load_after:.2f} after the run "
        "(its own workers included): "
        + (
            "no other work was running before it."
            if load_before < 0.5
            else "the two cores were shared with other work, so scaling figures from 1 to 2 "
            "workers are lower bounds of what an idle machine gives."
        ),
    ]
    text = "\n".join(body) + "\n"
    sys.stdout.write(text)
    if args.write is not None:
        write_section(args.write, "envelope", text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
