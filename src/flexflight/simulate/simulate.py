"""Time simulation of a System from an operating point.

Inputs are increments on the operating point's inputs, given per input name
as arrays on the time grid (``[n_t]`` or ``[n_t, n_runs]``) or as functions
of the time array. Control commands are limited in position and rate by the
aircraft's actuator limits before they reach the model. Many runs go through
the batch axis at once.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
import scipy.integrate
from numpy.typing import ArrayLike, NDArray

from flexflight.assembly.system import OperatingPoint, System
from flexflight.core.integrators import rk4
from flexflight.errors import FlexflightError, FlightEnvelopeError, ModelError
from flexflight.simulate.time_history import TimeHistory

FloatArray = NDArray[np.float64]
InputSpec = ArrayLike | Callable[[FloatArray], ArrayLike]


class SimulationError(FlexflightError, RuntimeError):
    """A simulation left the model's domain (non-finite state, outside the atmosphere, no
    airspeed); the message names the time and the state, and :attr:`history` keeps what was
    computed up to the last good sample."""

    def __init__(self, message: str, history: TimeHistory) -> None:
        super().__init__(message)
        self.history = history


Progress = Callable[[float], None]


@dataclass(frozen=True)
class RK4:
    """Deterministic fixed-step classical Runge-Kutta.

    Parameters
    ----------
    step
        Integration step [s] (0.005 s = 200 Hz).
    compiled
        Integrate with the numba kernel of :mod:`flexflight.assembly.compiled`
        (needs ``flexflight[fast]``); equal to the numpy path to round-off.
    input_hold
        ``"zero-order"``: each step holds the input of its first sample (a digital command
        updated at the step). ``"linear"``: inputs interpolated linearly between the samples
        (the mid-step stages see the mean of the step's two samples, the last stage the next
        sample), the model of a continuous input recorded at the step; what
        :class:`~flexflight.identify.structures.aircraft_model.AircraftModel` assumes of a
        flight record by default.
    """

    step: float = 0.005
    compiled: bool = False
    input_hold: Literal["zero-order", "linear"] = "zero-order"

    def __post_init__(self) -> None:
        if not self.step > 0:
            raise ModelError(f"RK4 step must be positive [s], got {self.step}")
        if self.input_hold not in ("zero-order", "linear"):
            raise ModelError(
                f"RK4 input_hold: expected 'zero-order' or 'linear', got {self.input_hold!r}"
            )


@dataclass(frozen=True)
class Adaptive:
    """Adaptive integration by :func:`scipy.integrate.solve_ivp`, inputs interpolated linearly.

    Parameters
    ----------
    method
        solve_ivp method name (``RK45``, ``DOP853``, ``LSODA`` ...).
    rtol, atol
        Tolerances.
    sample
        Output sample interval [s].
    """

    method: str = "DOP853"
    rtol: float = 1e-8
    atol: float = 1e-10
    sample: float = 0.01


def simulate(
    system: System,
    initial: OperatingPoint | Any,
    duration: float,
    inputs: Mapping[str, InputSpec] | None = None,
    *,
    method: RK4 | Adaptive | None = None,
    limits: bool = True,
    progress: Progress | None = None,
    outputs: Sequence[str] | None = None,
) -> TimeHistory:
    """Simulate ``system`` for ``duration`` [s] from ``initial`` (OperatingPoint or TrimPoint).

    Parameters
    ----------
    inputs
        Increments on the initial inputs by input name [rad, -, m/s]. An aircraft whose lag
        states have control columns has ``<control>_rate`` inputs [rad/s], and one whose lag
        states have the gust column a ``gust_w_rate`` input [m/s^2]; those not given are the
        time derivative of the control's (the gust's) command.
    limits
        Apply control deflection and rate limits.
    progress
        Called with the completed fraction (0..1) during the run.
    outputs
        Names of the outputs to keep (``system.outputs``), in that order; None keeps all.
        An envelope or Monte Carlo batch that needs a few signals stores only those
        (the compiled RK4 writes only them).
    """
    point = getattr(initial, "point", initial)
    method = RK4() if method is None else method
    columns = _output_columns(system, outputs)
    step = method.step if isinstance(method, RK4) else method.sample
    if not duration > 0:
        raise ModelError(f"duration must be positive [s], got {duration}")
    times = np.arange(0.0, duration + step / 2, step)
    x0 = np.atleast_2d(np.asarray(point.state, dtype=float))
    commands = _commands(system, point, times, inputs or {}, x0.shape[0])
    if limits:
        commands = _limit(system, times, commands)
    _input_rates(system, times, commands, inputs or {})
    runs = commands.shape[1]
    x0 = np.broadcast_to(x0, (runs, x0.shape[1])).copy()
    stop: str | None = None
    if isinstance(method, RK4):
        _check_step(system, method.step)
        linear = method.input_hold == "linear"
        if method.compiled:
            integrator = _compiled_integrator(system, columns, linear)
            n_outputs: int | None = len(system.outputs) if columns is None else len(columns)
        else:
            integrator, n_outputs = _numpy_integrator(system, linear), None
        states, values, stop = _with_progress(integrator, times, x0, commands, progress, n_outputs)
    else:
        states, values = _adaptive(system, times, x0, commands, method), None
    if stop is not None:
        good = int(np.argmax(~np.all(np.isfinite(states), axis=(1, 2)))) or times.size
        kept = None
        while kept is None:  # the last samples reached may lie outside the envelope themselves
            try:
                kept = _history(
                    system, method, times[:good], states[:good], commands[:good], columns
                )
            except FlightEnvelopeError:
                if good == 1:
                    raise
                good -= 1
        raise SimulationError(f"{stop}; kept 0 to {times[good - 1]:.6g} s", kept)
    return _history(system, method, times, states, commands, columns, values)


def _output_columns(system: System, outputs: Sequence[str] | None) -> list[int] | None:
    """Positions in ``system.outputs`` of the output names asked for (None: all), checked."""
    if outputs is None:
        return None
    names = system.outputs.names
    if isinstance(outputs, str):
        raise ModelError(
            f"outputs: expected a sequence of output names, got the string {outputs!r}"
        )
    for name in outputs:
        if name not in names:
            raise ModelError(
                f"outputs: unknown output {name!r}; the outputs are {', '.join(names)}"
            )
    repeated = sorted({name for name in outputs if list(outputs).count(name) > 1})
    if repeated:
        raise ModelError(f"outputs: {', '.join(map(repr, repeated))} given more than once")
    return [names.index(name) for name in outputs]


def _history(
    system: System,
    method: RK4 | Adaptive,
    times: FloatArray,
    states: FloatArray,
    inputs: FloatArray,
    columns: list[int] | None,
    outputs: FloatArray | None = None,
) -> TimeHistory:
    """The time history; ``outputs`` [n_t, n_runs, n_c] (those at ``columns`` of
    ``system.outputs``, all for None) are evaluated here when not given."""
    if outputs is None:
        outputs = system.output(0.0, states, inputs)
        if columns is not None:
            outputs = np.ascontiguousarray(outputs[..., columns])
    names = (
        system.outputs
        if columns is None
        else system.outputs.subset(system.outputs.names[c] for c in columns)
    )
    return TimeHistory(
        times=times,
        states=states,
        inputs=inputs,
        outputs=outputs,
        state_names=system.states,
        input_names=system.inputs,
        output_names=names,
        attributes={
            "aircraft": system.aircraft.name,
            "mass_case": system.mass_case,
            "dynamic_modes": ",".join(system.dynamic_modes),
            "quasi_static_modes": ",".join(system.quasi_static_modes),
            "method": repr(method),
        },
    )


def _commands(
    system: System,
    point: OperatingPoint,
    times: FloatArray,
    inputs: Mapping[str, InputSpec],
    runs: int,
) -> FloatArray:
    """Total inputs [n_t, n_runs, n_u]: operating point plus increments."""
    increments = {}
    for name, spec in inputs.items():
        system.inputs.index(name)
        values = np.asarray(spec(times) if callable(spec) else spec, dtype=float)
        if values.ndim == 0:
            raise ModelError(
                f"input {name!r}: got the single value {values.item():g}; expected "
                f"{times.size} samples (or [n_t, n_runs]) or a function of the time array"
            )
        if values.shape[0] != times.size or values.ndim > 2:
            raise ModelError(
                f"input {name!r}: expected {times.size} samples (or [n_t, n_runs]), "
                f"got shape {values.shape}"
            )
        increments[name] = values.reshape(times.size, -1)
        runs = max(runs, increments[name].shape[1])
    base = np.atleast_2d(np.asarray(point.input, dtype=float))
    commands = np.broadcast_to(base, (times.size, runs, base.shape[-1])).copy()
    for name, values in increments.items():
        if values.shape[1] not in (1, runs):
            raise ModelError(f"input {name!r} has {values.shape[1]} runs, others have {runs}")
        commands[:, :, system.inputs.index(name)] += values
    return commands


def _input_rates(
    system: System, times: FloatArray, commands: FloatArray, given: Mapping[str, InputSpec]
) -> None:
    """Fill each ``<control>_rate`` and the ``gust_w_rate`` input (the drives of aerodynamic
    lag states on control and gust columns, :mod:`flexflight.model.aerodynamic_lags`) that
    ``given`` does not name with the time derivative of that input's command [rad/s, m/s^2]
    (central differences on the sample times, one-sided at the ends), in place."""
    if times.size < 2:
        return
    names = system.inputs.names
    for source in (*(c.name for c in system.aircraft.controls), "gust_w"):
        name = f"{source}_rate"
        if name in names and name not in given:
            rate = np.gradient(commands[:, :, names.index(source)], times, axis=0)
            commands[:, :, names.index(name)] = rate


def _limit(system: System, times: FloatArray, commands: FloatArray) -> FloatArray:
    """Clip control commands to deflection limits, then to rate limits."""
    limited = commands.copy()
    for k, control in enumerate(system.aircraft.controls):
        column = np.clip(limited[:, :, k], control.minimum, control.maximum)
        if np.isfinite(control.rate_limit):
            for i in range(1, times.size):
                max_step = control.rate_limit * (times[i] - times[i - 1])
                column[i] = np.clip(column[i], column[i - 1] - max_step, column[i - 1] + max_step)
        limited[:, :, k] = column
    for k, engine in enumerate(system.aircraft.engines, start=len(system.aircraft.controls)):
        limited[:, :, k] = np.clip(limited[:, :, k], engine.throttle_min, engine.throttle_max)
    return limited


Integrator = Callable[[FloatArray, FloatArray, FloatArray, FloatArray, FloatArray | None], None]
"""(times, x0, commands, states, outputs) -> None: integrates into ``states``
[n_t, n_runs, n_x] and, when ``outputs`` [n_t, n_runs, n_y] is given (integrators that
evaluate them in their step loop), the outputs into it; both are views into the arrays of
the whole run, so that no chunk is copied."""


def _numpy_integrator(system: System, linear_inputs: bool) -> Integrator:
    def integrate(
        times: FloatArray,
        x0: FloatArray,
        commands: FloatArray,
        states: FloatArray,
        outputs: FloatArray | None,
    ) -> None:
        middle = 0.5 * (commands[:-1] + commands[1:]) if linear_inputs else None
        states[...] = rk4(system.rhs, times, x0, commands, midpoint_inputs=middle)

    return integrate


def _compiled_integrator(
    system: System, columns: list[int] | None, linear_inputs: bool
) -> Integrator:
    # numba only on first use
    from flexflight.assembly.compiled import (
        compiled_parameters,
        rk4_compiled,
        rk4_outputs_compiled,
    )

    params = compiled_parameters(system.params)  # once, not per progress chunk

    def integrate(
        times: FloatArray,
        x0: FloatArray,
        commands: FloatArray,
        states: FloatArray,
        outputs: FloatArray | None,
    ) -> None:
        if outputs is None:
            rk4_compiled(params, times, x0, commands, linear_inputs, out=states)
        else:
            rk4_outputs_compiled(
                params, times, x0, commands, linear_inputs, out=(states, outputs), columns=columns
            )

    return integrate


RK4_STABILITY = 2.0 * np.sqrt(2.0)
"""|λ| Δt on the imaginary axis beyond which classical RK4 amplifies an undamped mode [-]."""


def _check_step(system: System, step: float) -> None:
    """Warn when ``step`` [s] is beyond RK4's stability limit for the fastest dynamic mode."""
    elastic = system.aircraft.elastic
    if elastic is None or not system.dynamic_modes:
        return
    frequencies = {m.name: m.frequency for m in elastic.modes}
    fastest = max(frequencies[n] * system.modes.scale(n) for n in system.dynamic_modes)
    if fastest * step > RK4_STABILITY:
        warnings.warn(
            f"RK4 step {step:g} s is beyond the stability limit {RK4_STABILITY / fastest:.3g} s "
            f"of the fastest dynamic mode ({fastest:.4g} rad/s): the run will diverge "
            "numerically; take a smaller step",
            StepSizeWarning,
            stacklevel=3,
        )


class StepSizeWarning(UserWarning):
    """The fixed step is too long for the fastest mode of the model."""


def _with_progress(
    integrate: Integrator,
    times: FloatArray,
    x0: FloatArray,
    commands: FloatArray,
    progress: Progress | None,
    n_outputs: int | None,
) -> tuple[FloatArray, FloatArray | None, str | None]:
    """Integrate in up to 20 chunks, reporting the completed fraction after each (in one
    piece without ``progress``: each call of a compiled integrator costs tens of µs).

    Returns the states, the outputs when the integrator gives them (``n_outputs`` of them
    per sample; None otherwise or after a failure) and, when the run left the model's
    domain, why and where: the chunk that failed is integrated again one step at a time,
    so the states up to the last good step are kept (the rest NaN). Each chunk is
    integrated into its part of the arrays of the whole run.
    """
    states = np.empty((times.size, *x0.shape))
    states[0] = x0
    outputs = None if n_outputs is None else np.empty((times.size, x0.shape[0], n_outputs))
    pieces = min(20, times.size) if progress is not None else 1
    for chunk in np.array_split(np.arange(times.size), pieces):
        start, stop = max(chunk[0] - 1, 0), chunk[-1] + 1
        segment = states[start:stop]
        try:
            integrate(
                times[start:stop],
                states[start].copy(),
                commands[start:stop],
                segment,
                None if outputs is None else outputs[start:stop],
            )
            finite = bool(np.all(np.isfinite(segment)))
        except FlightEnvelopeError:
            finite = False
        if not finite:
            states[start + 1 :] = np.nan
            stop_reason = _step_by_step(integrate, times, states, commands, start, stop)
            return states, None, stop_reason
        if progress is not None:
            progress(float(stop) / times.size)
    return states, outputs, None


def _step_by_step(
    integrate: Integrator,
    times: FloatArray,
    states: FloatArray,
    commands: FloatArray,
    start: int,
    stop: int,
) -> str:
    """Fill ``states`` (NaN after ``start``) from ``start`` one step at a time until a step
    fails; why it failed."""
    pair = np.empty((2, *states.shape[1:]))
    for k in range(start, stop - 1):
        try:
            integrate(times[k : k + 2], states[k], commands[k : k + 2], pair, None)
        except FlightEnvelopeError as error:
            return str(error)
        if not np.all(np.isfinite(pair[1])):
            bad = np.real(pair[1]).reshape(-1)
            values = ", ".join(f"{v:.4g}" for v in bad)
            return f"state not finite at t = {times[k + 1]:.6g} s: [{values}]"
        states[k + 1] = pair[1]
    return f"the run left the model's domain near t = {times[stop - 1]:.6g} s"


def _adaptive(
    system: System, times: FloatArray, x0: FloatArray, commands: FloatArray, method: Adaptive
) -> FloatArray:
    runs, n_x = x0.shape

    def f(t: float, flat: FloatArray) -> FloatArray:
        i = int(np.clip(np.searchsorted(times, t, side="right"), 1, times.size - 1))
        weight = (t - times[i - 1]) / (times[i] - times[i - 1])
        u = (1 - weight) * commands[i - 1] + weight * commands[i]
        return np.asarray(system.rhs(t, flat.reshape(runs, n_x), u)).ravel()

    solution = scipy.integrate.solve_ivp(
        f,
        (times[0], times[-1]),
        x0.ravel(),
        method=method.method,
        t_eval=times,
        rtol=method.rtol,
        atol=method.atol,
    )
    if not solution.success:
        raise ModelError(f"adaptive integration failed: {solution.message}")
    return np.asarray(solution.y.T.reshape(times.size, runs, n_x))
