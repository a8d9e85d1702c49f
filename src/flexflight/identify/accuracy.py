"""Parameter accuracy from an information matrix, and the parameters the data cannot determine.

Every estimator of :mod:`flexflight.identify` ends with an information matrix F of its
unknowns: the Fisher information ``Σ Sᵀ R⁻¹ S`` of output error and filter error
(:mod:`~flexflight.identify.time_domain`), the Gauss–Newton Hessian ``H = JᵣᵀJᵣ`` of the CIFER
fits (:mod:`~flexflight.identify.frequency_domain`). Its inverse is the Cramér–Rao covariance.
This module inverts F once for all of them, robustly:

* F is scaled to unit diagonal, ``F̃ = D F D`` with ``D = diag(F)^{-1/2}`` (the unknowns in
  units of their insensitivities ``1/sqrt(F_ii)``; a zero diagonal entry, an unknown the data do
  not depend on at all, keeps scale 1 and a zero row), and decomposed ``F̃ = V Λ Vᵀ``
  (``numpy.linalg.eigh``).
* An eigenvalue ``λ_k < RELATIVE_THRESHOLD · λ_max`` is a *null direction* v_k: moving the
  unknowns along ``D v_k`` does not change the fit to first order. Its bound ``1/sqrt(λ_k)``
  (in insensitivity units) would exceed 10⁵; at that size λ_k reflects the rounding and the
  finite-difference error of the sensitivities (relative 10⁻¹⁰ … 10⁻⁶), not the data.
* The unknowns with a *loading* ``r_i = sqrt(Σ_k v_ik²)`` on the null directions (the length
  of the projection of the unit vector e_i onto them: basis-invariant, in [0, 1]) of at
  least ``NULL_LOADING`` are *unidentifiable*: the data determine only combinations of them.
  Their Cramér–Rao bound is +inf, the limit of ``(F + εI)⁻¹`` as ε → 0, never NaN or 0. In
  insensitivity units the component of unknown i in a null direction is ∝ |θ_i|/I_i, so a
  member with a large relative insensitivity has a small one (e.g. 0.07 for Φ_q in an η-scale
  direction of the state-space tests); the rounding and finite-difference noise of an
  eigenvector is of order (error of F̃)/(eigenvalue gap), 10⁻⁶ and below for central
  differences.
* The other unknowns get the pseudo-inverse over the determined directions r,
  ``F⁺ = D V_r Λ_r⁻¹ V_rᵀ D``, which is also that limit for them.
* Correlations are the same limit: from F⁺ among the determined unknowns; among the
  unidentifiable ones, from the projector ``Σ_k w_k w_kᵀ`` onto their null directions (w_k:
  v_k with the determined unknowns' components removed), e.g. −1 for two parameters of which
  only the sum enters; 0 between a determined and an unidentifiable unknown.

No step here divides by zero or takes the root of a negative number, so no RuntimeWarning is
emitted; a non-finite F raises :class:`~flexflight.errors.IdentificationError`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from flexflight.errors import IdentificationError

FloatArray = NDArray[np.float64]

RELATIVE_THRESHOLD = 1e-10
"""Eigenvalues of the scaled information below this fraction of the largest are null [-]."""
NULL_LOADING = 1e-2
"""Smallest loading r_i on the null directions that makes unknown i unidentifiable [-]."""


@dataclass(frozen=True)
class _Decomposition:
    """Scaled eigen-decomposition of F: ``F = diag(1/scale) V Λ Vᵀ diag(1/scale)``."""

    scale: FloatArray  # D, shape (n,)
    eigenvalues: FloatArray  # Λ, shape (n,)
    eigenvectors: FloatArray  # V, shape (n, n), columns
    null: NDArray[np.bool_]  # which eigenvalues are null directions, shape (n,)

    def pseudo_inverse(self) -> FloatArray:
        """F⁺ = D V_r Λ_r⁻¹ V_rᵀ D over the determined directions."""
        kept = ~self.null
        vectors = self.eigenvectors[:, kept]
        inner = (vectors / self.eigenvalues[kept]) @ vectors.T
        return np.asarray(self.scale[:, None] * inner * self.scale[None, :])


def _decompose(information: FloatArray, names: Sequence[str], label: str) -> _Decomposition:
    matrix = np.asarray(information, dtype=float)
    n = len(names)
    if matrix.shape != (n, n):
        raise IdentificationError(
            f"{label}: information matrix of shape {matrix.shape} for {n} unknowns {list(names)}"
        )
    bad = [names[i] for i in range(n) if not np.all(np.isfinite(matrix[i]))]
    if bad:
        raise IdentificationError(
            f"{label}: the information matrix is not finite for {bad} (a diverging or "
            "non-finite model output near the estimate)"
        )
    diagonal = np.diag(matrix)
    positive = diagonal > 0
    scale = np.ones(n)
    scale[positive] = 1.0 / np.sqrt(diagonal[positive])
    scaled = matrix * np.outer(scale, scale)
    eigenvalues, eigenvectors = np.linalg.eigh(0.5 * (scaled + scaled.T))
    largest = float(eigenvalues[-1]) if n else 0.0
    null = ~(eigenvalues > RELATIVE_THRESHOLD * largest) if largest > 0 else np.ones(n, bool)
    return _Decomposition(scale, eigenvalues, eigenvectors, null)


def pseudo_inverse(information: FloatArray, names: Sequence[str], label: str) -> FloatArray:
    """F⁺: the inverse of F on the directions the data determine (see the module text).

    Parameters
    ----------
    information
        F, symmetric positive semi-definite, shape (n, n) [1/(unit_i unit_j)].
    names
        The unknowns, for messages.
    label
        The estimator, for messages.

    Returns
    -------
    FloatArray
        F⁺, shape (n, n) [unit_i unit_j]; equal to F⁻¹ when no direction is null. F⁺ G is
        the minimum-norm (in insensitivity units) solution of F Δ = G.
    """
    return _decompose(information, names, label).pseudo_inverse()


@dataclass(frozen=True)
class InformationAccuracy:
    """Cramér–Rao covariance of the unknowns of one estimate, with its null directions.

    Parameters
    ----------
    names
        The unknowns, in the order of the arrays.
    covariance
        F⁺ with +inf on the diagonal of the unidentifiable unknowns, shape (n, n)
        [unit_i unit_j].
    pseudo_inverse
        F⁺ (finite; the unidentifiable unknowns' null components excluded), shape (n, n).
    correlation
        ρ_ij, the ε → 0 limit of the correlation of ``(F + εI)⁻¹`` [-], shape (n, n).
    unidentifiable
        Indices of the unknowns the data cannot determine, ascending.
    null_directions
        Unit null directions of the scaled information (insensitivity units), rows,
        shape (n_null, n).
    """

    names: tuple[str, ...]
    covariance: FloatArray
    pseudo_inverse: FloatArray
    correlation: FloatArray
    unidentifiable: tuple[int, ...]
    null_directions: FloatArray

    @property
    def cramer_rao(self) -> FloatArray:
        """σ_i = sqrt(covariance_ii) [unit_i], +inf for the unidentifiable unknowns."""
        return np.asarray(np.sqrt(np.diag(self.covariance)))

    @property
    def unidentifiable_names(self) -> tuple[str, ...]:
        """Names of the unknowns the data cannot determine."""
        return tuple(self.names[i] for i in self.unidentifiable)

    @property
    def message(self) -> str:
        """What the data cannot determine and what to do; "" when everything is determined."""
        if not self.unidentifiable:
            return ""
        groups, named = [], set()
        for direction in self.null_directions:
            members = _members(direction)
            named.update(members)
            if len(members) == 1:
                groups.append(f"{[self.names[members[0]]]} (the fit does not depend on it)")
            elif members:
                combination = " ".join(f"{direction[i]:+.3g}·{self.names[i]}" for i in members)
                groups.append(f"{[self.names[i] for i in members]} (null direction {combination})")
        rest = [self.names[i] for i in self.unidentifiable if i not in named]
        if rest:
            groups.append(f"{rest} (small components in several null directions)")
        return (
            "the data do not determine " + "; ".join(groups) + ": moving the unknowns of a "
            "group along its null direction (in units of each insensitivity 1/sqrt(F_ii)) "
            "leaves the fit unchanged, so their Cramér–Rao bounds are infinite. Fix one "
            "unknown of each group or add excitation that separates them"
        )

    def corrected_bounds(self, middle: FloatArray) -> tuple[FloatArray, tuple[int, ...]]:
        """Bounds of the sandwich covariance ``F⁺ M F⁺`` (e.g. Morelli–Klein, M coloured).

        Parameters
        ----------
        middle
            M, symmetric, shape (n, n) [1/(unit_i unit_j)].

        Returns
        -------
        tuple
            sqrt(diag(F⁺ M F⁺)) [unit_i], shape (n,): +inf for the unidentifiable unknowns,
            NaN where the diagonal is negative (an indefinite M, e.g. a truncated residual
            autocorrelation: the corrected bound does not exist there); and the indices of
            those negative diagonal entries.
        """
        corrected = np.diag(self.pseudo_inverse @ np.asarray(middle) @ self.pseudo_inverse)
        corrected = np.array(corrected, dtype=float)
        corrected[list(self.unidentifiable)] = np.inf
        negative = tuple(int(i) for i in np.flatnonzero(corrected < 0))
        bounds = np.full(corrected.shape, np.nan)
        valid = corrected >= 0
        bounds[valid] = np.sqrt(corrected[valid])
        return bounds, negative


def _members(direction: FloatArray) -> list[int]:
    """Unknowns with a component of at least ``NULL_LOADING`` in one null direction."""
    return [int(i) for i in np.flatnonzero(np.abs(direction) >= NULL_LOADING)]


def information_accuracy(
    information: FloatArray, names: Sequence[str], label: str
) -> InformationAccuracy:
    """Covariance, bounds, correlations and unidentifiable unknowns from F (module text).

    Parameters
    ----------
    information
        F, symmetric positive semi-definite, shape (n, n) [1/(unit_i unit_j)].
    names
        The unknowns, in the order of F.
    label
        The estimator, for messages.

    Raises
    ------
    IdentificationError
        When F has the wrong shape or non-finite entries.
    """
    names = tuple(names)
    decomposition = _decompose(information, names, label)
    n = len(names)
    null_vectors = decomposition.eigenvectors[:, decomposition.null].T
    loading = np.sqrt(np.sum(null_vectors**2, axis=0))
    involved = loading >= NULL_LOADING
    masked = np.where(involved[None, :], null_vectors, 0.0)
    pinv = decomposition.pseudo_inverse()
    covariance = pinv.copy()
    undetermined = np.flatnonzero(involved)
    covariance[undetermined, undetermined] = np.inf
    correlation = np.eye(n)
    determined = ~involved
    spread = np.sqrt(np.diag(pinv)[determined])  # > 0: e_i is not in the null space
    block = pinv[np.ix_(determined, determined)]
    outer = np.outer(spread, spread)
    correlation[np.ix_(determined, determined)] = np.divide(
        block, outer, out=np.zeros_like(block), where=outer > 0
    )
    projector = masked.T @ masked
    length = np.sqrt(np.diag(projector)[involved])
    correlation[np.ix_(involved, involved)] = projector[np.ix_(involved, involved)] / np.outer(
        length, length
    )
    np.fill_diagonal(correlation, 1.0)
    return InformationAccuracy(
        names=names,
        covariance=np.asarray(covariance),
        pseudo_inverse=pinv,
        correlation=np.asarray(np.clip(correlation, -1.0, 1.0)),
        unidentifiable=tuple(int(i) for i in undetermined),
        null_directions=np.asarray(null_vectors),
    )
