"""Frequency responses against python-control; the factorization reproduces the response.

Reference: python-control 0.10 ``frequency_response`` / ``evalfr`` (an
independent implementation of G(jω) = C (jωI − A)⁻¹ B + D). Tolerances: both
kernels are backward-stable solves in double precision; 1e-10 relative to the
largest |G| of the pair leaves three decades above the rounding of a
24-state model whose eigenvector condition (eigen kernel) is ~250.
"""

from __future__ import annotations

import control
import numpy as np
import pytest

from flexflight import catalog
from flexflight.analysis.response.frequency import (
    EIGEN_CONDITION_LIMIT,
    Factor,
    TransferFunctionFactors,
    connected_states,
    dc_gain,
    factorize,
    frequency_response,
)
from flexflight.assembly.options import ModeSelection
from flexflight.assembly.system import build_system
from flexflight.errors import ModelError
from flexflight.linearize import LinearModel, linearize
from flexflight.model.signals import SignalSet
from flexflight.trim import TrimCondition, trim

OMEGA = np.logspace(-1.0, 2.5, 97)  # [rad/s], through the rigid-body and elastic modes
OUTPUTS = ["q", "nz_acc_cb_fwd", "az_acc_tip_left_fwd"]
NEUTRAL = ("psi", "x_n", "y_e")  # repeated zero roots: A has Jordan blocks


@pytest.fixture(scope="module")
def geri() -> LinearModel:
    """Geri (mAEWing1), six dynamic modes, at 23 m/s and 304.8 m: 24 states, D ≠ 0 for n_z."""
    system = build_system(catalog.load("mAEWing1"), modes=ModeSelection.dynamic())
    return linearize(system, trim(system, TrimCondition.level(23.0, 304.8)))


def _reference(model: LinearModel, inputs: list[str], outputs: list[str]) -> np.ndarray:
    sub = model.select(inputs=inputs, outputs=outputs).to_control()
    reference = control.frequency_response(sub, OMEGA)
    return np.asarray(reference.magnitude * np.exp(1j * reference.phase)).reshape(
        len(outputs), len(inputs), OMEGA.size
    )


@pytest.mark.parametrize("neutral_states", [True, False], ids=["solve", "eigen"])
def test_mimo_response_equals_python_control_with_both_kernels(
    geri: LinearModel, neutral_states: bool
) -> None:
    model = (
        geri
        if neutral_states
        else geri.select(states=[n for n in geri.states.names if n not in NEUTRAL])
    )
    inputs = ["midboard", "outboard_asym"]
    response = frequency_response(model, inputs, OUTPUTS, frequencies=OMEGA)
    # the Jordan blocks of heading and position force the solve kernel
    assert response.method == ("solve" if neutral_states else "eigen")
    assert response.response.shape == (3, 2, OMEGA.size)  # [output, input, frequency]
    assert response.outputs.names == tuple(OUTPUTS) and response.inputs.names == tuple(inputs)
    expected = _reference(model, inputs, OUTPUTS)
    scale = np.max(np.abs(expected), axis=-1, keepdims=True)
    np.testing.assert_array_less(np.abs(response.response - expected) / scale, 1e-10)
    at = [0.5, 7.0, 41.3]
    siso = model.select(inputs=["midboard"], outputs=["q"]).to_control()
    evaluated = [complex(control.evalfr(siso, 1j * w)) for w in at]
    one = frequency_response(model, "midboard", "q", frequencies=at).of("q", "midboard")
    np.testing.assert_allclose(one, evaluated, rtol=1e-10)


def test_eigen_kernel_is_chosen_only_for_well_conditioned_eigenvectors(geri: LinearModel) -> None:
    _, vectors = np.linalg.eig(geri.A)
    assert np.linalg.cond(vectors) > EIGEN_CONDITION_LIMIT


def test_magnitude_phase_and_xarray(geri: LinearModel) -> None:
    response = frequency_response(geri, "midboard", ["q", "nz_acc_cb_fwd"], frequencies=OMEGA)
    g = response.of("nz_acc_cb_fwd", "midboard")
    np.testing.assert_allclose(response.magnitude_db()[1, 0], 20 * np.log10(np.abs(g)))
    phase = response.phase_deg()[1, 0]
    assert np.max(np.abs(np.diff(phase))) < 180.0  # unwrapped: no ±360° jumps
    np.testing.assert_allclose(np.exp(1j * np.radians(phase)), g / np.abs(g), atol=1e-12)
    array = response.to_xarray()
    assert array.dims == ("output", "input", "frequency")
    assert array.sel(output="nz_acc_cb_fwd", input="midboard").values == pytest.approx(g)
    assert array["frequency"].attrs["units"] == "rad/s"
    assert list(array["output_unit"].values) == ["rad/s", "-"]


def test_response_tends_to_feedthrough(geri: LinearModel) -> None:
    # far above every mode G → D; n_z of a surface input has D ≠ 0
    k, j = geri.outputs.index("nz_acc_cb_fwd"), geri.inputs.index("midboard")
    assert geri.D[k, j] != 0.0
    far = frequency_response(geri, "midboard", "nz_acc_cb_fwd", frequencies=[1e7])
    assert far.response[0, 0, 0] == pytest.approx(geri.D[k, j], rel=1e-4)


def test_rejects_bad_grids_and_singular_frequencies(geri: LinearModel) -> None:
    with pytest.raises(ModelError, match="1-D"):
        frequency_response(geri, "midboard", "q", frequencies=np.ones((2, 2)))
    with pytest.raises(ModelError, match="singular"):  # heading and position: A is singular
        frequency_response(geri, "midboard", "q", frequencies=[0.0, 1.0])
    with pytest.raises(ModelError, match="unknown signal"):
        frequency_response(geri, "elevator", "q", frequencies=[1.0])


def test_connected_states_leave_out_position_and_heading(geri: LinearModel) -> None:
    states = connected_states(geri, "midboard", "q")
    assert not set(NEUTRAL) & set(states)  # nothing depends on them: unobservable in q
    assert {"u", "w", "q", "theta", "eta_mode1"} <= set(states)


@pytest.mark.parametrize(
    ("input", "output"), [("midboard", "q"), ("midboard", "nz_acc_cb_fwd"), ("outboard_asym", "p")]
)
def test_factorization_reproduces_the_transfer_function(
    geri: LinearModel, input: str, output: str
) -> None:
    factors = factorize(geri, input, output)
    expected = frequency_response(geri, input, output, frequencies=OMEGA).of(output, input)
    # relative error of K Π(s − z)/Π(s − p): the roots of a 21-state pencil carry ~1e-12
    np.testing.assert_allclose(factors.evaluate(1j * OMEGA), expected, rtol=1e-8)
    # the poles are open-loop eigenvalues of A
    eigenvalues = geri.eigenvalues()
    for pole in factors.poles:
        assert np.min(np.abs(eigenvalues - pole.root)) < 1e-8 * max(1.0, abs(pole.root))
    if input == "midboard" and output == "q":
        assert str(factors).split(" ")[1].startswith("s")  # θ̇ = q: a zero at the origin


def test_shorthand_text_follows_seed_002() -> None:
    # (s + 2)(s² + 2·0.5·3 s + 9) / s (s − 0.1): real roots as (1/T), pairs as [ζ, ω]
    zeros = (Factor(-2.0 + 0j), Factor(complex(-1.5, 3.0 * np.sqrt(0.75))))
    poles = (Factor(0j), Factor(0.1 + 0j))
    tf = TransferFunctionFactors("elevator", "q", -4.5, zeros, poles)
    assert str(tf) == "-4.5 (2)[0.5, 3] / s(-0.1)"
    assert str(TransferFunctionFactors("a", "b", 2.0, (), (), delay=0.05)) == "2 e^(-0.05s)"
    s = 1j * np.array([0.3, 2.0])
    expected = -4.5 * (s + 2) * (s**2 + 3 * s + 9) / (s * (s - 0.1))
    np.testing.assert_allclose(tf.evaluate(s), expected, rtol=1e-14)


def test_factorization_of_a_known_system() -> None:
    # G(s) = 3 (s + 1) / ((s + 4)(s² + 0.4 s + 4)) in controllable canonical form
    num = 3.0 * np.poly([-1.0])
    den = np.polymul([1.0, 4.0], [1.0, 0.4, 4.0])
    sys = control.tf2ss(control.tf(num, den))
    model = LinearModel(
        np.asarray(sys.A),
        np.asarray(sys.B),
        np.asarray(sys.C),
        np.asarray(sys.D),
        SignalSet.of([(f"x{i}", "-", "") for i in range(3)]),
        SignalSet.of([("u", "rad", "")]),
        SignalSet.of([("y", "rad/s", "")]),
    )
    factors = factorize(model, "u", "y")
    assert factors.gain == pytest.approx(3.0, rel=1e-12)
    assert [z.inverse_time_constant for z in factors.zeros] == pytest.approx([1.0])
    real, pair = factors.poles
    assert real.inverse_time_constant == pytest.approx(4.0)
    assert (pair.damping, pair.frequency) == pytest.approx((0.1, 2.0))
    assert str(factors) == "3 (1) / (4)[0.1, 2]"
    assert dc_gain(model, "u", "y") == pytest.approx(3.0 / 16.0, rel=1e-12)
