"""Arm feedthrough on a sidestick and biodynamic coupling (seed 001 case study 2).

MUST HOLD: on the synthetic aircraft (tests/conftest.py: antisymmetric mode
asym1 at 18 rad/s in vacuo, pilot dy shape 0.08 m per unit η), pilots on θ
and φ plus lateral feedthrough make the elastic branch lightly damped, then
unstable, as the grip gain rises; on the rigid and quasi-static models no
branch above the voluntary band (|λ| > 6 rad/s) gets anywhere near that.

Polarity: the synthetic aircraft's signs of modal force and pilot mode shape
are invented, so the arm path is screened with both polarities (the
feedthrough's real phase is unconfirmed, see the module docstring); coupling
appears with P = −1 and the P = +1 path damps the mode.
"""

import numpy as np
import pytest

from conftest import synthetic_aircraft
from flexflight.analysis.pilot.biodynamics import (
    COUPLING_DAMPING,
    FeedthroughModel,
    coupled_model,
    elastic_poles,
    screen_coupling,
)
from flexflight.analysis.pilot.models import AttitudeLoop
from flexflight.assembly.options import ModeSelection
from flexflight.assembly.system import build_system
from flexflight.linearize import linearize
from flexflight.studies.seed000.tracking_task import pilot_for
from flexflight.trim import TrimCondition, trim

GAINS = np.linspace(0.0, 0.1, 101)  # grip K_b [rad/(m/s²)]; coupling near 0.035-0.05


def model(selection):
    system = build_system(synthetic_aircraft(), modes=selection)
    return linearize(system, trim(system, TrimCondition.level(80.0, 1000.0)), check=False)


def loops(aircraft):
    return [
        AttitudeLoop(
            "theta", "elevator", pilot_for("precision", aircraft, "elevator", "theta", 1.5, 0.25)
        ),
        AttitudeLoop(
            "phi", "aileron", pilot_for("precision", aircraft, "aileron", "phi", 2.0, 0.25)
        ),
    ]


@pytest.fixture(scope="module")
def models():
    return {
        "rigid": model(ModeSelection.rigid()),
        "quasi-static": model(ModeSelection.quasi_static()),
        "flexible": model(ModeSelection.dynamic()),
    }


def test_feedthrough_shape_is_the_quoted_mayo_model():
    """(5.19 s + 452.3)/(s² + 13.7 s + 452.3) at unit grip, with the minus sign of P = +1."""
    bdft = FeedthroughModel(gain=1.0)
    s = 1j * np.array([0.0, 10.0, 30.0])
    mayo = (5.19 * s + 452.3) / (s**2 + 13.7 * s + 452.3)
    assert bdft.response(np.imag(s)) == pytest.approx(-mayo, rel=1e-12)


def test_elastic_pole_of_the_antisymmetric_mode(models):
    pole = elastic_poles(models["flexible"])["asym1"]
    assert 15.0 < abs(pole) < 25.0  # 18 rad/s in vacuo, moved by aerodynamic stiffness


def test_coupling_on_the_flexible_model_only(models):
    flexible = screen_coupling(
        models["flexible"], loops(models["flexible"]), FeedthroughModel(), GAINS
    )
    damped, coupled = flexible
    zeta = coupled.damping("asym1")
    assert zeta[0] > 0.05  # pilot-closed, no feedthrough: well damped
    assert zeta.min() < COUPLING_DAMPING  # lightly damped, then ...
    assert zeta[-1] < 0.0  # ... unstable within the range
    onset, unstable = coupled.onset("asym1"), coupled.instability("asym1")
    assert 0.0 < onset < unstable < GAINS[-1]
    assert damped.damping("asym1").min() > 0.05  # the other polarity damps the mode
    for name in ("rigid", "quasi-static"):
        for locus in screen_coupling(models[name], loops(models[name]), FeedthroughModel(), GAINS):
            assert locus.elastic == {}
            assert locus.least_damped(6.0).min() > 0.1  # arm and pilot modes stay damped


def test_closed_coupled_model_matches_the_locus(models):
    """The model closed at the onset gain has the locus eigenvalue (same loop, two routes)."""
    aircraft = models["flexible"]
    path = FeedthroughModel(polarity=-1.0)
    _, locus = screen_coupling(aircraft, loops(aircraft), path, GAINS)
    gain = float(GAINS[40])
    closed = coupled_model(aircraft, loops(aircraft), [path.with_gain(gain)])
    eig = closed.eigenvalues()
    target = locus.branch("asym1")[40]
    assert np.min(np.abs(eig - target)) < 1e-8 * abs(target)
    assert "aileron_stick" in closed.outputs and "aileron_bdft" in closed.outputs
