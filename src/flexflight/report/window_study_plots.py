"""Figures of the simulated seed 002 campaign: the FFT-window study and responses vs truth.

:func:`window_study_figure` is the analogue of seed 002 Fig. 7 (Theodore et al., AIAA
2008-6894): the Dutch-roll damping and frequency identified with each window length, in % of
the longest window, with the 11/(ζω) rule of eq. 2 marked and, optionally, the paper's Table 3
beside ours. :func:`response_versus_truth` draws estimated frequency responses with their
coherence over the exact responses of the truth model. Agg canvases only.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.figure import Figure
from numpy.typing import NDArray

from flexflight.identify.frequency_domain.frequency_response import EstimatedFrequencyResponse
from flexflight.report.canvas import new_figure, stacked_axes
from flexflight.studies.seed002.campaign import WindowStudyRow

FloatArray = NDArray[np.float64]

SEED002_TABLE3 = (
    (50.0, 12.6, 0.71),
    (60.0, 8.6, 0.34),
    (70.0, 6.8, 0.16),
    (80.0, 4.8, 0.29),
    (90.0, 3.7, -0.03),
    (100.0, 2.9, 0.14),
    (110.0, 1.1, -0.04),
    (120.0, 0.8, -0.03),
    (130.0, -0.3, -0.06),
    (140.0, 0.0, 0.0),
)
"""Seed 002 Table 3: (window [s], Dutch-roll ζ [% of 140 s], ω [% of 140 s])."""


def window_study_figure(
    rows: Sequence[WindowStudyRow],
    window_rule: float,
    *,
    title: str,
    paper: Sequence[tuple[float, float, float]] | None = SEED002_TABLE3,
) -> Figure:
    """Seed 002 Fig. 7 analogue: % ζ and % ω against window length.

    Parameters
    ----------
    rows
        Result of :func:`flexflight.studies.seed002.campaign.window_study`.
    window_rule
        ``11/(ζω)`` [s] of the mode, drawn as a vertical line.
    title
        Figure title.
    paper
        Rows (window [s], ζ [%], ω [%]) to draw beside ours; ``None``: none.

    Returns
    -------
    matplotlib.figure.Figure
        Two stacked axes: damping and frequency relative to the longest window [%].
    """
    fig, (top, bottom) = stacked_axes(2, 3.4, 7.0)
    windows = np.array([row.window for row in rows])
    damping = np.array([row.damping_vs_longest for row in rows])
    frequency = np.array([row.frequency_vs_longest for row in rows])
    top.errorbar(
        windows,
        damping,
        yerr=100.0 * np.array([row.damping_spread / row.damping for row in rows]),
        marker="o",
        capsize=3,
        label="simulated campaign (mean ± 1σ over realizations)",
    )
    bottom.plot(windows, frequency, marker="o", label="simulated campaign")
    if paper is not None:
        table = np.asarray(paper, dtype=float)
        top.plot(table[:, 0], table[:, 1], marker="s", linestyle="--", label="seed 002 Table 3")
        bottom.plot(table[:, 0], table[:, 2], marker="s", linestyle="--", label="seed 002 Table 3")
    for ax in (top, bottom):
        ax.axvline(window_rule, color="k", linestyle=":", label=f"11/(ζω) = {window_rule:.0f} s")
        ax.axhline(0.0, color="0.6", linewidth=0.8)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    top.set_ylabel("Δζ vs longest\nwindow [%]")
    bottom.set_ylabel("Δω vs longest\nwindow [%]")
    fig.align_ylabels([top, bottom])
    bottom.set_xlabel("FFT window length [s]")
    top.set_title(title)
    return fig


def phase_exact_at(
    truth: EstimatedFrequencyResponse, exact: NDArray[np.complex128], frequency: float
) -> float:
    """Unwrapped phase of an exact response at ``frequency`` [deg] (linear interpolation)."""
    phase = np.degrees(np.unwrap(np.angle(exact)))
    return float(np.interp(frequency, truth.frequencies, phase))


def response_versus_truth(
    estimate: EstimatedFrequencyResponse,
    truth: EstimatedFrequencyResponse,
    pairs: Sequence[tuple[str, str]],
    *,
    title: str,
) -> Figure:
    """Estimated responses with coherence over the exact truth, one column per pair.

    Parameters
    ----------
    estimate
        Responses estimated from the campaign.
    truth
        Exact responses (:func:`flexflight.studies.seed002.campaign.exact_response`).
    pairs
        (output, input) pairs present in both.
    title
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure
        Rows: magnitude [dB], phase [deg], coherence γ² [-]; frequency in rad/s.
    """
    fig = new_figure(3.2 * len(pairs), 6.5)
    axes = fig.subplots(3, len(pairs), squeeze=False, sharex="col")
    for column, (output, input) in enumerate(pairs):
        measured = estimate.pair(output, input)
        exact = truth.pair(output, input)
        finite = np.isfinite(measured)
        phase_exact = np.degrees(np.unwrap(np.angle(exact)))
        phase = np.degrees(np.unwrap(np.angle(np.where(finite, measured, 1.0))))
        gamma2 = estimate.pair_coherence(output, input)
        k = int(np.nanargmax(np.where(finite, gamma2, -1.0)))  # align at the best coherence
        phase += 360.0 * np.round(
            (phase_exact_at(truth, exact, estimate.frequencies[k]) - phase[k]) / 360.0
        )
        magnitude, angle, coherence = axes[:, column]
        magnitude.semilogx(truth.frequencies, 20 * np.log10(np.abs(exact)), "k-", label="truth")
        magnitude.semilogx(
            estimate.frequencies[finite],
            20 * np.log10(np.abs(measured[finite])),
            ".",
            markersize=3,
            label="campaign",
        )
        angle.semilogx(truth.frequencies, phase_exact, "k-")
        angle.semilogx(estimate.frequencies[finite], phase[finite], ".", markersize=3)
        coherence.semilogx(estimate.frequencies, gamma2)
        coherence.axhline(0.6, color="0.5", linestyle=":")
        coherence.set_ylim(0.0, 1.05)
        magnitude.set_title(f"{output}/{input}", fontsize=9)
        coherence.set_xlabel("ω [rad/s]")
        for ax in axes[:, column]:
            ax.grid(True, which="both", alpha=0.3)
    axes[0, 0].set_ylabel("|H| [dB]")
    axes[1, 0].set_ylabel("phase [deg]")
    axes[2, 0].set_ylabel("γ² [-]")
    axes[0, 0].legend(fontsize=7)
    fig.suptitle(title)
    return fig
