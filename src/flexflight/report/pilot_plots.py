"""Pilot-in-the-loop charts: tracking time histories, seat-acceleration and stick PSDs with the
elastic-band zoom (seed 000 Figs. 15–17), detector segments (seed 001 Fig. 4 style) and the
closed-loop root locus over the grip gain.

Every function returns a Matplotlib figure on its own canvas (no pyplot).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
from matplotlib.figure import Figure
from numpy.typing import ArrayLike

from flexflight.analysis.pilot.biodynamics import CouplingLocus
from flexflight.analysis.pilot.coupling_detector import DetectorResult
from flexflight.report.canvas import new_figure
from flexflight.studies.seed000.tracking_task import ELASTIC_BAND, TrackingRun

_AXES = {"ax_seat": "x", "ay_seat": "y", "az_seat": "z"}


def tracking_histories(runs: Mapping[str, TrackingRun]) -> Figure:
    """θ and φ against their targets [deg] and the lateral seat acceleration [m/s²] per run."""
    fig = new_figure(9.0, 2.0 + 1.6 * len(runs))
    axes = fig.subplots(2 + len(runs), 1, sharex=True, squeeze=False)[:, 0]
    first = next(iter(runs.values()))
    for ax, name in zip(axes[:2], ("theta", "phi"), strict=True):
        ax.plot(
            first.time, np.degrees(first.signals[f"{name}_target"]), "k--", lw=1, label="target"
        )
        for label, run in runs.items():
            ax.plot(run.time, np.degrees(run.signals[name]), lw=0.9, label=label)
        ax.set_ylabel(f"{'θ' if name == 'theta' else 'φ'} [deg]")
    axes[0].legend(fontsize=7, ncol=len(runs) + 1, loc="upper right")
    for ax, (label, run) in zip(axes[2:], runs.items(), strict=True):
        ax.plot(run.time, run.signals["ay_seat"], lw=0.7)
        ax.set_ylabel("a_y seat [m/s²]")
        ax.set_title(label, fontsize=8, loc="left")
    axes[-1].set_xlabel("time [s]")
    return fig


def acceleration_psd(
    runs: Mapping[str, TrackingRun],
    signals: Sequence[str] = ("ax_seat", "ay_seat", "az_seat"),
    band: tuple[float, float] = ELASTIC_BAND,
) -> Figure:
    """Seed 000 Fig. 16 analogue: (a) PSD below the band, (b) the elastic band zoomed.

    One row per run; one line per translational axis [(m/s²)²/Hz].
    """
    fig = new_figure(9.0, 1.0 + 1.9 * len(runs))
    axes = fig.subplots(len(runs), 2, squeeze=False)
    for row, (label, run) in enumerate(runs.items()):
        for name in signals:
            f, p = run.psd(name)
            low, high = f <= band[0] * 1.5, (f >= band[0]) & (f <= band[1])
            axes[row, 0].plot(f[low], p[low], lw=0.9, label=_AXES.get(name, name))
            axes[row, 1].plot(f[high], p[high], lw=0.9, label=_AXES.get(name, name))
        axes[row, 0].set_ylabel(f"{label}\nPSD [(m/s²)²/Hz]", fontsize=8)
        axes[row, 1].set_yscale("log")
    axes[0, 0].set_title("a) rigid-body range", fontsize=9)
    axes[0, 1].set_title(f"b) elastic band {band[0]:g}–{band[1]:g} Hz (log scale)", fontsize=9)
    axes[0, 1].legend(fontsize=7)
    for ax in axes[-1]:
        ax.set_xlabel("frequency [Hz]")
    return fig


def stick_psd(runs: Mapping[str, TrackingRun], name: str = "aileron_stick") -> Figure:
    """Seed 000 Fig. 17 analogue: PSD of the roll stick [deg²/Hz], elastic band shaded."""
    fig = new_figure(7.0, 3.2)
    ax = fig.add_subplot()
    for label, run in runs.items():
        f, p = run.psd(name)
        ax.semilogy(f[1:], p[1:] * np.degrees(1.0) ** 2, lw=0.9, label=label)
    ax.axvspan(*ELASTIC_BAND, color="0.9", zorder=0, label="elastic band")
    ax.set_xlim(0.0, ELASTIC_BAND[1])
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel(f"PSD of {name} [deg²/Hz]")
    ax.legend(fontsize=7)
    return fig


def detector_segments(
    result: DetectorResult, stick: ArrayLike, acceleration: ArrayLike, rate: float
) -> Figure:
    """Seed 001 Fig. 4 style: normalized time history on top, one PSD panel per segment.

    Top: stick and acceleration each scaled to ±1 over the run, time in T0 = 1/f0.
    Bottom: stick and acceleration PSDs (each scaled to its own maximum) against f/f0,
    elastic frequencies dashed, flagged segments titled so.
    """
    d, a = np.asarray(stick, float), np.asarray(acceleration, float)
    d, a = d - d.mean(), a - a.mean()
    t0 = 1.0 / result.f0
    fig = new_figure(10.0, 5.5)
    grid = fig.add_gridspec(2, len(result.segments))
    top = fig.add_subplot(grid[0, :])
    time = np.arange(d.size) / rate / t0
    top.plot(time, d / np.abs(d).max(), "k", lw=0.8, label="stick")
    top.plot(time, a / np.abs(a).max(), "--", color="tab:blue", lw=0.6, label="seat acceleration")
    for seg in result.segments:
        top.axvline(seg.start / t0, color="0.6", lw=0.8)
    top.set_xlabel("t / T0")
    top.set_ylabel("normalized")
    top.legend(fontsize=7, loc="upper left")
    for k, seg in enumerate(result.segments):
        ax = fig.add_subplot(grid[1, k])
        f = seg.frequencies / result.f0
        ax.semilogy(f, seg.stick_psd / seg.stick_psd.max(), "k", lw=0.8, label="stick")
        ax.semilogy(
            f, seg.acceleration_psd / seg.acceleration_psd.max(), "--", lw=0.7, label="acc."
        )
        for mode in result.elastic_frequencies:
            ax.axvline(mode / result.f0, color="tab:red", ls=":", lw=0.9)
        ax.axvline(result.voluntary_limit / result.f0, color="0.5", lw=0.8)
        ax.set_xlim(
            0.0, 3.0 * max((*result.elastic_frequencies, result.voluntary_limit)) / result.f0
        )
        ax.set_xlabel("f / f0")
        ax.set_title(
            f"segment {seg.index}: {'COUPLING' if seg.flagged else 'no coupling'}", fontsize=8
        )
    return fig


def coupling_locus_chart(loci: Sequence[CouplingLocus], labels: Sequence[str]) -> Figure:
    """Closed-loop eigenvalues over the grip gain (left) and elastic-branch damping (right)."""
    fig = new_figure(10.0, 4.0)
    left, right = fig.subplots(1, 2)
    for locus, label in zip(loci, labels, strict=True):
        lam = locus.locus.branches
        upper = lam.imag >= 0.0
        left.scatter(lam.real[upper], lam.imag[upper], s=2, label=label)
        for mode in locus.elastic:
            right.plot(locus.gains, locus.damping(mode), label=f"{label}: {mode}")
        if not locus.elastic:
            right.plot(locus.gains, locus.least_damped(6.0), ":", label=f"{label}: least damped")
    left.axvline(0.0, color="k", lw=0.8)
    left.set_xlim(-12.0, 4.0)
    left.set_ylim(0.0, 40.0)
    left.set_xlabel("Re λ [1/s]")
    left.set_ylabel("Im λ [rad/s]")
    left.legend(fontsize=7, markerscale=4)
    right.axhline(loci[0].threshold if loci else 0.02, color="tab:red", ls="--", lw=0.8)
    right.axhline(0.0, color="k", lw=0.8)
    right.set_xlabel("grip gain K_b [rad/(m/s²)]")
    right.set_ylabel("damping ratio ζ [-]")
    right.legend(fontsize=7)
    return fig
