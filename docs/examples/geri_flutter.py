"""Flutter sweeps of Geri (mAEWing1) for docs/flutter.md: figures and the onset tables.

Sweeps 15–40 m/s (251 points) at 305 m, re-trimmed at every speed, with the
shipped mode-2 damping ζ2 = 0.045 and with ζ2 = 0.02, plus the flutter
boundary over altitude, and writes ``docs/figures/geri_vg``, ``geri_vf``,
``geri_locus`` (ζ2 = 0.045) and ``geri_zeta2_002_vg`` (ζ2 = 0.02), PNG and
SVG. Prints the Markdown tables of the page. Usage::

    .venv/bin/python docs/examples/geri_flutter.py [FIGURE_FOLDER]
"""

from __future__ import annotations

import dataclasses
import sys
from pathlib import Path

import numpy as np

from flexflight import catalog
from flexflight.analysis.stability.flutter import FlutterResult, flutter_boundary, flutter_sweep
from flexflight.assembly.system import build_system
from flexflight.model.aircraft import Aircraft
from flexflight.report.flutter_plots import save_flutter_figures, vg_figure
from flexflight.report.plots import save_figure

KNOT = 1852.0 / 3600.0  # [m/s]
ALTITUDE = 305.0  # [m]
SPEEDS = np.linspace(15.0, 40.0, 251)  # [m/s]
ALTITUDES = (0.0, 305.0, 1000.0, 2000.0)  # [m]


def with_mode2_damping(zeta: float) -> Aircraft:
    """Geri with the damping ratio of elastic mode 2 set to ``zeta``."""
    geri = catalog.load("mAEWing1")
    modes = tuple(
        dataclasses.replace(m, damping=zeta) if m.name == "mode2" else m for m in geri.elastic.modes
    )
    return dataclasses.replace(geri, elastic=dataclasses.replace(geri.elastic, modes=modes))


def onset_rows(zeta: float, result: FlutterResult) -> list[str]:
    """Markdown rows of every crossing of ``result``."""
    return [
        f"| {zeta:g} | {o.mode} | {o.type} | {o.direction} | {o.speed:.3f} | "
        f"{o.speed / KNOT:.2f} | {o.frequency:.2f} |"
        for o in result.crossings
    ]


def main(folder: str = "docs/figures") -> None:
    """Run the sweeps, write the figures and print the tables."""
    results = {
        z: flutter_sweep(build_system(with_mode2_damping(z)), SPEEDS, ALTITUDE)
        for z in (0.045, 0.02)
    }
    save_flutter_figures(results[0.045], Path(folder) / "geri")
    save_figure(
        vg_figure(results[0.02], title="V-g: mAEWing1, 305 m, mode-2 damping 0.02"),
        Path(folder) / "geri_zeta2_002_vg",
    )
    print("| ζ2 | branch | type | direction | speed [m/s] | speed [kt] | frequency [rad/s] |")
    print("|---:|---|---|---|---:|---:|---:|")
    for zeta, result in results.items():
        print("\n".join(onset_rows(zeta, result)))
    print()
    system = build_system(catalog.load("mAEWing1"))
    print("| altitude [m] | BFF speed [m/s] | BFF frequency [rad/s] | mode-2 speed [m/s] |")
    print("|---:|---:|---:|---:|")
    bff = flutter_boundary(system, ALTITUDES, np.linspace(25.0, 38.0, 131))
    second = flutter_boundary(system, ALTITUDES, np.linspace(25.0, 38.0, 131), mode="elastic mode2")
    for h, v, f, v2 in zip(ALTITUDES, bff.speeds, bff.frequencies, second.speeds, strict=True):
        print(f"| {h:g} | {v:.3f} | {f:.2f} | {v2:.3f} |")


if __name__ == "__main__":
    main(*sys.argv[1:])
