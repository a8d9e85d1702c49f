"""Non-parametric frequency-response estimation from input/output time histories (CIFER-style).

The method follows the CIFER chain summarised in ``shared/notes/system-identification.md``
§2.1–2.3 (Tischler & Remple 2012, ch. 7–9; Bendat & Piersol):

1. every channel is detrended (mean and linear drift removed);
2. for each window length T_win the record is cut into windows overlapping by a fraction ``r``
   (80 % by default), each tapered (Hann, or a cosine-tapered "Tukey" window);
3. each window is Fourier transformed at the requested angular frequencies by a direct
   (zoom) DFT, ``X(ω) = Δt Σ_n w_n x_n e^{-jω t_n}``, which is what the chirp-z transform
   evaluates on an equispaced grid, here on any grid (e.g. logarithmic);
4. rough spectra ``G̃xy = 2/(U T_win) X* Y`` (U = mean w², 3/8 for Hann) are averaged over
   the windows, giving the spectral matrix of all inputs and the output;
5. the multi-input (conditioned) response is ``H = G_uu^{-1} G_uy`` per frequency, which is
   the SISO H1 estimate ``G_xy/G_xx`` for one input; ordinary, partial and multiple coherence
   follow from the same matrix;
6. the normalized random error is ``ε_r = C_ε sqrt(1 - γ²) / (|γ| sqrt(2 n_d))`` with γ² the
   (partial) coherence, n_d = T_rec/T_win and C_ε computed for the actual taper and overlap
   from Welch's variance formula (0.73 for 50 %-overlapped Hann, the note's value);
7. a composite over the window lengths is formed per frequency from the spectra of every
   window, weighted by 1/ε_r² (see :func:`estimate_frequency_response`).

Lightly damped modes need long windows: seed 002 eq. 2 (Theodore et al., AIAA 2008, quoting
Tischler & Remple) gives ``T_win >= 11 / (ζ ω_n)``; :func:`minimum_window_length` evaluates it
and the estimator warns when the longest window is shorter.
"""

from __future__ import annotations

import warnings
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import xarray as xr
from numpy.typing import ArrayLike, NDArray

from flexflight.errors import IdentificationError
from flexflight.identify.data.preprocess import concatenate, segment
from flexflight.model.flight_data import FlightData

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]

WINDOW_RULE_CONSTANT = 11.0
"""Seed 002 eq. 2: ``T_win >= 11 / (ζ ω_n)`` [s] for a mode of damping ζ and frequency ω_n."""

MIN_PERIODS_PER_WINDOW = 2.0
"""A window of length T_win resolves ω >= 2π·2/T_win (two periods per window, CIFER practice)."""


MODE_BAND = 5.0
"""Half-width, in units of ζ ω_n, of the band around a declared mode where the window rule
is enforced in the composite (the half-power band is ±ζ ω_n)."""

VARIANCE_FLOOR = 1e-12
"""Smallest ε_r² [-] used in the composite weights (noise-free data have ε_r = 0)."""


class WindowLengthWarning(UserWarning):
    """A window is too short for a lightly damped mode (seed 002 eq. 2)."""


def minimum_window_length(damping: float, natural_frequency: float) -> float:
    """Minimum FFT window length for a lightly damped mode, seed 002 eq. 2.

    Parameters
    ----------
    damping
        Damping ratio ζ of the mode [-], > 0.
    natural_frequency
        Natural frequency ω_n [rad/s], > 0.

    Returns
    -------
    float
        ``11 / (ζ ω_n)`` [s] (Theodore, Tischler et al., AIAA AFM 2008, eq. 2, after
        Tischler & Remple): shorter windows over-predict the damping (seed 002 Table 3).
    """
    if damping <= 0 or natural_frequency <= 0:
        raise ValueError(
            f"damping and natural_frequency must be > 0, got {damping!r} and "
            f"{natural_frequency!r} rad/s"
        )
    return WINDOW_RULE_CONSTANT / (damping * natural_frequency)


@dataclass(frozen=True)
class EstimatedFrequencyResponse:
    """Frequency responses estimated from data, with coherence and random error.

    Parameters
    ----------
    frequencies
        Angular frequencies ω [rad/s], shape (n_ω,).
    input_names, output_names
        Channel names of the inputs u and outputs y.
    response
        Composite (or single-window) conditioned responses H [output unit / input unit],
        shape (n_y, n_u, n_ω); NaN where no window resolves ω.
    coherence
        Partial coherence γ² of each pair [-] (the ordinary coherence for one input),
        shape (n_y, n_u, n_ω).
    multiple_coherence
        Multiple coherence γ²_{y:u} of each output with all inputs [-], shape (n_y, n_ω).
    random_error
        Normalized random error ε_r of |H| [-] (and of ∠H in rad), shape (n_y, n_u, n_ω).
    window_lengths
        Window lengths T_win used [s], shape (n_win,).
    window_response, window_coherence, window_random_error
        The same per window length, shape (n_win, n_y, n_u, n_ω).
    input_autospectra
        Composite input autospectra G_uu [input unit²·s/rad], shape (n_u, n_ω).
    window_check_passed
        False when a declared lightly damped mode needs a longer window than the longest used.
    warnings
        Texts of the warnings raised during estimation.
    output_autospectra
        Composite output autospectra G_yy [output unit²·s/rad], shape (n_y, n_ω); None when
        the object was built without them.
    """

    frequencies: FloatArray
    input_names: tuple[str, ...]
    output_names: tuple[str, ...]
    response: ComplexArray
    coherence: FloatArray
    multiple_coherence: FloatArray
    random_error: FloatArray
    window_lengths: FloatArray
    window_response: ComplexArray
    window_coherence: FloatArray
    window_random_error: FloatArray
    input_autospectra: FloatArray
    window_check_passed: bool
    warnings: tuple[str, ...]
    output_autospectra: FloatArray | None = None

    def pair(self, output: str, input: str) -> ComplexArray:
        """The response ``output/input`` over frequency."""
        i, j = self._index(self.output_names, output), self._index(self.input_names, input)
        return np.asarray(self.response[i, j], dtype=np.complex128)

    def pair_coherence(self, output: str, input: str) -> FloatArray:
        """The coherence of ``output/input`` over frequency [-]."""
        i, j = self._index(self.output_names, output), self._index(self.input_names, input)
        return np.asarray(self.coherence[i, j], dtype=float)

    @staticmethod
    def _index(names: tuple[str, ...], name: str) -> int:
        if name not in names:
            raise IdentificationError(f"no channel {name!r}; available: {list(names)}")
        return names.index(name)

    def magnitude_db(self) -> FloatArray:
        """``20 log10 |H|`` [dB], shape (n_y, n_u, n_ω)."""
        return 20.0 * np.log10(np.abs(self.response))

    def phase_deg(self) -> FloatArray:
        """Phase of H unwrapped along frequency [deg], shape (n_y, n_u, n_ω); NaN where H is."""
        finite = np.isfinite(self.response)
        angle = np.unwrap(np.angle(np.where(finite, self.response, 1.0)), axis=-1)
        return np.where(finite, np.degrees(angle), np.nan)

    def to_xarray(self) -> xr.Dataset:
        """Dataset with dims (output, input, frequency[, window]); units as attributes."""
        dims = ("output", "input", "frequency")
        window_dims = ("window", *dims)
        return xr.Dataset(
            {
                "response_real": (dims, self.response.real, {"units": "output/input"}),
                "response_imag": (dims, self.response.imag, {"units": "output/input"}),
                "coherence": (dims, self.coherence, {"units": "1"}),
                "random_error": (dims, self.random_error, {"units": "1"}),
                "multiple_coherence": (("output", "frequency"), self.multiple_coherence),
                "input_autospectra": (("input", "frequency"), self.input_autospectra),
                "window_response_real": (window_dims, self.window_response.real),
                "window_response_imag": (window_dims, self.window_response.imag),
                "window_coherence": (window_dims, self.window_coherence),
                "window_random_error": (window_dims, self.window_random_error),
            },
            coords={
                "frequency": ("frequency", self.frequencies, {"units": "rad/s"}),
                "output": list(self.output_names),
                "input": list(self.input_names),
                "window": ("window", self.window_lengths, {"units": "s"}),
            },
            attrs={
                "window_check_passed": int(self.window_check_passed),
                "warnings": "\n".join(self.warnings),
            },
        )


def taper(n: int, kind: str = "hann", fraction: float = 0.5) -> FloatArray:
    """Window taper of ``n`` samples.

    Parameters
    ----------
    n
        Number of samples.
    kind
        ``"hann"`` (``½(1 - cos 2πk/(n-1))``) or ``"cosine"`` (Tukey: flat with cosine edges).
    fraction
        For ``"cosine"``: the fraction of the window inside the two cosine edges, in (0, 1].

    Returns
    -------
    numpy.ndarray
        The taper w, shape (n,).
    """
    k = np.arange(n)
    if kind == "hann":
        return 0.5 * (1.0 - np.cos(2.0 * np.pi * k / (n - 1)))
    if kind == "cosine":
        if not 0 < fraction <= 1:
            raise ValueError(f"fraction must lie in (0, 1], got {fraction!r}")
        edge = fraction * (n - 1) / 2.0
        distance = np.minimum(k, n - 1 - k)
        w = np.ones(n)
        ramp = distance < edge
        w[ramp] = 0.5 * (1.0 - np.cos(np.pi * distance[ramp] / edge))
        return w
    raise ValueError(f"unknown taper {kind!r}; use 'hann' or 'cosine'")


def overlap_error_factor(window: FloatArray, step: int, n_windows: int) -> float:
    """Variance of an average of overlapped windowed spectra, relative to one window.

    Welch (1967): ``v = (1/K) [1 + 2 Σ_{j=1}^{K-1} (1 - j/K) ρ(j)²]`` with
    ``ρ(j) = Σ w_n w_{n+jD} / Σ w_n²`` for K windows shifted by D samples. The effective
    number of independent averages is 1/v.

    Parameters
    ----------
    window
        The taper, shape (n,).
    step
        Shift D between windows [samples].
    n_windows
        Number K of windows.

    Returns
    -------
    float
        v [-].
    """
    n = window.size
    power = float(np.sum(window**2))
    total = 1.0
    for j in range(1, n_windows):
        shift = j * step
        if shift >= n:
            break
        rho = float(np.sum(window[: n - shift] * window[shift:])) / power
        total += 2.0 * (1.0 - j / n_windows) * rho**2
    return total / n_windows


def _detrend(values: FloatArray, times: FloatArray) -> FloatArray:
    """Remove the least-squares mean and linear drift from each column."""
    basis = np.column_stack([np.ones_like(times), times - times.mean()])
    coefficients, *_ = np.linalg.lstsq(basis, values, rcond=None)
    return np.asarray(values - basis @ coefficients, dtype=float)


def _window_spectra(
    data: FloatArray,
    dt: float,
    kernel: tuple[FloatArray, FloatArray],
    n_window: int,
    overlap: float,
    kind: str,
) -> tuple[ComplexArray, float]:
    """Averaged spectral matrix of all channels for one window length.

    ``kernel`` holds cos(ω t_n) and sin(ω t_n), shape (n_ω, >= n_window), for t_n = n Δt (the
    prefix of the longest window serves every shorter one). Returns the matrix
    S[ω, a, b] = G_ab = 2/(U T_win) mean_i X_a,i* X_b,i [unit_a·unit_b·s/rad] and the
    effective number of independent averages.
    """
    n_samples = data.shape[0]
    step = max(1, round(n_window * (1.0 - overlap)))
    n_windows = 1 + (n_samples - n_window) // step
    w = taper(n_window, kind)
    starts = step * np.arange(n_windows)
    segments = data[starts[:, None] + np.arange(n_window)[None, :]]  # (K, n, c)
    segments = (segments - segments.mean(axis=1, keepdims=True)) * w[None, :, None]
    # The DFT of every window and channel as two real matrix products (one BLAS call each).
    cosine, sine = (part[:, :n_window] for part in kernel)
    columns = np.moveaxis(segments, 1, 0).reshape(n_window, -1)  # (n, K·c)
    transforms = dt * (cosine @ columns - 1j * (sine @ columns))
    transforms = transforms.reshape(cosine.shape[0], n_windows, -1)  # (ω, K, c)
    t_window = n_window * dt
    scale = 2.0 / (np.mean(w**2) * t_window) / (2.0 * np.pi)  # one-sided, per rad/s
    spectra = scale * (np.swapaxes(transforms.conj(), 1, 2) @ transforms) / n_windows
    n_effective = 1.0 / overlap_error_factor(w, step, n_windows)
    return spectra, n_effective


def _responses(
    spectra: ComplexArray, n_inputs: int, n_effective: FloatArray
) -> tuple[ComplexArray, FloatArray, FloatArray, FloatArray]:
    """Conditioned responses, partial and multiple coherence and ε_r of each output.

    ``spectra`` has shape (n_y, n_ω, n_u + 1, n_u + 1): per output the spectral matrix of
    [u_1 … u_n, y]; ``n_effective`` (n_y, n_ω) the effective number of averages.
    """
    guu = spectra[..., :n_inputs, :n_inputs]
    guy = spectra[..., :n_inputs, n_inputs]
    gyy = spectra[..., n_inputs, n_inputs].real
    response = np.linalg.solve(guu, guy[..., None])[..., 0]  # (n_y, n_ω, n_u)
    multiple = (np.einsum("...i,...i->...", guy.conj(), response).real / gyy).clip(0.0, 1.0)
    partial = np.empty(response.shape)
    for i in range(n_inputs):
        others = [j for j in range(n_inputs) if j != i]
        keep = [i, n_inputs]
        conditioned = spectra[..., keep, :][..., :, keep]
        if others:
            s_ko = spectra[..., keep, :][..., :, others]
            s_oo = spectra[..., others, :][..., :, others]
            s_ok = spectra[..., others, :][..., :, keep]
            conditioned = conditioned - s_ko @ np.linalg.solve(s_oo, s_ok)
        partial[..., i] = (
            np.abs(conditioned[..., 0, 1]) ** 2
            / (conditioned[..., 0, 0].real * conditioned[..., 1, 1].real)
        ).clip(0.0, 1.0)
    with np.errstate(divide="ignore"):
        error = np.sqrt(1.0 - partial) / (np.sqrt(partial) * np.sqrt(2.0 * n_effective[..., None]))
    return (
        np.asarray(response, dtype=np.complex128),
        partial,
        np.asarray(multiple, dtype=float),
        np.asarray(error, dtype=float),
    )


def _rule_weights(
    weights: FloatArray,
    lengths: FloatArray,
    omega: FloatArray,
    modes: Sequence[tuple[float, float]],
) -> FloatArray:
    """Composite weights (n_win, n_y, n_ω) without windows too short for a nearby mode.

    Within ``MODE_BAND`` ζ ω_n of each mode, windows shorter than 11/(ζ ω_n) get weight 0
    when at least one window meets the rule (else all are kept and the caller warns).
    """
    out = np.array(weights)
    for damping, natural_frequency in modes:
        required = minimum_window_length(damping, natural_frequency)
        short = lengths < required
        if short.all() or not short.any():
            continue
        near = np.abs(omega - natural_frequency) <= MODE_BAND * damping * natural_frequency
        out[np.ix_(short, np.arange(out.shape[1]), near)] = 0.0
    return out


def _transpose(values: NDArray[np.generic]) -> NDArray[np.generic]:
    """(n_y, n_ω, n_u) → (n_y, n_u, n_ω)."""
    return np.moveaxis(values, -1, 1)


def estimate_frequency_response(
    times: ArrayLike,
    inputs: Mapping[str, ArrayLike],
    outputs: Mapping[str, ArrayLike],
    frequencies: ArrayLike,
    window_lengths: Sequence[float],
    overlap: float = 0.8,
    window: str = "hann",
    modes: Sequence[tuple[float, float]] = (),
) -> EstimatedFrequencyResponse:
    """Estimate conditioned frequency responses with several windows and their composite.

    Parameters
    ----------
    times
        Uniform sample times [s], shape (n_t,).
    inputs, outputs
        Channel name → values (SI), each shape (n_t,). Several inputs are conditioned
        (``H = G_uu^{-1} G_uy`` per frequency), which removes the bias that correlated inputs
        give SISO estimates; they must not be fully correlated.
    frequencies
        Angular frequencies ω [rad/s] to evaluate, below the Nyquist frequency π/Δt.
    window_lengths
        Window lengths T_win [s], each at most the record length. One window gives that
        window's estimate; several give a composite (below).
    overlap
        Overlap fraction r of consecutive windows, in [0, 1) (CIFER practice: 0.8).
    window
        Taper: ``"hann"`` or ``"cosine"`` (see :func:`taper`).
    modes
        Lightly damped modes (ζ [-], ω_n [rad/s]) the data should resolve. Near each mode
        (|ω − ω_n| <= 5 ζ ω_n) the composite gives no weight to windows shorter than
        ``11/(ζ ω_n)`` (seed 002 eq. 2): their resolution bias flattens the peak and
        over-predicts the damping (seed 002 Table 3), which their lower random error would
        otherwise hide. A :class:`WindowLengthWarning` is issued and ``window_check_passed``
        is False when even the longest window is shorter.

    Returns
    -------
    EstimatedFrequencyResponse
        The composite (weights below) and the per-window estimates.

    Notes
    -----
    Each window length only contributes at ω >= 4π/T_win (two periods per window). The
    composite spectral matrix of every output with all inputs is, per frequency, the
    weighted mean of the windows' matrices with weights ``1/ε̄_r²``, ε̄_r² the mean over the
    inputs of that window's squared random error: the minimiser of the weighted squared
    deviation from each window's spectra (CIFER COMPOSITE, note §2.3) with inverse-variance
    weights, so long windows dominate at low frequency and short windows where they have
    more averages. The composite ε_r uses the composite coherence and the weighted mean of
    the windows' effective numbers of averages.
    """
    t = np.asarray(times, dtype=float)
    omega = np.asarray(frequencies, dtype=float)
    if t.ndim != 1 or t.size < 4:
        raise IdentificationError(f"times must be a vector of >= 4 samples, got shape {t.shape}")
    dt = float(np.mean(np.diff(t)))
    if np.max(np.abs(np.diff(t) - dt)) > 1e-6 * max(dt, 1.0) + 1e-3 * dt:
        raise IdentificationError("times must be uniformly spaced; resample first")
    if not inputs or not outputs:
        raise IdentificationError("need at least one input and one output channel")
    if np.any(omega <= 0) or np.any(omega >= np.pi / dt):
        raise IdentificationError(
            f"frequencies must lie in (0, π/Δt) = (0, {np.pi / dt:.4g}) rad/s"
        )
    if not 0 <= overlap < 1:
        raise IdentificationError(f"overlap must lie in [0, 1), got {overlap!r}")
    input_names, output_names = tuple(inputs), tuple(outputs)
    columns = []
    for name, values in (*inputs.items(), *outputs.items()):
        column = np.asarray(values, dtype=float)
        if column.shape != t.shape:
            raise IdentificationError(
                f"channel {name!r} has shape {column.shape}, times have {t.shape}"
            )
        bad = np.flatnonzero(~np.isfinite(column))
        if bad.size:
            raise IdentificationError(
                f"channel {name!r}: sample {bad[0]} (t = {t[bad[0]]:.6g} s) is {column[bad[0]]}; "
                f"{bad.size} non-finite samples in all: cut them out or fill them first"
            )
        columns.append(column)
    data = _detrend(np.column_stack(columns), t)
    for k, name in enumerate(input_names):
        if not np.any(np.abs(data[:, k]) > 1e-12 * max(1.0, float(np.max(np.abs(columns[k]))))):
            raise IdentificationError(
                f"input {name!r} does not vary over the record (after detrending): nothing "
                "excites the response; choose the maneuvers where it moves"
            )
    lengths = np.sort(np.asarray(window_lengths, dtype=float))
    record = t.size * dt
    if lengths.size == 0 or lengths[0] <= 4 * dt or lengths[-1] > record * (1 + 1e-9):
        raise IdentificationError(
            f"window lengths {lengths.tolist()} s must lie in (4Δt, T_rec = {record:.4g} s]"
        )

    n_u, n_y = len(input_names), len(output_names)
    longest = min(t.size, round(lengths[-1] / dt))
    segments = 1 + (t.size - longest) // max(1, round(longest * (1.0 - overlap)))
    if segments <= n_u:
        raise IdentificationError(
            f"window {lengths[-1]:.4g} s fits {segments} segment(s) of the {record:.4g} s record "
            f"at {overlap:.0%} overlap: with {n_u} input(s) the coherence is then identically 1 "
            f"and meaningless; use windows <= T_rec/2 = {record / 2:.4g} s (CIFER practice) or "
            "a longer record"
        )
    shape = (lengths.size, n_y, n_u, omega.size)
    window_response = np.full(shape, np.nan, dtype=complex)
    window_coherence = np.full(shape, np.nan)
    window_error = np.full(shape, np.nan)
    stack = np.zeros((lengths.size, n_y, omega.size, n_u + 1, n_u + 1), dtype=complex)
    effective = np.zeros((lengths.size, omega.size))
    resolved = np.zeros((lengths.size, omega.size), dtype=bool)
    phase = np.outer(omega, dt * np.arange(min(t.size, round(lengths[-1] / dt))))
    kernel = (np.cos(phase), np.sin(phase))
    for k, length in enumerate(lengths):
        n_window = min(t.size, round(length / dt))
        spectra, n_eff = _window_spectra(data, dt, kernel, n_window, overlap, window)
        resolved[k] = omega >= 2 * np.pi * MIN_PERIODS_PER_WINDOW / (n_window * dt)
        for j in range(n_y):
            stack[k, j] = spectra[:, [*range(n_u), n_u + j], :][:, :, [*range(n_u), n_u + j]]
        effective[k] = n_eff
        h, partial, _, error = _responses(stack[k], n_u, np.broadcast_to(n_eff, (n_y, omega.size)))
        mask = resolved[k][None, None, :]
        window_response[k] = np.where(mask, _transpose(h), np.nan)
        window_coherence[k] = np.where(mask, _transpose(partial), np.nan)
        window_error[k] = np.where(mask, _transpose(error), np.nan)

    # ε_r² floored at (1e-6)²: noise-free data have ε_r = 0, which must not give 1/0 weights
    variance = np.where(np.isfinite(window_error), window_error**2, np.inf).mean(axis=2)
    variance = np.maximum(variance, VARIANCE_FLOOR)
    with np.errstate(divide="ignore"):
        weights = np.where(resolved[:, None, :], 1.0 / variance, 0.0)  # (n_win, n_y, n_ω)
    weights = _rule_weights(weights, lengths, omega, modes)
    total = weights.sum(axis=0)
    good = total > 0
    normalized = np.divide(weights, total, out=np.zeros_like(weights), where=good[None])
    composite = np.einsum("kyf,kyfab->yfab", normalized, stack)
    n_composite = np.einsum("kyf,kf->yf", normalized, effective)
    composite[~good] = np.eye(n_u + 1)  # placeholder, masked below
    n_composite[~good] = 1.0
    h, partial, multiple, error = _responses(composite, n_u, n_composite)
    mask = good[:, None, :]
    guu = np.einsum("yfii->yfi", composite[..., :n_u, :n_u]).real.mean(axis=0)

    messages: list[str] = []
    for damping, natural_frequency in modes:
        required = minimum_window_length(damping, natural_frequency)
        if lengths[-1] < required:
            messages.append(
                f"longest window {lengths[-1]:.4g} s is shorter than 11/(ζω) = {required:.4g} s "
                f"for the mode ζ = {damping:.4g}, ω = {natural_frequency:.4g} rad/s "
                "(seed 002 eq. 2): its damping will be over-predicted"
            )
    for message in messages:
        warnings.warn(message, WindowLengthWarning, stacklevel=2)
    return EstimatedFrequencyResponse(
        frequencies=omega,
        input_names=input_names,
        output_names=output_names,
        response=np.where(mask, _transpose(h), np.nan),
        coherence=np.where(mask, _transpose(partial), np.nan),
        multiple_coherence=np.where(good, multiple, np.nan),
        random_error=np.where(mask, _transpose(error), np.nan),
        window_lengths=lengths,
        window_response=window_response,
        window_coherence=window_coherence,
        window_random_error=window_error,
        input_autospectra=np.where(good.any(axis=0)[None], guu.T, np.nan),
        window_check_passed=not messages,
        warnings=tuple(messages),
        output_autospectra=np.where(good, composite[..., n_u, n_u].real, np.nan),
    )


def estimate_frequency_response_from_data(
    data: FlightData,
    inputs: Sequence[str],
    outputs: Sequence[str],
    frequencies: ArrayLike,
    window_lengths: Sequence[float],
    maneuvers: Sequence[str] | None = None,
    overlap: float = 0.8,
    window: str = "hann",
    modes: Sequence[tuple[float, float]] = (),
) -> EstimatedFrequencyResponse:
    """Frequency responses from flight data: segment, detrend and join maneuvers, then estimate.

    Parameters
    ----------
    data
        Flight data (SI channels on a uniform time base).
    inputs, outputs
        Channel names of the inputs and outputs.
    frequencies, window_lengths, overlap, window, modes
        As for :func:`estimate_frequency_response` (ω [rad/s], T_win [s]).
    maneuvers
        Names of the maneuvers to use; each is cut out, detrended (mean and linear drift) and
        the segments are joined end to end
        (:func:`~flexflight.identify.data.preprocess.concatenate`,
        CIFER practice, note §2.1). Default: the whole record.

    Returns
    -------
    EstimatedFrequencyResponse
        As :func:`estimate_frequency_response`.
    """
    if maneuvers is not None:
        if not maneuvers:
            raise IdentificationError("maneuvers must name at least one maneuver, got none")
        data = concatenate([segment(data, name) for name in maneuvers])
    missing = [n for n in (*inputs, *outputs) if n not in data.channels]
    if missing:
        raise IdentificationError(
            f"no channel {missing[0]!r} in the flight data; available: {sorted(data.channels)}"
        )
    return estimate_frequency_response(
        data.times,
        {n: data.channels[n] for n in inputs},
        {n: data.channels[n] for n in outputs},
        frequencies,
        window_lengths,
        overlap=overlap,
        window=window,
        modes=modes,
    )
