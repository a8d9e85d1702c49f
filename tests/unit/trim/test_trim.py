"""Trim: residuals, conditions, diagnostics and failure messages."""

import numpy as np
import pytest

from flexflight.assembly.options import ModeSelection
from flexflight.assembly.system import build_system
from flexflight.core.atmosphere import G0
from flexflight.errors import TrimError
from flexflight.trim import TrimCondition, trim


@pytest.fixture(scope="module")
def system(aircraft):
    return build_system(aircraft)


@pytest.mark.parametrize(
    "condition",
    [
        TrimCondition.level(120.0, 1000.0),
        TrimCondition.level(120.0, 1000.0, gamma=0.05),
        TrimCondition.turn(120.0, 1000.0, turn_rate=0.08),
        TrimCondition.pullup(120.0, 1000.0, load_factor=2.0),
    ],
    ids=["level", "climb", "turn", "pullup"],
)
def test_residuals_below_1e_9_si(system, condition):
    tp = trim(system, condition)
    assert tp.converged
    assert tp.max_residual < 1e-9
    assert tp.outputs["speed"] == pytest.approx(condition.speed, rel=1e-12)
    assert tp.outputs["h"] == pytest.approx(condition.altitude, abs=1e-9)


def test_climb_has_the_requested_flight_path_angle(system):
    tp = trim(system, TrimCondition.level(120.0, 1000.0, gamma=0.05))
    assert tp.outputs["gamma"] == pytest.approx(0.05, abs=1e-12)
    assert tp.outputs["theta"] - tp.outputs["alpha"] == pytest.approx(0.05, abs=1e-12)


def test_coordinated_turn_has_zero_lateral_load_factor_and_the_turn_rate(system):
    rate = 0.08
    tp = trim(system, TrimCondition.turn(120.0, 1000.0, turn_rate=rate))
    assert tp.outputs["ny"] == pytest.approx(0.0, abs=1e-9)
    # a level coordinated turn needs tan(phi) ≈ V ψ̇ / g (exact for zero sideslip and alpha)
    assert np.tan(tp.variables["phi"]) == pytest.approx(120.0 * rate / G0, rel=0.05)


def test_pullup_load_factor(system):
    """Wings-level pull-up at γ = 0: q = g (n − 1)/V and the specific force normal to the
    flight path is n g exactly (f · z_w = −qV − g cos(θ − α) with θ = α)."""
    tp = trim(system, TrimCondition.pullup(120.0, 1000.0, load_factor=2.0))
    assert tp.outputs["q"] == pytest.approx(G0 * 1.0 / 120.0, rel=1e-12)
    alpha = tp.outputs["alpha"]
    normal = tp.outputs["nz"] * np.cos(alpha) + tp.outputs["nx"] * np.sin(alpha)
    assert normal == pytest.approx(2.0, abs=1e-9)


def test_static_elastic_deformation_is_solved(system):
    tp = trim(system, TrimCondition.level(120.0, 1000.0))
    assert abs(tp.variables["eta_bend1"]) > 1e-4
    assert tp.residuals["eta_ddot_bend1"] == pytest.approx(0.0, abs=1e-9)


def test_failure_names_the_equation_and_the_limit(aircraft):
    system = build_system(aircraft, modes=ModeSelection.rigid())
    with pytest.raises(TrimError) as info:
        trim(system, TrimCondition.level(25.0, 1000.0))  # far too slow for this wing
    message = str(info.value)
    assert "equation" in message and "residual" in message
    assert "at min" in message or "at max" in message


def test_report_without_raising(aircraft):
    system = build_system(aircraft, modes=ModeSelection.rigid())
    tp = trim(system, TrimCondition.level(25.0, 1000.0), raise_on_failure=False)
    assert not tp.converged and tp.limits_hit
    assert tp.to_dict()["converged"] is False


def test_trim_many_equals_single_trims(system):
    from flexflight.trim import trim_many

    conditions = [TrimCondition.level(v, 1000.0) for v in (90.0, 120.0, 150.0, 180.0)]
    batch = trim_many(system, conditions)
    for tp, condition in zip(batch, conditions, strict=True):
        single = trim(system, condition)
        assert tp.max_residual < 1e-9
        for name, value in single.variables.items():
            assert tp.variables[name] == pytest.approx(value, abs=1e-9)


def test_trim_many_falls_back_and_reports_failures(aircraft):
    from flexflight.trim import trim_many

    system = build_system(aircraft, modes=ModeSelection.rigid())
    conditions = [TrimCondition.level(v, 1000.0) for v in (25.0, 120.0)]
    points = trim_many(system, conditions, raise_on_failure=False)
    assert [tp.converged for tp in points] == [False, True]
    with pytest.raises(TrimError, match="equation"):
        trim_many(system, conditions)


def test_trim_many_judges_convergence_at_the_tolerance_given_like_trim(system):
    """A tolerance below the round-off floor of the residuals: neither path may report
    convergence, and both raise when asked to."""
    from flexflight.trim import trim_many

    condition = TrimCondition.level(120.0, 1000.0)
    tiny = 1e-18
    single = trim(system, condition, tolerance=tiny, raise_on_failure=False)
    (batch,) = trim_many(system, [condition], tolerance=tiny, raise_on_failure=False)
    assert single.max_residual > tiny and batch.max_residual > tiny
    assert single.converged is False
    assert batch.converged is False
    with pytest.raises(TrimError, match=r"tolerance 1\.0e-18"):
        trim(system, condition, tolerance=tiny)
    with pytest.raises(TrimError, match=r"tolerance 1\.0e-18"):
        trim_many(system, [condition], tolerance=tiny)
    # a looser tolerance than the default is met by the batch solver itself
    (loose,) = trim_many(system, [condition], tolerance=1e-6)
    assert loose.converged and loose.message == "batched Gauss-Newton"


def test_trim_point_is_read_only_and_survives_replace_and_pickle(system):
    import json
    import pickle
    from dataclasses import replace

    tp = trim(system, TrimCondition.level(120.0, 1000.0))
    for mapping in (tp.variables, tp.residuals, tp.outputs):
        with pytest.raises(TypeError):
            mapping["alpha"] = 0.0  # type: ignore[index]
    for array in (tp.point.state, tp.point.input):
        with pytest.raises(ValueError, match="read-only"):
            array[0] = 0.0
    for other in (replace(tp, converged=False), pickle.loads(pickle.dumps(tp))):
        assert dict(other.variables) == dict(tp.variables)
        assert dict(other.outputs) == dict(tp.outputs)
        np.testing.assert_array_equal(other.point.state, tp.point.state)
        with pytest.raises(TypeError):
            other.variables["alpha"] = 0.0  # type: ignore[index]
    with pytest.raises(ValueError, match="read-only"):
        replace(tp, converged=False).point.state[0] = 0.0
    assert json.loads(json.dumps(tp.to_dict()))["variables"] == dict(tp.variables)
