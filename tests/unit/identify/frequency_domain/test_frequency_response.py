"""Frequency-response estimation (CIFER-style) against known linear systems.

Sources: the formulas of ``shared/notes/system-identification.md`` §2.1–2.3 (Tischler & Remple
2012; Bendat & Piersol) and seed 002 eq. 2 (Theodore et al., AIAA 2008) for the window rule.
The exact responses come from ``scipy.signal.freqresp`` of the simulated system.

Tolerances: ε_r is the normalized standard deviation of |Ĥ| (and of ∠Ĥ in rad) due to noise
(Bendat & Piersol), so a noisy estimate should lie within a few ε_r of the truth; we allow
4 ε_r plus a small allowance for the leakage bias of finite windows, which ε_r does not cover.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy import signal

from flexflight.errors import IdentificationError, ModelError
from flexflight.identify.frequency_domain.frequency_response import (
    WindowLengthWarning,
    estimate_frequency_response,
    estimate_frequency_response_from_data,
    minimum_window_length,
    overlap_error_factor,
    taper,
)
from flexflight.model.flight_data import FlightData, Maneuver
from flexflight.simulate.inputs import log_sweep

DT = 0.02  # 50 Hz
TIMES = np.arange(0.0, 120.0, DT)
# Second-order mode (ζ = 0.3, ω_n = 3 rad/s) times a first-order lag at 8 rad/s.
SYSTEM = signal.lti([24.0 * 9.0], np.polymul([1.0, 1.8, 9.0], [1.0, 8.0]))
OMEGA = np.logspace(np.log10(0.5), np.log10(12.0), 40)


def _exact(system: signal.lti, omega: np.ndarray) -> np.ndarray:
    return signal.freqresp(system, omega)[1]


def _sweep() -> np.ndarray:
    return log_sweep(TIMES, 1.0, 0.2, 20.0, 0.0, TIMES[-1], fade=2.0)


def _respond(system: signal.lti, u: np.ndarray) -> np.ndarray:
    return signal.lsim(system, u, TIMES)[1]


def test_hann_power_normalisation_and_welch_factor() -> None:
    """U = mean(w²) = 3/8 for Hann; 50 % overlap gives C_ε² ≈ 0.53 (note §2.1: C_ε ≈ 0.73)."""
    w = taper(4001)
    assert np.mean(w**2) == pytest.approx(3 / 8, rel=1e-3)
    k = 200
    v = overlap_error_factor(w, 2000, k)
    # n_d = T_rec/T_win ≈ k/2 non-overlapped windows; C_ε² = v·n_d.
    assert np.sqrt(v * k / 2) == pytest.approx(0.73, abs=0.01)


def test_noise_free_estimate_matches_exact_and_scipy_h1() -> None:
    """Noise-free: within 0.1 dB and 1° of the exact response where γ² > 0.99 (issue 5)."""
    u = _sweep()
    y = _respond(SYSTEM, u)
    # 40 s windows: the leakage bias near the ζ = 0.3 peak is then below 0.1 dB / 1°.
    omega = OMEGA[OMEGA < 8.0]
    estimate = estimate_frequency_response(TIMES, {"u": u}, {"y": y}, omega, [40.0])
    h = estimate.pair("y", "u")
    exact = _exact(SYSTEM, omega)
    high = estimate.coherence[0, 0] > 0.99
    assert high.sum() > 25
    error_db = 20 * np.log10(np.abs(h[high] / exact[high]))
    error_deg = np.degrees(np.angle(h[high] / exact[high]))
    assert np.max(np.abs(error_db)) < 0.1
    assert np.max(np.abs(error_deg)) < 1.0
    # scipy.signal.csd/welch with the same Hann window and 80 % overlap: H1 = P_uy / P_uu.
    n = round(20.0 / DT)
    f, p_uy = signal.csd(u, y, fs=1 / DT, window="hann", nperseg=n, noverlap=int(0.8 * n))
    _, p_uu = signal.welch(u, fs=1 / DT, window="hann", nperseg=n, noverlap=int(0.8 * n))
    on_grid = (2 * np.pi * f > 1.0) & (2 * np.pi * f < 12.0)
    reference = estimate_frequency_response(
        TIMES, {"u": u}, {"y": y}, 2 * np.pi * f[on_grid], [20.0]
    ).pair("y", "u")
    np.testing.assert_allclose(reference, (p_uy / p_uu)[on_grid], rtol=2e-2)


def test_noisy_estimate_within_random_error_and_coherence_drops() -> None:
    """With output noise the scatter stays within 4 ε_r; γ² falls as the SNR falls.

    ε_r covers the random (noise) error only, so the noisy estimate is compared with the
    noise-free one of the same window (whose leakage bias is the same); 4 ε_r bounds a
    normal deviate except with probability 6e-5 per frequency.
    """
    rng = np.random.default_rng(1)
    u = _sweep()
    y = _respond(SYSTEM, u)
    clean = estimate_frequency_response(TIMES, {"u": u}, {"y": y}, OMEGA, [20.0]).pair("y", "u")
    coherence = []
    for noise in (0.0, 0.05, 0.3):
        measured = y + noise * np.std(y) * rng.standard_normal(y.size)
        estimate = estimate_frequency_response(TIMES, {"u": u}, {"y": measured}, OMEGA, [20.0])
        h, eps = estimate.pair("y", "u"), estimate.random_error[0, 0]
        resolved = np.isfinite(h)
        relative = np.abs(h[resolved] / clean[resolved] - 1)
        assert np.all(relative <= 4 * eps[resolved] + 1e-9)
        coherence.append(np.nanmean(estimate.coherence[0, 0]))
    # Noise-free γ² < 1 only through leakage near the peak (band mean 0.985 for 20 s).
    assert coherence[0] > 0.98
    assert coherence[0] > coherence[1] > coherence[2]


def test_mimo_conditioning_recovers_correlated_inputs() -> None:
    """Two partially correlated inputs: SISO H1 is biased, the conditioned H is not.

    Bendat & Piersol ch. 7 / note §2.2: with u2 = 0.7 u1 + 0.7 e2 the SISO estimate of y/u1
    absorbs 0.7·G2 and is off by tens of percent; H = G_uu^{-1} G_uy removes it.
    """
    rng = np.random.default_rng(2)
    b, a = signal.butter(2, 2.0 * DT)  # ~1 Hz band-limited noise inputs
    e1, e2 = (signal.lfilter(b, a, rng.standard_normal(TIMES.size)) for _ in range(2))
    u1, u2 = e1, 0.7 * e1 + 0.7 * e2  # cross-correlation ≈ 0.7
    g1 = signal.lti([4.0], [1.0, 2.0])
    g2 = signal.lti([3.0, 0.0], [1.0, 1.0, 4.0])
    y = _respond(g1, u1) + _respond(g2, u2)
    omega = np.logspace(0.0, 1.0, 20)
    estimate = estimate_frequency_response(
        TIMES, {"u1": u1, "u2": u2}, {"y": y}, omega, [20.0, 40.0]
    )

    for name, system in (("u1", g1), ("u2", g2)):
        exact = _exact(system, omega)
        # Noise-free, so the remaining error is the leakage of finite windows on random
        # inputs (a few % in the median, up to ~20 % at single frequencies near 2 rad/s).
        assert np.median(np.abs(estimate.pair("y", name) / exact - 1)) < 0.05
        siso = estimate_frequency_response(
            TIMES, {name: u1 if name == "u1" else u2}, {"y": y}, omega, [20.0]
        ).pair("y", name)
        assert np.median(np.abs(siso / exact - 1)) > 0.3
    assert np.all(estimate.multiple_coherence[0] > 0.95)  # noise-free: leakage only


def test_composite_at_least_as_accurate_as_best_single_window() -> None:
    """RMS relative error over ω of the composite ≤ that of the best single window.

    The band 1.3–8 rad/s is resolved by every window (ω >= 4π/T_win) and well excited by the
    sweep; the composite's random error is also no larger than the smallest window's.
    """
    rng = np.random.default_rng(3)
    u = _sweep()
    y = _respond(SYSTEM, u)
    measured = y + 0.1 * np.std(y) * rng.standard_normal(y.size)
    omega = np.logspace(np.log10(1.3), np.log10(8.0), 30)
    exact = _exact(SYSTEM, omega)
    estimate = estimate_frequency_response(
        TIMES, {"u": u}, {"y": measured}, omega, [10.0, 20.0, 40.0, 60.0]
    )

    def rms(h: np.ndarray) -> float:
        return float(np.sqrt(np.mean(np.abs(h / exact - 1) ** 2)))

    singles = [rms(estimate.window_response[k, 0, 0]) for k in range(4)]
    assert rms(estimate.response[0, 0]) <= min(singles)
    ds = estimate.to_xarray()
    assert ds["coherence"].dims == ("output", "input", "frequency")
    assert ds["frequency"].attrs["units"] == "rad/s"


def test_window_rule_warns_for_short_window_on_lightly_damped_mode() -> None:
    """ζ = 0.01, ω_n = 10 rad/s needs 11/(ζω) = 110 s (seed 002 eq. 2); 40 s windows warn."""
    assert minimum_window_length(0.01, 10.0) == pytest.approx(110.0)
    light = signal.lti([100.0], [1.0, 0.2, 100.0])
    u = _sweep()
    y = _respond(light, u)
    with pytest.warns(WindowLengthWarning, match="110 s"):
        short = estimate_frequency_response(
            TIMES, {"u": u}, {"y": y}, OMEGA, [20.0, 40.0], modes=[(0.01, 10.0)]
        )
    assert not short.window_check_passed
    assert "seed 002 eq. 2" in short.warnings[0]
    # The short window smears the resonance: its peak |H| falls well below the true 1/(2ζ) = 50.
    assert np.nanmax(np.abs(short.window_response[0, 0, 0])) < 0.5 * 50.0


def test_flight_data_entry_point_joins_named_maneuvers() -> None:
    """Two sweeps in one record, separated by 30 s of unrelated motion and with offsets.

    Closed form: each maneuver is the noise-free response to the same sweep but carries its own
    constant offset and drift on y; detrending each before joining removes them exactly, and
    the 30 s of unrelated motion in between is left out. The estimate must therefore equal, to
    round-off, the estimate from the two clean (detrended) pieces joined by hand, and follow
    the exact response where γ² > 0.99 to 0.2 dB and 1.5° (the 40 s windows of the
    single-record test reach 0.1 dB, 1°; the 20 s windows here leak more near the peak).
    """
    half = np.arange(0.0, 60.0, DT)
    sweep = log_sweep(half, 1.0, 0.3, 20.0, 0.0, half[-1], fade=2.0)
    response = signal.lsim(SYSTEM, sweep, half)[1]
    junk = np.random.default_rng(3).standard_normal(round(30.0 / DT))
    u = np.concatenate([sweep, junk, sweep])
    y = np.concatenate([response + 0.5 + 0.01 * half, -junk, response - 2.0])
    times = DT * np.arange(u.size)
    maneuvers = (Maneuver("sweep_1", 0.0, 59.97), Maneuver("sweep_2", 90.0, 149.97))
    data = FlightData(times, {"u": u, "y": y}, {"u": "rad", "y": "rad/s"}, maneuvers)
    omega = OMEGA[OMEGA < 8.0]
    estimate = estimate_frequency_response_from_data(
        data, ["u"], ["y"], omega, [20.0], maneuvers=["sweep_1", "sweep_2"]
    )
    piece = half < 59.97
    clean_u, clean_y = (np.tile(signal.detrend(v[piece]), 2) for v in (sweep, response))
    by_hand = estimate_frequency_response(
        DT * np.arange(clean_u.size), {"u": clean_u}, {"y": clean_y}, omega, [20.0]
    )
    np.testing.assert_allclose(estimate.response, by_hand.response, rtol=1e-9, equal_nan=True)
    ratio = estimate.pair("y", "u") / _exact(SYSTEM, omega)
    high = estimate.pair_coherence("y", "u") > 0.99
    assert high.sum() >= 8
    assert np.max(np.abs(20 * np.log10(np.abs(ratio[high])))) < 0.2
    assert np.max(np.abs(np.degrees(np.angle(ratio[high])))) < 1.5
    with pytest.raises(IdentificationError, match=r"'elevator'.*available: \['u', 'y'\]"):
        estimate_frequency_response_from_data(data, ["elevator"], ["y"], omega, [20.0])
    with pytest.raises(ModelError, match="sweep_3"):
        estimate_frequency_response_from_data(data, ["u"], ["y"], omega, [20.0], ["sweep_3"])


def test_single_segment_window_is_refused_and_noise_free_composite_is_finite() -> None:
    """One segment makes γ² ≡ 1 (no averaging), so it is refused; noise-free data give
    ε_r = 0 in every window, which the composite must survive (weights floored)."""
    dt = 0.02
    t = np.arange(0.0, 90.0, dt)
    u = np.random.default_rng(0).standard_normal(t.size)
    y = signal.lfilter([0.1], [1.0, -0.9], u)
    omega = np.geomspace(1.0, 15.0, 12)
    with pytest.raises(IdentificationError, match="fits 1 segment"):
        estimate_frequency_response(t, {"u": u}, {"y": y}, omega, [20.0, 80.0])
    composite = estimate_frequency_response(t, {"u": u}, {"y": y}, omega, [20.0, 40.0])
    assert np.all(np.isfinite(composite.pair("y", "u")))


def test_declared_mode_keeps_short_windows_out_of_the_composite_near_its_peak() -> None:
    """Resolution bias (Bendat & Piersol: ε_b ≈ −(B_e/B_r)²/3) flattens a lightly damped peak
    in short windows; their smaller random error gives them the most weight in the composite.
    With the mode declared, windows shorter than 11/(ζω) (seed 002 eq. 2; 110 s here) are left
    out near the peak, so the composite peak is closer to the exact one."""
    zeta, wn, dt = 0.05, 2.0, 0.05
    t = np.arange(0.0, 900.0, dt)
    rng = np.random.default_rng(1)
    u = signal.lfilter(*signal.butter(2, 0.3), rng.standard_normal(t.size))
    plant = signal.StateSpace([[0.0, 1.0], [-(wn**2), -2 * zeta * wn]], [[0.0], [wn**2]],
                              [[1.0, 0.0]], [[0.0]])  # fmt: skip
    y = signal.lsim(plant, u, t)[1]
    y = y + 0.05 * np.std(y) * rng.standard_normal(y.size)
    omega = np.array([wn])
    exact = np.abs(1.0 / (2 * zeta))  # |H(jω_n)| = 1/(2ζ)
    lengths = [15.0, 30.0, 150.0]
    plain = estimate_frequency_response(t, {"u": u}, {"y": y}, omega, lengths)
    ruled = estimate_frequency_response(t, {"u": u}, {"y": y}, omega, lengths, modes=[(zeta, wn)])
    error_plain = abs(abs(plain.pair("y", "u")[0]) - exact) / exact
    error_ruled = abs(abs(ruled.pair("y", "u")[0]) - exact) / exact
    assert error_plain > 0.05  # measured: composite 25 % low (the 15 s window alone 61 %)
    assert error_ruled < error_plain / 3
    assert ruled.window_check_passed
