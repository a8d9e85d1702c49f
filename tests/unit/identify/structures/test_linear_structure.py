"""LinearStructure: named-parameter state space in the frequency and time domains.

Checks are closed forms and scipy references (no published values involved).
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy import signal

from flexflight.errors import IdentificationError
from flexflight.identify.structures.linear_structure import LinearStructure, Parameter
from flexflight.identify.structures.parameterized_model import LinearStructureModel, ManeuverRecord


def _oscillator() -> LinearStructure:
    """η̈ + 2ζω η̇ + ω² η = b u, y = [η, η̈]: entries written with ω and ζ."""
    return LinearStructure(
        states=("eta_dot", "eta"),
        inputs=("u",),
        outputs=("eta", "eta_ddot"),
        parameters=(
            Parameter("omega", 3.0, "rad/s"),
            Parameter("zeta", 0.1),
            Parameter("b", 2.0),
            Parameter("tau", 0.05, "s", free=False),
        ),
        F={
            ("eta_dot", "eta"): lambda p: -(p["omega"] ** 2),
            ("eta_dot", "eta_dot"): lambda p: -2 * p["zeta"] * p["omega"],
            ("eta", "eta_dot"): 1.0,
        },
        G={("eta_dot", "u"): "b"},
        H0={("eta", "eta"): 1.0},
        H1={("eta_ddot", "eta_dot"): 1.0},
        delays={"u": "tau"},
    )


def test_frequency_response_closed_form() -> None:
    """T(jω) = b e^{-jωτ}/(ω0² − ω² + 2jζω0ω) and jω·(jω T) for η̈ (to round-off)."""
    structure = _oscillator()
    omega = np.geomspace(0.1, 30.0, 50)
    response = structure.frequency_response(None, omega)
    s = 1j * omega
    expected = 2.0 * np.exp(-0.05 * s) / (s**2 + 0.6 * s + 9.0)
    assert response.shape == (1, 2, 1, 50)
    np.testing.assert_allclose(response[0, 0, 0], expected, rtol=1e-12)
    np.testing.assert_allclose(response[0, 1, 0], s**2 * expected, rtol=1e-12)


def test_batch_matches_single_evaluations() -> None:
    structure = _oscillator()
    theta = np.array([[3.0, 0.1, 2.0], [4.0, 0.2, 1.0]])
    omega = np.array([1.0, 5.0])
    batch = structure.frequency_response(theta, omega)
    for k in range(2):
        np.testing.assert_allclose(batch[k], structure.frequency_response(theta[k], omega)[0])


def test_simulate_matches_scipy_lsim() -> None:
    """First-order-hold discretization equals scipy's lsim (linear interpolation of u)."""
    structure = _oscillator().with_values({"tau": 0.0})
    times = np.arange(0.0, 10.0, 0.02)
    u = np.sin(1.3 * times) + 0.5 * np.sign(np.sin(0.4 * times))
    y = structure.simulate(None, times, u[:, None], initial=[0.2, -0.1])[0]
    mats = structure.matrices()
    reference = signal.StateSpace(mats.A[0], mats.B[0], mats.C[0], mats.D_total[0])
    _, y_ref, _ = signal.lsim(reference, u, times, X0=[0.2, -0.1], interp=True)
    np.testing.assert_allclose(y, y_ref, atol=1e-9 * np.max(np.abs(y_ref)))


def test_delay_shifts_the_response() -> None:
    structure = _oscillator()
    times = np.arange(0.0, 5.0, 0.01)
    u = (times >= 1.0).astype(float)
    delayed = structure.simulate(None, times, u[:, None])[0, :, 0]
    prompt = structure.with_values({"tau": 0.0}).simulate(None, times, u[:, None])[0, :, 0]
    np.testing.assert_allclose(delayed[5:], prompt[:-5], atol=1e-12)


def test_linear_model_view() -> None:
    lin = _oscillator().linear_model()
    np.testing.assert_allclose(
        np.sort_complex(lin.eigenvalues()),
        np.sort_complex(np.roots([1.0, 0.6, 9.0])),
    )


def test_bad_entries_are_named() -> None:
    with pytest.raises(IdentificationError, match=r"F\['q', 'eta'\].*unknown state 'q'"):
        LinearStructure(("eta",), ("u",), ("eta",), (), F={("q", "eta"): 1.0}, G={}, H0={})
    with pytest.raises(IdentificationError, match="parameter 'L_p' is not declared"):
        LinearStructure(("p",), ("u",), ("p",), (), F={("p", "p"): "L_p"}, G={}, H0={})
    with pytest.raises(IdentificationError, match="expected 3 free parameter values"):
        _oscillator().matrices([1.0, 2.0])


def test_structure_model_protocol() -> None:
    model = LinearStructureModel(_oscillator())
    times = np.arange(0.0, 2.0, 0.05)
    record = ManeuverRecord(
        "pulse",
        times,
        np.ones((times.size, 1)),
        np.zeros((times.size, 2)),
        ("u",),
        ("eta", "eta_ddot"),
    )
    theta = np.vstack([model.start, model.start * 1.1])
    y = model.simulate(theta, np.zeros((2, 2)), record)
    assert y.shape == (2, times.size, 2)
    assert model.parameter_names == ("omega", "zeta", "b")


def test_a_negative_delay_is_refused():
    structure = LinearStructure(
        states=("x",), inputs=("u",), outputs=("x",),
        parameters=(Parameter("a", -1.0), Parameter("tau", -0.1)),
        F={("x", "x"): "a"}, G={("x", "u"): 1.0}, H0={("x", "x"): 1.0}, delays={"u": "tau"},
    )  # fmt: skip
    with pytest.raises(IdentificationError, match=r"delay of input 'u' is -0\.1 s"):
        structure.matrices(None)
