"""The compiled extended-Kalman predictor equals the numpy one (issue 16 item 5).

``AircraftModel(compiled=True)`` makes :class:`AircraftDynamics` step every θ row with the
compiled RK4 (``rk4_outputs_compiled``, one parameter set per row) instead of the numpy RK4
batched over the rows; the correction/innovation loop, the input grid and the gust
interpolation are shared. Both integrate the same stages with the same inputs, so they agree
to round-off: the kernels sum in a different order and solve the quasi-static modes by
different LU codes (``flexflight.assembly.compiled``), about 1e-15 relative per evaluation;
over 21 samples of a stable closed loop that stays below 1e-11 of the largest innovation
(the compiled-kernel tests hold single RK4 runs to 1e-12).

Case: Waszak–Schmidt with mode1 quasi-static and mode2 dynamic (so both the implicit
quasi-static solve and modal filter states are exercised), Dryden u and w forming-filter
states started away from zero, two RK4 substeps per sample, a nonzero gain on every filter
state, three θ rows.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from flexflight import TrimCondition, build_system, catalog, trim
from flexflight.assembly.options import ModeSelection, ModeTreatment
from flexflight.identify.structures.aircraft_model import AircraftModel
from flexflight.identify.structures.parameterized_model import ManeuverRecord
from flexflight.identify.time_domain.extended_filter import (
    AircraftDynamics,
    GustShaping,
    GustStartModel,
)
from flexflight.identify.time_domain.filter_error import NoiseLinearization
from flexflight.identify.time_domain.output_error import MeasurementProblem
from flexflight.simulate.inputs import doublet

PARAMETERS = ("CZ:alpha", "Cm:alpha", "Cm:q", "Cm:control:elevator")
OUTPUTS = ("q", "theta", "nz", "alpha")
NOISE = ("gust_u", "gust_w")


@pytest.fixture(scope="module")
def case() -> tuple[AircraftModel, ManeuverRecord]:
    aircraft = catalog.load("waszak-schmidt")
    selection = ModeSelection(
        ModeTreatment.OFF, {"mode1": ModeTreatment.QUASI_STATIC, "mode2": ModeTreatment.DYNAMIC}
    )
    system = build_system(aircraft, None, selection)
    point = trim(system, TrimCondition.level(speed=150.0, altitude=3000.0)).point
    model = AircraftModel(
        system, point, PARAMETERS, ("elevator",), OUTPUTS, substeps=2, compiled=True
    )
    times = np.arange(0.0, 0.4 + 1e-9, 0.02)
    elevator = doublet(times, np.radians(1.5), 0.05, 0.1)[:, None]
    outputs = np.random.default_rng(5).normal(0.0, 1e-3, (times.size, len(OUTPUTS)))
    return model, ManeuverRecord("doublet", times, elevator, outputs, ("elevator",), OUTPUTS)


def _dynamics(model: AircraftModel, record: ManeuverRecord) -> AircraftDynamics:
    gusts = GustShaping.dryden(150.0, 3000.0)
    measured = GustStartModel(model, NOISE, gusts)
    problem = MeasurementProblem(measured, [record], None, (), None, True, "central", "test")
    return AircraftDynamics(model, problem, NOISE, gusts)


def _rows(model: AircraftModel) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    rng = np.random.default_rng(2)
    theta = model.start * (1.0 + 0.05 * rng.normal(size=(3, len(PARAMETERS))))
    initial = np.column_stack(
        [rng.normal(0.0, [0.3, 0.3, 0.005, 0.005], (3, 4)), rng.normal(0.0, 0.3, (3, 3))]
    )
    return theta, initial, rng.normal(0.0, 1e-3, (3, len(OUTPUTS)))


def test_compiled_innovations_equal_the_numpy_ones(case) -> None:
    model, record = case
    fast = _dynamics(model, record)
    plain = _dynamics(replace(model, compiled=False), record)
    theta, initial, bias = _rows(model)
    n_states = len(fast.filter_states) + 3
    assert n_states == 9  # u, w, q, θ, η_2, η̇_2 and three forming-filter states
    gain = np.random.default_rng(4).normal(0.0, 0.2, (3, n_states, len(OUTPUTS)))

    def design(lin: NoiseLinearization) -> np.ndarray:
        assert lin.phi.shape == (3, n_states, n_states)
        return gain

    expected = plain.innovations(0, theta, initial, bias, design)
    got = fast.innovations(0, theta, initial, bias, design)
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-11 * np.abs(expected).max())
    linear_fast = fast.linearization(0, theta, initial)
    linear_plain = plain.linearization(0, theta, initial)
    # central differences of 1e-5: round-off 1e-15 / 1e-5 amplified, so 1e-8 of each block
    for a, b in zip(
        (linear_fast.phi, linear_fast.c), (linear_plain.phi, linear_plain.c), strict=True
    ):
        np.testing.assert_allclose(a, b, rtol=0, atol=1e-8 * np.abs(b).max())


def test_without_gain_the_compiled_predictor_is_the_simulation(case) -> None:
    """K = 0: the predictor is :meth:`AircraftModel.simulate` (the compiled RK4 of the whole
    record), here without gust states, so the model's own simulation is the reference."""
    model, record = case
    problem = MeasurementProblem(model, [record], None, (), None, True, "central", "test")
    dynamics = AircraftDynamics(model, problem, NOISE)
    theta, initial, bias = _rows(model)
    nu = dynamics.innovations(
        0, theta, initial[:, :4], bias, lambda lin: np.zeros((3, lin.phi.shape[-1], 4))
    )
    expected = model.simulate(theta, initial[:, :4], record) + bias[:, None, :]
    np.testing.assert_allclose(
        record.outputs[None] - nu, expected, rtol=0, atol=1e-11 * np.abs(expected).max()
    )
