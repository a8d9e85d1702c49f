"""Parameter covariance when the residuals are not white (Morelli & Klein).

``shared/notes/system-identification.md`` §2.7: with residual autocorrelation R̂_vv(k) the
covariance of a least-squares or output-error estimate is

``Cov = M⁻¹ [ Σ_i Σ_j S_iᵀ W R̂_vv(i−j) W S_j ] M⁻¹``,  ``M = Σ_i S_iᵀ W S_i``

(W = R⁻¹ for output error, W = I and S = X for regression, W = B⁻¹ and S = ∂ν/∂θ, the
innovation sensitivities, for filter error). The double sum is evaluated as
``Σ_a Σ_i (W S)_{i,a}ᵀ Z_{i,a}`` with ``Z_{i,a} = Σ_b Σ_k r_ab(k) (W S)_{i+k,b}``: one FFT
convolution per output pair over the time axis, O(n_y² n_p N log N), not an O(N²) loop.

The unbiased autocorrelation ``r_ab(k) = 1/(N−k) Σ_i v_a(i) v_b(i+k)`` is noisy at large lags
(few products), so the sum is truncated at a lag L: by default twice the first lag at which
the normalized autocorrelation of every output has fallen inside the white-noise 95 % band
±2/√N. For a first-order (exponential) correlation this keeps all but about e^{-2 ln(√N/2)}
of the correlation area (< 0.5 % for N ≥ 100).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray
from scipy.signal import fftconvolve

from flexflight.errors import IdentificationError

FloatArray = NDArray[np.float64]


def residual_correlation(residuals: FloatArray, lags: int) -> FloatArray:
    """Unbiased residual auto- and cross-correlation ``r_ab(k) = E[v_a(i) v_b(i+k)]``.

    Parameters
    ----------
    residuals
        v, shape (N, n_y) [output units].
    lags
        Largest lag L [samples], 0 ≤ L < N.

    Returns
    -------
    FloatArray
        r, shape (2L+1, n_y, n_y) [output units²]; index ``k + L`` holds lag k = −L … L.
    """
    v = np.asarray(residuals, dtype=float)
    n = v.shape[0]
    if not 0 <= lags < n:
        raise IdentificationError(f"residual_correlation: lags={lags} must lie in [0, {n - 1}]")
    size = 1 << int(np.ceil(np.log2(2 * n)))
    spectrum = np.fft.rfft(v, size, axis=0)
    # c[m, a, b] = Σ_i v_a(i) v_b(i + m) for m = 0 … L (circular FFT, zero padded: exact)
    cross = np.fft.irfft(np.conj(spectrum)[:, :, None] * spectrum[:, None, :], size, axis=0)
    positive = cross[: lags + 1] / (n - np.arange(lags + 1))[:, None, None]
    negative = np.swapaxes(positive[1:], 1, 2)[::-1]  # r_ab(−k) = r_ba(k)
    return np.asarray(np.concatenate([negative, positive], axis=0))


def automatic_lags(residuals: FloatArray) -> int:
    """Truncation lag L [samples]: twice the first lag inside ±2/√N for every output."""
    v = np.asarray(residuals, dtype=float)
    n = v.shape[0]
    limit = n - 1
    r = residual_correlation(v, limit)[limit:]
    variance = np.diagonal(r[0]).copy()
    variance[variance <= 0] = 1.0
    normalized = np.abs(np.diagonal(r, axis1=1, axis2=2)) / variance
    inside = np.all(normalized < 2.0 / np.sqrt(n), axis=1)
    first = int(np.argmax(inside[1:])) + 1 if np.any(inside[1:]) else limit
    return int(min(limit, 2 * first))


def coloured_information(
    sensitivities: FloatArray,
    residuals: FloatArray,
    weights: FloatArray,
    lags: int | None = None,
) -> FloatArray:
    """``Σ_i Σ_j S_iᵀ W R̂_vv(i−j) W S_j`` for one record.

    Parameters
    ----------
    sensitivities
        S = ∂y/∂θ, shape (N, n_y, n_p) [output unit / parameter unit].
    residuals
        v, shape (N, n_y) [output units].
    weights
        Diagonal of W (R⁻¹ for output error, ones for regression), shape (n_y,), or the
        whole symmetric W (B⁻¹ for filter error), shape (n_y, n_y).
    lags
        Truncation lag L [samples]; None: :func:`automatic_lags`.

    Returns
    -------
    FloatArray
        Shape (n_p, n_p) [1/parameter unit²]; equals ``M`` when the residuals are white with
        covariance W⁻¹ (then Cov = M⁻¹, the Cramér–Rao bound).
    """
    s = np.asarray(sensitivities, dtype=float)
    v = np.asarray(residuals, dtype=float)
    w = np.asarray(weights, dtype=float)
    n, n_y, n_p = s.shape
    if v.shape != (n, n_y) or w.shape not in ((n_y,), (n_y, n_y)):
        raise IdentificationError(
            f"coloured_information: sensitivities {s.shape}, residuals {v.shape} and weights "
            f"{w.shape} must be (N, n_y, n_p), (N, n_y) and (n_y,) or (n_y, n_y)"
        )
    lag = automatic_lags(v) if lags is None else min(int(lags), n - 1)
    r = residual_correlation(v, lag)
    weighted = s * w[None, :, None] if w.ndim == 1 else np.einsum("ab,nbp->nap", w, s)
    total = np.zeros((n_p, n_p))
    for a in range(n_y):
        z = np.zeros((n, n_p))
        for b in range(n_y):
            # Z_i = Σ_k r_ab(k) WS_{i+k,b} = (h * WS_b)_i with h[m + L] = r_ab(−m)
            kernel = r[::-1, a, b]
            full = fftconvolve(weighted[:, b, :], kernel[:, None], axes=0)
            z += full[lag : lag + n]
        total += weighted[:, a, :].T @ z
    return np.asarray(0.5 * (total + total.T))
