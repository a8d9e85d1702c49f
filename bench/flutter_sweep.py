"""A 500-point flutter sweep of Geri (mAEWing1): batched path against a naive loop.

Both in one process, on the same speeds (15–40 m/s at 305 m, re-trimmed at
every point):

* **batched**: :func:`flexflight.analysis.stability.flutter.flutter_sweep` end to end —
  ``trim_many``, ``linearize_many``, one stacked ``numpy.linalg.eig``, the
  eigenvector/continuity tracking and the Brent refinement of every
  crossing; its stages are also timed alone;
* **naive loop**: for each speed ``trim`` (scipy least squares), ``linearize``
  (complex step, no finite-difference check) and ``numpy.linalg.eig``, one
  point at a time (no tracking, no refinement: the loop does less work).

The batched figures are the best of ``--repeats`` runs; the naive loop is run
once (it is slow). The script also checks that both paths give the same
eigenvalues. Usage::

    .venv/bin/python bench/flutter_sweep.py [--points 500] [--write docs/performance.md]
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
from report_sections import machine_lines, publish

ALTITUDE = 305.0  # [m]
LOW, HIGH = 15.0, 40.0  # [m/s]
AIM = 2.0  # [s] for the batched 500-point sweep


def best(function: Callable[[], Any], repeats: int) -> tuple[float, Any]:
    """Best wall time [s] of ``repeats`` calls and the last result."""
    times, result = [], None
    for _ in range(repeats):
        start = time.perf_counter()
        result = function()
        times.append(time.perf_counter() - start)
    return min(times), result


def main(argv: list[str] | None = None) -> int:
    """Run both paths, print the table and write the report section when asked."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--points", type=int, default=500, help="speeds in the sweep")
    parser.add_argument("--repeats", type=int, default=3, help="timings of the batched path")
    parser.add_argument("--write", type=Path, help="write the section to this markdown file")
    args = parser.parse_args(argv)

    from flexflight import catalog
    from flexflight.analysis.stability.eigen_tracking import track
    from flexflight.analysis.stability.flutter import flutter_sweep
    from flexflight.assembly.system import build_system
    from flexflight.linearize import linearize, linearize_many
    from flexflight.trim import TrimCondition, trim, trim_many

    system = build_system(catalog.load("mAEWing1"))
    speeds = np.linspace(LOW, HIGH, args.points)
    conditions = [TrimCondition.level(v, ALTITUDE) for v in speeds]
    flutter_sweep(system, speeds[:20], ALTITUDE)  # warm-up (imports, caches)

    total, result = best(lambda: flutter_sweep(system, speeds, ALTITUDE), args.repeats)
    t_trim, trims = best(lambda: trim_many(system, conditions), args.repeats)
    t_lin, models = best(lambda: linearize_many(system, trims), args.repeats)
    t_eig, _ = best(lambda: np.linalg.eig(np.stack([m.A for m in models])), args.repeats)
    t_track, _ = best(lambda: track(models, speeds), args.repeats)

    start = time.perf_counter()
    naive = []
    for condition in conditions:
        lin = linearize(system, trim(system, condition), check=False)
        naive.append(np.linalg.eigvals(lin.A))
    t_naive = time.perf_counter() - start

    batched = np.sort_complex(np.linalg.eigvals(np.stack([m.A for m in models])))
    difference = float(np.max(np.abs(batched - np.sort_complex(np.array(naive)))))
    scale = float(np.max(np.abs(batched)))
    onsets = ", ".join(
        f"{o.mode} {o.type} at {o.speed:.3f} m/s, {o.frequency:.2f} rad/s" for o in result.onsets
    )
    rows = [
        ("batched: flutter_sweep end to end (tracking and refinement included)", total),
        ("batched stage: trim_many", t_trim),
        ("batched stage: linearize_many (A, B, C, D)", t_lin),
        ("batched stage: stacked numpy.linalg.eig", t_eig),
        ("batched stage: track (eig, MAC, assignment at every step)", t_track),
        ("naive loop: trim + linearize + eig, one point at a time", t_naive),
    ]
    lines = [
        "## Flutter sweep of Geri, 500 points (`bench/flutter_sweep.py`)",
        "",
        *machine_lines(),
        "",
        f"Speeds {LOW:g}–{HIGH:g} m/s, {args.points} points, {ALTITUDE:g} m, re-trimmed at "
        f"each point. Batched figures: best of {args.repeats}; naive loop: one run.",
        "",
        "| method | wall [s] | per point [ms] | speed-up vs naive loop |",
        "|---|---:|---:|---:|",
        *(
            f"| {name} | {t:.3f} | {1e3 * t / args.points:.2f} | {t_naive / t:.1f} |"
            for name, t in rows
        ),
        "",
        f"Aim for the batched sweep: under {AIM:g} s — "
        f"{'met' if total < AIM else 'not met'} ({total:.2f} s).",
        f"Largest difference of the eigenvalues of the two paths: {difference:.2e} 1/s "
        f"(largest |λ| {scale:.1f} 1/s).",
        f"Onsets found: {onsets}.",
        "The naive loop does less work than the batched sweep (no tracking, no refinement).",
        "Stage figures are separate best-of runs. One-minute load average during the run: "
        f"{os.getloadavg()[0]:.2f} (other work on the machine when above about 1).",
    ]
    report = "\n".join(lines)
    publish(report, args.write, "flutter-sweep")
    return 0


if __name__ == "__main__":
    sys.exit(main())
