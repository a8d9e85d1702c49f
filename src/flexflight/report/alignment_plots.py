"""Figures of modal alignment and mode cases (seed 000 Figs. 2, 11 and 12).

:func:`mac_heatmap` draws one annotated MAC matrix, :func:`mac_comparison`
the MAC of two mass cases before and after alignment side by side, and
:func:`case_overlay` the responses of all mode cases over each other, in
case order so that the highest case is drawn on top (as seed 000 draws
Figs. 11-12). Figures are drawn on their own Agg canvas, without pyplot;
save them with :func:`flexflight.report.plots.save_figure`.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib import colormaps
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.image import AxesImage
from numpy.typing import ArrayLike

from flexflight.analysis.response.alignment import Alignment
from flexflight.errors import ModelError
from flexflight.report.canvas import new_figure
from flexflight.simulate import TimeHistory
from flexflight.studies.seed000.mode_cases import CaseResponse


def _unit(signal: str, history: TimeHistory) -> str:
    for names in (history.output_names, history.input_names, history.state_names):
        if signal in names:
            return names.signals[names.index(signal)].unit
    raise ModelError(f"no signal {signal!r} in the case responses")


def _draw_mac(
    ax: Axes,
    mac: ArrayLike,
    rows: Sequence[str],
    columns: Sequence[str],
    *,
    boundary: int | None = None,
) -> AxesImage:
    """Heat map of ``mac`` on ``ax`` with each value written in its cell."""
    values = np.asarray(mac, dtype=float)
    if values.shape != (len(rows), len(columns)):
        raise ModelError(f"MAC of shape {values.shape} for {len(rows)} x {len(columns)} labels")
    image = ax.imshow(values, vmin=0.0, vmax=1.0, cmap="Blues", aspect="equal")
    for (i, j), value in np.ndenumerate(values):
        color = "white" if value > 0.6 else "black"
        ax.text(j, i, f"{value:.2f}", ha="center", va="center", fontsize=7, color=color)
    ax.set_xticks(range(len(columns)), columns, rotation=60, ha="right", fontsize=8)
    ax.set_yticks(range(len(rows)), rows, fontsize=8)
    if boundary:
        for line in (ax.axhline, ax.axvline):
            line(boundary - 0.5, color="tab:red", linewidth=1.5)
    return image


def mac_heatmap(
    mac: ArrayLike, rows: Sequence[str], columns: Sequence[str], *, title: str
) -> Figure:
    """One annotated MAC matrix.

    Parameters
    ----------
    mac
        MAC values in [0, 1], shape ``(len(rows), len(columns))``.
    rows, columns
        Mode labels.
    title
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure
        The heat map with a colour bar.
    """
    size = 1.6 + 0.5 * max(len(rows), len(columns))
    fig = new_figure(size + 1.2, size)
    ax = fig.subplots()
    image = _draw_mac(ax, mac, rows, columns)
    fig.colorbar(image, ax=ax, label="MAC [-]", shrink=0.8)
    fig.suptitle(title)
    return fig


def mac_comparison(alignment: Alignment, other: int = 1, *, title: str) -> Figure:
    """MAC of the reference against one other case before and after alignment (seed 000 Fig. 2).

    Parameters
    ----------
    alignment
        The result of :func:`flexflight.analysis.response.alignment.align`.
    other
        Which case (1 = the first other case; 0 is the reference).
    title
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure
        (a) original order, labelled with the original mode names; (b) the
        reference sequence, labelled ``refk = mode`` (a leading ``-`` marks a
        flipped sign), with a red line after the mass-case-independent part.
    """
    if not 1 <= other < len(alignment.cases):
        raise ModelError(
            f"case {other} is not an aligned other case (1..{len(alignment.cases) - 1})"
        )
    reference, case = alignment.aircraft[0], alignment.aircraft[other]
    ref_order, order = alignment.cases[0], alignment.cases[other]
    names = alignment.names

    def labels(modes: Sequence[str], new: Sequence[int], signs: Sequence[int]) -> list[str]:
        return [
            f"{names[k]} = {'-' if sign < 0 else ''}{modes[i]}"
            for k, (i, sign) in enumerate(zip(new, signs, strict=True))
        ]

    n = max(len(reference.mode_names), len(case.mode_names))
    size = 2.0 + 0.5 * n
    fig = new_figure(2 * size + 1.2, size + 0.6)
    before_ax, after_ax = fig.subplots(1, 2)
    _draw_mac(before_ax, alignment.mac_before[other - 1], reference.mode_names, case.mode_names)
    image = _draw_mac(
        after_ax,
        alignment.mac_after[other - 1],
        labels(reference.mode_names, ref_order.order, ref_order.signs),
        labels(case.mode_names, order.order, order.signs),
        boundary=alignment.n_independent,
    )
    before_ax.set_title("(a) original order", fontsize=10)
    after_ax.set_title(
        f"(b) reference sequence ({alignment.n_independent} mass-case-independent)", fontsize=10
    )
    for ax in (before_ax, after_ax):
        ax.set_ylabel(reference.name)
        ax.set_xlabel(case.name)
    fig.colorbar(image, ax=[before_ax, after_ax], label="MAC [-]", shrink=0.8)
    fig.suptitle(title)
    return fig


def case_overlay(
    responses: Sequence[CaseResponse], signals: Sequence[str], *, title: str
) -> Figure:
    """Responses of several mode cases overlaid, one axis per signal (seed 000 Figs. 11-12).

    Cases are drawn in the given order, so the last (highest) case lies on
    top where responses coincide, as in seed 000. A ``rigid`` case is drawn
    dashed black; the others take colours along a sequential map, dash-dotted
    where their frequencies are scaled (extended flexible).

    Parameters
    ----------
    responses
        From :func:`flexflight.studies.seed000.mode_cases.case_responses`.
    signals
        Output names to draw (e.g. ``["nz_acc_cb_fwd"]``).
    title
        Figure title (aircraft, condition, input).

    Returns
    -------
    matplotlib.figure.Figure
        One axis per signal over time [s], labelled with the signal's unit.
    """
    if not responses or not signals:
        raise ModelError("case_overlay needs at least one response and one signal")
    fig = new_figure(8.0, 1.0 + 2.4 * len(signals))
    axes = fig.subplots(len(signals), 1, squeeze=False, sharex=True).ravel()
    colours = iter(colormaps["viridis"](np.linspace(0.0, 0.9, len(responses))))
    styles = [
        {"color": "black", "linestyle": "--"}
        if r.name == "rigid"
        else {
            "color": next(colours),
            "linestyle": "-" if r.selection.frequency_scale == 1 else "-.",
        }
        for r in responses
    ]
    first = responses[0].history
    for ax, signal in zip(axes, signals, strict=True):
        for response, style in zip(responses, styles, strict=True):
            history = response.history
            ax.plot(history.times, history.signal(signal), label=response.name, lw=1.2, **style)
        ax.set_ylabel(f"{signal} [{_unit(signal, first)}]")
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("time [s]")
    axes[0].legend(loc="best", fontsize="small", ncol=2)
    fig.suptitle(title)
    return fig
