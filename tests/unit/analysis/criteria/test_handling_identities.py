"""The analytic identities of notes/handling-qualities.md §8.1, and the boundary tables' provenance.

Each test states the identity as the note does. Frequencies and delays come
from crossings interpolated in log ω on the criteria's default grids (3000
points over 1e-3..300 rad/s, a ratio of 1.0042 between points): linear
interpolation of a phase that is linear in ω leaves a relative error of
about 2e-6, hence the 1e-5 relative tolerances.
"""

import numpy as np
import pytest

from flexflight.analysis.criteria import (
    UNCONFIRMED,
    bandwidth,
    cap,
    data_files,
    dropback,
    phase_rate,
    tables,
    transfer_function_model,
)
from flexflight.analysis.criteria.levels import WORSE, table
from flexflight.analysis.criteria.neal_smith import closed_loop, pilot_gain
from flexflight.core.atmosphere import G0

GRID = 1e-5  # relative, see the module docstring


def integrator(gain=1.0):
    return transfer_function_model({"theta": [gain]}, [1.0, 0.0])


@pytest.mark.parametrize("tau", [0.1, 0.25])
def test_delayed_integrator(tau):
    """K e^{-τs}/s: ω180 = π/(2τ); ωBW,phase = π/(4τ); ωBW,gain = ω180/10^{6/20}; τp = τ/2."""
    r = bandwidth(integrator(2.5), "delta", "theta", delay=tau)
    assert r.value("omega_180") == pytest.approx(np.pi / (2 * tau), rel=GRID)
    assert r.value("omega_bw_phase") == pytest.approx(np.pi / (4 * tau), rel=GRID)
    assert r.value("omega_bw_gain") == pytest.approx(np.pi / (2 * tau) / 10 ** (6 / 20), rel=GRID)
    assert r.value("tau_p") == pytest.approx(tau / 2, rel=GRID)
    assert phase_rate(integrator(2.5), "delta", delay=tau).value("apr") == pytest.approx(
        360 * tau, rel=GRID
    )


def test_delayed_integrator_numbers_for_tau_0_1():
    """τ = 0.1 s: ω180 = 15.708, ωBW,ph = 7.854, ωBW,g = 7.873 rad/s, τp = 0.050 s, APR = 36.0."""
    r = bandwidth(integrator(), "delta", "theta", delay=0.1)
    assert round(r.value("omega_180"), 3) == 15.708
    assert round(r.value("omega_bw_phase"), 3) == 7.854
    assert round(r.value("omega_bw_gain"), 3) == 7.873
    assert round(r.value("tau_p"), 3) == 0.050
    assert round(phase_rate(integrator(), "delta", delay=0.1).value("apr"), 1) == 36.0


def test_first_order_lag_integrator_has_no_omega_180():
    """1/(s (TR s + 1)): no ω180; ωBW,phase = 1/TR (TR = 0.4 s -> 2.5 rad/s, note §3)."""
    model = transfer_function_model({"phi": [1.0]}, [0.4, 1.0, 0.0])
    r = bandwidth(model, "delta", "phi", axis="roll")
    assert np.isnan(r.value("omega_180")) and r.value("crossings") == 0
    assert r.value("tau_p") == 0.0
    assert r.value("omega_bw_phase") == pytest.approx(2.5, rel=GRID)
    assert r.value("omega_bw") == r.value("omega_bw_phase")


@pytest.mark.parametrize("tau", [0.05, 0.15])
def test_average_phase_rate_is_720_tau_p(tau):
    """Any system: APR(ω180 -> 2ω180) = 720 τp (same ω180; here a lag-integrator with delay)."""
    model = transfer_function_model({"theta": [3.0]}, [0.3, 1.0, 0.0])
    r = phase_rate(model, "delta", delay=tau)
    assert r.value("apr") == pytest.approx(720 * r.value("tau_p"), rel=1e-12)


def test_dropback_of_the_second_order_loes():
    """2nd-order LOES q/Fs without delay: DB/q_ss = Tθ2 - 2ζsp/ωsp (0.500 s for 4, 0.6, 0.8 s).

    The 30 s hold is 72 time constants of ζω = 2.4 1/s: the transient is gone
    to machine precision.
    """
    omega, zeta, t_theta2 = 4.0, 0.6, 0.8
    den = np.polymul([1.0, 2 * zeta * omega, omega**2], [1.0, 0.0])
    model = transfer_function_model(
        {"q": [1.0, 1 / t_theta2, 0.0], "theta": [1.0, 1 / t_theta2]}, den
    )
    for delay in (0.0, 0.2):  # "Delay does not change DB"
        r = dropback(model, "delta", hold=30.0, delay=delay)
        assert r.value("dropback_ratio") == pytest.approx(t_theta2 - 2 * zeta / omega, rel=1e-9)
        assert r.value("dropback_ratio") == pytest.approx(0.500, rel=1e-9)


def test_cap_identity():
    """CAP = ωsp² g Tθ2 / V, from an exact pitch-rate LOES fit of the model it was made from."""
    omega, zeta, t_theta2, speed = 2.5, 0.7, 1.4, 150.0
    model = transfer_function_model({"q": [1.0, 1 / t_theta2]}, [1.0, 2 * zeta * omega, omega**2])
    r = cap(model, "delta", aircraft_class="IV", category="A", speed=speed)
    assert r.value("cap") == pytest.approx(omega**2 * G0 * t_theta2 / speed, rel=1e-8)


def test_neal_smith_geometry():
    """-90 deg closed-loop phase contour is x + x² + y² = 0; -3 dB on it <-> (-125.3°, -4.77 dB)."""
    rng = np.random.default_rng(1)
    loops = -rng.uniform(0.05, 3.0, 20) - 1j * rng.uniform(0.05, 3.0, 20)
    for loop in loops:
        scaled = pilot_gain(complex(loop)) * loop
        x, y = scaled.real, scaled.imag
        assert x + x**2 + y**2 == pytest.approx(0.0, abs=1e-12)
        assert np.angle(closed_loop(scaled), deg=True) == pytest.approx(-90.0, abs=1e-9)
    # on the circle, T = -j t (t > 0); |T| = -3 dB gives L = T / (1 - T)
    t = -1j * 10 ** (-3 / 20)
    point = t / (1 - t)
    assert np.angle(point, deg=True) == pytest.approx(-125.3, abs=0.05)
    assert 20 * np.log10(abs(point)) == pytest.approx(-4.77, abs=0.01)


def test_every_boundary_table_cites_its_source_and_says_whether_it_is_confirmed():
    files = data_files()
    assert {"short_period.yaml", "bandwidth.yaml", "lateral.yaml", "neal_smith.yaml"} <= set(files)
    for name in files:
        for t in tables(name):
            assert t.citation.strip() and t.source.strip(), (name, t.name)
            assert isinstance(t.confirmed, bool), (name, t.name)


def test_unconfirmed_boundaries_propagate_into_results():
    r = bandwidth(integrator(), "delta", "theta", delay=0.1)
    assert r.boundaries and not r.confirmed
    assert r.notes[0] == UNCONFIRMED and r.to_dict()["confirmed"] is False
    assert "AGARD-CP-333" in r.citation


def test_level_regions_rate_points():
    """Bandwidth category A: inside the Level 1 region, inside the closed Level 2 region,
    outside (Level 3: the table gives Levels 1 and 2 and says outside Level 2 is Level 3)."""
    t = table("bandwidth.yaml", "IV", "A", axis="pitch")
    assert t.rate_point(8.0, 0.03) == 1
    assert t.rate_point(3.0, 0.05) == 2
    assert t.rate_point(0.5, 0.05) == 3
    zeta = table("short_period.yaml", "III", "A", part="damping")
    assert zeta.rate({"zeta_sp": 0.01}) == WORSE  # below that table's own Level 3 minimum
