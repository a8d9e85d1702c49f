"""Figures of frequency responses, reduced-model step responses and root loci.

Computation lives in :mod:`flexflight.analysis` (frequency, reduction,
root_locus); these functions only draw its results on new Agg figures (no
pyplot state). Save them with :func:`flexflight.report.plots.save_figure`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
from matplotlib.figure import Figure

from flexflight.analysis.response.frequency import FrequencyResponse
from flexflight.analysis.response.reduction import StepResponse
from flexflight.analysis.stability.root_locus import RootLocus
from flexflight.errors import ModelError
from flexflight.report.canvas import new_figure


def bode_overlay(
    responses: Mapping[str, FrequencyResponse],
    outputs: Sequence[str],
    *,
    title: str,
    band: tuple[float, float] | None = None,
) -> Figure:
    """Bode diagrams of several models, one column per output.

    Parameters
    ----------
    responses
        Frequency responses of one input by legend label (e.g. from
        :func:`flexflight.analysis.response.frequency.frequency_responses`), drawn against ω
        [rad/s] on a log axis.
    outputs
        Output names (``["q", "nz_pilot"]``).
    title
        Figure title (name the aircraft and the flight condition).
    band
        Optional (low, high) frequency band [rad/s] shaded in every axis
        (e.g. the band of a reduction comparison).

    Returns
    -------
    matplotlib.figure.Figure
        Row 0: magnitude [dB re 1 output unit per input unit]; row 1:
        unwrapped phase [deg]; axes in row-major order.
    """
    if not responses or not outputs:
        raise ModelError("bode_overlay needs at least one response and one output")
    if any(np.any(r.frequencies <= 0) for r in responses.values()):
        raise ModelError("bode frequencies must be positive [rad/s]: they are drawn on a log axis")
    fig = new_figure(4.0 + 4.0 * len(outputs), 6.0)
    axes = fig.subplots(2, len(outputs), squeeze=False, sharex=True)
    first = next(iter(responses.values()))
    ratio_of = {s.name: s.unit for s in first.outputs}
    input, input_unit = first.inputs.names[0], first.inputs.signals[0].unit
    omega = first.frequencies
    for column, output in enumerate(outputs):
        ax_mag, ax_phase = axes[0, column], axes[1, column]
        for label, response in responses.items():
            k = response.outputs.index(output)
            w = response.frequencies
            ax_mag.semilogx(w, response.magnitude_db()[k, 0], label=label)
            ax_phase.semilogx(w, response.phase_deg()[k, 0], label=label)
        ratio = f"{ratio_of[output]} per {input_unit}"
        ax_mag.set_ylabel(f"|{output}/{input}| [dB re 1 {ratio}]")
        ax_phase.set_ylabel(f"phase of {output}/{input} [deg]")
        ax_phase.set_xlabel("frequency ω [rad/s]")
        for ax in (ax_mag, ax_phase):
            ax.grid(True, which="both", alpha=0.3)
            ax.set_xlim(omega[0], omega[-1])
            if band is not None:
                ax.axvspan(*band, color="0.85", alpha=0.5, zorder=0)
    axes[0, 0].legend(loc="best", fontsize="small")
    fig.suptitle(title)
    return fig


def step_comparison(
    responses: Mapping[str, StepResponse], outputs: Sequence[str], *, title: str
) -> Figure:
    """Step responses of several models overlaid, one axis per output (seed 003 Fig. 16).

    Parameters
    ----------
    responses
        Step responses by legend label (e.g. rigid, residualized, full order),
        all of the same input and amplitude.
    outputs
        Output names, one axis each.
    title
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure
        Each output per unit step [output unit per input unit] against time [s];
        for a step of −1 rad elevator, q reads in rad/s per rad = deg/s per deg.
    """
    if not responses or not outputs:
        raise ModelError("step_comparison needs at least one response and one output")
    first = next(iter(responses.values()))
    fig = new_figure(8.0, 1.0 + 2.4 * len(outputs))
    axes = fig.subplots(len(outputs), 1, squeeze=False, sharex=True).ravel()
    for ax, output in zip(axes, outputs, strict=True):
        unit = first.outputs.signals[first.outputs.index(output)].unit
        for label, response in responses.items():
            ax.plot(response.times, response.of(output) / abs(response.amplitude), label=label)
        sign = "−" if first.amplitude < 0 else ""
        ax.set_ylabel(f"{output} per {sign}{first.input} [{unit} per {first.input_unit}]")
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("time [s]")
    axes[0].legend(loc="best", fontsize="small")
    fig.suptitle(title)
    return fig


def root_locus_figure(
    locus: RootLocus,
    *,
    title: str,
    marked_gains: Sequence[float] = (),
    branches: Sequence[int] | None = None,
    view: tuple[float, float, float, float] | None = None,
) -> Figure:
    """Root-locus branches with open-loop poles, gain marks and right-half-plane crossings.

    Parameters
    ----------
    locus
        The tracked locus.
    title
        Figure title (name the loop, the aircraft and the condition).
    marked_gains
        Gains [input unit / output unit] marked with a dot and its value on
        every drawn branch that travels more than 2 % of the largest |λ|
        (the nearest grid gain is used).
    branches
        Branch indices to draw; every branch when omitted.
    view
        (σ_min, σ_max, ω_min, ω_max) of the axes [1/s, rad/s]; automatic when omitted.

    Returns
    -------
    matplotlib.figure.Figure
        Real part σ [1/s] against imaginary part ω [rad/s]; × open-loop
        poles, ○ the end of each branch, ◆ crossings into the right half plane.
    """
    fig = new_figure(8.0, 6.0)
    ax = fig.subplots()
    chosen = range(locus.branches.shape[1]) if branches is None else branches
    marks = [int(np.argmin(np.abs(locus.gains - g))) for g in marked_gains]
    # gain labels only on branches that travel visibly (2 % of the largest |λ|)
    visible = 0.02 * max(1.0, float(np.max(np.abs(locus.branches))))
    for index, branch in enumerate(chosen):
        path = locus.branches[:, branch]
        color = f"C{index % 10}"
        ax.plot(path.real, path.imag, color=color, linewidth=1.2)
        ax.plot(path.real[0], path.imag[0], "x", color=color, markersize=8)
        ax.plot(path.real[-1], path.imag[-1], "o", color=color, mfc="none")
        if np.sum(np.abs(np.diff(path))) < visible:
            continue
        for i in marks:
            ax.plot(path.real[i], path.imag[i], ".", color="k", markersize=5)
            ax.annotate(
                f"k={locus.gains[i]:g}",
                (path.real[i], path.imag[i]),
                fontsize="x-small",
                xytext=(3, 3),
                textcoords="offset points",
            )
    for crossing in locus.crossings():
        if crossing.branch in chosen:
            ax.plot(0.0, crossing.eigenvalue.imag, "D", color="red", markersize=6)
            ax.annotate(
                f"k={crossing.gain:.3g}, ω={crossing.frequency:.3g} rad/s",
                (0.0, crossing.eigenvalue.imag),
                color="red",
                fontsize="small",
                xytext=(5, -12),
                textcoords="offset points",
            )
    ax.axhline(0.0, color="0.3", linewidth=0.6)
    ax.axvline(0.0, color="0.3", linewidth=0.6)
    if view is not None:
        ax.set_xlim(view[0], view[1])
        ax.set_ylim(view[2], view[3])
    ax.set_xlabel("real part σ [1/s]")
    ax.set_ylabel("imaginary part ω [rad/s]")
    ax.grid(True, alpha=0.3)
    ax.set_title(title)
    return fig
