"""Panel aerodynamics of the regional jet (issue 13, item 8): influence matrices, the Q(ik)
set and a 200-point p-k sweep, each against a baseline run in the same process.

* **VLM AIC assembly**: panelaero's vectorized horseshoe kernel (what
  :func:`flexflight.compose.panel_aero.steady_aic` calls) against a plain Python loop over
  the pairs of panels with the same formulas (Katz & Plotkin §10.4, as panelaero writes
  them), run on the first ``--loop-rows`` receiving panels and scaled to all; the two are
  checked equal to 1e-9 on those rows;
* **Q(ik) set**: the doublet-lattice generalized forces of the 14 elastic modes of
  ``regional-jet-vlm`` refined to about 1,100 panels (8 chordwise, 4 spanwise per node
  interval) at 20 reduced frequencies (:func:`~flexflight.compose.aircraft_unsteady.
  aircraft_generalized_forces`), cold in one process (the baseline), cold with the
  reduced frequencies shared out over a pool of one process per core, then again with the
  AIC cache (:class:`~flexflight.compose.aic_cache.AicCache`, a temporary folder) warm, with
  a cProfile of one matrix;
* **p-k sweep**: 200 speeds of the Goland wing's doublet-lattice p-k (Q(ik) interpolated in
  k, :func:`~flexflight.analysis.stability.panel_flutter.panel_pk_analysis`) against the same
  p-k loop with Theodorsen's analytic strip forces (:func:`~flexflight.analysis.stability.
  clamped_wing.pk_analysis`) on the same speeds.

Timings depend on the machine and its load; nothing asserts them. Usage::

    .venv/bin/python bench/panel_aic.py [--loop-rows 120] [--write docs/performance.md]
"""

from __future__ import annotations

import argparse
import cProfile
import math
import os
import pstats
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
from report_sections import machine_lines, publish

from flexflight import catalog
from flexflight.analysis.stability.clamped_wing import pk_analysis
from flexflight.analysis.stability.panel_flutter import panel_pk_analysis, reduced_frequency_grid
from flexflight.compose.aic_cache import AicCache
from flexflight.compose.aircraft import composed_basis
from flexflight.compose.aircraft_unsteady import aircraft_generalized_forces
from flexflight.compose.fem import solve_modes
from flexflight.compose.generalized_forces import generalized_forces, straight_wing_panels
from flexflight.compose.panel_aero import _aerogrid, _panelaero, harmonic_aic
from flexflight.compose.surface_panels import surface_panels
from flexflight.io.composition_file import load_composition
from flexflight.model.composition import PanelOptions
from flexflight.model.lifting_surface import LiftingSurface

K_GRID = np.concatenate([[0.0], np.geomspace(0.01, 1.5, 19)])  # 20 reduced frequencies
PANELS = PanelOptions(mach=0.75, chordwise=8, spanwise_per_interval=4)
AIMS = {"q_set": 30.0, "pk": 5.0}  # [s], issue 13


def _induced(p0: np.ndarray, p1: np.ndarray, p3: np.ndarray, normal: np.ndarray) -> float:
    """Normal (y, z) velocity at ``p0`` of a unit horseshoe on p1-p3 with legs to x = +∞,
    one pair of points at a time (the plain loop); x already divided by β."""
    eps = 10e-6
    r1, r2 = p0 - p1, p0 - p3
    cross = np.array([r1[1] * r2[2] - r1[2] * r2[1], -r1[0] * r2[2] + r1[2] * r2[0],
                      r1[0] * r2[1] - r1[1] * r2[0]])  # fmt: skip
    size = math.sqrt(cross @ cross)
    n1, n2 = math.sqrt(r1 @ r1), math.sqrt(r2 @ r2)
    total = 0.0
    if n1 >= eps and n2 >= eps and size >= eps:
        r0 = p3 - p1
        base = (r0 @ r1 / n1 - r0 @ r2 / n2) / (4.0 * math.pi * size**2)
        total += (cross[2] * normal[2] + cross[1] * normal[1]) * base
    d2 = math.hypot(r1[1], r1[2])
    if n1 >= eps and d2 >= eps:
        base = -(1.0 - (-r1[0] / n1)) / (4.0 * math.pi * d2)
        total += (r1[1] / d2 * normal[2] + (-r1[2] / d2) * normal[1]) * base
    d3 = math.hypot(r2[1], r2[2])
    if n2 >= eps and d3 >= eps:
        base = -((r2[0] / n2) + 1.0) / (4.0 * math.pi * d3)
        total += (-r2[1] / d3 * normal[2] + (r2[2] / d3) * normal[1]) * base
    return total


def vlm_assembly(mesh, mach: float, rows: int) -> dict[str, float]:  # type: ignore[no-untyped-def]
    """panelaero's D matrix against the plain pair loop on the first ``rows`` rows."""
    vlm, _ = _panelaero()
    grid = _aerogrid(mesh)
    start = time.perf_counter()
    d1, d2, d3 = vlm.calc_induced_velocities({k: np.copy(v) for k, v in grid.items()}, mach)
    vectorized = time.perf_counter() - start
    beta = math.sqrt(1.0 - mach**2)
    scale = np.array([1.0 / beta, 1.0, 1.0])
    p0, p1, p3 = grid["offset_j"] * scale, grid["offset_P1"] * scale, grid["offset_P3"] * scale
    n = mesh.n_panels
    start = time.perf_counter()
    loop = np.array(
        [[_induced(p0[j], p1[i], p3[i], grid["N"][j]) for i in range(n)] for j in range(rows)]
    )
    looped = (time.perf_counter() - start) * n / rows
    reference = (d1 + d2 + d3)[:rows]
    error = float(np.abs(loop - reference).max() / np.abs(reference).max())
    if error > 1e-9:
        raise SystemExit(f"plain loop and panelaero differ by {error:.3g}")
    return {"vectorized": vectorized, "loop": looped, "error": error}


def _regional_jet() -> tuple[object, object]:  # (Composition, PanelMesh)
    structures = catalog.structure_path("regional-jet").parent
    composition = replace(
        load_composition(structures / "regional-jet-vlm.composition.yaml"), panels=PANELS
    )
    _, basis = composed_basis(composition, "reference")
    return composition, surface_panels(basis, composition.surfaces, PANELS).mesh


def q_set(folder: Path) -> dict[str, float]:
    """The regional jet's Q(ik) set: one process (the baseline), a pool over the reduced
    frequencies (one worker per core, equal to the baseline exactly), and the AIC cache warm;
    wall seconds, the CPU seconds of the one-process run, and the load average before each
    cold run (the pool's workers are children of the forkserver, not of this process, so
    their CPU is not counted here)."""
    composition, mesh = _regional_jet()
    cache = AicCache(folder)
    result: dict[str, float] = {"panels": mesh.n_panels}
    start, cpu, result["load_serial"] = time.perf_counter(), time.process_time(), os.getloadavg()[0]
    serial = aircraft_generalized_forces(composition, "reference", K_GRID, workers=1)
    result["serial"], result["serial_cpu"] = time.perf_counter() - start, time.process_time() - cpu
    result["load_pool"] = os.getloadavg()[0]
    start = time.perf_counter()
    pooled = aircraft_generalized_forces(composition, "reference", K_GRID, cache)
    result["pool"] = time.perf_counter() - start
    start = time.perf_counter()
    warm = aircraft_generalized_forces(composition, "reference", K_GRID, cache)
    result["warm"] = time.perf_counter() - start
    if not np.array_equal(serial.matrices, pooled.matrices):
        raise SystemExit("the pooled Q(ik) differs from the one-process one")
    if not np.array_equal(pooled.matrices, warm.matrices):
        raise SystemExit("the cached Q(ik) differs from the computed one")
    result["modes"] = len(serial.mode_names)
    result["cache_mb"] = sum(p.stat().st_size for p in folder.iterdir()) / 1e6
    return result


def kernel_profile(mesh) -> list[tuple[str, float]]:  # type: ignore[no-untyped-def]
    """Own CPU seconds of the five largest functions, then the total, of one doublet-lattice
    matrix at k = 0.3 in this process, by cProfile with the process-time clock (CPU seconds:
    on a loaded machine wall seconds would mostly measure the other processes)."""
    profile = cProfile.Profile(time.process_time)
    profile.enable()
    harmonic_aic(mesh, [0.3], 0.5 * 3.532, PANELS.mach, workers=1)
    profile.disable()
    stats = pstats.Stats(profile)
    rows = sorted(stats.stats.items(), key=lambda item: -item[1][2])  # type: ignore[attr-defined]
    top = [(f"{Path(key[0]).parent.name}/{Path(key[0]).name}:{key[2]}", value[2])
           for key, value in rows[:5]]  # fmt: skip
    return [*top, ("total", stats.total_tt)]  # type: ignore[attr-defined]


def pk_sweep(points: int) -> dict[str, float]:
    """Goland wing: doublet-lattice p-k against Theodorsen strip p-k, ``points`` speeds."""
    structure = catalog.load_structure("goland-wing")
    basis = solve_modes(structure, None, 6).basis
    nodes = tuple(structure.members[0].node_names)
    chord, offset = 1.8288, (0.33 - 0.25) * 1.8288
    speeds = np.linspace(60.0, 280.0, points)
    mesh, spline = straight_wing_panels(basis, nodes, chord, offset + 0.25 * chord, 6, 16)
    grid = reduced_frequency_grid(basis, 0.5 * chord, float(speeds[0]))
    forces = generalized_forces(mesh, spline, basis, grid, 0.5 * chord, symmetric=True)
    start = time.perf_counter()
    panel = panel_pk_analysis(basis, forces, 1.225, speeds)
    dlm = time.perf_counter() - start
    surface = LiftingSurface("wing", nodes, np.full(len(nodes), chord), np.full(len(nodes), offset))
    start = time.perf_counter()
    pk_analysis(basis, [surface], 1.225, speeds)
    strip = time.perf_counter() - start
    flutter = panel.flutter.speed if panel.flutter is not None else float("nan")
    return {"dlm": dlm, "strip": strip, "flutter": flutter}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--loop-rows", type=int, default=120)
    parser.add_argument("--points", type=int, default=200)
    parser.add_argument("--write", type=Path)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        q = q_set(Path(folder))
    _, mesh = _regional_jet()
    profile = kernel_profile(mesh)
    vlm = vlm_assembly(mesh, PANELS.mach, args.loop_rows)
    pk = pk_sweep(args.points)
    cores = len(os.sched_getaffinity(0))
    kernel = profile[-1][1]
    per_k = q["serial_cpu"] / np.count_nonzero(K_GRID)
    lines = [
        "## Panel aerodynamics (issue 13)",
        "",
        *machine_lines(),
        f"- Load average (1 min) before the one-process Q(ik) set {q['load_serial']:.1f}, "
        f"before the pooled one {q['load_pool']:.1f}",
        "",
        f"Regional jet `regional-jet-vlm`, {q['panels']} panels (8 chordwise, 4 spanwise per "
        f"node interval), Mach {PANELS.mach}, {q['modes']} elastic modes, {K_GRID.size} "
        "reduced frequencies:",
        "",
        "| step | time | baseline | ratio |",
        "|---|---|---|---|",
        f"| VLM AIC assembly (panelaero, vectorized) | {vlm['vectorized']:.3f} s | plain pair "
        f"loop {vlm['loop']:.1f} s (from {args.loop_rows} rows, scaled) | "
        f"{vlm['loop'] / vlm['vectorized']:.0f}× |",
        f"| Q(ik) set, cold, one process | {q['serial']:.1f} s ({q['serial_cpu']:.1f} s CPU) | "
        f"aim {AIMS['q_set']:.0f} s | {q['serial'] / AIMS['q_set']:.2f} of the aim |",
        f"| Q(ik) set, cold, pool of {cores} over the frequencies | {q['pool']:.1f} s "
        f"| one process {q['serial']:.1f} s | "
        f"{q['serial'] / q['pool']:.2f}× |",
        f"| Q(ik) set, AIC cache warm ({q['cache_mb']:.0f} MB on disk) | {q['warm']:.2f} s | "
        f"cold, one process {q['serial']:.1f} s | {q['serial'] / q['warm']:.0f}× |",
        f"| Goland DLM p-k, {args.points} speeds (flutter {pk['flutter']:.1f} m/s) | "
        f"{pk['dlm']:.1f} s | Theodorsen strip p-k {pk['strip']:.1f} s | "
        f"{pk['dlm'] / pk['strip']:.2f} |",
        "",
        f"The plain loop equals panelaero's matrix to {vlm['error']:.1e} (relative) on the rows "
        "it ran; the pooled and cached Q(ik) equal the one-process set exactly. The p-k aim "
        "is 5 s.",
        "",
        f"The one-process set took {q['serial_cpu']:.1f} CPU s ({per_k:.1f} s per non-zero "
        f"reduced frequency) and got {q['serial_cpu'] / q['serial']:.0%} of a core at a load "
        f"average of {q['load_serial']:.1f} on {cores} cores. The 30 s aim needs those CPU "
        f"seconds spread over at least {math.ceil(q['serial_cpu'] / AIMS['q_set'])} idle cores "
        "(the pool takes one process per core), which this machine does not have.",
        "",
        f"Profile of one doublet-lattice matrix (k = 0.3, one process, cProfile on the CPU "
        f"clock, {kernel:.1f} CPU s in all; own CPU seconds of the five largest functions):",
        "",
        "| function | s |",
        "|---|---|",
        *(f"| `{name}` | {seconds:.2f} |" for name, seconds in profile[:-1]),
    ]
    text = "\n".join(lines)
    publish(text, args.write, "panel-aic")


if __name__ == "__main__":
    main()
