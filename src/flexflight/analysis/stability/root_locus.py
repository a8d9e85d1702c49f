"""Root locus of a single loop closed from a named output to a named input.

The loop u = −k y (seed 002 Fig. 14: roll rate fed back to the ailerons)
closes ẋ = A x + b u, y = c x + d u into

    A_cl(k) = A − b k (1 + k d)⁻¹ c.

Eigenvalues are computed for every gain and joined into branches by
continuity: each new set is matched to a linear prediction from the two
previous gains by a minimum-distance assignment (never by sorting), so a
branch keeps its identity where two branches pass each other.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.optimize
from numpy.typing import ArrayLike, NDArray

from flexflight.errors import ModelError
from flexflight.linearize.linear_model import LinearModel

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]


@dataclass(frozen=True)
class Crossing:
    """Where a branch enters the right half plane.

    Parameters
    ----------
    branch
        Branch index (column of :attr:`RootLocus.branches`).
    gain
        Gain k at the crossing [input unit / output unit], refined to ``1e-10`` relative.
    eigenvalue
        Closed-loop eigenvalue at the crossing [1/s] (real part ≈ 0).
    """

    branch: int
    gain: float
    eigenvalue: complex

    @property
    def frequency(self) -> float:
        """|Im λ| at the crossing [rad/s] (0 for a real root: divergence)."""
        return float(abs(self.eigenvalue.imag))


@dataclass(frozen=True)
class RootLocus:
    """Closed-loop eigenvalues of u = −k y over a gain grid, tracked into branches.

    Parameters
    ----------
    model
        The open-loop model.
    output, input
        The fed-back output and the driven input.
    gains
        Gains k, monotonic [input unit / output unit].
    branches
        Eigenvalues [1/s], axes ``[gain, branch]``; row 0 holds the poles at ``gains[0]``.
    """

    model: LinearModel
    output: str
    input: str
    gains: FloatArray
    branches: ComplexArray

    def closed_loop(self, gain: float) -> NDArray[np.float64]:
        """A_cl(k) = A − b k (1 + k d)⁻¹ c [1/s]."""
        return _closed_loop(self.model, self.output, self.input, gain)

    def branch_from(self, eigenvalue: complex) -> int:
        """Index of the branch that starts nearest ``eigenvalue`` (an open-loop pole [1/s])."""
        return int(np.argmin(np.abs(self.branches[0] - eigenvalue)))

    def crossings(self, tolerance: float = 1e-9) -> tuple[Crossing, ...]:
        """Every entry of a branch into the right half plane, ordered by |gain|.

        A branch crosses where its real part goes from below −``tolerance``·s
        to above +``tolerance``·s (s = max(1, |λ|)) between two grid gains,
        possibly through grid points inside that band; neutral roots that stay
        on the imaginary axis (heading, position) never count. The gain is
        refined by Brent's method on the real part of the closed-loop
        eigenvalue nearest the branch.

        Parameters
        ----------
        tolerance
            Relative band around Re λ = 0 [-].

        Returns
        -------
        tuple of Crossing
            One per real root or conjugate pair (the branch with Im λ ≥ 0);
            empty when no branch crosses over the grid.
        """
        found = []
        for branch in range(self.branches.shape[1]):
            path = self.branches[:, branch]
            band = tolerance * np.maximum(1.0, np.abs(path))
            last_stable = None  # grid index of the last point left of the band
            for i, value in enumerate(path.real):
                if value < -band[i]:
                    last_stable = i
                elif value > band[i] and last_stable is not None:
                    found.append(self._refine(branch, last_stable, i))
                    last_stable = None
        upper = [c for c in found if c.eigenvalue.imag >= 0.0]  # one per conjugate pair
        return tuple(sorted(upper, key=lambda c: abs(c.gain)))

    def _refine(self, branch: int, i: int, j: int) -> Crossing:
        k0, k1 = self.gains[i], self.gains[j]
        l0, l1 = self.branches[i, branch], self.branches[j, branch]

        def nearest(gain: float) -> complex:
            guess = l0 + (gain - k0) / (k1 - k0) * (l1 - l0)
            values = np.linalg.eigvals(self.closed_loop(gain))
            return complex(values[np.argmin(np.abs(values - guess))])

        gain = scipy.optimize.brentq(lambda k: nearest(k).real, k0, k1, xtol=1e-14, rtol=1e-10)
        return Crossing(branch, float(gain), nearest(gain))


def _closed_loop(model: LinearModel, output: str, input: str, gain: float) -> FloatArray:
    j, k = model.inputs.index(input), model.outputs.index(output)
    b, c, d = model.B[:, j], model.C[k], model.D[k, j]
    denominator = 1.0 + gain * d
    if abs(denominator) < 1e-12:
        raise ModelError(
            f"the loop {output} → {input} is an algebraic loop at k = {gain:g} (1 + k d = 0)"
        )
    return np.asarray(model.A - np.outer(b, c) * (gain / denominator))


def _track(values: list[ComplexArray]) -> ComplexArray:
    """Join eigenvalue sets into branches by a minimum-distance match to a linear prediction."""
    tracked = [values[0]]
    for i in range(1, len(values)):
        previous = tracked[-1]
        predicted = 2.0 * previous - tracked[-2] if i >= 2 else previous
        cost = np.abs(predicted[:, None] - values[i][None, :])
        _, columns = scipy.optimize.linear_sum_assignment(cost)
        tracked.append(values[i][columns])
    return np.array(tracked)


def root_locus(model: LinearModel, output: str, input: str, gains: ArrayLike) -> RootLocus:
    """Closed-loop eigenvalues of u = −k·y for each gain, in branches.

    Parameters
    ----------
    model
        Open-loop linear model.
    output
        Fed-back output (``"p"``), unit from ``model.outputs``.
    input
        Driven input (``"bodyflap_asym"``), unit from ``model.inputs``.
    gains
        Gains k [input unit / output unit], 1-D, strictly monotonic (start at
        0 for branches that begin at the open-loop poles; negative gains are
        positive feedback).

    Returns
    -------
    RootLocus
        Branches tracked by continuity.

    Raises
    ------
    ModelError
        For an unknown signal, a non-monotonic grid, or 1 + k d = 0 at a gain.
    """
    k = np.asarray(gains, dtype=float)
    steps = np.diff(k)
    if k.ndim != 1 or k.size < 2 or not (np.all(steps > 0) or np.all(steps < 0)):
        raise ModelError("root-locus gains must be a strictly monotonic 1-D array of ≥ 2 values")
    stack = np.array([_closed_loop(model, output, input, g) for g in k])
    return RootLocus(model, output, input, k, _track(list(np.linalg.eigvals(stack))))
