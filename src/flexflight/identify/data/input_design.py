"""Flight-test input design under a frequency-dependent amplitude limit.

Signals for frequency-domain identification (``shared/notes/system-identification.md`` §1a
"Input design" rows; Morelli's orthogonal phase-optimized multisines; Tischler & Remple sweep
practice), built on the generators of :mod:`flexflight.simulate.inputs`:

- :func:`design_sweep` — linear or logarithmic sweep with cosine fade-in/out whose
  instantaneous amplitude follows the limit at the instantaneous frequency;
- :func:`design_doublet`, :func:`design_3211` — pulse inputs scaled to the limit over their
  effective band (where the energy spectrum is at least half its peak);
- :func:`orthogonal_multisine` — harmonics of ``ω_0 = 2π/T`` dealt out to the inputs in
  interleaved sets (harmonic k to input ``k mod n_u``), so the inputs are mutually orthogonal
  over any whole number of periods; each harmonic's amplitude is capped by the limit, the
  phases are Schroeder's and may be refined by iterative clipping (van der Ouderaa et al.,
  "Peak factor minimization using a time-frequency domain swapping algorithm", IEEE Trans.
  Instrum. Meas. 37(1), 1988);
- :func:`predicted_spectrum` — one-sided PSD of a designed signal.

The amplitude limit is seed 002's load constraint (Theodore et al., AIAA 2008, section on the
maneuvers of Table 1): "limits were placed on the permissible oscillatory control input
magnitudes as a function of frequency", lowest near the lightly damped rigid-body and structural
modes. Here it is ``A_max(ω)`` [input unit] — the largest allowed amplitude of a sinusoid at
ω [rad/s] — given as a callable or as a table ``(ω_table, A_table)`` interpolated linearly and
held constant beyond its ends.

The relative peak factor is Morelli's ``RPF = (max u − min u) / (2 √2 rms(u))``, 1 for a single
sinusoid.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from flexflight.simulate.inputs import (
    doublet,
    linear_sweep,
    log_sweep,
    multisine,
    schroeder_phases,
    three_two_one_one,
)

FloatArray = NDArray[np.float64]
AmplitudeLimit = Callable[[FloatArray], ArrayLike] | tuple[ArrayLike, ArrayLike]
"""``A_max(ω)``: a callable of ω [rad/s], or a table ``(ω [rad/s], A_max [input unit])``."""


@dataclass(frozen=True)
class DesignedInput:
    """Designed input signals on one time grid.

    Parameters
    ----------
    kind
        ``"sweep"``, ``"doublet"``, ``"3211"`` or ``"multisine"``.
    names
        Input names, one per signal.
    times
        Time grid [s], shape (n_t,).
    signals
        The signals [input unit], shape (n_u, n_t).
    frequencies
        Per input, the frequencies [rad/s] at which ``amplitudes`` apply: the harmonics of a
        multisine, the instantaneous frequency of a sweep at every sample, the effective band of
        a pulse input.
    amplitudes
        Per input, the sinusoid amplitude [input unit] at each of ``frequencies`` (harmonic
        amplitude, sweep envelope, pulse level); each is <= ``A_max`` there.
    phases
        Per input, the harmonic phases [rad] of a multisine; empty for other kinds.
    peak_factors
        Achieved relative peak factor of each signal [-], shape (n_u,).
    """

    kind: str
    names: tuple[str, ...]
    times: FloatArray
    signals: FloatArray
    frequencies: tuple[FloatArray, ...]
    amplitudes: tuple[FloatArray, ...]
    phases: tuple[FloatArray, ...]
    peak_factors: FloatArray

    def spectrum(self) -> tuple[FloatArray, FloatArray]:
        """Predicted one-sided PSDs of the signals, see :func:`predicted_spectrum`.

        Returns
        -------
        tuple of numpy.ndarray
            ω [rad/s], shape (n_f,), and G_uu [input unit²·s/rad], shape (n_u, n_f).
        """
        dt = float(self.times[1] - self.times[0])
        found = [predicted_spectrum(signal, dt) for signal in self.signals]
        return found[0][0], np.array([psd for _, psd in found])


def evaluate_limit(limit: AmplitudeLimit, omega: ArrayLike) -> FloatArray:
    """``A_max(ω)`` [input unit] at the angular frequencies ``omega`` [rad/s].

    Parameters
    ----------
    limit
        A callable of ω, or a table ``(ω_table, A_table)`` (ω increasing), interpolated
        linearly and held constant beyond its ends.
    omega
        Angular frequencies [rad/s].

    Returns
    -------
    numpy.ndarray
        The limit, of the shape of ``omega``; every value must be > 0.
    """
    w = np.asarray(omega, dtype=float)
    if callable(limit):
        value = np.broadcast_to(np.asarray(limit(w), dtype=float), w.shape)
    else:
        table_w, table_a = (np.asarray(x, dtype=float) for x in limit)
        if table_w.ndim != 1 or table_w.shape != table_a.shape or np.any(np.diff(table_w) <= 0):
            raise ValueError("the limit table needs 1-D ω (increasing) and A_max of one length")
        value = np.interp(w, table_w, table_a)
    if not np.all(value > 0):
        raise ValueError("the amplitude limit must be > 0 at every design frequency")
    return np.array(value, dtype=float)


def relative_peak_factor(signal: ArrayLike) -> float:
    """Morelli's relative peak factor ``(max − min) / (2 √2 rms)`` [-] (1 for a sinusoid)."""
    u = np.asarray(signal, dtype=float)
    return float((u.max() - u.min()) / (2.0 * np.sqrt(2.0) * np.sqrt(np.mean(u**2))))


def predicted_spectrum(signal: ArrayLike, dt: float) -> tuple[FloatArray, FloatArray]:
    """One-sided power spectral density of a signal (periodogram of the whole record).

    ``G(ω_k) = c_k |X_k|² / (N² Δω)`` with X the DFT of the mean-removed signal,
    ``Δω = 2π/(N Δt)`` and ``c_k = 2`` except 1 at ω = 0 and at the Nyquist frequency, so that
    ``Σ_k G(ω_k) Δω`` equals the variance of the signal (Parseval).

    Parameters
    ----------
    signal
        Samples [input unit], shape (N,).
    dt
        Sample interval Δt [s], > 0.

    Returns
    -------
    tuple of numpy.ndarray
        ω_k = k Δω [rad/s] and G [input unit²·s/rad], both shape (N//2 + 1,).
    """
    if not dt > 0:
        raise ValueError(f"dt must be > 0, got {dt!r}")
    u = np.asarray(signal, dtype=float)
    n = u.size
    spectrum = np.fft.rfft(u - u.mean())
    d_omega = 2.0 * np.pi / (n * dt)
    weight = np.full(spectrum.size, 2.0)
    weight[0] = 1.0
    if n % 2 == 0:
        weight[-1] = 1.0
    psd = weight * np.abs(spectrum) ** 2 / (n**2 * d_omega)
    return np.arange(spectrum.size, dtype=np.float64) * d_omega, np.asarray(psd, dtype=np.float64)


def _time_grid(duration: float, dt: float) -> FloatArray:
    if not duration > 0 or not dt > 0:
        raise ValueError(f"duration and dt must be > 0, got {duration!r} s and {dt!r} s")
    return np.arange(round(duration / dt), dtype=np.float64) * dt


def design_sweep(
    limit: AmplitudeLimit,
    f_start: float,
    f_end: float,
    duration: float,
    dt: float,
    amplitude: float | None = None,
    kind: str = "log",
    fade: float = 0.0,
    name: str = "u",
) -> DesignedInput:
    """Frequency sweep whose instantaneous amplitude respects ``A_max`` (seed 002's limit).

    The sweep of :func:`flexflight.simulate.inputs.linear_sweep` or
    :func:`~flexflight.simulate.inputs.log_sweep` (unit amplitude, cosine fades) is multiplied
    by the envelope ``min(amplitude, A_max(ω(τ)))``, with ω(τ) the instantaneous frequency
    (linear: ``ω_0 + (ω_1 − ω_0) τ/T``; log: ``ω_0 (ω_1/ω_0)^(τ/T)``).

    Parameters
    ----------
    limit
        Amplitude limit ``A_max(ω)``, see :func:`evaluate_limit`.
    f_start, f_end
        Start and end angular frequencies [rad/s].
    duration
        Sweep length T [s]; the grid is ``0, Δt, …`` up to T.
    dt
        Sample interval Δt [s].
    amplitude
        Requested amplitude [input unit]; ``None`` follows the limit everywhere.
    kind
        ``"log"`` or ``"linear"``.
    fade
        Fade-in/out length [s], 0 <= fade <= T/2.
    name
        Input name.

    Returns
    -------
    DesignedInput
        ``frequencies`` is ω(τ) per sample and ``amplitudes`` the envelope.
    """
    times = _time_grid(duration, dt)
    tau = times / duration
    if kind == "log":
        base = log_sweep(times, 1.0, f_start, f_end, 0.0, duration, fade)
        omega = f_start * (f_end / f_start) ** tau
    elif kind == "linear":
        base = linear_sweep(times, 1.0, f_start, f_end, 0.0, duration, fade)
        omega = f_start + (f_end - f_start) * tau
    else:
        raise ValueError(f"kind must be 'log' or 'linear', got {kind!r}")
    envelope = evaluate_limit(limit, omega)
    if amplitude is not None:
        envelope = np.minimum(envelope, amplitude)
    signal = envelope * base
    return DesignedInput(
        kind="sweep",
        names=(name,),
        times=times,
        signals=signal[np.newaxis],
        frequencies=(omega,),
        amplitudes=(envelope,),
        phases=(np.empty(0),),
        peak_factors=np.array([relative_peak_factor(signal)]),
    )


def _pulse_input(
    kind: str, limit: AmplitudeLimit, shape: FloatArray, times: FloatArray, name: str
) -> DesignedInput:
    """Scale a unit pulse input to ``min A_max`` over its effective band (energy >= ½ peak)."""
    dt = float(times[1] - times[0])
    omega = np.linspace(0.0, np.pi / dt, 2049)[1:]
    energy = np.abs(np.exp(-1j * np.outer(omega, times)) @ shape) ** 2
    band = omega[energy >= 0.5 * energy.max()]
    level = float(np.min(evaluate_limit(limit, band)))
    signal = level * shape
    return DesignedInput(
        kind=kind,
        names=(name,),
        times=times,
        signals=signal[np.newaxis],
        frequencies=(band,),
        amplitudes=(np.full(band.shape, level),),
        phases=(np.empty(0),),
        peak_factors=np.array([relative_peak_factor(signal)]),
    )


def design_doublet(
    limit: AmplitudeLimit,
    width: float,
    duration: float,
    dt: float,
    start: float = 1.0,
    name: str = "u",
) -> DesignedInput:
    """Doublet (±A for ``width`` [s] each, from ``start`` [s]) scaled to the amplitude limit.

    The level A is the smallest ``A_max(ω)`` over the doublet's effective band, the ω [rad/s]
    where its energy spectrum ``|U(ω)|²`` is at least half its peak (near 2.3/width).
    """
    times = _time_grid(duration, dt)
    return _pulse_input("doublet", limit, doublet(times, 1.0, start, width), times, name)


def design_3211(
    limit: AmplitudeLimit,
    unit: float,
    duration: float,
    dt: float,
    start: float = 1.0,
    name: str = "u",
) -> DesignedInput:
    """3-2-1-1 input (pulse lengths 3, 2, 1, 1 × ``unit`` [s]) scaled to the amplitude limit.

    The level is chosen as in :func:`design_doublet`, over the 3-2-1-1's effective band.
    """
    times = _time_grid(duration, dt)
    return _pulse_input("3211", limit, three_two_one_one(times, 1.0, start, unit), times, name)


def _refine_phases(
    times: FloatArray,
    amplitudes: FloatArray,
    omega: FloatArray,
    phases: FloatArray,
    iterations: int,
    clip: float,
) -> FloatArray:
    """Iterative clipping: clip the signal at ``clip``·peak, keep the new harmonic phases."""
    basis = np.exp(-1j * np.outer(omega, times))
    best = phases
    best_factor = relative_peak_factor(multisine(times, amplitudes, omega, phases))
    current = phases
    for _ in range(iterations):
        signal = multisine(times, amplitudes, omega, current)
        peak = clip * np.max(np.abs(signal))
        current = np.angle(basis @ np.clip(signal, -peak, peak))
        factor = relative_peak_factor(multisine(times, amplitudes, omega, current))
        if factor < best_factor:
            best, best_factor = current, factor
    return best


def orthogonal_multisine(
    limit: AmplitudeLimit,
    names: Sequence[str],
    period: float,
    band: tuple[float, float],
    dt: float,
    n_periods: int = 1,
    amplitude: float | None = None,
    refine_iterations: int = 0,
    clip: float = 0.9,
) -> DesignedInput:
    """Mutually orthogonal multisines for several simultaneous inputs (Morelli's OMS design).

    The harmonics ``ω_k = k ω_0``, ``ω_0 = 2π/period``, inside ``band`` are dealt out in turn
    (the j-th harmonic of the band to input ``j mod n_u``), so each input has its own
    interleaved set spanning the band and ``Σ_t u_i u_j = 0`` for i ≠ j over a whole number of
    periods. Each harmonic's amplitude is ``min(amplitude, A_max(ω_k))``; the phases are
    :func:`~flexflight.simulate.inputs.schroeder_phases` of the input's amplitudes, optionally
    refined by iterative clipping (kept only where the relative peak factor falls).

    Parameters
    ----------
    limit
        Amplitude limit ``A_max(ω)`` per harmonic, see :func:`evaluate_limit`.
    names
        Input names, n_u >= 1.
    period
        Base period T [s]; ω_0 = 2π/T [rad/s].
    band
        ``(ω_min, ω_max)`` [rad/s]; must hold at least n_u harmonics and lie below Nyquist.
    dt
        Sample interval Δt [s]; ``period/dt`` should be an integer for exact orthogonality.
    n_periods
        Record length in periods.
    amplitude
        Requested harmonic amplitude [input unit]; ``None`` follows the limit.
    refine_iterations
        Number of clipping iterations (0: Schroeder phases only).
    clip
        Clipping level as a fraction of the current peak, in (0, 1).

    Returns
    -------
    DesignedInput
        With the harmonics, amplitudes and phases of each input.
    """
    n_u = len(names)
    omega_0 = 2.0 * np.pi / period
    first = max(1, int(np.ceil(band[0] / omega_0 - 1e-9)))
    k = np.arange(first, int(np.floor(band[1] / omega_0 + 1e-9)) + 1)
    if n_u < 1 or k.size < n_u:
        raise ValueError(
            f"band {band} rad/s holds {k.size} harmonics of {omega_0:.4g} rad/s; "
            f"{n_u} inputs need at least one each"
        )
    if k[-1] * omega_0 >= np.pi / dt:
        raise ValueError(f"band {band} rad/s reaches the Nyquist frequency {np.pi / dt:.4g}")
    if not 0 < clip < 1:
        raise ValueError(f"clip must lie in (0, 1), got {clip!r}")
    times = np.arange(round(n_periods * period / dt), dtype=np.float64) * dt
    frequencies: list[FloatArray] = []
    amplitudes: list[FloatArray] = []
    phases: list[FloatArray] = []
    signals: list[FloatArray] = []
    for i in range(n_u):
        omega = np.asarray(k[i::n_u] * omega_0, dtype=np.float64)
        amp = evaluate_limit(limit, omega)
        if amplitude is not None:
            amp = np.minimum(amp, amplitude)
        phi = schroeder_phases(amp)
        if refine_iterations:
            phi = _refine_phases(times, amp, omega, phi, refine_iterations, clip)
        frequencies.append(omega)
        amplitudes.append(amp)
        phases.append(phi)
        signals.append(multisine(times, amp, omega, phi))
    stacked = np.array(signals)
    return DesignedInput(
        kind="multisine",
        names=tuple(names),
        times=times,
        signals=stacked,
        frequencies=tuple(frequencies),
        amplitudes=tuple(amplitudes),
        phases=tuple(phases),
        peak_factors=np.array([relative_peak_factor(s) for s in stacked]),
    )
