"""Figures of result files and of labelled modes."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import xarray as xr
from matplotlib.figure import Figure

from flexflight.analysis.stability.modes import ModalResult
from flexflight.report.canvas import new_figure


def dataset_figure(dataset: xr.Dataset, signals: Sequence[str], *, title: str = "") -> Figure:
    """One axis per signal over time, every run overlaid, labelled with its unit."""
    fig = new_figure(8.0, 2.2 * len(signals) + 0.6)
    axes = fig.subplots(len(signals), 1, squeeze=False, sharex=True).ravel()
    for axis, name in zip(axes, signals, strict=True):
        variable = dataset[name]
        runs = variable["run"].values if "run" in variable.dims else [None]
        for run in runs:
            values = variable.sel(run=run) if run is not None else variable
            label = None if run is None or len(runs) == 1 else f"run {run}"
            axis.plot(dataset["time"], values, lw=1.2, label=label)
        axis.set_ylabel(f"{name} [{variable.attrs.get('units', '-')}]")
        axis.grid(True, alpha=0.3)
    axes[-1].set_xlabel("time [s]")
    if title:
        fig.suptitle(title)
    return fig


def mode_shapes(
    result: ModalResult, labels: Sequence[str], *, threshold: float = 0.02, title: str = ""
) -> Figure:
    """Eigenvector magnitude and phase per state for each labelled mode (seed 003 Figs. 12-13).

    States whose normalized magnitude stays below ``threshold`` in every
    shown mode are left out; velocities are per reference speed (see
    :attr:`flexflight.analysis.stability.modes.Mode.shape`).
    """
    chosen = [result.by_label(label) for label in labels]
    names = [n for n in chosen[0].shape if max(abs(mode.shape[n]) for mode in chosen) >= threshold]
    fig = new_figure(max(8.0, 0.45 * len(names) + 2.0), 4.6)
    magnitude, phase = fig.subplots(2, 1, sharex=True)
    x = np.arange(len(names))
    width = 0.8 / len(chosen)
    for i, mode in enumerate(chosen):
        values = np.array([mode.shape[n] for n in names])
        offset = (i - (len(chosen) - 1) / 2) * width
        text = f"{mode.label} ({mode.frequency:.3g} rad/s, ζ {mode.damping:.3f})"
        magnitude.bar(x + offset, np.abs(values), width, label=text)
        phase.bar(x + offset, np.degrees(np.angle(values)), width)
    magnitude.set_ylabel("|normalized eigenvector|")
    magnitude.legend(fontsize=8)
    phase.set_ylabel("phase [deg]")
    phase.set_ylim(-180, 180)
    phase.set_yticks([-180, -90, 0, 90, 180])
    phase.set_xticks(x, names, rotation=60, ha="right", fontsize=8)
    for axis in (magnitude, phase):
        axis.grid(True, axis="y", alpha=0.3)
    if title:
        fig.suptitle(title)
    return fig
