"""Unit tests of the simulated flight-test campaign (studies/seed002/campaign.py)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from flexflight.errors import IdentificationError
from flexflight.identify.data.input_design import evaluate_limit
from flexflight.studies.seed002.campaign import (
    Actuator,
    ManeuverSpec,
    actuate,
    fly_campaign,
    piloted_sweep,
)
from flexflight.studies.seed002.lateral_model import (
    PEDAL_GEARING,
    seed002_campaign,
    seed002_maneuvers,
    wide_body_lateral,
)


@pytest.fixture(scope="module")
def truth():  # type: ignore[no-untyped-def]
    return wide_body_lateral()


def test_actuator_lag_and_rate_limit() -> None:
    """Small step: first-order 1 − e^{−ω t} (exact per sample); large step: slope = rate limit."""
    dt = 0.01
    actuator = Actuator(bandwidth=20.0, rate_limit=1.0)
    times = np.arange(200) * dt
    small = actuate(np.full(200, 1e-3), dt, actuator)
    np.testing.assert_allclose(small[1:], 1e-3 * (1 - np.exp(-20.0 * times[:-1] - 20.0 * dt)))
    large = actuate(np.full(200, 1.0), dt, actuator)
    np.testing.assert_allclose(np.diff(large[:20]), 1.0 * dt)


def test_seed002_table1_matrix() -> None:
    """Seed 002 Table 1: 3+2+2+2+2+3+2+2 = 18 maneuvers, sweeps longer than 140 s."""
    names = [m.name for m in seed002_maneuvers()]
    assert len(names) == 18
    counts = {
        "manual_wheel_sweep": 3,
        "automated_wheel_sweep": 2,
        "automated_aileron_sweep": 2,
        "automated_flaperon_sweep": 2,
        "manual_wheel_doublet": 2,
        "manual_pedal_sweep": 3,
        "automated_rudder_sweep": 2,
        "manual_pedal_doublet": 2,
    }
    for prefix, count in counts.items():
        assert sum(n.rsplit("_", 1)[0] == prefix for n in names) == count
    assert all(m.duration > 140.0 for m in seed002_maneuvers() if m.kind.endswith("sweep"))


def test_noise_free_record_is_the_truth_response(truth) -> None:  # type: ignore[no-untyped-def]
    """Without noise or turbulence the outputs are the truth's response to the surfaces."""
    structure, modes = truth
    spec = replace(
        seed002_campaign(modes, maneuvers=["manual_pedal_doublet_1"]), noise={}, turbulence=None
    )
    data = fly_campaign(structure, spec, seed=3)
    u = np.column_stack(
        [data.channel(n) for n in ("aileron", "flaperon", "rudder")] + [np.zeros(data.times.size)]
    )
    y = structure.simulate(None, data.times, u)[0]
    for k, name in enumerate(structure.outputs):
        np.testing.assert_allclose(data.channel(name), y[:, k], atol=1e-12)
    np.testing.assert_allclose(
        data.channel("rudder_command"), PEDAL_GEARING * data.channel("pedal")
    )
    assert data.units["pedal"] == "m" and data.units["ay"] == "m/s^2"


def test_reproducible_by_seed(truth) -> None:  # type: ignore[no-untyped-def]
    structure, modes = truth
    spec = seed002_campaign(modes, maneuvers=["manual_wheel_doublet_2"])
    a, b = (fly_campaign(structure, spec, seed=5) for _ in range(2))
    c = fly_campaign(structure, spec, seed=6)
    np.testing.assert_array_equal(a.channel("beta"), b.channel("beta"))
    assert not np.array_equal(a.channel("beta"), c.channel("beta"))
    assert [m.name for m in a.maneuvers] == ["manual_wheel_doublet_2"]


def test_piloted_sweep_stays_near_the_load_limit() -> None:
    """The pilot's amplitude never exceeds 1.15 × A_max at the instantaneous frequency."""
    limit = ((0.1, 1.0, 10.0), (1.0, 0.5, 0.1))
    times = np.arange(0, 180, 0.05)
    signal = piloted_sweep(times, limit, 0.3, 12.0, None, np.random.default_rng(0))
    assert np.max(np.abs(signal)) <= 1.15 * float(evaluate_limit(limit, np.array(0.3)))
    late = times > 170.0
    assert np.max(np.abs(signal[late])) <= 1.15 * 0.5


def test_bad_maneuver_is_refused() -> None:
    with pytest.raises(IdentificationError, match="kind"):
        ManeuverSpec("x", "wheel", "sine", 10.0)
    with pytest.raises(IdentificationError, match="f_start"):
        ManeuverSpec("x", "wheel", "automated_sweep", 10.0, f_start=2.0, f_end=1.0)
