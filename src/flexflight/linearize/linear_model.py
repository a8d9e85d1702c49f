"""LinearModel: A, B, C, D with named states, inputs and outputs."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np
from numpy.typing import NDArray

from flexflight.assembly.system import OperatingPoint
from flexflight.core.arrays import read_only
from flexflight.errors import ModelError
from flexflight.model.signals import Signal, SignalSet

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class LinearModel:
    """ẋ = A x + B u, y = C x + D u about an operating point (perturbations, SI).

    Parameters
    ----------
    A, B, C, D
        System matrices (kept as read-only copies).
    states, inputs, outputs
        Named signals of x, u and y.
    point
        Operating point of the linearization (full nonlinear state).
    diagnostics
        Method and, when checked, the largest relative difference to central
        differences (``fd_max_rel_diff``).
    """

    A: FloatArray
    B: FloatArray
    C: FloatArray
    D: FloatArray
    states: SignalSet
    inputs: SignalSet
    outputs: SignalSet
    point: OperatingPoint | None = None
    diagnostics: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        for name in ("A", "B", "C", "D"):
            object.__setattr__(self, name, read_only(getattr(self, name)))
        n, m, p = len(self.states), len(self.inputs), len(self.outputs)
        for name, matrix, shape in (
            ("A", self.A, (n, n)),
            ("B", self.B, (n, m)),
            ("C", self.C, (p, n)),
            ("D", self.D, (p, m)),
        ):
            if np.shape(matrix) != shape:
                raise ModelError(
                    f"LinearModel.{name} has shape {np.shape(matrix)}, expected {shape}"
                )

    def eigenvalues(self) -> NDArray[np.complex128]:
        """Eigenvalues of A [1/s]."""
        return np.asarray(np.linalg.eigvals(self.A))

    def select(
        self,
        *,
        states: Sequence[str] | None = None,
        inputs: Sequence[str] | None = None,
        outputs: Sequence[str] | None = None,
    ) -> LinearModel:
        """Sub-model with the named states (truncation), inputs and outputs."""
        xs = self.states.indices(states) if states is not None else list(range(len(self.states)))
        us = self.inputs.indices(inputs) if inputs is not None else list(range(len(self.inputs)))
        ys = (
            self.outputs.indices(outputs) if outputs is not None else list(range(len(self.outputs)))
        )
        return replace(
            self,
            A=self.A[np.ix_(xs, xs)],
            B=self.B[np.ix_(xs, us)],
            C=self.C[np.ix_(ys, xs)],
            D=self.D[np.ix_(ys, us)],
            states=SignalSet(tuple(self.states.signals[i] for i in xs)),
            inputs=SignalSet(tuple(self.inputs.signals[i] for i in us)),
            outputs=SignalSet(tuple(self.outputs.signals[i] for i in ys)),
        )

    def change_states(self, names: Sequence[str], tolerance: float = 1e-9) -> LinearModel:
        """Express the model in new states, each an existing state or an output.

        Each new state is a row of the identity (existing state) or the state
        part of an output (its C row, e.g. ``beta`` in still air: gust inputs,
        which also move the output through D, are not part of the new state).
        States not spanned by the new
        ones must be ignorable (no new state depends on them, like heading and
        position in still air); otherwise a ModelError names the coupling.
        Outputs that read a dropped state are removed.
        """
        rows = []
        signals: list[Signal] = []
        for name in names:
            if name in self.states:
                rows.append(np.eye(len(self.states))[self.states.index(name)])
                signals.append(self.states.signals[self.states.index(name)])
            elif name in self.outputs:
                k = self.outputs.index(name)
                rows.append(self.C[k])
                signals.append(self.outputs.signals[k])
            else:
                raise ModelError(f"{name!r} is neither a state nor an output")
        T = np.array(rows)
        # complete T to an invertible P with unit rows of states outside its span
        complement: list[FloatArray] = []
        for i in range(len(self.states)):
            trial = np.vstack([T, *complement, np.eye(len(self.states))[i]])
            if np.linalg.matrix_rank(trial, tol=1e-10) == trial.shape[0]:
                complement.append(np.eye(len(self.states))[i])
        P = np.vstack([T, *complement]) if complement else T
        if P.shape[0] != len(self.states):
            raise ModelError(f"new states {list(names)} are not independent")
        Pinv = np.linalg.inv(P)
        A = P @ self.A @ Pinv
        C = self.C @ Pinv
        k = len(names)
        scale = max(1.0, float(np.max(np.abs(A))))
        coupling = float(np.max(np.abs(A[:k, k:]), initial=0.0))
        if coupling > tolerance * scale:
            dropped = [self.states.names[int(np.argmax(r))] for r in complement]
            raise ModelError(
                f"states {dropped} are not ignorable: coupling {coupling:.3e} into the new states"
            )
        # outputs that read a dropped state (heading, position ...) leave the model
        kept = [i for i in range(len(self.outputs)) if not np.any(np.abs(C[i, k:]) > tolerance)]
        return replace(
            self,
            A=A[:k, :k],
            B=(P @ self.B)[:k],
            C=C[np.ix_(kept, range(k))],
            D=self.D[kept],
            states=SignalSet(tuple(signals)),
            outputs=SignalSet(tuple(self.outputs.signals[i] for i in kept)),
        )

    def to_control(self) -> Any:
        """python-control ``StateSpace`` with the signal names."""
        import control

        return control.ss(
            self.A,
            self.B,
            self.C,
            self.D,
            states=list(self.states.names),
            inputs=list(self.inputs.names),
            outputs=list(self.outputs.names),
        )

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict: names and matrices as nested lists."""
        return {
            "states": list(self.states.names),
            "inputs": list(self.inputs.names),
            "outputs": list(self.outputs.names),
            "A": self.A.tolist(),
            "B": self.B.tolist(),
            "C": self.C.tolist(),
            "D": self.D.tolist(),
            "diagnostics": self.diagnostics,
        }
