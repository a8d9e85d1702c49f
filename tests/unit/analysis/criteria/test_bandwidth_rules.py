"""Phase-delay rule and the flags of the bandwidth and Smith–Geddes results."""

import numpy as np
import pytest

from flexflight.analysis.criteria import bandwidth, smith_geddes, transfer_function_model


def test_delayed_integrator_uses_the_two_point_rule():
    """e^{-0.1 s}/s: the phase is linear in ω, τp = τ/2 = 0.05 s exactly (notes §8.1)."""
    r = bandwidth(transfer_function_model({"theta": [1.0]}, [1.0, 0.0]), "delta", delay=0.1)
    assert r.chart["numbers"].tau_p_rule == "two-point"
    assert r.value("tau_p") == pytest.approx(0.05, abs=1e-6)  # grid interpolation of -180 deg
    assert r.flags == ()
    assert any("two-point rule" in n for n in r.notes)


def test_a_structural_dipole_between_omega_180_and_twice_uses_least_squares():
    """e^{-0.1 s} (s^2 + 0.8 s + 400) / (s (s^2 + 4 s + 400)): a 20 rad/s dipole inside
    [ω180, 2ω180] = [13.7, 27.4] rad/s bends the phase 40 deg off its chord, so τp is
    -(dΦ/dω)/2 of the least-squares line; checked against an independent fit on 1000 points
    equally spaced in ω of the exact phase (they differ by the sampling, 201 vs 1000 points,
    and the interpolation of the 3000-point log grid across the dipole: 2.6e-4 s; tolerance
    5e-4 s, a twentieth of the 0.02 s between the two rules)."""
    model = transfer_function_model({"theta": [1.0, 0.8, 400.0]}, np.polymul([1, 0], [1, 4, 400]))
    r = bandwidth(model, "delta", delay=0.1, aircraft_class="IV")
    numbers = r.chart["numbers"]
    assert numbers.tau_p_rule == "least squares"
    w = np.linspace(numbers.omega_180, 2 * numbers.omega_180, 1000)
    s = 1j * w
    g = np.exp(-0.1 * s) * (s**2 + 0.8 * s + 400) / (s * (s**2 + 4 * s + 400))
    phase = np.unwrap(np.angle(g))
    phase += -np.pi - phase[0]  # on the -180 deg branch at omega_180
    expected = -np.polyfit(w, phase, 1)[0] / 2
    assert r.value("tau_p") == pytest.approx(expected, abs=5e-4)
    two_point = -(np.radians(numbers.phase_at(2 * numbers.omega_180)) + np.pi) / (
        2 * numbers.omega_180
    )
    assert abs(r.value("tau_p") - two_point) > 0.01  # the rule matters here
    assert any("least-squares rule" in n for n in r.notes)


def test_gain_margin_limited_is_a_flag_of_the_result():
    """100 / (s (s^2 + s + 100)): the lightly damped pole pair at 10 rad/s puts the gain at
    ω180 high, so ωBW,gain (0.50 rad/s) < ωBW,phase (9.5 rad/s)."""
    model = transfer_function_model({"theta": [100.0]}, np.polymul([1, 0], [1, 1, 100]))
    r = bandwidth(model, "delta", aircraft_class="IV")
    assert r.value("omega_bw_gain") < r.value("omega_bw_phase")
    assert r.flags == ("gain-margin limited",)
    assert r.chart["numbers"].gain_margin_limited
    assert r.to_dict()["flags"] == ["gain-margin limited"]


def test_smith_geddes_pio_type_is_a_flag():
    """θ = e^{-τs}/s, nz = e^{-τs}, τ = 0.45 s: Φθ = -90 - 0.45 ωc rad → about -202 deg < -180
    at ωc = 4.56 rad/s: Type III."""
    model = transfer_function_model({"theta": [0.0, 1.0], "nz_pilot": [1.0, 0.0]}, [1.0, 0.0])
    r = smith_geddes(model, "delta", delay=0.45)
    assert r.value("phi_theta") < -180
    assert r.flags == ("Type III PIO",)
