"""Filter error for the nonlinear aircraft: an extended Kalman predictor in the ML loop.

``shared/notes/system-identification.md`` §2.7; Jategaonkar 2015 ch. 5 (the filter-error
method for nonlinear systems, ``ml_fem``): the state is propagated by the *nonlinear* model
and corrected with a *steady-state* gain designed on the model linearized at each iteration.
Here, for :class:`~flexflight.identify.structures.aircraft_model.AircraftModel`:

``x̂_{k+1} = f(x̂_k, u_k, u_{k+1}; θ) + K ν_k``,  ``ν_k = z_k − g(x̂_k, u_k; θ) − b``

* f is the model's own step over one sample interval (its RK4 of the full state, with its
  substeps and input hold), g its outputs; the correction K ν is added in the Euler chart;
  with ``AircraftModel(compiled=True)`` one call of the compiled RK4
  (:func:`~flexflight.assembly.compiled.rk4_outputs_compiled`, one parameter set per
  distinct θ row of the batch, built once per pass) gives g(x̂_k, u_k) and f(x̂_k, u_k) per
  sample; otherwise the numpy RK4 is batched over the rows. The two share the input grid,
  the gust interpolation and the correction loop and agree to round-off;
* the process noise enters through system inputs that the records do not carry
  (``process_noise_inputs``, e.g. ``gust_u``, ``gust_w`` [m/s]), as ``σ_j w_{j,k}``, w white,
  unit variance, held over each sample; their expected value in the predictor is zero;
* K and the innovation covariance B come from the same steady-state Riccati design as the
  linear filter error (:mod:`flexflight.identify.time_domain.filter_error`) on the
  linearization Φ = ∂f/∂x, Γ_w = ∂f/∂w, C = ∂g/∂x, D_w = ∂g/∂w at the maneuver's start
  (trim plus x̂_0, the first sample's inputs), by central differences of f and g
  (δ = 10⁻⁵·max(|x|, 1)). It is recomputed for every row of the sensitivity batch, so it
  follows θ and σ in every iteration, as in ``ml_fem``. The gain is steady: this is not a
  time-varying EKF, adequate while the maneuver stays near its linearization point.
* The corrected (filter) states are the chart states the model may start away from trim
  (``AircraftModel.initial``, e.g. u, w, q, θ) and the modal states of the dynamic modes;
  the others (position, heading, ψ) are propagated uncorrected: they are unobservable from
  the outputs and their unit eigenvalues would leave the Riccati equation without a
  stabilizing solution.

**Coloured gusts** (``gusts=GustShaping.dryden(V, h)``): the Dryden gust is low-pass (its
correlation time L/V is seconds), and a white, sample-held disturbance is a poor model of it.
The filter state is then augmented with the states x_g of the MIL-HDBK-1797 forming filters
(:func:`~flexflight.core.turbulence.dryden_shaping_filter`, the same filters that generate
:func:`~flexflight.simulate.disturbances.turbulence`), driven by white noise: the gust input
j is ``c_j · x_{g,j}`` with ``x_{g,k+1} = T x_{g,k} + σ_j w_k``, E[w wᵀ] = Q_d of the
unit-intensity filter, so σ_j is the stationary rms gust [m/s] itself. Over a sample interval
the gust inputs of the RK4 stages are interpolated linearly from ``c·x_g`` to ``c·T x_g``; in
the
linearization Γ_w holds the leading eigen-column of Q_d (the discarded eigenvalue is
O((Δt/τ)³) of it, 3·10⁻⁸ for Δt = 0.02 s, τ = 3.6 s) and D_w = 0: the noise reaches the
outputs only through the states, which removes the α feed-through that makes R and σ trade.
The forming-filter states at each maneuver's start are estimated with the free initial
states (their names ``gust_w[1]`` ...), since the records start inside the turbulence.

The cost, the estimated σ, the closed-form R̂ from the innovations, the Fisher information
and the Cramér–Rao bounds are those of the linear filter error (one mechanism,
:func:`~flexflight.identify.time_domain.filter_error.run_filter_error`). Without
process-noise inputs K = 0 and B = R: the estimate is the output-error estimate.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from flexflight.assembly.compiled import (
    LANES,
    CompiledParameters,
    compiled_parameters,
    rk4_outputs_compiled,
)
from flexflight.assembly.system import System
from flexflight.core.integrators import rk4_step
from flexflight.core.turbulence import dryden_shaping_filter, turbulence_parameters
from flexflight.errors import IdentificationError
from flexflight.identify.structures.aircraft_model import AircraftModel
from flexflight.identify.structures.parameterized_model import ManeuverRecord, ParameterizedModel
from flexflight.identify.time_domain.filter_error import (
    LABEL,
    FilterErrorResult,
    GainDesign,
    NoiseLinearization,
    run_filter_error,
)
from flexflight.identify.time_domain.output_error import MeasurementProblem, PerManeuver

FloatArray = NDArray[np.float64]

DIFFERENCE_STEP = 1e-5
"""Relative central-difference step of the linearization (times max(|x|, 1))."""


GUST_AXES = {"gust_u": "u", "gust_v": "v", "gust_w": "w"}
"""Gust inputs of a System and their body axis."""


@dataclass(frozen=True)
class GustShaping:
    """Dryden forming filters of the process-noise gust inputs (module doc).

    Parameters
    ----------
    speed
        True airspeed V [m/s] (Taylor's hypothesis: τ = L/V).
    scale_lengths
        Gust input (``gust_u``, ``gust_v``, ``gust_w``) → MIL-HDBK-1797 scale length L [m].
    intensity_ratios
        Gust input → its rms intensity over that of ``gust_w`` in the turbulence model, the
        ratios of one shared intensity (``shared_intensity=True`` of
        :func:`estimate_filter_error_nonlinear`); empty: none.
    """

    speed: float
    scale_lengths: Mapping[str, float]
    intensity_ratios: Mapping[str, float] = field(default_factory=dict)

    @classmethod
    def dryden(cls, speed: float, altitude: float) -> GustShaping:
        """The MIL-HDBK-1797 Dryden filters at ``altitude`` [m] for the airspeed ``speed``
        [m/s]: the scale lengths (they do not depend on the severity) and the intensity
        ratios σ/σ_w (1 above 2000 ft, where the turbulence is isotropic; below 1000 ft
        1/(0.177 + 0.000823 h)^0.4 for u and v; in between those of light turbulence)."""
        sigmas, lengths = turbulence_parameters(altitude, "light", "dryden")
        return cls(
            speed,
            dict(zip(GUST_AXES, (float(v) for v in lengths), strict=True)),
            dict(zip(GUST_AXES, (float(v / sigmas[2]) for v in sigmas), strict=True)),
        )

    def state_names(self, inputs: Sequence[str]) -> tuple[str, ...]:
        """Forming-filter state names (``gust_u[1]``, ``gust_w[1]``, ``gust_w[2]`` ...)."""
        return tuple(
            f"{name}[{i + 1}]" for name in inputs for i in range(1 if name == "gust_u" else 2)
        )

    def discrete(self, inputs: Sequence[str], dt: float) -> tuple[FloatArray, ...]:
        """Block filters of ``inputs`` at unit intensity over the sample interval ``dt`` [s]:
        T (n_g, n_g), the output map c (n_w, n_g) and the noise columns G (n_g, n_w) (the
        leading eigen-column of each Q_d)."""
        blocks = []
        for name in inputs:
            if name not in GUST_AXES or name not in self.scale_lengths:
                raise IdentificationError(
                    f"{LABEL}: process-noise input {name!r} has no Dryden forming filter; "
                    f"expected gust inputs with scale lengths {sorted(self.scale_lengths)}"
                )
            axis = GUST_AXES[name]
            blocks.append(
                dryden_shaping_filter(axis, dt, self.speed, self.scale_lengths[name])  # type: ignore[arg-type]
            )
        sizes = [block[0].shape[0] for block in blocks]
        n_g = sum(sizes)
        transition = np.zeros((n_g, n_g))
        output = np.zeros((len(inputs), n_g))
        noise = np.zeros((n_g, len(inputs)))
        start = 0
        for j, ((t, q, c), size) in enumerate(zip(blocks, sizes, strict=True)):
            part = slice(start, start + size)
            transition[part, part] = t
            output[j, part] = c
            values, vectors = np.linalg.eigh(0.5 * (q + q.T))
            noise[part, j] = vectors[:, -1] * np.sqrt(max(values[-1], 0.0))
            start += size
        return transition, output, noise


def _one_block(rows: NDArray[np.intp]) -> NDArray[np.intp]:
    """Batch rows of one compiled call: one row, or ``LANES`` rows (padded with copies of the
    last), so that every call is a single block of the compiled RK4, run on the calling
    thread (several blocks start numba's thread pool: measured 0.24 s against 2.2 s per
    35-row pass of this filter on the 2 loaded cores)."""
    if rows.size in (1, LANES):
        return rows
    return np.concatenate([rows, np.full(LANES - rows.size, rows[-1])])


@dataclass(frozen=True)
class _Flight:
    """The aircraft at one θ batch: the batched system (numpy kernel, outputs) and, for a
    compiled model, the compiled parameters of each distinct θ row with the batch rows that
    share it (rows that differ only in σ, x̂_0 or b run in the same calls, each of one block:
    :func:`_one_block`)."""

    system: System
    compiled: tuple[CompiledParameters, ...] | None
    groups: tuple[NDArray[np.intp], ...] = ()


@dataclass(frozen=True)
class AircraftDynamics:
    """:class:`AircraftModel` as the filter's dynamics (``filter_error.FilterDynamics``).

    Parameters
    ----------
    model
        The nonlinear aircraft (its ``inputs`` are the record columns).
    problem
        The measurement problem (fitted outputs, records); with ``gusts`` its model is
        :class:`GustStartModel` and the initial-state vector ends with the forming-filter
        states.
    noise_inputs
        System inputs carrying the process noise, not among ``model.inputs``.
    gusts
        Forming filters of the noise inputs; None: white, sample-held noise.
    """

    model: AircraftModel
    problem: MeasurementProblem
    noise_inputs: tuple[str, ...]
    gusts: GustShaping | None = None

    @property
    def filter_states(self) -> tuple[int, ...]:
        """Chart indices of the corrected states: the model's initial states and the modal
        states of the dynamic modes."""
        system = self.model.system
        names = list(self.model.initial)
        for mode in system.dynamic_modes:
            names += [n for n in (f"eta_{mode}", f"eta_dot_{mode}") if n not in names]
        return tuple(system.chart_states.index(n) for n in names)

    def _shaping(self, m: int) -> tuple[FloatArray, FloatArray, FloatArray]:
        """T, c, G of the forming filters (module doc); empty without ``gusts``."""
        if self.gusts is None:
            n_w = len(self.noise_inputs)
            return np.zeros((0, 0)), np.zeros((n_w, 0)), np.zeros((0, n_w))
        transition, output, noise = self.gusts.discrete(
            self.noise_inputs, self.problem.records[m].sample_interval
        )
        return transition, output, noise

    def _start(self, initial: FloatArray) -> tuple[FloatArray, FloatArray]:
        """Chart states (b, n_c) at the start, trim plus the initial perturbations, and the
        forming-filter states (b, n_g)."""
        model = self.model
        n_x0 = len(model.initial)
        chart = np.tile(model.system.chart_from_state(model.point.state), (initial.shape[0], 1))
        chart[:, [model.system.chart_states.index(n) for n in model.initial]] += initial[:, :n_x0]
        return chart, initial[:, n_x0:].copy()

    def _inputs(
        self, record: ManeuverRecord, batch: int
    ) -> tuple[FloatArray, FloatArray | None, FloatArray]:
        """System inputs at the RK4 grid (n_grid, b, n_u), at its midpoints (linear hold;
        None for the zero-order hold) and the sample times (n_t,) [s]."""
        model = self.model
        step = record.sample_interval / model.substeps
        starts = record.times[0] + step * np.arange((record.times.size - 1) * model.substeps)
        grid = np.append(starts, record.times[-1])
        middle = (
            model.commands(starts + step / 2, record, batch)
            if model.input_hold == "linear"
            else None
        )
        return model.commands(grid, record, batch), middle, record.times

    def _noise_columns(self) -> list[int]:
        return [self.model.system.inputs.index(n) for n in self.noise_inputs]

    def _flight(self, theta: FloatArray) -> _Flight:
        """The model at the θ batch (b, n_θ): its batched system and, with
        ``model.compiled``, one compiled parameter set per distinct θ row."""
        base = self.model.system
        matrices = self.model.matrix(theta)
        system = replace(base, params=base.params.with_matrix(matrices))
        if not self.model.compiled:
            return _Flight(system, None)
        distinct, first, which = np.unique(theta, axis=0, return_index=True, return_inverse=True)
        rows, groups = [], []
        for g in range(distinct.shape[0]):
            params = compiled_parameters(base.params.with_matrix(matrices[first[g]]))
            members = np.flatnonzero(which.ravel() == g)
            for start in range(0, members.size, LANES):
                rows.append(params)
                groups.append(_one_block(members[start : start + LANES]))
        return _Flight(system, tuple(rows), tuple(groups))

    def _advance(
        self,
        flight: _Flight,
        chart: FloatArray,
        k: int,
        inputs: tuple[FloatArray, FloatArray | None, FloatArray],
        offset: FloatArray | None = None,
        gust: tuple[FloatArray, FloatArray] | None = None,
        step: bool = True,
    ) -> tuple[FloatArray, FloatArray]:
        """Fitted outputs (b, n_fit) at sample k and the chart states (b, n_c) one sample
        interval later (``step`` False: the outputs only, the states returned unchanged).

        ``inputs`` are :meth:`_inputs`' grid, midpoints and sample times; ``offset`` is added
        to every input; ``gust`` holds the gust inputs (b, n_w) at samples k and k + 1,
        interpolated linearly over the substeps. The full state (quaternion attitude) is
        integrated by the model's RK4: the numpy one batched over the rows, or the compiled
        one per distinct θ (its outputs read at the step's first stage), so that with K = 0 the
        predictor is :meth:`AircraftModel.simulate` to round-off."""
        grid, middle, times = inputs
        substeps = self.model.substeps if step else 0
        first = k * self.model.substeps
        u = grid[first : first + substeps + 1] + (0.0 if offset is None else offset)
        if middle is not None:
            middle = middle[first : first + substeps] + (0.0 if offset is None else offset)
        if gust is not None:
            now, ahead = gust
            fraction = np.arange(substeps + 1) / self.model.substeps
            columns = self._noise_columns()
            u[:, :, columns] += now + fraction[:, None, None] * (ahead - now)
            if middle is not None:
                half = (np.arange(substeps) + 0.5) / self.model.substeps
                middle[:, :, columns] += now + half[:, None, None] * (ahead - now)
        system = flight.system
        state = system.state_from_chart(chart)
        dt = (times[1] - times[0]) / self.model.substeps
        t = times[0] + dt * (first + np.arange(substeps + 1))
        if flight.compiled is None:
            seen = system.output(0.0, state, u[0])
            for j in range(substeps):
                if middle is None:
                    state = rk4_step(system.rhs, float(t[j]), state, u[j], dt)
                else:
                    state = rk4_step(system.rhs, float(t[j]), state, u[j], dt, middle[j], u[j + 1])
        else:
            seen = np.empty((chart.shape[0], len(system.outputs)))
            state = state.copy()
            linear = self.model.input_hold == "linear"
            for params, rows in zip(flight.compiled, flight.groups, strict=True):
                states, outputs = rk4_outputs_compiled(
                    params, t, state[rows], u[:, rows], linear_inputs=linear
                )
                seen[rows], state[rows] = outputs[0], states[-1]  # a padded row: its last copy
        moved: FloatArray = system.chart_from_state(state) if step else chart
        fitted: FloatArray = seen[:, self._output_columns()]
        return fitted, moved

    def _output_columns(self) -> list[int]:
        model = self.model
        return [model.system.outputs.index(model.outputs[i]) for i in self.problem.model_fit]

    def linearization(self, m: int, theta: FloatArray, initial: FloatArray) -> NoiseLinearization:
        record = self.problem.records[m]
        batch = theta.shape[0]
        flight = self._flight(theta)
        inputs = self._inputs(record, batch)
        chart, gust_states = self._start(initial)
        transition, output, gust_noise = self._shaping(m)
        n_g = transition.shape[0]
        filtered = list(self.filter_states)
        n_a = len(filtered)
        n_fit = len(self.problem.model_fit)
        noise = self._noise_columns()
        n_u = inputs[0].shape[-1]

        def advance(
            chart_: FloatArray, xg: FloatArray, offset: FloatArray | None = None
        ) -> tuple[FloatArray, FloatArray]:
            gust = None if n_g == 0 else (xg @ output.T, xg @ transition.T @ output.T)
            seen, moved = self._advance(flight, chart_, 0, inputs, offset, gust)
            return moved[:, filtered], seen

        phi = np.zeros((batch, n_a + n_g, n_a + n_g))
        c = np.empty((batch, n_fit, n_a + n_g))
        for j in range(n_a + n_g):
            ahead_c, behind_c = chart.copy(), chart.copy()
            ahead_g, behind_g = gust_states.copy(), gust_states.copy()
            if j < n_a:
                index = filtered[j]
                delta = DIFFERENCE_STEP * np.maximum(np.abs(chart[:, index]), 1.0)
                ahead_c[:, index] += delta
                behind_c[:, index] -= delta
            else:
                delta = DIFFERENCE_STEP * np.maximum(np.abs(gust_states[:, j - n_a]), 1.0)
                ahead_g[:, j - n_a] += delta
                behind_g[:, j - n_a] -= delta
            span = (2.0 * delta)[:, None]
            moved_a, seen_a = advance(ahead_c, ahead_g)
            moved_b, seen_b = advance(behind_c, behind_g)
            phi[:, :n_a, j] = (moved_a - moved_b) / span
            c[:, :, j] = (seen_a - seen_b) / span
        phi[:, n_a:, n_a:] = transition
        gamma = np.zeros((batch, n_a + n_g, len(noise)))
        d = np.zeros((batch, n_fit, len(noise)))
        if n_g:
            gamma[:, n_a:, :] = gust_noise
        else:
            for j, column in enumerate(noise):
                offset = np.zeros(n_u)
                offset[column] = DIFFERENCE_STEP
                moved_a, seen_a = advance(chart, gust_states, offset)
                moved_b, seen_b = advance(chart, gust_states, -offset)
                gamma[:, :, j] = (moved_a - moved_b) / (2.0 * DIFFERENCE_STEP)
                d[:, :, j] = (seen_a - seen_b) / (2.0 * DIFFERENCE_STEP)
        return NoiseLinearization(phi, gamma, c, d)

    def innovations(
        self,
        m: int,
        theta: FloatArray,
        initial: FloatArray,
        bias: FloatArray,
        design: GainDesign,
    ) -> FloatArray:
        gains = design(self.linearization(m, theta, initial))
        record = self.problem.records[m]
        batch = theta.shape[0]
        flight = self._flight(theta)
        inputs = self._inputs(record, batch)
        z = record.outputs[:, self.problem.fit_columns[m]]
        filtered = list(self.filter_states)
        n_a = len(filtered)
        chart, gust_states = self._start(initial)
        transition, output, _ = self._shaping(m)
        n_g = transition.shape[0]
        n_t = record.times.size
        innovations = np.empty((batch, n_t, z.shape[1]))
        with np.errstate(over="ignore", invalid="ignore"):  # a diverging trial is rejected
            for k in range(n_t):
                ahead = gust_states @ transition.T
                gust = None if n_g == 0 else (gust_states @ output.T, ahead @ output.T)
                seen, moved = self._advance(flight, chart, k, inputs, None, gust, k + 1 < n_t)
                innovations[:, k] = z[k] - seen - bias
                if k + 1 < n_t:
                    correction = np.einsum("biy,by->bi", gains, innovations[:, k])
                    chart = moved
                    chart[:, filtered] += correction[:, :n_a]
                    gust_states = ahead + correction[:, n_a:]
        return innovations


@dataclass(frozen=True)
class GustStartModel:
    """The aircraft with the forming-filter states at the start as extra initial states.

    A :class:`~flexflight.identify.structures.parameterized_model.ParameterizedModel` whose
    :meth:`simulate` flies the free decay of the forming filters from those states (the
    filter's prediction with K = 0), so that the measurement problem, its free initial states
    and the output-error start of the filter error see one unknown vector.
    """

    model: AircraftModel
    noise_inputs: tuple[str, ...]
    gusts: GustShaping

    @property
    def parameter_names(self) -> tuple[str, ...]:
        return self.model.parameter_names

    @property
    def initial_names(self) -> tuple[str, ...]:
        return (*self.model.initial_names, *self.gusts.state_names(self.noise_inputs))

    @property
    def input_names(self) -> tuple[str, ...]:
        return self.model.input_names

    @property
    def output_names(self) -> tuple[str, ...]:
        return self.model.output_names

    @property
    def start(self) -> FloatArray:
        return self.model.start

    def simulate(
        self, theta: FloatArray, initial: FloatArray, record: ManeuverRecord
    ) -> FloatArray:
        """Outputs (b, n_t, n_y); the gust inputs are the decay c·Tᵏ x_g,0 (one run per row)."""
        theta = np.atleast_2d(np.asarray(theta, dtype=float))
        initial = np.broadcast_to(
            np.asarray(initial, dtype=float), (theta.shape[0], len(self.initial_names))
        )
        transition, output, _ = self.gusts.discrete(self.noise_inputs, record.sample_interval)
        n_x0 = len(self.model.initial)
        driven = replace(self.model, inputs=(*self.model.inputs, *self.noise_inputs))
        runs = []
        for row in range(theta.shape[0]):
            states = [initial[row, n_x0:]]
            for _ in range(record.times.size - 1):
                states.append(transition @ states[-1])
            gusts = np.asarray(states) @ output.T
            flown = replace(
                record,
                inputs=np.column_stack([record.inputs, gusts]),
                input_names=driven.inputs,
            )
            runs.append(driven.simulate(theta[row : row + 1], initial[row : row + 1, :n_x0], flown))
        return np.concatenate(runs, axis=0)


def _with_gust_states(
    free_initial: PerManeuver, names: Sequence[str], gust_states: Sequence[str]
) -> PerManeuver:
    """Free initial states of every maneuver with the forming-filter states added."""
    if isinstance(free_initial, Mapping):
        return {n: [*free_initial.get(n, ()), *gust_states] for n in names}
    if isinstance(free_initial, str):
        raise IdentificationError(f"{LABEL}: free_initial must be a sequence of names")
    return [*free_initial, *gust_states]


def estimate_filter_error_nonlinear(
    model: AircraftModel,
    records: Sequence[ManeuverRecord],
    start: ArrayLike | None = None,
    *,
    process_noise_inputs: Sequence[str],
    process_noise_start: ArrayLike | None = None,
    gusts: GustShaping | None = None,
    shared_intensity: bool = False,
    fitted_outputs: Sequence[str] | None = None,
    free_initial: PerManeuver = (),
    biases: bool | PerManeuver = True,
    method: Literal["gauss-newton", "levenberg-marquardt"] = "levenberg-marquardt",
    max_iterations: int = 50,
    tolerance: float = 1e-4,
    progress: Callable[[int, float], None] | None = None,
) -> FilterErrorResult:
    """Filter-error ML estimate of θ and σ for the nonlinear aircraft (module doc).

    Parameters
    ----------
    model
        The nonlinear aircraft; its free derivatives are θ.
    records
        Maneuvers with the model's inputs (increments on trim, SI) and the fitted outputs.
    start
        θ0 [file convention]; None: ``model.start``.
    process_noise_inputs
        System inputs carrying the unmeasured white disturbance (``gust_w``, ``gust_u``
        [m/s]), not record inputs.
    process_noise_start
        σ0 [input units]; None: as ``filter_error.estimate_filter_error``.
    gusts
        Dryden forming filters of the noise inputs (coloured gusts, module doc; e.g.
        ``GustShaping.dryden(V, h)``): σ is then the rms gust and the forming-filter states
        at each start are free initial states. None: white, sample-held noise.
    shared_intensity
        With ``gusts``: estimate one intensity σ_w for all the gust inputs, each carrying it
        in the turbulence model's ratio (``gusts.intensity_ratios``; σ_u = σ_v = σ_w above
        2000 ft). A few seconds of flight hold little information on σ_u (the u gust
        reaches the outputs mainly through the dynamic pressure in n_z, at the level of
        the n_z noise): estimated alone it can fall to the stationary point σ_u = 0, with
        C_Zα taking over its effect. ``process_noise_start`` then holds one value.
    fitted_outputs, free_initial, biases, method, max_iterations, tolerance, progress
        As :func:`~flexflight.identify.time_domain.output_error.estimate_output_error`.
    """
    if isinstance(process_noise_inputs, str):
        raise IdentificationError(f"{LABEL}: process_noise_inputs must be a sequence of names")
    noise = tuple(process_noise_inputs)
    signals = model.system.inputs.names
    wrong = [n for n in noise if n not in signals or n in model.inputs]
    if wrong or len(set(noise)) != len(noise):
        raise IdentificationError(
            f"{LABEL}: process_noise_inputs {list(noise)} must be distinct system inputs "
            f"{list(signals)} that are not record inputs {list(model.inputs)}"
        )
    if shared_intensity and gusts is None:
        raise IdentificationError(f"{LABEL}: shared_intensity needs the gust model (gusts=...)")
    ratios = None
    if shared_intensity and gusts is not None:
        missing = [n for n in noise if n not in gusts.intensity_ratios]
        if missing:
            raise IdentificationError(
                f"{LABEL}: shared_intensity: the gust model has no intensity ratio for "
                f"{missing}; expected gust inputs of {sorted(gusts.intensity_ratios)}"
            )
        ratios = {n: gusts.intensity_ratios[n] for n in noise}
    measured: ParameterizedModel = model
    if gusts is not None:
        measured = GustStartModel(model, noise, gusts)
        free_initial = _with_gust_states(
            free_initial, [r.name for r in records], gusts.state_names(noise)
        )
    problem = MeasurementProblem(
        measured, records, fitted_outputs, free_initial, None, biases, "central", LABEL
    )
    theta0 = np.asarray(model.start if start is None else start, dtype=float)
    return run_filter_error(
        AircraftDynamics(model, problem, noise, gusts),
        problem,
        theta0,
        noise,
        process_noise_start,
        method=method,
        max_iterations=max_iterations,
        tolerance=tolerance,
        progress=progress,
        shared_intensity=ratios,
    )
