"""Seed 001 Fig. 3 done numerically: lower ω1 of the Waszak-Schmidt aircraft from 2 Hz to 1.4 Hz.

Run from the repository root: ``.venv/bin/python docs/examples/ws_first_mode.py``.
Each step scales only the first in-vacuo frequency (ModeSelection
``mode_scales={"mode1": s}``, s = 1 … 0.7), re-trims at 200.6 m/s and
1524 m, linearizes and tracks the eigenvalues from step to step by a
minimum-distance assignment. Writes docs/figures/ws_first_mode_* and prints
the table of docs/ws-first-mode.md.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import scipy.optimize
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from flexflight import catalog
from flexflight.analysis.response.frequency import frequency_responses
from flexflight.analysis.stability.modes import modes
from flexflight.assembly.options import ModeSelection
from flexflight.assembly.system import build_system
from flexflight.linearize import LinearModel, linearize
from flexflight.report.frequency_plots import bode_overlay
from flexflight.report.plots import save_figure
from flexflight.trim import TrimCondition, trim

FIGURES = Path(__file__).parents[1] / "figures"
AIRCRAFT = catalog.load("waszak-schmidt")
OMEGA1 = next(m.frequency for m in AIRCRAFT.elastic.modes if m.name == "mode1")  # [rad/s]
SCALES = np.linspace(1.0, 0.7, 31)  # 2.0 Hz → 1.4 Hz
TABLE = (1.0, 0.9, 0.8, 0.7)
LABELS = ("short period", "elastic mode1", "elastic mode2", "elastic mode3", "elastic mode4")


def model(scale: float) -> LinearModel:
    system = build_system(AIRCRAFT, modes=ModeSelection(mode_scales={"mode1": scale}))
    return linearize(system, trim(system, TrimCondition.level(200.6, 1524.0)))


def main() -> None:
    models = [model(s) for s in SCALES]
    start = modes(models[0])
    tracked = np.array([start.by_label(label).eigenvalue for label in LABELS])
    paths = [tracked]
    for lin in models[1:]:
        values = lin.eigenvalues()
        values = values[values.imag > 1e-6]  # one of each pair; neutral and real roots left out
        cost = np.abs(paths[-1][:, None] - values[None, :])
        _, columns = scipy.optimize.linear_sum_assignment(cost)
        paths.append(values[columns])
    path = np.array(paths)  # [scale, mode]

    print("| ω1 in vacuo | " + " | ".join(f"{label} ω [rad/s], ζ" for label in LABELS) + " |")
    print("|---|" + "---|" * len(LABELS))
    for s in TABLE:
        i = int(np.argmin(np.abs(SCALES - s)))
        cells = [f"{abs(v):.3f}, {-v.real / abs(v):.4f}" for v in path[i]]
        hz = OMEGA1 * s / (2 * np.pi)
        print(f"| {hz:.2f} Hz ({OMEGA1 * s:.2f} rad/s) | " + " | ".join(cells) + " |")
    print(
        "\nlabels at 1.4 Hz:", [(m.label, round(m.frequency, 3)) for m in modes(models[-1]).modes]
    )

    fig = Figure(figsize=(10.0, 5.0), layout="constrained")
    FigureCanvasAgg(fig)
    ax_all, ax_sp = fig.subplots(1, 2)
    for k, label in enumerate(LABELS):
        for ax in (ax_all, ax_sp):
            ax.plot(path[:, k].real, path[:, k].imag, "-", color=f"C{k}", label=label)
            ax.plot(path[0, k].real, path[0, k].imag, "o", color=f"C{k}", mfc="none")
            ax.plot(path[-1, k].real, path[-1, k].imag, "s", color=f"C{k}")
    ax_sp.set_xlim(-1.2, 0.0)
    ax_sp.set_ylim(0.0, 3.0)
    ax_sp.set_title("short-period zoom")
    ax_all.set_title("○ ω1 = 2 Hz, ■ ω1 = 1.4 Hz")
    for ax in (ax_all, ax_sp):
        ax.set_xlabel("real part σ [1/s]")
        ax.set_ylabel("imaginary part ω [rad/s]")
        ax.grid(True, alpha=0.3)
    ax_all.legend(fontsize="small")
    fig.suptitle("waszak-schmidt, 200.6 m/s, 1524 m: eigenvalues as ω1 is lowered")
    save_figure(fig, FIGURES / "ws_first_mode_eigenvalues")

    overlay = {
        f"ω1 = {OMEGA1 * s / (2 * np.pi):.2f} Hz": models[int(np.argmin(np.abs(SCALES - s)))]
        for s in TABLE
    }
    save_figure(
        bode_overlay(
            frequency_responses(
                overlay, "elevator", ["q", "nz_pilot"], np.logspace(-1.0, 2.0, 500)
            ),
            ["q", "nz_pilot"],
            title="waszak-schmidt, 200.6 m/s, 1524 m: lowering the first modal frequency",
        ),
        FIGURES / "ws_first_mode_bode",
    )


if __name__ == "__main__":
    main()
