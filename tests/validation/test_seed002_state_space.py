"""Seed 002 §IV: the coupled rigid/structural lateral-directional model from a simulated campaign.

Source: Theodore, Ivler, Tischler, Field, Neville & Ross, "System Identification of Large
Flexible Transport Aircraft", AIAA 2008-6894: §III steps 1–5, eqs 5–7 (structure), Table 4
(identified modes), Figs 10–13 (verification on doublets and automated sweeps). The paper
prints no numbers for its aircraft, so the campaign is flown on the known truth of
:mod:`flexflight.identify.wide_body_lateral` (light turbulence, sensor noise, seed 1) and the
identified figures are compared with that truth.

Flown here: seed 002's test matrix without the three manual wheel sweeps, which the
identification does not use (aileron and flaperon move together on them; the δ_ail and δ_flp
responses come from the single-surface automated sweeps). 15 maneuvers, about 2 300 s.

Tolerances (stated %, regression of seed 1; the Cramér–Rao bounds are printed and checked
to be finite but are not the tolerance, because they are optimistic here):

- Measured on seeds 1 and 2 of this subset: ω_wb, ω_fb within 0.1 % (0.0–0.4 bounds);
  ω_dr, 1/T_r within 4.2 % (0.7–4.2 bounds); ω_wb·T_r and ω_fb/ω_dr within 4.1 %
  (0.6–3.9 bounds); ζ_wb, ζ_fb within 12 % (0.1–1.0 bounds); 1/T_s within 20 %; ζ_dr
  +23 to +30 % (4.4–5.4 bounds). ζ_dr is biased, not scattered: the bound only describes the
  random part of the error of the frequency-response fit, and the low-frequency roll-surface
  pairs that carry the Dutch roll are fitted where their coherence is lowest (turbulence).
- Tolerances: 1 % on the bending frequencies, 6 % on ω_dr, 1/T_r and the ratios, 20 % on
  the bending dampings, 35 % on ζ_dr and 1/T_s (the spiral is slow against the 140-s
  window and is weakly determined by the sweeps).
- J_ave ≤ 100 (CIFER guideline, note §3).
- Doublets (seed 002 Figs 10–11) and automated wheel and rudder sweeps (Figs 12–13):
  overall J_rms ≤ 2 (Tischler & Remple's 1–2, note §3; 1 deg ↔ 1 deg/s ↔ 1 ft/s²) and
  TIC ≤ 0.3 (Jategaonkar, note §3) on every output except Δa_y-fs on the doublets, which the
  doublets barely excite (seed 002: "the piloted sweeps and doublets did not sufficiently
  excite the structural modes"), so its TIC compares sensor noise with noise.
"""

from __future__ import annotations

import numpy as np
import pytest

from flexflight.identify.simulated_campaign import fly_campaign
from flexflight.identify.wide_body_identification import (
    OUTPUTS,
    WideBodyIdentification,
    identify_wide_body,
)
from flexflight.identify.wide_body_lateral import (
    seed002_campaign,
    seed002_maneuvers,
    wide_body_lateral,
)

FLOWN = [m.name for m in seed002_maneuvers() if not m.name.startswith("manual_wheel_sweep")]
TOLERANCE_PERCENT = {
    "spiral_pole": 35.0,
    "zeta_dr": 35.0,
    "omega_dr": 6.0,
    "roll_pole": 6.0,
    "omega_wb": 1.0,
    "zeta_wb": 20.0,
    "wb_ratio": 6.0,
    "omega_fb": 1.0,
    "zeta_fb": 20.0,
    "fb_ratio": 6.0,
}


@pytest.fixture(scope="module")
def result() -> WideBodyIdentification:
    truth, modes = wide_body_lateral()
    data = fly_campaign(truth, seed002_campaign(modes, maneuvers=FLOWN), seed=1)
    return identify_wide_body(truth, modes, data)


@pytest.mark.parametrize("name", sorted(TOLERANCE_PERCENT))
def test_modal_figures_against_truth(result: WideBodyIdentification, name: str) -> None:
    figure = result.mode(name)
    assert np.isfinite(figure.cramer_rao) and figure.cramer_rao > 0
    assert abs(figure.error_percent) <= TOLERANCE_PERCENT[name], figure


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
