"""Tests of flexflight.identify.frequency_domain.transfer_function (CIFER-cost fits, seed 002 eq. 1 form)."""

from __future__ import annotations

import json
import warnings

import numpy as np
import pytest

from flexflight.identify.frequency_domain.frequency_response import EstimatedFrequencyResponse
from flexflight.identify.frequency_domain.transfer_function import (
    average_cost,
    coherence_weight,
    fit_transfer_function,
)

# Dutch-roll-like second order plus delay: 1.2 / (s² + 2·0.08·1.1 s + 1.1²) e^{-0.12 s}
TRUE = {"b0": 1.2, "a1": 2 * 0.08 * 1.1, "a0": 1.1**2, "tau": 0.12}


def true_response(omega: np.ndarray) -> np.ndarray:
    s = 1j * omega
    return TRUE["b0"] / (s**2 + TRUE["a1"] * s + TRUE["a0"]) * np.exp(-TRUE["tau"] * s)


def make_frf(
    response: np.ndarray, omega: np.ndarray, coherence: float = 1.0
) -> EstimatedFrequencyResponse:
    n = omega.size
    pair = response.reshape(1, 1, n).astype(complex)
    gamma = np.full((1, 1, n), coherence)
    return EstimatedFrequencyResponse(
        frequencies=omega,
        input_names=("rudder",),
        output_names=("beta",),
        response=pair,
        coherence=gamma,
        multiple_coherence=gamma[0],
        random_error=np.zeros((1, 1, n)),
        window_lengths=np.array([100.0]),
        window_response=pair[np.newaxis],
        window_coherence=gamma[np.newaxis],
        window_random_error=np.zeros((1, 1, 1, n)),
        input_autospectra=np.ones((1, n)),
        window_check_passed=True,
        warnings=(),
    )


OMEGA = np.geomspace(0.2, 8.0, 200)


def noisy_frf(seed: int, level: float = 0.03) -> EstimatedFrequencyResponse:
    rng = np.random.default_rng(seed)
    noise = 1 + level * (rng.standard_normal(OMEGA.size) + 1j * rng.standard_normal(OMEGA.size))
    return make_frf(true_response(OMEGA) * noise, OMEGA, coherence=0.9)


def test_noise_free_fit_recovers_second_order_plus_delay() -> None:
    fit = fit_transfer_function(
        make_frf(true_response(OMEGA), OMEGA), "beta", "rudder", 0, 2, (0.2, 8.0)
    )
    assert fit.parameter_names == ("b0", "a1", "a0", "tau")
    assert fit.cost < 1e-12
    assert np.allclose(fit.parameters, list(TRUE.values()), rtol=1e-4, atol=1e-6)
    (pole,) = fit.factors.poles
    assert pole.damping == pytest.approx(0.08, rel=1e-4)
    assert pole.frequency == pytest.approx(1.1, rel=1e-4)
    assert fit.delay == pytest.approx(0.12, rel=1e-4)
    assert np.allclose(fit.evaluate(OMEGA), true_response(OMEGA), rtol=1e-6)
    summary = json.loads(json.dumps(fit.to_dict()))
    assert summary["parameters"]["a0"]["value"] == pytest.approx(1.21, rel=1e-4)
    assert not {"b0", "a0"} & set(fit.drop_candidates)
    assert "good (J <= 50)" in fit.guidance()


def test_noisy_fit_within_three_cramer_rao_bounds() -> None:
    fit = fit_transfer_function(noisy_frf(3), "beta", "rudder", 0, 2, (0.2, 8.0), n_points=None)
    error = np.abs(fit.parameters - np.array(list(TRUE.values())))
    assert np.all(error <= 3 * fit.cramer_rao)
    assert 0 < fit.cost < 100
    assert np.all(fit.cramer_rao_percent < 20)


def test_wrong_order_costs_more() -> None:
    frf = noisy_frf(4)
    right = fit_transfer_function(frf, "beta", "rudder", 0, 2, (0.2, 8.0))
    wrong = fit_transfer_function(frf, "beta", "rudder", 0, 1, (0.2, 8.0))
    assert wrong.cost > 10 * right.cost
    assert average_cost([right, wrong]) == pytest.approx((right.cost + wrong.cost) / 2)


def test_guidance_flags_superfluous_numerator_term() -> None:
    fit = fit_transfer_function(noisy_frf(5), "beta", "rudder", 1, 2, (0.2, 8.0))
    assert fit.parameter_names == ("b1", "b0", "a1", "a0", "tau")
    assert fit.drop_candidates[:1] == ("b1",)
    assert fit.cramer_rao_percent[0] > 100
    assert "b1" in fit.guidance()


def test_coherence_weight_values() -> None:
    assert coherence_weight(np.array(1.0)) == pytest.approx(0.9975, abs=1e-4)
    assert coherence_weight(np.array(0.6)) == pytest.approx(0.51, abs=0.01)


def test_cancelling_pole_and_zero_are_named_unidentifiable_with_infinite_bounds() -> None:
    """A 1/2 fit to exact 1st-order data: any common factor (s + c) fits, so b0, a1, a0 are
    not determined (H is singular along ∂(b0, a1, a0)/∂c). Named, CR = CR% = inf, no warning."""
    s = 1j * OMEGA
    frf = make_frf(2.0 / (s + 1.5) * np.exp(-0.1 * s), OMEGA, coherence=0.9)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        fit = fit_transfer_function(frf, "beta", "rudder", 1, 2, (0.2, 8.0))
    assert fit.cost < 1e-12
    index = [fit.parameter_names.index(n) for n in ("b0", "a1", "a0")]
    assert np.all(np.isposinf(fit.cramer_rao[index])), fit.cramer_rao
    assert np.all(np.isposinf(fit.cramer_rao_percent[index]))
    assert "All parameters have CR% <= 20" not in fit.guidance()
    assert fit.unidentifiable == ("b0", "a1", "a0")
    determined = [fit.parameter_names.index(n) for n in ("b1", "tau")]
    assert np.all(np.isfinite(fit.cramer_rao[determined]))
    assert set(fit.unidentifiable) <= set(fit.drop_candidates)
    assert "Not identifiable" in fit.guidance() and "CR inf %" in fit.guidance()
    summary = fit.to_dict()
    assert summary["unidentifiable"] == ["b0", "a1", "a0"]
    assert summary["parameters"]["a0"]["cramer_rao_percent"] == np.inf
