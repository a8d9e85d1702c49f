"""Unit tests of the seed 002 truth model (studies/seed002/lateral_model.py)."""

from __future__ import annotations

import numpy as np
import pytest

import flexflight as ff
from flexflight import catalog
from flexflight.analysis.stability.root_locus import root_locus
from flexflight.errors import IdentificationError
from flexflight.studies.seed002.lateral_model import wide_body_lateral


@pytest.fixture(scope="module")
def truth():  # type: ignore[no-untyped-def]
    return wide_body_lateral()


def test_table4_ratios_and_window_rule(truth) -> None:  # type: ignore[no-untyped-def]
    """Seed 002 Table 4: ω_wb T_r = 7.1, ω_fb/ω_dr = 18; §III: 11/(ζω) = 90 s."""
    _, modes = truth
    assert modes.omega_wb / modes.roll_pole == pytest.approx(7.1, rel=1e-12)
    assert modes.omega_fb / modes.omega_dr == pytest.approx(18.0, rel=1e-12)
    assert 11.0 / (modes.zeta_dr * modes.omega_dr) == pytest.approx(90.0, rel=1e-9)
    assert modes.window_rule == pytest.approx(90.0, rel=1e-9)
    assert len(modes.table()) == 5


def test_eigenvalues_are_rigid_plus_structural(truth) -> None:  # type: ignore[no-untyped-def]
    """No aeroelastic coupling terms: the poles are the rigid ones and the two modal pairs."""
    structure, modes = truth
    poles = np.linalg.eigvals(structure.linear_model().A)
    expected = [
        -modes.spiral_pole,
        -modes.roll_pole,
        *(
            -z * w + 1j * s * w * np.sqrt(1 - z * z)
            for z, w in (
                (modes.zeta_dr, modes.omega_dr),
                (modes.zeta_wb, modes.omega_wb),
                (modes.zeta_fb, modes.omega_fb),
            )
            for s in (1, -1)
        ),
    ]
    for pole in expected:
        assert np.min(np.abs(poles - pole)) < 1e-9 * max(1.0, abs(pole))


def test_rigid_block_is_the_catalog_linearization() -> None:
    """With N_r unscaled, the rigid block and gust column equal flexflight's linear model."""
    structure, modes = wide_body_lateral(window_rule=None)
    assert modes.yaw_damping_scale == 1.0
    system = ff.build_system(catalog.load("boeing-747"))
    point = ff.trim(system, ff.TrimCondition.level(speed=160.0, altitude=3000.0))
    lat = (
        ff.linearize(system, point)
        .change_states(["beta", "p", "r", "phi"])
        .select(inputs=["aileron", "rudder", "gust_v"])
    )
    model = structure.linear_model()
    rigid = [structure.states.index(s) for s in ("beta_rb", "p_rb", "r_rb", "phi_rb")]
    np.testing.assert_allclose(model.A[np.ix_(rigid, rigid)], lat.A, atol=1e-12)
    columns = [structure.inputs.index(s) for s in ("aileron", "rudder", "gust_v")]
    np.testing.assert_allclose(model.B[np.ix_(rigid, columns)], lat.B, atol=1e-12)


def test_wing_tip_acceleration_closed_form(truth) -> None:  # type: ignore[no-untyped-def]
    """Δa_z-wt/δ_ail = Φ s² (μ_ail + μ_p p′/δ_ail) / (s² + 2ζωs + ω²) (eqs 6-7)."""
    structure, _ = truth
    p = {q.name: q.value for q in structure.parameters}
    omega = np.array([0.5, 3.0, 7.4, 20.0])
    response = structure.frequency_response(None, omega)[0]
    rigid = structure.with_values({n: 0.0 for n in p if n.startswith("Phi")})
    p_rigid = rigid.frequency_response(None, omega)[0][1, 0]
    s = 1j * omega
    modal = s**2 + 2 * p["zeta_wb"] * p["omega_wb"] * s + p["omega_wb"] ** 2
    expected = p["Phi_azwt1"] * s**2 * (p["mu_wb_ail"] + p["mu_wb_p"] * p_rigid) / modal
    np.testing.assert_allclose(response[structure.outputs.index("daz_wt"), 0], expected, rtol=1e-10)


def test_lateral_acceleration_uses_state_derivative(truth) -> None:  # type: ignore[no-untyped-def]
    """a_y = U0 β̇′ + U0 r′ − W0 p′ − g cos θ0 φ′ + Φ_ay2 λ̈2 (eq. 7, H1 row)."""
    structure, modes = truth
    mats = structure.matrices()
    row = structure.outputs.index("ay")
    assert mats.H1[0, row, 0] == pytest.approx(modes.speed)
    assert mats.H0[0, row, 2] == pytest.approx(modes.speed)
    assert mats.H0[0, row, 3] == pytest.approx(-9.80665 * np.cos(modes.alpha))


def test_unreachable_window_rule_is_refused() -> None:
    with pytest.raises(IdentificationError, match="window_rule"):
        wide_body_lateral(window_rule=1.0)


def _roll_rate_response(structure, omega):  # type: ignore[no-untyped-def]
    """p/δ_ail of the structure and of its rigid part (Φ_p1 = 0) at ``omega`` [rad/s]."""
    flexible = structure.frequency_response(None, omega)[0]
    rigid = structure.with_values({"Phi_p1": 0.0}).frequency_response(None, omega)[0]
    row, column = structure.outputs.index("p"), structure.inputs.index("aileron")
    return flexible[row, column], rigid[row, column]


def test_wing_bending_raises_magnitude_and_lowers_phase_of_p(truth) -> None:  # type: ignore[no-untyped-def]
    """Seed 002 Fig. 4: flexibility increases |p/δ_ail| and decreases its phase vs rigid.

    Checked from 2 rad/s up to ω_wb, where the module text's bracket
    1 − cω²/(ω_wb² − ω²), c = Φ_p1 μ_wb-ail/L_ail < 0, exceeds 1; the resonance peak is
    1/(2ζ) |c| ≈ 7 (17 dB) over the rigid response (regression of the assumed Φ_p1: ≥ 12 dB).
    """
    structure, modes = truth
    omega = np.linspace(2.0, modes.omega_wb, 40)
    flexible, rigid = _roll_rate_response(structure, omega)
    ratio = flexible / rigid
    assert np.all(np.abs(ratio) > 1.0)
    assert np.all(np.angle(ratio) < 0.0)
    assert 20.0 * np.log10(abs(ratio[-1])) > 12.0
    p = {q.name: q.value for q in structure.parameters}
    assert p["Phi_p1"] * p["mu_wb_ail"] / p["L_ail"] < 0.0


def test_roll_rate_feedback_destabilizes_wing_bending(truth) -> None:  # type: ignore[no-untyped-def]
    """Seed 002 Fig. 14: δ_ail = −k p (k L_ail > 0, roll damped) lowers ζ_wb as k grows.

    First order (module text): 2ζω_wb + k Φ_p1 μ_wb-ail, so the crossing gain is
    k = −2ζω_wb/(Φ_p1 μ_wb-ail); the μ_wb-p path shifts it by about L_ail μ_wb-p/(ω_wb μ_wb-ail)
    ≈ 8 %, hence the 10 % tolerance.
    """
    structure, modes = truth
    p = {q.name: q.value for q in structure.parameters}
    gains = np.sign(p["L_ail"]) * np.linspace(0.0, 8.0, 401)
    locus = root_locus(structure.linear_model(), "p", "aileron", gains)
    wing = locus.branches[:, locus.branch_from(complex(-0.03 * modes.omega_wb, modes.omega_wb))]
    roll = locus.branches[:, locus.branch_from(complex(-modes.roll_pole, 0.0))]
    zeta = -wing.real / np.abs(wing)
    assert np.all(np.diff(zeta) < 0.0)
    assert np.all(np.diff(roll.real) < 0.0)
    crossing = next(c for c in locus.crossings() if c.eigenvalue.imag > 0)
    first_order = -2.0 * p["zeta_wb"] * p["omega_wb"] / (p["Phi_p1"] * p["mu_wb_ail"])
    assert abs(crossing.gain) == pytest.approx(abs(first_order), rel=0.1)
