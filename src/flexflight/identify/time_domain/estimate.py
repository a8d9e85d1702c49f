"""What the results of the time-domain estimators (output error, filter error) share.

The accuracy of both comes from :func:`flexflight.identify.accuracy.information_accuracy`
on the information matrix of all unknowns (θ, and per maneuver the free x0 and biases):
unknowns the data cannot determine are listed by name in ``unidentifiable`` with infinite
Cramér–Rao bounds, and the result says so in ``message``, ``to_dict()`` and
:meth:`TimeDomainEstimate.require_converged`. ``converged`` stays the optimizer's verdict.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, ClassVar, Self

import numpy as np
from numpy.typing import NDArray

from flexflight.errors import ConvergenceError, IdentificationError
from flexflight.identify.accuracy import InformationAccuracy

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
        Cramér–Rao bounds sqrt(diag F⁻¹) of θ̂ [parameter units], shape (n_θ,); +inf for
        the parameters in ``unidentifiable``.
    covariance
        F⁻¹ over the global unknowns (initial states and biases marginalised out): the
        pseudo-inverse F⁺ of :mod:`flexflight.identify.accuracy`, +inf on the diagonal of
        unidentifiable unknowns.
    correlation
        Correlation ρ_ij of the global unknowns of ``covariance`` [-] (for unidentifiable
        unknowns the limit of :mod:`flexflight.identify.accuracy`, e.g. −1 for a and b of
        which only a + b enters).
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
        Whether the convergence criteria of the optimizer were met, and why it stopped
        (followed by ``identifiability`` when some unknown is not determined).
    method
        ``"gauss-newton"`` or ``"levenberg-marquardt"``.
    unidentifiable
        Unknowns the data cannot determine (θ names, ``"<maneuver>:x0[<state>]"``,
        ``"<maneuver>:bias[<output>]"``, ``"sigma[<input>]"``); empty when all are determined.
    identifiability
        Which combinations are undetermined and what to do; "" when all are determined.
    """

    LABEL: ClassVar[str] = "estimation"

    parameter_names: tuple[str, ...]
    estimate: FloatArray
    cramer_rao: FloatArray
    covariance: FloatArray
    correlation: FloatArray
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
    unidentifiable: tuple[str, ...]
    identifiability: str

    @property
    def values(self) -> dict[str, float]:
        """θ̂ by name [parameter units]."""
        return {n: float(v) for n, v in zip(self.parameter_names, self.estimate, strict=True)}

    @property
    def percentages(self) -> FloatArray:
        """Relative Cramér–Rao bounds 100·σ/|θ̂| [%] (inf for θ̂ = 0)."""
        return relative_percent(self.cramer_rao, self.estimate)

    @property
    def usable(self) -> bool:
        """Converged, and every unknown determined by the data."""
        return self.converged and not self.unidentifiable

    def require_converged(self) -> Self:
        """This result when it is :attr:`usable`.

        Raises
        ------
        ConvergenceError
            When the optimizer did not converge (the message).
        IdentificationError
            When it converged but the data do not determine ``unidentifiable``.
        """
        if not self.converged:
            raise ConvergenceError(f"{self.LABEL} did not converge: {self.message}")
        if self.unidentifiable:
            raise IdentificationError(
                f"{self.LABEL} converged, but {self.identifiability}; unidentifiable: "
                f"{list(self.unidentifiable)}"
            )
        return self

    def parameter_entries(self) -> dict[str, dict[str, float]]:
        """θ̂, its Cramér–Rao bound and the bound in % by name: the ``parameters`` entry of
        every ``to_dict()`` (estimators add their own keys)."""
        percent = self.percentages
        return {
            name: {
                "value": float(self.estimate[i]),
                "cramer_rao": float(self.cramer_rao[i]),
                "cramer_rao_percent": float(percent[i]),
            }
            for i, name in enumerate(self.parameter_names)
        }

    def verdict(self) -> dict[str, Any]:
        """Convergence and identifiability, the entries every ``to_dict()`` starts with."""
        return {
            "method": self.method,
            "converged": self.converged,
            "usable": self.usable,
            "message": self.message,
            "unidentifiable": list(self.unidentifiable),
            "identifiability": self.identifiability,
        }


def accuracy_fields(accuracy: InformationAccuracy, count: int, message: str) -> dict[str, Any]:
    """The accuracy fields of a :class:`TimeDomainEstimate` from the accuracy of all unknowns.

    Parameters
    ----------
    accuracy
        :func:`~flexflight.identify.accuracy.information_accuracy` of all unknowns.
    count
        Leading (global) unknowns kept in ``covariance`` and ``correlation``.
    message
        The optimizer's message; the identifiability diagnostic is appended.
    """
    diagnostic = accuracy.message
    return {
        "covariance": accuracy.covariance[:count, :count],
        "correlation": accuracy.correlation[:count, :count],
        "unidentifiable": accuracy.unidentifiable_names,
        "identifiability": diagnostic,
        "message": f"{message}; {diagnostic}" if diagnostic else message,
    }
