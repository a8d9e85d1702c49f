"""Residualization and truncation of elastic modes (seed 003 eqs 11-13).

Closed-form properties, independent of any data set:

- residualization keeps G(0) = D − C A⁻¹ B exactly (the Schur-complement
  identity: x₂ is eliminated from the same steady-state equations), while
  truncation does not;
- residualizing every mode of the dynamic Waszak-Schmidt model gives the
  quasi-static model's linearization. The quasi-static model solves, at every
  instant, (diag(Mω²) − q̄SL·CQ_η) η = q̄SL·CQ_rest(x, u, α̇) — the η̈ = η̇ = 0
  rows of the dynamic model — and its α̇ is solved implicitly with η in the
  loop, just as the linearized dynamic model's ẇ row already contains the η
  terms. Residualization sets ẋ₂ = 0, i.e. η̇ = 0 (from the row η̇ = η̇) and
  the same static balance. What both leave out is the same: the η̇ of the
  moving static deflection (its aerodynamic damping CQ_η̇ and C_η̇ terms), so
  they agree to rounding (1e-12 relative to max|A|), not just approximately.
"""

from __future__ import annotations

import numpy as np
import pytest

from flexflight import catalog
from flexflight.analysis.response.frequency import dc_gain, frequency_response
from flexflight.analysis.response.reduction import (
    compare,
    derivative_table,
    residualize,
    step_response,
    truncate,
)
from flexflight.assembly.options import ModeSelection
from flexflight.assembly.system import build_system
from flexflight.errors import ModelError
from flexflight.linearize import LinearModel, linearize
from flexflight.model.signals import SignalSet
from flexflight.trim import TrimCondition, trim

WS_MODES = ["mode1", "mode2", "mode3", "mode4"]
LONGITUDINAL = ["u", "w", "q", "theta", "h"]  # A non-singular: heading, position left out


def _ws(selection: ModeSelection) -> LinearModel:
    """Waszak-Schmidt at its reference condition, 200.6 m/s and 1524 m."""
    system = build_system(catalog.load("waszak-schmidt"), modes=selection)
    return linearize(system, trim(system, TrimCondition.level(200.6, 1524.0)))


@pytest.fixture(scope="module")
def dynamic() -> LinearModel:
    return _ws(ModeSelection.dynamic())


@pytest.fixture(scope="module")
def quasi_static() -> LinearModel:
    return _ws(ModeSelection.quasi_static())


def _random_model(seed: int) -> LinearModel:
    """A stable random model with two 'modes' (states eta_m*, eta_dot_m*) and D ≠ 0."""
    rng = np.random.default_rng(seed)
    n, m, p = 7, 2, 3
    A = rng.normal(size=(n, n)) - 4.0 * np.eye(n)
    assert np.all(np.linalg.eigvals(A).real < 0)
    names = ["x0", "x1", "x2", "eta_m1", "eta_m2", "eta_dot_m1", "eta_dot_m2"]
    return LinearModel(
        A,
        rng.normal(size=(n, m)),
        rng.normal(size=(p, n)),
        rng.normal(size=(p, m)),
        SignalSet.of([(s, "-", "") for s in names]),
        SignalSet.of([(f"u{i}", "-", "") for i in range(m)]),
        SignalSet.of([(f"y{i}", "-", "") for i in range(p)]),
    )


def _dc(model: LinearModel) -> np.ndarray:
    return model.D - model.C @ np.linalg.solve(model.A, model.B)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_residualization_keeps_the_dc_gain_and_truncation_does_not(seed: int) -> None:
    model = _random_model(seed)
    for modes in (["m1"], ["m1", "m2"]):
        reduced = residualize(model, modes)
        assert len(reduced.states) == len(model.states) - 2 * len(modes)
        np.testing.assert_allclose(_dc(reduced), _dc(model), rtol=1e-10, atol=1e-12)
        assert np.max(np.abs(_dc(truncate(model, modes)) - _dc(model))) > 1e-3


def test_residualization_keeps_the_dc_gain_of_the_waszak_schmidt_aircraft(
    dynamic: LinearModel,
) -> None:
    full = dynamic.select(
        states=LONGITUDINAL + [s for s in dynamic.states.names if s.startswith("eta_")]
    )
    for output in ("nz_pilot", "alpha", "theta"):
        exact = dc_gain(full, "elevator", output)
        assert dc_gain(residualize(full, WS_MODES), "elevator", output) == pytest.approx(
            exact, rel=1e-10
        )
        assert dc_gain(truncate(full, WS_MODES), "elevator", output) != pytest.approx(
            exact, rel=1e-2
        )


def test_residualizing_every_mode_gives_the_quasi_static_model(
    dynamic: LinearModel, quasi_static: LinearModel
) -> None:
    reduced = residualize(dynamic, WS_MODES)
    assert reduced.states.names == quasi_static.states.names
    scale = np.max(np.abs(quasi_static.A))
    np.testing.assert_allclose(reduced.A, quasi_static.A, rtol=0, atol=1e-12 * scale)
    np.testing.assert_allclose(
        reduced.B, quasi_static.B, rtol=0, atol=1e-12 * np.max(np.abs(quasi_static.B))
    )
    # outputs too: the residualized η outputs are the quasi-static deflections
    rows = [quasi_static.outputs.index(n) for n in ("nz_pilot", "eta_mode1", "eta_mode2")]
    mine = [reduced.outputs.index(n) for n in ("nz_pilot", "eta_mode1", "eta_mode2")]
    np.testing.assert_allclose(reduced.C[mine], quasi_static.C[rows], atol=1e-10)
    np.testing.assert_allclose(reduced.D[mine], quasi_static.D[rows], atol=1e-10)
    assert reduced.diagnostics["residualized"] == WS_MODES


def test_truncation_is_state_selection_and_errors_name_the_mode(dynamic: LinearModel) -> None:
    reduced = truncate(dynamic, ["mode2"])
    assert "eta_mode2" not in reduced.states and "eta_dot_mode2" not in reduced.states
    assert reduced.outputs.names == dynamic.outputs.names
    assert reduced.diagnostics["truncated"] == ["mode2"]
    with pytest.raises(ModelError, match="mode9"):
        residualize(dynamic, ["mode9"])
    with pytest.raises(ModelError, match="at least one"):
        truncate(dynamic, [])


def test_derivative_table_holds_the_a_and_b_entries(
    dynamic: LinearModel, quasi_static: LinearModel
) -> None:
    table = derivative_table({"qs": quasi_static, "full": dynamic}, ["elevator"])
    assert table.value("M_q", "full") == dynamic.A[4, 4]  # q is state 4
    assert table.value("Z_elevator", "qs") == quasi_static.B[2, 0]
    assert table.units[table.names.index("M_w")] == "rad/s² per m/s"
    assert table.units[table.names.index("Z_w")] == "1/s"
    assert "| M_elevator | rad/s² per rad |" in table.to_markdown()
    assert table.to_dict()["derivatives"][0]["name"] == "X_u"


def test_step_response_is_exact() -> None:
    # first order ẋ = −2x + 3u, y = x + 0.5u: y(t) = 1.5(1 − e^{−2t}) + 0.5 for u = 1
    model = LinearModel(
        np.array([[-2.0]]),
        np.array([[3.0]]),
        np.array([[1.0]]),
        np.array([[0.5]]),
        SignalSet.of([("x", "-", "")]),
        SignalSet.of([("u", "rad", "")]),
        SignalSet.of([("y", "-", "")]),
    )
    t = np.array([0.0, 0.1, 0.7, 3.0])
    response = step_response(model, "u", times=t, amplitude=-2.0)
    np.testing.assert_allclose(response.of("y"), -2.0 * (1.5 * (1 - np.exp(-2 * t)) + 0.5))
    assert response.input_unit == "rad"


def test_compare_reports_zero_error_for_the_model_itself(dynamic: LinearModel) -> None:
    band, times = np.logspace(-1, np.log10(5.0), 50), np.linspace(0, 5, 51)
    same = compare(dynamic, dynamic, "elevator", "nz_pilot", band, times)
    assert same.max_magnitude_error_db == pytest.approx(0.0, abs=1e-9)
    assert same.step_rms_error == pytest.approx(0.0, abs=1e-9)
    assert same.dc_gain_error == pytest.approx(0.0, abs=1e-9)
    g = frequency_response(dynamic, "elevator", "nz_pilot", frequencies=band)
    assert same.band == (band[0], band[-1]) and g.method == "solve"
