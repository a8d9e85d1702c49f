"""Known-truth wide-body lateral-directional model in seed 002's eqs 5–7 form.

Seed 002 (Theodore, Ivler, Tischler, Field, Neville & Ross, "System Identification of Large
Flexible Transport Aircraft", AIAA 2008-6894) identifies a wide-body transport in low-speed
cruise with the structure of its eqs 5–7: four rigid states (β′, p′, r′, φ′), a wing asymmetric
bending block (λ1) and a fuselage lateral bending block (λ2), no aeroelastic coupling terms
(the structure does not act back on the rigid body), and outputs that add the modal
contributions to the rigid ones. The paper does not print its numbers. :func:`wide_body_lateral`
builds a truth model of that form with numbers of our own, so that a simulated campaign can be
identified against a known answer:

- **Rigid body.** The lateral-directional dimensional derivatives of the catalog ``boeing-747``
  (Etkin & Reid's Boeing 747 coefficients, see that file's provenance) at a low-speed cruise
  condition (160 m/s true airspeed at 3000 m by default, M ≈ 0.49), obtained by
  ``build_system`` → ``trim(TrimCondition.level)`` → ``linearize`` → ``change_states`` to
  (β, p, r, φ) in body axes. With ``U0`` = V (so β = v/U0 is flexflight's β to first order)
  and ``W0`` = V sin α0, the starred derivatives of eq. 6 are read off the linear model:
  ``Y_v* = A[β, β]``, ``Y_p* = A[β, p] − W0/U0``, ``Y_r* = A[β, r] + 1`` (it holds the small
  kinematic remainder 1 − cos α0), ``L_β = A[p, β]``, … and the control columns from B.
  The ``(g/U0) cos θ0`` and ``tan θ0`` entries of eq. 6 then equal the linear model's.
- **Yaw damping (stated adjustment).** At that condition the bare catalog aircraft has
  ``11/(ζω) ≈ 124 s`` for the Dutch roll. Seed 002 §III reports "a minimum FFT window size of
  about 90 seconds" for its aircraft, so N_r is multiplied by the factor k (about 1.4, solved,
  not hand-set) that gives ``11/(ζ_dr ω_dr)`` = 90 s, yaw damper off. The factor and the
  resulting ζ_dr are part of the returned :class:`WideBodyModes`.
- **Flaperon.** The catalog aircraft has one aileron; seed 002's has aileron and flaperon. The
  flaperon is taken as an inboard surface with :data:`FLAPERON_FRACTION` of the aileron's
  Y, L, N derivatives (assumption: smaller moment arm, similar area).
- **Φ_φ1 = Φ_p1.** Eq. 7's φ = φ′ + Φ_φ1 λ1 and p = p′ + Φ_p1 λ̇1 are the same fuselage
  rotation: with φ̇′ = p′ + tan θ0 r′ kinematics hold for the totals only if Φ_φ1 = Φ_p1, so
  the structure has one parameter for both.
- **Structure.** Seed 002 Table 4 fixes the frequencies: ω_wb = 7.1 × (1/T_r) and
  ω_fb = 18 × ω_dr. The damping ratios, μ couplings and Φ mode-displacement coefficients are
  assumptions listed in :data:`STRUCTURAL_ASSUMPTIONS` with their reasons.

**Why the sign of Φ_p1 μ_wb-ail matters (Figs 4 and 14).** Near and below ω_wb the roll
response is ``p′/δ_ail ≈ L_ail/s`` and the modal part adds ``Φ_p1 s μ_wb-ail/(s² + 2ζω_wb s
+ ω_wb²)``, so ``p/δ_ail ≈ (L_ail/s)(1 + c s²/(s² + 2ζω_wb s + ω_wb²))`` with
``c = Φ_p1 μ_wb-ail/L_ail``. At s = jω < jω_wb the bracket is ``1 − cω²/(ω_wb² − ω²)``: it
raises the magnitude only if c < 0, and then its zero pair, at ``ω_wb/√(1 + c)``, lies above
the pole pair, so the phase falls through the resonance before the zero restores it (Fig. 4:
"increase the magnitude and decrease the phase"). Closing ``δ_ail = −k p`` with k L_ail > 0
(the sign that damps the roll) adds ``−k μ_wb-ail Φ_p1 η11`` to the η11 row: the modal
damping term becomes ``2ζω_wb + k Φ_p1 μ_wb-ail = 2ζω_wb + c k L_ail``, which falls with k
exactly when c < 0 (Fig. 14), and reaches 0 at ``k L_ail = −2ζω_wb/c`` (to first order; the
path through p′ and μ_wb-p is smaller by about ``L_ail μ_wb-p/(ω_wb μ_wb-ail)``). With c > 0
the same feedback would damp the mode and flexibility would lower |p/δ_ail|.

Seed 002's printed eq. 6 writes the rows of each structural block in the order (λ, λ̇)
(``η̇11 = η12`` in its fifth row) while eqs 5 and 7 name ``η11 = λ̇1``, ``η12 = λ1``
(``p = p′ + Φ_p1 η11``, ``Δa_z-wt = Φ_azwt1 λ̈1 = Φ_azwt1 η̇11``). Here eq. 5's names and
eq. 7's outputs are kept and eq. 6's entries placed accordingly: ``η̇12 = η11`` and
``η̇11 = −ω_wb² η12 − 2 ζ_wb ω_wb η11 + μ_wb-p p′ + μ_wb-δail δ_ail + μ_wb-δflp δ_flp``
(likewise for η21, η22).

**Side gust.** A gust velocity v_g [m/s] along body y moves the air, so the aerodynamic
sideslip is ``β_air = β′ − v_g/U0`` (flexflight's ``gust_v`` sign: air moving towards +y
gives a negative sideslip). Every aerodynamic term of the β column of F — ``Y_v*``, ``L_β``,
``N_β`` and ``μ_fb-β`` — therefore also multiplies ``−v_g/U0``: ``G[·, v_gust] = −F[·, β]/U0``
on those rows, while the kinematic terms stay with the inertial β′. This reproduces the
``gust_v`` column of the flexflight linearization. The β vane measures β_air:
``D[β, v_gust] = −1/U0``. The lateral accelerometer a_y (eq. 7) is written with the H1 (ẋ)
matrix: ``a_y = U0 β̇′ + U0 r′ − W0 p′ − g cos θ0 φ′ + Φ_ay2 λ̈2``.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import brentq

from flexflight.assembly.system import build_system
from flexflight.catalog import load
from flexflight.core.atmosphere import G0
from flexflight.errors import IdentificationError
from flexflight.identify.data.input_design import AmplitudeLimit
from flexflight.identify.frequency_domain.frequency_response import WINDOW_RULE_CONSTANT
from flexflight.identify.structures.linear_structure import (
    Entry,
    LinearStructure,
    Parameter,
    ParameterValues,
)
from flexflight.linearize import linearize
from flexflight.simulate.disturbances import Severity
from flexflight.studies.seed002.campaign import Actuator, CampaignSpec, ManeuverSpec, SensorNoise
from flexflight.trim import TrimCondition, trim

FloatArray = NDArray[np.float64]


WING_BENDING_RATIO = 7.1
"""ω_wb · T_r of seed 002 Table 4 [-]."""
FUSELAGE_BENDING_RATIO = 18.0
"""ω_fb / ω_dr of seed 002 Table 4 [-]."""
FLAPERON_FRACTION = 0.6
"""Flaperon Y, L, N derivatives as a fraction of the aileron's (assumption, see module text)."""

DERIVATIVE_UNITS = {
    "Y_v": "1/s",
    "Y_p": "-",
    "Y_r": "-",
    "L_beta": "1/s^2",
    "L_p": "1/s",
    "L_r": "1/s",
    "N_beta": "1/s^2",
    "N_p": "1/s",
    "N_r": "1/s",
    **{f"Y_{s}": "1/s" for s in ("ail", "flp", "rud")},
    **{f"{a}_{s}": "1/s^2" for a in ("L", "N") for s in ("ail", "flp", "rud")},
}
"""Units of the rigid derivatives of eq. 6 (Y starred: β̇ per unit state or input)."""

STATES = ("beta_rb", "p_rb", "r_rb", "phi_rb", "eta11", "eta12", "eta21", "eta22")
"""β′, p′, r′, φ′, η11 = λ̇1, η12 = λ1, η21 = λ̇2, η22 = λ2 (seed 002 eq. 5)."""
INPUTS = ("aileron", "flaperon", "rudder", "gust_v")
"""δ_ail, δ_flp, δ_rud [rad] (seed 002 eq. 5) and the side gust v_g [m/s]."""
OUTPUTS = ("beta", "p", "r", "phi", "ay", "daz_wt", "day_fs")
"""β, p, r, φ, a_y, Δa_z-wt, Δa_y-fs (seed 002 eq. 7)."""

UNITS = {
    "beta_rb": "rad",
    "p_rb": "rad/s",
    "r_rb": "rad/s",
    "phi_rb": "rad",
    "eta11": "m/s",
    "eta12": "m",
    "eta21": "m/s",
    "eta22": "m",
    "aileron": "rad",
    "flaperon": "rad",
    "rudder": "rad",
    "gust_v": "m/s",
    "beta": "rad",
    "p": "rad/s",
    "r": "rad/s",
    "phi": "rad",
    "ay": "m/s^2",
    "daz_wt": "m/s^2",
    "day_fs": "m/s^2",
}
"""Units of states, inputs and outputs. λ1 is the wing-tip differential deflection and λ2 the
fuselage lateral deflection at the aft differential accelerometer, both in m."""


@dataclass(frozen=True)
class StructuralAssumption:
    """One assumed structural parameter of the truth model.

    Parameters
    ----------
    name
        Parameter name in the structure.
    value
        Value [unit].
    unit
        Unit text.
    reason
        Why this value.
    """

    name: str
    value: float
    unit: str
    reason: str


STRUCTURAL_ASSUMPTIONS: tuple[StructuralAssumption, ...] = (
    StructuralAssumption(
        "zeta_wb", 0.03, "-", "wing bending: structural ~1-2 % plus aerodynamic damping"
    ),
    StructuralAssumption(
        "zeta_fb", 0.02, "-", "fuselage bending: little aerodynamic damping, structural ~2 %"
    ),
    StructuralAssumption(
        "mu_wb_p",
        85.0,
        "m/(s rad)",
        "roll rate loads the wings antisymmetrically like an aileron opposing the roll (roll "
        "damping L_p p against L_ail δ): μ_wb-p ≈ 0.7 μ_wb-ail L_p/L_ail = 0.7 × 27 × 4.47, "
        "the 0.7 because the roll-damping load is spread inboard of the aileron's; so in "
        "steady roll 70 % of the aileron's modal force is relieved",
    ),
    StructuralAssumption(
        "mu_wb_ail",
        27.0,
        "m/(s^2 rad)",
        "quasi-static tip differential deflection 0.5 m per rad of aileron (μ/ω_wb²)",
    ),
    StructuralAssumption(
        "mu_wb_flp",
        12.0,
        "m/(s^2 rad)",
        "inboard flaperon: smaller spanwise moment arm than the aileron",
    ),
    StructuralAssumption(
        "mu_fb_beta",
        8.0,
        "m/(s^2 rad)",
        "fin side force from sideslip bends the aft fuselage",
    ),
    StructuralAssumption(
        "mu_fb_r", -2.0, "m/(s rad)", "fin side force from yaw rate (fin damping)"
    ),
    StructuralAssumption(
        "mu_fb_rud",
        8.5,
        "m/(s^2 rad)",
        "quasi-static fuselage deflection 0.02 m per rad of rudder (μ/ω_fb²)",
    ),
    StructuralAssumption(
        "Phi_beta2", 0.01, "rad/m", "nose vane rotates with the local fuselage slope"
    ),
    StructuralAssumption(
        "Phi_p1",
        0.003,
        "rad/m",
        "fuselage (IRU) roll per m of tip differential deflection in the free-free "
        "antisymmetric mode, opposite to the tips (zero angular momentum), 18 % of the "
        "rigid-roll equivalent 1/b = 1/59.6 m: the fuselage is a small part of the roll "
        "inertia. Sign: Φ_p1 μ_wb-ail / L_ail = −0.41 < 0, so below ω_wb flexibility raises "
        "|p/δ_ail| and lowers its phase (seed 002 Fig. 4; +2.5 dB at 5 rad/s, resonance "
        "+17 dB over rigid) and roll-rate feedback takes damping from the mode (Fig. 14)",
    ),
    StructuralAssumption(
        "Phi_r2", 0.005, "rad/m", "IRU yaws with the local fuselage slope (peak ~2× rigid r/δ_rud)"
    ),
    StructuralAssumption(
        "Phi_ay2", 0.03, "-", "c.g. accelerometer near a node of the fuselage mode"
    ),
    StructuralAssumption(
        "Phi_azwt1", 1.0, "-", "λ1 is the wing-tip differential deflection itself"
    ),
    StructuralAssumption(
        "Phi_ayf2", 1.0, "-", "λ2 is the fore-minus-aft fuselage deflection itself"
    ),
)
"""Damping ratios, μ couplings and Φ coefficients of the truth (assumptions, not from the
paper: seed 002 identifies its values but does not print them)."""


@dataclass(frozen=True)
class WideBodyModes:
    """Modal figures of the truth model (seed 002 Table 4 analogue).

    Parameters
    ----------
    speed, altitude
        Flight condition: true airspeed U0 [m/s] and altitude [m].
    alpha
        Trim angle of attack α0 = θ0 [rad] (level flight).
    yaw_damping_scale
        Factor k on N_r of the catalog aircraft [-].
    zeta_dr, omega_dr
        Dutch roll damping ratio [-] and frequency [rad/s].
    roll_pole
        Roll mode 1/T_r [1/s].
    spiral_pole
        Spiral mode 1/T_s [1/s] (positive: stable).
    omega_wb, zeta_wb
        Wing asymmetric bending frequency [rad/s] and damping [-].
    omega_fb, zeta_fb
        Fuselage lateral bending frequency [rad/s] and damping [-].
    window_rule
        ``11/(ζ_dr ω_dr)`` [s] (seed 002 eq. 2).
    """

    speed: float
    altitude: float
    alpha: float
    yaw_damping_scale: float
    zeta_dr: float
    omega_dr: float
    roll_pole: float
    spiral_pole: float
    omega_wb: float
    zeta_wb: float
    omega_fb: float
    zeta_fb: float
    window_rule: float

    def table(self) -> list[tuple[str, str, str]]:
        """Rows (mode, damping, frequency) as text, in seed 002 Table 4's order."""
        return [
            ("Spiral", "--", f"1/T_s = {self.spiral_pole:.4f} 1/s"),
            ("Dutch roll", f"{self.zeta_dr:.4f}", f"{self.omega_dr:.4f} rad/s"),
            ("Roll", "--", f"1/T_r = {self.roll_pole:.4f} 1/s"),
            (
                "Wing asymmetric bending",
                f"{self.zeta_wb:.3f}",
                f"{self.omega_wb:.3f} rad/s (ω·T_r = {self.omega_wb / self.roll_pole:.2f})",
            ),
            (
                "Fuselage lateral bending",
                f"{self.zeta_fb:.3f}",
                f"{self.omega_fb:.3f} rad/s (ω/ω_dr = {self.omega_fb / self.omega_dr:.2f})",
            ),
        ]


@dataclass(frozen=True)
class RigidLateral:
    """Dimensional lateral derivatives of the catalog aircraft at one condition (body axes).

    Parameters
    ----------
    speed
        U0 = V [m/s].
    alpha
        α0 = θ0 [rad].
    derivatives
        Name → value: ``Y_v`` … ``N_r`` [1/s] (Y starred, per rad of β), ``Y_ail`` … ``N_rud``
        [1/s² per rad; Y per s], for aileron, flaperon and rudder.
    """

    speed: float
    alpha: float
    derivatives: dict[str, float]


def rigid_lateral(speed: float, altitude: float) -> RigidLateral:
    """Lateral-directional derivatives of ``boeing-747`` by trim and linearization.

    Parameters
    ----------
    speed
        True airspeed [m/s].
    altitude
        Altitude [m].

    Returns
    -------
    RigidLateral
        Starred derivatives of seed 002 eq. 6 (see the module text), flaperon by
        :data:`FLAPERON_FRACTION`.
    """
    system = build_system(load("boeing-747"))
    point = trim(system, TrimCondition.level(speed=speed, altitude=altitude))
    model = (
        linearize(system, point)
        .change_states(["beta", "p", "r", "phi"])
        .select(inputs=["aileron", "rudder"])
    )
    alpha = float(point.variables["alpha"])
    a, b = model.A, model.B
    values = {
        "Y_v": a[0, 0],
        "Y_p": a[0, 1] - np.sin(alpha),
        "Y_r": a[0, 2] + 1.0,
        "L_beta": a[1, 0],
        "L_p": a[1, 1],
        "L_r": a[1, 2],
        "N_beta": a[2, 0],
        "N_p": a[2, 1],
        "N_r": a[2, 2],
    }
    for axis, row in (("Y", 0), ("L", 1), ("N", 2)):
        values[f"{axis}_ail"] = b[row, 0]
        values[f"{axis}_flp"] = FLAPERON_FRACTION * b[row, 0]
        values[f"{axis}_rud"] = b[row, 1]
    return RigidLateral(speed, alpha, {k: float(v) for k, v in values.items()})


def _rigid_matrix(rigid: RigidLateral, yaw_damping_scale: float) -> FloatArray:
    """Eq. 6's rigid 4×4 block with N_r scaled by ``yaw_damping_scale``."""
    d, u0 = rigid.derivatives, rigid.speed
    theta = rigid.alpha
    return np.array(
        [
            [d["Y_v"], d["Y_p"] + np.sin(theta), d["Y_r"] - 1.0, G0 * np.cos(theta) / u0],
            [d["L_beta"], d["L_p"], d["L_r"], 0.0],
            [d["N_beta"], d["N_p"], yaw_damping_scale * d["N_r"], 0.0],
            [0.0, 1.0, np.tan(theta), 0.0],
        ]
    )


def _rigid_modes(matrix: FloatArray) -> tuple[float, float, float, float]:
    """(ζ_dr, ω_dr, 1/T_r, 1/T_s) of a rigid lateral block."""
    eigenvalues = np.linalg.eigvals(matrix)
    pair = eigenvalues[eigenvalues.imag > 0]
    real = np.sort(-eigenvalues[np.abs(eigenvalues.imag) == 0].real)
    if pair.size != 1 or real.size != 2:
        raise IdentificationError(
            f"rigid lateral block has eigenvalues {eigenvalues}; expected one Dutch-roll pair "
            "and two real roots (spiral, roll)"
        )
    omega = float(abs(pair[0]))
    return float(-pair[0].real / omega), omega, float(real[1]), float(real[0])


def _yaw_damping_scale(rigid: RigidLateral, window_rule: float) -> float:
    """k on N_r such that 11/(ζ_dr ω_dr) = ``window_rule`` [s]."""

    def mismatch(k: float) -> float:
        zeta, omega, _, _ = _rigid_modes(_rigid_matrix(rigid, k))
        return WINDOW_RULE_CONSTANT / (zeta * omega) - window_rule

    low, high = 0.3, 4.0
    if mismatch(low) * mismatch(high) > 0:
        raise IdentificationError(
            f"window_rule = {window_rule} s cannot be reached by scaling N_r within "
            f"[{low}, {high}]; expected a value between {mismatch(high) + window_rule:.4g} and "
            f"{mismatch(low) + window_rule:.4g} s at this condition"
        )
    return float(brentq(mismatch, low, high, xtol=1e-12))


def _constant(value: float) -> Callable[[ParameterValues], float]:
    def entry(_: ParameterValues) -> float:
        return value

    return entry


def wide_body_lateral(
    speed: float = 160.0, altitude: float = 3000.0, window_rule: float | None = 90.0
) -> tuple[LinearStructure, WideBodyModes]:
    """The truth model of the simulated seed 002 campaign and its modal figures.

    Parameters
    ----------
    speed
        True airspeed U0 [m/s] of the low-speed cruise condition.
    altitude
        Altitude [m].
    window_rule
        Target ``11/(ζ_dr ω_dr)`` [s] reached by scaling N_r (seed 002 §III: about 90 s);
        ``None`` keeps the catalog N_r (k = 1).

    Returns
    -------
    tuple
        The :class:`LinearStructure` of seed 002 eqs 5–7 (all parameters free, nominal values
        the truth) and its :class:`WideBodyModes`.
    """
    if speed <= 0:
        raise IdentificationError(f"speed = {speed!r} m/s; expected > 0")
    rigid = rigid_lateral(speed, altitude)
    scale = 1.0 if window_rule is None else _yaw_damping_scale(rigid, window_rule)
    zeta_dr, omega_dr, roll_pole, spiral_pole = _rigid_modes(_rigid_matrix(rigid, scale))
    assumed = {a.name: a for a in STRUCTURAL_ASSUMPTIONS}
    omega_wb = WING_BENDING_RATIO * roll_pole
    omega_fb = FUSELAGE_BENDING_RATIO * omega_dr

    derivatives = dict(rigid.derivatives)
    derivatives["N_r"] *= scale
    parameters = [
        Parameter(name, value, DERIVATIVE_UNITS[name], description="seed 002 eq. 6")
        for name, value in derivatives.items()
    ]
    parameters += [
        Parameter("omega_wb", omega_wb, "rad/s", description="wing asymmetric bending frequency"),
        Parameter("omega_fb", omega_fb, "rad/s", description="fuselage lateral bending frequency"),
    ]
    parameters += [
        Parameter(a.name, a.value, a.unit, description=a.reason) for a in assumed.values()
    ]

    u0 = speed
    w0 = speed * np.sin(rigid.alpha)
    theta0 = rigid.alpha
    g_cos = G0 * np.cos(theta0)

    def entry_yp(p: ParameterValues) -> FloatArray:
        return np.asarray(p["Y_p"] + w0 / u0, dtype=np.float64)

    def entry_yr(p: ParameterValues) -> FloatArray:
        return p["Y_r"] - 1.0

    def roll_slope(p: ParameterValues) -> FloatArray:
        return p["Phi_p1"]

    def stiffness(mode: str) -> Callable[[ParameterValues], FloatArray]:
        def entry(p: ParameterValues) -> FloatArray:
            return -(p[f"omega_{mode}"] ** 2)

        return entry

    def damping(mode: str) -> Callable[[ParameterValues], FloatArray]:
        def entry(p: ParameterValues) -> FloatArray:
            return -2.0 * p[f"zeta_{mode}"] * p[f"omega_{mode}"]

        return entry

    def gust(name: str) -> Callable[[ParameterValues], FloatArray]:
        def entry(p: ParameterValues) -> FloatArray:
            return -p[name] / u0

        return entry

    f: dict[tuple[str, str], Entry] = {
        ("beta_rb", "beta_rb"): "Y_v",
        ("beta_rb", "p_rb"): entry_yp,
        ("beta_rb", "r_rb"): entry_yr,
        ("beta_rb", "phi_rb"): _constant(g_cos / u0),
        ("phi_rb", "p_rb"): 1.0,
        ("phi_rb", "r_rb"): float(np.tan(theta0)),
        ("eta12", "eta11"): 1.0,
        ("eta11", "eta12"): stiffness("wb"),
        ("eta11", "eta11"): damping("wb"),
        ("eta11", "p_rb"): "mu_wb_p",
        ("eta22", "eta21"): 1.0,
        ("eta21", "eta22"): stiffness("fb"),
        ("eta21", "eta21"): damping("fb"),
        ("eta21", "beta_rb"): "mu_fb_beta",
        ("eta21", "r_rb"): "mu_fb_r",
    }
    for axis, row in (("L", "p_rb"), ("N", "r_rb")):
        for column, state in (("beta", "beta_rb"), ("p", "p_rb"), ("r", "r_rb")):
            f[(row, state)] = f"{axis}_{column}"
    g: dict[tuple[str, str], Entry] = {
        ("eta11", "aileron"): "mu_wb_ail",
        ("eta11", "flaperon"): "mu_wb_flp",
        ("eta21", "rudder"): "mu_fb_rud",
        ("beta_rb", "gust_v"): gust("Y_v"),
        ("p_rb", "gust_v"): gust("L_beta"),
        ("r_rb", "gust_v"): gust("N_beta"),
        ("eta21", "gust_v"): gust("mu_fb_beta"),
    }
    for axis, row in (("Y", "beta_rb"), ("L", "p_rb"), ("N", "r_rb")):
        for surface, short in (("aileron", "ail"), ("flaperon", "flp"), ("rudder", "rud")):
            g[(row, surface)] = f"{axis}_{short}"
    h0: dict[tuple[str, str], Entry] = {
        ("beta", "beta_rb"): 1.0,
        ("beta", "eta22"): "Phi_beta2",
        ("p", "p_rb"): 1.0,
        ("p", "eta11"): "Phi_p1",
        ("r", "r_rb"): 1.0,
        ("r", "eta21"): "Phi_r2",
        ("phi", "phi_rb"): 1.0,
        ("phi", "eta12"): roll_slope,
        ("ay", "r_rb"): u0,
        ("ay", "p_rb"): -w0,
        ("ay", "phi_rb"): -g_cos,
    }
    h1: dict[tuple[str, str], Entry] = {
        ("ay", "beta_rb"): u0,
        ("ay", "eta21"): "Phi_ay2",
        ("daz_wt", "eta11"): "Phi_azwt1",
        ("day_fs", "eta21"): "Phi_ayf2",
    }
    d: dict[tuple[str, str], Entry] = {("beta", "gust_v"): -1.0 / u0}
    structure = LinearStructure(
        states=STATES,
        inputs=INPUTS,
        outputs=OUTPUTS,
        parameters=tuple(parameters),
        F=f,
        G=g,
        H0=h0,
        H1=h1,
        D=d,
        units=UNITS,
    )
    modes = WideBodyModes(
        speed=speed,
        altitude=altitude,
        alpha=rigid.alpha,
        yaw_damping_scale=scale,
        zeta_dr=zeta_dr,
        omega_dr=omega_dr,
        roll_pole=roll_pole,
        spiral_pole=spiral_pole,
        omega_wb=omega_wb,
        zeta_wb=assumed["zeta_wb"].value,
        omega_fb=omega_fb,
        zeta_fb=assumed["zeta_fb"].value,
        window_rule=WINDOW_RULE_CONSTANT / (zeta_dr * omega_dr),
    )
    return structure, modes


WHEEL_GEARING = 0.22
"""Aileron and flaperon command per wheel angle [rad/rad]: ±90° of wheel to ±20° of surface
(the catalog's aileron limit); both surfaces are geared alike (assumption)."""
PEDAL_GEARING = 4.4
"""Rudder command per pedal travel [rad/m]: ±0.1 m of pedal to ±25° of rudder (the catalog's
rudder limit; assumption)."""
SAMPLE_INTERVAL = 0.05
"""Δt of the simulated records [s] (20 Hz: Nyquist 63 rad/s, three times ω_fb)."""


def load_limits(modes: WideBodyModes) -> dict[str, tuple[tuple[float, ...], tuple[float, ...]]]:
    """Seed 002 §II.A load limits ``A_max(ω)`` as tables (ω [rad/s], A [rad]) per surface.

    The limits fall with frequency and dip near the lightly damped modes that the surface
    excites most; the levels are assumptions of the simulated test plan. Roll surfaces: 10°
    (half the 20° travel) at the lowest frequencies, where the bank excursion of a 0.3-rad/s
    sweep stays near 6°; 8° at the Dutch roll, which the roll surfaces excite only through
    the roll–sideslip coupling (no dip: the former 4–6° there left p/δ_ail incoherent under
    light turbulence from 1 to 5 rad/s); near the wing bending the limit keeps the modal
    deflection λ1 ≈ |μ_wb-δail/(ω_wb² − ω² + 2jζω_wb ω)| A near the 0.09 m (tip differential
    acceleration about 0.45 g) that 0.6° gives at resonance, within about 25 % between the
    table points: 5° at 0.7 ω_wb, 3° at 0.85 ω_wb. Rudder: Dutch roll and fuselage bending
    dips.
    """
    deg = np.pi / 180.0
    dr, wb, fb = modes.omega_dr, modes.omega_wb, modes.omega_fb
    roll = (
        (0.05, dr, 0.7 * wb, 0.85 * wb, wb, 1.3 * wb, 40.0),
        tuple(deg * a for a in (10.0, 8.0, 5.0, 3.0, 0.6, 1.0, 1.0)),
    )
    rudder = (
        (0.05, 0.7 * dr, dr, 1.4 * dr, 5.0, 0.75 * fb, fb, 1.3 * fb, 40.0),
        tuple(deg * a for a in (6.0, 4.0, 2.5, 3.0, 2.0, 1.2, 0.6, 1.0, 1.0)),
    )
    return {"aileron": roll, "flaperon": roll, "rudder": rudder}


def seed002_maneuvers() -> tuple[ManeuverSpec, ...]:
    """Seed 002 Table 1, in its order: 18 maneuvers.

    Manual sweeps cover 0.05–2 Hz (seed 002 §II: "nominally about 0.05 to 2.0 Hz") in 180 s
    after two long-period cycles; automated sweeps start higher (0.5 rad/s) and run to 12 rad/s
    (roll surfaces: past ω_wb) or 30 rad/s (rudder: past ω_fb) in 160 s. Doublets: one
    positive, one negative (seed 002 §II), 3 s (wheel) and 2.5 s (pedal) half-widths, 40 s of
    free response. Every sweep record is longer than the 140 s of seed 002's longest window.
    """
    low, high = 2.0 * np.pi * 0.05, 2.0 * np.pi * 2.0
    out: list[ManeuverSpec] = []

    def add(prefix: str, count: int, **kwargs: Any) -> None:
        out.extend(ManeuverSpec(name=f"{prefix}_{k + 1}", **kwargs) for k in range(count))

    add(
        "manual_wheel_sweep",
        3,
        control="wheel",
        kind="piloted_sweep",
        duration=180.0,
        f_start=low,
        f_end=high,
    )
    add(
        "automated_wheel_sweep",
        2,
        control="wheel",
        kind="automated_sweep",
        duration=160.0,
        f_start=0.5,
        f_end=12.0,
    )
    add(
        "automated_aileron_sweep",
        2,
        control="aileron",
        kind="automated_sweep",
        duration=160.0,
        f_start=0.5,
        f_end=12.0,
    )
    add(
        "automated_flaperon_sweep",
        2,
        control="flaperon",
        kind="automated_sweep",
        duration=160.0,
        f_start=0.5,
        f_end=12.0,
    )
    for k, sign in enumerate((1.0, -1.0)):
        out.append(
            ManeuverSpec(
                f"manual_wheel_doublet_{k + 1}",
                "wheel",
                "doublet",
                10.0,
                width=3.0,
                sign=sign,
                settle=40.0,
                piloted=True,
            )
        )
    add(
        "manual_pedal_sweep",
        3,
        control="pedal",
        kind="piloted_sweep",
        duration=180.0,
        f_start=low,
        f_end=high,
    )
    add(
        "automated_rudder_sweep",
        2,
        control="rudder",
        kind="automated_sweep",
        duration=160.0,
        f_start=0.5,
        f_end=30.0,
    )
    for k, sign in enumerate((1.0, -1.0)):
        out.append(
            ManeuverSpec(
                f"manual_pedal_doublet_{k + 1}",
                "pedal",
                "doublet",
                10.0,
                width=2.5,
                sign=sign,
                settle=40.0,
                piloted=True,
            )
        )
    return tuple(out)


SEED002_NOISE = {
    "beta": SensorNoise(0.0005, 0.001),
    "p": SensorNoise(0.000175, 0.00002),
    "r": SensorNoise(0.000175, -0.00002),
    "phi": SensorNoise(0.000175),
    "ay": SensorNoise(0.02, 0.01),
    "daz_wt": SensorNoise(0.05),
    "day_fs": SensorNoise(0.05),
    "aileron": SensorNoise(0.0002),
    "flaperon": SensorNoise(0.0002),
    "rudder": SensorNoise(0.0002),
}
"""Sensor errors (assumptions). Body rates and roll attitude from a transport IRU/ADIRU
(ring-laser gyros): their random walk (of order 0.001–0.003 °/√h for navigation-grade gyros)
is negligible at 20 Hz, so what is left is the resolution of the recorded words and airframe
vibration at the mounting, taken as 0.01 °/s on p, r and 0.01° on φ, white; rate biases of
0.001 °/s (a gyro bias of a few °/h; they do not affect the frequency responses). Vane β
0.03° with a 0.06° bias (local flow, vane resolution), 0.02 m/s² on a_y, 0.05 m/s² on the
differential accelerometers, 0.01° on the surface position transducers."""


def seed002_campaign(
    modes: WideBodyModes,
    maneuvers: Sequence[str] | None = None,
    turbulence: Severity | None = "light",
) -> CampaignSpec:
    """Seed 002's test matrix (Table 1) and instrumentation (Table 2) for the truth model.

    Parameters
    ----------
    modes
        Modal figures of the truth (they set the load-limit dips).
    maneuvers
        Names to keep from :func:`seed002_maneuvers` (``None``: all 18).
    turbulence
        Dryden severity of the side gust, or ``None``.

    Returns
    -------
    CampaignSpec
        Wheel geared to aileron and flaperon (:data:`WHEEL_GEARING`), pedal to rudder
        (:data:`PEDAL_GEARING`); actuators of 25 rad/s bandwidth and 40°/s rate limit (the
        catalog's rate limit); off-axis corrections of 0.02 rad wheel and 0.002 m pedal on
        the other axis's manual sweeps; :data:`SEED002_NOISE`.
    """
    chosen = seed002_maneuvers()
    if maneuvers is not None:
        known = {m.name for m in chosen}
        unknown = sorted(set(maneuvers) - known)
        if unknown:
            raise IdentificationError(
                f"maneuvers {unknown} are not in seed 002's test matrix {sorted(known)}"
            )
        chosen = tuple(m for m in chosen if m.name in set(maneuvers))
    surfaces = load_limits(modes)
    limits: dict[str, AmplitudeLimit] = dict(surfaces)
    wheel_w, wheel_a = surfaces["aileron"]
    pedal_w, pedal_a = surfaces["rudder"]
    limits["wheel"] = (wheel_w, tuple(a / WHEEL_GEARING for a in wheel_a))
    limits["pedal"] = (pedal_w, tuple(a / PEDAL_GEARING for a in pedal_a))
    actuator = Actuator(bandwidth=25.0, rate_limit=np.radians(40.0))
    return CampaignSpec(
        maneuvers=chosen,
        sample_interval=SAMPLE_INTERVAL,
        speed=modes.speed,
        altitude=modes.altitude,
        actuators={"aileron": actuator, "flaperon": actuator, "rudder": actuator},
        gearing={
            "wheel": {"aileron": WHEEL_GEARING, "flaperon": WHEEL_GEARING},
            "pedal": {"rudder": PEDAL_GEARING},
        },
        control_units={"wheel": "rad", "pedal": "m"},
        limits=limits,
        noise=SEED002_NOISE,
        turbulence=turbulence,
        gust_input="gust_v",
        off_axis={"wheel": 0.02, "pedal": 0.002},
    )
