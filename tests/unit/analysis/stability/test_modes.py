"""Labelled modes: classical names from participation factors, elastic coupling, shapes."""

import numpy as np
import pytest

from flexflight import catalog
from flexflight.analysis import modes
from flexflight.assembly.system import build_system
from flexflight.linearize import linearize
from flexflight.trim import TrimCondition, trim


def labelled(name, speed, altitude):
    system = build_system(catalog.load(name))
    return modes(linearize(system, trim(system, TrimCondition.level(speed, altitude)), check=False))


def test_rigid_transport_has_the_five_classical_modes():
    result = labelled("boeing-747", 236.06, 12192.0)
    labels = {m.label for m in result.modes}
    assert {"short period", "phugoid", "dutch roll", "roll", "spiral"} <= labels
    # the short period is the faster longitudinal oscillation
    assert result.by_label("short period").frequency > 5 * result.by_label("phugoid").frequency


def test_elastic_modes_and_coupled_short_period_of_geri():
    slow = labelled("mAEWing1", 23.0, 304.8)
    fast = labelled("mAEWing1", 30.0, 304.8)
    assert "short period" in {m.label for m in slow.modes}
    # at 30 m/s the short period draws >= 15 % of its participation from the elastic states
    assert "elastic short period" in {m.label for m in fast.modes}
    assert {f"elastic mode{i}" for i in range(1, 7)} <= {m.label for m in slow.modes}


def test_shapes_are_normalized_and_participation_sums_to_one():
    result = labelled("waszak-schmidt", 200.6, 1524.0)
    for mode in result.modes:
        assert sum(mode.participation.values()) == pytest.approx(1.0)
        assert max(abs(v) for v in mode.shape.values()) == pytest.approx(1.0)
    sp = result.by_label("short period")
    # participation is unit-free: the short period lives in w, q, theta
    top = max(sp.participation, key=lambda k: sp.participation[k])
    assert top in ("w", "q", "theta")
    assert np.isclose(sp.time_constant, -1 / sp.eigenvalue.real)
    entry = sp.to_dict()
    assert entry["frequency"] == pytest.approx(np.hypot(*entry["eigenvalue"]))
