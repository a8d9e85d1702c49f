"""Eigenvalue tracking: crossing frequencies keep their labels, pairs split and merge.

The synthetic families are modal equations η̈ + C(p) η̇ + K(p) η = 0 on
states named like flexflight's elastic states, so that
:func:`flexflight.analysis.stability.modes` labels them ``elastic mode1`` ... at the
first point. Tolerances: the eigenvalues are compared with the exact
analytic roots of each uncoupled oscillator to 2 % (the weak couplings that
make the eigenvectors non-trivial move the roots by well under 1 %).
"""

import numpy as np
import pytest

from flexflight.analysis.stability.eigen_tracking import track
from flexflight.core.modal_assurance import mac
from flexflight.linearize import LinearModel
from flexflight.model.signals import SignalSet


def modal_model(stiffness, damping):
    """LinearModel of η̈ + C η̇ + K η = 0 with states eta_modeI, eta_dot_modeI."""
    n = stiffness.shape[0]
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-stiffness, -damping]])
    states = SignalSet.of(
        [(f"eta_mode{i + 1}", "-", "") for i in range(n)]
        + [(f"eta_dot_mode{i + 1}", "1/s", "") for i in range(n)]
    )
    none = SignalSet.of([])
    return LinearModel(
        A, np.zeros((2 * n, 0)), np.zeros((0, 2 * n)), np.zeros((0, 0)), states, none, none
    )


def crossing_family(p):
    """Modes 1 and 2 cross in frequency at p = 2.5 (ω = 12.5 rad/s); mode 3 at 40 rad/s.

    Mode 1: ω = 10 + p, ζ = 0.02; mode 2: ω = 15 − p, ζ = 0.05. Both couple weakly
    to mode 3 (stiffness 20 rad²/s²), so their eigenvectors are not unit vectors.
    """
    omega = np.array([10.0 + p, 15.0 - p, 40.0])
    zeta = np.array([0.02, 0.05, 0.03])
    K = np.diag(omega**2)
    K[0, 2] = K[2, 0] = 20.0
    K[1, 2] = K[2, 1] = -20.0
    return modal_model(K, np.diag(2 * zeta * omega))


def test_crossing_modes_keep_their_labels_where_sorting_swaps_them():
    p = np.linspace(0.0, 5.0, 51)
    result = track([crossing_family(x) for x in p], p)
    assert sorted(result.labels) == ["elastic mode1", "elastic mode2", "elastic mode3"]
    first, second = result.branch("elastic mode1"), result.branch("elastic mode2")
    np.testing.assert_allclose(first.imag, 10.0 + p, rtol=0.02)
    np.testing.assert_allclose(second.imag, 15.0 - p, rtol=0.02)
    np.testing.assert_allclose(first.real / np.abs(first), -0.02, rtol=0.05)
    assert result.diagnostics["min_mac"] > 0.9
    # sorting by frequency at each point would swap the two branches after p = 2.5
    by_frequency = np.sort(np.array([np.linalg.eigvals(crossing_family(x).A) for x in p]).imag)
    lowest = by_frequency[:, 3]  # the lowest positive imaginary part
    after = p > 2.6
    assert np.all(np.abs(lowest[after] - first.imag[after]) > 0.1)
    np.testing.assert_allclose(lowest[after], second.imag[after], rtol=1e-12)


def splitting_family(p):
    """Mode 1 with ζ = p (0.5 → 2: the pair splits into two real roots at p = 1), mode 2 fixed."""
    omega = np.array([10.0, 30.0])
    zeta = np.array([p, 0.05])
    K = np.diag(omega**2)
    K[0, 1] = K[1, 0] = 5.0
    return modal_model(K, np.diag(2 * zeta * omega))


def analytic_roots(zeta, omega=10.0):
    """The two roots of s² + 2ζωs + ω² (upper one first when complex)."""
    root = np.sqrt(complex(zeta**2 - 1.0))
    return -zeta * omega + omega * root, -zeta * omega - omega * root


def test_a_pair_splitting_into_two_real_roots_keeps_both_on_labelled_branches():
    p = np.linspace(0.5, 2.0, 61)
    result = track([splitting_family(x) for x in p], p)
    assert set(result.labels) == {"elastic mode1", "elastic mode1 (2nd root)", "elastic mode2"}
    upper, companion = result.branch("elastic mode1"), result.branch("elastic mode1 (2nd root)")
    complex_part, real_part = p < 0.99, p > 1.01
    assert np.all(upper[complex_part].imag > 0)
    assert np.all(np.isnan(companion[complex_part]))  # the conjugate is not reported twice
    assert np.all(upper[real_part].imag == 0) and np.all(companion[real_part].imag == 0)
    # after the split both real roots are there, each on one branch for the whole remainder
    expected = np.array([analytic_roots(z) for z in p[real_part]])
    pair = np.sort(np.stack([upper[real_part].real, companion[real_part].real]), axis=0)
    np.testing.assert_allclose(pair, np.sort(expected.real.T, axis=0), rtol=0.02)
    assert np.all(np.diff(np.sign(upper[real_part].real - companion[real_part].real)) == 0)
    np.testing.assert_allclose(result.branch("elastic mode2").imag, 30.0, rtol=0.02)


def test_two_real_roots_merging_into_a_pair_continue_on_one_branch():
    p = np.linspace(2.0, 0.5, 61)  # the same family swept the other way
    result = track([splitting_family(x) for x in p], p)
    labels = [label for label in result.labels if label.startswith("elastic mode1")]
    assert labels == ["elastic mode1", "elastic mode1 #2"] or labels[::-1] == [
        "elastic mode1",
        "elastic mode1 #2",
    ]
    rows = np.array([result.branch(label) for label in labels])
    merged = p < 0.99
    # after the merge exactly one of the two branches carries the upper member
    finite = np.isfinite(rows[:, merged])
    assert np.all(finite.sum(axis=0) == 1)
    assert np.all(finite[:, 0][:, None] == finite)  # always the same branch
    carried = rows[:, merged][finite]
    expected = np.array([analytic_roots(z)[0] for z in p[merged]])
    np.testing.assert_allclose(carried, expected, rtol=0.02)


def near_real_family(p):
    """One pair σ ± iδ with σ = −10 1/s, δ = 0.05 + 10 |p − 1| rad/s: it dips to the real axis.

    The members have nearly parallel eigenvectors (MAC ≈ 1), and the linear prediction
    from the approach overshoots below the axis at the first point after the dip.
    """
    sigma, delta = -10.0, 0.05 + 10.0 * abs(p - 1.0)
    return modal_model(np.array([[sigma**2 + delta**2]]), np.array([[-2.0 * sigma]]))


def test_a_pair_touching_the_real_axis_keeps_its_upper_member_on_the_branch():
    p = np.linspace(0.8, 1.2, 9)
    result = track([near_real_family(x) for x in p], p)
    assert result.labels == ("elastic mode1",)
    # the overshooting prediction assigns the lower member first; the pair is put back
    assert result.diagnostics["swapped_pairs"] == 1
    np.testing.assert_allclose(result.eigenvalues[0], -10.0 + 1j * (0.05 + 10 * abs(p - 1)))


def test_mac_is_one_for_parallel_and_zero_for_orthogonal_vectors():
    a = np.array([[1.0, 0.0], [1j, 0.0], [0.0, 1.0]])
    values = mac(a, np.column_stack([2j * a[:, 0], a[:, 1], np.zeros(3)]))
    np.testing.assert_allclose(values, [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]], atol=1e-15)


def test_rejects_models_and_parameters_that_do_not_match():
    model = crossing_family(0.0)
    with pytest.raises(ValueError, match="one parameter value per model"):
        track([model, model], [0.0])
    with pytest.raises(ValueError, match="strictly monotonic"):
        track([model, model, model], [0.0, 1.0, 0.5])
