"""Equation error: least squares, stepwise regression, equation-error starting values.

The stepwise case uses SIDPAC ``swr_example``'s truth p = [−1, 2, 0, 3, −0.5] (cited in
``shared/notes/system-identification.md`` §4.2) on data generated here: a closed-form
regression check, not validation against SIDPAC's numbers (that data set is not available).
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from flexflight.errors import IdentificationError
from flexflight.identify.structures.parameterized_model import ManeuverRecord
from flexflight.identify.time_domain.regression import (
    equation_error,
    least_squares,
    smoothed_derivative,
    stepwise_regression,
)

TRUTH = np.array([-1.0, 2.0, 0.0, 3.0, -0.5])
NAMES = ("x1", "x2", "x3", "x4", "x5")


def _problem(seed: int, n: int = 400) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    x = rng.normal(size=(n, 5))
    x[:, 1] += 0.5 * x[:, 0]  # mild collinearity, as flight regressors have
    return x, x @ TRUTH + 0.3 * rng.normal(size=n)


def test_least_squares_statistics_match_closed_forms() -> None:
    x, z = _problem(0)
    fit = least_squares(x, z, NAMES)
    inverse = np.linalg.inv(x.T @ x)
    v = z - x @ fit.estimate
    assert fit.s2 == pytest.approx(v @ v / (400 - 5))
    np.testing.assert_allclose(fit.standard_errors, np.sqrt(fit.s2 * np.diag(inverse)))
    hat = np.diag(x @ inverse @ x.T)
    assert fit.press == pytest.approx(np.sum((v / (1 - hat)) ** 2))
    assert fit.r_squared == pytest.approx(1 - v @ v / np.sum((z - z.mean()) ** 2))
    np.testing.assert_array_less(np.abs(fit.estimate - TRUTH), 3 * fit.standard_errors)
    # white residuals: corrected standard errors agree within the lag-sum noise
    np.testing.assert_allclose(fit.standard_errors_corrected, fit.standard_errors, rtol=0.3)


def test_stepwise_drops_the_zero_term_and_recovers_the_others() -> None:
    """swr_example truth [−1, 2, 0, 3, −0.5]: x3 dropped, the rest within 3 standard errors."""
    x, z = _problem(1)
    result = stepwise_regression(x, z, NAMES)
    assert result.selected == ("x1", "x2", "x4", "x5")
    kept = TRUTH[[0, 1, 3, 4]]
    np.testing.assert_array_less(np.abs(result.fit.estimate - kept), 3 * result.fit.standard_errors)
    assert next(s.name for s in result.history if s.action == "add") == "x4"  # largest effect
    r2 = [s.r_squared for s in result.history]
    assert all(b >= a for a, b in itertools.pairwise(r2))


def test_stepwise_keeps_forced_terms_and_refuses_bad_thresholds() -> None:
    x, z = _problem(2)
    assert "x3" in stepwise_regression(x, z, NAMES, always=("x3",)).selected
    with pytest.raises(IdentificationError, match="f_remove"):
        stepwise_regression(x, z, NAMES, f_enter=2.0, f_remove=4.0)


def test_least_squares_refuses_bad_input() -> None:
    x, z = _problem(3)
    with pytest.raises(IdentificationError, match="rank deficient"):
        least_squares(np.column_stack([x, x[:, :1]]), z, (*NAMES, "copy"))
    with pytest.raises(IdentificationError, match="NaN"):
        least_squares(x, z * np.nan, NAMES)
    with pytest.raises(IdentificationError, match="p = len"):
        least_squares(x, z, NAMES[:3])


def test_equation_error_recovers_a_roll_equation() -> None:
    """ṗ = L_β β + L_p p + L_δ δ from a simulated roll (exact RK-free: p from the closed form)."""
    t = np.arange(0.0, 10.0, 0.02)
    da = np.sin(1.3 * t) + 0.5 * np.sin(3.1 * t)
    beta = 0.05 * np.sin(0.7 * t)
    l_beta, l_p, l_da = -8.0, -2.5, 6.0
    p = np.zeros_like(t)
    for k in range(t.size - 1):  # fine Euler substeps: the regression tolerance covers it
        pk = p[k]
        for s in range(20):
            tau = t[k] + s * 0.001
            pk += 0.001 * (
                l_beta * 0.05 * np.sin(0.7 * tau)
                + l_p * pk
                + l_da * (np.sin(1.3 * tau) + 0.5 * np.sin(3.1 * tau))
            )
        p[k + 1] = pk
    record = ManeuverRecord(
        "roll", t, da[:, None], np.column_stack([beta, p]), ("da",), ("beta", "p")
    )
    fit = equation_error(record, "p", {"L_beta": "beta", "L_p": "p", "L_da": "da"})
    values = fit.values
    assert values["L_p"] == pytest.approx(l_p, rel=0.02)
    assert values["L_da"] == pytest.approx(l_da, rel=0.02)
    assert values["L_beta"] == pytest.approx(l_beta, rel=0.05)
    assert fit.r_squared > 0.999
    with pytest.raises(IdentificationError, match="no channels"):
        equation_error(record, "r", {"L_p": "p"})
    derivative = smoothed_derivative(np.sin(t), 0.02)
    np.testing.assert_allclose(derivative[10:-10], np.cos(t)[10:-10], atol=1e-5)
