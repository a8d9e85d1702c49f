"""Linearization: Jacobians against central differences, named models, views, splits."""

import control
import numpy as np
import pytest

from flexflight.assembly.options import ModeSelection
from flexflight.assembly.system import build_system
from flexflight.errors import ModelError
from flexflight.linearize import CentralDifference, linearize, split_axes
from flexflight.trim import TrimCondition, trim


@pytest.fixture(scope="module")
def trimmed(aircraft):
    system = build_system(aircraft)
    return system, trim(system, TrimCondition.level(120.0, 1000.0))


def test_complex_step_agrees_with_central_differences(trimmed):
    system, tp = trimmed
    lin = linearize(system, tp)
    assert lin.diagnostics["fd_max_rel_diff"] < 1e-5
    fd = linearize(system, tp, method=CentralDifference(), check=False)
    assert np.allclose(lin.A, fd.A, rtol=1e-5, atol=1e-6 * np.max(np.abs(lin.A)))


def test_linear_model_predicts_a_small_nonlinear_step(trimmed):
    system, tp = trimmed
    lin = linearize(system, tp, check=False)
    xc0 = system.chart_from_state(tp.point.state)
    dx = np.zeros_like(xc0)
    dx[lin.states.index("w")] = 1e-3
    dx[lin.states.index("eta_bend1")] = 1e-4
    exact = system.chart_rhs(0.0, xc0 + dx, tp.point.input) - system.chart_rhs(
        0.0, xc0, tp.point.input
    )
    assert np.allclose(lin.A @ dx, exact, rtol=1e-3, atol=1e-9)


def test_named_selection_and_python_control(trimmed):
    system, tp = trimmed
    lin = linearize(system, tp, check=False)
    sub = lin.select(inputs=["elevator"], outputs=["nz_pilot", "q"])
    ss = sub.to_control()
    assert isinstance(ss, control.StateSpace)
    assert ss.input_labels == ["elevator"] and ss.output_labels == ["nz_pilot", "q"]
    s = 2.0j
    expected = sub.C @ np.linalg.solve(s * np.eye(sub.A.shape[0]) - sub.A, sub.B) + sub.D
    assert np.allclose(ss(s), expected, rtol=1e-10)


def test_change_states_keeps_the_eigenvalues(trimmed):
    system, tp = trimmed
    lin = linearize(system, tp, check=False)
    rigid = ["u", "w", "theta", "q", "h", "beta", "phi", "p", "r"]
    elastic = [n for n in lin.states.names if n.startswith("eta")]
    view = lin.change_states(rigid + elastic)
    assert view.states.names == tuple(rigid + elastic)
    full = np.sort_complex(lin.eigenvalues())
    kept = np.sort_complex(view.eigenvalues())
    # the view drops three neutral roots (heading and horizontal position)
    for value in kept:
        assert np.min(np.abs(full - value)) < 1e-8 * max(1.0, abs(value))
    assert "psi" not in view.outputs and "nz_pilot" in view.outputs


def test_split_of_a_symmetric_rigid_aircraft(aircraft):
    system = build_system(aircraft, modes=ModeSelection.rigid())
    lin = linearize(system, trim(system, TrimCondition.level(120.0, 1000.0)), check=False)
    lon, lat = split_axes(lin)
    assert set(lon.states.names) == {"u", "w", "q", "theta", "x_n", "h"}
    assert set(lat.states.names) == {"v", "p", "r", "phi", "psi", "y_e"}
    assert "elevator" in lon.inputs.names and "aileron" in lat.inputs.names
    assert np.allclose(
        np.sort_complex(np.concatenate([lon.eigenvalues(), lat.eigenvalues()])),
        np.sort_complex(lin.eigenvalues()),
        atol=1e-9,
    )


def test_split_refuses_a_coupled_model(trimmed):
    """The synthetic antisymmetric mode loads the lateral axis and is excited by roll only,
    so the split works; a roll-rate force on a symmetric mode would forbid it."""
    system, tp = trimmed
    lon, lat = split_axes(linearize(system, tp, check=False))
    assert "eta_asym1" in lat.states.names and "eta_bend1" in lon.states.names
    lin = linearize(system, tp, check=False)
    coupled = lin.A.copy()
    coupled[lin.states.index("eta_dot_bend1"), lin.states.index("p")] = 1.0
    from dataclasses import replace

    with pytest.raises(ModelError, match="couples"):
        split_axes(replace(lin, A=coupled))


def test_linearize_many_equals_linearize(trimmed, aircraft):
    from flexflight.linearize import linearize_many
    from flexflight.trim import trim_many

    system, _ = trimmed
    points = trim_many(system, [TrimCondition.level(v, 1000.0) for v in (100.0, 140.0)])
    for model, point in zip(linearize_many(system, points), points, strict=True):
        single = linearize(system, point, check=False)
        assert np.allclose(model.A, single.A, rtol=1e-13, atol=1e-13)
        assert np.allclose(model.D, single.D, rtol=1e-13, atol=1e-13)


def test_linearize_many_without_outputs_keeps_a_and_b(trimmed):
    from flexflight.linearize import linearize_many

    system, tp = trimmed
    (full,) = linearize_many(system, [tp])
    (bare,) = linearize_many(system, [tp], outputs=False)
    assert np.array_equal(full.A, bare.A) and np.array_equal(full.B, bare.B)
    assert bare.C.shape == (0, len(system.chart_states)) and len(bare.outputs) == 0


def test_linear_model_matrices_are_read_only_copies(trimmed):
    import pickle
    from dataclasses import replace

    system, tp = trimmed
    lin = linearize(system, tp, check=False)
    for name in "ABCD":
        with pytest.raises(ValueError, match="read-only"):
            getattr(lin, name)[0, 0] = 1.0
    with pytest.raises(ValueError, match="read-only"):
        lin.point.state[0] = 1.0
    given = np.array(lin.A)
    own = replace(lin, A=given)
    given[0, 0] += 1.0  # the model keeps its own copy
    assert own.A[0, 0] == lin.A[0, 0] and not own.A.flags.writeable
    derived = lin.select(states=["u", "w", "q", "theta"])
    assert not any(getattr(derived, n).flags.writeable for n in "ABCD")
    copied = pickle.loads(pickle.dumps(lin))
    np.testing.assert_array_equal(copied.A, lin.A)
    assert copied.states == lin.states and copied.diagnostics == lin.diagnostics
