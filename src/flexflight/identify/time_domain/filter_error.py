"""Filter-error maximum likelihood for linear structures: turbulence as process noise.

``shared/notes/system-identification.md`` §2.7 (Maine & Iliff NASA RP-1168 and TP-1563;
Jategaonkar 2015 ch. 5, ``ml_fem2``). Output error
(:mod:`flexflight.identify.time_domain.output_error`)
assumes the only noise is on the measurements; in turbulence the aircraft is also driven by
an unmeasured disturbance and the output-error estimates are biased. The filter-error method
lets a steady-state Kalman filter absorb that disturbance inside the cost.

Model (sample interval Δt, the structure discretized exactly):

``x_{k+1} = Φ x_k + (Γ₁ − Γ₂) u_k + Γ₂ u_{k+1} + Γ_w σ w_k``,
``z_k = C x_k + D u_k + D_w σ w_k + b + v_k``

* the measured inputs u are first-order hold (as :meth:`LinearStructure.simulate`);
* the process-noise inputs (``process_noise_inputs``, e.g. a vertical gust) carry
  ``σ_j w_{j,k}`` with w white, unit variance, held over each sample: Γ_w and D_w are the
  zero-order-hold columns of those inputs (Γ₁ and the feed-through D). σ_j [input unit] is the
  standard deviation of the sample-held disturbance (a continuous white noise of power
  spectral density σ_j² Δt); the columns of those inputs in the records are ignored;
* v ~ N(0, R) white measurement noise, R diagonal.

The noise-driven output feed-through D_w makes the process and the measurement noise
correlated (cross covariance S = Γ_w σ² D_wᵀ), which the Riccati equation below includes.

**Steady-state Kalman filter** (one-step predictor). With Q = Γ_w σ² Γ_wᵀ and
R_n = R + D_w σ² D_wᵀ, P solves the discrete algebraic Riccati equation
``P = Φ P Φᵀ − (Φ P Cᵀ + S) B⁻¹ (Φ P Cᵀ + S)ᵀ + Q`` (``scipy.linalg.solve_discrete_are``),
B = C P Cᵀ + R_n is the innovation covariance and K = (Φ P Cᵀ + S) B⁻¹ the gain:
``x̂_{k+1} = Φ x̂_k + (Γ₁ − Γ₂) u_k + Γ₂ u_{k+1} + K ν_k``, ``ν_k = z_k − C x̂_k − D u_k − b``.

**Cost** ``J = ½ Σ_k ν_kᵀ B⁻¹ ν_k + (N/2) ln det B`` over all maneuvers. The unknowns are
p = [θ, σ (shared), free x̂_0 and biases b of each maneuver]. σ is parameterized directly
(Maine & Iliff's "F-formulation"): the estimate is a physical disturbance intensity, and the
Kalman gain follows from the model instead of adding n_x·n_y free gain entries that would
not be tied to θ.

**Relaxation** (as Jategaonkar's ``ml_fem2``): R is held while p takes a Gauss–Newton or
Levenberg–Marquardt step (the loop of
:func:`~flexflight.identify.time_domain.output_error.minimize`),
then it is re-estimated in closed form from the innovations,
``R̂ = diag(B̂ − C P Cᵀ − D_w σ² D_wᵀ)`` with ``B̂ = (1/N) Σ ν νᵀ``. Because B depends on
p through P, the step uses the full Fisher information of Gaussian innovations,
``F_ij = Σ S_iᵀ B⁻¹ S_j + (N/2) tr(B⁻¹ ∂_i B B⁻¹ ∂_j B)`` with S = ∂ν/∂p, and the gradient
``∂J/∂p_i = Σ νᵀ B⁻¹ S_i − ½ Σ νᵀ B⁻¹ ∂_i B B⁻¹ ν + (N/2) tr(B⁻¹ ∂_i B)``.

**Positivity of R** (Maine & Iliff: the gain must not attribute more than the observed
scatter of an output to process noise; Jategaonkar constrains diag(KC) ≤ 1). Here the
closed-form R̂_ii is *detected* when it would fall below ``MEASUREMENT_FLOOR`` × B̂_ii and
*held* at that floor; those outputs are listed in :attr:`FilterErrorResult.constrained_outputs`
and the message, because the data then cannot separate measurement and process noise there.

**Sensitivities**: ν and B by central differences through the batch axis (δ_j =
10⁻⁵·max(|p_j|, 1), as output error): one discretization, one Riccati solve per row and one
vectorized filter pass over the (1 + 2 n_local)-row batch per maneuver, initial states and
biases included. Accuracy: Cramér–Rao ``sqrt(diag F⁻¹)`` through
:func:`~flexflight.identify.accuracy.information_accuracy` (unknowns the data cannot
determine are named in ``unidentifiable``, with infinite bounds). With no process-noise input
(σ absent, K = 0, B = R) the method *is* output error and gives its estimate.

**One mechanism.** The model enters only through :class:`FilterDynamics` (its linearization
and its one-step predictor); cost, gain design, relaxation, information and bounds are
:func:`run_filter_error`'s. :class:`LinearDynamics` is the linear structure here; the nonlinear
aircraft's extended predictor is in :mod:`flexflight.identify.time_domain.extended_filter`.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any, ClassVar, Literal, Protocol

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.linalg import LinAlgError, solve_discrete_are, solve_discrete_lyapunov

from flexflight.errors import IdentificationError
from flexflight.identify.accuracy import information_accuracy
from flexflight.identify.structures.linear_structure import LinearStructure
from flexflight.identify.structures.parameterized_model import LinearStructureModel, ManeuverRecord
from flexflight.identify.time_domain.coloured_residuals import coloured_information
from flexflight.identify.time_domain.estimate import TimeDomainEstimate, accuracy_fields
from flexflight.identify.time_domain.output_error import (
    STEPS,
    MeasurementProblem,
    Minimization,
    UnknownLayout,
    minimize,
    unknown_names,
)

FloatArray = NDArray[np.float64]

MEASUREMENT_FLOOR = 1e-2
"""Smallest R̂_ii as a fraction of the innovation variance B̂_ii (the positivity constraint)."""
RELAX_REPEATS = 50
"""Most closed-form R̂ updates at one p (see :meth:`_FilterObjective.relax`)."""
RELAX_TOLERANCE = 1e-6
"""Largest relative change of an R̂_ii that ends the repetitions."""
RELAX_EXTRAPOLATION = 0.98
"""Largest ratio of successive R̂ updates that is extrapolated (Aitken, see ``relax``)."""
PROCESS_NOISE_START = 0.3
"""Default σ0: this fraction of the σ whose stationary output scatter equals the residuals."""
LABEL = "estimate_filter_error"


@dataclass(frozen=True)
class SteadyStateFilter:
    """Steady-state Kalman predictor of one discrete system.

    Parameters
    ----------
    covariance
        P, the one-step prediction error covariance [state units²], (n_x, n_x).
    gain
        K = (Φ P Cᵀ + S) B⁻¹ [state/output units], (n_x, n_y).
    innovation_covariance
        B = C P Cᵀ + R_n [output units²], (n_y, n_y).
    """

    covariance: FloatArray
    gain: FloatArray
    innovation_covariance: FloatArray


def steady_state_filter(
    phi: FloatArray,
    c: FloatArray,
    process: FloatArray,
    measurement: FloatArray,
    cross: FloatArray,
) -> SteadyStateFilter:
    """Kalman predictor for ``x⁺ = Φ x + w``, ``z = C x + v``, Cov[w; v] = [[Q, S], [Sᵀ, R]].

    Parameters
    ----------
    phi, c
        Φ (n_x, n_x) and C (n_y, n_x).
    process, measurement, cross
        Q (n_x, n_x), R (n_y, n_y) and S = E[w vᵀ] (n_x, n_y).

    Raises
    ------
    IdentificationError
        When the Riccati equation has no stabilizing solution.
    """
    try:
        p = solve_discrete_are(phi.T, c.T, process, measurement, s=cross)
    except (LinAlgError, ValueError) as error:
        raise IdentificationError(f"{LABEL}: the Riccati equation failed: {error}") from error
    innovation = c @ p @ c.T + measurement
    gain = np.linalg.solve(innovation.T, (phi @ p @ c.T + cross).T).T
    return SteadyStateFilter(p, np.asarray(gain), np.asarray(innovation))


@dataclass(frozen=True)
class FilterErrorResult(TimeDomainEstimate):
    """A filter-error estimate with its accuracy, noise statistics and innovations.

    The fields of :class:`~flexflight.identify.time_domain.estimate.TimeDomainEstimate`
    (``covariance`` is F⁻¹ over [θ, σ], (n_θ+n_w, n_θ+n_w); ``initial`` holds x̂_0), and:

    Parameters
    ----------
    process_noise_inputs
        Inputs that carry the disturbance, in the order of ``process_noise``.
    cramer_rao_corrected
        Bounds of θ corrected for coloured innovations (Morelli & Klein's sandwich with
        W = B⁻¹, :meth:`_FilterObjective.information`) [parameter units], (n_θ,); +inf for
        unidentifiable parameters, NaN for those in ``negative_corrected_variance``.
        ``cramer_rao`` stays the conventional bound sqrt(diag F⁻¹).
    process_noise, process_noise_cramer_rao, process_noise_cramer_rao_corrected
        σ̂ (standard deviation of the sample-held disturbance, ≥ 0; with Dryden forming
        filters the rms gust) and its conventional and corrected bounds [input units], (n_w,),
        per input (with a shared intensity each input's ratio times the shared σ̂ and bound).
    negative_corrected_variance
        θ and σ names whose corrected variance came out negative (no corrected bound).
    measurement_noise
        R̂, diagonal [output units²], (n_fit, n_fit).
    constrained_outputs
        Fitted outputs whose R̂ is held at the positivity floor.
    kalman_gain, innovation_covariance
        Maneuver → K (n_x, n_fit) and B (n_fit, n_fit) at the estimate.
    predicted, innovations
        Maneuver → one-step predicted outputs (biases included) and ν = z − ẑ, (n_t, n_fit).
    """

    LABEL: ClassVar[str] = "filter error"

    cramer_rao_corrected: FloatArray
    process_noise_inputs: tuple[str, ...]
    process_noise: FloatArray
    process_noise_cramer_rao: FloatArray
    process_noise_cramer_rao_corrected: FloatArray
    negative_corrected_variance: tuple[str, ...]
    measurement_noise: FloatArray
    constrained_outputs: tuple[str, ...]
    kalman_gain: Mapping[str, FloatArray]
    innovation_covariance: Mapping[str, FloatArray]
    predicted: Mapping[str, FloatArray]
    innovations: Mapping[str, FloatArray]

    def to_dict(self) -> dict[str, Any]:
        """Plain-Python summary for JSON reports (no time histories)."""
        return {
            **self.verdict(),
            "iterations": self.iterations,
            "cost_history": list(self.cost_history),
            "fitted_outputs": list(self.fitted_outputs),
            "measurement_noise_variance": dict(
                zip(self.fitted_outputs, np.diag(self.measurement_noise).tolist(), strict=True)
            ),
            "constrained_outputs": list(self.constrained_outputs),
            "process_noise": {
                name: {
                    "sigma": float(self.process_noise[j]),
                    "cramer_rao": float(self.process_noise_cramer_rao[j]),
                    "cramer_rao_corrected": float(self.process_noise_cramer_rao_corrected[j]),
                }
                for j, name in enumerate(self.process_noise_inputs)
            },
            "parameters": {
                name: {**entry, "cramer_rao_corrected": float(self.cramer_rao_corrected[i])}
                for i, (name, entry) in enumerate(self.parameter_entries().items())
            },
            "maneuvers": {
                name: {
                    "initial": dict(zip(self.initial_names, x0.tolist(), strict=True)),
                    "biases": dict(
                        zip(self.fitted_outputs, self.biases[name].tolist(), strict=True)
                    ),
                    "innovation_covariance": self.innovation_covariance[name].tolist(),
                    "kalman_gain": self.kalman_gain[name].tolist(),
                }
                for name, x0 in self.initial.items()
            },
            "correlation": self.correlation.tolist(),
        }


@dataclass(frozen=True)
class NoiseLinearization:
    """The discrete linearization a steady-state filter is designed on, per batch row.

    Parameters
    ----------
    phi
        Φ, state transition over one sample interval, (b, n_x, n_x).
    noise
        Γ_w, response of the state after one interval to each process-noise input held over
        it at unit value [state units per input unit], (b, n_x, n_w).
    c
        C, fitted outputs per state, (b, n_fit, n_x).
    feedthrough
        D_w, fitted outputs per process-noise input [output units per input unit],
        (b, n_fit, n_w).
    """

    phi: FloatArray
    noise: FloatArray
    c: FloatArray
    feedthrough: FloatArray


GainDesign = Callable[[NoiseLinearization], FloatArray]
"""Maps the linearization of every batch row to the predictor gains K, (b, n_x, n_fit)."""


class FilterDynamics(Protocol):
    """The model side of filter error: its linearization and its one-step predictor.

    :class:`_FilterObjective` holds the cost, the Fisher information, the relaxation of R and
    the Kalman gain design; an implementation supplies only how its filter states move.
    ``theta``, ``initial`` and ``bias`` are batches (b, n_θ), (b, n_x0) and (b, n_fit).
    """

    def innovations(
        self,
        m: int,
        theta: FloatArray,
        initial: FloatArray,
        bias: FloatArray,
        design: GainDesign,
    ) -> FloatArray:
        """ν = z − ẑ of maneuver m, (b, n_t, n_fit), of the predictor
        ``x̂_{k+1} = f(x̂_k, u) + K ν_k`` with K = design(linearization of each row)."""
        ...

    def linearization(self, m: int, theta: FloatArray, initial: FloatArray) -> NoiseLinearization:
        """The linearization the gains of maneuver m are designed on (for σ0)."""
        ...


@dataclass(frozen=True)
class LinearDynamics:
    """A :class:`LinearStructure` in the filter: exact discretization, first-order-hold inputs."""

    structure: LinearStructure
    problem: MeasurementProblem
    noise_index: tuple[int, ...]

    def _discrete(
        self, m: int, theta: FloatArray
    ) -> tuple[NoiseLinearization, FloatArray, FloatArray, FloatArray]:
        mats = self.structure.matrices(theta)
        c = mats.C[:, self.problem.model_fit]
        d = mats.D_total[:, self.problem.model_fit]
        phi, hold, ramp = mats.discretized(self.problem.records[m].sample_interval)
        noise = list(self.noise_index)
        lin = NoiseLinearization(phi, hold[:, :, noise], c, d[:, :, noise])
        return lin, hold, ramp, d

    def linearization(self, m: int, theta: FloatArray, initial: FloatArray) -> NoiseLinearization:
        return self._discrete(m, theta)[0]

    def innovations(
        self,
        m: int,
        theta: FloatArray,
        initial: FloatArray,
        bias: FloatArray,
        design: GainDesign,
    ) -> FloatArray:
        lin, hold, ramp, d = self._discrete(m, theta)
        gains = design(lin)
        record = self.problem.records[m]
        u = record.inputs
        z = record.outputs[:, self.problem.fit_columns[m]]
        phi, c = lin.phi, lin.c
        forcing = np.einsum("bij,tj->bti", hold - ramp, u[:-1]) + np.einsum(
            "bij,tj->bti", ramp, u[1:]
        )
        direct = np.einsum("byj,tj->bty", d, u) + bias[:, None, :]
        closed = phi - gains @ c
        drive = forcing + np.einsum("biy,bty->bti", gains, z[None, :-1] - direct[:, :-1])
        states = np.empty((theta.shape[0], u.shape[0], phi.shape[-1]))
        states[:, 0] = initial
        with np.errstate(over="ignore", invalid="ignore"):  # a diverging trial is rejected
            for k in range(u.shape[0] - 1):
                states[:, k + 1] = np.einsum("bij,bj->bi", closed, states[:, k]) + drive[:, k]
            innovations: FloatArray = z[None] - np.einsum("byi,bti->bty", c, states) - direct
        return innovations


@dataclass(frozen=True)
class _Pass:
    """One batched filter pass of a maneuver: innovations and the filter of every row."""

    innovations: FloatArray  # (b, n_t, n_fit)
    innovation_covariance: FloatArray  # (b, n_fit, n_fit)
    covariance_part: FloatArray  # C P Cᵀ + D_w σ² D_wᵀ, (b, n_fit, n_fit)
    gain: FloatArray  # (b, n_x, n_fit)


class _FilterObjective:
    """J of filter error with R held between steps (the relaxation strategy)."""

    label = "filter error"

    def __init__(
        self,
        dynamics: FilterDynamics,
        problem: MeasurementProblem,
        intensity: FloatArray,
        layout: UnknownLayout,
        variance: FloatArray,
    ) -> None:
        self.dynamics = dynamics
        self.problem = problem
        self.intensity = intensity
        self.n_noise = intensity.shape[1]
        self.layout = layout
        self.n_params = len(problem.model.parameter_names)
        self.variance = variance
        self.floor = 1e-14 * float(np.mean(variance) + 1e-300)
        self.constrained: tuple[str, ...] = ()
        self._reference = np.zeros(len(problem.records))

    def rows(self, p: FloatArray, m: int, local: FloatArray) -> _Pass:
        """Filter pass of maneuver m for local vectors [θ, σ, free x̂_0, b], shape (b, n_loc)
        (σ the estimated intensities, ``intensity`` @ σ those of the noise inputs)."""
        layout, problem = self.layout, self.problem
        n_p, n_w = self.n_params, self.n_noise
        free = list(layout.free[m])
        n_free = len(free)
        theta = local[:, :n_p]
        sigma = local[:, n_p : n_p + n_w] @ self.intensity.T  # σ of each noise input
        x0 = np.broadcast_to(
            problem.base_initial[m], (local.shape[0], len(problem.base_initial[m]))
        )
        x0 = x0.copy()
        x0[:, free] = local[:, layout.n_theta : layout.n_theta + n_free]
        bias = layout.expand_biases(local[:, layout.n_theta + n_free :], m)
        measurement = np.diag(self.variance)
        covariance = np.zeros((local.shape[0], layout.n_fit, layout.n_fit))
        gains: list[FloatArray] = []

        def design(lin: NoiseLinearization) -> FloatArray:
            gamma_w = lin.noise * sigma[:, None, :]
            d_w = lin.feedthrough * sigma[:, None, :]
            gain = np.zeros((local.shape[0], lin.phi.shape[-1], layout.n_fit))
            for row in range(local.shape[0]):
                noise_part = d_w[row] @ d_w[row].T
                if n_w:
                    kalman = steady_state_filter(
                        lin.phi[row],
                        lin.c[row],
                        gamma_w[row] @ gamma_w[row].T,
                        measurement + noise_part,
                        gamma_w[row] @ d_w[row].T,
                    )
                    gain[row] = kalman.gain
                    covariance[row] = lin.c[row] @ kalman.covariance @ lin.c[row].T + noise_part
            gains.append(gain)
            return gain

        innovations = self.dynamics.innovations(m, theta, x0, bias, design)
        return _Pass(innovations, covariance + measurement, covariance, gains[0])

    def _nominal(self, p: FloatArray) -> list[_Pass]:
        return [
            self.rows(p, m, p[self.layout.local(m)][None]) for m in range(len(self.problem.records))
        ]

    def _cost(self, passes: list[_Pass]) -> float:
        """½ Σ νᵀ B⁻¹ ν + (N_m/2)(ln det B − reference) over maneuvers (inf when diverged)."""
        total = 0.0
        for m, run in enumerate(passes):
            nu, cov = run.innovations[0], run.innovation_covariance[0]
            if not np.all(np.isfinite(nu)):
                return float("inf")
            weighted = np.linalg.solve(cov, nu.T)
            logdet = np.linalg.slogdet(cov)[1]
            total += 0.5 * float(np.sum(nu.T * weighted))
            total += 0.5 * nu.shape[0] * float(logdet - self._reference[m])
        return total

    def trial(self, p: FloatArray) -> float:
        try:
            return self._cost(self._nominal(p))
        except IdentificationError:
            return float("inf")

    def linearize(self, p: FloatArray) -> tuple[FloatArray, FloatArray, float]:
        information, gradient, cost, _ = self.information(p, coloured=False)
        return information, gradient, cost

    def information(
        self, p: FloatArray, coloured: bool
    ) -> tuple[FloatArray, FloatArray, float, FloatArray]:
        """F, ∂J/∂p and J at p (module doc) and, when ``coloured``, the middle M of the
        coloured-innovation sandwich F⁻¹ M F⁻¹: F with its innovation term
        ``Σ Sᵀ B⁻¹ S`` replaced by Morelli & Klein's ``Σ_i Σ_j S_iᵀ B⁻¹ R̂_νν(i−j) B⁻¹ S_j``
        (:func:`~flexflight.identify.time_domain.coloured_residuals.coloured_information`,
        W = B⁻¹), the trace term of B's dependence on p kept; M = F for white innovations of
        covariance B. Zeros when not ``coloured``."""
        layout = self.layout
        size = layout.size
        information, gradient = np.zeros((size, size)), np.zeros(size)
        middle = np.zeros((size, size))
        nominal = []
        for m in range(len(self.problem.records)):
            index = layout.local(m)
            point = p[index]
            delta = STEPS["central"] * np.maximum(np.abs(point), 1.0)
            local = np.vstack([point, point + np.diag(delta), point - np.diag(delta)])
            run = self.rows(p, m, local)
            count = index.size
            nu, cov = run.innovations[0], run.innovation_covariance[0]
            nominal.append(_Pass(nu[None], cov[None], run.covariance_part[:1], run.gain[:1]))
            span = 2.0 * delta
            s = np.moveaxis(
                (run.innovations[1 : 1 + count] - run.innovations[1 + count :])
                / span[:, None, None],
                0,
                -1,
            )
            d_cov = np.moveaxis(
                (run.innovation_covariance[1 : 1 + count] - run.innovation_covariance[1 + count :])
                / span[:, None, None],
                0,
                -1,
            )
            if not (np.all(np.isfinite(s)) and np.all(np.isfinite(nu))):
                raise IdentificationError(
                    f"{LABEL}: the innovations of maneuver {self.problem.records[m].name!r} are "
                    "not finite near the current estimate"
                )
            weight = np.linalg.inv(cov)
            scaled = np.einsum("ab,bci->aci", weight, d_cov)
            weighted_nu = nu @ weight
            samples = nu.shape[0]
            trace = 0.5 * samples * np.einsum("abi,baj->ij", scaled, scaled)
            information[np.ix_(index, index)] += np.einsum("tai,ab,tbj->ij", s, weight, s) + trace
            if coloured:
                middle[np.ix_(index, index)] += coloured_information(s, nu, weight) + trace
            gradient[index] += (
                np.einsum("ta,tai->i", weighted_nu, s)
                - 0.5 * np.einsum("ta,abi,tb->i", weighted_nu, d_cov, weighted_nu)
                + 0.5 * samples * np.einsum("aai->i", scaled)
            )
        return information, gradient, self._cost(nominal), middle

    def relax(self, p: FloatArray) -> tuple[float, float]:
        """R̂ = diag(B̂ − C P Cᵀ − D_w σ² D_wᵀ), floored at MEASUREMENT_FLOOR·B̂_ii.

        P depends on R, so the closed form is repeated at fixed p (each repetition is one
        filter pass) until R̂ changes by less than ``RELAX_TOLERANCE`` (at most
        ``RELAX_REPEATS`` times). Alone it converges slowly (linearly, with a ratio near 1)
        where process noise dominates an output, so a component whose two last log-updates
        shrink by a steady ratio is extrapolated to its limit (Aitken's Δ² process).
        """
        previous = self.variance
        passes = self._nominal(p)
        last_step = np.zeros_like(self.variance)
        for _ in range(RELAX_REPEATS):
            samples = self.problem.samples
            scatter = sum(np.einsum("ta,ta->a", r.innovations[0], r.innovations[0]) for r in passes)
            model_part = sum(r.innovations.shape[1] * np.diag(r.covariance_part[0]) for r in passes)
            observed = np.asarray(scatter) / samples
            estimate = observed - np.asarray(model_part) / samples
            floor = np.maximum(MEASUREMENT_FLOOR * observed, self.floor)
            held = estimate < floor
            new_variance = np.where(held, floor, estimate)
            log_step = np.log(new_variance / self.variance)
            step = float(np.max(np.abs(log_step)))
            # Aitken's extrapolation of a linearly converging component (ratio ρ of
            # successive log steps in (0, RELAX_EXTRAPOLATION)): the fixed point is
            # log R + Δ ρ/(1 − ρ); the next closed-form update corrects any overshoot.
            with np.errstate(divide="ignore", invalid="ignore"):
                ratio = log_step / last_step
                smooth = (ratio > 0.0) & (ratio < RELAX_EXTRAPOLATION) & ~held
                extrapolated = np.where(smooth, log_step * ratio / (1.0 - ratio), 0.0)
            last_step = np.where(smooth, 0.0, log_step)
            self.variance = np.maximum(new_variance * np.exp(extrapolated), floor)
            passes = self._nominal(p)
            if step < RELAX_TOLERANCE:
                break
        self.constrained = tuple(n for n, h in zip(self.problem.fitted, held, strict=True) if h)
        change = abs(float(np.expm1(np.sum(np.log(self.variance) - np.log(previous)))))
        self._reference = np.zeros(len(passes))
        likelihood = self._cost(passes)
        self._reference = np.array(
            [np.linalg.slogdet(r.innovation_covariance[0])[1] for r in passes]
        )
        return change, likelihood


def estimate_filter_error(
    structure: LinearStructure,
    records: Sequence[ManeuverRecord],
    start: ArrayLike | None = None,
    *,
    process_noise_inputs: Sequence[str],
    process_noise_start: ArrayLike | None = None,
    shared_intensity: Mapping[str, float] | None = None,
    fitted_outputs: Sequence[str] | None = None,
    free_initial: Sequence[str] = (),
    biases: bool = True,
    method: Literal["gauss-newton", "levenberg-marquardt"] = "levenberg-marquardt",
    max_iterations: int = 50,
    tolerance: float = 1e-4,
    progress: Callable[[int, float], None] | None = None,
) -> FilterErrorResult:
    """Filter-error ML estimate of θ and the process-noise intensities σ from maneuvers.

    Parameters
    ----------
    structure
        The linear model; its free parameters are θ. Input delays are not supported.
    records
        Maneuvers with the structure's inputs (same order) and at least the fitted outputs.
        The columns of ``process_noise_inputs`` are ignored (treated as zero).
    start
        θ0 [parameter units], (n_θ,); None: the structure's nominal free values.
    process_noise_inputs
        Inputs of the structure that carry the unmeasured white disturbance (a gust input).
        Empty: no process noise, the output-error estimate.
    process_noise_start
        σ0 [input units], (n_w,); None: ``PROCESS_NOISE_START`` times the σ whose stationary
        output scatter would equal the residuals at θ0 (smallest over the fitted outputs).
    shared_intensity
        Process-noise input → ratio: estimate one intensity σ (``sigma[shared]``), input j
        carrying ratio_j·σ (e.g. gusts of known relative intensity); ``process_noise_start``
        then holds that one σ0. None: one σ per input.
    fitted_outputs
        Outputs in the filter and the cost; None: all.
    free_initial
        States whose x̂_0 is estimated per maneuver (the others start at zero).
    biases
        Estimate one bias per maneuver per fitted output.
    method, max_iterations, tolerance, progress
        As :func:`~flexflight.identify.time_domain.output_error.estimate_output_error`.

    Returns
    -------
    FilterErrorResult
        Check ``converged`` and ``constrained_outputs``.
    """
    noise = tuple(process_noise_inputs)
    if isinstance(process_noise_inputs, str):
        raise IdentificationError(f"{LABEL}: process_noise_inputs must be a sequence of names")
    unknown = [n for n in noise if n not in structure.inputs]
    if unknown or len(set(noise)) != len(noise):
        raise IdentificationError(
            f"{LABEL}: process_noise_inputs {list(noise)} must be distinct inputs of the "
            f"structure {list(structure.inputs)}"
        )
    if np.any(structure.matrices().delays):
        raise IdentificationError(f"{LABEL}: input delays are not supported; remove them")
    noise_index = [structure.inputs.index(n) for n in noise]
    cleaned = [
        _without(r, noise_index) if r.input_names == structure.inputs else r for r in records
    ]
    problem = MeasurementProblem(
        LinearStructureModel(structure),
        cleaned,
        fitted_outputs,
        free_initial,
        None,
        biases,
        "central",
        LABEL,
    )
    free = [q.free for q in structure.parameters]
    theta0 = np.asarray(structure.values[free] if start is None else start, dtype=float)
    dynamics = LinearDynamics(structure, problem, tuple(noise_index))
    return run_filter_error(
        dynamics,
        problem,
        theta0,
        noise,
        process_noise_start,
        method=method,
        max_iterations=max_iterations,
        tolerance=tolerance,
        progress=progress,
        shared_intensity=shared_intensity,
    )


def run_filter_error(
    dynamics: FilterDynamics,
    problem: MeasurementProblem,
    theta0: FloatArray,
    noise: tuple[str, ...],
    process_noise_start: ArrayLike | None,
    *,
    method: Literal["gauss-newton", "levenberg-marquardt"],
    max_iterations: int,
    tolerance: float,
    progress: Callable[[int, float], None] | None,
    shared_intensity: Mapping[str, float] | None = None,
) -> FilterErrorResult:
    """The filter-error iteration for any :class:`FilterDynamics` (one mechanism).

    Parameters
    ----------
    dynamics
        The model's predictor and linearization.
    problem
        The maneuvers, fitted outputs, free initial states and biases (output error's).
    theta0
        Start θ [parameter units], (n_θ,).
    noise
        Names of the process-noise inputs (the order of ``process_noise``).
    process_noise_start
        σ0, or None for the default of :func:`estimate_filter_error`.
    method, max_iterations, tolerance, progress, shared_intensity
        As :func:`estimate_filter_error`.
    """
    intensity, sigma_names = _intensity_map(noise, shared_intensity)
    if method not in ("gauss-newton", "levenberg-marquardt"):
        raise IdentificationError(
            f"{LABEL}: method={method!r}; expected 'gauss-newton' or 'levenberg-marquardt'"
        )
    if max_iterations < 1 or not tolerance > 0:
        raise IdentificationError(
            f"{LABEL}: max_iterations={max_iterations} must be >= 1 and tolerance={tolerance} > 0"
        )
    parameter_names = problem.model.parameter_names
    n_theta = len(parameter_names)
    if theta0.shape != (n_theta,) or not np.all(np.isfinite(theta0)):
        raise IdentificationError(
            f"{LABEL}: start = {theta0.tolist()}; expected {n_theta} finite values for "
            f"{list(parameter_names)}"
        )
    output_start = problem.start_vector(theta0)
    residuals = problem.residuals(output_start)
    if not all(np.all(np.isfinite(v)) for v in residuals):
        raise IdentificationError(
            f"{LABEL}: the model output is not finite at the start values; check θ0"
        )
    variance = np.mean(np.concatenate(residuals) ** 2, axis=0)
    initial = problem.base_initial[0].copy()
    free0 = list(problem.layout.free[0])
    initial[free0] = output_start[problem.layout.start(0) : problem.layout.start(0) + len(free0)]
    linear = dynamics.linearization(0, theta0[None], initial[None])
    sigma0 = _sigma_start(linear, noise, variance, process_noise_start, intensity)
    layout = dataclasses.replace(problem.layout, n_theta=n_theta + len(sigma_names))
    p = np.concatenate([output_start[:n_theta], sigma0, output_start[n_theta:]])
    floor = 1e-14 * float(np.mean(variance) + 1e-300)
    objective = _FilterObjective(dynamics, problem, intensity, layout, np.maximum(variance, floor))
    oe_names = unknown_names(problem)
    names = oe_names[:n_theta] + sigma_names + oe_names[n_theta:]
    run = minimize(objective, p, names, method, max_iterations, tolerance, progress)
    return _result(objective, run.estimate, noise, names, run, method)


def _without(record: ManeuverRecord, columns: Sequence[int]) -> ManeuverRecord:
    """The record with the process-noise input columns set to zero."""
    if not columns:
        return record
    inputs = np.array(record.inputs)
    inputs[:, list(columns)] = 0.0
    return dataclasses.replace(record, inputs=inputs)


NULL_INTENSITY = 0.1
"""|σ̂| below this fraction of its Cramér–Rao bound is reported as σ = 0 (the cost is even in
σ, so zero is a stationary point where the iteration can stop)."""


def _intensity_map(
    noise: tuple[str, ...], shared: Mapping[str, float] | None
) -> tuple[FloatArray, list[str]]:
    """The map (n_w, n_σ) from the estimated intensities to those of the noise inputs, and
    the names of the estimated ones: one per input, or one ``sigma[shared]`` that each input
    carries in its ``shared`` ratio."""
    if shared is None:
        return np.eye(len(noise)), [f"sigma[{n}]" for n in noise]
    ratios = {n: float(v) for n, v in shared.items()}
    if set(ratios) != set(noise) or not all(np.isfinite(v) and v > 0 for v in ratios.values()):
        raise IdentificationError(
            f"{LABEL}: shared_intensity {ratios}; expected a positive ratio for each "
            f"process-noise input {list(noise)}"
        )
    return np.array([[ratios[n]] for n in noise]), ["sigma[shared]"]


def _sigma_start(
    linear: NoiseLinearization,
    noise: tuple[str, ...],
    variance: FloatArray,
    given: ArrayLike | None,
    intensity: FloatArray,
) -> FloatArray:
    """σ0 of the estimated intensities (``intensity`` maps them onto the inputs): the given
    values, or a fraction of the σ that would explain the start residuals."""
    if given is not None:
        sigma = np.asarray(given, dtype=float)
        count = intensity.shape[1]
        if sigma.shape != (count,) or not np.all(np.isfinite(sigma) & (sigma > 0)):
            raise IdentificationError(
                f"{LABEL}: process_noise_start = {sigma.tolist()}; expected "
                f"{count} positive values (σ = 0 is a stationary point of J)"
            )
        return sigma
    phi, c = linear.phi[0], linear.c[0]
    if noise and np.max(np.abs(np.linalg.eigvals(phi)), initial=0.0) >= 1.0:
        raise IdentificationError(f"{LABEL}: the model is unstable at θ0; give process_noise_start")
    sigma = np.empty(len(noise))
    for j, name in enumerate(noise):
        column = linear.noise[0, :, j]
        spread = solve_discrete_lyapunov(phi, np.outer(column, column))
        scatter = np.diag(c @ spread @ c.T) + linear.feedthrough[0, :, j] ** 2
        reach = scatter > 0
        if not np.any(reach):
            raise IdentificationError(
                f"{LABEL}: process-noise input {name!r} does not reach the fitted outputs"
            )
        sigma[j] = PROCESS_NOISE_START * float(np.min(np.sqrt(variance[reach] / scatter[reach])))
    carried = intensity > 0
    return np.array([np.min(sigma[rows] / intensity[rows, g]) for g, rows in enumerate(carried.T)])


def _result(
    objective: _FilterObjective,
    p: FloatArray,
    noise: tuple[str, ...],
    names: list[str],
    run: Minimization,
    method: str,
) -> FilterErrorResult:
    """Accuracy at the final estimate, the filters and the innovations of every maneuver."""
    information, _, _, middle = objective.information(p, coloured=True)
    accuracy = information_accuracy(information, names, LABEL)
    sigma = accuracy.cramer_rao
    corrected, negative = accuracy.corrected_bounds(middle)
    layout, problem = objective.layout, objective.problem
    n_model = layout.n_theta
    n_theta = objective.n_params
    initial, initial_cr, bias, bias_cr = {}, {}, {}, {}
    gains, innovation_cov, predicted, innovations = {}, {}, {}, {}
    for m, record in enumerate(problem.records):
        _, x0, b = layout.unpack(p, m, problem.base_initial[m])
        sigma_x0, sigma_b = layout.split(sigma, m)
        cr0 = np.zeros(x0.size)
        cr0[list(layout.free[m])] = sigma_x0
        initial[record.name], initial_cr[record.name] = x0, cr0
        bias[record.name] = b
        bias_cr[record.name] = layout.expand_biases(sigma_b, m)
        filtered = objective.rows(p, m, p[layout.local(m)][None])
        nu = filtered.innovations[0]
        innovations[record.name] = nu
        predicted[record.name] = record.outputs[:, problem.fit_columns[m]] - nu
        gains[record.name] = filtered.gain[0]
        innovation_cov[record.name] = filtered.innovation_covariance[0]
    return FilterErrorResult(
        parameter_names=tuple(problem.model.parameter_names),
        estimate=p[:n_theta].copy(),
        cramer_rao=sigma[:n_theta],
        cramer_rao_corrected=corrected[:n_theta],
        process_noise_inputs=noise,
        process_noise=objective.intensity @ np.abs(p[n_theta:n_model]),
        process_noise_cramer_rao=objective.intensity @ sigma[n_theta:n_model],
        process_noise_cramer_rao_corrected=objective.intensity @ corrected[n_theta:n_model],
        negative_corrected_variance=tuple(names[i] for i in negative if i < n_model),
        measurement_noise=np.diag(objective.variance),
        constrained_outputs=objective.constrained,
        fitted_outputs=problem.fitted,
        initial_names=tuple(problem.model.initial_names),
        free_initial=problem.free_union,
        initial=MappingProxyType(initial),
        initial_cramer_rao=MappingProxyType(initial_cr),
        biases=MappingProxyType(bias),
        bias_cramer_rao=MappingProxyType(bias_cr),
        kalman_gain=MappingProxyType(gains),
        innovation_covariance=MappingProxyType(innovation_cov),
        predicted=MappingProxyType(predicted),
        innovations=MappingProxyType(innovations),
        cost_history=run.cost_history,
        iterations=run.iterations,
        converged=run.converged,
        method=method,
        **accuracy_fields(
            accuracy,
            n_model,
            run.message
            + (
                f"; R held at its positivity floor for {list(objective.constrained)}"
                if objective.constrained
                else ""
            )
            + _null_intensities(names[n_theta:n_model], p[n_theta:n_model], sigma[n_theta:n_model]),
        ),
    )


def _null_intensities(names: Sequence[str], sigma: FloatArray, bounds: FloatArray) -> str:
    """A message part naming the estimated intensities at the stationary point σ = 0 of J
    (|σ̂| below a tenth of its bound: the records hold no information on them), or ''."""
    null = [
        f"{name} = {abs(value):.3g} ± {bound:.2g}"
        for name, value, bound in zip(names, sigma, bounds, strict=True)
        if abs(value) < NULL_INTENSITY * bound
    ]
    if not null:
        return ""
    return (
        f"; {', '.join(null)} at the stationary point σ = 0 (no information on it in the "
        "records; calm air, or for gusts of known relative intensity shared_intensity)"
    )
