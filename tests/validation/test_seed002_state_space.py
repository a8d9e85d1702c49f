"""Seed 002 §IV: the coupled rigid/structural lateral-directional model from a simulated campaign.

Source: Theodore, Ivler, Tischler, Field, Neville & Ross, "System Identification of Large
Flexible Transport Aircraft", AIAA 2008-6894: §III steps 1–5, eq. 2 (window rule), eqs 5–7
(structure), Table 4 (identified modes), Figs 10–13 (verification on doublets and automated
sweeps). The paper prints no numbers for its aircraft, so the campaign is flown on the known
truth of :mod:`flexflight.studies.seed002.lateral_model` (light turbulence, sensor noise) and the
identified figures are compared with that truth.

Flown here: seed 002's test matrix without the three manual wheel sweeps, which the
identification does not use. 15 maneuvers, about 2 600 s. Identification in two passes
(pass 2 applies the window rule with the pass-1 modes).

Quantities and tolerances (% of truth). Measured, pass 2, on campaign seeds 1–6 (largest
|error| over the six, and in Cramér–Rao bounds): ω_fb 0.1 % (≤ 0.5 CR), ω_fb/ω_dr 1.0 %
(≤ 2.2), ω_dr 0.9 % (≤ 2.5), ω_wb 1.6 % (≤ 6.7), ζ_dr 7.1 % (≤ 1.9), ζ_fb 15.8 % (≤ 1.1),
1/T_r 13.9 % (always low: −3.9 to −13.9 %, ≤ 5.9 CR), ω_wb·T_r 17.9 % (≤ 5.6), ζ_wb 42.8 %
(−24 to +43 %, ≤ 4.1). The tolerance is that spread rounded up, so that it does not depend on
which seed is tested: 0.5 % on ω_fb, 2 % on ω_wb, 3 % on ω_dr and ω_fb/ω_dr, 10 % on ζ_dr,
20 % on ζ_fb and ω_wb·T_r, 15 % on 1/T_r, 50 % on ζ_wb. The reduction may not move a remaining
parameter by more than one Cramér–Rao bound per step; before that rule it fixed N_ail or N_flp
(truth about 4 bounds from 0) at 0 and 1/T_r came out −4.9 to −22.7 % (tolerance 25 %, 35 % on
ω_wb·T_r). The bias left (1/T_r low, Φ_p1 +18 to +83 %) is already in the unreduced fit and
comes from the roll-surface sweep sets under turbulence (docs/wide-body-campaign.md, "What is
not solved"). The spiral pole (1/T_s = 0.025 1/s) is not determined (−39 to −4 %); it is not
tested.

Wing bending in p/δ_ail (seed 002 Figs 4, 8, 14): Φ_p1 must be kept by the reduction with the
truth's sign, the identified p/δ_ail must rise over its rigid part (Φ_p1 = 0) towards ω_wb
(≥ 6 dB at the peak; truth 17 dB), and roll-rate feedback δ_ail = −k p (k L_ail > 0) must lower
ζ_wb monotonically over k = 0–3 rad/(rad/s), to below 0.6 of its open-loop value at k = 3
(truth 0.47; identified 0.19–0.47 on seeds 1–6).

Window rule: pass 1 (no mode declared, composite weighted by random error) over-predicts ζ_dr
by +19 to +31 % (4.1–6.2 bounds) on seeds 1–6; the test checks > +15 % for pass 1 and the
10 % above for pass 2 (seed 002 Table 3: short windows over-predict the damping).

J_ave ≤ 100 (CIFER guideline, note §3). Doublets (Figs 10–11) and automated wheel and rudder
sweeps (Figs 12–13): J_rms ≤ 2 (Tischler & Remple's 1–2, note §3; 1 deg ↔ 1 deg/s ↔ 1 ft/s²)
and TIC ≤ 0.3 (Jategaonkar, note §3) on every output except Δa_y-fs on the doublets, which the
doublets barely excite (seed 002: "the piloted sweeps and doublets did not sufficiently excite
the structural modes"): its TIC (0.69–0.70) compares sensor noise with noise.

Seed 3 (regression): there Δa_y-fs/δ_rud is coherent on 19 points only (14.9–26.8 rad/s); with
the former 20-point minimum no pair saw the fuselage mode, ω_fb ran to −3·10¹⁷ rad/s and the
doublet verification failed inside LAPACK. It must run and find ω_fb within 0.5 %.
"""

from __future__ import annotations

import numpy as np
import pytest

from flexflight.analysis.stability.root_locus import root_locus
from flexflight.studies.seed002.campaign import fly_campaign
from flexflight.studies.seed002.identification import (
    OUTPUTS,
    WideBodyIdentification,
    identify_wide_body,
    modal_table,
)
from flexflight.studies.seed002.lateral_model import (
    seed002_campaign,
    seed002_maneuvers,
    wide_body_lateral,
)

FLOWN = [m.name for m in seed002_maneuvers() if not m.name.startswith("manual_wheel_sweep")]
TOLERANCE_PERCENT = {
    "zeta_dr": 10.0,
    "omega_dr": 3.0,
    "roll_pole": 15.0,
    "omega_wb": 2.0,
    "zeta_wb": 50.0,
    "wb_ratio": 20.0,
    "omega_fb": 0.5,
    "zeta_fb": 20.0,
    "fb_ratio": 3.0,
}


def identified(seed: int) -> WideBodyIdentification:
    truth, modes = wide_body_lateral()
    data = fly_campaign(truth, seed002_campaign(modes, maneuvers=FLOWN), seed=seed)
    return identify_wide_body(truth, modes, data)


@pytest.fixture(scope="module")
def result() -> WideBodyIdentification:
    return identified(1)


@pytest.mark.parametrize("name", sorted(TOLERANCE_PERCENT))
def test_modal_figures_against_truth(result: WideBodyIdentification, name: str) -> None:
    figure = result.mode(name)
    assert np.isfinite(figure.cramer_rao) and figure.cramer_rao > 0
    assert abs(figure.error_percent) <= TOLERANCE_PERCENT[name], figure


def test_window_rule_removes_the_dutch_roll_damping_bias(result: WideBodyIdentification) -> None:
    first, second = result.passes
    assert not any(first.declared_modes.values())
    assert second.declared_modes["rudder"]
    _, modes = wide_body_lateral()
    before = {m.name: m for m in modal_table(first.reduction.final, modes)}["zeta_dr"]
    assert before.error_percent > 15.0, before
    assert abs(result.mode("zeta_dr").error_percent) <= TOLERANCE_PERCENT["zeta_dr"]


def test_fit_cost_within_cifer_guideline(result: WideBodyIdentification) -> None:
    fit = result.fit
    assert fit.average_cost <= 100.0
    fitted = {(p.output, p.input) for p in fit.pairs}
    # seed 002 Figs 8-9: the structural pairs and the main rigid pairs are among the fitted
    for pair in (("daz_wt", "aileron"), ("day_fs", "rudder"), ("p", "aileron"), ("beta", "rudder")):
        assert pair in fitted


def test_modal_scaling_is_fixed(result: WideBodyIdentification) -> None:
    names = result.fit.parameter_names
    assert "Phi_azwt1" not in names and "Phi_ayf2" not in names
    assert "gust_v" not in result.fit.structure.inputs


@pytest.mark.parametrize("which", ["doublets", "sweeps"])
def test_time_domain_verification(result: WideBodyIdentification, which: str) -> None:
    verification = getattr(result, which)
    assert verification.total_cost_rms <= 2.0
    exempt = {"day_fs"} if which == "doublets" else set()
    for name, tic in zip(OUTPUTS, verification.theil, strict=True):
        if name not in exempt:
            assert tic <= 0.3, (name, tic)


def test_wing_bending_in_roll_rate_and_fig14_locus(result: WideBodyIdentification) -> None:
    fit = result.fit
    assert "Phi_p1" in fit.parameter_names
    structure = fit.structure
    assert structure.parameter("Phi_p1").value > 0.0
    omega_wb, zeta_wb = result.mode("omega_wb").identified, result.mode("zeta_wb").identified
    omega = np.array([omega_wb])
    row, column = structure.outputs.index("p"), structure.inputs.index("aileron")
    flexible = structure.frequency_response(None, omega)[0][row, column]
    rigid = structure.with_values({"Phi_p1": 0.0}).frequency_response(None, omega)[0][row, column]
    assert 20.0 * np.log10(abs(flexible[0] / rigid[0])) >= 6.0
    gains = np.sign(structure.parameter("L_ail").value) * np.linspace(0.0, 3.0, 301)
    locus = root_locus(structure.linear_model(), "p", "aileron", gains)
    pole = complex(-zeta_wb * omega_wb, omega_wb * np.sqrt(1.0 - zeta_wb**2))
    wing = locus.branches[:, locus.branch_from(pole)]
    zeta = -wing.real / np.abs(wing)
    assert np.all(np.diff(zeta) < 0.0)
    assert zeta[-1] < 0.6 * zeta[0]


def test_seed_3_runs_and_finds_the_fuselage_mode() -> None:
    run = identified(3)
    assert ("day_fs", "rudder") in run.pairs
    assert abs(run.mode("omega_fb").error_percent) <= TOLERANCE_PERCENT["omega_fb"]
    assert run.fit.average_cost <= 100.0
    assert run.doublets.total_cost_rms <= 2.0 and run.sweeps.total_cost_rms <= 2.0
