"""Low-order equivalent systems (LOES): fit, mismatch, MUAD envelopes, equivalent delay.

Forms (MIL-STD-1797A; ``notes/handling-qualities.md`` §2.1), with the
command sign of :mod:`~flexflight.analysis.criteria.response`:

``pitch_rate``           q/δ = K_q (s + 1/Tθ2) e^{-τ s} / (s² + 2 ζsp ωsp s + ωsp²)
``pitch_attitude``       θ/δ = the same divided by s
``normal_acceleration``  nz/δ = K_n e^{-τ s} / (s² + 2 ζsp ωsp s + ωsp²)
``roll_rate``            p/δ = K_p e^{-τ s} / (s + 1/T_R)
``roll_attitude``        φ/δ = the same divided by s

Parameters with the same name are shared between the outputs fitted together
(ζsp, ωsp in a simultaneous q and nz fit, recommended by 1797A because a
q-only fit trades Tθ2 against ζsp); each output has its own gain and delay.

The fit minimizes the mismatch of Hodgkinson's cost, per output

    M = (20/n) Σ_i [ ΔG(ω_i)² + 0.01745 ΔΦ(ω_i)² ],

ΔG [dB] and ΔΦ [deg] the gain and phase of the ratio high-order / low-order
system (the phase of the ratio, so no branch ambiguity), on n = 20
log-spaced frequencies over 0.1-10 rad/s by default, by bounded non-linear
least squares (ζ ∈ [0, 2.5], ω ∈ [0.01, 15] rad/s, τ ∈ [0, 0.3] s) from a
grid of initial guesses, keeping the smallest cost.
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np
import scipy.optimize
from numpy.typing import ArrayLike

from flexflight.analysis.criteria.levels import read_data, table, tables, worst
from flexflight.analysis.criteria.response import (
    ComplexArray,
    FloatArray,
    command_sign,
    siso,
)
from flexflight.analysis.criteria.result import CriterionResult, quantities
from flexflight.errors import ModelError
from flexflight.linearize.linear_model import LinearModel

PHASE_WEIGHT = 0.01745
"""Weight of the squared phase error [deg²] against the squared gain error [dB²]."""
DEFAULT_FREQUENCIES = np.logspace(-1.0, 1.0, 20)
"""The fitting grid [rad/s]: 20 log-spaced points over 0.1-10 rad/s (1797A)."""

_BOUNDS = {"zeta": (0.0, 2.5), "omega": (0.01, 15.0), "tau": (0.0, 0.3), "inv": (1e-3, 30.0)}
_STARTS = {
    "zeta": (0.4, 0.9),
    "omega": (0.7, 1.5, 3.0, 6.0),
    "tau": (0.01,),
    "inv": (0.3, 1.0, 3.0),
}


@dataclass(frozen=True)
class LoesForm:
    """One low-order transfer-function form.

    Parameters
    ----------
    name
        Form name (module docstring).
    parameters
        Parameter names: gain ``K_*`` first, delay ``tau_*`` last.
    description
        The transfer function in words.
    """

    name: str
    parameters: tuple[str, ...]
    description: str

    def evaluate(self, s: ComplexArray, p: Mapping[str, float]) -> ComplexArray:
        """Value at s = jω for parameter values ``p`` [output unit / input unit]."""
        gain, tau = p[self.parameters[0]], p[self.parameters[-1]]
        if self.name.startswith("roll"):
            value = gain / (s + p["inv_T_r"])
        else:
            value = gain / (s * s + 2.0 * p["zeta_sp"] * p["omega_sp"] * s + p["omega_sp"] ** 2)
            if self.name != "normal_acceleration":
                value = value * (s + p["inv_T_theta2"])
        if self.name.endswith("attitude"):
            value = value / s
        return np.asarray(value * np.exp(-tau * s))


FORMS: dict[str, LoesForm] = {
    form.name: form
    for form in (
        LoesForm(
            "pitch_rate",
            ("K_q", "inv_T_theta2", "zeta_sp", "omega_sp", "tau_e_q"),
            "K_q (s + 1/Ttheta2) e^(-tau s) / (s^2 + 2 zeta_sp omega_sp s + omega_sp^2)",
        ),
        LoesForm(
            "pitch_attitude",
            ("K_theta", "inv_T_theta2", "zeta_sp", "omega_sp", "tau_e_theta"),
            "K_theta (s + 1/Ttheta2) e^(-tau s) / (s (s^2 + 2 zeta_sp omega_sp s + omega_sp^2))",
        ),
        LoesForm(
            "normal_acceleration",
            ("K_n", "zeta_sp", "omega_sp", "tau_e_n"),
            "K_n e^(-tau s) / (s^2 + 2 zeta_sp omega_sp s + omega_sp^2)",
        ),
        LoesForm("roll_rate", ("K_p", "inv_T_r", "tau_e_p"), "K_p e^(-tau s) / (s + 1/T_R)"),
        LoesForm(
            "roll_attitude", ("K_phi", "inv_T_r", "tau_e_phi"), "K_phi e^(-tau s) / (s (s + 1/T_R))"
        ),
    )
}
"""The low-order forms by name."""


def _kind(parameter: str) -> str:
    for prefix, kind in (("zeta", "zeta"), ("omega", "omega"), ("tau", "tau"), ("inv", "inv")):
        if parameter.startswith(prefix):
            return kind
    return "gain"


@dataclass(frozen=True)
class LoesFit:
    """A fitted low-order equivalent system of one input and one or more outputs.

    Parameters
    ----------
    input
        The input name.
    forms
        Output name -> form name.
    parameters
        Fitted (and fixed) parameters [SI: rad/s, 1/s, s; gains in output unit per input unit].
    mismatch
        Output -> mismatch M [-] (module docstring).
    frequencies
        Fitting grid ω [rad/s].
    high_order, low_order
        Output -> commanded G(jω) of the model and of the fit.
    sign
        Command sign applied to the input.
    delay
        Pure delay added to the model [s].
    fixed
        Names of the parameters held fixed.
    """

    input: str
    forms: Mapping[str, str]
    parameters: Mapping[str, float]
    mismatch: Mapping[str, float]
    frequencies: FloatArray
    high_order: Mapping[str, ComplexArray]
    low_order: Mapping[str, ComplexArray]
    sign: float
    delay: float
    fixed: tuple[str, ...] = field(default=())

    def ratio(self, output: str) -> tuple[FloatArray, FloatArray]:
        """Gain [dB] and phase [deg] of high-order / low-order system of one output."""
        r = self.high_order[output] / self.low_order[output]
        return 20.0 * np.log10(np.abs(r)), np.degrees(np.angle(r))

    def within_muad(self, output: str) -> bool:
        """True when the ratio of one output stays inside the MUAD envelopes at every ω."""
        gain, phase = self.ratio(output)
        env = muad_envelopes(self.frequencies)
        return bool(
            np.all((gain <= env["gain_upper_db"]) & (gain >= env["gain_lower_db"]))
            and np.all((phase <= env["phase_upper_deg"]) & (phase >= env["phase_lower_deg"]))
        )


def _residuals(
    x: np.ndarray,
    names: list[str],
    fixed: Mapping[str, float],
    forms: Mapping[str, LoesForm],
    hos: Mapping[str, ComplexArray],
    s: ComplexArray,
) -> np.ndarray:
    p = dict(fixed)
    for name, value in zip(names, x, strict=True):
        p[name] = 10.0**value if _kind(name) == "gain" else value
    scale = np.sqrt(20.0 / s.size)
    parts = []
    for output, form in forms.items():
        r = hos[output] / form.evaluate(s, p)
        parts += [
            scale * 20.0 * np.log10(np.abs(r)),
            scale * np.sqrt(PHASE_WEIGHT) * np.angle(r, deg=True),
        ]
    return np.concatenate(parts)


def fit_loes(
    model: LinearModel,
    input: str,
    forms: Mapping[str, str],
    *,
    frequencies: ArrayLike | None = None,
    delay: float = 0.0,
    sign: float | None = None,
    fixed: Mapping[str, float] | None = None,
) -> LoesFit:
    """Fit low-order equivalent systems to the model's responses to one input.

    Parameters
    ----------
    model
        Linear model (the high-order system).
    input
        Input name (``elevator``, ``aileron``).
    forms
        Output name -> form name, e.g. ``{"q": "pitch_rate", "nz": "normal_acceleration"}``.
    frequencies
        Fitting grid ω [rad/s]; :data:`DEFAULT_FREQUENCIES` when omitted.
    delay
        Pure delay added to the model [s] (feel system, computation).
    sign
        Command sign; that of the first output (:func:`command_sign`) when omitted.
    fixed
        Parameters held at given values (``{"inv_T_theta2": 0.6}``) [SI].

    Returns
    -------
    LoesFit
        The fit with the smallest total mismatch over the initial guesses.

    Raises
    ------
    ModelError
        For an unknown form or a fixed parameter no form has.
    """
    unknown = sorted(set(forms.values()) - set(FORMS))
    if unknown:
        raise ModelError(f"unknown LOES forms {unknown}; known: {sorted(FORMS)}")
    omega = DEFAULT_FREQUENCIES if frequencies is None else np.asarray(frequencies, dtype=float)
    first = next(iter(forms))
    s_cmd = command_sign(model, input, first) if sign is None else sign
    hos = {out: siso(model, input, out, omega, delay=delay, sign=s_cmd) for out in forms}
    chosen = {out: FORMS[name] for out, name in forms.items()}
    names = list(dict.fromkeys(p for form in chosen.values() for p in form.parameters))
    held = dict(fixed or {})
    if set(held) - set(names):
        raise ModelError(f"fixed parameters {sorted(set(held) - set(names))} are in no form")
    free = [n for n in names if n not in held]
    s = np.asarray(1j * omega, dtype=np.complex128)
    lower = [-12.0 if _kind(n) == "gain" else _BOUNDS[_kind(n)][0] for n in free]
    upper = [12.0 if _kind(n) == "gain" else _BOUNDS[_kind(n)][1] for n in free]
    shape = [n for n in free if _kind(n) != "gain"]
    best: scipy.optimize.OptimizeResult | None = None
    for start in itertools.product(*(_STARTS[_kind(n)] for n in shape)):
        guess = dict(held) | dict(zip(shape, start, strict=True))
        x0 = []
        for n in free:
            if _kind(n) != "gain":
                x0.append(guess[n])
                continue
            output, form = next((o, f) for o, f in chosen.items() if f.parameters[0] == n)
            unit_gain = form.evaluate(s, guess | {n: 1.0})
            x0.append(float(np.mean(np.log10(np.abs(hos[output] / unit_gain)))))
        fit = scipy.optimize.least_squares(
            _residuals,
            np.clip(x0, lower, upper),
            bounds=(lower, upper),
            args=(free, held, chosen, hos, s),
            method="trf",
            x_scale="jac",
            xtol=1e-12,
            ftol=1e-12,
            gtol=1e-12,
        )
        if best is None or fit.cost < best.cost:
            best = fit
    assert best is not None
    p = dict(held)
    for name, value in zip(free, best.x, strict=True):
        p[name] = float(10.0**value) if _kind(name) == "gain" else float(value)
    los = {out: form.evaluate(s, p) for out, form in chosen.items()}
    mismatch = {}
    for out in forms:
        r = hos[out] / los[out]
        terms = (20.0 * np.log10(np.abs(r))) ** 2 + PHASE_WEIGHT * np.angle(r, deg=True) ** 2
        mismatch[out] = float(20.0 / omega.size * np.sum(terms))
    return LoesFit(input, dict(forms), p, mismatch, omega, hos, los, s_cmd, delay, tuple(held))


def _transfer(numerator: list[float], denominator: list[float], s: ComplexArray) -> ComplexArray:
    return np.asarray(np.polyval(numerator, s) / np.polyval(denominator, s))


def muad_envelopes(frequencies: ArrayLike) -> dict[str, FloatArray]:
    """The maximum unnoticeable added dynamics envelopes at ω [rad/s].

    Returns
    -------
    dict
        ``gain_upper_db``, ``gain_lower_db`` (magnitudes of the gain transfer
        functions [dB]) and ``phase_upper_deg``, ``phase_lower_deg`` (phases of
        the phase transfer functions, principal branch [deg]), from
        ``data/loes_mismatch.yaml``.
    """
    s = 1j * np.asarray(frequencies, dtype=float)
    env = read_data("loes_mismatch.yaml")["envelopes"]
    values = {k: _transfer(v["numerator"], v["denominator"], s) for k, v in env.items()}
    return {
        "gain_upper_db": 20.0 * np.log10(np.abs(values["gain_upper"])),
        "gain_lower_db": 20.0 * np.log10(np.abs(values["gain_lower"])),
        "phase_upper_deg": np.degrees(np.angle(values["phase_upper"])),
        "phase_lower_deg": np.degrees(np.angle(values["phase_lower"])),
    }


def acceptance_notes(fit: LoesFit) -> tuple[str, ...]:
    """Why the fit's parameters should not be used to rate, one line per output (empty if fine)."""
    limit = float(read_data("loes_mismatch.yaml")["mismatch_limit"])
    notes = []
    for output, m in fit.mismatch.items():
        if m > limit:
            notes.append(
                f"LOES mismatch of {output} M = {m:.3g} > {limit:g}: the equivalent parameters "
                "should not be used to rate the aircraft; use bandwidth, Gibson or Neal-Smith"
            )
        if not fit.within_muad(output):
            notes.append(f"LOES of {output} leaves the MUAD envelopes")
    return tuple(notes)


def equivalent_delay(
    fit: LoesFit,
    *,
    aircraft_class: str,
    category: str,
    output: str | None = None,
) -> CriterionResult:
    """Level of the equivalent time delay τe of a fit (MIL-F-8785C 3.5.3).

    Parameters
    ----------
    fit
        A LOES fit.
    aircraft_class, category
        MIL-F-8785C class and flight-phase category.
    output
        Whose delay; the first fitted output when omitted.

    Returns
    -------
    CriterionResult
        ``tau_e`` [s], ``mismatch`` [-], every fitted parameter; rating from
        ``data/equivalent_delay.yaml``; notes on mismatch and MUAD.
    """
    out = next(iter(fit.forms)) if output is None else output
    form = FORMS[fit.forms[out]]
    tau = fit.parameters[form.parameters[-1]]
    limits = table("equivalent_delay.yaml", aircraft_class, category)
    used = (limits,) if limits is not None else ()
    rating = worst([limits.rate({"tau_e": tau})]) if limits is not None else None
    values = quantities(
        [
            ("tau_e", tau, "s", f"equivalent time delay of {out}"),
            ("mismatch", fit.mismatch[out], "-", "LOES mismatch M"),
            *((k, v, "SI", "LOES parameter") for k, v in fit.parameters.items()),
        ]
    )
    return CriterionResult(
        name="equivalent time delay",
        values=values,
        rating=rating,
        boundaries=used + tables("loes_mismatch.yaml"),
        notes=acceptance_notes(fit),
        chart={"fit": fit, "output": out},
    )
