"""TimeHistory: named time histories of states, inputs and outputs."""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import xarray as xr
from numpy.typing import NDArray

from flexflight.errors import ModelError
from flexflight.io.results import INPUT_PREFIX, STATE_PREFIX, save_dataset
from flexflight.model.signals import SignalSet

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class TimeHistory:
    """Result of a simulation.

    Arrays have the axis order ``[time, run, signal]``; a single run has
    ``run`` of length 1.

    Parameters
    ----------
    times
        Sample times [s].
    states, inputs, outputs
        Values [n_t, n_runs, n_signals] (inputs are the applied totals,
        after actuator limits).
    state_names, input_names, output_names
        Named signals.
    attributes
        Provenance: aircraft, mass case, modes, method, step.
    """

    times: FloatArray
    states: FloatArray
    inputs: FloatArray
    outputs: FloatArray
    state_names: SignalSet
    input_names: SignalSet
    output_names: SignalSet
    attributes: dict[str, Any] = field(default_factory=dict)

    @property
    def n_runs(self) -> int:
        """Number of runs in the batch."""
        return int(self.states.shape[1])

    def signal(self, name: str, run: int = 0) -> FloatArray:
        """One output, input or state of one run, over time."""
        for names, values in (
            (self.output_names, self.outputs),
            (self.input_names, self.inputs),
            (self.state_names, self.states),
        ):
            if name in names:
                return np.asarray(values[:, run, names.index(name)])
        raise ModelError(f"no signal {name!r}; outputs are {list(self.output_names.names)[:20]}...")

    def to_xarray(self) -> xr.Dataset:
        """Dataset with dims (time, run); one variable per signal, units as attributes."""
        variables: dict[str, Any] = {}
        for prefix, names, values in (
            ("", self.output_names, self.outputs),
            (INPUT_PREFIX, self.input_names, self.inputs),
            (STATE_PREFIX, self.state_names, self.states),
        ):
            for k, signal in enumerate(names):
                variables[prefix + signal.name] = (
                    ("time", "run"),
                    values[:, :, k],
                    {"units": signal.unit, "description": signal.description},
                )
        attrs = {k: str(v) for k, v in self.attributes.items()}
        return xr.Dataset(
            variables,
            coords={"time": ("time", self.times, {"units": "s"}), "run": np.arange(self.n_runs)},
            attrs=attrs,
        )

    def to_dataframe(self, run: int = 0) -> pd.DataFrame:
        """Outputs and inputs of one run, indexed by time [s]."""
        data = {n: self.outputs[:, run, k] for k, n in enumerate(self.output_names.names)}
        data.update(
            {INPUT_PREFIX + n: self.inputs[:, run, k] for k, n in enumerate(self.input_names.names)}
        )
        return pd.DataFrame(data, index=pd.Index(self.times, name="time"))

    def save(self, path: str | os.PathLike[str]) -> Path:
        """Write to ``.nc`` (netCDF) or ``.csv``, atomically."""
        return save_dataset(self.to_xarray(), path)
