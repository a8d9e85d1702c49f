"""State-space models fitted to estimated frequency responses (CIFER DERIVID-type).

A :class:`~flexflight.identify.structures.linear_structure.LinearStructure` (``M ẋ = F x + G
u(t−τ)``, ``y = H0 x + H1 ẋ + D u(t−τ)``, seed 002 eqs 3–7: Theodore et al., AIAA 2008) is fitted to
several pairs l of an
:class:`~flexflight.identify.frequency_domain.frequency_response.EstimatedFrequencyResponse`
at once by minimising the CIFER cost of ``shared/notes/system-identification.md`` §2.4
(Tischler & Remple 2012):

``J = Σ_l J_l``,  ``J_l = (20/n_ω) Σ_ω W_γ [W_g (|T̂| − |T|)²_dB + W_p (∠T̂ − ∠T)²_deg]``,
``J_ave = J / n_pairs``,

with the weights, the coherence weighting and the point selection of the transfer-function
fit (:func:`~flexflight.identify.frequency_domain.transfer_function.fit_points`,
:func:`~flexflight.identify.frequency_domain.transfer_function.cifer_residuals`): per pair the data
points nearest to ``n_points`` log-spaced frequencies in its range, after dropping points with
γ² below ``coherence_threshold``. The search is :func:`scipy.optimize.least_squares`
(Levenberg–Marquardt, MINPACK) over the structure's free parameters, started at their
values and restarted once from the optimum (note §2.4). Its Jacobian is central differences
through the batch axis of :meth:`LinearStructure.frequency_response`: one evaluation of a
(1 + 2 n_θ)-row parameter batch.

The accuracy measures are the note's §2.5 (Cramér–Rao bound, insensitivity, correlation), from
``H = JᵣᵀJᵣ`` of the stacked weighted errors of all pairs
(:func:`~flexflight.identify.frequency_domain.transfer_function.parameter_accuracy`);
parameters the data cannot determine are named in ``unidentifiable`` with infinite bounds.
:func:`reduce_structure`
is the §2.5 structure reduction: drop (fix) the worst parameter, re-converge, repeat.

Why a noise-free fit ends at J = 0: when the data are the structure's own response at θ*,
the ratio ``T(θ*)/T̂`` is 1 at every point, so every weighted error (dB magnitude and phase of
the ratio) vanishes; J ≥ 0 then has its global minimum 0 at θ*, unique near θ* when the
Jacobian there has full rank.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import least_squares

from flexflight.errors import IdentificationError
from flexflight.identify.frequency_domain.frequency_response import EstimatedFrequencyResponse
from flexflight.identify.frequency_domain.transfer_function import (
    COST_ACCEPTABLE,
    COST_GOOD,
    cifer_residuals,
    drop_guidance,
    fit_points,
    parameter_accuracy,
)
from flexflight.identify.structures.linear_structure import LinearStructure

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]

Pair = tuple[str, str]
"""(output, input) channel names."""

PAIR_COST_MARGINAL = 150.0
"""Single pairs of a MIMO fit: J_l <= 150 is within the note's 150–200 guideline (§3)."""
PAIR_COST_LIMIT = 200.0
"""Single pairs of a MIMO fit: J_l > 200 is outside the note's 150–200 guideline (§3)."""
REDUCTION_COST_RISE = 2.0
"""Default largest rise of J_ave when a parameter is dropped (note §2.5, "about 2", UNCONFIRMED)."""
COHERENCE_THRESHOLD = 0.6
"""Default γ² below which points are left out of the fit (note §3)."""

_DIFFERENCE_STEP = 6e-6
"""Central-difference step relative to |θ_i| (≈ ε^(1/3) of double precision)."""


@dataclass(frozen=True)
class PairFit:
    """The data and the cost of one fitted pair.

    Parameters
    ----------
    output, input
        Channel names.
    frequencies
        Fit frequencies ω [rad/s], shape (n_ω,).
    measured
        Measured response at ``frequencies`` [output unit / input unit].
    coherence
        γ² at ``frequencies`` [-].
    model
        The fitted model's response at ``frequencies`` [output unit / input unit].
    cost
        J_l [-].
    """

    output: str
    input: str
    frequencies: FloatArray
    measured: ComplexArray
    coherence: FloatArray
    model: ComplexArray
    cost: float


@dataclass(frozen=True)
class StateSpaceFit:
    """A :class:`LinearStructure` fitted to frequency responses by the CIFER cost.

    Parameters
    ----------
    structure
        The structure with the estimates as its parameter values.
    parameter_names
        The estimated (free) parameters, in the order of ``parameters``.
    parameters
        θ̂, shape (n_θ,) [units of the parameters].
    cramer_rao, insensitivity
        CR_i and I_i [units of θ_i], shape (n_θ,).
    cramer_rao_percent, insensitivity_percent
        ``100 CR_i/|θ_i|`` and ``100 I_i/|θ_i|`` [%] (inf where θ_i = 0).
    correlation
        Correlation matrix of the estimates [-], shape (n_θ, n_θ).
    pairs
        The fitted pairs with their data and J_l.
    cost
        J = Σ J_l [-].
    average_cost
        J_ave = J / n_pairs [-].
    drop_candidates
        Parameters with CR% > 20 or I% > 10: those with I% > 10 (most insensitive first),
        then the rest by decreasing CR%.
    skipped_pairs
        Pairs of the structure present in the data but left out for lack of coherent points
        (only when the pairs were not named).
    evaluations
        Residual evaluations of the search [-].
    unidentifiable
        Parameters the data cannot determine (infinite CR bound; e.g. one acting only on
        outputs that are not fitted, or two that enter only as a combination).
    identifiability
        Which combinations are undetermined and what to do; "" when all are determined.
    """

    structure: LinearStructure
    parameter_names: tuple[str, ...]
    parameters: FloatArray
    cramer_rao: FloatArray
    cramer_rao_percent: FloatArray
    insensitivity: FloatArray
    insensitivity_percent: FloatArray
    correlation: FloatArray
    pairs: tuple[PairFit, ...]
    cost: float
    average_cost: float
    drop_candidates: tuple[str, ...]
    skipped_pairs: tuple[Pair, ...]
    evaluations: int
    unidentifiable: tuple[str, ...]
    identifiability: str

    def pair(self, output: str, input: str) -> PairFit:
        """The fitted pair ``output/input``."""
        for fitted in self.pairs:
            if (fitted.output, fitted.input) == (output, input):
                return fitted
        raise IdentificationError(
            f"pair {output}/{input} was not fitted; fitted: "
            f"{[f'{p.output}/{p.input}' for p in self.pairs]}"
        )

    def response(self, output: str, input: str, frequencies: NDArray[Any]) -> ComplexArray:
        """The fitted model's ``output/input`` at angular frequencies ω [rad/s]."""
        response = self.structure.frequency_response(None, frequencies)[0]
        return np.asarray(
            response[self.structure.outputs.index(output), self.structure.inputs.index(input)]
        )

    @property
    def acceptable(self) -> bool:
        """J_ave <= 100 and every J_l <= 200 (note §3)."""
        return self.average_cost <= COST_ACCEPTABLE and all(
            p.cost <= PAIR_COST_LIMIT for p in self.pairs
        )

    def guidance(self) -> str:
        """Plain-text verdict on J_ave, on the single pairs and on the droppable parameters."""
        quality = (
            "good (J_ave <= 50)"
            if self.average_cost <= COST_GOOD
            else "acceptable (J_ave <= 100)"
            if self.average_cost <= COST_ACCEPTABLE
            else "poor (J_ave > 100): revise the structure or the frequency ranges"
        )
        text = f"{len(self.pairs)} pairs: J_ave = {self.average_cost:.3g}, {quality}."
        high = [p for p in self.pairs if p.cost > PAIR_COST_MARGINAL]
        if high:
            listed = ", ".join(f"{p.output}/{p.input} (J = {p.cost:.3g})" for p in high)
            text += f" Pairs above the J_l <= 150–200 guideline: {listed}."
        return text + drop_guidance(
            self.parameter_names,
            self.cramer_rao_percent,
            self.insensitivity_percent,
            self.drop_candidates,
            self.identifiability,
        )

    def to_dict(self) -> dict[str, Any]:
        """JSON-serialisable summary (units as documented on the fields)."""
        return {
            "cost": self.cost,
            "average_cost": self.average_cost,
            "acceptable": self.acceptable,
            "pairs": [
                {
                    "output": p.output,
                    "input": p.input,
                    "cost": p.cost,
                    "frequency_range_rad_s": [float(p.frequencies[0]), float(p.frequencies[-1])],
                    "n_frequencies": int(p.frequencies.size),
                }
                for p in self.pairs
            ],
            "skipped_pairs": [list(pair) for pair in self.skipped_pairs],
            "parameters": {
                name: {
                    "value": float(self.parameters[i]),
                    "unit": self.structure.parameter(name).unit,
                    "cramer_rao": float(self.cramer_rao[i]),
                    "cramer_rao_percent": float(self.cramer_rao_percent[i]),
                    "insensitivity": float(self.insensitivity[i]),
                    "insensitivity_percent": float(self.insensitivity_percent[i]),
                }
                for i, name in enumerate(self.parameter_names)
            },
            "correlation": self.correlation.tolist(),
            "drop_candidates": list(self.drop_candidates),
            "unidentifiable": list(self.unidentifiable),
            "identifiability": self.identifiability,
            "guidance": self.guidance(),
        }


@dataclass(frozen=True)
class _PairData:
    output: str
    input: str
    frequencies: FloatArray
    measured: ComplexArray
    coherence: FloatArray


def _pair_data(
    structure: LinearStructure,
    frf: EstimatedFrequencyResponse,
    pairs: Sequence[Pair] | None,
    frequency_ranges: Mapping[Pair, tuple[float, float]] | tuple[float, float] | None,
    n_points: int | None,
    coherence_threshold: float,
) -> tuple[list[_PairData], list[Pair]]:
    """The fit points of every pair, and the pairs skipped for want of coherent points."""
    named = pairs is not None
    if pairs is None:
        pairs = [
            (y, u)
            for y in structure.outputs
            if y in frf.output_names
            for u in structure.inputs
            if u in frf.input_names
        ]
    if not pairs:
        raise IdentificationError(
            f"no pair to fit: structure outputs {list(structure.outputs)} / inputs "
            f"{list(structure.inputs)}, data outputs {list(frf.output_names)} / inputs "
            f"{list(frf.input_names)}"
        )
    full_range = (float(frf.frequencies[0]), float(frf.frequencies[-1]))
    if isinstance(frequency_ranges, Mapping):
        unknown = sorted(set(frequency_ranges) - set(pairs))
        if unknown:
            raise IdentificationError(
                f"frequency_ranges names pairs {unknown} that are not fitted; fitted: {list(pairs)}"
            )
    data: list[_PairData] = []
    skipped: list[Pair] = []
    for output, input in pairs:
        if output not in structure.outputs or input not in structure.inputs:
            raise IdentificationError(
                f"pair ({output!r}, {input!r}): the structure has outputs "
                f"{list(structure.outputs)} and inputs {list(structure.inputs)}"
            )
        if isinstance(frequency_ranges, Mapping):
            band = frequency_ranges.get((output, input), full_range)
        else:
            band = full_range if frequency_ranges is None else frequency_ranges
        try:
            points = fit_points(frf, output, input, band, n_points, coherence_threshold)
        except IdentificationError:
            if named:
                raise
            skipped.append((output, input))
            continue
        data.append(_PairData(output, input, *points))
    if not data:
        raise IdentificationError(
            f"no pair has 2 or more points with coherence >= {coherence_threshold}; "
            f"tried {list(pairs)}"
        )
    return data, skipped


def _check_finite(
    structure: LinearStructure,
    names: tuple[str, ...],
    theta: FloatArray,
    residuals: FloatArray,
    stage: str,
) -> None:
    """Raise :class:`IdentificationError` when the weighted errors at θ are not finite."""
    if np.all(np.isfinite(residuals)) and np.all(np.isfinite(theta)):
        return
    values = dict(zip(names, theta.tolist(), strict=True))
    try:
        eigenvalues = np.array2string(
            np.sort_complex(np.linalg.eigvals(structure.matrices(theta).A[0])), precision=4
        )
    except np.linalg.LinAlgError:
        eigenvalues = "not computable"
    raise IdentificationError(
        f"the {stage} model produced non-finite frequency responses (an unstable or "
        f"singular model): eigenvalues {eigenvalues}; parameters {values}"
    )


def fit_state_space(
    structure: LinearStructure,
    frf: EstimatedFrequencyResponse,
    pairs: Sequence[Pair] | None = None,
    frequency_ranges: Mapping[Pair, tuple[float, float]] | tuple[float, float] | None = None,
    n_points: int | None = 20,
    coherence_threshold: float = COHERENCE_THRESHOLD,
    restarts: int = 1,
    max_evaluations: int = 2000,
) -> StateSpaceFit:
    """Fit the free parameters of ``structure`` to frequency responses (see the module text).

    Parameters
    ----------
    structure
        The model structure; its free parameters are estimated, starting at their values.
    frf
        Estimated frequency responses.
    pairs
        (output, input) pairs to fit; ``None``: every pair of the structure present in
        ``frf`` that has at least 2 coherent points in its range (the others are listed in
        ``skipped_pairs``).
    frequency_ranges
        ``(ω_min, ω_max)`` [rad/s] per pair, or one range for all; pairs without one (and
        ``None``) use the whole frequency range of ``frf``.
    n_points
        n_ω per pair (the note's 20); ``None`` uses every point.
    coherence_threshold
        Points with γ² below it [-] are left out (0.6: note §3).
    restarts
        Searches restarted from the previous optimum (note §2.4: confirm the minimum).
    max_evaluations
        Residual evaluations per search, each [-].

    Returns
    -------
    StateSpaceFit
        Estimates, cost per pair, J_ave, Cramér–Rao bounds, insensitivities, correlations.
    """
    names = structure.free_names
    if not names:
        raise IdentificationError("fit_state_space: the structure has no free parameter")
    if restarts < 0:
        raise IdentificationError(f"restarts must be >= 0, got {restarts}")
    data, skipped = _pair_data(
        structure, frf, pairs, frequency_ranges, n_points, coherence_threshold
    )
    grid = np.unique(np.concatenate([d.frequencies for d in data]))
    columns = [
        (
            structure.outputs.index(d.output),
            structure.inputs.index(d.input),
            np.searchsorted(grid, d.frequencies),
        )
        for d in data
    ]

    def model(theta: FloatArray) -> list[ComplexArray]:
        """Each pair's model response at its points, shape (b, n_ω_l), for θ (b, n_θ)."""
        response = structure.frequency_response(theta, grid)
        return [response[:, row, column, index] for row, column, index in columns]

    def residuals(theta: FloatArray) -> FloatArray:
        """Stacked weighted errors of all pairs, shape (b, n_r), for θ (b, n_θ)."""
        parts = [
            cifer_residuals(response, d.measured, d.coherence)
            for response, d in zip(model(theta), data, strict=True)
        ]
        return np.concatenate(parts, axis=-1)

    start = np.array([structure.parameter(n).value for n in names], dtype=float)
    floor = np.maximum(1e-2 * np.abs(start), 1e-6)

    def jacobian(theta: FloatArray) -> FloatArray:
        step = _DIFFERENCE_STEP * np.maximum(np.abs(theta), floor)
        shifts = np.diag(step)
        values = residuals(np.vstack([theta + shifts, theta - shifts]))
        return np.asarray(((values[: theta.size] - values[theta.size :]) / (2 * step[:, None])).T)

    theta = start
    _check_finite(structure, names, theta, residuals(theta[None])[0], "starting")
    evaluations = 0
    for _ in range(1 + restarts):
        solution = least_squares(
            lambda t: residuals(t[None])[0],
            theta,
            jac=jacobian,
            method="lm",
            x_scale="jac",
            xtol=1e-12,
            ftol=1e-12,
            gtol=1e-12,
            max_nfev=max_evaluations,
        )
        theta = np.asarray(solution.x, dtype=float)
        evaluations += int(solution.nfev)
    _check_finite(structure, names, theta, residuals(theta[None])[0], "fitted")
    accuracy = parameter_accuracy(jacobian(theta), theta, names)
    responses = model(theta[None])
    pair_fits = tuple(
        PairFit(
            output=d.output,
            input=d.input,
            frequencies=d.frequencies,
            measured=d.measured,
            coherence=d.coherence,
            model=np.asarray(response[0]),
            cost=float(np.sum(cifer_residuals(response[0], d.measured, d.coherence) ** 2)),
        )
        for response, d in zip(responses, data, strict=True)
    )
    cost = float(sum(p.cost for p in pair_fits))
    return StateSpaceFit(
        structure=structure.with_values(dict(zip(names, theta.tolist(), strict=True))),
        parameter_names=names,
        parameters=theta,
        cramer_rao=accuracy.cramer_rao,
        cramer_rao_percent=accuracy.cramer_rao_percent,
        insensitivity=accuracy.insensitivity,
        insensitivity_percent=accuracy.insensitivity_percent,
        correlation=accuracy.correlation,
        pairs=pair_fits,
        cost=cost,
        average_cost=cost / len(pair_fits),
        drop_candidates=tuple(names[i] for i in accuracy.drop_candidates),
        skipped_pairs=tuple(skipped),
        evaluations=evaluations,
        unidentifiable=tuple(names[i] for i in accuracy.unidentifiable),
        identifiability=accuracy.identifiability,
    )


@dataclass(frozen=True)
class StructureReduction:
    """The history of a structure reduction (note §2.5).

    Parameters
    ----------
    fits
        The accepted fits, the full structure first; ``fits[-1]`` is the result.
    dropped
        The parameter fixed between ``fits[i]`` and ``fits[i + 1]``, one per step.
    fixed_values
        The value each dropped parameter was fixed at [its unit].
    rejected
        The last trial, not accepted because J_ave rose too much (None if none was).
    rejected_parameter
        The parameter dropped in that trial ("" if none).
    reason
        Why the reduction stopped.
    """

    fits: tuple[StateSpaceFit, ...]
    dropped: tuple[str, ...]
    fixed_values: tuple[float, ...]
    rejected: StateSpaceFit | None
    rejected_parameter: str
    reason: str

    @property
    def final(self) -> StateSpaceFit:
        """The reduced model's fit."""
        return self.fits[-1]

    def table(self) -> list[dict[str, Any]]:
        """One row per step: dropped parameter, number of free parameters, J_ave, candidates."""
        rows = []
        for i, fit in enumerate(self.fits):
            rows.append(
                {
                    "step": i,
                    "dropped": self.dropped[i - 1] if i else "",
                    "n_free": len(fit.parameter_names),
                    "average_cost": fit.average_cost,
                    "drop_candidates": list(fit.drop_candidates),
                }
            )
        return rows


def _largest_shift(before: StateSpaceFit, after: StateSpaceFit) -> tuple[float, str]:
    """The largest move of a parameter free in both fits, in CR bounds of ``before`` [-]."""
    index = {n: i for i, n in enumerate(before.parameter_names)}
    shifts = {
        n: abs(float(after.parameters[k]) - float(before.parameters[index[n]]))
        / float(before.cramer_rao[index[n]])
        for k, n in enumerate(after.parameter_names)
    }
    moved = max(shifts, key=lambda n: shifts[n])
    return shifts[moved], moved


def reduce_structure(
    structure: LinearStructure,
    frf: EstimatedFrequencyResponse,
    pairs: Sequence[Pair] | None = None,
    frequency_ranges: Mapping[Pair, tuple[float, float]] | tuple[float, float] | None = None,
    n_points: int | None = 20,
    coherence_threshold: float = COHERENCE_THRESHOLD,
    max_cost_rise: float = REDUCTION_COST_RISE,
    fixed_values: Mapping[str, float] | None = None,
    keep: Sequence[str] = (),
    max_shift: float | None = None,
) -> StructureReduction:
    """Drop parameters one at a time until all pass CR% <= 20 and I% <= 10 (note §2.5).

    Each step fixes the first drop candidate of the current fit (the most insensitive if any
    has I% > 10, else the largest CR%) at its value in ``fixed_values`` (0 by default), then
    re-converges from the current estimates. The reduction stops when no candidate is left,
    or when the step raises J_ave by more than ``max_cost_rise``, or moves a remaining
    parameter by more than ``max_shift`` of its Cramér–Rao bounds; that trial is then kept
    aside as ``rejected`` and the previous model is the result.

    Why the shift test: fixing θ_i at 0 moves a correlated θ_j by about
    ``t_i ρ_ij CR_j`` (t_i = |θ_i|/CR_i), while J rises by about t_i². A parameter at
    t_i = 4 (CR% = 25, a drop candidate) costs ΔJ ≈ 16, which the J_ave rule accepts once
    there are 8 or more pairs, and with ρ_ij = 0.8 it biases θ_j by 3 bounds.

    Parameters
    ----------
    structure, frf, pairs, frequency_ranges, n_points, coherence_threshold
        As for :func:`fit_state_space`.
    max_cost_rise
        Largest accepted rise of J_ave per step [-] (the note's "about 2", unconfirmed).
    fixed_values
        Parameter name → value to fix it at when dropped [its unit]; others are fixed at 0.
    keep
        Parameters never dropped (e.g. modal frequencies, which cannot be 0).
    max_shift
        Largest accepted move of any remaining parameter per step, in Cramér–Rao bounds of
        the fit before the step [-]; ``None``: no limit (the note's rule alone).

    Returns
    -------
    StructureReduction
        The accepted fits in order, the dropped parameters and the stopping reason.
    """
    fixed = dict(fixed_values or {})
    unknown = sorted((set(fixed) | set(keep)) - set(structure.parameter_names))
    if unknown:
        raise IdentificationError(
            f"reduce_structure: unknown parameters {unknown}; declared: "
            f"{list(structure.parameter_names)}"
        )
    options: dict[str, Any] = {
        "pairs": pairs,
        "frequency_ranges": frequency_ranges,
        "n_points": n_points,
        "coherence_threshold": coherence_threshold,
    }
    fits = [fit_state_space(structure, frf, **options)]
    dropped: list[str] = []
    values: list[float] = []
    while True:
        current = fits[-1]
        candidates = [n for n in current.drop_candidates if n not in keep]
        if not candidates:
            reason = (
                "all parameters pass (CR% <= 20, I% <= 10)"
                if not current.drop_candidates
                else f"only kept parameters are left to drop: {list(current.drop_candidates)}"
            )
            return StructureReduction(tuple(fits), tuple(dropped), tuple(values), None, "", reason)
        if len(current.parameter_names) == 1:
            reason = "one free parameter left"
            return StructureReduction(tuple(fits), tuple(dropped), tuple(values), None, "", reason)
        name = candidates[0]
        value = float(fixed.get(name, 0.0))
        reduced = current.structure.with_values({name: value}).with_free(
            [n for n in current.parameter_names if n != name]
        )
        trial = fit_state_space(reduced, frf, **options)
        rise = trial.average_cost - current.average_cost
        shift, moved = _largest_shift(current, trial)
        reason = ""
        if rise > max_cost_rise:
            reason = f"dropping {name} raised J_ave by {rise:.3g} > {max_cost_rise:.3g}"
        elif max_shift is not None and shift > max_shift:
            reason = (
                f"dropping {name} moved {moved} by {shift:.3g} > {max_shift:.3g} Cramér–Rao bounds"
            )
        if reason:
            reason += "; kept the previous model"
            return StructureReduction(
                tuple(fits), tuple(dropped), tuple(values), trial, name, reason
            )
        fits.append(trial)
        dropped.append(name)
        values.append(value)
