"""Seed 002 Table 3: the Dutch-roll damping from short FFT windows is over-predicted.

Source: Theodore, Ivler, Tischler, Field, Neville & Ross, "System Identification of Large
Flexible Transport Aircraft", AIAA 2008-6894, Table 3 and eq. 2. Relative to the 140-s window,
the identified Dutch-roll damping is +12.6 % at 50 s, +8.6 % at 60 s, +6.8 % at 70 s, +4.8 % at
80 s, +3.7 % at 90 s (the 11/(ζω) rule for that aircraft), +2.9 % at 100 s, … 0 at 140 s;
the frequency stays within ±0.71 %.

Our campaign is simulated (:mod:`flexflight.studies.seed002.campaign`) on a truth model of
the same form (:mod:`flexflight.studies.seed002.lateral_model`) whose Dutch roll is set so that
11/(ζω) = 90 s, as for the paper's aircraft. The aircraft, the sweeps, turbulence and noise
differ from the paper's, so the tests check the trend and the rule, not the printed numbers.
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from flexflight.identify.frequency_domain.transfer_function import fit_transfer_function
from flexflight.studies.seed002.campaign import (
    WindowStudyRow,
    concatenated,
    exact_response,
    fitted_mode,
    fly_campaign,
    window_study,
)
from flexflight.studies.seed002.lateral_model import seed002_campaign, wide_body_lateral

WINDOWS = (50.0, 70.0, 90.0, 110.0, 140.0)
FIT_RANGE = (0.4, 4.0)
SEEDS = (1, 2, 3)
PEDAL = (
    "manual_pedal_sweep_1",
    "manual_pedal_sweep_2",
    "manual_pedal_sweep_3",
    "automated_rudder_sweep_1",
    "automated_rudder_sweep_2",
)


Study = tuple[list[WindowStudyRow], tuple[float, float], float]


@pytest.fixture(scope="module")
def study() -> Study:
    truth, modes = wide_body_lateral()
    spec = seed002_campaign(modes, maneuvers=PEDAL)
    records = [concatenated(fly_campaign(truth, spec, seed), PEDAL) for seed in SEEDS]
    omega = np.geomspace(*FIT_RANGE, 120)
    exact = fit_transfer_function(
        exact_response(truth, omega, ["rudder"], ["beta"]), "beta", "rudder", 1, 2, FIT_RANGE
    )
    reference = fitted_mode(exact)
    rows = window_study(
        records, ["aileron", "rudder"], "beta", "rudder", WINDOWS, FIT_RANGE, truth_mode=reference
    )
    return rows, reference, modes.window_rule


def test_short_windows_over_predict_damping(study: Study) -> None:
    """Quantity: Dutch-roll ζ excess over the 140-s window, 50-s window and trend.

    Seed 002: +12.6 % at 50 s. Required here: more than +5 % at 50 s (a clear over-prediction,
    well above the ~1 % scatter of the mean over three realizations), and an excess that
    falls with window length (each longer window at most 1 point above the previous one,
    the realization scatter of the differences).
    """
    rows, _, _ = study
    excess = [row.damping_vs_longest for row in rows]
    assert excess[0] > 5.0
    assert all(later <= earlier + 1.0 for earlier, later in itertools.pairwise(excess))


def test_windows_above_rule_converge(study: Study) -> None:
    """Quantity: ζ and ω excess for windows at or above 11/(ζω) = 90 s (seed 002 eq. 2).

    Seed 002: damping within 4 % and frequency within 0.2 % of the 140-s values from 90 s on.
    Required here: damping within 6 % and below half the 50-s excess (our noise and sweep
    spectra differ; the rule is a resolution-bias criterion, note §3), frequency within 1 %.
    """
    rows, _, rule = study
    assert rule == pytest.approx(90.0)
    at_50 = rows[0].damping_vs_longest
    for row in rows:
        if row.window >= rule:
            assert abs(row.damping_vs_longest) < min(6.0, 0.5 * at_50)
            assert abs(row.frequency_vs_longest) < 1.0


def test_frequency_insensitive_to_window(study: Study) -> None:
    """Quantity: Dutch-roll ω over all windows, relative to the 140-s window.

    Seed 002: within ±0.71 % from 50 to 140 s. Required here: within ±2 % and at most a
    fifth of the damping excess at 50 s: the window biases the damping, not the frequency.
    """
    rows, _, _ = study
    for row in rows:
        assert abs(row.frequency_vs_longest) < 2.0
    assert abs(rows[0].frequency_vs_longest) < 0.2 * rows[0].damping_vs_longest


def test_longest_window_recovers_exact_fit(study: Study) -> None:
    """Quantity: ζ, ω of the 140-s window against eq. 1 fitted to the exact truth response.

    Not in the paper (it had no truth). The residual window bias at 140 s is small (the note's
    bias rule gives about (90/140)² of the 2.7 % at the rule, ≈ 1 %); with three realizations
    the mean is required within 4 % in ζ and 1 % in ω of the exact-response fit.
    """
    rows, _, _ = study
    assert abs(rows[-1].damping_vs_truth) < 4.0
    assert abs(rows[-1].frequency_vs_truth) < 1.0
