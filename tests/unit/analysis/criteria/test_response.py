"""Conventions shared by the criteria (analysis/criteria/response.py): the command sign."""

import numpy as np
import pytest

from flexflight.analysis.criteria import bandwidth, transfer_function_model
from flexflight.analysis.criteria.response import command_sign
from flexflight.errors import ModelError
from flexflight.linearize.linear_model import LinearModel
from flexflight.model.signals import SignalSet

# theta/delta = ±32000 / (s (s^2 + 8 s + 32)(s + 120)(s + 180)): relative degree 5, so the first
# non-zero Markov parameter is C A^4 B = ±32000; the companion (tf2ss) realization has
# ||A|| = 7.2e5, which made the old zero test (1e-12 ||C|| ||B|| ||A||^4 = 8.4e15) call it zero.
DENOMINATOR = np.real(np.poly([0.0, -4 + 4j, -4 - 4j, -120.0, -180.0]))


@pytest.mark.parametrize("gain", [32000.0, -32000.0])
def test_command_sign_of_a_companion_realization_with_a_large_a(gain):
    model = transfer_function_model({"theta": [gain]}, DENOMINATOR)
    assert np.linalg.norm(model.A, 2) > 5e5
    assert command_sign(model, "delta", "theta") == np.sign(gain)
    r = bandwidth(model, "delta", "theta")  # raised "'theta' does not respond to 'delta'"
    assert np.isfinite(r.value("omega_bw"))


def test_command_sign_does_not_depend_on_state_or_signal_scaling():
    """Scaling states by 10^±6 and the output by 1e-8 leaves the sign (a similarity transform)."""
    base = transfer_function_model({"theta": [-3.0, 5.0]}, [1.0, 2.0, 4.0, 0.0])
    t = np.diag([1e6, 1.0, 1e-6])
    model = LinearModel(
        A=np.linalg.solve(t, base.A @ t),
        B=np.linalg.solve(t, base.B),
        C=1e-8 * base.C @ t,
        D=base.D,
        states=base.states,
        inputs=base.inputs,
        outputs=base.outputs,
    )
    assert command_sign(base, "delta", "theta") == -1.0  # CB = -3
    assert command_sign(model, "delta", "theta") == -1.0


def test_an_output_that_does_not_respond_is_still_refused():
    """Two decoupled states: y reads the state the input does not drive (all Markov parameters 0)."""
    model = LinearModel(
        A=np.array([[-1.0, 0.0], [0.0, -2.0]]),
        B=np.array([[1.0], [0.0]]),
        C=np.array([[0.0, 1.0]]),
        D=np.zeros((1, 1)),
        states=SignalSet.of([("a", "-", "a"), ("b", "-", "b")]),
        inputs=SignalSet.of([("delta", "-", "input")]),
        outputs=SignalSet.of([("theta", "rad", "output")]),
    )
    with pytest.raises(ModelError, match="does not respond"):
        command_sign(model, "delta", "theta")
