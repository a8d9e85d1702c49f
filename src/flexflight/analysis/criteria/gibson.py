"""Gibson criteria: attitude dropback, pitch-rate overshoot and phase rate.

Time domain (Gibson, AGARD-CP-333 1982; ``notes/handling-qualities.md`` §2.4):
a unit pitch command is held for ``hold`` seconds, until the pitch rate is
steady (q_ss = q at release), then released. Dropback DB = θ(release) -
θ(release + settle), positive when the attitude drops back; the pitch-rate
overshoot ratio is q_max / q_ss over the hold. With an added delay τ the
release is read at hold + τ, when the response starts to drop, so the delay
does not change DB. For the second-order LOES
without delay DB/q_ss = Tθ2 - 2ζsp/ωsp (a delay does not change it).

Frequency domain: the average phase rate (Mitchell/Klyde)
APR = [Φ(ω180) - Φ(2ω180)] / [(2ω180 - ω180)/(2π)] [deg/Hz] (= 720 τp when
both use the same ω180) and Gibson's local phase rate -dΦ/df at ω180
[deg/Hz], with Φ the continuous phase of θ/δ.

No level boundaries were retrievable: results are not rated; the dropback
chart shows the tertiary-source guidance region of ``data/gibson.yaml``.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from flexflight.analysis.criteria.bandwidth import DEFAULT_FREQUENCIES, bandwidth_numbers
from flexflight.analysis.criteria.levels import read_data, tables
from flexflight.analysis.criteria.response import command_sign, short_term, siso, step
from flexflight.analysis.criteria.result import CriterionResult, quantities
from flexflight.linearize.linear_model import LinearModel

DEFAULT_HOLD = 15.0
"""Default hold and settle time [s]: about five short-period time constants of a transport."""


def dropback(
    model: LinearModel,
    input: str = "elevator",
    *,
    q_output: str = "q",
    theta_output: str = "theta",
    hold: float = DEFAULT_HOLD,
    settle: float | None = None,
    delay: float = 0.0,
    sign: float | None = None,
    short_term_model: bool = True,
    samples: int = 801,
) -> CriterionResult:
    """Gibson dropback and pitch-rate overshoot of a held-and-released pitch command.

    Parameters
    ----------
    model
        Linear model.
    input
        Pitch control input.
    q_output, theta_output
        Pitch-rate and attitude outputs (or their pilot-station versions).
    hold
        Time the command is held [s]; long enough for the short-period
        transient to die out, short against the phugoid.
    settle
        Time after release at which the final attitude is read [s]; ``hold``
        when omitted.
    delay
        Pure delay added [s].
    sign
        Command sign (default from the pitch-rate output).
    short_term_model
        Evaluate the short-term model with speed and altitude held
        (:func:`~flexflight.analysis.criteria.response.short_term`), so that
        the phugoid does not return the pitch rate to zero.
    samples
        Time samples over the hold (and as many over the settle).

    Returns
    -------
    CriterionResult
        ``dropback`` [rad per unit command], ``q_ss`` [rad/s per unit command],
        ``dropback_ratio`` DB/q_ss [s], ``overshoot`` q_max/q_ss [-]; not rated.
    """
    after = hold if settle is None else settle
    model = short_term(model) if short_term_model else model
    s_cmd = command_sign(model, input, q_output) if sign is None else sign
    end = hold + delay  # the response to the release starts after the delay
    times = np.concatenate(
        [np.linspace(0.0, end, samples), end + np.linspace(0.0, after, samples)[1:]]
    )
    held = step(model, input, [q_output, theta_output], times, delay=delay, sign=s_cmd)
    late = step(model, input, [q_output, theta_output], times - hold, delay=delay, sign=s_cmd)
    released = {k: held[k] - late[k] for k in held}
    q, theta = released[q_output], released[theta_output]
    i_release = samples - 1
    q_ss = q[i_release]
    q_max = float(np.max(q[: i_release + 1]))
    db = theta[i_release] - theta[-1]
    guidance = tables("gibson.yaml")
    return CriterionResult(
        name="Gibson dropback",
        values=quantities(
            [
                ("dropback", db, "rad", "theta(release) - theta(final) per unit command"),
                ("q_ss", q_ss, "rad/s", "steady pitch rate at release per unit command"),
                ("dropback_ratio", db / q_ss, "s", "DB/q_ss"),
                ("overshoot", q_max / q_ss, "-", "q_max/q_ss"),
                ("hold", hold, "s", "command held"),
            ]
        ),
        rating=None,
        boundaries=guidance,
        notes=("guidance region only (no level boundaries retrieved): not rated",),
        chart={"times": times, "q": q, "theta": theta},
    )


def phase_rate(
    model: LinearModel,
    input: str = "elevator",
    output: str = "theta",
    *,
    frequencies: ArrayLike | None = None,
    delay: float = 0.0,
    sign: float | None = None,
    crossing_from: float = 0.1,
    which_crossing: int = 0,
) -> CriterionResult:
    """Average phase rate and Gibson's phase rate of an attitude response.

    Parameters
    ----------
    model
        Linear model.
    input, output
        Control input and attitude output.
    frequencies
        Grid [rad/s] (the bandwidth default when omitted).
    delay
        Pure delay added [s].
    sign
        Command sign.
    crossing_from, which_crossing
        Which -180 deg crossing is ω180 (as for the bandwidth).

    Returns
    -------
    CriterionResult
        ``apr`` [deg/Hz], ``phase_rate`` (local, at ω180) [deg/Hz], ``f_180``
        [Hz]; not rated; a note when Gibson's PIO guidance (phase rate > 100
        deg/Hz with f180 < 1 Hz, [L]) is met.
    """
    omega = DEFAULT_FREQUENCIES if frequencies is None else np.asarray(frequencies, dtype=float)
    numbers = bandwidth_numbers(
        omega,
        siso(model, input, output, omega, delay=delay, sign=sign),
        crossing_from=crossing_from,
        which_crossing=which_crossing,
    )
    w180 = numbers.omega_180
    apr = (numbers.phase_at(w180) - numbers.phase_at(2.0 * w180)) / (w180 / (2.0 * np.pi))
    slope = np.gradient(numbers.phase_deg, omega / (2.0 * np.pi))
    local = -float(np.interp(np.log(w180), np.log(omega), slope)) if np.isfinite(w180) else np.nan
    f180 = w180 / (2.0 * np.pi)
    notes = list(numbers.notes)
    guide = read_data("gibson.yaml")["phase_rate_guidance"]
    if local > guide["phase_rate"] and f180 < guide["f_180"]:
        notes.append(
            f"Gibson PIO guidance [L]: phase rate {local:.3g} deg/Hz > {guide['phase_rate']:g} "
            f"with f_180 {f180:.3g} Hz < {guide['f_180']:g} Hz: PIO-prone"
        )
    return CriterionResult(
        name="phase rate",
        values=quantities(
            [
                ("apr", apr, "deg/Hz", "average phase rate omega_180..2 omega_180"),
                ("phase_rate", local, "deg/Hz", "Gibson's local phase rate at omega_180"),
                ("f_180", f180, "Hz", "frequency of the -180 deg crossing used"),
                ("tau_p", numbers.tau_p, "s", "phase delay (apr = 720 tau_p)"),
            ]
        ),
        rating=None,
        notes=(
            *notes,
            "APR-omega_180 boundaries (AFRL-VA-WP-TR-2000-3046) not retrieved: not rated",
        ),
        chart={"numbers": numbers},
    )
