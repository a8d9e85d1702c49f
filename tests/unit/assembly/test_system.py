"""Invariants of the mean-axis flexible aircraft (seed 001 equations, seed 000 §II.A).

These check identities of the formulation, not published values.
"""

from dataclasses import replace

import numpy as np
import pytest

from flexflight.assembly.options import ModeSelection, ModeTreatment
from flexflight.assembly.system import build_system
from flexflight.errors import ModelError
from flexflight.linearize import linearize
from flexflight.trim import TrimCondition, trim


def level_state(system, speed=120.0, altitude=1000.0, alpha=0.05):
    x = np.zeros(len(system.states))
    x[0], x[2] = speed * np.cos(alpha), speed * np.sin(alpha)
    x[6:10] = [np.cos(alpha / 2), 0.0, np.sin(alpha / 2), 0.0]
    x[12] = -altitude
    return x


def test_batch_axis_gives_the_same_rows(aircraft):
    system = build_system(aircraft)
    rng = np.random.default_rng(1)
    x = level_state(system) + rng.normal(0, 0.01, (5, len(system.states))) * 0
    x = np.tile(level_state(system), (5, 1))
    x[:, 13:] = rng.normal(0, 0.05, (5, len(system.states) - 13))
    u = rng.normal(0, 0.05, (5, len(system.inputs)))
    batch = system.rhs(0.0, x, u)
    single = np.array([system.rhs(0.0, x[i], u[i]) for i in range(5)])
    assert np.allclose(batch, single, rtol=1e-13, atol=1e-13)
    assert system.output(0.0, x[None], u[None]).shape == (1, 5, len(system.outputs))


def test_all_modes_off_equals_the_rigid_aircraft(aircraft):
    """Same trim and the same A matrix (issue 2, must hold)."""
    condition = TrimCondition.level(120.0, 1000.0)
    off = build_system(aircraft, modes=ModeSelection.rigid())
    rigid = build_system(aircraft.rigid())
    tp_off, tp_rigid = trim(off, condition), trim(rigid, condition)
    for name, value in tp_rigid.variables.items():
        assert tp_off.variables[name] == pytest.approx(value, abs=1e-12)
    lin_off, lin_rigid = linearize(off, tp_off), linearize(rigid, tp_rigid)
    assert lin_off.states.names == lin_rigid.states.names
    assert np.allclose(lin_off.A, lin_rigid.A, rtol=1e-12, atol=1e-12)
    assert np.allclose(lin_off.B, lin_rigid.B, rtol=1e-12, atol=1e-12)


def test_vanishing_dynamic_pressure_recovers_in_vacuo_modes():
    """As q̄ S → 0 the elastic eigenvalues tend to -ζω ± iω√(1-ζ²) (issue 2, must hold)."""
    from conftest import synthetic_aircraft

    tiny = synthetic_aircraft(scale_area=1e-10)
    system = build_system(tiny)
    x = level_state(system)
    lin = linearize(system, _point(system, x), check=False)
    eigenvalues = lin.eigenvalues()
    for mode in tiny.elastic.modes:
        w, z = mode.frequency, mode.damping
        expected = -z * w + 1j * w * np.sqrt(1 - z * z)
        assert np.min(np.abs(eigenvalues - expected)) < 1e-6 * w


def test_quasi_static_mode_is_the_steady_state_of_the_dynamic_mode(aircraft):
    """η_qs of a quasi-static mode zeroes η̈ of the same mode modelled dynamically (seed 000 eq 6)."""
    qs = build_system(aircraft, modes=ModeSelection(ModeTreatment.QUASI_STATIC))
    dyn = build_system(aircraft)
    x_rigid = level_state(qs)
    x_rigid[3:6] = [0.02, -0.01, 0.03]
    u = qs.input_vector({"elevator": 0.03, "aileron": -0.02, "throttle_main": 0.4})
    y = qs.output(0.0, x_rigid, u)
    eta = np.array([y[qs.outputs.index(f"eta_{m}")] for m in dyn.dynamic_modes])
    x_dyn = np.concatenate([x_rigid, eta, np.zeros_like(eta)])
    derivative_dyn = dyn.rhs(0.0, x_dyn, u)
    assert np.allclose(derivative_dyn[13 + eta.size :], 0.0, atol=1e-10)
    assert np.allclose(derivative_dyn[:13], qs.rhs(0.0, x_rigid, u), rtol=1e-12, atol=1e-12)


def test_frequency_scale_halves_in_vacuo_frequencies(aircraft):
    system = build_system(
        aircraft, modes=ModeSelection(frequency_scale=0.5, mode_scales={"bend1": 0.7})
    )
    base = {m.name: m.frequency for m in aircraft.elastic.modes}
    assert np.allclose(
        system.params.omega, [base["bend1"] * 0.35, base["tors1"] * 0.5, base["asym1"] * 0.5]
    )


def test_station_acceleration_of_a_rigid_rotation(aircraft):
    """With modes off, a station's acceleration is a_cg + ω̇×r + ω×(ω×r)."""
    system = build_system(aircraft, modes=ModeSelection.rigid())
    x = level_state(system)
    x[3:6] = [0.1, 0.2, -0.05]
    u = system.input_vector({"elevator": 0.1})
    y = system.output(0.0, x, u)
    dx = system.rhs(0.0, x, u)
    omega, omega_dot = x[3:6], dx[3:6]
    r = aircraft.station("pilot").position - aircraft.mass_case(None).cg
    a_cg = dx[0:3] + np.cross(omega, x[0:3])
    expected = a_cg + np.cross(omega_dot, r) + np.cross(omega, np.cross(omega, r))
    got = [y[system.outputs.index(f"a{k}_pilot")] for k in "xyz"]
    assert np.allclose(got, expected, rtol=1e-12)


def test_level_flight_load_factors_are_gravity_in_body_axes(aircraft):
    """Unaccelerated flight: the specific force is -g, so n_z = cos θ and n_x = sin θ."""
    system = build_system(aircraft)
    tp = trim(system, TrimCondition.level(120.0, 1000.0))
    theta = tp.outputs["theta"]
    for station in ("", "_pilot", "_tip_left"):
        assert tp.outputs[f"nz{station}"] == pytest.approx(np.cos(theta), abs=1e-9)
        assert tp.outputs[f"nx{station}"] == pytest.approx(np.sin(theta), abs=1e-9)


def test_unknown_mode_in_selection_is_rejected(aircraft):
    with pytest.raises(ModelError, match="unknown modes"):
        build_system(aircraft, modes=ModeSelection(overrides={"nope": ModeTreatment.OFF}))


def test_stability_axes_equal_the_rotated_body_axes(aircraft):
    """The same aerodynamics written in stability axes give the same derivative."""
    from flexflight.model.aircraft import STABILITY_ROWS, AeroModel, CoefficientSet

    system = build_system(aircraft)
    x = level_state(system, alpha=0.0)
    x[13:16] = [0.1, -0.05, 0.02]
    u = system.input_vector({"elevator": 0.02})
    c = aircraft.aero.coefficients
    # at alpha = 0 exactly: CD = -CX, CL = -CZ
    matrix = c.matrix.copy()
    matrix[0] *= -1
    matrix[2] *= -1
    stab = replace(
        aircraft,
        aero=AeroModel("stability", CoefficientSet(STABILITY_ROWS, c.features, matrix, c.unknown)),
    )
    assert np.allclose(
        build_system(stab).rhs(0.0, x, u), system.rhs(0.0, x, u), rtol=1e-12, atol=1e-12
    )


def _point(system, x):
    from flexflight.assembly.system import OperatingPoint

    return OperatingPoint(x, system.input_vector({"throttle_main": 0.3}))


# air velocities (u, v, w) [m/s] in every quadrant of (u, w), on the axes and with sideslip
AIR_VELOCITIES = np.array(
    [
        [60.0, 0.0, 5.0],
        [60.0, 4.0, -5.0],
        [-60.0, 3.0, 5.0],
        [-60.0, -2.0, -5.0],
        [-60.0, 0.0, 0.0],  # tail first, on the negative u axis
        [0.0, 1.0, 30.0],  # u = 0: straight down through the wing
        [0.0, -1.0, -30.0],
        [0.5, 20.0, 0.0],  # nearly pure sideslip (at u = w = 0, α and its rate are undefined)
        [5.0, -40.0, 0.1],
    ]
)


def _air_state(system, velocity):
    """Level attitude at 1000 m, body velocity ``velocity`` (still air: the air velocity)."""
    x = np.zeros((len(velocity), len(system.states)))
    x[:, 0:3] = velocity
    x[:, 6] = 1.0
    x[:, 12] = -1000.0
    return x


def test_aerodynamic_angles_are_right_in_every_quadrant(aircraft):
    system = build_system(aircraft, modes=ModeSelection.rigid())
    x = _air_state(system, AIR_VELOCITIES)
    u_, v_, w_ = AIR_VELOCITIES.T
    y = system.output(0.0, x, np.zeros((len(x), len(system.inputs))))
    alpha, beta = y[:, system.outputs.index("alpha")], y[:, system.outputs.index("beta")]
    assert np.all(np.isfinite(y))
    np.testing.assert_allclose(alpha, np.arctan2(w_, u_), rtol=0, atol=1e-15)
    speed = np.sqrt(u_**2 + v_**2 + w_**2)
    np.testing.assert_allclose(beta, np.arcsin(v_ / speed), rtol=0, atol=1e-14)
    np.testing.assert_allclose(np.cos(beta) * np.cos(alpha) * speed, u_, atol=1e-12)
    np.testing.assert_allclose(np.cos(beta) * np.sin(alpha) * speed, w_, atol=1e-12)


@pytest.mark.parametrize("velocity", AIR_VELOCITIES[[0, 1, 2, 3, 5, 6]].tolist())
def test_complex_step_derivative_of_the_angles_equals_finite_differences(aircraft, velocity):
    """The linearization differentiates α, β and γ by complex step: exact in every quadrant
    (off the negative u axis, where α jumps from π to -π)."""
    from flexflight.core.jacobian import central_difference, complex_step

    system = build_system(aircraft, modes=ModeSelection.rigid())
    names = [system.outputs.index(n) for n in ("alpha", "beta", "gamma")]
    base = _air_state(system, np.array([velocity]))[0]
    base[6:10] = [np.cos(0.2), 0.05, np.sin(0.2), 0.0]  # pitched and rolled: γ ≠ α

    def angles(v):
        x = np.tile(base.astype(v.dtype), (v.shape[0], 1))
        x[:, 0:3] = v
        return system.output(0.0, x, np.zeros((v.shape[0], len(system.inputs))))[:, names]

    exact = complex_step(angles, np.asarray(velocity))
    reference = central_difference(angles, np.asarray(velocity), 1e-7)
    assert np.all(np.isfinite(exact))
    np.testing.assert_allclose(exact, reference, rtol=1e-6, atol=1e-8)


def test_flight_path_angle_at_zero_inertial_speed_is_finite(aircraft):
    """Hovering into a 30 m/s headwind: air data are fine, the inertial velocity is zero.

    (Without α̇, β̇ derivatives: their terms use the gradient of the kinematic angles.)"""
    from flexflight.model.aircraft import AeroModel, CoefficientSet

    c = aircraft.aero.coefficients
    matrix = c.matrix.copy()
    matrix[:, [c.features.index("alpha_dot"), c.features.index("beta_dot")]] = 0.0
    aero = AeroModel(aircraft.aero.axes, CoefficientSet(c.rows, c.features, matrix, c.unknown))
    system = build_system(
        replace(aircraft, aero=aero), modes=ModeSelection.rigid(), wind_e=np.array([-30.0, 0, 0])
    )
    assert not system.params.has_implicit_rates
    x = _air_state(system, np.zeros((1, 3)))
    y = system.output(0.0, x, np.zeros((1, len(system.inputs))))[0]
    assert y[system.outputs.index("speed")] == pytest.approx(30.0)
    assert np.all(np.isfinite(y))
    assert y[system.outputs.index("gamma")] == 0.0


@pytest.mark.parametrize("speed", [0.0, 1e-4])
def test_airspeed_near_zero_stops_with_the_time_and_the_state(aircraft, speed):
    from flexflight.errors import FlexflightError, FlightEnvelopeError

    system = build_system(aircraft, modes=ModeSelection.rigid())
    x = _air_state(system, np.array([[60.0, 0.0, 5.0], [speed, 0.0, 0.0]]))
    u = np.zeros((2, len(system.inputs)))
    with pytest.raises(FlightEnvelopeError) as info:
        system.rhs(1.25, x, u)
    message = str(info.value)
    assert isinstance(info.value, FlexflightError) and "\n" not in message
    assert "t = 1.25 s" in message and "element 1" in message and "airspeed" in message
    assert f"[{speed:.6g}, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, -1000]" in message


def test_operating_point_holds_read_only_copies(aircraft):
    import pickle

    from flexflight.assembly.system import OperatingPoint

    system = build_system(aircraft)
    x, u = level_state(system), system.input_vector({"throttle_main": 0.3})
    point = OperatingPoint(x, u)
    x[0], u[0] = 0.0, 1.0  # the caller's arrays stay the caller's
    assert point.state[0] == pytest.approx(120.0 * np.cos(0.05)) and point.input[0] == 0.0
    for other in (point, replace(point, time=2.0)):
        for array in (other.state, other.input):
            with pytest.raises(ValueError, match="read-only"):
                array[0] = 0.0
    copied = pickle.loads(pickle.dumps(point))
    np.testing.assert_array_equal(copied.state, point.state)
    assert copied.time == point.time
