"""NASTRAN decks read and solved by flexflight, against the same models entered natively.

* **beam**: a 200-grid cantilever (199 CBEAMs of the Goland wing's section along y, clamped
  at grid 1, 10 modes by EIGRL): reading the deck and solving its modes
  (``read_deck`` + ``solve_deck_modes``) against ``compose.fem.solve_modes`` on the same
  beam as a flexflight structure (one member, 200 nodes);
* **flutter**: the Goland wing deck with 10 × 50 = 500 CAERO1 boxes, 6 modes, 15 reduced
  frequencies and 19 speeds (``read_deck`` + ``solve_deck_flutter``) against the native path
  (``solve_modes``, ``straight_wing_panels``, ``generalized_forces``, ``panel_pk_analysis``)
  with the same mesh, k grid and speeds.

Times are the best of ``--repeats`` runs, wall clock and CPU time of the process (on a
shared, loaded machine the CPU time is the steadier figure), with single-threaded BLAS as in
``make test``. Usage::

    OPENBLAS_NUM_THREADS=1 .venv/bin/python bench/nastran.py [--repeats 3] \
        [--write docs/performance.md]
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
from report_sections import machine_lines, publish

from flexflight.analysis.stability.panel_flutter import panel_pk_analysis
from flexflight.compose.fem import solve_modes
from flexflight.compose.generalized_forces import generalized_forces, straight_wing_panels
from flexflight.compose.nastran_fem import solve_deck_modes
from flexflight.io.nastran.deck import read_deck
from flexflight.model.structure import BeamMember, BeamSection, Structure
from flexflight.workflows.nastran_flutter import solve_deck_flutter

SPAN, CHORD = 6.096, 1.8288
K_GRID = [0.0, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.8, 1.0, 1.5, 2.0, 3.0, 4.5, 6.0]
SPEEDS = np.linspace(100.0, 280.0, 19)
NSI = 8.64 - 35.71 * 0.18288**2


def best(function: Callable[[], Any], repeats: int) -> tuple[tuple[float, float], Any]:
    """Best wall and CPU times [s] of ``repeats`` calls and the last result."""
    times, result = [], None
    for _ in range(repeats):
        start, cpu = time.perf_counter(), time.process_time()
        result = function()
        times.append((time.perf_counter() - start, time.process_time() - cpu))
    return min(times), result


def goland_deck(folder: Path, grids: int, boxes: tuple[int, int] | None) -> Path:
    """The Goland wing with ``grids`` grids and, if given, (chordwise, spanwise) boxes."""
    n = grids - 1
    lines = ["SOL 145", "CEND", "SPC = 1", "METHOD = 10", "FMETHOD = 30", "BEGIN BULK",
             "PARAM,COUPMASS,1", "SPC1,1,123456,1", f"EIGRL,10,,,{6 if boxes else 10}",
             "MAT1,1,1.0+10,1.0+10",
             "PBEAM,1,1,1.0,1.0,9.77221-4,0.0,.987581-4,35.71", ",", f",,,,,{NSI!r},{NSI!r}",
             ",.18288,0.0,.18288,0.0"]  # fmt: skip
    lines += [f"GRID,{i + 1},,0.0,{SPAN * i / n!r},0.0" for i in range(grids)]
    lines += [f"CBEAM,{i + 1},1,{i + 1},{i + 2},1.0,0.0,0.0" for i in range(n)]
    if boxes:
        nc, ns = boxes
        le = -0.33 * CHORD
        ks = [f"{k}" for k in K_GRID]
        lines += [f"AERO,0,,{CHORD},1.225,1", f"CAERO1,1001,1,,{ns},{nc},,,1",
                  f",{le},0.,0.,{CHORD},{le},{SPAN},0.,{CHORD}", "PAERO1,1",
                  f"SET1,1,1,THRU,{grids}", f"SPLINE2,2001,1001,1001,{1000 + nc * ns},1",
                  "MKAERO1,0.0", "," + ",".join(ks[:8]), "MKAERO1,0.0", "," + ",".join(ks[8:]),
                  "FLFACT,1,1.0", "FLFACT,2,0.0", "FLFACT,3,100.,THRU,280.,19",
                  "FLUTTER,30,PK,1,2,3"]  # fmt: skip
    path = folder / f"goland_{grids}_{boxes}.bdf"
    path.write_text("\n".join([*lines, "ENDDATA"]) + "\n", encoding="utf-8")
    return path


def native_structure(grids: int) -> Structure:
    section = BeamSection(EA=1e10, GJ=0.987581e6, EI_flap=9.77221e6, EI_chord=1e10,
                          mass_per_length=35.71, torsional_inertia=8.64,
                          cg_offset=np.array([-0.18288, 0.0]))  # fmt: skip
    y = np.linspace(0.0, SPAN, grids)
    member = BeamMember("wing", tuple(f"wing_{i}" for i in range(grids)),
                        np.column_stack([np.zeros(grids), y, np.zeros(grids)]),
                        np.array([0.0, 0.0, -1.0]), (section,) * (grids - 1), "wing")  # fmt: skip
    return Structure("goland", (member,), clamped=("wing_0",))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--write", type=Path, default=None)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        beam = goland_deck(Path(folder), 200, None)
        wing = goland_deck(Path(folder), 17, (10, 50))
        structure = native_structure(200)
        t_deck, modes = best(lambda: solve_deck_modes(read_deck(beam)), args.repeats)
        t_native, solution = best(lambda: solve_modes(structure, None, 10), args.repeats)
        agree = float(np.max(np.abs(modes.basis.frequencies / solution.basis.frequencies - 1)))
        t_flutter, result = best(lambda: solve_deck_flutter(read_deck(wing)), 1)
        goland = native_structure(17)

        def native_flutter() -> Any:
            basis = solve_modes(goland, None, 6).basis
            mesh, spline = straight_wing_panels(basis, tuple(goland.members[0].node_names),
                                                CHORD, 0.33 * CHORD, 10, 50)  # fmt: skip
            forces = generalized_forces(mesh, spline, basis, np.array(K_GRID), CHORD / 2,
                                        symmetric=True)  # fmt: skip
            return panel_pk_analysis(basis, forces, 1.225, SPEEDS)

        t_native_flutter, reference = best(native_flutter, 1)
    deck_speed = result.onsets()[0]["speed"]
    native_speed = reference.flutter.speed
    rows = [
        "| case | deck (read + solve): wall, CPU [s] | native: wall, CPU [s] | ratio (CPU) | "
        "agreement |",
        "|---|---|---|---|---|",
        f"| 200-grid beam, 10 modes | {t_deck[0]:.3f}, {t_deck[1]:.3f} | {t_native[0]:.3f}, "
        f"{t_native[1]:.3f} | {t_deck[1] / t_native[1]:.2f} | frequencies within {agree:.1e} |",
        f"| Goland flutter, 500 boxes, 6 modes, 19 speeds | {t_flutter[0]:.2f}, "
        f"{t_flutter[1]:.2f} | {t_native_flutter[0]:.2f}, {t_native_flutter[1]:.2f} | "
        f"{t_flutter[1] / t_native_flutter[1]:.2f} | {deck_speed:.3f} vs {native_speed:.3f} m/s |",
    ]
    threads = os.environ.get("OPENBLAS_NUM_THREADS", "unset")
    body = "\n".join(["## NASTRAN decks (bench/nastran.py)", "", *machine_lines(),
                      f"- OPENBLAS_NUM_THREADS={threads}; the machine is shared (other jobs "
                      "running), so wall times exceed CPU times", "",
                      "Aims of issue 17: the beam under 2 s, the 500-box flutter under 30 s. "
                      "The flutter time is almost all panelaero's doublet-lattice kernel "
                      "(calc_Qjjs: 99 % under cProfile) at the 14 nonzero MKAERO k, the same "
                      "in both paths.", "", *rows])  # fmt: skip
    publish(body, args.write, "nastran")


if __name__ == "__main__":
    main()
