"""Linearization of a System at an operating point.

The Jacobians are taken in the Euler-angle chart of the state (u, v, w, p,
q, r, φ, θ, ψ, x_n, y_e, h, η, η̇), so the linear model has no redundant
quaternion component. Strategies are objects: :class:`ComplexStep` (exact to
round-off; the default) or :class:`CentralDifference`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np
from numpy.typing import NDArray

from flexflight.assembly.system import OperatingPoint, System
from flexflight.core.jacobian import central_difference, complex_step
from flexflight.linearize.linear_model import LinearModel
from flexflight.model.signals import SignalSet

FloatArray = NDArray[np.float64]


class JacobianMethod(Protocol):
    """A way to differentiate a batch function."""

    @property
    def name(self) -> str:
        """Name recorded in the linear model's diagnostics."""
        ...

    def jacobian(self, function: Any, x0: FloatArray) -> FloatArray:
        """∂f/∂x [m, n] at x0 [n]."""
        ...


@dataclass(frozen=True)
class ComplexStep:
    """Complex-step differentiation (needs an analytic right-hand side)."""

    name: str = "complex-step"

    def jacobian(self, function: Any, x0: FloatArray) -> FloatArray:
        return np.asarray(complex_step(function, x0))


@dataclass(frozen=True)
class CentralDifference:
    """Central differences with relative step ``step``."""

    step: float = 1e-6
    name: str = "central-difference"

    def jacobian(self, function: Any, x0: FloatArray) -> FloatArray:
        return np.asarray(central_difference(function, x0, self.step))


def linearize(
    system: System,
    point: OperatingPoint | Any,
    *,
    method: JacobianMethod | None = None,
    check: bool = True,
) -> LinearModel:
    """Linear model of ``system`` about ``point`` (an OperatingPoint or a TrimPoint).

    Parameters
    ----------
    method
        :class:`ComplexStep` (default) or :class:`CentralDifference`.
    check
        Also compute central differences and record the largest row-relative
        difference of the two Jacobians in ``diagnostics["fd_max_rel_diff"]``.
    """
    point = getattr(point, "point", point)
    jacobian_method: JacobianMethod = ComplexStep() if method is None else method
    n_x = len(system.chart_states)
    stacked = _stacked(system, point.time)
    z0 = np.concatenate([system.chart_from_state(point.state).real, point.input])
    jac = jacobian_method.jacobian(stacked, z0)
    diagnostics: dict[str, Any] = {"method": jacobian_method.name}
    if check:
        reference = CentralDifference().jacobian(stacked, z0)
        row_scale = np.max(np.abs(jac), axis=1, keepdims=True) + 1e-300
        diagnostics["fd_max_rel_diff"] = float(np.max(np.abs(jac - reference) / row_scale))
    return _model(system, point, jac, n_x, diagnostics)


def linearize_many(
    system: System, points: Sequence[OperatingPoint | Any], *, outputs: bool = True
) -> list[LinearModel]:
    """Linear models about many points at once (complex step through the batch axis).

    Equal to ``[linearize(system, p, check=False) for p in points]`` with one
    right-hand-side evaluation for all perturbations of all points. With
    ``outputs=False`` only A and B are computed (C and D are empty, no
    outputs), which is what eigen-analysis and flutter sweeps need.
    """
    points = [getattr(p, "point", p) for p in points]
    if not points:
        return []
    n_x = len(system.chart_states)
    z0 = np.array(
        [np.concatenate([system.chart_from_state(p.state).real, p.input]) for p in points]
    )
    k, n = z0.shape
    h = 1e-30
    perturbed = (z0[:, None, :] + 1j * h * np.eye(n)[None]).reshape(k * n, n)
    values = _stacked(system, 0.0, outputs)(perturbed)
    jacobians = np.imag(values).reshape(k, n, -1).transpose(0, 2, 1) / h
    return [
        _model(system, p, jac, n_x, {"method": "complex-step (batched)"}, outputs)
        for p, jac in zip(points, jacobians, strict=True)
    ]


def _stacked(system: System, time: float, outputs: bool = True) -> Any:
    """Map [k, n_x + n_u] chart states and inputs to [k, n_x (+ n_y)] derivatives (and outputs)."""
    n_x = len(system.chart_states)

    def stacked(z: NDArray[Any]) -> NDArray[Any]:
        xc, u = z[:, :n_x], z[:, n_x:]
        derivative = system.chart_rhs(time, xc, u)
        if not outputs:
            return np.asarray(derivative)
        x = system.state_from_chart(xc)
        return np.concatenate([derivative, system.output(time, x, u)], axis=-1)

    return stacked


def _model(
    system: System,
    point: OperatingPoint,
    jac: FloatArray,
    n_x: int,
    diagnostics: dict[str, Any],
    outputs: bool = True,
) -> LinearModel:
    return LinearModel(
        A=jac[:n_x, :n_x],
        B=jac[:n_x, n_x:],
        C=jac[n_x:, :n_x],
        D=jac[n_x:, n_x:],
        states=system.chart_states,
        inputs=system.inputs,
        outputs=system.outputs if outputs else SignalSet(()),
        point=point,
        diagnostics=diagnostics,
    )
