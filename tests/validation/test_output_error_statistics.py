"""Output error: Cramér–Rao bounds against the scatter of repeated noise realizations.

Source: the Cramér–Rao theory of ``shared/notes/system-identification.md`` §2.7 (Maine & Iliff
RP-1168; Jategaonkar) and the coloured-residual correction of Morelli & Klein (AIAA 95-3499,
whose abstract reports conventional bounds optimistic and corrected bounds matching the
scatter). The numbers are generated here (a closed-form statistical property, not a
published value): a short-period α, q model with 5 parameters, 12 s at 25 Hz, many seeds.

With white noise θ̂ is asymptotically N(θ, F⁻¹), so |θ̂_i − θ_i| < 2σ_i holds with
probability 0.9545 for every parameter. Over independent seeds the count of hits of one
parameter is binomial; the acceptance band is its central 99.9 % interval (per parameter;
five parameters together fail by chance with probability below 0.5 %). Counts in one seed
are correlated between parameters, so the band is applied per parameter, not to the pool.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy import stats
from scipy.signal import lfilter

from flexflight.identify.structures.linear_structure import LinearStructure, Parameter
from flexflight.identify.structures.parameterized_model import LinearStructureModel, ManeuverRecord
from flexflight.identify.time_domain.output_error import OutputErrorResult, estimate_output_error

TRUTH = {"Z_a": -1.2, "Z_d": -0.15, "M_a": -4.0, "M_q": -1.5, "M_d": -6.0}
NOISE = np.array([2e-3, 5e-3])  # [rad, rad/s]
SEEDS = 50
COLOURED_SEEDS = 40
TAU = 0.2  # [s] time constant of the coloured noise (5 samples)


def _model() -> LinearStructureModel:
    return LinearStructureModel(
        LinearStructure(
            states=("alpha", "q"),
            inputs=("de",),
            outputs=("alpha", "q"),
            parameters=tuple(Parameter(k, v) for k, v in TRUTH.items()),
            F={
                ("alpha", "alpha"): "Z_a",
                ("alpha", "q"): 1.0,
                ("q", "alpha"): "M_a",
                ("q", "q"): "M_q",
            },
            G={("alpha", "de"): "Z_d", ("q", "de"): "M_d"},
            H0={("alpha", "alpha"): 1.0, ("q", "q"): 1.0},
        )
    )


def _estimates(seeds: int, coloured: bool) -> list[OutputErrorResult]:
    model = _model()
    t = np.arange(0.0, 12.0, 0.04)
    u = np.zeros_like(t)
    edges = 1.0 + np.cumsum([0.0, 0.9, 0.6, 0.3, 0.3])
    for k, sign in enumerate((1, -1, 1, -1)):
        u[(t >= edges[k]) & (t < edges[k + 1])] = 0.05 * sign
    clean = model.structure.simulate(model.start, t, u[:, None])[0]
    pole = np.exp(-0.04 / TAU)
    results = []
    for seed in range(seeds):
        white = np.random.default_rng(1000 + seed).normal(size=clean.shape)
        if coloured:  # unit-variance first-order low-pass noise
            white = lfilter([np.sqrt(1 - pole**2)], [1.0, -pole], white, axis=0)
        record = ManeuverRecord("m", t, u[:, None], clean + white * NOISE, ("de",), ("alpha", "q"))
        results.append(
            estimate_output_error(model, [record], model.start * 1.2).require_converged()
        )
    return results


@pytest.fixture(scope="module")
def white() -> list[OutputErrorResult]:
    return _estimates(SEEDS, coloured=False)


@pytest.fixture(scope="module")
def coloured() -> list[OutputErrorResult]:
    return _estimates(COLOURED_SEEDS, coloured=True)


def test_two_sigma_coverage_is_binomial_with_white_noise(white: list[OutputErrorResult]) -> None:
    """Per parameter: hits of |θ̂ − θ| < 2σ_CR over 50 seeds inside Bin(50, 0.9545)'s 99.9 %."""
    truth = np.array(list(TRUTH.values()))
    hits = np.sum([np.abs(r.estimate - truth) < 2 * r.cramer_rao for r in white], axis=0)
    low, high = stats.binom.interval(0.999, SEEDS, stats.norm.cdf(2) - stats.norm.cdf(-2))
    assert np.all((hits >= low) & (hits <= high)), (hits, low, high)


def test_white_noise_corrected_bounds_agree_with_conventional(
    white: list[OutputErrorResult],
) -> None:
    """White residuals: the corrected bounds average within 10 % of the CR bounds."""
    ratio = np.mean([r.cramer_rao_corrected / r.cramer_rao for r in white], axis=0)
    np.testing.assert_allclose(ratio, 1.0, atol=0.1)


def test_coloured_noise_conventional_bounds_are_optimistic(
    coloured: list[OutputErrorResult],
) -> None:
    """Low-pass noise (τ = 5 samples): scatter / σ_CR > 1.5, scatter / σ_corrected in 0.7–1.4.

    The sample standard deviation of 40 estimates has a relative standard error of about
    1/sqrt(2·39) ≈ 11 %; the band 0.7–1.4 is ±3 of those plus the truncation of the lags.
    The variance inflation of first-order noise for slowly varying sensitivities is
    (1 + a)/(1 − a) ≈ 10 (a = e^{-1/5}), so the conventional ratio is near 3.
    """
    truth = np.array(list(TRUTH.values()))
    errors = np.array([r.estimate - truth for r in coloured])
    scatter = np.sqrt(np.mean(errors**2, axis=0))
    conventional = scatter / np.mean([r.cramer_rao for r in coloured], axis=0)
    corrected = scatter / np.mean([r.cramer_rao_corrected for r in coloured], axis=0)
    assert np.all(conventional > 1.5), conventional
    assert np.all((corrected > 0.7) & (corrected < 1.4)), corrected
