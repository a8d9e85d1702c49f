"""Seed 000's cascading identification of a flexible aircraft (§III.E, Figs 4–6; note §2.10).

The modal data are taken as known; only the rigid-body aerodynamic derivatives are estimated,
by time-domain output error
(:func:`~flexflight.identify.time_domain.output_error.estimate_output_error`)
on the nonlinear model (:class:`~flexflight.identify.structures.aircraft_model.AircraftModel`):

* step 0: every mode off — the classical rigid 6-DOF model;
* steps 1…N: the modes of ``modes`` become quasi-static one at a time, in that order (seed 000
  uses the aligned mode order), re-estimating the rigid derivatives from the previous step's
  estimate each time (Fig. 4);
* steps N+1…: the ``dynamic`` modes become dynamic one at a time while the remaining modes of
  ``modes`` stay quasi-static (Fig. 6). Modes not in ``modes`` stay off throughout.

Every step re-trims at the flight condition with the current estimate: the trim depends on the
derivatives (CZα, Cmα, Cmδ) and on the quasi-static deformation the new mode adds. The constant
terms ``C*0`` are not estimated: within a step the model holds its trim point for every θ
(``AircraftModel(hold_trim=True)`` shifts ``C*0`` by ``−Δθ·z_trim``), so the derivatives act
on the perturbations from trim and the constant offsets of absolute outputs (θ, α) between
the model's and the aircraft's trim go into the per-maneuver output biases. Free ``C*0``
together with those biases would be unidentifiable from maneuvers flown from trim.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from types import MappingProxyType
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from flexflight.assembly.options import ModeSelection, ModeTreatment
from flexflight.assembly.system import System, build_system
from flexflight.errors import IdentificationError
from flexflight.identify.structures.aircraft_model import (
    AircraftModel,
    read_derivatives,
    with_derivatives,
)
from flexflight.identify.structures.parameterized_model import ManeuverRecord
from flexflight.identify.time_domain.extended_filter import (
    GustShaping,
    estimate_filter_error_nonlinear,
)
from flexflight.identify.time_domain.filter_error import FilterErrorResult
from flexflight.identify.time_domain.output_error import OutputErrorResult, estimate_output_error
from flexflight.identify.time_domain.verification import theil_inequality
from flexflight.model.aircraft import Aircraft
from flexflight.trim import TrimCondition, trim

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class BuildupStep:
    """One step of the build-up.

    Parameters
    ----------
    label
        ``"rigid"``, ``"+qs mode1"``, ``"+dyn mode1"``.
    modes
        The mode selection of the step.
    estimate
        θ̂ by parameter name [file convention, see
        :mod:`flexflight.identify.structures.aircraft_model`].
    cramer_rao
        Cramér–Rao bounds by parameter name [same units].
    cost
        Final output-error cost J [-].
    theil
        Theil inequality coefficient per fitted output, over all maneuvers [-].
    result
        The full output-error (or, with process noise, filter-error) result.
    """

    label: str
    modes: ModeSelection
    estimate: Mapping[str, float]
    cramer_rao: Mapping[str, float]
    cost: float
    theil: Mapping[str, float]
    result: OutputErrorResult | FilterErrorResult

    @property
    def output_names(self) -> tuple[str, ...]:
        """Columns of :attr:`residuals`."""
        if isinstance(self.result, FilterErrorResult):
            return self.result.fitted_outputs
        return self.result.output_names

    def estimate_cells(self, names: Sequence[str]) -> list[str]:
        """``value ± bound`` of the derivatives ``names``, then of each process-noise σ̂."""
        cells = [f"{self.estimate[n]:.4g} ± {self.cramer_rao[n]:.2g}" for n in names]
        return cells + [f"{v:.3g} ± {b:.2g}" for v, b in self.process_noise.values()]

    @property
    def process_noise(self) -> Mapping[str, tuple[float, float]]:
        """Process-noise input → (σ̂, its Cramér–Rao bound) [input units; the rms gust, m/s]
        of a filter-error step; empty for output error."""
        if not isinstance(self.result, FilterErrorResult):
            return {}
        fe = self.result
        return {
            name: (float(sigma), float(bound))
            for name, sigma, bound in zip(
                fe.process_noise_inputs, fe.process_noise, fe.process_noise_cramer_rao, strict=True
            )
        }

    @property
    def residuals(self) -> Mapping[str, FloatArray]:
        """Maneuver → measured − simulated (n_t, n_y) (filter error: the innovations,
        measured − one-step predicted), columns :attr:`output_names`."""
        if isinstance(self.result, FilterErrorResult):
            return self.result.innovations
        return self.result.residuals


@dataclass(frozen=True)
class BuildupResult:
    """All steps of :func:`mode_buildup`, in order (``steps[0]`` is the rigid model).

    ``times`` maps each maneuver to its sample times [s], the rows of the step residuals.
    """

    parameter_names: tuple[str, ...]
    fitted_outputs: tuple[str, ...]
    steps: tuple[BuildupStep, ...]
    times: Mapping[str, FloatArray]

    def series(self, name: str) -> tuple[FloatArray, FloatArray]:
        """(estimates, CR bounds) of parameter ``name`` over the steps, shape (n_steps,)."""
        if name not in self.parameter_names:
            raise IdentificationError(
                f"parameter {name!r} is not estimated; expected one of {list(self.parameter_names)}"
            )
        values = np.array([s.estimate[name] for s in self.steps])
        bounds = np.array([s.cramer_rao[name] for s in self.steps])
        return values, bounds

    def table(self) -> str:
        """Markdown table: one row per step with the cost, the TIC per fitted output, each
        estimated derivative as ``value ± Cramér–Rao bound`` (file convention) and, for
        filter error, each process-noise σ̂ ± bound."""
        names = self.parameter_names
        noise = [f"σ {n}" for n in self.steps[0].process_noise]
        header = (
            "| step | cost J | "
            + " | ".join([*(f"TIC {o}" for o in self.fitted_outputs), *names, *noise])
            + " |"
        )
        columns = len(self.fitted_outputs) + len(names) + len(noise)
        lines = [header, "|---|---:|" + "---:|" * columns]
        for step in self.steps:
            cells = [f"{step.theil[o]:.4f}" for o in self.fitted_outputs]
            cells += step.estimate_cells(names)
            lines.append(f"| {step.label} | {step.cost:.2f} | " + " | ".join(cells) + " |")
        return "\n".join(lines)


def buildup_selections(
    modes: Sequence[str], dynamic: Sequence[str]
) -> list[tuple[str, ModeSelection]]:
    """(label, selection) of every step: rigid, + quasi-static one by one, + dynamic one by one.

    Parameters
    ----------
    modes
        Modes in their order of inclusion.
    dynamic
        Modes (of ``modes``) made dynamic, in order, after all of ``modes`` are quasi-static.
    """
    extra = [m for m in dynamic if m not in modes]
    if extra or len(set(modes)) != len(modes):
        raise IdentificationError(
            f"dynamic modes {extra} must be among modes {list(modes)} (each named once)"
        )
    steps = [("rigid", ModeSelection.rigid())]
    treatments: dict[str, ModeTreatment] = {}
    for mode in modes:
        treatments[mode] = ModeTreatment.QUASI_STATIC
        steps.append((f"+qs {mode}", ModeSelection(ModeTreatment.OFF, dict(treatments))))
    for mode in dynamic:
        treatments[mode] = ModeTreatment.DYNAMIC
        steps.append((f"+dyn {mode}", ModeSelection(ModeTreatment.OFF, dict(treatments))))
    return steps


def mode_buildup(
    aircraft: Aircraft,
    mass_case: str | None,
    condition: TrimCondition,
    records: Sequence[ManeuverRecord],
    parameters: Sequence[str],
    modes: Sequence[str],
    *,
    inputs: Sequence[str],
    outputs: Sequence[str],
    fitted_outputs: Sequence[str] | None = None,
    dynamic: int | Sequence[str] = 0,
    start: Mapping[str, float] | None = None,
    substeps: int = 1,
    compiled: bool = False,
    max_iterations: int = 20,
    tolerance: float = 1e-4,
    process_noise_inputs: Sequence[str] = (),
    gust_model: Literal["dryden", "white"] = "dryden",
    shared_intensity: bool = False,
    progress: Callable[[str], None] | None = None,
) -> BuildupResult:
    """Seed 000's build-up: rigid, then quasi-static modes, then dynamic modes, one at a time.

    Parameters
    ----------
    aircraft
        The a-priori aircraft: its modal data are used as they are.
    mass_case
        Mass case name (None: the first).
    condition
        Flight condition of the records (every step re-trims there).
    records
        Maneuvers; inputs are increments on the trim inputs, columns ``inputs``.
    parameters
        Estimated derivatives ``"<row>:<feature>"`` (rigid ones: ``"Cm:q"``, ``"CZ:alpha"``).
    modes
        Modes in their order of inclusion (the aligned order in seed 000).
    inputs, outputs
        Record input columns and model outputs (system signal names).
    fitted_outputs
        Outputs in the cost (None: all ``outputs``).
    dynamic
        Number of leading ``modes`` made dynamic, or their names in order.
    start
        Starting derivative values by name (None: the aircraft's).
    substeps
        RK4 steps per sample interval of the model.
    compiled
        Integrate with the compiled (numba) RK4 (``AircraftModel(compiled=True)``): the same
        results to round-off, much faster.
    max_iterations, tolerance
        Output-error settings per step.
    process_noise_inputs
        System inputs of an unmeasured disturbance (``gust_u``, ``gust_w``): each step is then
        estimated by filter error
        (:func:`~flexflight.identify.time_domain.extended_filter.estimate_filter_error_nonlinear`,
        the disturbance intensities estimated with θ); empty: output error.
    gust_model
        ``"dryden"``: the noise inputs are coloured by the MIL-HDBK-1797 Dryden forming
        filters at ``condition``'s airspeed and altitude (their states in the filter, σ the rms
        gust); ``"white"``: white, sample-held noise.
    shared_intensity
        With ``"dryden"``: one intensity for all the gust inputs, in the Dryden model's
        ratios (``estimate_filter_error_nonlinear(shared_intensity=True)``).
    progress
        Called with a one-line message before and after each step.

    Returns
    -------
    BuildupResult
        Per step: selection, estimates, CR bounds, cost, TIC, residuals.
    """
    dynamic_modes = list(modes[:dynamic]) if isinstance(dynamic, int) else list(dynamic)
    fitted = tuple(outputs if fitted_outputs is None else fitted_outputs)
    names = tuple(parameters)
    values: dict[str, float] = dict(start or {})
    steps = []
    for label, selection in buildup_selections(modes, dynamic_modes):
        if progress is not None:
            progress(f"{label}: trimming and estimating {len(names)} parameters")
        system = with_derivatives(build_system(aircraft, mass_case, selection), values)
        point = trim(system, condition).point
        model = AircraftModel(
            system, point, names, tuple(inputs), tuple(outputs), substeps=substeps,
            compiled=compiled,
        )  # fmt: skip
        result: OutputErrorResult | FilterErrorResult
        if process_noise_inputs:
            result = estimate_filter_error_nonlinear(
                model,
                records,
                process_noise_inputs=process_noise_inputs,
                gusts=(
                    GustShaping.dryden(condition.speed, condition.altitude)
                    if gust_model == "dryden"
                    else None
                ),
                shared_intensity=shared_intensity,
                fitted_outputs=fitted,
                max_iterations=max_iterations,
                tolerance=tolerance,
            )
        else:
            result = estimate_output_error(
                model,
                records,
                fitted_outputs=fitted,
                max_iterations=max_iterations,
                tolerance=tolerance,
            )
        values = _carried(model.with_theta(result.estimate), names)
        step = _step(label, selection, result, records, fitted)
        steps.append(step)
        if progress is not None:
            tic = ", ".join(f"{o} {v:.3f}" for o, v in step.theil.items())
            progress(f"{label}: J = {step.cost:.2f}, TIC {tic}, {result.message}")
    times = MappingProxyType({r.name: r.times for r in records})
    return BuildupResult(names, fitted, tuple(steps), times)


def _carried(system: System, names: tuple[str, ...]) -> dict[str, float]:
    """Estimated derivatives plus the constant terms of their rows (held trim, module doc)."""
    constants = sorted({f"{n.partition(':')[0]}:1" for n in names})
    return read_derivatives(system, [*names, *constants])


def _step(
    label: str,
    selection: ModeSelection,
    result: OutputErrorResult | FilterErrorResult,
    records: Sequence[ManeuverRecord],
    fitted: tuple[str, ...],
) -> BuildupStep:
    """Summary of one step: estimates, bounds, cost and TIC over all maneuvers (filter
    error: of the one-step predicted outputs)."""
    measured = np.vstack([r.outputs[:, [r.output_names.index(o) for o in fitted]] for r in records])
    if isinstance(result, FilterErrorResult):
        simulated = np.vstack([result.predicted[r.name] for r in records])
    else:
        columns = [result.output_names.index(o) for o in fitted]
        simulated = np.vstack([result.simulated[r.name][:, columns] for r in records])
    tic = theil_inequality(measured, simulated)
    return BuildupStep(
        label=label,
        modes=selection,
        estimate=result.values,
        cramer_rao=dict(zip(result.parameter_names, result.cramer_rao.tolist(), strict=True)),
        cost=float(result.cost_history[-1]),
        theil=dict(zip(fitted, tic.tolist(), strict=True)),
        result=result,
    )
