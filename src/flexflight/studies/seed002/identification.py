"""Seed 002's identification steps on the simulated wide-body campaign (§III steps 1–5, §IV).

Seed 002 (Theodore et al., AIAA 2008-6894) takes its flight data through five steps:
(1) frequency responses from the sweeps, (2) multi-input conditioning, (3) composite windows,
(4) a state-space fit of the coupled rigid/structural structure of its eqs 5–7, and (5) a
time-domain verification on doublets (Figs 10–11) and automated sweeps (Figs 12–13). Table 4
then lists the identified modes. :func:`identify_wide_body` runs those steps on a campaign
flown by :func:`~flexflight.studies.seed002.campaign.fly_campaign` on the truth of
:func:`~flexflight.studies.seed002.lateral_model.wide_body_lateral`:

1. **Frequency responses.** Two sets, as in seed 002 Figs 8 (aileron inputs) and 9 (rudder
   inputs): the roll set (manual and automated wheel sweeps, automated aileron and flaperon
   sweeps) conditioned on δ_ail, δ_flp, δ_rud; the pedal set (manual pedal and automated
   rudder sweeps) conditioned on δ_ail, δ_rud. The wheel drives aileron and flaperon
   through the same gearing, so on the pedal sweeps' off-axis wheel corrections the two
   surfaces are the same signal up to sensor noise; conditioning on both would invert a
   singular input matrix. Only that set's δ_rud column is used, and it is unbiased either
   way, because the wheel's effect is removed as one input. Inputs are the measured surface
   positions; composite windows default to 20/40/80/140 s with 80 % overlap. The δ_ail and
   δ_flp columns of the roll set and the δ_rud column of the pedal set are joined into one
   response (:func:`responses_by_input`).
2. **Fit.** The structure is the truth's with the side-gust input removed (it is not
   measured). It is started off the truth: every free parameter is multiplied by
   ``1 + s·U(−1, 1)`` (s = 0.3 by default, fixed seed). Each pair is fitted over its
   coherent range: the points with γ² ≥ 0.6 picked by
   :func:`~flexflight.identify.frequency_domain.transfer_function.fit_points`. A pair is fitted
   only if at least :data:`MIN_COHERENT_POINTS` of the estimation points are coherent.
   **Modal scaling.** The amplitude of a modal coordinate is arbitrary: λ1 → cλ1 maps
   (μ_wb-*, Φ_*1) to (cμ_wb-*, Φ_*1/c) with the same outputs, so the Hessian is singular.
   One Φ per mode is fixed at its truth value, which defines the coordinate:
   Φ_azwt1 = 1 (λ1 is the wing-tip differential deflection) and Φ_ayf2 = 1 (λ2 is the
   fore-minus-aft fuselage deflection).
3. **Reduction.** :func:`~flexflight.identify.frequency_domain.state_space_fit.reduce_structure`
fixes
   insensitive or poorly determined parameters at 0 one at a time while J_ave rises by no
   more than 2 and no remaining parameter moves by more than one Cramér–Rao bound
   (:data:`MAX_PARAMETER_SHIFT`). The modal frequencies and damping ratios are kept.
4. **Second pass (window rule).** Pass 1 weights the composite windows by random error
   only, which favours the 20- and 40-s windows near the Dutch-roll peak although seed 002
   eq. 2 asks for 11/(ζω) ≈ 90 s: ζ_dr comes out +22 to +40 % on campaign seeds 1–6. Pass 2
   re-estimates the responses declaring the modes identified in pass 1 (the analyst applies
   the guideline with the identified mode, seed 002 §III) to the sets of
   :data:`MODE_SETS`, so windows shorter than the rule get no weight near each mode, and
   re-fits and reduces again from the pass-1 estimate with every parameter free.
5. **Verification.** :func:`~flexflight.identify.time_domain.verification.verify` on the held-out
wheel
   and pedal doublets and on the automated wheel and rudder sweeps. Errors are weighted so
   that 1 deg ↔ 1 deg/s ↔ 1 ft/s² (note §2.6).

The modal table (Table 4 analogue) takes the rigid figures from the eigenvalues of the
identified rigid block (the structure has no aeroelastic coupling terms, so these are also
the full model's rigid poles) and the structural ones from the parameters. Its Cramér–Rao
bounds are propagated from the fit's covariance, ``σ_f² = ∇fᵀ C ∇f`` with
``C_ij = CR_i CR_j ρ_ij``, by central differences.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from numpy.typing import NDArray

from flexflight.errors import IdentificationError
from flexflight.identify.frequency_domain.frequency_response import (
    EstimatedFrequencyResponse,
    estimate_frequency_response,
)
from flexflight.identify.frequency_domain.state_space_fit import (
    COHERENCE_THRESHOLD,
    Pair,
    StateSpaceFit,
    StructureReduction,
    reduce_structure,
)
from flexflight.identify.structures.linear_structure import LinearStructure
from flexflight.identify.structures.parameterized_model import LinearStructureModel
from flexflight.identify.time_domain.verification import Verification, verify
from flexflight.model.flight_data import FlightData
from flexflight.studies.seed002.campaign import concatenated, maneuver_records
from flexflight.studies.seed002.lateral_model import WideBodyModes

FloatArray = NDArray[np.float64]

SURFACES = ("aileron", "flaperon", "rudder")
"""δ_ail, δ_flp, δ_rud: the measured surface positions, inputs of seed 002 eq. 5."""
OUTPUTS = ("beta", "p", "r", "phi", "ay", "daz_wt", "day_fs")
"""β, p, r, φ, a_y, Δa_z-wt, Δa_y-fs (seed 002 eq. 7)."""
MODAL_SCALING = {"Phi_azwt1": 1.0, "Phi_ayf2": 1.0}
"""The Φ fixed per mode to define the modal coordinates (module text)."""
MODE_SETS = {"dr": ("rudder",), "wb": ("aileron", "flaperon"), "fb": ("rudder",)}
"""Sweep sets whose composites the window rule is applied to, per mode (pass 2): each
bending mode to the sets of the surfaces that drive it in seed 002 eq. 6 (μ_wb-δail,
μ_wb-δflp; μ_fb-δrud), the Dutch roll to the pedal set, where seed 002 Table 3 applies the
rule (β/δ_rud) and whose 940 s of record hold six 140-s windows. Declaring the Dutch roll to
the 360-s roll sets too brought β, r, a_y/δ_ail in as coherent pairs with J_l up to 400 and
made the fit diverge on seed 5 (docs/wide-body-campaign.md)."""
KEPT = ("omega_wb", "zeta_wb", "omega_fb", "zeta_fb")
"""Parameters the reduction never drops (a mode needs its frequency and damping)."""
MAX_PARAMETER_SHIFT = 1.0
"""Largest move of a remaining parameter per reduction step, in its Cramér–Rao bounds [-]
(``reduce_structure(max_shift=...)``). Without it the J_ave rule (ΔJ_ave <= 2 with 15 pairs:
ΔJ <= 30) let the reduction fix N_ail or N_flp (truth −0.009, −0.005 1/s², about 4 bounds
from 0) at 0, and that step alone moved 1/T_r by −3 to −7 % (3–6 bounds) on seeds 1, 3, 4, 6."""
MIN_COHERENT_POINTS = 15
"""Coherent estimation points (γ² ≥ 0.6) a pair's band needs for the pair to be fitted [-]:
15 points at 3 % spacing span a factor 1.6 in frequency, several half-power bands of the
fuselage mode (±ζω = ±0.4 rad/s at 20 rad/s). With 20, Δa_y-fs/δ_rud (14.9–26.8 rad/s, 19
points on seed 3) was left out and nothing observed the fuselage mode."""
MAX_COHERENCE_GAP = 5
"""Incoherent points (≈ 3 % of frequency each) bridged inside one coherent band [-]."""
FREQUENCIES = tuple(float(w) for w in np.geomspace(0.3, 40.0, 160))
"""Estimation frequencies ω [rad/s]: from the lowest swept frequency (the manual sweeps'
0.05 Hz; below it the coherence comes from sweep fades and turbulence) to twice ω_fb."""
WINDOWS = (20.0, 40.0, 80.0, 140.0)
"""Composite windows T_win [s]; 140 s is seed 002's longest window."""
VERIFICATION_WEIGHTS = {
    "beta": float(np.degrees(1.0) ** 2),
    "p": float(np.degrees(1.0) ** 2),
    "r": float(np.degrees(1.0) ** 2),
    "phi": float(np.degrees(1.0) ** 2),
    "ay": 1.0 / 0.3048**2,
    "daz_wt": 1.0 / 0.3048**2,
    "day_fs": 1.0 / 0.3048**2,
}
"""W_ii of J_rms [1/unit²]: errors counted in deg, deg/s and ft/s² (note §2.6)."""


@dataclass(frozen=True)
class ModalFigure:
    """One entry of the Table 4 analogue.

    Parameters
    ----------
    name
        ``"zeta_dr"``, ``"omega_dr"``, ``"roll_pole"`` (1/T_r), ``"spiral_pole"`` (1/T_s),
        ``"omega_wb"``, ``"zeta_wb"``, ``"omega_fb"``, ``"zeta_fb"``, ``"wb_ratio"``
        (ω_wb T_r) or ``"fb_ratio"`` (ω_fb/ω_dr).
    unit
        Unit text.
    identified, truth
        Values [unit].
    cramer_rao
        Propagated Cramér–Rao bound [unit].
    """

    name: str
    unit: str
    identified: float
    truth: float
    cramer_rao: float

    @property
    def error_percent(self) -> float:
        """``100 (identified/truth − 1)`` [%]."""
        return 100.0 * (self.identified / self.truth - 1.0)

    @property
    def error_in_bounds(self) -> float:
        """|identified − truth| in Cramér–Rao bounds [-]."""
        return abs(self.identified - self.truth) / self.cramer_rao


@dataclass(frozen=True)
class IdentificationPass:
    """One pass of steps 1–3.

    Parameters
    ----------
    declared_modes
        (ζ, ω_n) declared to the composite windows [-, rad/s]; empty in pass 1.
    surface_responses
        Surface → the conditioned set its column was taken from.
    frequency_response
        The joined responses (δ_ail, δ_flp from the roll set, δ_rud from the pedal set).
    frequency_ranges
        Each fitted pair's coherent range (ω_min, ω_max) [rad/s].
    reduction
        The full fit first, then one fit per dropped parameter.
    """

    declared_modes: dict[str, tuple[tuple[float, float], ...]]
    surface_responses: dict[str, EstimatedFrequencyResponse]
    frequency_response: EstimatedFrequencyResponse
    frequency_ranges: dict[Pair, tuple[float, float]]
    reduction: StructureReduction


@dataclass(frozen=True)
class WideBodyIdentification:
    """Everything seed 002's steps produce for one campaign.

    Parameters
    ----------
    truth
        The truth structure (with its gust input).
    start
        The fit structure at its starting values (gust removed, modal scaling fixed).
    passes
        Steps 1–3 once (no mode declared) or twice (pass 2 with the pass-1 modes declared
        to the window rule); the last is the result.
    doublets, sweeps
        Step 4: verification on the doublets and on the automated wheel and rudder sweeps.
    modes
        Table 4 analogue of the last pass, in :data:`MODAL_NAMES` order.
    """

    truth: LinearStructure
    start: LinearStructure
    passes: tuple[IdentificationPass, ...]
    doublets: Verification
    sweeps: Verification
    modes: tuple[ModalFigure, ...]

    @property
    def result(self) -> IdentificationPass:
        """The last pass."""
        return self.passes[-1]

    @property
    def frequency_response(self) -> EstimatedFrequencyResponse:
        """The joined responses of the last pass."""
        return self.result.frequency_response

    @property
    def surface_responses(self) -> dict[str, EstimatedFrequencyResponse]:
        """Surface → the conditioned set of the last pass its column was taken from."""
        return self.result.surface_responses

    @property
    def frequency_ranges(self) -> dict[Pair, tuple[float, float]]:
        """The fitted pairs' coherent ranges in the last pass [rad/s]."""
        return self.result.frequency_ranges

    @property
    def pairs(self) -> tuple[Pair, ...]:
        """The fitted (output, input) pairs of the last pass."""
        return tuple(self.result.frequency_ranges)

    @property
    def reduction(self) -> StructureReduction:
        """The last pass's reduction history."""
        return self.result.reduction

    @property
    def fit(self) -> StateSpaceFit:
        """The final (reduced) fit."""
        return self.result.reduction.final

    def mode(self, name: str) -> ModalFigure:
        """The modal figure called ``name``."""
        for figure in self.modes:
            if figure.name == name:
                return figure
        raise IdentificationError(f"no modal figure {name!r}; known: {list(MODAL_NAMES)}")


MODAL_NAMES = (
    "spiral_pole",
    "zeta_dr",
    "omega_dr",
    "roll_pole",
    "omega_wb",
    "zeta_wb",
    "wb_ratio",
    "omega_fb",
    "zeta_fb",
    "fb_ratio",
)
"""Table 4's entries in its order, with the two ratios."""
MODAL_UNITS = {
    "spiral_pole": "1/s",
    "zeta_dr": "-",
    "omega_dr": "rad/s",
    "roll_pole": "1/s",
    "omega_wb": "rad/s",
    "zeta_wb": "-",
    "wb_ratio": "-",
    "omega_fb": "rad/s",
    "zeta_fb": "-",
    "fb_ratio": "-",
}


def responses_by_input(
    parts: Sequence[tuple[EstimatedFrequencyResponse, Sequence[str]]],
) -> EstimatedFrequencyResponse:
    """Join the columns of several responses, each input taken from the set that excites it.

    Parameters
    ----------
    parts
        (response, inputs to take from it); all on the same frequencies, windows and outputs.

    Returns
    -------
    EstimatedFrequencyResponse
        Inputs in the order given. The multiple coherence and the output autospectra are
        those of the first part (they describe one set's outputs, not a pair).
    """
    first = parts[0][0]
    for frf, names in parts:
        if not np.array_equal(frf.frequencies, first.frequencies) or (
            frf.output_names != first.output_names
        ):
            raise IdentificationError(
                "responses_by_input: every part needs the same frequencies and outputs "
                f"{list(first.output_names)}; got outputs {list(frf.output_names)}"
            )
        missing = sorted(set(names) - set(frf.input_names))
        if missing:
            raise IdentificationError(
                f"responses_by_input: inputs {missing} are not in the part's inputs "
                f"{list(frf.input_names)}"
            )

    def join(field: str, axis: int) -> Any:
        return np.concatenate(
            [
                np.take(getattr(frf, field), [frf.input_names.index(n) for n in names], axis)
                for frf, names in parts
            ],
            axis=axis,
        )

    return replace(
        first,
        input_names=tuple(n for _, names in parts for n in names),
        response=join("response", 1),
        coherence=join("coherence", 1),
        random_error=join("random_error", 1),
        window_response=join("window_response", 2),
        window_coherence=join("window_coherence", 2),
        window_random_error=join("window_random_error", 2),
        input_autospectra=join("input_autospectra", 0),
        window_check_passed=all(frf.window_check_passed for frf, _ in parts),
        warnings=tuple(w for frf, _ in parts for w in frf.warnings),
    )


def fit_structure(truth: LinearStructure, spread: float = 0.3, seed: int = 0) -> LinearStructure:
    """The truth's structure without its gust input, modal scaling fixed, started off truth.

    Parameters
    ----------
    truth
        Seed 002 eqs 5–7 as built by ``wide_body_lateral`` (inputs include ``gust_v``).
    spread
        Free parameters start at ``θ_true (1 + spread·U(−1, 1))`` [-].
    seed
        Seed of the starting values.
    """
    if not 0 <= spread < 1:
        raise IdentificationError(f"spread = {spread!r}; expected 0 <= spread < 1")
    missing = sorted(set(SURFACES) - set(truth.inputs))
    if missing:
        raise IdentificationError(f"truth inputs {list(truth.inputs)} lack surfaces {missing}")
    structure = replace(
        truth,
        inputs=SURFACES,
        G={k: v for k, v in truth.G.items() if k[1] in SURFACES},
        D={k: v for k, v in truth.D.items() if k[1] in SURFACES},
        delays={k: v for k, v in truth.delays.items() if k in SURFACES},
    ).with_values(MODAL_SCALING)
    free = [n for n in structure.free_names if n not in MODAL_SCALING]
    structure = structure.with_free(free)
    rng = np.random.default_rng(seed)
    factors = 1.0 + spread * rng.uniform(-1.0, 1.0, len(free))
    return structure.with_values(
        {n: structure.parameter(n).value * f for n, f in zip(free, factors, strict=True)}
    )


def coherent_range(
    frf: EstimatedFrequencyResponse,
    output: str,
    input: str,
    threshold: float = COHERENCE_THRESHOLD,
    max_gap: int = MAX_COHERENCE_GAP,
) -> tuple[tuple[float, float], int]:
    """The widest band of coherent points of one pair and how many points it holds.

    Points with γ² ≥ ``threshold`` form runs; runs separated by at most ``max_gap``
    incoherent points (a dip at a zero of the response) are one band.

    Returns
    -------
    tuple
        ((ω_min, ω_max) [rad/s], number of coherent points in the band); ((nan, nan), 0) when
        no point is coherent.
    """
    coherent = np.flatnonzero(np.nan_to_num(frf.pair_coherence(output, input)) >= threshold)
    if coherent.size == 0:
        return (float("nan"), float("nan")), 0
    breaks = np.flatnonzero(np.diff(coherent) > max_gap + 1)
    bands = np.split(coherent, breaks + 1)
    widest = max(bands, key=len)
    omega = frf.frequencies
    return (float(omega[widest[0]]), float(omega[widest[-1]])), int(widest.size)


def coherent_ranges(
    frf: EstimatedFrequencyResponse,
    outputs: Sequence[str] = OUTPUTS,
    inputs: Sequence[str] = SURFACES,
    threshold: float = COHERENCE_THRESHOLD,
    min_points: int = MIN_COHERENT_POINTS,
) -> dict[Pair, tuple[float, float]]:
    """The pairs whose widest coherent band (:func:`coherent_range`) has ``min_points``."""
    ranges = {}
    for y in outputs:
        for u in inputs:
            band, count = coherent_range(frf, y, u, threshold)
            if count >= min_points:
                ranges[(y, u)] = band
    return ranges


def _rigid_figures(structure: LinearStructure, theta: FloatArray) -> FloatArray:
    """(1/T_s, ζ_dr, ω_dr, 1/T_r) of the rigid 4×4 block for each θ row, shape (b, 4)."""
    a = structure.matrices(theta).A[:, :4, :4]
    out = np.zeros((a.shape[0], 4))
    for k, block in enumerate(a):
        eigenvalues = np.linalg.eigvals(block)
        pair = eigenvalues[eigenvalues.imag > 0]
        real = np.sort(-eigenvalues[np.abs(eigenvalues.imag) == 0].real)
        if pair.size != 1 or real.size != 2:
            raise IdentificationError(
                f"identified rigid block has eigenvalues {eigenvalues}; expected one "
                "Dutch-roll pair and two real roots (spiral, roll)"
            )
        omega = float(abs(pair[0]))
        out[k] = (real[0], -pair[0].real / omega, omega, real[1])
    return out


def modal_figures(structure: LinearStructure, theta: FloatArray) -> FloatArray:
    """The :data:`MODAL_NAMES` figures for each θ row (free values), shape (b, 10)."""
    batch = np.atleast_2d(theta)
    full = structure.full_values(batch)
    named = {n: full[:, i] for i, n in enumerate(structure.parameter_names)}
    rigid = _rigid_figures(structure, batch)
    return np.column_stack(
        [
            rigid,
            named["omega_wb"],
            named["zeta_wb"],
            named["omega_wb"] / rigid[:, 3],
            named["omega_fb"],
            named["zeta_fb"],
            named["omega_fb"] / rigid[:, 2],
        ]
    )


def modal_table(fit: StateSpaceFit, truth: WideBodyModes) -> tuple[ModalFigure, ...]:
    """Identified modal figures with propagated Cramér–Rao bounds, against the truth."""
    structure, theta = fit.structure, fit.parameters
    step = 1e-6 * np.maximum(np.abs(theta), 1e-3)
    shifts = np.diag(step)
    values = modal_figures(structure, np.vstack([theta, theta + shifts, theta - shifts]))
    n = theta.size
    gradient = (values[1 : n + 1] - values[n + 1 :]) / (2.0 * step[:, None])
    # the identifiable block propagates; a figure that moves with an unidentifiable
    # parameter (infinite bound) has an infinite bound itself
    known = np.isfinite(fit.cramer_rao)
    covariance = fit.correlation[np.ix_(known, known)] * np.outer(
        fit.cramer_rao[known], fit.cramer_rao[known]
    )
    bounds = np.sqrt(np.einsum("if,ij,jf->f", gradient[known], covariance, gradient[known]))
    bounds[np.any(gradient[~known] != 0.0, axis=0)] = np.inf
    reference = {
        "spiral_pole": truth.spiral_pole,
        "zeta_dr": truth.zeta_dr,
        "omega_dr": truth.omega_dr,
        "roll_pole": truth.roll_pole,
        "omega_wb": truth.omega_wb,
        "zeta_wb": truth.zeta_wb,
        "wb_ratio": truth.omega_wb / truth.roll_pole,
        "omega_fb": truth.omega_fb,
        "zeta_fb": truth.zeta_fb,
        "fb_ratio": truth.omega_fb / truth.omega_dr,
    }
    return tuple(
        ModalFigure(name, MODAL_UNITS[name], float(values[0, i]), reference[name], float(bounds[i]))
        for i, name in enumerate(MODAL_NAMES)
    )


def _maneuvers(data: FlightData, keep: Callable[[str], bool]) -> list[str]:
    return [m.name for m in data.maneuvers if keep(m.name)]


def identification_sets(data: FlightData) -> dict[str, list[str]]:
    """Maneuver names of the three sweep sets, the doublets and the verification sweeps.

    Keys: ``"aileron"`` and ``"flaperon"`` (the automated single-surface sweeps), ``"rudder"``
    (manual pedal and automated rudder sweeps), ``"doublet"`` and ``"check"`` (automated
    wheel and rudder sweeps). Raises :class:`IdentificationError` when a set is empty.
    """
    sets = {
        "aileron": _maneuvers(data, lambda n: n.startswith("automated_aileron_sweep")),
        "flaperon": _maneuvers(data, lambda n: n.startswith("automated_flaperon_sweep")),
        "rudder": _maneuvers(data, lambda n: "sweep" in n and ("pedal" in n or "rudder" in n)),
        "doublet": _maneuvers(data, lambda n: "doublet" in n),
        "check": _maneuvers(
            data,
            lambda n: n.startswith("automated_wheel_sweep") or n.startswith("automated_rudder"),
        ),
    }
    for label, names in sets.items():
        if not names:
            raise IdentificationError(
                f"data: no {label} maneuvers among {[m.name for m in data.maneuvers]}; "
                "expected seed 002's automated aileron and flaperon sweeps, pedal or rudder "
                "sweeps, doublets and automated wheel and rudder sweeps"
            )
    return sets


def surface_responses(
    data: FlightData,
    sets: dict[str, list[str]],
    windows: Sequence[float] = WINDOWS,
    modes: Mapping[str, Sequence[tuple[float, float]]] | None = None,
) -> dict[str, EstimatedFrequencyResponse]:
    """Step 1: the conditioned responses of each sweep set (module text).

    Parameters
    ----------
    data, sets
        The campaign and :func:`identification_sets`.
    windows
        Composite window lengths T_win [s].
    modes
        Surface → lightly damped modes (ζ [-], ω_n [rad/s]) declared to that set's composite
        (seed 002 eq. 2): near each, windows shorter than 11/(ζω_n) are left out.
    """
    omega = np.asarray(FREQUENCIES)
    estimates = {}
    for surface in SURFACES:
        joined = concatenated(data, sets[surface])
        inputs = ("aileron", "rudder") if surface == "rudder" else SURFACES
        estimates[surface] = estimate_frequency_response(
            joined.times,
            {n: joined.channel(n) for n in inputs},
            {n: joined.channel(n) for n in OUTPUTS},
            omega,
            windows,
            modes=(modes or {}).get(surface, ()),
        )
    return estimates


def identified_modes(fit: StateSpaceFit) -> tuple[tuple[float, float], ...]:
    """(ζ, ω_n) of the Dutch roll, wing bending and fuselage bending of a fit [-, rad/s]."""
    figures = dict(zip(MODAL_NAMES, modal_figures(fit.structure, fit.parameters)[0], strict=True))
    return tuple(
        (float(figures[f"zeta_{m}"]), float(figures[f"omega_{m}"])) for m in ("dr", "wb", "fb")
    )


def identification_pass(
    start: LinearStructure,
    data: FlightData,
    sets: dict[str, list[str]],
    windows: Sequence[float],
    declared_modes: Mapping[str, tuple[tuple[float, float], ...]],
    max_cost_rise: float,
) -> IdentificationPass:
    """Steps 1–3 (responses, fit from ``start``, reduction) with the modes declared."""
    estimates = surface_responses(data, sets, windows, declared_modes)
    frf = responses_by_input([(estimates[s], (s,)) for s in SURFACES])
    ranges = coherent_ranges(frf)
    reduction = reduce_structure(
        start,
        frf,
        pairs=tuple(ranges),
        frequency_ranges=ranges,
        max_cost_rise=max_cost_rise,
        keep=KEPT,
        max_shift=MAX_PARAMETER_SHIFT,
    )
    return IdentificationPass(dict(declared_modes), estimates, frf, ranges, reduction)


def declared_modes(
    modes: Sequence[tuple[float, float]],
) -> dict[str, tuple[tuple[float, float], ...]]:
    """Surface set → the modes (Dutch roll, wing, fuselage bending) declared to its composite.

    ``modes`` are (ζ, ω_n) of the Dutch roll, wing bending and fuselage bending in that order
    [-, rad/s] (:func:`identified_modes`); each goes to the sets of :data:`MODE_SETS`.
    """
    named = dict(zip(("dr", "wb", "fb"), modes, strict=True))
    return {
        surface: tuple(named[m] for m, sets in MODE_SETS.items() if surface in sets)
        for surface in SURFACES
    }


def identify_wide_body(
    truth: LinearStructure,
    modes: WideBodyModes,
    data: FlightData,
    windows: Sequence[float] = WINDOWS,
    spread: float = 0.3,
    seed: int = 0,
    max_cost_rise: float = 2.0,
    two_pass: bool = True,
) -> WideBodyIdentification:
    """Seed 002's steps 1–5 on a flown campaign (see the module text).

    Parameters
    ----------
    truth, modes
        The truth and its modal figures (``wide_body_lateral()``); the truth only supplies
        the structure and, perturbed, the starting values; ``modes`` only the Table 4
        reference.
    data
        The campaign (``fly_campaign(truth, seed002_campaign(modes), seed)``); it must hold
        the automated aileron and flaperon sweeps, pedal or rudder sweeps, doublets and
        automated wheel and rudder sweeps (:func:`identification_sets`).
    windows
        Composite window lengths T_win [s].
    spread, seed
        Starting values of the fit (:func:`fit_structure`).
    max_cost_rise
        Largest rise of J_ave accepted per reduction step [-].
    two_pass
        Re-estimate the responses declaring the modes identified in pass 1 to the window rule
        (:data:`MODE_SETS`) and re-fit from the pass-1 estimate (module text).

    Returns
    -------
    WideBodyIdentification
    """
    sets = identification_sets(data)
    start = fit_structure(truth, spread, seed)
    passes = [identification_pass(start, data, sets, windows, {}, max_cost_rise)]
    if two_pass:
        first = passes[0].reduction.final
        restart = first.structure.with_free(start.free_names)
        declared = declared_modes(identified_modes(first))
        passes.append(identification_pass(restart, data, sets, windows, declared, max_cost_rise))
    final = passes[-1].reduction.final
    model = LinearStructureModel(final.structure)
    verifications = [
        verify(
            model,
            final.parameters,
            maneuver_records(data, sets[label], SURFACES, OUTPUTS),
            VERIFICATION_WEIGHTS,
        )
        for label in ("doublet", "check")
    ]
    return WideBodyIdentification(
        truth=truth,
        start=start,
        passes=tuple(passes),
        doublets=verifications[0],
        sweeps=verifications[1],
        modes=modal_table(final, modes),
    )
