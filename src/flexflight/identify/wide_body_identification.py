"""Seed 002's identification steps on the simulated wide-body campaign (§III steps 1–5, §IV).

Seed 002 (Theodore et al., AIAA 2008-6894) takes its flight data through five steps:
(1) frequency responses from the sweeps, (2) multi-input conditioning, (3) composite windows,
(4) a state-space fit of the coupled rigid/structural structure of its eqs 5–7, and (5) a
time-domain verification on doublets (Figs 10–11) and automated sweeps (Figs 12–13). Table 4
then lists the identified modes. :func:`identify_wide_body` runs those steps on a campaign
flown by :func:`~flexflight.identify.simulated_campaign.fly_campaign` on the truth of
:func:`~flexflight.identify.wide_body_lateral.wide_body_lateral`:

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
   :func:`~flexflight.identify.transfer_function.fit_points`. A pair is fitted only if at
   least :data:`MIN_COHERENT_POINTS` of the estimation points are coherent.
   **Modal scaling.** The amplitude of a modal coordinate is arbitrary: λ1 → cλ1 maps
   (μ_wb-*, Φ_*1) to (cμ_wb-*, Φ_*1/c) with the same outputs, so the Hessian is singular.
   One Φ per mode is fixed at its truth value, which defines the coordinate:
   Φ_azwt1 = 1 (λ1 is the wing-tip differential deflection) and Φ_ayf2 = 1 (λ2 is the
   fore-minus-aft fuselage deflection).
3. **Reduction.** :func:`~flexflight.identify.state_space_fit.reduce_structure` fixes
   insensitive or poorly determined parameters at 0 one at a time while J_ave rises by no
   more than 2. The modal frequencies and damping ratios are kept.
4. **Verification.** :func:`~flexflight.identify.verification.verify` on the held-out wheel
   and pedal doublets and on the automated wheel and rudder sweeps. Errors are weighted so
   that 1 deg ↔ 1 deg/s ↔ 1 ft/s² (note §2.6).

The modal table (Table 4 analogue) takes the rigid figures from the eigenvalues of the
identified rigid block (the structure has no aeroelastic coupling terms, so these are also
the full model's rigid poles) and the structural ones from the parameters. Its Cramér–Rao
bounds are propagated from the fit's covariance, ``σ_f² = ∇fᵀ C ∇f`` with
``C_ij = CR_i CR_j ρ_ij``, by central differences.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from numpy.typing import NDArray

from flexflight.errors import IdentificationError
from flexflight.identify.frequency_response import (
    EstimatedFrequencyResponse,
    estimate_frequency_response,
)
from flexflight.identify.linear_structure import LinearStructure
from flexflight.identify.parameterized_model import LinearStructureModel
from flexflight.identify.simulated_campaign import concatenated, maneuver_records
from flexflight.identify.state_space_fit import (
    COHERENCE_THRESHOLD,
    Pair,
    StateSpaceFit,
    StructureReduction,
    reduce_structure,
)
from flexflight.identify.verification import Verification, verify
from flexflight.identify.wide_body_lateral import WideBodyModes
from flexflight.model.flight_data import FlightData

FloatArray = NDArray[np.float64]

SURFACES = ("aileron", "flaperon", "rudder")
"""δ_ail, δ_flp, δ_rud: the measured surface positions, inputs of seed 002 eq. 5."""
OUTPUTS = ("beta", "p", "r", "phi", "ay", "daz_wt", "day_fs")
"""β, p, r, φ, a_y, Δa_z-wt, Δa_y-fs (seed 002 eq. 7)."""
MODAL_SCALING = {"Phi_azwt1": 1.0, "Phi_ayf2": 1.0}
"""The Φ fixed per mode to define the modal coordinates (module text)."""
KEPT = ("omega_wb", "zeta_wb", "omega_fb", "zeta_fb")
"""Parameters the reduction never drops (a mode needs its frequency and damping)."""
MIN_COHERENT_POINTS = 20
"""Coherent estimation points (γ² ≥ 0.6) a pair's band needs for the pair to be fitted [-]."""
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
class WideBodyIdentification:
    """Everything seed 002's steps produce for one campaign.

    Parameters
    ----------
    truth
        The truth structure (with its gust input).
    start
        The fit structure at its starting values (gust removed, modal scaling fixed).
    frequency_response
        The joined responses of step 1 (δ_ail, δ_flp from the roll set, δ_rud from the
        pedal set).
    surface_responses
        Surface → the conditioned set its column was taken from.
    pairs
        The fitted (output, input) pairs.
    frequency_ranges
        Each pair's coherent range (ω_min, ω_max) [rad/s].
    reduction
        Steps 2–3: the full fit first, then one fit per dropped parameter.
    doublets, sweeps
        Step 4: verification on the doublets and on the automated wheel and rudder sweeps.
    modes
        Table 4 analogue, in :data:`MODAL_NAMES` order.
    """

    truth: LinearStructure
    start: LinearStructure
    frequency_response: EstimatedFrequencyResponse
    surface_responses: dict[str, EstimatedFrequencyResponse]
    pairs: tuple[Pair, ...]
    frequency_ranges: dict[Pair, tuple[float, float]]
    reduction: StructureReduction
    doublets: Verification
    sweeps: Verification
    modes: tuple[ModalFigure, ...]

    @property
    def fit(self) -> StateSpaceFit:
        """The final (reduced) fit."""
        return self.reduction.final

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
    covariance = fit.correlation * np.outer(fit.cramer_rao, fit.cramer_rao)
    bounds = np.sqrt(np.einsum("if,ij,jf->f", gradient, covariance, gradient))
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


def identify_wide_body(
    truth: LinearStructure,
    modes: WideBodyModes,
    data: FlightData,
    windows: Sequence[float] = WINDOWS,
    spread: float = 0.3,
    seed: int = 0,
    max_cost_rise: float = 2.0,
) -> WideBodyIdentification:
    """Seed 002's steps 1–5 on a flown campaign (see the module text).

    Parameters
    ----------
    truth, modes
        The truth and its modal figures (``wide_body_lateral()``).
    data
        The campaign (``fly_campaign(truth, seed002_campaign(modes), seed)``); it must hold
        at least one roll-surface sweep, one pedal or rudder sweep and the doublets to verify.
    windows
        Composite window lengths T_win [s].
    spread, seed
        Starting values of the fit (:func:`fit_structure`).
    max_cost_rise
        Largest rise of J_ave accepted per reduction step [-].

    Returns
    -------
    WideBodyIdentification
    """
    sets = {
        "aileron": _maneuvers(data, lambda n: n.startswith("automated_aileron_sweep")),
        "flaperon": _maneuvers(data, lambda n: n.startswith("automated_flaperon_sweep")),
        "rudder": _maneuvers(data, lambda n: "sweep" in n and ("pedal" in n or "rudder" in n)),
    }
    doublets = _maneuvers(data, lambda n: "doublet" in n)
    checks = _maneuvers(
        data, lambda n: n.startswith("automated_wheel_sweep") or n.startswith("automated_rudder")
    )
    for label, names in (*sets.items(), ("doublet", doublets)):
        if not names:
            raise IdentificationError(
                f"data: no {label} maneuvers among {[m.name for m in data.maneuvers]}; "
                "expected seed 002's automated aileron and flaperon sweeps, pedal or rudder "
                "sweeps and doublets"
            )
    omega = np.asarray(FREQUENCIES)
    estimates = {}
    for surface, names in sets.items():
        joined = concatenated(data, names)
        inputs = ("aileron", "rudder") if surface == "rudder" else SURFACES
        estimates[surface] = estimate_frequency_response(
            joined.times,
            {n: joined.channel(n) for n in inputs},
            {n: joined.channel(n) for n in OUTPUTS},
            omega,
            windows,
            modes=[(modes.zeta_dr, modes.omega_dr)],
        )
    frf = responses_by_input([(estimates[s], (s,)) for s in SURFACES])
    ranges = coherent_ranges(frf)
    start = fit_structure(truth, spread, seed)
    reduction = reduce_structure(
        start,
        frf,
        pairs=tuple(ranges),
        frequency_ranges=ranges,
        max_cost_rise=max_cost_rise,
        keep=KEPT,
    )
    final = reduction.final
    model = LinearStructureModel(final.structure)
    verifications = [
        verify(
            model,
            final.parameters,
            maneuver_records(data, names, SURFACES, OUTPUTS),
            VERIFICATION_WEIGHTS,
        )
        for names in (doublets, checks)
    ]
    return WideBodyIdentification(
        truth=truth,
        start=start,
        frequency_response=frf,
        surface_responses=estimates,
        pairs=tuple(ranges),
        frequency_ranges=ranges,
        reduction=reduction,
        doublets=verifications[0],
        sweeps=verifications[1],
        modes=modal_table(final, modes),
    )
