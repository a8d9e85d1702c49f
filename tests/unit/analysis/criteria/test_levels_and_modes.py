"""Bandwidth regions open towards high bandwidth, negative phase delay, missing modes."""

import numpy as np
import pytest

from flexflight import catalog
from flexflight.analysis.criteria import bandwidth, mode_requirements, transfer_function_model
from flexflight.analysis.criteria.levels import table
from flexflight.assembly.options import ModeSelection
from flexflight.assembly.system import build_system
from flexflight.linearize import linearize
from flexflight.trim import TrimCondition, trim


@pytest.mark.parametrize(
    ("omega_bw", "tau_p", "level"),
    [
        (12.0, 0.01, 1),  # right of the Level 1 staircase: were Level 2 (loop closed at 11.2)
        (15.0, 0.03, 1),
        (20.0, 0.0, 1),
        (7.0, 0.02, 1),  # inside the staircase, left of the old closing edge too
        (6.0, 0.02, 2),  # left of omega_BW = 6.5 rad/s
        (12.0, 0.10, 2),  # above the Level 1 tau_p ceiling (0.06 s), below Level 2's 0.15 s
        (0.8, 0.05, 3),  # left of Level 2 (omega_BW = 1.0 rad/s)
    ],
)
def test_category_a_pitch_bandwidth_regions_are_open_towards_high_bandwidth(omega_bw, tau_p, level):
    """Points against the (omega_BW, tau_p) polylines of data/bandwidth.yaml (its source's
    vertices; the closure to 100 rad/s is stated in the table's notes)."""
    t = table("bandwidth.yaml", "IV", "A", axis="pitch")
    assert t.rate_point(omega_bw, tau_p) == level


def test_a_negative_phase_delay_is_flagged_not_rated():
    """θ/δ = [(s^2 + 0.1 s + 1)/(s^2 + 1.4 s + 1)]^2 / s: the lightly damped zero pairs dip the
    phase below -180 deg at omega_180 = 0.571 rad/s and lift it to about 0 deg by 2 omega_180,
    so tau_p = -(Phi(2 omega_180) + 180 deg)/(2 omega_180) < 0 (about -3.2 s)."""
    pair_zero, pair_pole = [1.0, 0.1, 1.0], [1.0, 1.4, 1.0]
    model = transfer_function_model(
        {"theta": np.polymul(pair_zero, pair_zero)},
        np.polymul([1.0, 0.0], np.polymul(pair_pole, pair_pole)),
    )
    r = bandwidth(model, "delta", "theta", aircraft_class="IV", category="A")
    assert r.value("omega_180") == pytest.approx(0.571, abs=1e-3)  # grid interpolation
    assert r.value("tau_p") < 0
    assert r.rating is None  # was rated (worse than Level 3) on the negative tau_p
    assert any("tau_p" in n and "< 0" in n for n in r.notes)


def test_a_longitudinal_model_keeps_its_phugoid_rating():
    """The 747's longitudinal states only: no roll, Dutch roll or spiral mode (not rated, said
    why), the phugoid still rated (it was lost when the roll mode raised first)."""
    speed, altitude = catalog.REFERENCE_CONDITIONS["boeing-747"]
    system = build_system(catalog.load("boeing-747"), modes=ModeSelection.rigid())
    full = linearize(system, trim(system, TrimCondition.level(speed, altitude)), check=False)
    longitudinal = full.select(states=["u", "w", "q", "theta", "h"])
    found = mode_requirements(longitudinal, aircraft_class="III", category="B")
    assert list(found) == ["roll", "dutch roll", "spiral", "phugoid"]
    for name in ("roll", "dutch roll", "spiral"):
        assert found[name].rating is None
        assert f"no {name!r} mode" in found[name].notes[0]
    assert found["phugoid"].rating in (1, 2, 3)
    assert found["phugoid"].value("zeta_p") > 0


def test_cap_refuses_a_level_when_the_loes_mismatch_exceeds_the_limit():
    """747 full model: the phugoid at the low end of the 0.1-10 rad/s band gives M = 48.7 > 10
    (docs/handling-qualities.md, regression); the short-term model fits to M < 1 and is rated."""
    from flexflight.analysis.criteria import cap, short_term

    speed, altitude = catalog.REFERENCE_CONDITIONS["boeing-747"]
    system = build_system(catalog.load("boeing-747"))
    full = linearize(system, trim(system, TrimCondition.level(speed, altitude)), check=False)
    r = cap(full, aircraft_class="III", category="B")
    assert r.value("mismatch") > 10
    assert r.rating is None and r.flags == ("LOES mismatch",)
    held = cap(short_term(full), aircraft_class="III", category="B")
    assert held.value("mismatch") < 1 and held.rating == 1 and held.flags == ()
