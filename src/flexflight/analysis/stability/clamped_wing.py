"""Flutter and divergence of clamped wings: the p-k method and onsets of state-space models.

The models come from :mod:`flexflight.compose.unsteady` (strip theory on the
modal basis of a clamped wing): Theodorsen's harmonic aerodynamic forces
(:func:`~flexflight.compose.unsteady.harmonic_force_matrix`) for the p-k
method, and the state matrices of the quasi-steady
(:meth:`~flexflight.compose.unsteady.ClampedWingMatrices.state_matrix`) and
finite-state (:meth:`~flexflight.compose.unsteady.FiniteStateWing.model`)
models for :func:`state_space_onsets`. Onsets are the
:class:`~flexflight.analysis.stability.onset.Onset` of the aircraft sweep,
refined by the same :func:`~flexflight.analysis.stability.onset.refine_crossing`;
a clamped wing has no rigid-body branches (``rigid_body`` is False) and only
destabilizing crossings are reported.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
import scipy.linalg
from numpy.typing import ArrayLike, NDArray

from flexflight.analysis.stability.onset import Onset, OnsetType, refine_crossing
from flexflight.compose.strip import DEFAULT_QUADRATURE, Quadrature
from flexflight.compose.unsteady import (
    UnsteadySections,
    harmonic_force_matrix,
    second_order_state_matrix,
    structural_matrices,
    unsteady_sections,
)
from flexflight.errors import ModelError
from flexflight.model.lifting_surface import LiftingSurface
from flexflight.model.modal_basis import ModalBasis

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]
#: |Re λ| / |λ| below which a root counts as undamped, not as crossing zero [-].
NEUTRAL_DAMPING = 1e-9
#: Tolerance [m/s] of the refined p-k onset speed.
PK_SPEED_TOLERANCE = 1e-6
#: Tolerance [m/s] of the refined state-space onset speed.
STATE_SPACE_SPEED_TOLERANCE = 1e-8


@dataclass(frozen=True)
class PKOptions:
    """Iteration of the p-k method.

    Parameters
    ----------
    tolerance
        Convergence of each branch's frequency, relative [-].
    max_iterations
        Iterations per branch and speed.
    min_reduced_frequency
        Lower bound of k = ω b̄ / V used in the aerodynamics (divergence
        branches approach ω = 0) [-].
    """

    tolerance: float = 1e-9
    max_iterations: int = 100
    min_reduced_frequency: float = 1e-4

    def __post_init__(self) -> None:
        if not (self.tolerance > 0.0 and self.max_iterations >= 1):
            raise ModelError("PKOptions: tolerance > 0 and max_iterations >= 1 required")
        if not self.min_reduced_frequency > 0.0:
            raise ModelError("PKOptions: min_reduced_frequency must be positive")


@dataclass(frozen=True)
class PKResult:
    """p-k solution per speed and branch.

    Parameters
    ----------
    speeds
        Airspeeds [m/s].
    density
        Air density [kg/m^3].
    mode_names
        Branches, named after the in-vacuo mode each starts from.
    eigenvalues
        p = σ + iω [1/s], ``[n_speeds, n_modes]``.
    converged
        Whether each branch's frequency iteration converged.
    onsets
        Flutter and divergence crossings (damping through zero, refined),
        by speed.
    """

    speeds: FloatArray
    density: float
    mode_names: tuple[str, ...]
    eigenvalues: ComplexArray
    converged: NDArray[np.bool_]
    onsets: tuple[Onset, ...]

    @property
    def frequencies(self) -> FloatArray:
        """ω [rad/s], ``[n_speeds, n_modes]``."""
        result: FloatArray = np.abs(self.eigenvalues.imag)
        return result

    @property
    def damping(self) -> FloatArray:
        """Damping ratio ζ = −σ / |p| [-]; negative is unstable."""
        result: FloatArray = -self.eigenvalues.real / np.maximum(np.abs(self.eigenvalues), 1e-300)
        return result

    @property
    def flutter(self) -> Onset | None:
        """The lowest flutter onset, if any."""
        return next((o for o in self.onsets if o.type == "flutter"), None)


def _pk_root(
    s: UnsteadySections,
    structure: tuple[FloatArray, FloatArray, FloatArray],
    speed: float,
    density: float,
    guess: complex,
    options: PKOptions,
) -> tuple[complex, bool]:
    """One p-k branch at ``speed`` from ``guess``: each iteration takes the root
    nearest the previous one, until its ω is the one the aerodynamics used."""
    mass, damping, stiffness = structure
    floor = options.min_reduced_frequency * speed / float(np.mean(s.semichord))
    omega, root = max(abs(guess.imag), floor), guess
    for _ in range(options.max_iterations):
        forces = harmonic_force_matrix(s, omega, speed, density)
        matrix = second_order_state_matrix(
            mass, damping - forces.imag / omega, stiffness - forces.real
        )
        roots = np.linalg.eigvals(matrix)
        roots = roots[roots.imag >= 0.0]
        root = complex(roots[np.argmin(np.abs(roots - root))])
        new = max(root.imag, floor)
        if abs(new - omega) <= options.tolerance * max(new, floor):
            return root, True
        omega = new
    return root, False


def _dominant_mode(vector: ComplexArray, basis: ModalBasis) -> str:
    """The mode with the largest strain energy ½ M_i ω_i² |η_i|² in ``vector``."""
    n = len(basis.names)
    energy = basis.generalized_masses * basis.frequencies**2 * np.abs(vector[:n]) ** 2
    return basis.names[int(np.argmax(energy))]


def pk_analysis(
    basis: ModalBasis,
    surfaces: Sequence[LiftingSurface],
    density: float,
    speeds: ArrayLike,
    options: PKOptions = PKOptions(),
    quadrature: Quadrature = DEFAULT_QUADRATURE,
) -> PKResult:
    """p-k flutter analysis of a clamped wing with Theodorsen strip aerodynamics.

    At each speed, each branch solves (p² M + p (D − Im H(ω)/ω) + K − Re H(ω)) η = 0
    for the root nearest the branch's root at the previous speed and iterates
    until ω = Im p (Hassig 1971, J. Aircraft 8(11), the p-k method). Onsets
    are where a branch's damping changes sign, refined by
    :func:`~flexflight.analysis.stability.onset.refine_crossing` on the real
    part of the continued branch; a branch whose frequency is below 1 % of its
    in-vacuo value there is a divergence.

    Parameters
    ----------
    basis
        Modes of the clamped wing.
    surfaces
        Its lifting surfaces.
    density
        Air density [kg/m^3].
    speeds
        Increasing airspeeds [m/s], > 0; the first should be well below flutter.
    options
        Iteration settings.
    quadrature
        Spanwise integration.

    Returns
    -------
    PKResult
    """
    speeds = np.asarray(speeds, dtype=float)
    if speeds.ndim != 1 or speeds.size < 2 or np.any(speeds <= 0) or np.any(np.diff(speeds) <= 0):
        raise ModelError("pk_analysis: speeds must increase strictly and be positive")
    s = unsteady_sections(basis, surfaces, quadrature)
    structure = structural_matrices(basis)
    n = len(basis.names)
    roots = np.zeros((speeds.size, n), dtype=complex)
    converged = np.zeros((speeds.size, n), dtype=bool)
    guesses = [complex(0.0, w) for w in basis.frequencies]
    for i, speed in enumerate(speeds):
        for m in range(n):
            roots[i, m], converged[i, m] = _pk_root(
                s, structure, float(speed), density, guesses[m], options
            )
            guesses[m] = complex(roots[i, m])
    onsets: list[Onset] = []
    damping = -roots.real / np.maximum(np.abs(roots), 1e-300)
    for m in range(n):
        # a branch without aerodynamic or structural damping (strip theory gives
        # in-plane bending none) only crosses zero by round-off: not an onset
        crossing = np.flatnonzero(
            (damping[:-1, m] > NEUTRAL_DAMPING) & (damping[1:, m] <= -NEUTRAL_DAMPING)
        )
        if crossing.size == 0:
            continue
        i = int(crossing[0])
        start = complex(roots[i, m])

        def branch_root(speed: float, start: complex = start) -> complex:
            return _pk_root(s, structure, speed, density, start, options)[0]

        refined = refine_crossing(
            branch_root, float(speeds[i]), float(speeds[i + 1]), PK_SPEED_TOLERANCE
        )
        root = refined.value
        kind: OnsetType = "divergence" if root.imag < 0.01 * basis.frequencies[m] else "flutter"
        onsets.append(
            Onset(
                type=kind,
                speed=refined.speed,
                frequency=0.0 if kind == "divergence" else root.imag,
                mode=basis.names[m],
                direction="destabilizing",
                rigid_body=False,
                bracket=refined.bracket,
                real_part=root.real,
                evaluations=refined.evaluations,
            )
        )
    return PKResult(
        speeds=speeds,
        density=density,
        mode_names=basis.names,
        eigenvalues=roots,
        converged=converged,
        onsets=tuple(sorted(onsets, key=lambda o: o.speed)),
    )


def state_space_onsets(
    state_matrix: Callable[[float], FloatArray],
    speeds: ArrayLike,
    basis: ModalBasis,
) -> tuple[Onset, ...]:
    """First flutter and first divergence onset of a speed-dependent linear system.

    Flutter: the largest real part of the complex roots becomes positive;
    divergence: a real root crosses zero (det A changes sign). Both must be
    stable at the first speed; they are found on the grid and refined by
    :func:`~flexflight.analysis.stability.onset.refine_crossing` (Brent's
    method on that growth rate).

    Parameters
    ----------
    state_matrix
        A(V) of ẋ = A x whose first states are the modal displacements of
        ``basis``.
    speeds
        Increasing airspeeds [m/s] to scan.
    basis
        The modes, to name the one with the largest strain energy in the
        crossing root.

    Returns
    -------
    tuple of Onset
        At most one flutter and one divergence onset, by speed.
    """
    speeds = np.asarray(speeds, dtype=float)

    def flutter_growth(speed: float) -> float:
        roots = np.linalg.eigvals(state_matrix(speed))
        complex_roots = roots[np.abs(roots.imag) > 1e-6 * np.maximum(1.0, np.abs(roots))]
        # undamped roots (e.g. in-plane bending, which strip theory leaves
        # without aerodynamic damping) sit on the axis by round-off: ignored
        damped = complex_roots[np.abs(complex_roots.real) > NEUTRAL_DAMPING * np.abs(complex_roots)]
        return float(np.max(damped.real)) if damped.size else -np.inf

    def divergence_measure(speed: float) -> float:
        matrix = state_matrix(speed)
        sign = float(np.linalg.slogdet(matrix)[0])
        return sign * float(np.min(np.abs(np.linalg.eigvals(matrix))))

    scans: tuple[tuple[OnsetType, Callable[[float], float]], ...] = (
        ("flutter", flutter_growth),
        ("divergence", lambda speed: -divergence_measure(speed)),
    )
    onsets: list[Onset] = []
    for kind, growth in scans:
        values = np.array([growth(float(v)) for v in speeds])
        unstable = np.flatnonzero(values > 0.0)
        if values[0] >= 0.0 or unstable.size == 0:
            continue
        i = int(unstable[0]) - 1
        refined = refine_crossing(
            growth, float(speeds[i]), float(speeds[i + 1]), STATE_SPACE_SPEED_TOLERANCE
        )
        roots, vectors = scipy.linalg.eig(state_matrix(refined.speed))
        if kind == "flutter":
            candidates = np.flatnonzero(roots.imag > 1e-6 * np.maximum(1.0, np.abs(roots)))
            index = int(candidates[np.argmax(roots.real[candidates])])
            frequency = float(roots.imag[index])
        else:
            index, frequency = int(np.argmin(np.abs(roots))), 0.0
        onsets.append(
            Onset(
                type=kind,
                speed=refined.speed,
                frequency=frequency,
                mode=_dominant_mode(vectors[:, index], basis),
                direction="destabilizing",
                rigid_body=False,
                bracket=refined.bracket,
                real_part=float(roots.real[index]),
                evaluations=refined.evaluations,
            )
        )
    return tuple(sorted(onsets, key=lambda o: o.speed))
