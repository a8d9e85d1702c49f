"""Biodynamic-coupling detector (seed 001 Fig. 4; notes §6.2 PSD/coherence procedure).

Synthetic records: 90 s at 100 Hz, three 30 s segments, 8 s Welch windows
(0.125 Hz resolution, 6 averages with 50 % overlap per segment). The seat
acceleration is white noise through a 3 Hz, ζ = 0.05 resonance (the elastic
mode excited by turbulence) plus a small white floor.

MUST HOLD: the simulated coupled run of the synthetic aircraft (pilot +
lateral feedthrough at a grip below the instability, with remnant) is
flagged; the rigid and quasi-static runs with the same pilot and grip are
not.
"""

import numpy as np
import pytest
import scipy.signal

from conftest import synthetic_aircraft
from flexflight.analysis.pilot.biodynamics import FeedthroughModel, elastic_poles
from flexflight.analysis.pilot.coupling_detector import DetectorSettings, detect_coupling
from flexflight.assembly.options import ModeSelection
from flexflight.assembly.system import build_system
from flexflight.linearize import linearize
from flexflight.studies.seed000.tracking_task import fly
from flexflight.trim import TrimCondition, trim

RATE = 100.0
TIME = np.arange(0.0, 90.0, 1.0 / RATE)


def mode_response(rng):
    w = 2 * np.pi * 3.0
    b, a, _ = scipy.signal.cont2discrete(([w**2], [1, 2 * 0.05 * w, w**2]), 1 / RATE, "bilinear")
    noise = scipy.signal.lfilter(b.ravel(), a, rng.standard_normal(TIME.size))
    return 0.05 * noise + 0.01 * rng.standard_normal(TIME.size)


@pytest.fixture()
def signals():
    rng = np.random.default_rng(1)
    acceleration = mode_response(rng)
    voluntary = np.sin(2 * np.pi * 0.5 * TIME) + 0.05 * rng.standard_normal(TIME.size)
    return acceleration, voluntary


def test_resonant_stick_in_the_last_segment_only(signals):
    acceleration, voluntary = signals
    late = TIME >= 60.0
    stick = voluntary + late * 0.5 * acceleration / np.std(acceleration)
    result = detect_coupling(stick, acceleration, RATE)
    assert result.f0 == pytest.approx(0.5)  # on the 0.125 Hz grid
    assert result.voluntary_limit == pytest.approx(1.5)  # 3 f0
    assert result.elastic_frequencies == (pytest.approx(3.0, abs=0.15),)
    assert result.flagged_segments == (2,)
    last = result.segments[2]
    assert last.peak_ratio_db > 10.0 and last.peak_coherence > 0.9


def test_pure_voluntary_input_is_not_flagged(signals):
    acceleration, voluntary = signals
    result = detect_coupling(voluntary, acceleration, RATE)
    assert not result.flagged
    assert all(s.peak_coherence < 0.5 for s in result.segments)


def test_a_peak_below_the_cutoff_is_voluntary(signals):
    """The same resonance at 1.2 Hz lies inside the voluntary band (cutoff 1.5 Hz)."""
    acceleration, voluntary = signals
    result = detect_coupling(voluntary, acceleration, RATE, elastic_frequencies=[1.2])
    assert result.elastic_frequencies == () and not result.flagged


def model(selection):
    system = build_system(synthetic_aircraft(), modes=selection)
    return linearize(system, trim(system, TrimCondition.level(80.0, 1000.0)), check=False)


def test_simulated_coupled_run_is_flagged_and_rigid_runs_are_not():
    """Grip 0.03 rad/(m/s²) with P = −1 (test_biodynamics: ζ < 0.02 from ≈ 0.035, unstable
    ≈ 0.043): lightly damped but stable. The model's antisymmetric frequency is given, as
    seed 001 does; the quasi-static and rigid runs are checked at the same frequency, and
    also with modes found from their own acceleration under the 3 dB stick margin."""
    flexible = model(ModeSelection.dynamic())
    frequency = abs(elastic_poles(flexible)["asym1"]) / (2 * np.pi)
    path = [FeedthroughModel(gain=0.03, polarity=-1.0)]
    run = fly(flexible, feedthrough=path, remnant=0.005)
    result = detect_coupling(
        run.signals["aileron_stick"], run.signals["ay_seat"], run.sample_rate,
        elastic_frequencies=[frequency],
    )  # fmt: skip
    assert result.flagged and len(result.flagged_segments) == 3
    assert min(s.peak_ratio_db for s in result.segments) > 6.0
    for selection in (ModeSelection.rigid(), ModeSelection.quasi_static()):
        rigid = fly(model(selection), feedthrough=path, remnant=0.005)
        stick, seat = rigid.signals["aileron_stick"], rigid.signals["ay_seat"]
        given = detect_coupling(stick, seat, rigid.sample_rate, elastic_frequencies=[frequency])
        found = detect_coupling(
            stick, seat, rigid.sample_rate, settings=DetectorSettings(mode_margin_db=3.0)
        )
        assert not given.flagged and not found.flagged
