"""Control anticipation parameter (CAP), short-period frequency and damping (MIL-F-8785C 3.2.2.1).

CAP = ωsp² / (n/α) [1/(g s²)] with n/α = (V/g)(1/Tθ2) [g/rad] (Bihrle;
``notes/handling-qualities.md`` §2.2), so CAP = ωsp² g Tθ2 / V. ωsp, ζsp and
1/Tθ2 come from a pitch-rate LOES fit (:mod:`.loes`). The level is the worst
of the CAP table (CAP range and ωsp floor for the category and class) and
the ζsp table; both in ``data/short_period.yaml``.
"""

from __future__ import annotations

from collections.abc import Sequence

from numpy.typing import ArrayLike

from flexflight.analysis.criteria.levels import level_text, read_data, table, worst
from flexflight.analysis.criteria.loes import LoesFit, acceptance_notes, fit_loes
from flexflight.analysis.criteria.response import reference_speed
from flexflight.analysis.criteria.result import CriterionResult, quantities
from flexflight.core.atmosphere import G0
from flexflight.errors import ModelError
from flexflight.linearize.linear_model import LinearModel


def rate_short_period(
    omega_sp: float,
    zeta_sp: float,
    n_alpha: float,
    *,
    aircraft_class: str,
    category: str,
    notes: Sequence[str] = (),
) -> CriterionResult:
    """CAP and short-period level from ωsp, ζsp and n/α.

    Parameters
    ----------
    omega_sp
        Short-period natural frequency ωsp [rad/s].
    zeta_sp
        Short-period damping ratio ζsp [-].
    n_alpha
        Load factor per angle of attack n/α [g/rad], > 0.
    aircraft_class, category
        MIL-F-8785C class (``I`` ... ``IV``) and flight-phase category (``A``, ``B``, ``C``).
    notes
        Notes to carry (e.g. the LOES acceptance).

    Returns
    -------
    CriterionResult
        ``cap`` [1/(g s²)], ``omega_sp`` [rad/s], ``zeta_sp`` [-], ``n_alpha``
        [g/rad]; rating = worst of the CAP and damping ratings; the sub-ratings
        in the notes.
    """
    if not n_alpha > 0:
        raise ModelError(f"n/alpha must be > 0 g/rad, got {n_alpha}")
    cap = omega_sp**2 / n_alpha
    values = {"cap": cap, "omega_sp": omega_sp, "zeta_sp": zeta_sp}
    found = [
        t
        for part in ("cap", "damping")
        if (t := table("short_period.yaml", aircraft_class, category, part=part)) is not None
    ]
    ratings = [t.rate(values) for t in found]
    sub = [f"{t.name}: {level_text(r)}" for t, r in zip(found, ratings, strict=True)]
    return CriterionResult(
        name="CAP",
        values=quantities(
            [
                ("cap", cap, "1/(g s^2)", "control anticipation parameter omega_sp^2/(n/alpha)"),
                ("omega_sp", omega_sp, "rad/s", "short-period frequency"),
                ("zeta_sp", zeta_sp, "-", "short-period damping ratio"),
                ("n_alpha", n_alpha, "g/rad", "load factor per angle of attack"),
            ]
        ),
        rating=worst(ratings),
        boundaries=tuple(found),
        notes=(*sub, *notes),
    )


def cap(
    model: LinearModel,
    input: str = "elevator",
    *,
    aircraft_class: str,
    category: str,
    output: str = "q",
    speed: float | None = None,
    frequencies: ArrayLike | None = None,
    delay: float = 0.0,
    fit: LoesFit | None = None,
) -> CriterionResult:
    """CAP, ωsp and ζsp of a model from its pitch-rate LOES, with the level.

    Parameters
    ----------
    model
        Linear model.
    input
        Pitch control input.
    aircraft_class, category
        MIL-F-8785C class and flight-phase category.
    output
        Pitch-rate output (``q``, or ``q_pilot`` for the local rate at the pilot station).
    speed
        True airspeed V [m/s]; from the model's operating point when omitted.
    frequencies
        LOES fitting grid [rad/s] (default 20 points over 0.1-10 rad/s).
    delay
        Pure delay added to the model [s].
    fit
        A pitch-rate LOES fit to use instead of fitting here.

    Returns
    -------
    CriterionResult
        As :func:`rate_short_period`, plus ``T_theta2`` [s], ``tau_e`` [s] and
        ``mismatch`` [-] of the fit.
    """
    v = reference_speed(model, speed)
    if fit is None:
        fit = fit_loes(model, input, {output: "pitch_rate"}, frequencies=frequencies, delay=delay)
    if "inv_T_theta2" not in fit.parameters:
        raise ModelError("the LOES fit has no 1/T_theta2: fit a pitch_rate or pitch_attitude form")
    p = fit.parameters
    n_alpha = v / G0 * p["inv_T_theta2"]
    out = next(iter(fit.forms))
    tau = next(value for name, value in p.items() if name.startswith("tau_e"))
    base = rate_short_period(
        p["omega_sp"],
        p["zeta_sp"],
        n_alpha,
        aircraft_class=aircraft_class,
        category=category,
        notes=acceptance_notes(fit),
    )
    extra = quantities(
        [
            ("T_theta2", 1.0 / p["inv_T_theta2"], "s", "LOES numerator time constant"),
            ("tau_e", tau, "s", f"LOES equivalent delay of {out}"),
            ("mismatch", fit.mismatch[out], "-", "LOES mismatch M"),
            ("speed", v, "m/s", "true airspeed"),
        ]
    )
    limit = float(read_data("loes_mismatch.yaml")["mismatch_limit"])
    refused = fit.mismatch[out] > limit
    notes = base.notes
    if refused:
        notes = (
            *notes,
            f"not rated: LOES mismatch M = {fit.mismatch[out]:.3g} > {limit:g} (the level "
            f"would be {base.level_text}); fit short_term(model) to separate the short period",
        )
    return CriterionResult(
        name=base.name,
        values={**base.values, **extra},
        rating=None if refused else base.rating,
        boundaries=base.boundaries,
        notes=notes,
        chart={"fit": fit},
        flags=("LOES mismatch",) if refused else (),
    )
