"""Model reduction of elastic modes: residualization and truncation, derivatives, comparison.

Residualization (static condensation, seed 003 eqs 11-13, after Waszak &
Schmidt 1988) sets the rates of the chosen modal states to zero, ẋ₂ = 0,
and solves the fast block for the slow one:

    x₂ = −A₂₂⁻¹ (A₂₁ x₁ + B₂ u)

with x₂ = (η, η̇) of the chosen modes. The first block row of a modal
equation is η̇ = η̇, so ẋ₂ = 0 gives η̇ = 0 and the second row the static
balance including aerodynamic stiffness, seed 003 eq 11. Substituting gives
the reduced model (eq 12) whose rigid-block entries are the dimensional
derivatives adjusted for static-elastic deflection (eq 13):

    A_r = A₁₁ − A₁₂ A₂₂⁻¹ A₂₁,   B_r = B₁ − A₁₂ A₂₂⁻¹ B₂,
    C_r = C₁ − C₂ A₂₂⁻¹ A₂₁,     D_r = D − C₂ A₂₂⁻¹ B₂.

The steady state, and with it the DC gain of every pair, is kept exactly.
Truncation drops the same states (η = η̇ = 0): the response at low frequency
loses the static deflection. :func:`compare` measures both against the full
model.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
import scipy.linalg
from numpy.typing import ArrayLike, NDArray

from flexflight.analysis.response.frequency import dc_gain, frequency_response
from flexflight.errors import ModelError
from flexflight.linearize.linear_model import LinearModel
from flexflight.model.signals import SignalSet

FloatArray = NDArray[np.float64]

#: Force or moment letter of each body-axis rate state (X, Y, Z, L, M, N).
FORCE_LETTERS = {"u": "X", "v": "Y", "w": "Z", "p": "L", "q": "M", "r": "N"}

_RATE_UNITS = {"m/s": "m/s²", "rad/s": "rad/s²"}


def _modal_states(model: LinearModel, modes: Sequence[str]) -> list[str]:
    """The η and η̇ states of ``modes``; a ModelError names a mode the model lacks."""
    if not modes:
        raise ModelError("name at least one elastic mode to reduce")
    names = []
    for mode in modes:
        pair = [f"eta_{mode}", f"eta_dot_{mode}"]
        missing = [n for n in pair if n not in model.states]
        if missing:
            dynamic = [
                n.removeprefix("eta_dot_") for n in model.states.names if n.startswith("eta_dot_")
            ]
            raise ModelError(
                f"mode {mode!r} has no dynamic states {missing} in this model; "
                f"dynamic modes: {dynamic}"
            )
        names += pair
    return names


def _with_note(model: LinearModel, key: str, modes: Sequence[str]) -> dict[str, Any]:
    return {**model.diagnostics, key: [*model.diagnostics.get(key, []), *modes]}


def residualize(model: LinearModel, modes: Sequence[str]) -> LinearModel:
    """Statically condense the η, η̇ states of ``modes`` (seed 003 eqs 11-13).

    Parameters
    ----------
    model
        Linear model with dynamic modes (states ``eta_<mode>``, ``eta_dot_<mode>``).
    modes
        Mode names (``["mode1", "mode2"]``).

    Returns
    -------
    LinearModel
        The remaining states in their order; every output kept, those of the
        residualized modes now the static deflection (η) or zero (η̇). The
        diagnostics list the residualized modes under ``"residualized"``.

    Raises
    ------
    ModelError
        For a mode without dynamic states, or a singular A₂₂ (a mode at
        divergence: its static balance has no unique solution).
    """
    fast = model.states.indices(_modal_states(model, modes))
    slow = [i for i in range(len(model.states)) if i not in set(fast)]
    A, B, C, D = model.A, model.B, model.C, model.D
    A22 = A[np.ix_(fast, fast)]
    condition = np.linalg.cond(A22)
    if not np.isfinite(condition) or condition > 1e12:
        raise ModelError(
            f"A22 of modes {list(modes)} is singular (condition {condition:.2e}): "
            "a mode at static divergence cannot be residualized"
        )
    # x2 = G x1 + H u
    G = -np.linalg.solve(A22, A[np.ix_(fast, slow)])
    H = -np.linalg.solve(A22, B[fast])
    A12, C2 = A[np.ix_(slow, fast)], C[:, fast]
    return replace(
        model,
        A=A[np.ix_(slow, slow)] + A12 @ G,
        B=B[slow] + A12 @ H,
        C=C[:, slow] + C2 @ G,
        D=D + C2 @ H,
        states=SignalSet(tuple(model.states.signals[i] for i in slow)),
        diagnostics=_with_note(model, "residualized", modes),
    )


def truncate(model: LinearModel, modes: Sequence[str]) -> LinearModel:
    """Drop the η, η̇ states of ``modes`` (η = η̇ = 0), keeping every output.

    Parameters
    ----------
    model
        Linear model with dynamic modes.
    modes
        Mode names.

    Returns
    -------
    LinearModel
        The remaining states; the diagnostics list the modes under ``"truncated"``.
    """
    dropped = set(_modal_states(model, modes))
    kept = [n for n in model.states.names if n not in dropped]
    return replace(model.select(states=kept), diagnostics=_with_note(model, "truncated", modes))


@dataclass(frozen=True)
class DerivativeTable:
    """Dimensional derivatives of the rigid block of several models (seed 003 Table 7 analogue).

    Each entry is an element of A or B: ``Z_w`` = ∂ẇ/∂w, ``M_q`` = ∂q̇/∂q,
    ``M_elevator`` = ∂q̇/∂δ. They are the state-space entries of seed 003
    eq 13, so they include the kinematic terms (``Z_q`` holds U₀) and the
    α̇ terms solved in (``M_w`` holds M_ẇ Z_w); the kinematics are the same
    in every model, so differences between columns are aeroelastic.

    Parameters
    ----------
    names
        Derivative names, ``<X|Y|Z|L|M|N>_<state or input>``.
    units
        SI unit of each derivative.
    models
        Column labels.
    values
        Derivatives [names × models] in ``units``.
    """

    names: tuple[str, ...]
    units: tuple[str, ...]
    models: tuple[str, ...]
    values: FloatArray

    def value(self, name: str, model: str) -> float:
        """One derivative of one model, in its SI unit."""
        return float(self.values[self.names.index(name), self.models.index(model)])

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready: ``{"models": [...], "derivatives": [{"name", "unit", "values"}]}``."""
        return {
            "models": list(self.models),
            "derivatives": [
                {"name": n, "unit": u, "values": dict(zip(self.models, map(float, v), strict=True))}
                for n, u, v in zip(self.names, self.units, self.values, strict=True)
            ],
        }

    def to_markdown(self) -> str:
        """The table in Markdown, four significant digits."""
        lines = [
            "| derivative | unit | " + " | ".join(self.models) + " |",
            "|---|---|" + "---:|" * len(self.models),
        ]
        for name, unit, row in zip(self.names, self.units, self.values, strict=True):
            lines.append(f"| {name} | {unit} | " + " | ".join(f"{v:.4g}" for v in row) + " |")
        return "\n".join(lines)


def derivative_table(
    models: Mapping[str, LinearModel],
    inputs: Sequence[str] | None = None,
    *,
    rows: Sequence[str] = ("u", "w", "q"),
    columns: Sequence[str] = ("u", "w", "q", "theta"),
) -> DerivativeTable:
    """Rigid-block derivatives from the A and B rows of ``rows`` for each model.

    Parameters
    ----------
    models
        Models by column label, e.g. ``{"rigid": ..., "residualized": ...,
        "full order": ...}``; each must have the ``rows`` and ``columns`` states.
    inputs
        Control inputs to include (``["elevator"]``); the inputs of the first
        model other than gusts and throttles when omitted.
    rows
        Rate states whose derivatives are listed (u, w, q: X, Z, M).
    columns
        States the derivatives are taken with respect to.

    Returns
    -------
    DerivativeTable
        One row per (rate state, state or input), one column per model.
    """
    if not models:
        raise ModelError("derivative_table needs at least one model")
    first = next(iter(models.values()))
    if inputs is None:
        inputs = [n for n in first.inputs.names if not n.startswith(("gust_", "throttle"))]
    names, units = [], []
    for row in rows:
        if row not in FORCE_LETTERS:
            raise ModelError(f"row {row!r} is not a body rate state {list(FORCE_LETTERS)}")
        row_unit = first.states.signals[first.states.index(row)].unit
        rate = _RATE_UNITS.get(row_unit, f"({row_unit})/s")
        for column in columns:
            names.append(f"{FORCE_LETTERS[row]}_{column}")
            column_unit = first.states.signals[first.states.index(column)].unit
            units.append("1/s" if column_unit == row_unit else f"{rate} per {column_unit}")
        for column in inputs:
            names.append(f"{FORCE_LETTERS[row]}_{column}")
            units.append(f"{rate} per {first.inputs.signals[first.inputs.index(column)].unit}")
    values = np.empty((len(names), len(models)))
    for k, model in enumerate(models.values()):
        entries = []
        for row in rows:
            i = model.states.index(row)
            entries += [model.A[i, model.states.index(c)] for c in columns]
            entries += [model.B[i, model.inputs.index(c)] for c in inputs]
        values[:, k] = entries
    return DerivativeTable(tuple(names), tuple(units), tuple(models), values)


@dataclass(frozen=True)
class StepResponse:
    """Response of a linear model to a step of one input from zero state at t = 0.

    Parameters
    ----------
    times
        Times t ≥ 0 [s].
    values
        Output perturbations [output unit], axes ``[output, time]``.
    input
        Name of the stepped input.
    input_unit
        Its unit.
    amplitude
        Step size [input unit] (−1 for seed 003 Fig. 16's negative elevator).
    outputs
        The named outputs.
    """

    times: FloatArray
    values: FloatArray
    input: str
    input_unit: str
    amplitude: float
    outputs: SignalSet

    def of(self, output: str) -> FloatArray:
        """One output over time [output unit]."""
        history: FloatArray = self.values[self.outputs.index(output)]
        return history


def step_response(
    model: LinearModel,
    input: str,
    outputs: Sequence[str] | None = None,
    *,
    times: ArrayLike,
    amplitude: float = 1.0,
) -> StepResponse:
    """Exact step response y(t) = C x(t) + D u with x(t) = ∫₀ᵗ e^{Aτ} dτ B u.

    One batched matrix exponential of t·[[A, b], [0, 0]] over all times (Van
    Loan's block form), so the result is exact at every time, uniform grid
    or not, and holds for singular A (integrators) too.

    Parameters
    ----------
    model
        Linear model.
    input
        Stepped input (``"elevator"``).
    outputs
        Output names; all outputs when omitted.
    times
        Times [s], 1-D, ≥ 0.
    amplitude
        Step size [input unit].

    Returns
    -------
    StepResponse
        Output perturbations; y(0) = D u (the step is on at t = 0).
    """
    t = np.asarray(times, dtype=float)
    if t.ndim != 1 or np.any(t < 0) or not np.all(np.isfinite(t)):
        raise ModelError("step times must be a finite 1-D array of values ≥ 0 [s]")
    names = list(model.outputs.names) if outputs is None else list(outputs)
    j, k = model.inputs.index(input), model.outputs.indices(names)
    n = len(model.states)
    block = np.zeros((n + 1, n + 1))
    block[:n, :n] = model.A
    block[:n, n] = model.B[:, j]
    x = scipy.linalg.expm(t[:, None, None] * block)[:, :n, n]  # [n_t, n]: unit-step state
    values = amplitude * (model.C[k] @ x.T + model.D[k, j][:, None])
    unit = model.inputs.signals[j].unit
    return StepResponse(t, values, input, unit, amplitude, model.outputs.subset(names))


@dataclass(frozen=True)
class ReductionComparison:
    """Errors of a reduced model against the full one for one input-output pair.

    Parameters
    ----------
    input, output
        The pair.
    band
        Lowest and highest frequency of the comparison [rad/s].
    max_magnitude_error_db, rms_magnitude_error_db
        Largest and RMS |20 log10 |G_r/G_f|| over the band [dB].
    max_phase_error_deg
        Largest |∠G_r − ∠G_f| over the band, wrapped to ±180° [deg].
    dc_gain_full, dc_gain_reduced
        G_f(0) and G_r(0) [output unit / input unit].
    dc_gain_error
        (G_r(0) − G_f(0)) / |G_f(0)| [-], or over the band's peak |G_f| where
        G_f(0) is zero (q from elevator: θ̇ = q puts a zero at s = 0). NaN
        (with the two gains) where a model of the pair has a pole at s = 0.
    step_rms_error
        RMS of y_r − y_f over the step times over the RMS of y_f [-].
    duration
        Last step time [s].
    """

    input: str
    output: str
    band: tuple[float, float]
    max_magnitude_error_db: float
    rms_magnitude_error_db: float
    max_phase_error_deg: float
    dc_gain_full: float
    dc_gain_reduced: float
    dc_gain_error: float
    step_rms_error: float
    duration: float

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict of every field."""
        return {
            "input": self.input,
            "output": self.output,
            "band": list(self.band),
            "max_magnitude_error_db": self.max_magnitude_error_db,
            "rms_magnitude_error_db": self.rms_magnitude_error_db,
            "max_phase_error_deg": self.max_phase_error_deg,
            "dc_gain_full": self.dc_gain_full,
            "dc_gain_reduced": self.dc_gain_reduced,
            "dc_gain_error": self.dc_gain_error,
            "step_rms_error": self.step_rms_error,
            "duration": self.duration,
        }


def compare(
    full: LinearModel,
    reduced: LinearModel,
    input: str,
    output: str,
    frequencies: ArrayLike,
    times: ArrayLike,
) -> ReductionComparison:
    """Frequency- and time-domain errors of ``reduced`` relative to ``full``.

    Parameters
    ----------
    full, reduced
        The full-order and the reduced model (same input and output names).
    input, output
        The pair (``"elevator"``, ``"q"``).
    frequencies
        Comparison band ω [rad/s], 1-D, positive (e.g. ``np.logspace(-1, np.log10(5), 200)``).
    times
        Step-response times [s], 1-D, ≥ 0.

    Returns
    -------
    ReductionComparison
        The metrics.

    Raises
    ------
    ModelError
        When the full step response is identically zero.
    """
    omega = np.asarray(frequencies, dtype=float)
    if omega.ndim != 1 or omega.size == 0 or np.any(omega <= 0):
        raise ModelError("comparison frequencies must be a 1-D array of positive values [rad/s]")
    g_full = frequency_response(full, input, output, frequencies=omega).of(output, input)
    g_reduced = frequency_response(reduced, input, output, frequencies=omega).of(output, input)
    ratio = g_reduced / g_full
    magnitude = np.abs(20.0 * np.log10(np.abs(ratio)))
    phase = np.abs(np.degrees(np.angle(ratio)))
    try:
        dc_full, dc_reduced = dc_gain(full, input, output), dc_gain(reduced, input, output)
    except ModelError:  # a pole at s = 0 among the connected states: no finite DC gain
        dc_full = dc_reduced = float("nan")
    peak = float(np.max(np.abs(g_full)))
    dc_scale = abs(dc_full) if abs(dc_full) > 1e-9 * peak else peak
    t = np.asarray(times, dtype=float)
    y_full = step_response(full, input, [output], times=t).of(output)
    y_reduced = step_response(reduced, input, [output], times=t).of(output)
    scale = float(np.sqrt(np.mean(y_full**2)))
    if scale == 0.0:
        raise ModelError(f"the full model's {output} does not respond to a step of {input}")
    return ReductionComparison(
        input=input,
        output=output,
        band=(float(omega.min()), float(omega.max())),
        max_magnitude_error_db=float(magnitude.max()),
        rms_magnitude_error_db=float(np.sqrt(np.mean(magnitude**2))),
        max_phase_error_deg=float(phase.max()),
        dc_gain_full=dc_full,
        dc_gain_reduced=dc_reduced,
        dc_gain_error=(dc_reduced - dc_full) / dc_scale,
        step_rms_error=float(np.sqrt(np.mean((y_reduced - y_full) ** 2))) / scale,
        duration=float(t.max()),
    )
