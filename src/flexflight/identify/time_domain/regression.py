"""Equation error: least squares, stepwise regression, regressors from measured states.

``shared/notes/system-identification.md`` §2.8 (SIDPAC ``lesq``, ``swr``): for ``z = X θ + v``

* ``θ̂ = (XᵀX)⁻¹ Xᵀ z``, ``s² = vᵀv/(N − p)``, ``Cov = s² (XᵀX)⁻¹``;
* coloured residuals (§2.7, regression form): ``Cov = (XᵀX)⁻¹ Xᵀ R̂_vv X (XᵀX)⁻¹``
  (:mod:`flexflight.identify.time_domain.coloured_residuals`);
* ``R² = 1 − vᵀv / Σ(z − z̄)²`` and ``PRESS = Σ (v_i / (1 − h_ii))²`` (leave-one-out
  prediction error, h_ii the diagonal of the hat matrix).

Stepwise regression alternates forward selection (add the candidate with the largest partial
F above ``f_enter``) and backward elimination (drop the weakest selected term whose partial F
falls below ``f_remove``), with ``F = (SSE_without − SSE_with) / s²_with``.
:func:`equation_error` builds the regressors of one state equation (``ṗ = L_β β + L_p p + …``)
from a maneuver, with ``ṗ`` from a Savitzky–Golay smoothing differentiator, for output-error
starting values.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.signal import savgol_filter

from flexflight.errors import IdentificationError
from flexflight.identify.structures.parameterized_model import ManeuverRecord
from flexflight.identify.time_domain.coloured_residuals import coloured_information

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class RegressionResult:
    """A least-squares fit ``z ≈ X θ``.

    Parameters
    ----------
    names
        Regressor names, the order of ``estimate``.
    estimate
        θ̂ [z unit / regressor unit], shape (p,).
    standard_errors
        sqrt(diag(s² (XᵀX)⁻¹)), shape (p,).
    standard_errors_corrected
        Coloured-residual standard errors sqrt(diag((XᵀX)⁻¹ Xᵀ R̂_vv X (XᵀX)⁻¹)), (p,).
    s2
        Residual variance vᵀv/(N − p) [z unit²].
    r_squared
        Coefficient of determination [-].
    press
        Predicted residual sum of squares [z unit²].
    residuals
        v = z − X θ̂, shape (N,).
    """

    names: tuple[str, ...]
    estimate: FloatArray
    standard_errors: FloatArray
    standard_errors_corrected: FloatArray
    s2: float
    r_squared: float
    press: float
    residuals: FloatArray

    @property
    def values(self) -> dict[str, float]:
        """θ̂ by name."""
        return {n: float(v) for n, v in zip(self.names, self.estimate, strict=True)}


def least_squares(
    regressors: ArrayLike,
    measured: ArrayLike,
    names: Sequence[str],
    *,
    residual_lags: int | None = None,
) -> RegressionResult:
    """Ordinary least squares with conventional and coloured-residual standard errors.

    Parameters
    ----------
    regressors
        X, shape (N, p), columns ``names``.
    measured
        z, shape (N,).
    names
        Column names (p).
    residual_lags
        Truncation lag [samples] of the coloured-residual correction; None: automatic.
    """
    x = np.asarray(regressors, dtype=float)
    z = np.asarray(measured, dtype=float)
    if x.ndim != 2 or z.shape != (x.shape[0],) or x.shape[1] != len(names):
        raise IdentificationError(
            f"least_squares: regressors {x.shape} and measured {z.shape} must be (N, p) and "
            f"(N,) with p = len(names) = {len(names)}"
        )
    if not (np.all(np.isfinite(x)) and np.all(np.isfinite(z))):
        raise IdentificationError("least_squares: regressors or measured contain NaN or inf")
    n, p = x.shape
    if n <= p or np.linalg.matrix_rank(x) < p:
        raise IdentificationError(
            f"least_squares: {n} samples of {p} regressors {list(names)} are rank deficient; "
            "drop dependent regressors or add data"
        )
    estimate, *_ = np.linalg.lstsq(x, z, rcond=None)
    v = z - x @ estimate
    inverse = np.linalg.inv(x.T @ x)
    s2 = float(v @ v / (n - p))
    hat = np.einsum("ij,jk,ik->i", x, inverse, x)
    middle = coloured_information(x[:, None, :], v[:, None], np.ones(1), residual_lags)
    corrected = inverse @ middle @ inverse
    spread = float(np.sum((z - z.mean()) ** 2))
    return RegressionResult(
        names=tuple(names),
        estimate=estimate,
        standard_errors=np.sqrt(s2 * np.diag(inverse)),
        standard_errors_corrected=np.sqrt(np.abs(np.diag(corrected))),
        s2=s2,
        r_squared=1.0 - float(v @ v) / spread if spread > 0 else 1.0,
        press=float(np.sum((v / (1.0 - hat)) ** 2)),
        residuals=v,
    )


@dataclass(frozen=True)
class StepwiseStep:
    """One change of the model in a stepwise regression.

    Parameters
    ----------
    action
        ``"add"`` or ``"remove"``.
    name
        The regressor added or removed.
    partial_f
        Its partial F statistic at that moment [-].
    r_squared
        R² after the change [-].
    s2
        Residual variance after the change.
    """

    action: str
    name: str
    partial_f: float
    r_squared: float
    s2: float


@dataclass(frozen=True)
class StepwiseResult:
    """Selected regressors, the final fit and how it was reached."""

    selected: tuple[str, ...]
    fit: RegressionResult
    history: tuple[StepwiseStep, ...]


def _sse(x: FloatArray, z: FloatArray, columns: Sequence[int]) -> float:
    if not columns:
        return float(z @ z)
    solution, *_ = np.linalg.lstsq(x[:, list(columns)], z, rcond=None)
    v = z - x[:, list(columns)] @ solution
    return float(v @ v)


def stepwise_regression(
    regressors: ArrayLike,
    measured: ArrayLike,
    names: Sequence[str],
    *,
    always: Sequence[str] = (),
    f_enter: float = 4.0,
    f_remove: float = 4.0,
    max_steps: int = 100,
) -> StepwiseResult:
    """Forward selection with backward elimination by partial F (SIDPAC ``swr`` style).

    Parameters
    ----------
    regressors, measured, names
        As :func:`least_squares`; the candidate pool.
    always
        Regressors kept in every model (e.g. a bias column).
    f_enter, f_remove
        Partial-F thresholds to add and to remove a term (f_remove ≤ f_enter avoids cycling).
    max_steps
        Most changes.
    """
    x = np.asarray(regressors, dtype=float)
    z = np.asarray(measured, dtype=float)
    names = tuple(names)
    unknown = [n for n in always if n not in names]
    if unknown or f_remove > f_enter:
        raise IdentificationError(
            f"stepwise_regression: always {unknown} not among {list(names)}, or "
            f"f_remove={f_remove} > f_enter={f_enter}"
        )
    n = x.shape[0]
    chosen = [names.index(a) for a in always]
    history: list[StepwiseStep] = []
    total = float(np.sum((z - z.mean()) ** 2))
    for _ in range(max_steps):
        sse = _sse(x, z, chosen)
        best, best_f = -1, f_enter
        for j in (j for j in range(len(names)) if j not in chosen):
            with_j = _sse(x, z, [*chosen, j])
            f = (sse - with_j) / (with_j / (n - len(chosen) - 1))
            if f > best_f:
                best, best_f = j, f
        if best < 0:
            break
        chosen.append(best)
        sse = _sse(x, z, chosen)
        s2 = sse / (n - len(chosen))
        history.append(StepwiseStep("add", names[best], best_f, 1 - sse / total, s2))
        while True:
            removable = [j for j in chosen if names[j] not in always]
            f_values = [(_sse(x, z, [c for c in chosen if c != j]) - sse) / s2 for j in removable]
            if not f_values or min(f_values) >= f_remove:
                break
            weakest = removable[int(np.argmin(f_values))]
            chosen.remove(weakest)
            sse = _sse(x, z, chosen)
            s2 = sse / (n - len(chosen))
            history.append(
                StepwiseStep("remove", names[weakest], min(f_values), 1 - sse / total, s2)
            )
    order = sorted(chosen)
    fit = least_squares(x[:, order], z, [names[j] for j in order])
    return StepwiseResult(selected=fit.names, fit=fit, history=tuple(history))


def smoothed_derivative(values: ArrayLike, interval: float, window: float = 0.2) -> FloatArray:
    """Time derivative by a cubic Savitzky–Golay differentiator.

    Parameters
    ----------
    values
        Samples, shape (N,).
    interval
        Δt [s].
    window
        Smoothing window [s] (odd number of samples ≥ 5 is taken).
    """
    length = max(5, round(window / interval) | 1)
    return np.asarray(
        savgol_filter(np.asarray(values, dtype=float), length, 3, deriv=1, delta=interval)
    )


def equation_error(
    record: ManeuverRecord,
    derivative_of: str,
    regressors: Mapping[str, str],
    *,
    bias: str | None = "bias",
    window: float = 0.2,
) -> RegressionResult:
    """Least squares of one state equation from measured channels (output-error starts).

    ``d(derivative_of)/dt = Σ θ_k · channel_k (+ bias)``, e.g. ``ṗ = L_β β + L_p p + L_r r +
    L_δ δ_a`` with ``regressors = {"L_beta": "beta", "L_p": "p", "L_r": "r", "L_da": "da"}``.

    Parameters
    ----------
    record
        Maneuver with the channels among its outputs or inputs.
    derivative_of
        Output channel whose smoothed derivative is the dependent variable.
    regressors
        Parameter name → channel name (an output or input of ``record``).
    bias
        Name of a constant regressor, or None for none.
    window
        Smoothing window of the differentiator [s].
    """
    channels = dict(zip(record.output_names, record.outputs.T, strict=True))
    channels.update(zip(record.input_names, record.inputs.T, strict=True))
    wanted = [derivative_of, *regressors.values()]
    missing = [c for c in wanted if c not in channels]
    if missing:
        raise IdentificationError(
            f"equation_error: maneuver {record.name!r} has no channels {missing}; it has "
            f"{sorted(channels)}"
        )
    z = smoothed_derivative(channels[derivative_of], record.sample_interval, window)
    columns = [channels[c] for c in regressors.values()]
    names = list(regressors)
    if bias is not None:
        columns.append(np.ones_like(z))
        names.append(bias)
    return least_squares(np.column_stack(columns), z, names)
