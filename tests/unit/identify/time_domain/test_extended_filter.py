"""Filter error for the nonlinear aircraft (extended Kalman predictor, steady gain).

Limiting case (Jategaonkar 2015 ch. 5: with no process noise the filter-error cost is the
output-error cost): with F = 0 (no process-noise input) the gain is zero, the innovation
covariance is R and the predictor is the model's own simulation, so the estimate, the cost
and the bounds are those of output error. Compared to 1e-6 of a Cramér–Rao bound (the two
run the same RK4; the remaining difference is the convergence tolerance of the shared loop,
which takes the same steps).
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.linalg import solve_discrete_lyapunov

from flexflight import TrimCondition, build_system, catalog, trim
from flexflight.assembly.options import ModeSelection
from flexflight.core.turbulence import dryden_shaping_filter
from flexflight.errors import IdentificationError
from flexflight.identify.structures.aircraft_model import AircraftModel
from flexflight.identify.structures.parameterized_model import ManeuverRecord
from flexflight.identify.time_domain.extended_filter import (
    AircraftDynamics,
    GustShaping,
    GustStartModel,
    estimate_filter_error_nonlinear,
)
from flexflight.identify.time_domain.output_error import MeasurementProblem, estimate_output_error
from flexflight.linearize import linearize
from flexflight.simulate.inputs import three_two_one_one

PARAMETERS = ("Cm:alpha", "Cm:q", "Cm:control:elevator")
OUTPUTS = ("q", "theta", "alpha")
NOISE = np.radians([0.1, 0.05, 0.05])


def _model() -> AircraftModel:
    aircraft = catalog.load("waszak-schmidt")
    system = build_system(aircraft, None, ModeSelection.rigid())
    point = trim(system, TrimCondition.level(speed=150.0, altitude=3000.0)).point
    return AircraftModel(system, point, PARAMETERS, ("elevator",), OUTPUTS, compiled=True)


def _record(model: AircraftModel, theta: np.ndarray) -> ManeuverRecord:
    times = np.arange(0.0, 2.0 + 1e-9, 0.04)
    elevator = three_two_one_one(times, np.radians(1.5), 0.2, 0.3)[:, None]
    plain = ManeuverRecord(
        "3211", times, elevator, np.zeros((times.size, 3)), ("elevator",), OUTPUTS
    )
    clean = model.simulate(theta[None], np.zeros((1, 4)), plain)[0]
    noisy = clean + np.random.default_rng(3).normal(size=clean.shape) * NOISE
    return ManeuverRecord("3211", times, elevator, noisy, ("elevator",), OUTPUTS)


# 1.9 s with the compiled predictor (23 s with the numpy one; the two are compared in
# test_extended_filter_compiled.py)
def test_without_process_noise_filter_error_is_output_error() -> None:
    model = _model()
    record = _record(model, model.start)
    start = 1.1 * model.start
    oe = estimate_output_error(model, [record], start, max_iterations=10)
    fe = estimate_filter_error_nonlinear(
        model, [record], start, process_noise_inputs=[], max_iterations=10
    )
    assert oe.converged and fe.converged
    np.testing.assert_allclose(fe.estimate, oe.estimate, rtol=0, atol=1e-6 * oe.cramer_rao.min())
    np.testing.assert_allclose(fe.cramer_rao, oe.cramer_rao, rtol=1e-6)
    np.testing.assert_allclose(fe.innovations["3211"], oe.residuals["3211"], atol=1e-8)
    assert not np.any(fe.kalman_gain["3211"])


def test_linearization_is_the_short_period_of_the_model() -> None:
    """Φ of the filter states (u, w, q, θ) has the eigenvalues e^{λΔt} of the model's own
    linearization (``flexflight.linearize``) to the accuracy of the differences."""
    model = _model()
    record = _record(model, model.start)
    problem = MeasurementProblem(model, [record], None, (), None, True, "central", "test")
    dynamics = AircraftDynamics(model, problem, ("gust_w",))
    lin = dynamics.linearization(0, model.start[None], np.zeros((1, 4)))
    linear = linearize(model.system, model.point)
    keep = [model.system.chart_states.index(n) for n in model.initial]
    a = linear.A[np.ix_(keep, keep)]
    expected = np.sort_complex(np.exp(np.linalg.eigvals(a) * record.sample_interval))
    np.testing.assert_allclose(np.sort_complex(np.linalg.eigvals(lin.phi[0])), expected, atol=1e-4)
    assert np.any(lin.noise[0] != 0.0) and np.any(lin.feedthrough[0] != 0.0)


def test_record_inputs_cannot_be_process_noise() -> None:
    model = _model()
    record = _record(model, model.start)
    with pytest.raises(IdentificationError, match="not record inputs"):
        estimate_filter_error_nonlinear(model, [record], process_noise_inputs=["elevator"])


def _gust_problem(model: AircraftModel) -> tuple[AircraftDynamics, GustStartModel, ManeuverRecord]:
    record = _record(model, model.start)
    gusts = GustShaping.dryden(150.0, 3000.0)
    start_model = GustStartModel(model, ("gust_u", "gust_w"), gusts)
    problem = MeasurementProblem(start_model, [record], None, (), None, True, "central", "test")
    return AircraftDynamics(model, problem, ("gust_u", "gust_w"), gusts), start_model, record


def test_dryden_forming_filter_has_unit_stationary_variance() -> None:
    """Closed form: the sampled forming filter at σ = 1 has a stationary gust variance
    c P cᵀ = 1 (P from the discrete Lyapunov equation), and the u filter is the exact lag
    T = e^{−Δt V/L_u}."""
    for axis, length in (("u", 533.4), ("w", 266.7)):
        transition, q, c = dryden_shaping_filter(axis, 0.02, 150.0, length)
        spread = solve_discrete_lyapunov(transition, q)
        assert c @ spread @ c == pytest.approx(1.0, rel=1e-10)
    transition, _, _ = dryden_shaping_filter("u", 0.02, 150.0, 533.4)
    assert transition[0, 0] == pytest.approx(np.exp(-0.02 * 150.0 / 533.4), rel=1e-12)


def test_gust_states_in_the_predictor() -> None:
    """With K = 0 the gust-augmented predictor is the deterministic simulation of
    :class:`GustStartModel` (the forming filters' free decay from x_g,0) to round-off, and
    its linearization holds the forming filters (1e-10: the chart round trip at each sample):
    Φ_gg = T, D_w = 0, and the gust columns of C
    are the white-noise feed-through D_w times the filter's output map c."""
    model = _model()
    dynamics, start_model, record = _gust_problem(model)
    x0 = np.array([[0.0, 0.0, 0.0, 0.0, 0.6, -0.4, 0.3]])
    expected = start_model.simulate(model.start[None], x0, record)[0]
    bias = np.zeros((1, 3))
    nu = dynamics.innovations(0, model.start[None], x0, bias, lambda lin: np.zeros((1, 7, 3)))
    np.testing.assert_allclose(record.outputs - nu[0], expected, rtol=0, atol=1e-10)
    still = np.zeros((1, 7))  # linearized in still air, as the white-noise model
    lin = dynamics.linearization(0, model.start[None], still)
    transition, output, noise = GustShaping.dryden(150.0, 3000.0).discrete(
        ("gust_u", "gust_w"), record.sample_interval
    )
    np.testing.assert_allclose(lin.phi[0, 4:, 4:], transition)
    np.testing.assert_allclose(lin.noise[0, 4:], noise)
    assert not np.any(lin.noise[0, :4]) and not np.any(lin.feedthrough)
    white = AircraftDynamics(model, dynamics.problem, ("gust_u", "gust_w"))
    plain = white.linearization(0, model.start[None], still[:, :4])
    np.testing.assert_allclose(lin.c[0, :, 4:], plain.feedthrough[0] @ output, atol=1e-8)


def test_gust_filter_needs_gust_inputs() -> None:
    with pytest.raises(IdentificationError, match="no Dryden forming filter"):
        GustShaping.dryden(150.0, 3000.0).discrete(("elevator",), 0.02)


def test_dryden_intensity_ratios_are_those_of_mil_hdbk_1797() -> None:
    """MIL-HDBK-1797 (via ``turbulence_parameters``): isotropic above 2000 ft
    (σ_u = σ_v = σ_w); below 1000 ft σ_u/σ_w = σ_v/σ_w = 1/(0.177 + 0.000823 h)^0.4, h in ft."""
    high = GustShaping.dryden(150.0, 3000.0).intensity_ratios
    assert high == pytest.approx({"gust_u": 1.0, "gust_v": 1.0, "gust_w": 1.0}, rel=1e-12)
    h_ft = 200.0 / 0.3048
    low = GustShaping.dryden(60.0, 200.0).intensity_ratios
    expected = 1.0 / (0.177 + 0.000823 * h_ft) ** 0.4
    assert low == pytest.approx({"gust_u": expected, "gust_v": expected, "gust_w": 1.0})


def test_a_shared_intensity_needs_the_gust_model() -> None:
    model = _model()
    record = _record(model, model.start)
    with pytest.raises(IdentificationError, match="shared_intensity needs the gust model"):
        estimate_filter_error_nonlinear(
            model, [record], process_noise_inputs=["gust_w"], shared_intensity=True
        )
    no_ratios = GustShaping(150.0, {"gust_w": 266.7})
    with pytest.raises(IdentificationError, match="no intensity ratio for \\['gust_w'\\]"):
        estimate_filter_error_nonlinear(
            model, [record], process_noise_inputs=["gust_w"], gusts=no_ratios,
            shared_intensity=True,
        )  # fmt: skip
