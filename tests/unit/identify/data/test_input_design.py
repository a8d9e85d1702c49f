"""Tests of flexflight.identify.data.input_design (seed 002's load-constrained inputs)."""

from __future__ import annotations

import numpy as np
import pytest

from flexflight.identify.data.input_design import (
    design_3211,
    design_doublet,
    design_sweep,
    evaluate_limit,
    orthogonal_multisine,
    predicted_spectrum,
    relative_peak_factor,
)
from flexflight.simulate.inputs import multisine


def falling_limit(omega: np.ndarray) -> np.ndarray:
    """A_max(ω): 0.1 at low frequency, falling as 1/ω above 2 rad/s [rad]."""
    return 0.1 * np.minimum(1.0, 2.0 / np.maximum(omega, 1e-12))


TABLE = (np.array([0.5, 2.0, 6.0, 20.0]), np.array([0.1, 0.08, 0.02, 0.01]))


def test_multisine_inputs_are_mutually_orthogonal() -> None:
    design = orthogonal_multisine(
        falling_limit, ["aileron", "rudder", "elevator"], 20.0, (0.3, 12.0), 0.02
    )
    u = design.signals
    for i in range(3):
        for j in range(i + 1, 3):
            # circular cross-correlation at every lag vanishes for disjoint harmonic sets
            cross = np.fft.irfft(np.conj(np.fft.rfft(u[i])) * np.fft.rfft(u[j]), n=u.shape[1])
            scale = np.sqrt(np.sum(u[i] ** 2) * np.sum(u[j] ** 2))
            assert np.max(np.abs(cross)) / scale < 1e-9
    harmonics = np.concatenate(design.frequencies)
    assert np.unique(np.round(harmonics, 9)).size == harmonics.size


@pytest.mark.parametrize("limit", [falling_limit, TABLE])
def test_amplitude_limit_holds_per_frequency(limit: object) -> None:
    oms = orthogonal_multisine(limit, ["a", "b"], 20.0, (0.3, 15.0), 0.02, amplitude=0.05)
    sweep = design_sweep(limit, 0.3, 15.0, 60.0, 0.02, fade=5.0)
    pulses = [design_doublet(limit, 1.0, 15.0, 0.02), design_3211(limit, 0.5, 15.0, 0.02)]
    for design in [oms, sweep, *pulses]:
        for omega, amp in zip(design.frequencies, design.amplitudes, strict=True):
            assert np.all(amp <= evaluate_limit(limit, omega) * (1 + 1e-12))
    assert np.all(np.concatenate(oms.amplitudes) <= 0.05)
    # the sweep signal itself stays below the limit at its instantaneous frequency
    assert np.all(np.abs(sweep.signals[0]) <= evaluate_limit(limit, sweep.frequencies[0]) + 1e-15)


def test_sweep_follows_the_limit_at_high_frequency() -> None:
    sweep = design_sweep(falling_limit, 0.5, 10.0, 40.0, 0.01, kind="linear")
    late = sweep.frequencies[0] > 8.0
    assert np.max(np.abs(sweep.signals[0][late])) <= 0.1 * 2.0 / 8.0 + 1e-12
    assert np.max(np.abs(sweep.signals[0])) > 0.09


def test_schroeder_peak_factor_below_random_phases() -> None:
    design = orthogonal_multisine(lambda w: np.full_like(w, 0.1), ["a"], 30.0, (0.2, 10.0), 0.02)
    rng = np.random.default_rng(1)
    omega, amp = design.frequencies[0], design.amplitudes[0]
    random = [
        relative_peak_factor(
            multisine(design.times, amp, omega, rng.uniform(0, 2 * np.pi, omega.size))
        )
        for _ in range(20)
    ]
    assert design.peak_factors[0] < min(random)
    refined = orthogonal_multisine(
        lambda w: np.full_like(w, 0.1), ["a"], 30.0, (0.2, 10.0), 0.02, refine_iterations=30
    )
    assert refined.peak_factors[0] <= design.peak_factors[0]


def test_predicted_spectrum_integrates_to_variance() -> None:
    design = orthogonal_multisine(falling_limit, ["a", "b"], 20.0, (0.3, 12.0), 0.02)
    omega, psd = design.spectrum()
    d_omega = omega[1] - omega[0]
    assert np.allclose(np.sum(psd, axis=1) * d_omega, np.var(design.signals, axis=1), rtol=1e-10)
    # power sits at the designed harmonics: A²/2 each
    k = np.argmin(np.abs(omega - design.frequencies[0][0]))
    assert psd[0, k] * d_omega == pytest.approx(design.amplitudes[0][0] ** 2 / 2, rel=1e-9)
    sweep = design_sweep(falling_limit, 0.5, 10.0, 31.0, 0.01, fade=2.0)
    w, g = predicted_spectrum(sweep.signals[0], 0.01)
    assert np.sum(g) * (w[1] - w[0]) == pytest.approx(np.var(sweep.signals[0]), rel=1e-10)


def test_invalid_designs_raise() -> None:
    with pytest.raises(ValueError, match="harmonics"):
        orthogonal_multisine(falling_limit, ["a", "b", "c"], 10.0, (0.5, 1.0), 0.02)
    with pytest.raises(ValueError, match="kind"):
        design_sweep(falling_limit, 0.5, 10.0, 10.0, 0.01, kind="cubic")
    with pytest.raises(ValueError, match="> 0"):
        evaluate_limit(lambda w: -w, np.array([1.0]))
