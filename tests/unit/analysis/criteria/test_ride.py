"""ISO 2631-1 weightings and evaluation quantities.

Magnitude oracle: the table of notes/handling-qualities.md §7.1 ([C], computed
there from the ISO 8041 parameters and rounded to 4 digits, so the tolerance
is half a unit in the 4th decimal).
"""

import numpy as np
import pytest

from flexflight.analysis.criteria.ride import (
    apply_weighting,
    comfort,
    crest_factor,
    mtvv,
    psd,
    ride_quality,
    rms,
    rms_from_psd,
    vdv,
    weighting,
)

F = [0.1, 0.2, 0.5, 1, 2, 4, 5, 6.3, 8, 10, 16, 31.5, 63, 80]
TABLE = {
    "Wk": [0.0312, 0.1212, 0.4182, 0.4825, 0.5314, 0.9672, 1.0388, 1.0544, 1.0364, 0.9884,
           0.7687, 0.4048, 0.1861, 0.1324],
    "Wd": [0.0624, 0.2431, 0.8528, 1.0110, 0.8902, 0.5119, 0.4091, 0.3231, 0.2531, 0.2017,
           0.1254, 0.0632, 0.0295, 0.0211],
    "Wc": [0.0624, 0.2426, 0.8431, 0.9910, 1.0117, 1.0238, 1.0128, 0.9743, 0.8909, 0.7762,
           0.5118, 0.2560, 0.1185, 0.0844],
    "We": [0.0625, 0.2446, 0.8624, 0.8798, 0.5115, 0.2531, 0.2017, 0.1596, 0.1254, 0.1002,
           0.0625, 0.0316, 0.0148, 0.0105],
    "Wj": [0.0310, 0.1204, 0.4171, 0.4844, 0.4819, 0.6281, 0.7930, 0.9463, 1.0170, 1.0302,
           1.0183, 1.0006, 0.9308, 0.8430],
    "Wb": [0.0249, 0.0969, 0.3342, 0.3853, 0.4173, 0.8891, 1.0253, 1.0546, 1.0251, 0.9745,
           0.8103, 0.4923, 0.2393, 0.1715],
}  # fmt: skip
WF = [0.6951, 0.9920, 0.2239, 0.0235, 0.0016]  # 0.1-2 Hz; the note gives no value above


@pytest.mark.parametrize("name", sorted(TABLE))
def test_weighting_magnitudes_at_the_check_frequencies(name):
    assert weighting(name).magnitude(F) == pytest.approx(TABLE[name], abs=5e-5)


def test_motion_sickness_weighting():
    assert weighting("Wf").magnitude(F[:5]) == pytest.approx(WF, abs=5e-5)


@pytest.mark.parametrize(("name", "frequency"), [("Wk", 6.3), ("Wd", 1.0), ("Wf", 0.2)])
def test_digital_weighting_of_a_sine_matches_the_analogue_magnitude(name, frequency):
    """Steady-state amplitude of a weighted sine = |W(f)|; 1 kHz sampling keeps every factor.

    The bilinear sections are pre-warped at their corners, not at f: 2e-3
    relative covers the remaining warping at f/fs <= 0.0063.
    """
    fs, periods = 1000.0, 40
    t = np.arange(0.0, periods / frequency + 30.0, 1.0 / fs)
    a_w, notes = apply_weighting(np.sin(2 * np.pi * frequency * t), fs, name)
    tail = a_w[t > 30.0]
    assert notes == ()
    assert rms(tail) * np.sqrt(2) == pytest.approx(weighting(name).magnitude(frequency), rel=2e-3)


def test_band_limit_left_out_below_its_sampling_rate_is_noted():
    _, notes = apply_weighting(np.zeros(100), 100.0, "Wk")
    assert len(notes) == 1 and "100 Hz" in notes[0]


def test_rms_vdv_and_crest_factor_of_a_sine():
    """Unit sine over whole periods: rms 1/√2, crest factor √2, VDV = (3T/8)^{1/4}."""
    fs, duration = 2000.0, 10.0
    t = np.arange(0.0, duration, 1.0 / fs)
    x = np.sin(2 * np.pi * 2.0 * t)
    assert rms(x) == pytest.approx(1 / np.sqrt(2), rel=1e-12)
    assert crest_factor(x) == pytest.approx(np.sqrt(2), rel=1e-6)
    # ∫ sin⁴ = 3T/8 over whole periods (the rectangle rule is exact for a sampled periodic signal)
    assert vdv(x, fs) == pytest.approx((3 * duration / 8) ** 0.25, rel=1e-12)
    # the running rms (τ = 1 s) of a 2 Hz sine ripples around 1/√2 by ±1/(2√(1+(4πτ f)²))/√2...
    assert mtvv(x, fs) == pytest.approx(1 / np.sqrt(2), rel=0.03)


def test_psd_integrates_to_the_mean_square():
    fs = 200.0
    x = np.random.default_rng(0).normal(size=20000)
    f, p = psd(x, fs)
    assert rms_from_psd(f, p) == pytest.approx(rms(x), rel=0.02)  # Welch bias and variance


def test_comfort_bands_overlap_and_are_marked_unconfirmed():
    assert [b.wording for b in comfort(0.2)] == ["not uncomfortable"]
    assert [b.wording for b in comfort(0.55)] == ["a little uncomfortable", "fairly uncomfortable"]
    assert not any(b.confirmed for b in comfort(3.0))
    result = ride_quality(np.sin(np.arange(0, 20, 0.001) * 2 * np.pi * 5.0), 1000.0)
    assert result.weighted_rms == pytest.approx(
        weighting("Wk").magnitude(5.0) / np.sqrt(2), rel=0.02
    )
    assert any("not confirmed" in n for n in result.notes)
