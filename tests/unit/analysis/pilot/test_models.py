"""McRuer crossover, precision and Hess structural pilot models; connection helpers.

Oracles: the defining property |Yp Yc|(jωc) = 1 (exact to rounding) and the
closed form for an integrator plant Yc = K/s, where the pure-gain pilot Kp
crosses over at ωc = Kp K (|Kp K/(jω)| = 1).
"""

import numpy as np
import pytest

from flexflight.analysis.pilot.models import (
    AttitudeLoop,
    close_attitude_loops,
    connect,
    crossover_frequency,
    crossover_model,
    open_loop,
    pade,
    precision_model,
    structural_model,
)
from flexflight.errors import ModelError
from flexflight.linearize.linear_model import LinearModel
from flexflight.model.signals import SignalSet


def integrator(k: float) -> LinearModel:
    """Yc = K/s: ẋ = K u, θ = x."""
    return LinearModel(
        np.zeros((1, 1)),
        np.array([[k]]),
        np.eye(1),
        np.zeros((1, 1)),
        SignalSet.of([("theta", "rad", "")]),
        SignalSet.of([("elevator", "rad", "")]),
        SignalSet.of([("theta", "rad", "")]),
    )


def double_integrator(k: float) -> LinearModel:
    return LinearModel(
        np.array([[0.0, 1.0], [0.0, 0.0]]),
        np.array([[0.0], [k]]),
        np.array([[1.0, 0.0]]),
        np.zeros((1, 1)),
        SignalSet.of([("theta", "rad", ""), ("q", "rad/s", "")]),
        SignalSet.of([("elevator", "rad", "")]),
        SignalSet.of([("theta", "rad", "")]),
    )


@pytest.mark.parametrize("build", [crossover_model, precision_model, structural_model])
@pytest.mark.parametrize("omega_c", [1.5, 3.0])
def test_unit_loop_magnitude_at_the_crossover(build, omega_c):
    plant = double_integrator(4.0)
    pilot = build(plant, "elevator", "theta", omega_c)
    loop = open_loop(pilot, plant, "elevator", "theta", [omega_c])[0]
    assert abs(loop) == pytest.approx(1.0, rel=1e-10)


def test_integrator_plant_gets_a_pure_gain_crossing_at_kp_k():
    """Slope −20 dB/decade: no lead, no lag; crossover ωc = Kp·K exactly."""
    k = 2.5
    pilot = crossover_model(integrator(k), "elevator", "theta", 3.0)
    assert pilot.parameters["T_L"] == pytest.approx(0.0, abs=1e-9)
    assert pilot.parameters["T_I"] == pytest.approx(0.0, abs=1e-9)
    kp = pilot.parameters["Kp"]
    assert kp * k == pytest.approx(3.0, rel=1e-12)
    w = np.geomspace(0.1, 100.0, 4001)
    found = crossover_frequency(pilot, integrator(k), "elevator", "theta", w)
    assert found == pytest.approx(kp * k, rel=1e-3)  # log-interpolated on a 4001-point grid


def test_equalization_follows_the_plant():
    """Lead for K/s², lag for K (the note's rule); the sign keeps the loop negative feedback."""
    lead = crossover_model(double_integrator(1.0), "elevator", "theta", 2.0)
    assert lead.parameters["T_L"] > 0.0 and lead.parameters["T_I"] == 0.0
    negative = crossover_model(integrator(-1.0), "elevator", "theta", 2.0)
    assert negative.parameters["Kp"] < 0.0


def test_state_space_matches_the_exact_response_below_the_pade_range():
    """2nd-order Padé of e^{−0.3 s}: phase error < 0.2° up to ωτ = 0.9."""
    pilot = crossover_model(double_integrator(1.0), "elevator", "theta", 2.0, delay=0.3)
    model = pilot.state_space()
    w = np.array([0.5, 1.0, 3.0])
    s = 1j * w
    ss = [
        (model.C @ np.linalg.solve(si * np.eye(len(model.states)) - model.A, model.B))[0, 0]
        + model.D[0, 0]
        for si in s
    ]
    assert np.abs(np.angle(np.array(ss) / pilot.response(w), deg=True)).max() < 0.2
    assert np.abs(ss) == pytest.approx(np.abs(pilot.response(w)), rel=1e-12)


def test_pade_is_all_pass():
    num, den = pade(0.2, 3)
    s = 1j * np.array([0.1, 5.0, 50.0])
    assert np.abs(np.polyval(num, s) / np.polyval(den, s)) == pytest.approx(1.0, rel=1e-12)


def test_closed_attitude_loop_tracks_a_step():
    """θ/θ_target of the integrator loop: DC gain 1 (type-1 loop), stable."""
    plant = integrator(1.0)
    pilot = crossover_model(plant, "elevator", "theta", 2.0, delay=0.2)
    loop = close_attitude_loops(plant, [AttitudeLoop("theta", "elevator", pilot)])
    assert np.all(loop.eigenvalues().real < 0.0)
    j, k = loop.inputs.index("theta_target"), loop.outputs.index("theta")
    dc = loop.C[k] @ np.linalg.solve(-loop.A, loop.B[:, j]) + loop.D[k, j]
    assert dc == pytest.approx(1.0, rel=1e-9)


def test_connect_rejects_shared_names():
    with pytest.raises(ModelError, match="share"):
        connect([integrator(1.0), integrator(2.0)], [], ["elevator"], ["theta"])
