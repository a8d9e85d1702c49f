"""C* time response (Tobie, Elliott & Malcom 1966).

C* = n_zp + (V_co/g) q [g], with n_zp the normal load factor at the pilot
station (elastic terms included when the model has them), q the pitch rate
[rad/s] and the crossover speed V_co = 400 ft/s = 121.92 m/s [L]
(``notes/handling-qualities.md`` §2.5). The unit-step response C*(t)/C*_ss
is evaluated over 0-3 s; C*_ss is the value after ``settle`` seconds (the
short-term steady state, before the phugoid).

The envelope coordinates were not retrievable (``data/cstar.yaml``): the
response is computed and charted but not rated.
"""

from __future__ import annotations

import numpy as np

from flexflight.analysis.criteria.gibson import DEFAULT_HOLD
from flexflight.analysis.criteria.levels import read_data, tables
from flexflight.analysis.criteria.response import command_sign, short_term, step
from flexflight.analysis.criteria.result import CriterionResult, quantities
from flexflight.core.atmosphere import G0
from flexflight.linearize.linear_model import LinearModel


def cstar(
    model: LinearModel,
    input: str = "elevator",
    *,
    nz_output: str = "nz_pilot",
    q_output: str = "q",
    crossover_speed: float | None = None,
    duration: float = 3.0,
    settle: float = DEFAULT_HOLD,
    delay: float = 0.0,
    sign: float | None = None,
    short_term_model: bool = True,
    samples: int = 1501,
) -> CriterionResult:
    """C* step response, its steady value, peak and rise time.

    Parameters
    ----------
    model
        Linear model.
    input
        Pitch control input.
    nz_output
        Normal load factor at the pilot station [g] (positive up).
    q_output
        Pitch-rate output [rad/s].
    crossover_speed
        V_co [m/s]; ``data/cstar.yaml`` (121.92 m/s) when omitted.
    duration
        Window of the normalized response [s].
    settle
        Time at which C*_ss is read [s].
    delay
        Pure delay added [s].
    sign
        Command sign (default from the pitch-rate output).
    short_term_model
        Evaluate the short-term model with speed and altitude held
        (:func:`~flexflight.analysis.criteria.response.short_term`), so that
        the phugoid does not return the pitch rate to zero.
    samples
        Time samples over ``duration``.

    Returns
    -------
    CriterionResult
        ``cstar_ss`` [g per unit command], ``peak_ratio`` [-], ``time_to_peak``
        [s], ``rise_time_90`` [s] (first time C*/C*_ss reaches 0.9); chart data
        ``times`` and ``ratio``; not rated.
    """
    v_co = (
        read_data("cstar.yaml")["crossover_speed"] if crossover_speed is None else crossover_speed
    )
    model = short_term(model) if short_term_model else model
    s_cmd = command_sign(model, input, q_output) if sign is None else sign
    times = np.append(np.linspace(0.0, duration, samples), settle)
    y = step(model, input, [nz_output, q_output], times, delay=delay, sign=s_cmd)
    c = y[nz_output] + v_co / G0 * y[q_output]
    c_ss = c[-1]
    ratio = c[:-1] / c_ss
    t = times[:-1]
    peak = int(np.argmax(ratio))
    above = np.flatnonzero(ratio >= 0.9)
    rise = np.nan
    if above.size and above[0] > 0:
        i = above[0]
        rise = t[i - 1] + (0.9 - ratio[i - 1]) * (t[i] - t[i - 1]) / (ratio[i] - ratio[i - 1])
    return CriterionResult(
        name="C*",
        values=quantities(
            [
                ("cstar_ss", c_ss, "g", f"C* after {settle:g} s per unit command"),
                ("peak_ratio", ratio[peak], "-", "C*_max / C*_ss"),
                ("time_to_peak", t[peak], "s", "time of C*_max"),
                ("rise_time_90", rise, "s", "first time C*/C*_ss = 0.9"),
                ("crossover_speed", v_co, "m/s", "V_co"),
            ]
        ),
        rating=None,
        boundaries=tables("cstar.yaml"),
        notes=("C* envelope coordinates not retrieved (Tobie et al., Boeing D6-10725): not rated",),
        chart={"times": t, "ratio": ratio},
    )
