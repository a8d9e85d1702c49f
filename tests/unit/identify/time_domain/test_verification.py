"""Tests of flexflight.identify.time_domain.verification (CIFER VERIFY-type J_rms and Theil's TIC).

Checks are closed forms of the two measures (note §2.6 formulas) and limiting cases: a perfect
model scores the noise level, a known bias and input offset are recovered exactly (the model is
linear, so the least-squares expansion is exact).
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from flexflight.errors import IdentificationError
from flexflight.identify.structures.linear_structure import LinearStructure, Parameter
from flexflight.identify.structures.parameterized_model import LinearStructureModel, ManeuverRecord
from flexflight.identify.time_domain.verification import cost_rms, theil_inequality, verify
from flexflight.simulate.inputs import doublet


def roll_model() -> LinearStructureModel:
    """ṗ = L_p p + L_δ δ, φ̇ = p; outputs p and φ."""
    structure = LinearStructure(
        states=("p", "phi"),
        inputs=("aileron",),
        outputs=("p", "phi"),
        parameters=(Parameter("L_p", -1.5, "1/s"), Parameter("L_da", 4.0, "1/s²")),
        F={("p", "p"): "L_p", ("phi", "p"): 1.0},
        G={("p", "aileron"): "L_da"},
        H0={("p", "p"): 1.0, ("phi", "phi"): 1.0},
    )
    return LinearStructureModel(structure)


TIMES = np.arange(0.0, 10.0, 0.01)
AILERON = doublet(TIMES, np.radians(2.0), 1.0, 1.0)


def record(outputs: np.ndarray, aileron: np.ndarray = AILERON) -> ManeuverRecord:
    """A doublet maneuver with the given p, φ [rad/s, rad] and aileron [rad] histories."""
    return ManeuverRecord("doublet", TIMES, aileron[:, None], outputs, ("aileron",), ("p", "phi"))


ZERO = np.zeros((TIMES.size, 2))


def test_theil_closed_forms() -> None:
    z = np.sin(np.linspace(0.0, 6.0, 200))
    assert theil_inequality(z, z) == 0.0
    assert theil_inequality(z, -z) == pytest.approx(1.0)
    assert theil_inequality(z, np.zeros_like(z)) == pytest.approx(1.0)
    # y = a z: |1 − a| / (1 + |a|)
    assert theil_inequality(z, 0.5 * z) == pytest.approx(0.5 / 1.5)
    both = theil_inequality(np.column_stack([z, 0 * z]), np.column_stack([2 * z, 0 * z]))
    np.testing.assert_allclose(both, [1 / 3, 0.0])
    with pytest.raises(IdentificationError, match="same shape"):
        theil_inequality(z, z[:-1])


def test_cost_rms_closed_form() -> None:
    """A constant error c with weight w gives J_rms = sqrt(w)·|c| per output."""
    z = np.zeros((50, 2))
    y = np.column_stack([np.full(50, 0.1), np.full(50, -2.0)])
    np.testing.assert_allclose(cost_rms(z, y, [100.0, 1.0]), [1.0, 2.0])


def test_perfect_model_scores_the_noise_level() -> None:
    """J_rms of the true model = sqrt(w) σ of white noise (to sampling error, 1000 samples)."""
    model = roll_model()
    clean = model.simulate(model.start[None], np.zeros((1, 2)), record(ZERO))[0]
    sigma = np.radians(0.05)
    rng = np.random.default_rng(0)
    noisy = clean + sigma * rng.standard_normal(clean.shape)
    weights = {"p": np.degrees(1.0) ** 2, "phi": np.degrees(1.0) ** 2}
    result = verify(model, model.start, [record(noisy)], weights)
    np.testing.assert_allclose(result.cost_rms, 0.05, rtol=0.08)
    assert result.total_cost_rms == pytest.approx(0.05, rel=0.08)
    assert np.all(result.theil < 0.05)
    assert "J_rms = 0.0" in result.guidance() and "good" in result.guidance()
    json.dumps(result.to_dict())


def test_bias_and_reference_shift_are_estimated() -> None:
    """Data = model(δ + Δδ) + b exactly: both constants come back and the residual is 0."""
    model = roll_model()
    shift, bias = np.radians(0.3), np.array([0.01, -0.02])
    shifted = record(ZERO, AILERON + shift)
    truth = model.simulate(model.start[None], np.zeros((1, 2)), shifted)[0] + bias
    data = record(truth)
    result = verify(model, model.start, [data])
    (one,) = result.records
    assert one.reference_shift[0] == pytest.approx(shift, rel=1e-8)
    np.testing.assert_allclose(one.bias, bias, rtol=1e-7, atol=1e-12)
    assert one.total_cost_rms < 1e-9
    raw = verify(model, model.start, [data], estimate_bias_and_shift=False)
    assert raw.total_cost_rms > 1e-3
    assert raw.records[0].bias.tolist() == [0.0, 0.0]


def test_wrong_model_is_poor() -> None:
    model = roll_model()
    clean = record(ZERO)
    truth = model.simulate(model.start[None], np.zeros((1, 2)), clean)[0]
    wrong = np.array([-0.5, 8.0])
    result = verify(model, wrong, [record(truth)], {"p": 3283.0})
    assert result.theil[0] > 0.3
    assert "poor" in result.guidance()


def test_bad_inputs_are_refused() -> None:
    model = roll_model()
    data = record(ZERO)
    with pytest.raises(IdentificationError, match="theta"):
        verify(model, [1.0], [data])
    with pytest.raises(IdentificationError, match="unknown outputs"):
        verify(model, model.start, [data], {"r": 1.0})
    with pytest.raises(IdentificationError, match="at least one"):
        verify(model, model.start, [])


def test_model_that_blows_up_raises_identification_error() -> None:
    """L_p = +400 1/s grows as e^{400 t}: the 10-s doublet overflows to inf, then NaN, and
    the bias/shift solve would fail inside LAPACK; verify names the instability instead."""
    model = roll_model()
    with pytest.raises(IdentificationError, match=r"unstable.*eigenvalues.*400"):
        verify(model, np.array([400.0, 4.0]), [record(ZERO)])
