"""Aeroelastic models of clamped wings from strip theory: quasi-steady system
matrices, Theodorsen's harmonic aerodynamics and a finite-state (indicial lag) model.

The structure is a :class:`~flexflight.model.modal_basis.ModalBasis` of the
clamped wing, M η̈ + D η̇ + K η = Q with M = diag(M_i), D = diag(2 ζ_i ω_i M_i)
and K = diag(M_i ω_i²); the surfaces and the strips are those of
:mod:`flexflight.compose.strip`. There are no rigid-body degrees of freedom:
these models are for wind-tunnel (clamped) wings; a free aircraft goes
through :func:`~flexflight.compose.strip.strip_coefficients` and the mean-axis
assembly.

Section aerodynamics (Theodorsen 1935, NACA Report 496; in the notation of
Bisplinghoff, Ashley & Halfman, *Aeroelasticity*, 1955, ch. 5): semichord
b = c/2, reference line a·b aft of mid-chord with a = e/b − 1/2 (the
aerodynamic centre is taken at the quarter chord, e ahead of the reference
line), plunge h down (h_i = −n·d_i), twist α nose up (θ_i·t), lift L along
the normal and moment M about the reference line, nose up::

    L = π ρ b² (ḧ + V α̇ − b a α̈) + a_l ρ V b C(k) w
    M = π ρ b² (b a ḧ − V b (1/2 − a) α̇ − b² (1/8 + a²) α̈) + e a_l ρ V b C(k) w
    w = ḣ + V α + b (1/2 − a) α̇      (normal velocity at the 3/4-chord point)

with the section lift slope a_l (2π for the thin airfoil) on the circulatory
part and k = ω b / V per strip. The quasi-steady model is the circulatory
part with C = 1 (:mod:`flexflight.compose.strip`); the finite-state model
replaces C(k) by an exponential approximation of Wagner's indicial function,
φ(s) ≈ 1 − Σ A_j e^{−β_j s}, s = V t / b, with two lag states per strip and
lag term (ẋ_j = −β_j V/b x_j + w); its lift deficiency is
C(k) ≈ 1 − Σ A_j i k / (i k + β_j), and in steady flow it equals the
quasi-steady model.

State-space results are plain matrices with named states
(:class:`FiniteStateModel`, :meth:`ClampedWingMatrices.state_matrix`): the
linear-model type lives in a higher layer.

This module builds the models only; their flutter and divergence analyses (the
p-k method on :func:`harmonic_force_matrix`, onsets of the state-space models)
are in :mod:`flexflight.analysis.stability.clamped_wing`. The names that moved
there (``pk_analysis``, ``PKOptions``, ``PKResult``, ``state_space_onsets``,
``Onset``, ``NEUTRAL_DAMPING``) still import from here for one release, with a
:class:`DeprecationWarning`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import scipy.special
from numpy.typing import ArrayLike, NDArray

from flexflight.compose.strip import (
    DEFAULT_QUADRATURE,
    Quadrature,
    QuasiSteadyTheory,
    StripPoints,
    section_loads,
    strip_points,
)
from flexflight.errors import ModelError
from flexflight.model.lifting_surface import LiftingSurface
from flexflight.model.modal_basis import ModalBasis

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]


def theodorsen(k: ArrayLike) -> ComplexArray:
    """Theodorsen's lift-deficiency function C(k) = F + iG.

    C(k) = H₁⁽²⁾(k) / (H₁⁽²⁾(k) + i H₀⁽²⁾(k)) with Hankel functions of the
    second kind (Theodorsen 1935); C(0) = 1, C(k → ∞) = 1/2.

    Parameters
    ----------
    k
        Reduced frequency ω b / V [-], ``>= 0``.

    Returns
    -------
    ndarray of complex
        C(k), the shape of ``k``.
    """
    k = np.asarray(k, dtype=float)
    if np.any(k < 0.0) or not np.all(np.isfinite(k)):
        raise ModelError("theodorsen: reduced frequencies must be finite and >= 0")
    positive = np.where(k > 0.0, k, 1.0)
    h1 = scipy.special.hankel2(1, positive)
    h0 = scipy.special.hankel2(0, positive)
    result: ComplexArray = np.where(k > 0.0, h1 / (h1 + 1j * h0), 1.0 + 0.0j)
    return result


@dataclass(frozen=True)
class IndicialApproximation:
    """Exponential approximation φ(s) ≈ 1 − Σ A_j e^{−β_j s} of Wagner's function.

    Parameters
    ----------
    amplitudes
        A_j [-].
    exponents
        β_j [-] per semichord travelled (s = V t / b).
    source
        Citation of the coefficients.
    """

    amplitudes: tuple[float, ...]
    exponents: tuple[float, ...]
    source: str

    def __post_init__(self) -> None:
        if len(self.amplitudes) != len(self.exponents) or not self.amplitudes:
            raise ModelError("IndicialApproximation: one exponent per amplitude")
        if any(b <= 0.0 for b in self.exponents) or not 0.0 < sum(self.amplitudes) < 1.0:
            raise ModelError("IndicialApproximation: exponents > 0 and 0 < ΣA < 1 required")

    def lift_deficiency(self, k: ArrayLike) -> ComplexArray:
        """The approximation's C(k) = 1 − Σ A_j i k / (i k + β_j)."""
        ik = 1j * np.asarray(k, dtype=float)
        result: ComplexArray = np.ones_like(ik)
        for a, b in zip(self.amplitudes, self.exponents, strict=True):
            result -= a * ik / (ik + b)
        return result


JONES_WAGNER = IndicialApproximation(
    amplitudes=(0.165, 0.335),
    exponents=(0.0455, 0.3),
    source=(
        "R. T. Jones, Operational treatment of the nonuniform-lift theory in airplane "
        "dynamics, NACA Report 667 (1938); quoted as φ(s) ≈ 1 − 0.165 e^{−0.0455 s} "
        "− 0.335 e^{−0.3 s} by Bisplinghoff, Ashley & Halfman, Aeroelasticity (1955)"
    ),
)
"""R. T. Jones' two-lag approximation of Wagner's function."""


def structural_matrices(basis: ModalBasis) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Structural M [kg m^2], D [kg m^2/s] and K [N m] of ``basis`` (η dimensionless).

    M = diag(M_i), D = diag(2 ζ_i ω_i M_i), K = diag(M_i ω_i²).
    """
    m = basis.generalized_masses
    omega = basis.frequencies
    zeta = basis.damping
    return np.diag(m), np.diag(2.0 * zeta * omega * m), np.diag(m * omega**2)


def _state_names(mode_names: Sequence[str]) -> tuple[str, ...]:
    return tuple(f"eta:{m}" for m in mode_names) + tuple(f"eta_dot:{m}" for m in mode_names)


def second_order_state_matrix(
    mass: FloatArray, damping: FloatArray, stiffness: FloatArray
) -> FloatArray:
    """A of ẋ = A x, x = [η, η̇], for M η̈ + D η̇ + K η = 0."""
    n = mass.shape[0]
    solve_k = np.linalg.solve(mass, stiffness)
    solve_d = np.linalg.solve(mass, damping)
    result: FloatArray = np.block([[np.zeros((n, n)), np.eye(n)], [-solve_k, -solve_d]])
    return result


def _clamped_points(
    basis: ModalBasis, surfaces: Sequence[LiftingSurface], quadrature: Quadrature
) -> StripPoints:
    for surface in surfaces:
        if surface.downwash_gradient != 0.0:
            raise ModelError(
                f"lifting surface {surface.name}: a clamped-wing model has no downwash; "
                "compose tails through strip_coefficients"
            )
    return strip_points(basis, surfaces, quadrature)


@dataclass(frozen=True)
class ClampedWingMatrices:
    """Quasi-steady aeroelastic matrices of a clamped wing.

    ``M η̈ + D η̇ + K η = q̄ (K_a η + D_a η̇ / V + f_α α)``.

    Parameters
    ----------
    mode_names
        Modes of the basis.
    mass, damping, stiffness
        Structural M [kg m^2], D [kg m^2/s], K [N m] (η dimensionless).
    aero_stiffness
        K_a [m^3]: generalized force per q̄ per unit η.
    aero_damping
        D_a [m^4]: generalized force per q̄ per unit η̇ / V.
    aero_alpha
        f_α [m^3]: generalized force per q̄ per radian of onset angle α
        (uniform over the span: the clamp's angle of attack).
    """

    mode_names: tuple[str, ...]
    mass: FloatArray
    damping: FloatArray
    stiffness: FloatArray
    aero_stiffness: FloatArray
    aero_damping: FloatArray
    aero_alpha: FloatArray

    @property
    def state_names(self) -> tuple[str, ...]:
        """``eta:<mode>`` then ``eta_dot:<mode>``."""
        return _state_names(self.mode_names)

    def state_matrix(self, speed: float, density: float) -> FloatArray:
        """A of ẋ = A x, x = [η, η̇], at ``speed`` [m/s] and ``density`` [kg/m^3]."""
        qbar = 0.5 * density * speed**2
        return second_order_state_matrix(
            self.mass,
            self.damping - 0.5 * density * speed * self.aero_damping,
            self.stiffness - qbar * self.aero_stiffness,
        )

    def static_response(self, dynamic_pressure: float, alpha: float) -> FloatArray:
        """Static deflection η [-] at q̄ [Pa] and onset angle α [rad]."""
        system = self.stiffness - dynamic_pressure * self.aero_stiffness
        load = dynamic_pressure * alpha * self.aero_alpha
        return np.asarray(np.linalg.solve(system, load), dtype=np.float64)

    def divergence_dynamic_pressure(self) -> float:
        """Lowest q̄ [Pa] with det(K − q̄ K_a) = 0; ``inf`` when there is none.

        The eigenvalues μ = 1/q̄ of K⁻¹ K_a count only above round-off: above
        ``1e-9`` of the static response per q̄ and radian of onset angle, max |K⁻¹ f_α|
        [1/Pa]. A basis whose modes do not twist the strips (bending only) has
        K_a = 0 up to round-off and no divergence.
        """
        mu = np.linalg.eigvals(np.linalg.solve(self.stiffness, self.aero_stiffness))
        scale = float(np.max(np.abs(np.linalg.solve(self.stiffness, self.aero_alpha))))
        significant = mu.real > 1e-9 * scale
        real = mu.real[(np.abs(mu.imag) <= 1e-9 * np.max(np.abs(mu))) & significant]
        return float(1.0 / np.max(real)) if real.size else float("inf")


def quasi_steady_matrices(
    basis: ModalBasis,
    surfaces: Sequence[LiftingSurface],
    quadrature: Quadrature = DEFAULT_QUADRATURE,
    theory: QuasiSteadyTheory = "thin_airfoil",
) -> ClampedWingMatrices:
    """Quasi-steady strip-theory matrices of a clamped wing.

    The aerodynamic matrices are S L_Q times the ``eta``, ``eta_dot`` and
    ``alpha`` generalized-force columns of
    :func:`~flexflight.compose.strip.strip_coefficients` (the same
    :func:`~flexflight.compose.strip.section_loads`).

    Parameters
    ----------
    basis
        Modes of the clamped wing.
    surfaces
        Its lifting surfaces.
    quadrature
        Spanwise integration.
    theory
        Quasi-steady theory, see :func:`~flexflight.compose.strip.section_loads`.

    Returns
    -------
    ClampedWingMatrices
    """
    points = _clamped_points(basis, surfaces, quadrature)
    loads = section_loads(points, np.zeros(3), basis.names, theory)
    generalized = loads.generalized(points)
    n = len(basis.names)
    eta = len(loads.features) - 2 * n
    alpha = loads.features.index("alpha")
    mass, damping, stiffness = structural_matrices(basis)
    return ClampedWingMatrices(
        mode_names=basis.names,
        mass=mass,
        damping=damping,
        stiffness=stiffness,
        aero_stiffness=generalized[:, eta : eta + n],
        aero_damping=generalized[:, eta + n :],
        aero_alpha=generalized[:, alpha],
    )


@dataclass(frozen=True)
class UnsteadySections:
    """Per-point section data of the unsteady strip model (notation of the module notes).

    Build with :func:`unsteady_sections`. One entry per strip integration point
    (P of them); mode arrays are [P, n].

    Parameters
    ----------
    point_names
        ``<surface>[<index>]`` per point.
    semichord
        b [m].
    position
        a: reference line aft of mid-chord [semichords].
    ac_offset
        e: aerodynamic centre ahead of the reference line [m].
    slope
        Section lift slope a_l [1/rad].
    weight
        Spanwise integration weight [m].
    up
        −n_z: influence of the clamp's onset angle [-].
    plunge, twist
        Plunge h (down) [m] and twist α (nose up) [rad] per unit η, [P, n].
    work
        −h + e α per unit η, [P, n]: virtual work of the circulatory lift [m].
    """

    point_names: tuple[str, ...]
    semichord: FloatArray
    position: FloatArray
    ac_offset: FloatArray
    slope: FloatArray
    weight: FloatArray
    up: FloatArray
    plunge: FloatArray
    twist: FloatArray
    work: FloatArray


def unsteady_sections(
    basis: ModalBasis,
    surfaces: Sequence[LiftingSurface],
    quadrature: Quadrature = DEFAULT_QUADRATURE,
) -> UnsteadySections:
    """Section data of a clamped wing's strips for the unsteady (Theodorsen) aerodynamics.

    Parameters
    ----------
    basis
        Modes of the clamped wing.
    surfaces
        Its lifting surfaces (no downwash).
    quadrature
        Spanwise integration.

    Returns
    -------
    UnsteadySections
    """
    points = _clamped_points(basis, surfaces, quadrature)
    b = 0.5 * points.chord
    names = tuple(
        f"{surfaces[s].name}[{i}]" for s, i in zip(points.surface, points.span_index, strict=True)
    )
    return UnsteadySections(
        point_names=names,
        semichord=b,
        position=points.ac_offset / b - 0.5,
        ac_offset=points.ac_offset,
        slope=points.lift_slope,
        weight=points.weight,
        up=-points.normal[:, 2],
        plunge=points.plunge,
        twist=points.twist,
        work=-points.plunge + points.ac_offset[:, None] * points.twist,
    )


def harmonic_force_matrix(
    s: UnsteadySections, omega: float, speed: float, density: float
) -> ComplexArray:
    """Generalized aerodynamic forces H(ω) [N m] per unit η in harmonic motion.

    Q = H(ω) η for η = η̂ e^{iωt}, with Theodorsen's C(k) at k = ω b / V per strip
    (the section loads of the module notes).

    Parameters
    ----------
    s
        Section data, :func:`unsteady_sections`.
    omega
        Frequency [rad/s], > 0.
    speed
        Airspeed [m/s], > 0.
    density
        Air density [kg/m^3].

    Returns
    -------
    ndarray of complex
        H [n, n]: row i the generalized force on mode i.
    """
    b, a, e = s.semichord, s.position, s.ac_offset
    jw = 1j * omega
    circulation = s.slope * density * speed * b * theodorsen(omega * b / speed)
    apparent = np.pi * density * b**2
    rear = b * (0.5 - a)  # 3/4-chord point aft of the reference line [m]
    lift_h = apparent * jw**2 + circulation * jw
    lift_a = apparent * (speed * jw - b * a * jw**2) + circulation * (speed + rear * jw)
    moment_h = apparent * b * a * jw**2 + e * circulation * jw
    moment_a = apparent * (-speed * rear * jw - b**2 * (0.125 + a**2) * jw**2) + e * circulation * (
        speed + rear * jw
    )
    lift = lift_h[:, None] * s.plunge + lift_a[:, None] * s.twist
    moment = moment_h[:, None] * s.plunge + moment_a[:, None] * s.twist
    result: ComplexArray = (-s.plunge * s.weight[:, None]).T @ lift + (
        s.twist * s.weight[:, None]
    ).T @ moment
    return result


@dataclass(frozen=True)
class FiniteStateModel:
    """Linear state-space model ẋ = A x + B u of a clamped wing with lag states.

    Parameters
    ----------
    state_names
        ``eta:<mode>``, ``eta_dot:<mode>``, then ``lag<j>:<surface>[<point>]``
        (the j-th aerodynamic lag state of a strip integration point) [m/s · s].
    input_names
        ``("alpha",)``: onset angle of attack at the clamp [rad].
    a, b
        State and input matrices.
    speed, density
        Flight condition [m/s], [kg/m^3].
    """

    state_names: tuple[str, ...]
    input_names: tuple[str, ...]
    a: FloatArray
    b: FloatArray
    speed: float
    density: float


@dataclass(frozen=True)
class FiniteStateWing:
    """A clamped wing ready to give its finite-state model at any flight condition.

    Build with :func:`finite_state_wing`.

    Parameters
    ----------
    mode_names
        Modes of the basis.
    point_names
        ``<surface>[<index>]`` per strip integration point.
    approximation
        Indicial approximation of Wagner's function.
    _strips, _matrices
        Internal: per-point section data and the structural M, D, K.
    """

    mode_names: tuple[str, ...]
    point_names: tuple[str, ...]
    approximation: IndicialApproximation
    _strips: UnsteadySections
    _matrices: tuple[FloatArray, FloatArray, FloatArray]

    def model(self, speed: float, density: float) -> FiniteStateModel:
        """The state-space model at ``speed`` [m/s] and ``density`` [kg/m^3]."""
        if not (speed > 0.0 and density > 0.0):
            raise ModelError("FiniteStateWing.model: speed and density must be positive")
        s, (mass, damping, stiffness) = self._strips, self._matrices
        b, a, h, t = s.semichord, s.position, s.plunge, s.twist
        rear = b * (0.5 - a)
        g = (s.weight[:, None] * s.work).T  # [n, P]
        apparent = s.weight * np.pi * density * b**2
        # Non-circulatory forces Q = A2 η̈ + A1 η̇ moved to the left-hand side.
        lift_acc = h - (b * a)[:, None] * t
        moment_acc = (b * a)[:, None] * h - (b**2 * (0.125 + a**2))[:, None] * t
        a2 = (-h * apparent[:, None]).T @ lift_acc + (t * apparent[:, None]).T @ moment_acc
        a1 = speed * ((-h * apparent[:, None]).T @ t - (t * (apparent * rear)[:, None]).T @ t)
        # Normal velocity at the 3/4 chord: w = W_eta η + W_rate η̇ + W_u α.
        w_eta = speed * t
        w_rate = h + rear[:, None] * t
        w_u = speed * s.up[:, None]
        amplitude = np.asarray(self.approximation.amplitudes)
        exponent = np.asarray(self.approximation.exponents)
        direct = g * (s.slope * density * speed * b * (1.0 - amplitude.sum()))[None, :]
        lags = [
            g * (s.slope * density * speed**2 * ak * bk)[None, :]
            for ak, bk in zip(amplitude, exponent, strict=True)
        ]
        n, p, n_lag = len(self.mode_names), b.size, amplitude.size
        inv_mass = np.linalg.inv(mass - a2)
        size = 2 * n + n_lag * p
        matrix = np.zeros((size, size))
        inputs = np.zeros((size, 1))
        matrix[:n, n : 2 * n] = np.eye(n)
        matrix[n : 2 * n, :n] = inv_mass @ (-stiffness + direct @ w_eta)
        matrix[n : 2 * n, n : 2 * n] = inv_mass @ (-(damping - a1) + direct @ w_rate)
        inputs[n : 2 * n] = inv_mass @ direct @ w_u
        for j in range(n_lag):
            rows = slice(2 * n + j * p, 2 * n + (j + 1) * p)
            matrix[n : 2 * n, rows] = inv_mass @ lags[j]
            matrix[rows, :n] = w_eta
            matrix[rows, n : 2 * n] = w_rate
            matrix[rows, rows] = np.diag(-exponent[j] * speed / b)
            inputs[rows] = w_u
        names = _state_names(self.mode_names) + tuple(
            f"lag{j + 1}:{point}" for j in range(n_lag) for point in self.point_names
        )
        return FiniteStateModel(names, ("alpha",), matrix, inputs, speed, density)


def finite_state_wing(
    basis: ModalBasis,
    surfaces: Sequence[LiftingSurface],
    approximation: IndicialApproximation = JONES_WAGNER,
    quadrature: Quadrature = DEFAULT_QUADRATURE,
) -> FiniteStateWing:
    """Prepare the finite-state aeroelastic model of a clamped wing.

    Parameters
    ----------
    basis
        Modes of the clamped wing.
    surfaces
        Its lifting surfaces.
    approximation
        Indicial approximation of Wagner's function (default R. T. Jones').
    quadrature
        Spanwise integration; each integration point carries its own lag states.

    Returns
    -------
    FiniteStateWing
        Call :meth:`FiniteStateWing.model` for the matrices at a speed.
    """
    sections = unsteady_sections(basis, surfaces, quadrature)
    return FiniteStateWing(
        basis.names, sections.point_names, approximation, sections, structural_matrices(basis)
    )


def __getattr__(name: str) -> Any:
    """Names that moved to :mod:`flexflight.analysis.stability.clamped_wing`, with a warning.

    ``flexflight._moved`` imports the new module by name at call time: compose (L2) does
    not import analysis (L4) statically.
    """
    from flexflight._moved import moved_name

    return moved_name(__name__, name)
