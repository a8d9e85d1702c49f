"""Biodynamic-coupling detector for recorded or simulated runs (seed 001 Fig. 4, notes §6.2).

Seed 001 (case study 2) recognises biodynamic coupling by "a resonant peak
in the power spectrum of the pilot's stick inputs at the frequency of one or
more of the dynamic elastic modes", outside the pilot's voluntary band, and
shows it segment by segment (Fig. 4: early segment voluntary only, later
segments with growing stick content at the first antisymmetric mode).
``notes/handling-qualities.md`` §6.2 gives the procedure followed here:

1. Welch PSD (Hann, 50 % overlap) of the stick S_δδ and the seat
   acceleration S_aa, cross-spectrum S_aδ, coherence γ² = |S_aδ|²/(S_aa S_δδ).
2. f0 = the main peak of the stick PSD over the whole run below ``cutoff``
   (seed 001's normalization frequency, "peak in voluntary pilot input
   frequency spectrum"; searched below the cutoff because in a well-developed
   coupling the stick PSD peaks at the mode itself); the voluntary band ends
   at ``max(voluntary_factor · f0, cutoff)`` (defaults 3 f0 and 1.5 Hz, the
   upper end of §6.2 item 3's voluntary band < ~1–1.5 Hz).
3. Elastic-mode frequencies: given (from the structural model), or the
   resonant peaks of the whole-run acceleration PSD between the voluntary
   band and ``max_frequency``. A stick resonance — e.g. the neuromuscular
   mode of the precision pilot model — drives an acceleration peak through
   the rigid aircraft that looks like a mode; with ``mode_margin_db`` set, a
   peak counts only when the acceleration's peak-to-baseline ratio exceeds
   the stick's by that margin. The margin is off by default because a
   developed coupling also puts the mode's peak into the stick (then the two
   ratios are alike); prefer giving the model's elastic frequencies.
4. Per segment and elastic frequency f_i: the stick PSD's largest value
   within ``f_i (1 ± frequency_tolerance)`` against a baseline — the straight
   line in log–log through the PSD at the shoulders ``f_i / SHOULDER`` and
   ``f_i · SHOULDER`` (so a power-law spectrum gives 0 dB) — is the
   peak-to-baseline ratio [dB]; the segment is **flagged** when that ratio is
   at least ``peak_db`` and γ² at the peak is at least
   ``coherence_threshold`` (§6.2: ~0.5–0.75; 0.75 in ``ExampleLong.m``; the
   default here 0.5). The BDFT gain |S_aδ/S_aa|(f_i) is reported as evidence.

Thresholds are engineering choices (§6.2 is a recommended procedure, not a
standard): the defaults are stated in :class:`DetectorSettings`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.signal
from numpy.typing import ArrayLike, NDArray

from flexflight.errors import ModelError

FloatArray = NDArray[np.float64]

SHOULDER = 1.6
"""Baseline shoulders lie at f_i/SHOULDER and f_i·SHOULDER."""


@dataclass(frozen=True)
class DetectorSettings:
    """Thresholds and windows of the detector.

    Parameters
    ----------
    segment
        Segment length [s] (seed 001 Fig. 4 shows three segments of one run).
    window
        Welch window length [s]; ≥ 4 periods of the slowest voluntary motion (§6.2).
    voluntary_factor
        The voluntary band ends at ``voluntary_factor · f0`` ...
    cutoff
        ... or at ``cutoff`` [Hz], whichever is higher.
    coherence_threshold
        Least γ² [-] at the stick peak.
    peak_db
        Least peak-to-baseline ratio [dB] of the stick PSD.
    frequency_tolerance
        Relative half-width of the search around each elastic frequency [-].
    max_frequency
        Highest elastic-mode frequency searched in the acceleration PSD [Hz]
        (§6.2: passive feedthrough ≈ 2–8 Hz).
    mode_margin_db
        How much higher [dB] the acceleration's peak ratio must be than the
        stick's for a found mode (``None``: no such test).
    """

    segment: float = 30.0
    window: float = 8.0
    voluntary_factor: float = 3.0
    cutoff: float = 1.5
    coherence_threshold: float = 0.5
    peak_db: float = 6.0
    frequency_tolerance: float = 0.15
    max_frequency: float = 10.0
    mode_margin_db: float | None = None


@dataclass(frozen=True)
class SegmentResult:
    """Evidence of one segment.

    Parameters
    ----------
    index
        Segment number from 0.
    start, stop
        Time span [s] from the record's start.
    frequencies
        Welch frequencies [Hz].
    stick_psd, acceleration_psd
        S_δδ [stick unit²/Hz] and S_aa [(m/s²)²/Hz].
    coherence
        γ² [-].
    mode_frequency
        Elastic frequency [Hz] with the strongest evidence (nan: none checked).
    peak_frequency
        Where the stick PSD peaks near it [Hz].
    peak_ratio_db
        Stick PSD peak over its baseline [dB].
    peak_coherence
        γ² at the peak [-].
    feedthrough_gain
        |S_aδ/S_aa| at the peak [stick unit/(m/s²)].
    flagged
        True when the segment shows biodynamic coupling.
    reason
        Why (or why not), in words.
    """

    index: int
    start: float
    stop: float
    frequencies: FloatArray
    stick_psd: FloatArray
    acceleration_psd: FloatArray
    coherence: FloatArray
    mode_frequency: float
    peak_frequency: float
    peak_ratio_db: float
    peak_coherence: float
    feedthrough_gain: float
    flagged: bool
    reason: str


@dataclass(frozen=True)
class DetectorResult:
    """Per-segment results of one run.

    Parameters
    ----------
    segments
        One :class:`SegmentResult` per segment.
    f0
        Main peak of the whole-run stick PSD [Hz].
    voluntary_limit
        Upper end of the voluntary band [Hz].
    elastic_frequencies
        Frequencies checked [Hz] (given or found).
    settings
        The settings used.
    """

    segments: tuple[SegmentResult, ...]
    f0: float
    voluntary_limit: float
    elastic_frequencies: tuple[float, ...]
    settings: DetectorSettings = field(default_factory=DetectorSettings)

    @property
    def flagged(self) -> bool:
        """True when any segment is flagged."""
        return any(s.flagged for s in self.segments)

    @property
    def flagged_segments(self) -> tuple[int, ...]:
        """Indices of the flagged segments."""
        return tuple(s.index for s in self.segments if s.flagged)

    def table(self) -> list[list[object]]:
        """Rows: segment, span [s], f_i [Hz], peak [Hz], ratio [dB], γ², gain, flagged."""
        return [
            [
                s.index,
                f"{s.start:.1f}–{s.stop:.1f}",
                s.mode_frequency,
                s.peak_frequency,
                s.peak_ratio_db,
                s.peak_coherence,
                s.feedthrough_gain,
                "yes" if s.flagged else "no",
            ]
            for s in self.segments
        ]


def _welch(
    stick: FloatArray, acceleration: FloatArray, rate: float, window: float
) -> tuple[FloatArray, ...]:
    n = max(16, min(round(window * rate), stick.size))
    options = {"fs": rate, "window": "hann", "nperseg": n, "noverlap": n // 2}
    f, s_dd = scipy.signal.welch(stick, **options)
    _, s_aa = scipy.signal.welch(acceleration, **options)
    _, s_ad = scipy.signal.csd(acceleration, stick, **options)
    denominator = np.where(s_aa * s_dd > 0.0, s_aa * s_dd, np.inf)
    return f, s_dd, s_aa, s_ad, np.abs(s_ad) ** 2 / denominator


def _level(f: FloatArray, p: FloatArray, at: float, half_width: float) -> float:
    inside = (f >= at * (1 - half_width)) & (f <= at * (1 + half_width))
    if not np.any(inside):
        return float(np.interp(at, f, p))
    return float(np.median(p[inside]))


def peak_ratio(f: FloatArray, p: FloatArray, at: float, tolerance: float) -> tuple[float, float]:
    """(peak frequency [Hz], peak-to-baseline ratio [dB]) of PSD ``p`` near ``at`` [Hz].

    Baseline: straight line in log–log through the median PSD around the
    shoulders ``at/SHOULDER`` and ``at·SHOULDER`` (± ``tolerance``/2 relative).
    """
    inside = np.nonzero((f >= at * (1 - tolerance)) & (f <= at * (1 + tolerance)))[0]
    if inside.size == 0:
        return float("nan"), float("nan")
    i = int(inside[np.argmax(p[inside])])
    low, high = at / SHOULDER, at * SHOULDER
    p_low, p_high = _level(f, p, low, tolerance / 2), _level(f, p, high, tolerance / 2)
    if min(p_low, p_high, p[i]) <= 0.0:
        return float(f[i]), float("nan")
    slope = np.log(p_high / p_low) / np.log(high / low)
    baseline = p_low * (f[i] / low) ** slope
    return float(f[i]), float(10.0 * np.log10(p[i] / baseline))


def _elastic_from_acceleration(
    f: FloatArray, s_aa: FloatArray, s_dd: FloatArray, limit: float, settings: DetectorSettings
) -> tuple[float, ...]:
    peaks, _ = scipy.signal.find_peaks(s_aa)
    found = []
    tolerance = settings.frequency_tolerance
    for i in peaks:
        if not limit * (1 + tolerance) < f[i] <= settings.max_frequency:
            continue
        _, ratio = peak_ratio(f, s_aa, float(f[i]), tolerance)
        _, stick_ratio = peak_ratio(f, s_dd, float(f[i]), tolerance)
        margin = settings.mode_margin_db
        explained = margin is not None and bool(
            np.isfinite(stick_ratio) and ratio - stick_ratio < margin
        )
        if np.isfinite(ratio) and ratio >= settings.peak_db and not explained:
            found.append((float(s_aa[i]), float(f[i])))
    return tuple(freq for _, freq in sorted(found, reverse=True)[:3])


def detect_coupling(
    stick: ArrayLike,
    acceleration: ArrayLike,
    sample_rate: float,
    *,
    elastic_frequencies: ArrayLike | None = None,
    settings: DetectorSettings | None = None,
) -> DetectorResult:
    """Detect biodynamic coupling segment by segment.

    Parameters
    ----------
    stick
        Stick deflection in the axis under study (lateral) [any unit], uniform samples.
    acceleration
        Seat acceleration along the matching axis (lateral) [m/s²], same samples.
    sample_rate
        [Hz].
    elastic_frequencies
        Elastic-mode frequencies [Hz]; found from the acceleration PSD when omitted.
    settings
        Thresholds and windows (:class:`DetectorSettings` defaults when omitted).

    Returns
    -------
    DetectorResult
        One result per whole segment (a shorter remainder is merged into the last).

    Raises
    ------
    ModelError
        When the signals differ in length or are shorter than one Welch window.
    """
    config = settings or DetectorSettings()
    d = np.asarray(stick, dtype=float)
    a = np.asarray(acceleration, dtype=float)
    if d.shape != a.shape or d.ndim != 1:
        raise ModelError(
            f"stick and acceleration must be 1-D of equal length, got {d.shape}, {a.shape}"
        )
    if d.size < config.window * sample_rate:
        raise ModelError(f"the record ({d.size / sample_rate:g} s) is shorter than one window")
    d, a = d - d.mean(), a - a.mean()
    f, s_dd, s_aa, _, _ = _welch(d, a, sample_rate, config.window)
    voluntary = (f > 0.0) & (f <= config.cutoff)
    f0 = float(f[voluntary][np.argmax(s_dd[voluntary])])
    limit = max(config.voluntary_factor * f0, config.cutoff)
    modes = (
        _elastic_from_acceleration(f, s_aa, s_dd, limit, config)
        if elastic_frequencies is None
        else tuple(float(x) for x in np.atleast_1d(elastic_frequencies))
    )
    checked = tuple(m for m in modes if m > limit)
    length = round(config.segment * sample_rate)
    count = max(1, d.size // length)
    segments = []
    for k in range(count):
        lo = k * length
        hi = d.size if k == count - 1 else (k + 1) * length
        segments.append(_segment(k, lo, hi, d, a, sample_rate, checked, config))
    return DetectorResult(tuple(segments), f0, limit, checked, config)


def _segment(
    index: int,
    lo: int,
    hi: int,
    d: FloatArray,
    a: FloatArray,
    rate: float,
    modes: tuple[float, ...],
    config: DetectorSettings,
) -> SegmentResult:
    f, s_dd, s_aa, s_ad, gamma = _welch(d[lo:hi], a[lo:hi], rate, config.window)
    best = (float("nan"), float("nan"), float("nan"), float("nan"), float("nan"))
    for mode in modes:
        peak, ratio = peak_ratio(f, s_dd, mode, config.frequency_tolerance)
        if not np.isfinite(ratio):
            continue
        i = int(np.argmin(np.abs(f - peak)))
        gain = float(np.abs(s_ad[i]) / s_aa[i]) if s_aa[i] > 0.0 else float("nan")
        if not np.isfinite(best[2]) or ratio > best[2]:
            best = (mode, peak, ratio, float(gamma[i]), gain)
    mode, peak, ratio, coherence, gain = best
    if not modes:
        flagged, reason = False, "no elastic-mode frequency above the voluntary band"
    elif not np.isfinite(ratio):
        flagged, reason = False, "no stick PSD at the elastic frequencies"
    else:
        strong, coherent = ratio >= config.peak_db, coherence >= config.coherence_threshold
        flagged = strong and coherent
        reason = (
            f"stick peak {ratio:+.1f} dB at {peak:.2f} Hz (elastic mode {mode:.2f} Hz), "
            f"γ² = {coherence:.2f}: "
            + (
                "resonant, coherent with the seat acceleration"
                if flagged
                else ("no resonant peak" if not strong else "peak not coherent with the seat")
            )
        )
    return SegmentResult(
        index,
        lo / rate,
        hi / rate,
        f,
        s_dd,
        s_aa,
        gamma,
        mode,
        peak,
        ratio,
        coherence,
        gain,
        bool(flagged),
        reason,
    )
