"""Synthetic tracking task (seed 000 §V, Figs. 13–17) on the synthetic aircraft.

MUST HOLD (seed 000 Fig. 15/16 trend): from flexible to extended flexible
(frequency_scale 0.5) the band-passed (1–8 Hz) lateral acceleration at the
pilot seat grows and its spectral peak moves down; the rigid and
quasi-static models show no elastic peak (their PSD decays monotonically
through the band, seed 000: "continuously decreasing without further peaks").

Measured with the precision pilot (default): band r.m.s. ≈ 0.13 → 0.27 m/s²,
peak ≈ 3.35 → 2.45 Hz (0.05 Hz PSD resolution); the margins asserted (×1.3,
−0.5 Hz) leave room for small model changes.
"""

import numpy as np
import pytest

from conftest import synthetic_aircraft
from flexflight.assembly.options import ModeSelection
from flexflight.assembly.system import build_system
from flexflight.linearize import linearize
from flexflight.studies.seed000.tracking_task import (
    ELASTIC_BAND,
    compare,
    target_sequence,
)
from flexflight.trim import TrimCondition, trim


def model(selection):
    system = build_system(synthetic_aircraft(), modes=selection)
    return linearize(system, trim(system, TrimCondition.level(80.0, 1000.0)), check=False)


@pytest.fixture(scope="module")
def runs():
    return compare(
        {
            "rigid": model(ModeSelection.rigid()),
            "quasi-static": model(ModeSelection.quasi_static()),
            "flexible": model(ModeSelection.dynamic()),
            "extended flexible": model(ModeSelection(frequency_scale=0.5)),
        }
    )


def test_target_sequence_has_steps_and_ramps():
    seq = target_sequence()
    t = np.array([5.999, 6.0, 18.0])
    theta, _ = seq.at(t)
    assert np.degrees(theta) == pytest.approx([0.0, 3.0, 0.5], abs=1e-2)  # step at 6 s, ramp
    assert seq.duration == 90.0


def test_more_and_slower_elastic_oscillation_as_flexibility_grows(runs):
    flexible, extended = runs["flexible"], runs["extended flexible"]
    assert extended.band_rms() > 1.3 * flexible.band_rms()
    assert extended.peak_frequency() < flexible.peak_frequency() - 0.5
    assert 3.0 < flexible.peak_frequency() < 4.0  # asym1 with aerodynamic stiffness


@pytest.mark.parametrize("name", ["rigid", "quasi-static"])
def test_no_elastic_peak_without_dynamic_modes(runs, name):
    run = runs[name]
    f, _ = run.psd("ay_seat")
    band = (f >= ELASTIC_BAND[0]) & (f <= ELASTIC_BAND[1])
    assert run.peak_frequency() == pytest.approx(f[band][0])  # maximum at the band's lower edge
    assert run.band_rms() < 0.75 * runs["flexible"].band_rms()


def test_tracking_metrics_are_sane(runs):
    for run in runs.values():
        m = run.metrics()
        assert 0.5 < m["theta_rms_error_deg"] < 3.0 and 0.5 < m["phi_rms_error_deg"] < 3.0
        assert 0.0 < m["theta_time_in_tolerance"] <= 1.0


def test_every_synthetic_run_is_a_stable_loop(runs):
    assert all(run.stable for run in runs.values())
