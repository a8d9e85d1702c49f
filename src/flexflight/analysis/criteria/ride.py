"""Ride quality: ISO 2631-1 frequency weightings, weighted r.m.s., VDV, MTVV, comfort bands, PSDs.

Weightings (ISO 2631-1:1997 Annex A, ISO 8041; ``notes/handling-qualities.md``
§7.1) are products of analogue factors in p = jω, ω_i = 2π f_i:

- band-limiting high-pass  Hh = p² / (p² + ω1 p/Q1 + ω1²) and low-pass
  Hl = ω2² / (p² + ω2 p/Q2 + ω2²), Q1 = Q2 = 1/√2;
- acceleration-velocity transition Ht = (1 + p/ω3) / (1 + p/(Q4 ω4) + p²/ω4²);
- upward step Hs = (1 + p/(Q5 ω5) + p²/ω5²) / (1 + p/(Q6 ω6) + p²/ω6²) · (ω5/ω6)²;
- gain K; an infinite frequency removes its term.

Parameters: ``handling/data/iso2631.yaml`` (the ISO 8041 table as reproduced
in the Larson Davis HVM200 manual, [V-doc]).

**Time histories** are weighted by a cascade of digital sections, each factor
discretized by the bilinear transform pre-warped at its own corner frequency
(f1, f2, f4, √(f5 f6)), so each corner is exact; a factor whose corner lies
at or above 0.45 of the sample rate cannot be represented and is left out,
with a note in the result (the 100 Hz band limit for sample rates below
222 Hz: it changes |W| by under 2 % below 0.2 fs).

Evaluation quantities (ISO 2631-1:1997 §6, [L]): a_w = [(1/T) ∫ a_w² dt]^{1/2};
running r.m.s. with exponential averaging τ = 1 s and MTVV its maximum; VDV =
[∫ a_w⁴ dt]^{1/4} [m/s^1.75]; crest factor = max |a_w| / a_w. The basic
method holds for crest factor ≤ 9; MTVV/a_w > 1.5 or VDV/(a_w T^{1/4}) > 1.75
call for the additional methods (noted). Comfort wording: Annex C ranges
(overlapping), [L], marked unconfirmed.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import scipy.signal
from numpy.typing import ArrayLike, NDArray

from flexflight.analysis.criteria.levels import read_data
from flexflight.analysis.criteria.result import UNCONFIRMED
from flexflight.errors import ModelError

FloatArray = NDArray[np.float64]
Q_BAND = 1.0 / np.sqrt(2.0)
"""Q1 = Q2 of the band-limiting filters."""
MAX_PREWARP_FRACTION = 0.45
"""A factor whose corner is at or above this fraction of the sample rate is left out."""


def _data() -> dict[str, Any]:
    return read_data("iso2631.yaml")


@dataclass(frozen=True)
class Weighting:
    """One ISO 2631-1 frequency weighting (frequencies [Hz], ``None`` = infinite).

    Parameters
    ----------
    name
        ``Wk``, ``Wd``, ``Wf``, ``Wc``, ``We``, ``Wj`` or ``Wb``.
    f1, f2, f3, f4, f5, f6
        Corner frequencies [Hz].
    Q4, Q5, Q6
        Quality factors [-].
    K
        Gain [-].
    use
        Where the standard applies it.
    """

    name: str
    f1: float
    f2: float
    f3: float | None
    f4: float | None
    Q4: float | None
    f5: float | None
    Q5: float | None
    f6: float | None
    Q6: float | None
    K: float
    use: str

    def factors(self) -> list[tuple[list[float], list[float], float]]:
        """Analogue factors as (numerator, denominator) in s [rad/s] and a corner [Hz]."""
        w1, w2 = 2 * np.pi * self.f1, 2 * np.pi * self.f2
        found = [
            ([1.0, 0.0, 0.0], [1.0, w1 / Q_BAND, w1**2], self.f1),
            ([w2**2], [1.0, w2 / Q_BAND, w2**2], self.f2),
        ]
        if self.f3 is not None or self.f4 is not None:
            num = [1.0 / (2 * np.pi * self.f3), 1.0] if self.f3 is not None else [1.0]
            den = [1.0]
            if self.f4 is not None and self.Q4 is not None:
                w4 = 2 * np.pi * self.f4
                den = [1.0 / w4**2, 1.0 / (self.Q4 * w4), 1.0]
            corner = self.f4 if self.f4 is not None else self.f3
            found.append((num, den, float(corner)))  # type: ignore[arg-type]
        if self.f5 is not None and self.f6 is not None and self.Q5 and self.Q6:
            w5, w6 = 2 * np.pi * self.f5, 2 * np.pi * self.f6
            gain = (w5 / w6) ** 2
            num = [gain / w5**2, gain / (self.Q5 * w5), gain]
            den = [1.0 / w6**2, 1.0 / (self.Q6 * w6), 1.0]
            found.append((num, den, float(np.sqrt(self.f5 * self.f6))))
        return found

    def response(self, frequencies: ArrayLike) -> NDArray[np.complex128]:
        """W(j 2π f) at frequencies f [Hz]."""
        s = 2j * np.pi * np.asarray(frequencies, dtype=float)
        value = np.full(s.shape, self.K, dtype=complex)
        for num, den, _ in self.factors():
            value = value * np.polyval(num, s) / np.polyval(den, s)
        return value

    def magnitude(self, frequencies: ArrayLike) -> FloatArray:
        """|W(j 2π f)| [-] at frequencies f [Hz]."""
        return np.asarray(np.abs(self.response(frequencies)))

    def digital(self, sample_rate: float) -> tuple[NDArray[np.float64], tuple[str, ...]]:
        """Second-order sections at ``sample_rate`` [Hz] and notes on factors left out."""
        sections, notes = [], []
        for num, den, corner in self.factors():
            if corner >= MAX_PREWARP_FRACTION * sample_rate:
                notes.append(
                    f"{self.name}: factor with corner {corner:g} Hz left out "
                    f"(>= {MAX_PREWARP_FRACTION:g} x sample rate {sample_rate:g} Hz)"
                )
                continue
            w0 = 2 * np.pi * corner
            warped = w0 / (2.0 * np.tan(w0 / (2.0 * sample_rate)))  # s = 2 fs' (z-1)/(z+1)
            b, a = scipy.signal.bilinear(num, den, fs=warped)
            sections.append(scipy.signal.tf2sos(b, a))
        sos = np.vstack(sections)
        sos[0, :3] *= self.K
        return sos, tuple(notes)


def weighting(name: str) -> Weighting:
    """The weighting ``name`` (``Wk`` ...) from the data file."""
    table = _data()["weightings"]
    if name not in table:
        raise ModelError(f"unknown ISO 2631 weighting {name!r}; known: {sorted(table)}")
    return Weighting(name=name, **table[name])


def weightings() -> tuple[str, ...]:
    """Names of the weightings in the data file."""
    return tuple(_data()["weightings"])


def apply_weighting(
    acceleration: ArrayLike, sample_rate: float, name: str
) -> tuple[FloatArray, tuple[str, ...]]:
    """Frequency-weighted acceleration a_w(t) [m/s²] and notes on factors left out.

    Parameters
    ----------
    acceleration
        Uniformly sampled acceleration [m/s²] (or angular acceleration [rad/s²] for We).
    sample_rate
        Samples per second [Hz].
    name
        Weighting name.
    """
    sos, notes = weighting(name).digital(sample_rate)
    return np.asarray(scipy.signal.sosfilt(sos, np.asarray(acceleration, dtype=float))), notes


def rms(signal: ArrayLike) -> float:
    """Root mean square [signal unit]."""
    x = np.asarray(signal, dtype=float)
    return float(np.sqrt(np.mean(x * x)))


def vdv(signal: ArrayLike, sample_rate: float) -> float:
    """Vibration dose value [∫ x⁴ dt]^{1/4} [m/s^1.75 for x in m/s²] (rectangle rule)."""
    x = np.asarray(signal, dtype=float)
    return float((np.sum(x**4) / sample_rate) ** 0.25)


def crest_factor(signal: ArrayLike) -> float:
    """max |x| / rms(x) [-]; 0 for a signal that is zero throughout."""
    x = np.asarray(signal, dtype=float)
    level = rms(x)
    return float(np.max(np.abs(x)) / level) if level > 0.0 else 0.0


def running_rms(signal: ArrayLike, sample_rate: float, tau: float = 1.0) -> FloatArray:
    """Running r.m.s. with exponential averaging [(1/τ) ∫ x² e^{(t-t0)/τ} dt]^{1/2} [signal unit].

    Exact recursion for a signal held over each sample:
    y_n = e^{-Δt/τ} y_{n-1} + (1 - e^{-Δt/τ}) x_n².
    """
    x = np.asarray(signal, dtype=float)
    decay = np.exp(-1.0 / (sample_rate * tau))
    mean_square = scipy.signal.lfilter([1.0 - decay], [1.0, -decay], x * x)
    return np.asarray(np.sqrt(mean_square))


def mtvv(signal: ArrayLike, sample_rate: float, tau: float = 1.0) -> float:
    """Maximum transient vibration value: the largest running r.m.s. (τ = 1 s) [signal unit]."""
    return float(np.max(running_rms(signal, sample_rate, tau)))


@dataclass(frozen=True)
class ComfortBand:
    """One ISO 2631-1 Annex C comfort range.

    Parameters
    ----------
    low, high
        Range of a_w [m/s²] (``high`` inf for the last).
    wording
        The reaction (``a little uncomfortable``).
    confirmed
        Whether the range was read in the standard.
    """

    low: float
    high: float
    wording: str
    confirmed: bool


def comfort(weighted_rms: float) -> tuple[ComfortBand, ...]:
    """Every Annex C comfort band whose (overlapping) range holds a_w [m/s²]."""
    data = _data()["comfort"]
    found = []
    for band in data["bands"]:
        high = float("inf") if band["high"] is None else band["high"]
        if band["low"] <= weighted_rms < high:
            found.append(ComfortBand(band["low"], high, band["wording"], bool(data["confirmed"])))
    return tuple(found)


def psd(
    signal: ArrayLike, sample_rate: float, segment: float | None = None
) -> tuple[FloatArray, FloatArray]:
    """One-sided Welch PSD (Hann, 50 % overlap) [signal unit²/Hz] at frequencies [Hz].

    Parameters
    ----------
    signal
        Uniformly sampled signal.
    sample_rate
        [Hz].
    segment
        Segment length [s]; a quarter of the record (at most) when omitted.
    """
    x = np.asarray(signal, dtype=float)
    n = x.size // 4 if segment is None else round(segment * sample_rate)
    f, p = scipy.signal.welch(x, fs=sample_rate, window="hann", nperseg=max(8, min(n, x.size)))
    return np.asarray(f), np.asarray(p)


def rms_from_psd(frequencies: ArrayLike, density: ArrayLike, name: str | None = None) -> float:
    """r.m.s. [unit] from a one-sided PSD [unit²/Hz], weighted by |W(f)|² when ``name`` is given."""
    f, s = np.asarray(frequencies, dtype=float), np.asarray(density, dtype=float)
    if name is not None:
        s = s * weighting(name).magnitude(f) ** 2
    return float(np.sqrt(np.trapezoid(s, f)))


@dataclass(frozen=True)
class RideResult:
    """Ride-quality quantities of one acceleration record.

    Parameters
    ----------
    weighting
        Weighting used.
    factor
        Axis multiplying factor k [-] applied to a_w (ISO 2631-1 §8.2 / §9.2).
    weighted_rms
        k a_w [m/s²].
    vdv
        k VDV [m/s^1.75].
    mtvv
        k MTVV [m/s²].
    crest_factor
        [-].
    duration
        T [s].
    comfort
        Annex C bands holding k a_w.
    notes
        Method limits, factors left out, unconfirmed ranges.
    """

    weighting: str
    factor: float
    weighted_rms: float
    vdv: float
    mtvv: float
    crest_factor: float
    duration: float
    comfort: tuple[ComfortBand, ...]
    notes: tuple[str, ...]

    @property
    def comfort_wording(self) -> str:
        """The comfort reactions joined by ``/`` (overlapping ranges give two)."""
        return " / ".join(b.wording for b in self.comfort)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict with units in the keys."""
        return {
            "weighting": self.weighting,
            "factor": self.factor,
            "weighted_rms_m_s2": self.weighted_rms,
            "vdv_m_s175": self.vdv,
            "mtvv_m_s2": self.mtvv,
            "crest_factor": self.crest_factor,
            "duration_s": self.duration,
            "comfort": self.comfort_wording,
            "comfort_confirmed": all(b.confirmed for b in self.comfort),
            "notes": list(self.notes),
        }


def ride_quality(
    acceleration: ArrayLike,
    sample_rate: float,
    weighting_name: str = "Wk",
    *,
    factor: float = 1.0,
) -> RideResult:
    """Weighted r.m.s., VDV, MTVV, crest factor and comfort band of an acceleration record.

    Parameters
    ----------
    acceleration
        Uniformly sampled acceleration at the station [m/s²] (e.g. ``az_pilot``).
    sample_rate
        [Hz].
    weighting_name
        ``Wk`` (vertical), ``Wd`` (lateral/longitudinal), ``Wf`` (motion sickness) ...
    factor
        Axis multiplying factor k (1.4 for x, y health, 1 for comfort at the seat).
    """
    a_w, notes = apply_weighting(acceleration, sample_rate, weighting_name)
    duration = a_w.size / sample_rate
    value, dose, peak = rms(a_w), vdv(a_w, sample_rate), mtvv(a_w, sample_rate)
    crest = crest_factor(a_w)
    found = list(notes)
    if crest > 9.0:
        found.append(f"crest factor {crest:.3g} > 9: the basic method does not hold")
    if value == 0.0:
        found.append("the weighted acceleration is zero throughout (no motion on this axis)")
    elif peak / value > 1.5 or dose / (value * duration**0.25) > 1.75:
        found.append("MTVV/a_w > 1.5 or VDV/(a_w T^0.25) > 1.75: use the additional methods")
    bands = comfort(factor * value)
    if not all(b.confirmed for b in bands):
        found.append(f"comfort ranges (ISO 2631-1 Annex C): {UNCONFIRMED}")
    return RideResult(
        weighting_name,
        factor,
        factor * value,
        factor * dose,
        factor * peak,
        crest,
        duration,
        bands,
        tuple(found),
    )
