"""Seed 000's mode build-up on a known truth: the rigid model's derivatives absorb the elastic
feedback, and including the elastic mode that matters removes that bias.

Source: seed 000 §III.D–E (Figs 4–6; "some feedback from the local flexible motion of the
structure to the global 6-DOF dynamics might be blurred into the identified 6-DOF-related
aerodynamic parameter set"), and the shared notes §2.10. Truth: the Waszak–Schmidt catalog
aircraft with all four modes dynamic, simulated at 150 m/s and 3000 m with RK4 at 5 ms, the
surface position interpolated linearly between its samples (as the model reads a record);
two 6 s records at 50 Hz (3-2-1-1 and doublet of 1.5° elevator) through a first-order
actuator (τ = 0.05 s) whose surface position is the measured input; white sensor noise on
q, θ, n_z and α. No turbulence: unmeasured turbulence is process noise that output error
cannot separate from the derivatives (the docs page ``flexible-identification.md`` shows that
bias with light Dryden turbulence, and the filter error that removes it,
``test_extended_filter_dryden.py``). Estimated:
CZα, Cmα, Cmq, Cmδe, started 20 % off the truth. Steps: rigid, + quasi-static mode1,
+ dynamic mode1 (modes 2–4 stay off in the model).

Quantities and tolerances:

* rigid step: Cmα and Cmδe lie more than 10 Cramér–Rao bounds from the truth. The bias is
  physical, not statistical — the quasi-static first bending mode changes the effective pitch
  stiffness and control power by a few per cent while the bounds are a fraction of a per cent
  (measured: 43 and 14 bounds; 10 leaves margin for the noise realization).
* + quasi-static and + dynamic mode1: every derivative within 4 bounds of the truth. Not 2–3
  bounds: modes 2–4 of the truth are still missing and the CR bounds of output error are
  optimistic (measured: at most 1.9 bounds, Cmα at + dynamic mode1).
* cost (regression, self-generated): J of every step within 15 of the rigid one (measured:
  +4.6 at + quasi-static mode1 and −0.5 at + dynamic mode1, of |J| ≈ 14 260). This is seed
  000's remark that the best mathematical match may carry physically wrong derivatives: the
  12.6 rad/s mode is above the maneuvers' band, so the rigid derivatives absorb its
  quasi-static effect and fit as well; only the known truth shows the bias. J need not fall
  from step to step either: with the modal data fixed and four derivatives free the models of
  successive steps are not nested (a quasi-static mode also shifts the fixed CZq, CZδe, ...),
  see the docs page.
"""

from __future__ import annotations

import numpy as np
import pytest
from numpy.typing import NDArray
from scipy.signal import lfilter

from flexflight import RK4, TrimCondition, build_system, catalog, simulate, trim
from flexflight.assembly.system import System
from flexflight.identify.structures.aircraft_model import read_derivatives
from flexflight.identify.structures.parameterized_model import ManeuverRecord
from flexflight.simulate.inputs import doublet, three_two_one_one
from flexflight.studies.seed000.mode_buildup import BuildupResult, mode_buildup
from flexflight.trim import TrimPoint

FloatArray = NDArray[np.float64]

CONDITION = TrimCondition.level(speed=150.0, altitude=3000.0)
PARAMETERS = ("CZ:alpha", "Cm:alpha", "Cm:q", "Cm:control:elevator")
OUTPUTS = ("q", "theta", "nz", "alpha")
NOISE = np.array([np.radians(0.1), np.radians(0.05), 0.005, np.radians(0.05)])
FINE, SAMPLE, DURATION, ACTUATOR_LAG = 0.005, 0.02, 6.0, 0.05
AMPLITUDE = np.radians(1.5)


def _record(
    truth_system: System, point: TrimPoint, name: str, command: FloatArray, seed: int
) -> ManeuverRecord:
    """Truth response at FINE, surface position and outputs sampled at SAMPLE with noise."""
    times = np.arange(0.0, DURATION + FINE / 2, FINE)
    decay = np.exp(-FINE / ACTUATOR_LAG)
    position = lfilter([1 - decay], [1, -decay], command)
    history = simulate(
        truth_system,
        point,
        DURATION,
        {"elevator": position},
        method=RK4(FINE, input_hold="linear"),
        limits=False,
    )
    kept = np.arange(0, times.size, round(SAMPLE / FINE))
    rng = np.random.default_rng(seed)
    outputs = np.column_stack([history.signal(o)[kept] for o in OUTPUTS])
    outputs += rng.normal(0.0, 1.0, outputs.shape) * NOISE
    return ManeuverRecord(name, times[kept], position[kept, None], outputs, ("elevator",), OUTPUTS)


@pytest.fixture(scope="module")
def campaign() -> tuple[BuildupResult, dict[str, float]]:
    aircraft = catalog.load("waszak-schmidt")
    truth_system = build_system(aircraft)
    point = trim(truth_system, CONDITION)
    fine = np.arange(0.0, DURATION + FINE / 2, FINE)
    records = [
        _record(truth_system, point, "3211", three_two_one_one(fine, AMPLITUDE, 1.0, 0.5), seed=1),
        _record(truth_system, point, "doublet", doublet(fine, -AMPLITUDE, 1.0, 1.0), seed=2),
    ]
    truth = read_derivatives(truth_system, PARAMETERS)
    result = mode_buildup(
        aircraft,
        None,
        CONDITION,
        records,
        PARAMETERS,
        ("mode1",),
        inputs=("elevator",),
        outputs=OUTPUTS,
        dynamic=1,
        start={name: 1.2 * value for name, value in truth.items()},
        max_iterations=15,
        compiled=True,  # equal to the numpy RK4 to round-off (tests/unit/identify)
    )
    return result, truth


def _gaps(result: BuildupResult, truth: dict[str, float], step: int) -> dict[str, float]:
    """(estimate − truth) / CR bound of every derivative at one step."""
    chosen = result.steps[step]
    return {n: (chosen.estimate[n] - truth[n]) / chosen.cramer_rao[n] for n in PARAMETERS}


def test_rigid_derivatives_absorb_the_elastic_feedback(
    campaign: tuple[BuildupResult, dict[str, float]],
) -> None:
    result, truth = campaign
    assert [s.label for s in result.steps] == ["rigid", "+qs mode1", "+dyn mode1"]
    assert all(s.result.converged for s in result.steps)
    gaps = _gaps(result, truth, 0)
    assert abs(gaps["Cm:alpha"]) > 10.0
    assert abs(gaps["Cm:control:elevator"]) > 10.0


@pytest.mark.parametrize("step", [1, 2])
def test_with_the_first_mode_the_derivatives_meet_the_truth(
    campaign: tuple[BuildupResult, dict[str, float]], step: int
) -> None:
    result, truth = campaign
    gaps = _gaps(result, truth, step)
    assert max(abs(g) for g in gaps.values()) < 4.0, gaps


def test_the_cost_does_not_tell_the_biased_rigid_model_apart(
    campaign: tuple[BuildupResult, dict[str, float]],
) -> None:
    """Regression (measured |ΔJ| ≤ 4.6 of |J| ≈ 14 260): the fit cannot expose the bias."""
    result, _ = campaign
    costs = np.array([s.cost for s in result.steps])
    assert np.all(np.abs(costs - costs[0]) < 15.0), costs
