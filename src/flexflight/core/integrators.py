"""Fixed-step Runge-Kutta integration with a leading batch axis.

The loop is deterministic (same inputs, same bits), so it serves real-time
stepping and reproducible batch runs.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.typing import NDArray

Array = NDArray[Any]
Derivative = Callable[[float, Array, Array], Array]


def rk4_step(
    f: Derivative,
    t: float,
    x: Array,
    u: Array,
    dt: float,
    u_mid: Array | None = None,
    u_end: Array | None = None,
) -> Array:
    """One classical RK4 step of ``dt`` [s] from ``t`` [s].

    Each stage sees the input at its own time: ``u`` at t, ``u_mid`` at t + dt/2 (stages 2
    and 3), ``u_end`` at t + dt; left out, they are ``u`` (zero-order hold over the step).
    """
    u_mid = u if u_mid is None else u_mid
    u_end = u if u_end is None else u_end
    k1 = f(t, x, u)
    k2 = f(t + dt / 2, x + (dt / 2) * k1, u_mid)
    k3 = f(t + dt / 2, x + (dt / 2) * k2, u_mid)
    k4 = f(t + dt, x + dt * k3, u_end)
    x_next: Array = x + (dt / 6) * (k1 + 2 * k2 + 2 * k3 + k4)
    return x_next


def rk4(
    f: Derivative,
    times: NDArray[np.float64],
    x0: Array,
    inputs: Array,
    midpoint_inputs: Array | None = None,
) -> Array:
    """Integrate over ``times`` [n]; returns the states [n, ..., n_x].

    ``inputs`` [n, ..., n_u] are the inputs at ``times``. With ``midpoint_inputs``
    [n − 1, ..., n_u] (the inputs halfway through each step) every stage sees the input at its
    own time, which is exact input timing for inputs that vary within the step; without, each
    step holds ``inputs[k]`` (zero-order hold).
    """
    states = np.empty((times.size, *x0.shape), dtype=x0.dtype)
    states[0] = x0
    for k in range(times.size - 1):
        dt = float(times[k + 1] - times[k])
        if midpoint_inputs is None:
            states[k + 1] = rk4_step(f, float(times[k]), states[k], inputs[k], dt)
        else:
            states[k + 1] = rk4_step(
                f, float(times[k]), states[k], inputs[k], dt, midpoint_inputs[k], inputs[k + 1]
            )
    return states
