"""Transfer-function fits with time delay to estimated frequency responses (CIFER NAVFIT-type).

The model is seed 002 eq. 1's form (Theodore et al., AIAA 2008: a 1st/2nd-order Dutch-roll
model with an equivalent delay), generalised to any orders m <= n:

``T(s) = (b_m s^m + … + b_0) / (s^n + a_{n-1} s^{n-1} + … + a_0) · e^{-τ s}``

with parameters θ = (b_m … b_0, a_{n-1} … a_0, τ). It is fitted to one pair of an
:class:`~flexflight.identify.frequency_domain.frequency_response.EstimatedFrequencyResponse` by
minimising the cost of ``shared/notes/system-identification.md`` §2.4 (Tischler & Remple 2012):

``J = (20/n_ω) Σ_ω W_γ [W_g (|T̂| − |T|)²_dB + W_p (∠T̂ − ∠T)²_deg]``

with ``W_g = 1``, ``W_p = 0.01745`` and the coherence weight ``W_γ = [1.58 (1 − e^{−γ²})]²``,
over ``n_ω`` (20 by default) log-spaced points, by :func:`scipy.optimize.least_squares` on the
weighted residuals. Starting values come from a linear (Sanathanan–Koerner-iterated Levy)
fit at each delay of a grid. The accuracy measures are those of the note's §2.5: with D the
gradient of the weighted errors, ``H = (20/n_ω) Σ Dᵀ W D`` (the Gauss–Newton Hessian of J, here
``JᵣᵀJᵣ`` of the weighted residual Jacobian), the Cramér–Rao bound ``CR_i = sqrt((H⁻¹)_ii)`` and
the insensitivity ``I_i = 1/sqrt(H_ii)``, both also in % of |θ_i|. H is inverted by
:func:`~flexflight.identify.accuracy.information_accuracy`: parameters the data cannot
determine (null directions of H, e.g. a numerator and a denominator factor that cancel) are
named in ``unidentifiable`` and get CR = CR% = inf, not the 0 of a plain pseudo-inverse.
Parameters with CR% > 20 or I% > 10 (the note's guidelines) are listed as candidates to drop
in the note's order: those with I% > 10, the most insensitive first, then the rest by
decreasing CR%.
Guideline: J <= 100 acceptable, J <= 50 nearly indistinguishable from the data.

The point selection (:func:`fit_points`), the weighted errors (:func:`cifer_residuals`) and the
accuracy measures (:func:`parameter_accuracy`) are shared with the state-space fit
(:mod:`flexflight.identify.frequency_domain.state_space_fit`).

These bounds assume unit-variance weighted residuals (J ≈ 2 n_ω); for a fit with a smaller J
they are conservative.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import least_squares

from flexflight.analysis.response.frequency import TransferFunctionFactors, root_factors
from flexflight.errors import IdentificationError
from flexflight.identify.accuracy import information_accuracy
from flexflight.identify.frequency_domain.frequency_response import EstimatedFrequencyResponse

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]

MAGNITUDE_WEIGHT = 1.0
"""W_g: weight of the magnitude error [1/dB²] (note §2.4)."""
PHASE_WEIGHT = 0.01745
"""W_p: weight of the phase error [1/deg²] (note §2.4; 1 dB counts as 7.57°)."""
CRAMER_RAO_LIMIT = 20.0
"""Largest acceptable Cramér–Rao bound [% of |θ|] (note §3, Tischler & Remple)."""
INSENSITIVITY_LIMIT = 10.0
"""Largest acceptable insensitivity [% of |θ|] (Tischler & Remple guideline)."""
COST_ACCEPTABLE = 100.0
"""J <= 100: acceptable for flight-dynamics modelling (note §3)."""
COST_GOOD = 50.0
"""J <= 50: model nearly indistinguishable from the data (note §3)."""


def coherence_weight(coherence: NDArray[Any]) -> FloatArray:
    """CIFER coherence weighting ``W_γ = [1.58 (1 − e^{−γ²})]²`` [-] (note §2.4).

    Note the exponent is −γ², not the −γ⁴ the note reports as a bug in pyAircraftIden.
    """
    gamma2 = np.asarray(coherence, dtype=float)
    return np.asarray((1.58 * (1.0 - np.exp(-gamma2))) ** 2)


@dataclass(frozen=True)
class TransferFunctionFit:
    """A transfer function with delay fitted to one frequency-response pair.

    Parameters
    ----------
    output, input
        The pair's channel names.
    numerator
        b_m … b_0 (descending powers of s) [output unit / input unit · (rad/s)^(n−i)].
    denominator
        1, a_{n-1} … a_0 (monic, descending powers) [(rad/s)^(n−i)].
    delay
        τ [s].
    parameter_names
        ``"b<i>"``, ``"a<i>"`` and ``"tau"`` (when fitted), in the order of ``parameters``.
    parameters
        θ, shape (n_θ,).
    cramer_rao, insensitivity
        CR_i and I_i [units of θ_i], shape (n_θ,).
    cramer_rao_percent, insensitivity_percent
        ``100 CR_i/|θ_i|`` and ``100 I_i/|θ_i|`` [%] (inf where θ_i = 0).
    cost
        J [-] at the optimum.
    frequencies
        The n_ω fit frequencies [rad/s].
    measured
        The measured response at ``frequencies`` [output unit / input unit].
    coherence
        γ² at ``frequencies`` [-].
    drop_candidates
        Names of parameters with CR% > 20 or I% > 10 in the order of
        :attr:`ParameterAccuracy.drop_candidates`.
    factors
        Gain, zeros and poles in [ζ, ω] / (1/T) shorthand, with the delay.
    unidentifiable
        Parameters the data cannot determine (infinite CR bound).
    identifiability
        Which combinations are undetermined and what to do; "" when all are determined.
    """

    output: str
    input: str
    numerator: FloatArray
    denominator: FloatArray
    delay: float
    parameter_names: tuple[str, ...]
    parameters: FloatArray
    cramer_rao: FloatArray
    cramer_rao_percent: FloatArray
    insensitivity: FloatArray
    insensitivity_percent: FloatArray
    cost: float
    frequencies: FloatArray
    measured: ComplexArray
    coherence: FloatArray
    drop_candidates: tuple[str, ...]
    factors: TransferFunctionFactors
    unidentifiable: tuple[str, ...]
    identifiability: str

    def evaluate(self, frequencies: NDArray[Any]) -> ComplexArray:
        """T(jω) at angular frequencies ω [rad/s]."""
        s = 1j * np.asarray(frequencies, dtype=float)
        value = np.polyval(self.numerator, s) / np.polyval(self.denominator, s)
        return np.asarray(value * np.exp(-self.delay * s))

    @property
    def acceptable(self) -> bool:
        """J <= 100 (note §3)."""
        return self.cost <= COST_ACCEPTABLE

    def guidance(self) -> str:
        """Plain-text verdict on J and on the parameters that could be dropped."""
        quality = (
            "good (J <= 50)"
            if self.cost <= COST_GOOD
            else "acceptable (J <= 100)"
            if self.acceptable
            else "poor (J > 100): revise the model order or frequency range"
        )
        text = f"{self.output}/{self.input}: J = {self.cost:.3g}, {quality}."
        return text + drop_guidance(
            self.parameter_names,
            self.cramer_rao_percent,
            self.insensitivity_percent,
            self.drop_candidates,
            self.identifiability,
        )

    def to_dict(self) -> dict[str, Any]:
        """JSON-serialisable summary (units in the keys' documentation above)."""
        return {
            "output": self.output,
            "input": self.input,
            "numerator": self.numerator.tolist(),
            "denominator": self.denominator.tolist(),
            "delay_s": self.delay,
            "cost": self.cost,
            "acceptable": self.acceptable,
            "factors": str(self.factors),
            "frequency_range_rad_s": [float(self.frequencies[0]), float(self.frequencies[-1])],
            "n_frequencies": int(self.frequencies.size),
            "parameters": {
                name: {
                    "value": float(self.parameters[i]),
                    "cramer_rao": float(self.cramer_rao[i]),
                    "cramer_rao_percent": float(self.cramer_rao_percent[i]),
                    "insensitivity": float(self.insensitivity[i]),
                    "insensitivity_percent": float(self.insensitivity_percent[i]),
                }
                for i, name in enumerate(self.parameter_names)
            },
            "drop_candidates": list(self.drop_candidates),
            "unidentifiable": list(self.unidentifiable),
            "identifiability": self.identifiability,
            "guidance": self.guidance(),
        }


def drop_guidance(
    names: Sequence[str],
    cramer_rao_percent: FloatArray,
    insensitivity_percent: FloatArray,
    drop_candidates: Sequence[str],
    identifiability: str = "",
) -> str:
    """The sentences of a fit's guidance on undetermined and droppable parameters (note §2.5).

    ``identifiability`` is :attr:`~flexflight.identify.accuracy.InformationAccuracy.message`
    ("" when the data determine every parameter).
    """
    undetermined = f" Not identifiable: {identifiability}." if identifiability else ""
    if not drop_candidates:
        return undetermined + " All parameters have CR% <= 20 and I% <= 10."
    percents = zip(cramer_rao_percent, insensitivity_percent, strict=True)
    table = dict(zip(names, percents, strict=True))
    flagged = ", ".join(
        f"{name} (CR {table[name][0]:.3g} %, I {table[name][1]:.3g} %)" for name in drop_candidates
    )
    return undetermined + (
        f" Candidates to drop (insensitive first, then by CR): {flagged}; drop one at a time "
        "and re-fit (note §2.5)."
    )


def average_cost(fits: Sequence[TransferFunctionFit]) -> float:
    """``J_ave = Σ_l J_l / n_TF`` over several fitted pairs (note §2.4)."""
    if not fits:
        raise ValueError("average_cost needs at least one fit")
    return float(np.mean([fit.cost for fit in fits]))


def fit_points(
    frf: EstimatedFrequencyResponse,
    output: str,
    input: str,
    frequency_range: tuple[float, float],
    n_points: int | None,
    coherence_threshold: float = 0.0,
) -> tuple[FloatArray, ComplexArray, FloatArray]:
    """Measured response and coherence at the fit frequencies of one pair.

    Parameters
    ----------
    frf
        Estimated frequency responses.
    output, input
        The pair.
    frequency_range
        ``(ω_min, ω_max)`` [rad/s].
    n_points
        The resolved points in the range nearest to ``n_points`` log-spaced frequencies
        (fewer where the data are sparser); ``None``: every resolved point in the range.
    coherence_threshold
        Points with γ² below it [-] are left out before the selection.

    Returns
    -------
    tuple
        ω [rad/s], the measured response and γ² [-] at the chosen points, each (n_ω,).
    """
    pair = frf.pair(output, input)
    coherence = frf.pair_coherence(output, input)
    omega = frf.frequencies
    with np.errstate(invalid="ignore"):
        coherent = coherence >= coherence_threshold
    keep = (
        (omega >= frequency_range[0]) & (omega <= frequency_range[1]) & np.isfinite(pair) & coherent
    )
    if np.count_nonzero(keep) < 2:
        raise IdentificationError(
            f"{output}/{input}: fewer than 2 resolved points with coherence >= "
            f"{coherence_threshold} in {frequency_range} rad/s"
        )
    omega, pair, coherence = omega[keep], pair[keep], coherence[keep]
    if n_points is None:
        return omega, pair, coherence
    targets = np.log(np.geomspace(omega[0], omega[-1], n_points))
    chosen = np.unique(np.argmin(np.abs(np.log(omega)[:, None] - targets), axis=0))
    return omega[chosen], pair[chosen], coherence[chosen]


def cifer_residuals(
    model: NDArray[Any], measured: ComplexArray, coherence: FloatArray
) -> FloatArray:
    """Weighted errors of one pair whose squares sum to the CIFER cost J_l (note §2.4).

    Parameters
    ----------
    model
        Model response T(jω_k), shape (..., n_ω) (a leading batch axis is kept).
    measured
        Measured response T̂(jω_k), shape (n_ω,).
    coherence
        γ² at the points [-], shape (n_ω,).

    Returns
    -------
    FloatArray
        ``sqrt(20 W_γ/n_ω) [sqrt(W_g) Δ|T|_dB, sqrt(W_p) Δ∠T_deg]``, shape (..., 2 n_ω); the
        errors are those of the ratio ``T/T̂`` (its dB magnitude and its phase in (−180°, 180°]),
        so the phase error needs no unwrapping.
    """
    scale = np.sqrt(20.0 / measured.size * coherence_weight(coherence))
    ratio = np.asarray(model) / measured
    magnitude = 20.0 * np.log10(np.maximum(np.abs(ratio), 1e-300))
    phase = np.degrees(np.angle(ratio))
    return np.concatenate(
        [
            scale * np.sqrt(MAGNITUDE_WEIGHT) * magnitude,
            scale * np.sqrt(PHASE_WEIGHT) * phase,
        ],
        axis=-1,
    )


@dataclass(frozen=True)
class ParameterAccuracy:
    """Cramér–Rao bounds and insensitivities of a CIFER-cost fit (note §2.5).

    Parameters
    ----------
    cramer_rao, insensitivity
        CR_i and I_i [units of θ_i], shape (n_θ,); CR_i = inf for unidentifiable θ_i.
    cramer_rao_percent, insensitivity_percent
        ``100 CR_i/|θ_i|`` and ``100 I_i/|θ_i|`` [%] (inf where θ_i = 0 or CR_i = inf).
    correlation
        Correlation matrix of the estimates from ``H⁻¹`` [-], shape (n_θ, n_θ) (the limit
        of :mod:`flexflight.identify.accuracy` for unidentifiable parameters).
    drop_candidates
        Indices of the parameters with CR% > 20 or I% > 10: those with I% > 10 first, the
        most insensitive first, then the rest by decreasing CR% (the note's order).
    unidentifiable
        Indices of the parameters the data cannot determine (null directions of H).
    identifiability
        Which combinations are undetermined and what to do; "" when all are determined.
    """

    cramer_rao: FloatArray
    cramer_rao_percent: FloatArray
    insensitivity: FloatArray
    insensitivity_percent: FloatArray
    correlation: FloatArray
    drop_candidates: tuple[int, ...]
    unidentifiable: tuple[int, ...]
    identifiability: str


def parameter_accuracy(
    jacobian: FloatArray, theta: FloatArray, names: Sequence[str] | None = None
) -> ParameterAccuracy:
    """Accuracy measures from the Jacobian of the weighted errors (``H = JᵣᵀJᵣ``).

    Parameters
    ----------
    jacobian
        ∂r/∂θ of the weighted errors of :func:`cifer_residuals`, shape (n_r, n_θ).
    theta
        The estimate θ, shape (n_θ,).
    names
        The parameters, for the identifiability message; None: ``theta[i]``.
    """
    theta = np.asarray(theta, dtype=float)
    labels = tuple(names) if names is not None else tuple(f"theta[{i}]" for i in range(theta.size))
    hessian = jacobian.T @ jacobian
    accuracy = information_accuracy(hessian, labels, "parameter_accuracy")
    cramer_rao = accuracy.cramer_rao
    diagonal = np.diag(hessian)
    magnitude = np.abs(theta)
    insensitivity = np.full(theta.size, np.inf)
    sensitive = diagonal > 0
    insensitivity[sensitive] = 1.0 / np.sqrt(diagonal[sensitive])
    cr_percent = np.full(theta.size, np.inf)
    i_percent = np.full(theta.size, np.inf)
    nonzero = magnitude > 0
    cr_percent[nonzero] = 100.0 * cramer_rao[nonzero] / magnitude[nonzero]
    i_percent[nonzero] = 100.0 * insensitivity[nonzero] / magnitude[nonzero]
    insensitive = i_percent > INSENSITIVITY_LIMIT
    flagged = insensitive | (cr_percent > CRAMER_RAO_LIMIT)
    order = sorted(
        (int(i) for i in np.flatnonzero(flagged)),
        key=lambda i: (not insensitive[i], -(i_percent[i] if insensitive[i] else cr_percent[i])),
    )
    return ParameterAccuracy(
        cramer_rao=cramer_rao,
        cramer_rao_percent=cr_percent,
        insensitivity=insensitivity,
        insensitivity_percent=i_percent,
        correlation=accuracy.correlation,
        drop_candidates=tuple(order),
        unidentifiable=accuracy.unidentifiable,
        identifiability=accuracy.message,
    )


def _linear_start(
    s: ComplexArray, target: ComplexArray, m: int, n: int, iterations: int = 5
) -> FloatArray:
    """Sanathanan–Koerner iterated Levy fit of N/D to ``target`` (no delay): [b…, a…]."""
    powers_n = s[:, np.newaxis] ** np.arange(m, -1, -1)
    powers_d = s[:, np.newaxis] ** np.arange(n - 1, -1, -1)
    weight = np.ones(s.size)
    theta = np.zeros(m + 1 + n)
    for _ in range(iterations):
        # N(s) − G Σ a_i s^i = G s^n, weighted by 1/|D_previous|
        matrix = np.hstack([powers_n, -target[:, np.newaxis] * powers_d]) * weight[:, None]
        rhs = target * s**n * weight
        stacked = np.vstack([matrix.real, matrix.imag])
        theta = np.linalg.lstsq(stacked, np.concatenate([rhs.real, rhs.imag]), rcond=None)[0]
        denominator = np.abs(np.polyval(np.concatenate([[1.0], theta[m + 1 :]]), s))
        weight = 1.0 / np.maximum(denominator, 1e-12 * np.max(denominator))
    return np.asarray(theta)


def fit_transfer_function(
    frf: EstimatedFrequencyResponse,
    output: str,
    input: str,
    numerator_order: int,
    denominator_order: int,
    frequency_range: tuple[float, float],
    n_points: int | None = 20,
    fit_delay: bool = True,
    delay_bounds: tuple[float, float] = (0.0, 0.5),
    initial: Sequence[float] | None = None,
) -> TransferFunctionFit:
    """Fit ``T(s) = N(s)/D(s) e^{-τs}`` to one pair by the CIFER cost (see the module text).

    Parameters
    ----------
    frf
        Estimated frequency responses.
    output, input
        The pair to fit.
    numerator_order, denominator_order
        m and n, with 0 <= m <= n and n >= 1.
    frequency_range
        ``(ω_min, ω_max)`` [rad/s] of acceptable coherence.
    n_points
        n_ω: the data points nearest to n_points log-spaced frequencies (20: the note's
        choice; fewer where the data are sparser); ``None`` uses every data point in the range.
    fit_delay
        Estimate τ (else τ = 0).
    delay_bounds
        ``(τ_min, τ_max)`` [s] for the search and the starting grid.
    initial
        Starting θ (b_m…b_0, a_{n-1}…a_0[, τ]); ``None`` takes the best linear fit over a
        grid of 11 delays.

    Returns
    -------
    TransferFunctionFit
        The fit, its cost, Cramér–Rao bounds, insensitivities and drop candidates.
    """
    m, n = numerator_order, denominator_order
    if not (0 <= m <= n and n >= 1):
        raise ValueError(f"need 0 <= numerator_order <= denominator_order, >= 1; got {m}, {n}")
    omega, measured, coherence = fit_points(frf, output, input, frequency_range, n_points)
    s = np.asarray(1j * omega, dtype=np.complex128)

    def residuals(theta: FloatArray) -> FloatArray:
        delay = theta[-1] if fit_delay else 0.0
        model = np.polyval(theta[: m + 1], s) / np.polyval(
            np.concatenate([[1.0], theta[m + 1 : m + 1 + n]]), s
        )
        return cifer_residuals(model * np.exp(-delay * s), measured, coherence)

    n_theta = m + 1 + n + int(fit_delay)
    if initial is not None:
        start = np.asarray(initial, dtype=float)
        if start.shape != (n_theta,):
            raise ValueError(f"initial needs {n_theta} values, got shape {start.shape}")
    else:
        delays = np.linspace(*delay_bounds, 11) if fit_delay else np.zeros(1)
        candidates = []
        for tau in delays:
            theta = _linear_start(s, measured * np.exp(tau * s), m, n)
            candidates.append(np.concatenate([theta, [tau]]) if fit_delay else theta)
        start = min(candidates, key=lambda c: float(np.sum(residuals(c) ** 2)))
    lower = np.full(n_theta, -np.inf)
    upper = np.full(n_theta, np.inf)
    if fit_delay:
        lower[-1], upper[-1] = delay_bounds
        start[-1] = np.clip(start[-1], *delay_bounds)
    solution = least_squares(
        residuals,
        start,
        jac="3-point",
        bounds=(lower, upper),
        x_scale="jac",
        xtol=1e-14,
        ftol=1e-14,
        gtol=1e-14,
        max_nfev=2000 * n_theta,
    )
    theta = solution.x
    names = (
        tuple(f"b{i}" for i in range(m, -1, -1))
        + tuple(f"a{i}" for i in range(n - 1, -1, -1))
        + (("tau",) if fit_delay else ())
    )
    accuracy = parameter_accuracy(solution.jac, theta, names)
    numerator = np.array(theta[: m + 1])
    denominator = np.concatenate([[1.0], theta[m + 1 : m + 1 + n]])
    delay = float(theta[-1]) if fit_delay else 0.0
    leading = np.trim_zeros(numerator, "f")
    zeros = np.asarray(np.roots(leading) if leading.size > 1 else [], dtype=np.complex128)
    poles = np.asarray(np.roots(denominator), dtype=np.complex128)
    root_scale = float(max(1.0, np.max(np.abs(np.concatenate([zeros, poles])))))
    factors = TransferFunctionFactors(
        input=input,
        output=output,
        gain=float(leading[0]) if leading.size else 0.0,
        zeros=root_factors(zeros, root_scale),
        poles=root_factors(poles, root_scale),
        delay=delay,
    )
    return TransferFunctionFit(
        output=output,
        input=input,
        numerator=numerator,
        denominator=denominator,
        delay=delay,
        parameter_names=names,
        parameters=np.array(theta),
        cramer_rao=accuracy.cramer_rao,
        cramer_rao_percent=accuracy.cramer_rao_percent,
        insensitivity=accuracy.insensitivity,
        insensitivity_percent=accuracy.insensitivity_percent,
        cost=float(np.sum(solution.fun**2)),
        frequencies=omega,
        measured=measured,
        coherence=coherence,
        drop_candidates=tuple(names[i] for i in accuracy.drop_candidates),
        factors=factors,
        unidentifiable=tuple(names[i] for i in accuracy.unidentifiable),
        identifiability=accuracy.identifiability,
    )
