"""The one modal assurance criterion (flexflight.core.modal_assurance)."""

import numpy as np
import pytest

from flexflight.core.modal_assurance import mac


def test_complex_multiples_give_one_orthogonal_and_zero_vectors_zero() -> None:
    rng = np.random.default_rng(1)
    a = rng.normal(size=(5, 2)) + 1j * rng.normal(size=(5, 2))
    values = mac(a, np.column_stack([(2.0 - 3.0j) * a[:, 0], np.zeros(5)]))
    assert values[0, 0] == pytest.approx(1.0, abs=1e-12)
    assert values[:, 1].tolist() == [0.0, 0.0]
    assert mac(np.eye(3), np.eye(3)).tolist() == np.eye(3).tolist()


def test_weighted_mac_matches_its_definition_and_stays_in_the_unit_interval() -> None:
    rng = np.random.default_rng(2)
    a, b = rng.normal(size=(4, 3)), rng.normal(size=(4, 2))
    root = rng.normal(size=(4, 4))
    w = root @ root.T
    by_hand = np.array([[(x @ w @ y) ** 2 / ((x @ w @ x) * (y @ w @ y)) for y in b.T] for x in a.T])
    np.testing.assert_allclose(mac(a, b, w), by_hand, rtol=1e-12)
    assert not np.allclose(mac(a, b, w), mac(a, b))
    # a shape that W does not see counts as zero, not as NaN
    assert mac(a, b, np.zeros((4, 4))).tolist() == np.zeros((3, 2)).tolist()
    assert np.all((mac(a, a) >= 0.0) & (mac(a, a) <= 1.0))
