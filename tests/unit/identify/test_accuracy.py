"""The shared covariance of the identification estimators (flexflight.identify.accuracy).

Checks against closed forms: a full-rank information matrix gives F⁻¹; one whose columns of
S are dependent names the dependent unknowns, with infinite bounds and ±1 correlations.
"""

from __future__ import annotations

import numpy as np
import pytest

from flexflight.errors import IdentificationError
from flexflight.identify.accuracy import information_accuracy, pseudo_inverse

NAMES = ("a", "b", "c", "d")
pytestmark = pytest.mark.filterwarnings("error")  # no RuntimeWarning from any case


def _sensitivities(seed: int = 0) -> np.ndarray:
    """S with independent columns of different scales, shape (200, 4)."""
    rng = np.random.default_rng(seed)
    return rng.normal(size=(200, 4)) * np.array([1.0, 30.0, 0.01, 2.0])


def test_full_rank_information_gives_its_inverse() -> None:
    s = _sensitivities()
    f = s.T @ s
    accuracy = information_accuracy(f, NAMES, "test")
    np.testing.assert_allclose(accuracy.covariance, np.linalg.inv(f), rtol=1e-10)
    np.testing.assert_allclose(accuracy.cramer_rao, np.sqrt(np.diag(np.linalg.inv(f))))
    assert accuracy.unidentifiable == () and accuracy.message == ""
    np.testing.assert_allclose(pseudo_inverse(f, NAMES, "test"), np.linalg.inv(f), rtol=1e-10)


def test_unknowns_entering_only_as_a_combination_are_named() -> None:
    """Column c = 2·column b: y depends on b + 2c only; b, c undetermined, ρ_bc = −1."""
    s = _sensitivities()
    s[:, 2] = 2.0 * s[:, 1]
    accuracy = information_accuracy(s.T @ s, NAMES, "test")
    assert accuracy.unidentifiable_names == ("b", "c")
    assert np.all(np.isposinf(accuracy.cramer_rao[[1, 2]]))
    assert np.all(np.isfinite(accuracy.cramer_rao[[0, 3]]))
    assert accuracy.correlation[1, 2] == pytest.approx(-1.0)
    assert accuracy.correlation[0, 1] == 0.0
    assert "['b', 'c']" in accuracy.message
    # a and d are those of the fit with b, c replaced by their combination
    reduced = s[:, [0, 1, 3]]
    expected = np.sqrt(np.diag(np.linalg.inv(reduced.T @ reduced)))[[0, 2]]
    np.testing.assert_allclose(accuracy.cramer_rao[[0, 3]], expected, rtol=1e-8)


def test_an_unknown_the_data_do_not_depend_on_is_named() -> None:
    """A zero column: that unknown alone, bound +inf (a plain pseudo-inverse gives 0)."""
    s = _sensitivities()
    s[:, 3] = 0.0
    accuracy = information_accuracy(s.T @ s, NAMES, "test")
    assert accuracy.unidentifiable_names == ("d",)
    assert np.isposinf(accuracy.cramer_rao[3])
    assert "does not depend" in accuracy.message
    assert not np.any(np.isnan(accuracy.correlation))


def test_nearly_dependent_columns_keep_finite_bounds() -> None:
    """1 − ρ ≈ 10⁻⁶ is poorly determined, not undetermined: F⁻¹ itself."""
    s = _sensitivities()
    s[:, 2] = 0.01 * (s[:, 0] + 1e-3 * np.random.default_rng(1).normal(size=200))
    f = s.T @ s
    accuracy = information_accuracy(f, NAMES, "test")
    assert accuracy.unidentifiable == ()
    np.testing.assert_allclose(accuracy.cramer_rao, np.sqrt(np.diag(np.linalg.inv(f))), rtol=1e-6)


def test_corrected_bounds_report_negative_variances() -> None:
    s = _sensitivities()
    f = s.T @ s
    accuracy = information_accuracy(f, NAMES, "test")
    bounds, negative = accuracy.corrected_bounds(f)  # M = F: the Cramér–Rao bounds
    np.testing.assert_allclose(bounds, accuracy.cramer_rao, rtol=1e-10)
    assert negative == ()
    middle = f.copy()
    middle[1, 1] = -middle[1, 1]  # indefinite
    bounds, negative = accuracy.corrected_bounds(middle)
    assert 1 in negative and np.isnan(bounds[1])
    assert np.all(np.isfinite(np.delete(bounds, list(negative))))


def test_non_finite_information_raises_identification_error() -> None:
    f = np.eye(4)
    f[2, 2] = np.nan
    with pytest.raises(IdentificationError, match=r"not finite for \['c'\]"):
        information_accuracy(f, NAMES, "test")
    with pytest.raises(IdentificationError, match="shape"):
        information_accuracy(np.eye(3), NAMES, "test")
