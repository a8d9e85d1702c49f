"""What time-domain estimators need from a model, and the measured maneuvers they fit.

:class:`ParameterizedModel` is the protocol of output error and of time-domain verification:
a model maps a batch of parameter vectors θ and initial states to output histories for one
:class:`ManeuverRecord`. The batch axis is how sensitivities are computed (one call with the
nominal and the perturbed θ together). :class:`LinearStructureModel` adapts a
:class:`~flexflight.identify.structures.linear_structure.LinearStructure`; the nonlinear flexible
aircraft has its own adapter.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol

import numpy as np
from numpy.typing import NDArray

from flexflight.errors import IdentificationError
from flexflight.identify.structures.linear_structure import LinearStructure
from flexflight.model.flight_data import FlightData

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class ManeuverRecord:
    """One maneuver's measured inputs and outputs on a uniform time base.

    Parameters
    ----------
    name
        Maneuver identifier (``"rudder_doublet_1"``).
    times
        Sample times [s], uniform, shape (n_t,).
    inputs
        Measured inputs (SI), shape (n_t, n_u), columns ``input_names``.
    outputs
        Measured outputs (SI), shape (n_t, n_y), columns ``output_names``.
    input_names, output_names
        Channel names of the columns.
    """

    name: str
    times: FloatArray
    inputs: FloatArray
    outputs: FloatArray
    input_names: tuple[str, ...]
    output_names: tuple[str, ...]

    def __post_init__(self) -> None:
        t = np.asarray(self.times, dtype=float)
        u = np.asarray(self.inputs, dtype=float)
        z = np.asarray(self.outputs, dtype=float)
        if t.ndim != 1 or t.size < 3:
            raise IdentificationError(
                f"maneuver {self.name!r}: times must be a vector of >= 3 samples, got {t.shape}"
            )
        step = np.diff(t)
        if np.any(step <= 0) or np.max(np.abs(step - step.mean())) > 1e-6 * step.mean():
            raise IdentificationError(
                f"maneuver {self.name!r}: times must be uniform and increasing; resample first"
            )
        for label, values, names in (
            ("inputs", u, self.input_names),
            ("outputs", z, self.output_names),
        ):
            if values.shape != (t.size, len(names)):
                raise IdentificationError(
                    f"maneuver {self.name!r}: {label} have shape {values.shape}, expected "
                    f"({t.size}, {len(names)}) for {list(names)}"
                )
            if not np.all(np.isfinite(values)):
                raise IdentificationError(f"maneuver {self.name!r}: {label} contain NaN or inf")
        for name, value in (("times", t), ("inputs", u), ("outputs", z)):
            value.setflags(write=False)
            object.__setattr__(self, name, value)
        object.__setattr__(self, "input_names", tuple(self.input_names))
        object.__setattr__(self, "output_names", tuple(self.output_names))

    @property
    def sample_interval(self) -> float:
        """Δt [s]."""
        return float(self.times[1] - self.times[0])

    @classmethod
    def from_flight_data(
        cls,
        data: FlightData,
        inputs: Sequence[str],
        outputs: Sequence[str],
        maneuver: str | None = None,
    ) -> ManeuverRecord:
        """Columns of a :class:`FlightData`, the whole record or one named maneuver."""
        keep = np.ones(data.times.size, dtype=bool)
        name = str(data.metadata.get("source", "record"))
        if maneuver is not None:
            segment = data.maneuver(maneuver)
            keep = (data.times >= segment.start) & (data.times <= segment.end)
            name = maneuver
        return cls(
            name=name,
            times=data.times[keep],
            inputs=np.column_stack([data.channel(n)[keep] for n in inputs]),
            outputs=np.column_stack([data.channel(n)[keep] for n in outputs]),
            input_names=tuple(inputs),
            output_names=tuple(outputs),
        )


class ParameterizedModel(Protocol):
    """A model whose outputs depend on estimable parameters θ and initial states.

    ``parameter_names`` are the estimable (free) parameters in θ order; ``initial_names``
    the states whose value at the start of a maneuver may be estimated per maneuver.
    """

    @property
    def parameter_names(self) -> tuple[str, ...]: ...

    @property
    def initial_names(self) -> tuple[str, ...]: ...

    @property
    def input_names(self) -> tuple[str, ...]: ...

    @property
    def output_names(self) -> tuple[str, ...]: ...

    @property
    def start(self) -> FloatArray:
        """Nominal θ, shape (n_θ,)."""
        ...

    def simulate(
        self, theta: FloatArray, initial: FloatArray, record: ManeuverRecord
    ) -> FloatArray:
        """Outputs, shape (b, n_t, n_y), for θ (b, n_θ) and initial states (b, n_x0)."""
        ...


@dataclass(frozen=True)
class LinearStructureModel:
    """A :class:`LinearStructure` as a :class:`ParameterizedModel` (θ = its free parameters)."""

    structure: LinearStructure

    @property
    def parameter_names(self) -> tuple[str, ...]:
        return self.structure.free_names

    @property
    def initial_names(self) -> tuple[str, ...]:
        return self.structure.states

    @property
    def input_names(self) -> tuple[str, ...]:
        return self.structure.inputs

    @property
    def output_names(self) -> tuple[str, ...]:
        return self.structure.outputs

    @property
    def start(self) -> FloatArray:
        return np.array([p.value for p in self.structure.parameters if p.free], dtype=float)

    def simulate(
        self, theta: FloatArray, initial: FloatArray, record: ManeuverRecord
    ) -> FloatArray:
        if record.input_names != self.input_names:
            raise IdentificationError(
                f"maneuver {record.name!r} has inputs {list(record.input_names)}; the model "
                f"needs {list(self.input_names)} in that order"
            )
        return self.structure.simulate(theta, record.times, record.inputs, initial)
