"""Figures of results: time histories, Bode diagrams and s-plane eigenvalue maps.

Every function takes result objects (:class:`~flexflight.simulate.TimeHistory`,
:class:`~flexflight.linearize.LinearModel`) and returns a new
:class:`matplotlib.figure.Figure` drawn on an Agg canvas. Nothing here goes
through :mod:`matplotlib.pyplot`: no global figure registry, no GUI backend,
no state left behind. :func:`save_figure` writes PNG and SVG atomically.

Values are plotted in the SI units of the signals (rad, rad/s, load factor);
frequencies in rad/s.
"""

from __future__ import annotations

import functools
import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from flexflight.analysis.response.frequency import FrequencyResponse
from flexflight.errors import ModelError
from flexflight.io.results import atomic_write_all
from flexflight.linearize import LinearModel
from flexflight.model.signals import SignalSet
from flexflight.report.canvas import stacked_axes
from flexflight.report.frequency_plots import bode_overlay
from flexflight.simulate import TimeHistory

FIGURE_FORMATS = ("png", "svg")
"""Formats written by :func:`save_figure`, in order."""

_DPI = 150
_DAMPING_GUIDES = (0.05, 0.1, 0.2, 0.4, 0.7, 0.9)
_MARKERS = ("o", "s", "D", "^", "v", "p", "h")


def _unit(signal: str, *sets: SignalSet) -> str:
    """Unit of ``signal`` from the first set that holds it; ``"?"`` when none does."""
    for signals in sets:
        if signal in signals:
            return signals.signals[signals.index(signal)].unit
    return "?"


def time_histories(
    histories: Mapping[str, TimeHistory], signals: Sequence[str], *, title: str
) -> Figure:
    """Overlay several runs, one axis per signal, over a shared time axis.

    Parameters
    ----------
    histories
        Runs by legend label (e.g. ``{"rigid": th_r, "dynamic": th_d}``); run 0
        of each is drawn.
    signals
        Output, input or state names (``"q"``, ``"nz_pilot"``); each axis is
        labelled with the signal's unit from the first history.
    title
        Figure title (name the aircraft and the flight condition).

    Returns
    -------
    matplotlib.figure.Figure
        The figure; save it with :func:`save_figure`.
    """
    if not histories or not signals:
        raise ModelError("time_histories needs at least one history and one signal")
    first = next(iter(histories.values()))
    fig, axes = stacked_axes(len(signals), height=1.0 + 2.2 * len(signals))
    for ax, signal in zip(axes, signals, strict=True):
        unit = _unit(signal, first.output_names, first.input_names, first.state_names)
        for label, history in histories.items():
            ax.plot(history.times, history.signal(signal), label=label, linewidth=1.2)
        ax.set_ylabel(f"{signal} [{unit}]")
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("time [s]")
    axes[0].legend(loc="best", fontsize="small")
    fig.suptitle(title)
    return fig


def bode(
    responses: Mapping[str, FrequencyResponse],
    output: str,
    *,
    title: str,
) -> Figure:
    """Bode diagram of one input-output pair for several models.

    This is :func:`flexflight.report.frequency_plots.bode_overlay` with one output.

    Parameters
    ----------
    responses
        Frequency responses of one input by legend label (e.g. from
        :func:`flexflight.analysis.response.frequency.frequency_responses`).
    output
        Output name (e.g. ``"q"``).
    title
        Figure title (name the aircraft and the flight condition).

    Returns
    -------
    matplotlib.figure.Figure
        Magnitude [dB re 1 output unit per input unit] above, unwrapped phase
        [deg] below.
    """
    return bode_overlay(responses, [output], title=title)


def eigenvalue_map(
    models: Mapping[str, LinearModel], *, title: str, frequency_limit: float | None = None
) -> Figure:
    """s-plane map of the eigenvalues of several models with damping and frequency guides.

    Dashed rays are lines of constant damping ratio ζ, dotted arcs lines of
    constant natural frequency ω_n, both labelled. Markers are hollow and of
    decreasing size so that coinciding eigenvalues of several models stay
    visible.

    Parameters
    ----------
    models
        Linear models by legend label.
    title
        Figure title (name the aircraft and the flight condition).
    frequency_limit
        When given, only eigenvalues with ω_n ≤ this value [rad/s] are drawn
        (to see the rigid-body modes beside fast elastic modes).

    Returns
    -------
    matplotlib.figure.Figure
        Real part σ [1/s] against imaginary part ω_d [rad/s].
    """
    fig, (ax,) = stacked_axes(1, height=6.0)
    shown = []
    for index, (label, model) in enumerate(models.items()):
        values = model.eigenvalues()
        if frequency_limit is not None:
            values = values[np.abs(values) <= frequency_limit]
        shown.append(values)
        color = f"C{index}"
        ax.scatter(
            values.real,
            values.imag,
            s=90.0 / (1.0 + 0.6 * index),
            marker=_MARKERS[index % len(_MARKERS)],
            facecolors="none",
            edgecolors=color,
            linewidths=1.3,
            label=label,
            zorder=3,
        )
    every = np.concatenate(shown) if shown else np.zeros(0, complex)
    top = 1.1 * float(np.max(np.abs(every.imag), initial=0.0))
    left = 1.1 * float(np.min(every.real, initial=0.0))
    top = max(top, 0.5 * abs(left), 1e-3)
    left = min(left, -0.1 * top)
    right = max(1.1 * float(np.max(every.real, initial=0.0)), 0.05 * abs(left))
    _guides(ax, left, top)
    ax.set_xlim(left, right)
    ax.set_ylim(-top, top)
    ax.axhline(0.0, color="0.3", linewidth=0.6)
    ax.axvline(0.0, color="0.3", linewidth=0.6)
    ax.set_xlabel("real part σ [1/s]")
    ax.set_ylabel("imaginary part ω_d [rad/s]")
    fig.legend(loc="outside lower center", ncols=max(len(models), 1), fontsize="small")
    ax.set_title(title)
    return fig


def _guides(ax: Axes, left: float, top: float) -> None:
    """Constant-damping rays and constant-frequency arcs across a view.

    Parameters
    ----------
    ax
        The axes.
    left, top
        Left edge σ (< 0) [1/s] and upper edge ω_d (> 0) [rad/s] of the view.
    """
    style: dict[str, Any] = {"color": "0.6", "linewidth": 0.7, "zorder": 1}
    text: dict[str, Any] = {"fontsize": "x-small", "color": "0.35"}
    reach = 2.0 * float(np.hypot(left, top))
    labelled = np.inf  # σ of the last ζ label, to skip labels that would overlap
    for zeta in _DAMPING_GUIDES:
        direction = np.array([-zeta, np.sqrt(1.0 - zeta**2)])
        ax.plot([0.0, reach * direction[0]], [0.0, reach * direction[1]], "--", **style)
        ax.plot([0.0, reach * direction[0]], [0.0, -reach * direction[1]], "--", **style)
        # label where the upper ray leaves the view
        t = min(0.97 * top / direction[1], 0.97 * left / direction[0])
        if abs(t * direction[0] - labelled) > 0.06 * abs(left):
            labelled = t * direction[0]
            ax.annotate(f"ζ={zeta:g}", (labelled, t * direction[1]), ha="left", **text)
    angle = np.linspace(np.pi / 2, 3 * np.pi / 2, 181)
    for omega_n in _nice_levels(max(top, abs(left))):
        ax.plot(omega_n * np.cos(angle), omega_n * np.sin(angle), ":", **style)
        # label on the imaginary axis, or where the arc leaves the view at the top
        height = min(omega_n, 0.9 * top)
        sigma = -float(np.sqrt(omega_n**2 - height**2))
        if sigma > left:
            ax.annotate(f"{omega_n:g} rad/s ", (sigma, height), va="bottom", ha="right", **text)


def _nice_levels(radius: float) -> list[float]:
    """Up to five round natural frequencies [rad/s] below ``radius``, evenly spaced."""
    step = 10.0 ** np.floor(np.log10(radius / 4.0))
    for factor in (1.0, 2.0, 5.0, 10.0):
        if radius / (factor * step) <= 5.0:
            step *= factor
            break
    return [float(v) for v in np.arange(step, radius, step)]


def save_figure(fig: Figure, path_without_suffix: str | os.PathLike[str]) -> list[Path]:
    """Write ``fig`` as PNG and SVG beside each other, atomically.

    Both files are first rendered to temporary files in the target folder and
    then renamed into place; if rendering fails, the temporary files are
    removed and existing files are untouched.

    Parameters
    ----------
    fig
        The figure.
    path_without_suffix
        Target path without suffix (``out/ws_pitch_rate``); folders are created.

    Returns
    -------
    list of pathlib.Path
        The written files, PNG first.
    """
    stem = Path(path_without_suffix)
    targets = [stem.with_name(f"{stem.name}.{fmt}") for fmt in FIGURE_FORMATS]
    return atomic_write_all(
        {
            target: functools.partial(_render, fig, fmt)
            for fmt, target in zip(FIGURE_FORMATS, targets, strict=True)
        }
    )


def _render(fig: Figure, fmt: str, path: Path) -> None:
    fig.savefig(path, format=fmt, dpi=_DPI)
