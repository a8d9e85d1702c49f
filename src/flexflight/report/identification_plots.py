"""Figures of frequency-domain identification: fits, accuracy, verification and spectra.

The results come from :mod:`flexflight.identify` (estimate_frequency_response,
fit_state_space, fit_transfer_function, verify); these functions only draw them on new Agg
figures (no pyplot state). Save them with :func:`flexflight.report.plots.save_figure`.
Frequencies are angular [rad/s]; magnitudes in dB re 1 output unit per input unit; spectra in
dB re 1 unit²·s/rad.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Protocol

import numpy as np
from matplotlib.figure import Figure
from numpy.typing import NDArray

from flexflight.errors import ModelError
from flexflight.identify.frequency_domain.frequency_response import EstimatedFrequencyResponse
from flexflight.identify.frequency_domain.state_space_fit import COHERENCE_THRESHOLD, StateSpaceFit
from flexflight.identify.frequency_domain.transfer_function import (
    CRAMER_RAO_LIMIT,
    INSENSITIVITY_LIMIT,
)
from flexflight.identify.time_domain.verification import Verification
from flexflight.report.canvas import new_figure, stacked_axes

FloatArray = NDArray[np.float64]

_FIT_BAND = {"color": "0.88", "zorder": 0}
_PERCENT_CAP = 1e4
"""Bars above this [%] (and infinite ones) are drawn at it and marked."""


class ParameterAccuracyTable(Protocol):
    """What the Cramér–Rao chart needs (a StateSpaceFit or a TransferFunctionFit)."""

    @property
    def parameter_names(self) -> tuple[str, ...]: ...

    @property
    def cramer_rao_percent(self) -> FloatArray: ...

    @property
    def insensitivity_percent(self) -> FloatArray: ...


def _same_branch(phase: FloatArray, reference: FloatArray) -> FloatArray:
    """``phase`` shifted by a multiple of 360° to meet ``reference`` at its first finite point."""
    finite = np.flatnonzero(np.isfinite(phase) & np.isfinite(reference))
    if finite.size == 0:
        return phase
    k = finite[0]
    return np.asarray(phase + 360.0 * np.round((reference[k] - phase[k]) / 360.0))


def _unwrapped_deg(response: NDArray[np.complex128]) -> FloatArray:
    finite = np.isfinite(response)
    angle = np.unwrap(np.angle(np.where(finite, response, 1.0)))
    return np.where(finite, np.degrees(angle), np.nan)


def frequency_response_fit(
    frf: EstimatedFrequencyResponse,
    fit: StateSpaceFit,
    *,
    title: str,
    pairs: Sequence[tuple[str, str]] | None = None,
) -> Figure:
    """Measured and fitted frequency responses, one column per pair.

    Parameters
    ----------
    frf
        The estimated frequency responses the fit used.
    fit
        The state-space fit.
    title
        Figure title (name the aircraft, the condition and the data).
    pairs
        (output, input) pairs to draw; ``None``: every fitted pair.

    Returns
    -------
    matplotlib.figure.Figure
        Rows: magnitude [dB], phase [deg] (data on the model's 360° branch) and coherence γ²
        [-]; the fit range shaded, the fit points marked, the γ² = 0.6 guideline dotted.
    """
    chosen = [(p.output, p.input) for p in fit.pairs] if pairs is None else list(pairs)
    if not chosen:
        raise ModelError("frequency_response_fit needs at least one pair")
    omega = frf.frequencies
    fig = new_figure(1.5 + 3.6 * len(chosen), 7.5)
    axes = fig.subplots(3, len(chosen), squeeze=False, sharex=True)
    for column, (output, input) in enumerate(chosen):
        fitted = fit.pair(output, input)
        measured = frf.pair(output, input)
        model = fit.response(output, input, omega)
        ax_mag, ax_phase, ax_coh = axes[:, column]
        model_phase = _unwrapped_deg(model)
        with np.errstate(divide="ignore"):
            ax_mag.semilogx(omega, 20 * np.log10(np.abs(measured)), label="measured")
            ax_mag.semilogx(omega, 20 * np.log10(np.abs(model)), "k--", label="model")
            ax_mag.semilogx(
                fitted.frequencies,
                20 * np.log10(np.abs(fitted.measured)),
                "o",
                markersize=3.5,
                color="C3",
                label="fit points",
            )
        ax_phase.semilogx(omega, _same_branch(_unwrapped_deg(measured), model_phase))
        ax_phase.semilogx(omega, model_phase, "k--")
        ax_coh.semilogx(omega, frf.pair_coherence(output, input))
        ax_coh.axhline(COHERENCE_THRESHOLD, color="0.4", linestyle=":", linewidth=1.0)
        ax_coh.set_ylim(0.0, 1.05)
        ax_mag.set_title(f"{output}/{input}: J = {fitted.cost:.3g}", fontsize="medium")
        ax_mag.set_ylabel(f"|{output}/{input}| [dB]")
        ax_phase.set_ylabel("phase [deg]")
        ax_coh.set_ylabel("coherence γ² [-]")
        ax_coh.set_xlabel("frequency ω [rad/s]")
        for ax in (ax_mag, ax_phase, ax_coh):
            ax.axvspan(fitted.frequencies[0], fitted.frequencies[-1], **_FIT_BAND)
            ax.grid(True, which="both", alpha=0.3)
            ax.set_xlim(omega[0], omega[-1])
    axes[0, 0].legend(loc="best", fontsize="small")
    fig.suptitle(f"{title} (J_ave = {fit.average_cost:.3g})")
    return fig


def cramer_rao_chart(fit: ParameterAccuracyTable, *, title: str) -> Figure:
    """Cramér–Rao bounds and insensitivities in % of each parameter, with the guidelines.

    Parameters
    ----------
    fit
        A fit with ``parameter_names``, ``cramer_rao_percent`` and ``insensitivity_percent``.
    title
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure
        Left: CR% with the 20 % line; right: I% with the 10 % line (log axes; bars beyond
        10⁴ % or infinite drawn at 10⁴ % and hatched). Red bars break their guideline.
    """
    names = list(fit.parameter_names)
    if not names:
        raise ModelError("cramer_rao_chart needs at least one parameter")
    fig = new_figure(9.0, 1.2 + 0.32 * len(names))
    axes = fig.subplots(1, 2, sharey=True, squeeze=False)[0]
    rows = np.arange(len(names))
    panels = (
        (axes[0], fit.cramer_rao_percent, CRAMER_RAO_LIMIT, "Cramér–Rao bound CR [%]"),
        (axes[1], fit.insensitivity_percent, INSENSITIVITY_LIMIT, "insensitivity I [%]"),
    )
    for ax, values, limit, label in panels:
        shown = np.minimum(np.nan_to_num(np.asarray(values), nan=_PERCENT_CAP), _PERCENT_CAP)
        shown = np.maximum(shown, 1e-3)
        colors = ["C3" if v > limit else "C0" for v in values]
        bars = ax.barh(rows, shown, color=colors)
        for bar, value in zip(bars, values, strict=True):
            if not value < _PERCENT_CAP:
                bar.set_hatch("//")
        ax.axvline(limit, color="k", linestyle="--", linewidth=1.0, label=f"{limit:g} % guideline")
        ax.set_xscale("log")
        ax.set_xlabel(label)
        ax.grid(True, axis="x", which="both", alpha=0.3)
        ax.legend(loc="lower right", fontsize="small")
    axes[0].set_yticks(rows, names)
    axes[0].invert_yaxis()
    fig.suptitle(title)
    return fig


def verification_figure(
    verification: Verification,
    *,
    title: str,
    record: int | str = 0,
    units: Mapping[str, str] | None = None,
) -> Figure:
    """Measured and predicted outputs of one verification maneuver, one axis per output.

    Parameters
    ----------
    verification
        The result of :func:`flexflight.identify.time_domain.verification.verify`.
    title
        Figure title.
    record
        The maneuver, by index or name.
    units
        Output name → unit text for the axis labels (SI when not given).

    Returns
    -------
    matplotlib.figure.Figure
        Each axis' legend gives that output's J_rms and TIC; the title the maneuver's J_rms.
    """
    names = [r.name for r in verification.records]
    if isinstance(record, str):
        if record not in names:
            raise ModelError(f"no verification record {record!r}; records: {names}")
        record = names.index(record)
    result = verification.records[record]
    labels = dict(units or {})
    outputs = verification.output_names
    fig, axes = stacked_axes(len(outputs), height=1.2 + 2.0 * len(outputs))
    for i, (ax, name) in enumerate(zip(axes, outputs, strict=True)):
        ax.plot(result.times, result.measured[:, i], label="measured", linewidth=1.2)
        ax.plot(
            result.times,
            result.simulated[:, i],
            "k--",
            linewidth=1.2,
            label=f"model (J_rms {result.cost_rms[i]:.3g}, TIC {result.theil[i]:.3g})",
        )
        ax.set_ylabel(f"{name} [{labels.get(name, 'SI')}]")
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize="small")
    axes[-1].set_xlabel("time [s]")
    fig.suptitle(f"{title}: {result.name}, J_rms = {result.total_cost_rms:.3g}")
    return fig


def spectra_figure(
    frf: EstimatedFrequencyResponse,
    *,
    title: str,
    pairs: Sequence[tuple[str, str]] | None = None,
) -> Figure:
    """Input and output autospectra and the coherence of an estimate.

    Parameters
    ----------
    frf
        Estimated frequency responses.
    title
        Figure title.
    pairs
        (output, input) pairs whose coherence is drawn; ``None``: all.

    Returns
    -------
    matplotlib.figure.Figure
        Rows: input autospectra G_uu, output autospectra G_yy (when the estimate has them)
        [dB re 1 unit²·s/rad], and partial coherence γ² [-] with the 0.6 guideline.
    """
    chosen = (
        [(y, u) for y in frf.output_names for u in frf.input_names]
        if pairs is None
        else list(pairs)
    )
    outputs = frf.output_autospectra
    fig, axes = stacked_axes(3 if outputs is not None else 2, height=7.0)
    omega = frf.frequencies
    with np.errstate(divide="ignore", invalid="ignore"):
        for j, name in enumerate(frf.input_names):
            axes[0].semilogx(omega, 10 * np.log10(frf.input_autospectra[j]), label=name)
        axes[0].set_ylabel("G_uu [dB]")
        if outputs is not None:
            for i, name in enumerate(frf.output_names):
                axes[1].semilogx(omega, 10 * np.log10(outputs[i]), label=name)
            axes[1].set_ylabel("G_yy [dB]")
    for output, input in chosen:
        axes[-1].semilogx(omega, frf.pair_coherence(output, input), label=f"{output}/{input}")
    axes[-1].axhline(COHERENCE_THRESHOLD, color="0.4", linestyle=":", linewidth=1.0)
    axes[-1].set_ylim(0.0, 1.05)
    axes[-1].set_ylabel("coherence γ² [-]")
    axes[-1].set_xlabel("frequency ω [rad/s]")
    for ax in axes:
        ax.grid(True, which="both", alpha=0.3)
        ax.set_xlim(omega[0], omega[-1])
        ax.legend(loc="best", fontsize="small")
    fig.suptitle(title)
    return fig
