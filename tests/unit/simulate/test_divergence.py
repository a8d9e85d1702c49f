"""A run that leaves the model's domain stops with the time and the state and keeps what was
computed; a step beyond RK4's stability limit is warned about."""

import numpy as np
import pytest

from flexflight import RK4, TrimCondition, build_system, catalog, simulate, trim
from flexflight.simulate.simulate import RK4_STABILITY, SimulationError, StepSizeWarning


@pytest.fixture(scope="module")
def geri():
    system = build_system(catalog.load("mAEWing1"))
    return system, trim(system, TrimCondition.level(23.0, 305.0))


@pytest.mark.filterwarnings("ignore:invalid value encountered:RuntimeWarning")  # Euler angles
def test_too_long_a_step_is_warned_and_the_blow_up_stops_with_time_state_and_history(geri):
    system, point = geri
    fastest = max(m.frequency for m in system.aircraft.elastic.modes)
    step = 1.5 * RK4_STABILITY / fastest  # RK4 amplifies the fastest mode every step
    with (
        pytest.warns(StepSizeWarning, match="stability limit"),
        pytest.raises(SimulationError) as stopped,
    ):
        simulate(system, point, 60.0, method=RK4(step))
    message = str(stopped.value)
    assert " t = " in message and "kept 0 to " in message
    kept = stopped.value.history
    assert kept.times.size >= 2 and np.all(np.isfinite(kept.states))
    assert kept.times[-1] < 60.0  # stopped early, the good part kept


def test_a_step_within_the_limit_is_not_warned(geri, recwarn):
    system, point = geri
    simulate(system, point, 0.05, method=RK4(0.005))
    assert not [w for w in recwarn if issubclass(w.category, StepSizeWarning)]


@pytest.mark.filterwarnings("ignore:invalid value encountered:RuntimeWarning")  # Euler angles
def test_a_stopped_run_keeps_only_the_chosen_outputs(geri):
    """The history kept by a compiled run that blew up has the outputs asked for."""
    system, point = geri
    fastest = max(m.frequency for m in system.aircraft.elastic.modes)
    method = RK4(1.5 * RK4_STABILITY / fastest, compiled=True)
    with pytest.warns(StepSizeWarning), pytest.raises(SimulationError) as stopped:
        simulate(system, point, 60.0, method=method, outputs=["q", "nz"])
    kept = stopped.value.history
    assert kept.output_names.names == ("q", "nz")
    assert kept.outputs.shape == (kept.times.size, 1, 2)
    assert np.all(np.isfinite(kept.outputs))
