"""Tests of flexflight.identify.frequency_domain.state_space_fit (CIFER DERIVID-type fit, seed 002 eqs 3–7 form).

The structure is a short period plus one structural mode written as seed 002 writes its
bending blocks (Theodore et al., AIAA 2008, eqs 6–7): ``η̈ = μ_q q + μ_δ δ − ω² η − 2ζω η̇``,
``q_total = q + Φ_q η̇``, ``a_wt = Φ_az η̈``. Φ_az is fixed at 1 (it sets the scale of η; with μ
and Φ all free, η → cη leaves every response unchanged). The values are invented; the checks
are closed forms (J = 0 at the truth for exact data) and consistency with the Cramér–Rao bounds.
"""

from __future__ import annotations

import json
import warnings

import numpy as np
import pytest

from flexflight.errors import IdentificationError
from flexflight.identify.frequency_domain.frequency_response import (
    EstimatedFrequencyResponse,
    estimate_frequency_response,
)
from flexflight.identify.frequency_domain.state_space_fit import fit_state_space, reduce_structure
from flexflight.identify.structures.linear_structure import LinearStructure, Parameter
from flexflight.simulate.inputs import log_sweep

TRUE = {
    "Z_a": -1.2,
    "M_a": -4.0,
    "M_q": -1.5,
    "M_de": -6.0,
    "omega_s": 12.0,
    "zeta_s": 0.04,
    "mu_q": 0.6,
    "mu_de": 1.6,
    "Phi_q": 0.5,
}
OMEGA = np.geomspace(0.3, 40.0, 150)
RANGES = {("q", "elevator"): (0.3, 30.0), ("az_wt", "elevator"): (2.5, 30.0)}
"""Fit ranges: below 2.5 rad/s a_wt (∝ ω² there) is buried in the noise, and points with
spurious γ² just above 0.6 sit 14 dB off; a user would cut them the same way."""


def structure(values: dict[str, float], m_eta: float | None = None) -> LinearStructure:
    """The test structure; ``m_eta`` adds a free aeroelastic coupling M_η (q̇ += M_η η)."""
    parameters = [Parameter(k, v) for k, v in values.items()]
    parameters.append(Parameter("Phi_az", 1.0, free=False))
    F: dict[tuple[str, str], object] = {
        ("alpha", "alpha"): "Z_a",
        ("alpha", "q"): 1.0,
        ("q", "alpha"): "M_a",
        ("q", "q"): "M_q",
        ("eta_dot", "q"): "mu_q",
        ("eta_dot", "eta"): lambda p: -(p["omega_s"] ** 2),
        ("eta_dot", "eta_dot"): lambda p: -2 * p["zeta_s"] * p["omega_s"],
        ("eta", "eta_dot"): 1.0,
    }
    if m_eta is not None:
        parameters.append(Parameter("M_eta", m_eta))
        F[("q", "eta")] = "M_eta"
    return LinearStructure(
        states=("alpha", "q", "eta_dot", "eta"),
        inputs=("elevator",),
        outputs=("q", "az_wt"),
        parameters=tuple(parameters),
        F=F,  # type: ignore[arg-type]
        G={("q", "elevator"): "M_de", ("eta_dot", "elevator"): "mu_de"},
        H0={("q", "q"): 1.0, ("q", "eta_dot"): "Phi_q"},
        H1={("az_wt", "eta_dot"): "Phi_az"},
    )


def exact_frf(truth: LinearStructure) -> EstimatedFrequencyResponse:
    """The structure's own response as 'measured' data, coherence 1."""
    response = truth.frequency_response(None, OMEGA)[0]
    n_y, n_u, n = response.shape
    gamma = np.ones((n_y, n_u, n))
    return EstimatedFrequencyResponse(
        frequencies=OMEGA,
        input_names=truth.inputs,
        output_names=truth.outputs,
        response=response,
        coherence=gamma,
        multiple_coherence=gamma[:, 0],
        random_error=np.zeros((n_y, n_u, n)),
        window_lengths=np.array([100.0]),
        window_response=response[None],
        window_coherence=gamma[None],
        window_random_error=np.zeros((1, n_y, n_u, n)),
        input_autospectra=np.ones((n_u, n)),
        window_check_passed=True,
        warnings=(),
    )


@pytest.fixture(scope="module")
def noisy_frf() -> EstimatedFrequencyResponse:
    """FRFs estimated from a simulated log sweep with 5 % (of each output's std) sensor noise."""
    truth = structure(TRUE, m_eta=0.0)
    times = np.arange(0.0, 150.0, 0.02)
    u = log_sweep(times, np.radians(1.0), 0.2, 40.0, 0.0, times[-1], fade=3.0)
    y = truth.simulate(None, times, u[:, None])[0]
    rng = np.random.default_rng(1)
    z = y + 0.05 * y.std(axis=0) * rng.standard_normal(y.shape)
    return estimate_frequency_response(
        times, {"elevator": u}, {"q": z[:, 0], "az_wt": z[:, 1]}, OMEGA, [15.0, 30.0, 60.0]
    )


def perturbed_start(seed: int) -> dict[str, float]:
    """Each true value moved by ±30–50 %."""
    rng = np.random.default_rng(seed)
    signs = rng.choice([-1.0, 1.0], size=len(TRUE))
    factors = 1.0 + signs * rng.uniform(0.3, 0.5, size=len(TRUE))
    return {k: v * f for (k, v), f in zip(TRUE.items(), factors, strict=True)}


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_noise_free_fit_recovers_the_truth_with_zero_cost(seed: int) -> None:
    """Exact data: J(θ*) = 0 is the global minimum (module text), reached from ±30–50 %."""
    frf = exact_frf(structure(TRUE))
    fit = fit_state_space(structure(perturbed_start(seed)), frf)
    assert fit.parameter_names == tuple(TRUE)
    np.testing.assert_allclose(fit.parameters, list(TRUE.values()), rtol=1e-7)
    assert fit.cost < 1e-12
    assert fit.average_cost == pytest.approx(fit.cost / 2)
    assert [(p.output, p.input) for p in fit.pairs] == [("q", "elevator"), ("az_wt", "elevator")]
    assert all(p.frequencies.size == 20 for p in fit.pairs)
    np.testing.assert_allclose(fit.pairs[1].model, fit.pairs[1].measured, rtol=1e-8)
    assert fit.structure.parameter("omega_s").value == pytest.approx(12.0, rel=1e-9)
    assert np.allclose(np.diag(fit.correlation), 1.0)
    summary = json.loads(json.dumps(fit.to_dict()))
    assert summary["parameters"]["mu_de"]["value"] == pytest.approx(1.6, rel=1e-7)
    assert "good (J_ave <= 50)" in fit.guidance()


def test_noisy_fit_within_a_few_cramer_rao_bounds(
    noisy_frf: EstimatedFrequencyResponse,
) -> None:
    """Sanity check only (the statistics belong to the output-error tests): |θ̂ − θ| <= 3 CR."""
    fit = fit_state_space(structure(perturbed_start(3)), noisy_frf, frequency_ranges=RANGES)
    error = np.abs(fit.parameters - np.array(list(TRUE.values())))
    assert np.all(error <= 3 * fit.cramer_rao)
    assert 0 < fit.average_cost < 50
    assert fit.parameters[fit.parameter_names.index("omega_s")] == pytest.approx(12.0, rel=0.01)


def test_reduction_drops_the_invisible_zero_coupling(
    noisy_frf: EstimatedFrequencyResponse,
) -> None:
    """M_η = 0 in the truth; its I% > 10 makes it the first to go, at a negligible cost rise.

    Regression for this noise seed: near the mode M_η η (in q̇) and Φ_q η̇ (in q) act alike,
    so with other seeds Φ_q can be the first candidate instead.
    """
    start = structure(perturbed_start(3), m_eta=0.5)
    reduction = reduce_structure(start, noisy_frf, frequency_ranges=RANGES, keep=("omega_s",))
    first = reduction.fits[0]
    assert first.drop_candidates[0] == "M_eta"
    assert first.insensitivity_percent[first.parameter_names.index("M_eta")] > 10
    assert reduction.dropped[0] == "M_eta"
    assert reduction.fixed_values[0] == 0.0
    assert "M_eta" not in reduction.final.parameter_names
    assert reduction.final.structure.parameter("M_eta").value == 0.0
    assert reduction.fits[1].average_cost - first.average_cost < 2.0
    assert [row["step"] for row in reduction.table()] == list(range(len(reduction.fits)))
    if reduction.rejected is not None:
        rise = reduction.rejected.average_cost - reduction.final.average_cost
        assert rise > 2.0
        assert reduction.rejected_parameter in reduction.reason


def test_frequency_ranges_and_coherence_threshold_select_points() -> None:
    frf = exact_frf(structure(TRUE))
    low = np.array(frf.coherence)
    low[:, :, OMEGA > 20.0] = 0.3
    frf = EstimatedFrequencyResponse(**{**frf.__dict__, "coherence": low})
    fit = fit_state_space(
        structure(TRUE),
        frf,
        pairs=[("q", "elevator")],
        frequency_ranges={("q", "elevator"): (1, 30)},
    )
    (pair,) = fit.pairs
    assert pair.frequencies[0] >= 1.0 and pair.frequencies[-1] <= 20.0
    with pytest.raises(IdentificationError, match="frequency_ranges"):
        fit_state_space(structure(TRUE), frf, frequency_ranges={("az_wt", "aileron"): (1, 2)})
    with pytest.raises(IdentificationError, match="structure has outputs"):
        fit_state_space(structure(TRUE), frf, pairs=[("r", "elevator")])


def test_non_finite_model_raises_identification_error() -> None:
    """A start with ω_s = inf gives non-finite responses; the fit names the model's
    eigenvalues and parameters instead of failing inside MINPACK."""
    start = structure({**TRUE, "omega_s": np.inf}, m_eta=0.0)
    with pytest.raises(IdentificationError, match=r"starting model produced non-finite.*omega_s"):
        fit_state_space(start, exact_frf(structure(TRUE, m_eta=0.0)))


def test_reduction_stops_when_a_drop_moves_a_parameter_beyond_max_shift(
    noisy_frf: EstimatedFrequencyResponse,
) -> None:
    """A drop that moves a remaining parameter by more than ``max_shift`` CR bounds is
    rejected even when J_ave hardly rises (the seed 002 campaign: fixing N_ail at 0 moved
    1/T_r by several bounds). The rejected trial's largest shift is above the limit."""
    start = structure(perturbed_start(3), m_eta=0.5)
    free = reduce_structure(start, noisy_frf, frequency_ranges=RANGES, keep=("omega_s",))
    assert len(free.fits) > 1
    first, second = free.fits[:2]
    shifts = [
        abs(second.parameters[k] - first.parameters[first.parameter_names.index(n)])
        / first.cramer_rao[first.parameter_names.index(n)]
        for k, n in enumerate(second.parameter_names)
    ]
    limit = 0.5 * max(shifts)
    bounded = reduce_structure(
        start, noisy_frf, frequency_ranges=RANGES, keep=("omega_s",), max_shift=limit
    )
    assert len(bounded.fits) == 1
    assert bounded.rejected_parameter == free.dropped[0]
    assert "Cramér–Rao bounds" in bounded.reason
    assert bounded.rejected is not None
    assert bounded.rejected.average_cost - first.average_cost <= 2.0


SCALE_NAMES = ("mu_q", "mu_de", "Phi_q", "Phi_az")
"""η → cη scales μ_q, μ_δ by c and Φ_q, Φ_az by 1/c and leaves every response unchanged."""


@pytest.mark.parametrize("pairs", [None, [("q", "elevator")]])
def test_undetermined_parameters_are_named_with_infinite_bounds(
    pairs: list[tuple[str, str]] | None,
) -> None:
    """Φ_az freed: the η scale is not determined (module docstring); fitting q alone, Φ_az
    does not act at all (a zero column of Jᵣ, which a plain pseudo-inverse gives CR 0 %)."""
    free = structure(TRUE).with_free([*TRUE, "Phi_az"])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        fit = fit_state_space(free, exact_frf(structure(TRUE)), pairs=pairs)
    assert fit.cost < 1e-12
    index = [fit.parameter_names.index(n) for n in SCALE_NAMES]
    assert np.all(np.isposinf(fit.cramer_rao[index])), fit.cramer_rao
    assert np.all(np.isposinf(fit.cramer_rao_percent[index]))
    assert fit.unidentifiable == SCALE_NAMES
    others = np.delete(fit.cramer_rao, index)
    assert np.all(np.isfinite(others) & (others > 0))
    assert not np.any(np.isnan(fit.correlation))
    assert "Not identifiable" in fit.guidance()
    summary = json.loads(json.dumps(fit.to_dict()))
    assert summary["unidentifiable"] == list(SCALE_NAMES)
