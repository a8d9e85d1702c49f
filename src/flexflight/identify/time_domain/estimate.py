"""What the results of the time-domain estimators (output error, filter error) share."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import ClassVar, Self

import numpy as np
from numpy.typing import NDArray

from flexflight.errors import ConvergenceError

FloatArray = NDArray[np.float64]


def relative_percent(sigma: FloatArray, value: FloatArray) -> FloatArray:
    """``100 σ/|θ|`` [%] (inf where θ = 0)."""
    with np.errstate(divide="ignore"):
        return np.asarray(100.0 * sigma / np.abs(value))


@dataclass(frozen=True)
class TimeDomainEstimate:
    """Estimates, bounds, per-maneuver unknowns and convergence of a time-domain estimator.

    Parameters
    ----------
    parameter_names
        Names of θ (the model parameters shared by the maneuvers).
    estimate
        θ̂ [parameter units], shape (n_θ,).
    cramer_rao
        Cramér–Rao bounds sqrt(diag F⁻¹) of θ̂ [parameter units], shape (n_θ,).
    covariance
        F⁻¹ over the global unknowns (initial states and biases marginalised out).
    fitted_outputs
        Outputs in the cost, in the order of the biases.
    initial_names
        Model states of ``initial``.
    free_initial
        The states whose x0 was estimated per maneuver.
    initial, initial_cramer_rao
        Maneuver → x0 [state units] and its CR bounds (0 where held), shape (n_x0,).
    biases, bias_cramer_rao
        Maneuver → output biases [output units] and their CR bounds (0 when not estimated),
        shape (n_fit,).
    cost_history
        J (negative log-likelihood without the 2π constant) at the start and after every
        accepted step [-].
    iterations
        Accepted steps.
    converged, message
        Whether the convergence criteria were met, and why it stopped.
    method
        ``"gauss-newton"`` or ``"levenberg-marquardt"``.
    """

    LABEL: ClassVar[str] = "estimation"

    parameter_names: tuple[str, ...]
    estimate: FloatArray
    cramer_rao: FloatArray
    covariance: FloatArray
    fitted_outputs: tuple[str, ...]
    initial_names: tuple[str, ...]
    free_initial: tuple[str, ...]
    initial: Mapping[str, FloatArray]
    initial_cramer_rao: Mapping[str, FloatArray]
    biases: Mapping[str, FloatArray]
    bias_cramer_rao: Mapping[str, FloatArray]
    cost_history: tuple[float, ...]
    iterations: int
    converged: bool
    message: str
    method: str

    @property
    def values(self) -> dict[str, float]:
        """θ̂ by name [parameter units]."""
        return {n: float(v) for n, v in zip(self.parameter_names, self.estimate, strict=True)}

    @property
    def percentages(self) -> FloatArray:
        """Relative Cramér–Rao bounds 100·σ/|θ̂| [%] (inf for θ̂ = 0)."""
        return relative_percent(self.cramer_rao, self.estimate)

    @property
    def correlation(self) -> FloatArray:
        """Correlation ρ_ij = P_ij/sqrt(P_ii P_jj) of the global unknowns of ``covariance``."""
        scale = np.sqrt(np.diag(self.covariance))
        return np.asarray(self.covariance / np.outer(scale, scale))

    def require_converged(self) -> Self:
        """This result, or :class:`ConvergenceError` with the message when it did not converge."""
        if not self.converged:
            raise ConvergenceError(f"{self.LABEL} did not converge: {self.message}")
        return self
