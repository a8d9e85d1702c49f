"""Root locus of u = −k y: a closed-form SISO case and the mechanism of seed 002 Fig. 14 on Geri.

Seed 002 (flight-test identification of a flexible transport, Fig. 14) shows
that roll-rate feedback to the ailerons lowers the damping of the wing
antisymmetric bending mode as the gain rises, towards a stability boundary.
"""

from __future__ import annotations

import numpy as np
import pytest

from flexflight import catalog
from flexflight.analysis.stability.modes import modes
from flexflight.analysis.stability.root_locus import root_locus
from flexflight.assembly.options import ModeSelection
from flexflight.assembly.system import build_system
from flexflight.errors import ModelError
from flexflight.linearize import LinearModel, linearize
from flexflight.model.signals import SignalSet
from flexflight.trim import TrimCondition, trim


def _second_order(zeta: float, omega: float, d: float = 0.0) -> LinearModel:
    """ẍ + 2ζωẋ + ω²x = ω² u, y = ẋ + d u (rate feedback)."""
    return LinearModel(
        np.array([[0.0, 1.0], [-(omega**2), -2 * zeta * omega]]),
        np.array([[0.0], [omega**2]]),
        np.array([[0.0, 1.0]]),
        np.array([[d]]),
        SignalSet.of([("x", "rad", ""), ("x_dot", "rad/s", "")]),
        SignalSet.of([("u", "rad", "")]),
        SignalSet.of([("y", "rad/s", "")]),
    )


def test_rate_feedback_of_a_second_order_system_in_closed_form() -> None:
    # closed loop: s² + (2ζω + kω²) s + ω² → ω stays, ζ_cl = ζ + kω/2; negative k destabilizes
    zeta, omega = 0.05, 4.0
    gains = np.linspace(0.0, -0.1, 201)
    locus = root_locus(_second_order(zeta, omega), "y", "u", gains)
    upper = locus.branches[
        :, locus.branch_from(complex(-zeta * omega, omega * np.sqrt(1 - zeta**2)))
    ]
    np.testing.assert_allclose(np.abs(upper), omega, rtol=1e-12)
    np.testing.assert_allclose(-upper.real / omega, zeta + gains * omega / 2, atol=1e-12)
    assert np.all(upper.imag > 0)  # tracked by continuity, not swapped with its conjugate
    (first,) = locus.crossings()  # one crossing per conjugate pair
    assert first.gain == pytest.approx(-2 * zeta / omega, rel=1e-9)  # ζ_cl = 0
    assert first.frequency == pytest.approx(omega, rel=1e-9)
    assert locus.branches[:, first.branch][0].imag > 0


def test_feedthrough_enters_the_closed_loop() -> None:
    # with y = ẋ + d u the loop gain is k/(1 + k d): the crossing moves to k/(1 + k d) = −2ζ/ω
    zeta, omega, d = 0.05, 4.0, 0.5
    locus = root_locus(_second_order(zeta, omega, d), "y", "u", np.linspace(0.0, -0.1, 101))
    effective = -2 * zeta / omega
    assert locus.crossings()[0].gain == pytest.approx(effective / (1 - effective * d), rel=1e-9)
    with pytest.raises(ModelError, match="algebraic loop"):
        root_locus(_second_order(zeta, omega, d), "y", "u", [0.0, -2.0])
    with pytest.raises(ModelError, match="monotonic"):
        root_locus(_second_order(zeta, omega), "y", "u", [0.0, 1.0, 0.5])


@pytest.fixture(scope="module")
def geri() -> LinearModel:
    system = build_system(catalog.load("mAEWing1"), modes=ModeSelection.dynamic())
    return linearize(system, trim(system, TrimCondition.level(23.0, 304.8)))


def test_roll_rate_to_asymmetric_body_flap_destabilizes_geri_antisymmetric_mode2(
    geri: LinearModel,
) -> None:
    # measured on the package's data (docs/root-locus.md): with k > 0 the roll pole moves left
    # (a roll damper) while mode 2, the 1st antisymmetric wing bending-torsion (59 rad/s,
    # ζ 0.032 open loop), loses damping monotonically and crosses at k ≈ 0.775 rad/(rad/s).
    gains = np.linspace(0.0, 2.0, 201)
    locus = root_locus(geri, "p", "bodyflap_asym", gains)
    result = modes(geri)
    mode2 = locus.branches[:, locus.branch_from(result.by_label("elastic mode2").eigenvalue)]
    roll = locus.branches[:, locus.branch_from(result.by_label("roll").eigenvalue)]
    assert roll[-1].real < roll[0].real - 5.0  # more roll damping
    damping = -mode2.real / np.abs(mode2)
    assert np.all(np.diff(damping) < 0)
    crossing = locus.crossings()[0]
    assert crossing.gain == pytest.approx(0.775, abs=0.005)  # measured 0.7749
    assert crossing.frequency == pytest.approx(59.4, abs=0.1)  # measured 59.38 rad/s
    pair = {locus.branch_from(mode2[0]), locus.branch_from(np.conj(mode2[0]))}
    assert crossing.branch in pair
