"""AircraftModel: the flexible aircraft as a ParameterizedModel (batched derivatives)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.signal import lfilter

from flexflight import RK4, TrimCondition, build_system, catalog, simulate, trim
from flexflight.assembly.options import ModeSelection, ModeTreatment
from flexflight.errors import IdentificationError
from flexflight.identify.structures.aircraft_model import AircraftModel
from flexflight.identify.structures.parameterized_model import ManeuverRecord
from flexflight.simulate.inputs import three_two_one_one

OUTPUTS = ("q", "theta", "nz", "alpha")
PARAMETERS = ("CZ:alpha", "Cm:alpha", "Cm:q", "Cm:control:elevator")
DT = 0.02


@pytest.fixture(scope="module")
def setup() -> tuple[object, object, np.ndarray]:
    aircraft = catalog.load("waszak-schmidt")
    selection = ModeSelection(ModeTreatment.DYNAMIC, {"mode3": ModeTreatment.QUASI_STATIC})
    system = build_system(aircraft, modes=selection)
    point = trim(system, TrimCondition.level(speed=150.0, altitude=3000.0))
    times = np.arange(0.0, 3.0 + DT / 2, DT)
    command = three_two_one_one(times, np.radians(1.0), 0.2, 0.3)
    return system, point, command


def _record(times: np.ndarray, elevator: np.ndarray) -> ManeuverRecord:
    zeros = np.zeros((times.size, len(OUTPUTS)))
    return ManeuverRecord("m", times, elevator[:, None], zeros, ("elevator",), OUTPUTS)


def test_start_is_in_the_file_convention(setup) -> None:
    """Source: waszak-schmidt.yaml (CZα = −0.051/deg, Cmq = −34.75 per q c̄/2V, Cmδe =
    −0.045/deg); exact unit conversions, so round-off tolerance."""
    system, point, _ = setup
    model = AircraftModel(system, point.point, PARAMETERS, ("elevator",), OUTPUTS)
    expected = [-0.051 * 180 / np.pi, -0.029 * 180 / np.pi, -34.75, -0.045 * 180 / np.pi]
    np.testing.assert_allclose(model.start, expected, rtol=1e-12)
    np.testing.assert_allclose(model.matrix(model.start), system.params.matrix, rtol=1e-15)


def test_zero_order_hold_equals_simulate(setup) -> None:
    """Same RK4 step and zero-order hold as flexflight.simulate: equal to round-off."""
    system, point, command = setup
    times = np.arange(0.0, 3.0 + DT / 2, DT)
    history = simulate(system, point, 3.0, {"elevator": command}, method=RK4(DT), limits=False)
    model = AircraftModel(
        system, point.point, PARAMETERS, ("elevator",), OUTPUTS, input_hold="zero-order"
    )
    y = model.simulate(model.start[None], np.zeros((1, 4)), _record(times, command))
    expected = np.column_stack([history.signal(o) for o in OUTPUTS])
    np.testing.assert_allclose(y[0], expected, rtol=0, atol=1e-13)


def test_batch_rows_equal_single_runs_and_initial_offsets(setup) -> None:
    """Regression: each batch row is its own simulation (kernel batch axis, to 1e-12)."""
    system, point, command = setup
    times = np.arange(0.0, 3.0 + DT / 2, DT)
    record = _record(times, command)
    model = AircraftModel(system, point.point, PARAMETERS, ("elevator",), OUTPUTS)
    rng = np.random.default_rng(0)
    theta = model.start * (1 + 0.2 * rng.normal(size=(3, len(PARAMETERS))))
    initial = rng.normal(0, [0.5, 0.5, 0.01, 0.01], (3, 4))
    batch = model.simulate(theta, initial, record)
    assert batch.shape == (3, times.size, len(OUTPUTS))
    for i in range(3):
        single = model.simulate(theta[i : i + 1], initial[i : i + 1], record)[0]
        np.testing.assert_allclose(batch[i], single, rtol=0, atol=1e-12)
    assert abs(batch[0, 0, 0] - initial[0, 2]) < 1e-12  # q(0) = trim q (0) + offset


def test_linear_input_hold_converges_at_fourth_order(setup) -> None:
    """Smooth input (first-order actuator, τ = 0.05 s): halving the RK4 step divides the
    error by about 2⁴; the fastest dynamic mode (22 rad/s, ω·Δt = 0.44) is resolved at the
    50 Hz sample rate to < 1e-3 of the signal (measured 6e-5 on nz)."""
    system, point, command = setup
    times = np.arange(0.0, 3.0 + DT / 2, DT)
    decay = np.exp(-DT / 0.05)
    record = _record(times, lfilter([1 - decay], [1, -decay], command))
    start = AircraftModel(system, point.point, PARAMETERS, ("elevator",), OUTPUTS).start
    runs = {}
    for n in (1, 2, 8):
        model = AircraftModel(system, point.point, PARAMETERS, ("elevator",), OUTPUTS, substeps=n)
        runs[n] = model.simulate(start[None], np.zeros((1, 4)), record)[0]
    error_1 = np.max(np.abs(runs[1] - runs[8]), axis=0)
    error_2 = np.max(np.abs(runs[2] - runs[8]), axis=0)
    assert np.all(error_1 / error_2 > 8.0)
    assert np.all(error_1 < 1e-3 * np.std(runs[8], axis=0))


def test_bad_names_are_refused(setup) -> None:
    system, point, _ = setup
    with pytest.raises(IdentificationError, match="'CL:alpha'"):
        AircraftModel(system, point.point, ("CL:alpha",), ("elevator",), OUTPUTS)
    with pytest.raises(IdentificationError, match="outputs"):
        AircraftModel(system, point.point, ("Cm:q",), ("elevator",), ("nope",))
    model = AircraftModel(system, point.point, ("Cm:q",), ("elevator",), OUTPUTS)
    times = np.arange(0.0, 1.0, DT)
    record = ManeuverRecord(
        "m", times, np.zeros((times.size, 1)), np.zeros((times.size, 4)), ("throttle",), OUTPUTS
    )
    with pytest.raises(IdentificationError, match="needs"):
        model.simulate(model.start[None], np.zeros((1, 4)), record)


@pytest.mark.parametrize(("hold", "substeps"), [("linear", 1), ("linear", 2), ("zero-order", 2)])
def test_compiled_integration_equals_the_numpy_one(setup, hold: str, substeps: int) -> None:
    """The compiled RK4 (one run per θ row, same stages and input hold) gives the numpy
    results to round-off (1e-12 of the signal)."""
    system, point, command = setup
    times = np.arange(0.0, 3.0 + DT / 2, DT)
    record = _record(times, command)
    options = {"substeps": substeps, "input_hold": hold}
    plain = AircraftModel(system, point.point, PARAMETERS, ("elevator",), OUTPUTS, **options)
    fast = AircraftModel(
        system, point.point, PARAMETERS, ("elevator",), OUTPUTS, compiled=True, **options
    )
    rng = np.random.default_rng(1)
    theta = plain.start * (1 + 0.1 * rng.normal(size=(3, len(PARAMETERS))))
    initial = rng.normal(0, [0.5, 0.5, 0.01, 0.01], (3, 4))
    expected = plain.simulate(theta, initial, record)
    np.testing.assert_allclose(
        fast.simulate(theta, initial, record), expected, rtol=0, atol=1e-12 * np.abs(expected).max()
    )
