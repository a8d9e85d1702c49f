"""Filter error: the output-error limit, the Kalman filter against a direct computation, errors.

Data are simulated with a known truth (short-period α, q plus a vertical-gust input ``ag``
entering like an angle of attack); the checks are against output error, against an
independent Riccati recursion and ``scipy.signal.cont2discrete`` (no published values).
"""

from __future__ import annotations

import json
import warnings

import numpy as np
import pytest
from scipy.signal import cont2discrete

from flexflight.errors import IdentificationError
from flexflight.identify.structures.linear_structure import LinearStructure, Parameter
from flexflight.identify.structures.parameterized_model import LinearStructureModel, ManeuverRecord
from flexflight.identify.time_domain.coloured_residuals import (
    coloured_information,
    residual_correlation,
)
from flexflight.identify.time_domain.filter_error import estimate_filter_error, steady_state_filter
from flexflight.identify.time_domain.output_error import estimate_output_error
from gust_short_period import DT, gust_record, gust_structure


def test_without_process_noise_inputs_it_is_output_error() -> None:
    """No process-noise input: K = 0, B = R, the same iterations and optimum (to rounding)."""
    records = [gust_record(1), gust_record(2, name="m2")]
    oe = estimate_output_error(LinearStructureModel(gust_structure()), records)
    fe = estimate_filter_error(gust_structure(), records, process_noise_inputs=())
    assert fe.converged and oe.converged
    np.testing.assert_allclose(fe.estimate, oe.estimate, rtol=0, atol=1e-6 * oe.cramer_rao.min())
    np.testing.assert_allclose(fe.cramer_rao, oe.cramer_rao, rtol=1e-6)
    np.testing.assert_allclose(fe.measurement_noise, oe.residual_covariance, rtol=1e-8)
    np.testing.assert_allclose(fe.cost_history, oe.cost_history, rtol=1e-9)
    assert fe.process_noise.shape == (0,)
    # Morelli–Klein's sandwich with W = B⁻¹ = R⁻¹ (B independent of p, no trace term) is
    # output error's coloured-residual bound
    np.testing.assert_allclose(fe.cramer_rao_corrected, oe.cramer_rao_corrected, rtol=1e-5)


def test_coloured_information_takes_the_whole_weight_matrix() -> None:
    """W given as a diagonal matrix equals W given by its diagonal (exactly the same sums),
    and a full W is the weighted sum with (W S) in place of diag(W) S."""
    rng = np.random.default_rng(1)
    s, v = rng.normal(size=(200, 3, 2)), rng.normal(size=(200, 3))
    w = np.array([1.0, 2.0, 0.5])
    np.testing.assert_allclose(
        coloured_information(s, v, np.diag(w), 5), coloured_information(s, v, w, 5), rtol=1e-12
    )
    full = np.array([[2.0, 0.3, 0.0], [0.3, 1.0, 0.2], [0.0, 0.2, 1.5]])
    r = residual_correlation(v, 0)[0]  # lag 0 only: Σ_i (W S_i)ᵀ r(0) (W S_i)
    ws = np.einsum("ab,nbp->nap", full, s)
    np.testing.assert_allclose(
        coloured_information(s, v, full, 0), np.einsum("nap,ab,nbq->pq", ws, r, ws), rtol=1e-10
    )


def test_without_turbulence_the_estimate_tends_to_output_error() -> None:
    """No gust in the data: σ̂ → 0 and θ̂ near output error (regression, measured).

    At σ = 0 the Fisher information of σ vanishes (ν and B depend on σ²), so the
    Gauss–Newton approximation degenerates and the iteration stops with θ̂ up to 1.0 CR
    bound (seed 3) or 0.18 (seed 5) from the output-error optimum; 1.5 bounds is that
    measurement with margin, and σ̂ below 2·10⁻³ rad is a tenth of the test gust.
    """
    # the message names σ̂ at the stationary point when below a tenth of its bound: measured
    # 3.1e-5 ± 0.023 (seed 3) and 8.2e-4 ± 8.6e-4 (seed 5)
    for seed, named in ((3, True), (5, False)):
        records = [gust_record(seed)]
        oe = estimate_output_error(LinearStructureModel(gust_structure()), records)
        fe = estimate_filter_error(gust_structure(), records, process_noise_inputs=["ag"])
        assert fe.converged, fe.message
        np.testing.assert_array_less(np.abs(fe.estimate - oe.estimate), 1.5 * oe.cramer_rao)
        assert fe.process_noise[0] < 2e-3
        assert ("sigma[ag] = " in fe.message) == named, fe.message
        assert ("at the stationary point σ = 0" in fe.message) == named


def _riccati_by_recursion(phi, c, q, r, s):  # type: ignore[no-untyped-def]
    """Time-varying Kalman predictor covariance iterated to its fixed point."""
    p = np.eye(phi.shape[0])
    for _ in range(5000):
        b = c @ p @ c.T + r
        k = (phi @ p @ c.T + s) @ np.linalg.inv(b)
        p = phi @ p @ phi.T + q - k @ b @ k.T
    b = c @ p @ c.T + r
    return (phi @ p @ c.T + s) @ np.linalg.inv(b), b


def test_steady_state_filter_matches_the_riccati_recursion() -> None:
    """K and B with correlated process/measurement noise: DARE = recursion to 1e-9."""
    rng = np.random.default_rng(0)
    phi = np.array([[0.95, 0.04], [-0.15, 0.94]])
    c = np.array([[1.0, 0.0], [0.0, 1.0], [0.3, 5.0]])
    gw, dw = rng.normal(size=(2, 1)) * 0.1, rng.normal(size=(3, 1)) * 0.2
    q, r, s = gw @ gw.T, np.diag([1e-2, 2e-2, 3e-2]) + dw @ dw.T, gw @ dw.T
    filt = steady_state_filter(phi, c, q, r, s)
    gain, innovation = _riccati_by_recursion(phi, c, q, r, s)
    np.testing.assert_allclose(filt.gain, gain, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(filt.innovation_covariance, innovation, rtol=1e-9)


def test_result_filter_is_the_filter_of_the_discretized_estimate() -> None:
    """The reported K, B equal a DARE on scipy's ZOH model at θ̂, σ̂, R̂ (n_z: D_w ≠ 0)."""
    structure = gust_structure(nz=True)
    record = gust_record(4, gust=0.02, nz=True)
    fe = estimate_filter_error(structure, [record], process_noise_inputs=["ag"])
    model = structure.linear_model(fe.estimate)
    phi, gamma, c, d, _ = cont2discrete(
        (model.A, model.B[:, 1:], model.C, model.D[:, 1:]), DT, method="zoh"
    )
    gw, dw = gamma * fe.process_noise[0], d * fe.process_noise[0]
    direct = steady_state_filter(phi, c, gw @ gw.T, fe.measurement_noise + dw @ dw.T, gw @ dw.T)
    np.testing.assert_allclose(fe.kalman_gain["m1"], direct.gain, rtol=1e-7, atol=1e-10)
    np.testing.assert_allclose(
        fe.innovation_covariance["m1"], direct.innovation_covariance, rtol=1e-7
    )
    nu = fe.innovations["m1"]
    np.testing.assert_allclose(fe.predicted["m1"] + nu, record.outputs)
    summary = json.loads(json.dumps(fe.to_dict()))
    assert set(summary["process_noise"]) == {"ag"}
    assert fe.correlation.shape == (6, 6)
    np.testing.assert_allclose(np.diag(fe.correlation), 1.0)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"process_noise_inputs": ["gust"]}, "must be distinct inputs"),
        ({"process_noise_inputs": ["ag", "ag"]}, "must be distinct inputs"),
        ({"process_noise_inputs": "ag"}, "sequence of names"),
        ({"process_noise_inputs": ["ag"], "process_noise_start": [0.0]}, "positive values"),
        ({"process_noise_inputs": ["ag"], "process_noise_start": [1.0, 1.0]}, "positive values"),
        ({"process_noise_inputs": ["ag"], "method": "simplex"}, "method="),
        ({"process_noise_inputs": ["ag"], "max_iterations": 0}, "max_iterations"),
        ({"process_noise_inputs": ["ag"], "fitted_outputs": ["nz"]}, "fitted_outputs"),
        ({"process_noise_inputs": ["ag"], "free_initial": ["theta"]}, "free_initial"),
        ({"process_noise_inputs": ["ag"], "start": [1.0]}, "start ="),
    ],
)
def test_bad_arguments_are_reported(kwargs: dict[str, object], match: str) -> None:
    with pytest.raises(IdentificationError, match=match):
        estimate_filter_error(gust_structure(), [gust_record(1)], **kwargs)  # type: ignore[arg-type]


def test_bad_structures_and_records_are_reported() -> None:
    with pytest.raises(IdentificationError, match="delays are not supported"):
        estimate_filter_error(
            gust_structure(delay=0.1), [gust_record(1)], process_noise_inputs=["ag"]
        )
    record = gust_record(1)
    swapped = ManeuverRecord(
        "m1",
        record.times,
        record.inputs[:, ::-1],
        record.outputs,
        ("ag", "de"),
        record.output_names,
    )
    with pytest.raises(IdentificationError, match="in that order"):
        estimate_filter_error(gust_structure(), [swapped], process_noise_inputs=["ag"])
    with pytest.raises(IdentificationError, match="records is empty"):
        estimate_filter_error(gust_structure(), [], process_noise_inputs=["ag"])
    unstable = gust_structure().with_values({"M_a": 4.0})
    with pytest.raises(IdentificationError, match="unstable"):
        estimate_filter_error(unstable, [record], process_noise_inputs=["ag"])


def test_parameters_entering_only_as_a_sum_are_named_unidentifiable() -> None:
    """M_δ = a + b in the gust model: F is singular; a, b named with +inf bounds, no warning."""
    base = gust_structure()
    values = {p.name: p.value for p in base.parameters if p.name != "M_d"}
    structure = LinearStructure(
        states=base.states,
        inputs=base.inputs,
        outputs=base.outputs,
        parameters=tuple(Parameter(k, v) for k, v in {**values, "a": -4.0, "b": -2.0}.items()),
        F={
            ("alpha", "alpha"): "Z_a",
            ("alpha", "q"): 1.0,
            ("q", "alpha"): "M_a",
            ("q", "q"): "M_q",
        },
        G={
            ("alpha", "de"): "Z_d",
            ("q", "de"): lambda p: p["a"] + p["b"],
            ("alpha", "ag"): "Z_a",
            ("q", "ag"): "M_a",
        },
        H0={("alpha", "alpha"): 1.0, ("q", "q"): 1.0},
    )
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        fe = estimate_filter_error(
            structure, [gust_record(6, gust=0.02)], process_noise_inputs=["ag"]
        )
    assert fe.converged, fe.message
    index = [fe.parameter_names.index(n) for n in ("a", "b")]
    assert np.all(np.isposinf(fe.cramer_rao[index])), fe.cramer_rao
    assert fe.unidentifiable == ("a", "b")
    others = np.delete(fe.cramer_rao, index)
    assert np.all(np.isfinite(others) & (others > 0))
    assert np.all(np.isfinite(fe.process_noise_cramer_rao))
    assert not np.any(np.isnan(fe.correlation))
    assert "['a', 'b']" in fe.message
    summary = json.loads(json.dumps(fe.to_dict()))
    assert summary["unidentifiable"] == ["a", "b"] and summary["usable"] is False
    with pytest.raises(IdentificationError, match=r"\['a', 'b'\]"):
        fe.require_converged()


def test_a_shared_intensity_is_a_reparameterization() -> None:
    """One input carrying twice the shared σ: the ML estimate is invariant under σ = 2 σ_s,
    so θ̂, the input's σ̂ and its bound equal those of the free σ (to the iteration's
    tolerance, 0.01 bounds)."""
    records = [gust_record(1, gust=0.02), gust_record(2, gust=0.02, name="m2")]
    free = estimate_filter_error(gust_structure(), records, process_noise_inputs=["ag"])
    shared = estimate_filter_error(
        gust_structure(), records, process_noise_inputs=["ag"], shared_intensity={"ag": 2.0}
    )
    assert free.converged and shared.converged
    np.testing.assert_allclose(shared.estimate, free.estimate, atol=0.01 * free.cramer_rao.min())
    np.testing.assert_allclose(shared.process_noise, free.process_noise, rtol=0.01)
    np.testing.assert_allclose(
        shared.process_noise_cramer_rao, free.process_noise_cramer_rao, rtol=0.01
    )


def test_a_shared_intensity_needs_a_positive_ratio_per_input() -> None:
    with pytest.raises(IdentificationError, match="expected a positive ratio for each"):
        estimate_filter_error(
            gust_structure(), [gust_record(1)], process_noise_inputs=["ag"],
            shared_intensity={"ag": 0.0},
        )  # fmt: skip
