"""``flexflight buildup``: seed 000's mode build-up of a flexible aircraft from a flight log.

The a-priori aircraft's modal data stay fixed; the named aerodynamic derivatives are
estimated by output error (with ``--process-noise``: filter error) on the nonlinear aircraft
with every mode off, then with the modes added quasi-statically one at a time, then
dynamically (seed 000 §III.E, Figs 4–6).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Annotated, Any

import typer

from flexflight.cli.common import (
    AircraftArg,
    Altitude,
    Json,
    MassCase,
    Speed,
    aircraft_from,
    app,
    console,
    emit,
    error_console,
    level_condition,
)
from flexflight.cli.log_options import (
    Channels,
    LogArg,
    ManeuverOption,
    Out,
    PlotStem,
    Resample,
    Units,
    channel_sources,
    names,
    read_log,
    save_section_figures,
    units,
)
from flexflight.errors import FlexflightError

if TYPE_CHECKING:
    from flexflight.report.html import Section
    from flexflight.studies.seed000.mode_buildup import BuildupResult


@app.command()
def buildup(
    aircraft: AircraftArg,
    log: LogArg,
    inputs: Annotated[
        str, typer.Option("--input", help="control inputs (increments on trim), comma separated")
    ],
    outputs: Annotated[str, typer.Option("--output", help="model outputs in the log")],
    parameters: Annotated[
        str, typer.Option(help="derivatives to estimate, e.g. CZ:alpha,Cm:alpha,Cm:q")
    ],
    modes: Annotated[str, typer.Option(help="modes in their order of inclusion")],
    dynamic: Annotated[int, typer.Option(help="how many of --modes end dynamic")] = 0,
    fitted: Annotated[
        str | None, typer.Option(help="outputs in the cost (default all --output)")
    ] = None,
    compiled: Annotated[
        bool, typer.Option(help="compiled (numba) RK4; --no-compiled for the numpy one")
    ] = True,
    process_noise: Annotated[
        str | None,
        typer.Option(
            help="unmeasured disturbance inputs (e.g. gust_u,gust_w): filter error, their "
            "intensities estimated, instead of output error"
        ),
    ] = None,
    gust_model: Annotated[
        str,
        typer.Option(
            help="with --process-noise: 'dryden' (the gusts coloured by the MIL-HDBK-1797 "
            "forming filters at the flight condition, their states filtered) or 'white'"
        ),
    ] = "dryden",
    gust_intensity: Annotated[
        str | None,
        typer.Option(
            help="with --process-noise: 'shared' (one intensity, the gusts in the Dryden "
            "model's ratios: σ_u = σ_w above 2000 ft; the default with --gust-model dryden) "
            "or 'per-input' (one each; the default with white)"
        ),
    ] = None,
    mass_case: MassCase = None,
    speed: Speed = None,
    altitude: Altitude = None,
    file_units: Units = None,
    channels: Channels = None,
    resample: Resample = None,
    maneuver: ManeuverOption = None,
    out: Out = None,
    plot: PlotStem = None,
    as_json: Json = False,
) -> None:
    """Seed 000's build-up: rigid, then quasi-static, then dynamic modes, one at a time."""
    from flexflight.assembly.options import ModeSelection
    from flexflight.assembly.system import build_system
    from flexflight.identify.structures.parameterized_model import ManeuverRecord
    from flexflight.report.html import write_report
    from flexflight.studies.seed000.mode_buildup import mode_buildup

    model = aircraft_from(aircraft)
    in_names, out_names = names(inputs, "--input"), names(outputs, "--output")
    mode_names = names(modes, "--modes")
    unknown = sorted(set(mode_names) - set(model.mode_names))
    if unknown:
        raise FlexflightError(
            f"--modes: {unknown} are not modes of {model.name}: {model.mode_names}"
        )
    if gust_model not in ("dryden", "white"):
        raise FlexflightError(f"--gust-model {gust_model!r}: expected 'dryden' or 'white'")
    shared = _shared_intensity(gust_intensity, gust_model)
    if not 0 <= dynamic <= len(mode_names):
        raise FlexflightError(f"--dynamic {dynamic}: expected 0 to {len(mode_names)}")
    condition = level_condition(
        build_system(model, mass_case, ModeSelection.rigid()), speed, altitude
    )
    data = read_log(
        log, in_names + out_names, units(file_units), maneuver or [],
        channel_sources(channels), resample,
    )  # fmt: skip
    chosen: list[str | None] = [m.name for m in data.maneuvers] or [None]
    records = [ManeuverRecord.from_flight_data(data, in_names, out_names, m) for m in chosen]
    result = mode_buildup(
        model,
        mass_case,
        condition,
        records,
        names(parameters, "--parameters"),
        mode_names,
        inputs=in_names,
        outputs=out_names,
        fitted_outputs=names(fitted, "--fitted") if fitted else None,
        dynamic=dynamic,
        compiled=compiled,
        process_noise_inputs=names(process_noise, "--process-noise") if process_noise else (),
        gust_model="dryden" if gust_model == "dryden" else "white",
        shared_intensity=shared,
        progress=lambda message: error_console.print(message),
    )
    summary = _summary(result)
    sections = [_section(result, out is not None or plot is not None)]
    if out is not None:
        write_report(out, f"Mode build-up of {model.name} from {log.name}", sections)
        summary["report"] = str(out)
    if plot is not None:
        summary["figures"] = save_section_figures(sections, plot)
    if as_json:
        emit(summary)
        return
    console.print(result.table(), soft_wrap=True)  # a markdown table: one line per row


def _shared_intensity(choice: str | None, gust_model: str) -> bool:
    """``--gust-intensity``: one shared intensity (True) or one per input."""
    if choice is None:
        return gust_model == "dryden"
    if choice not in ("shared", "per-input"):
        raise FlexflightError(f"--gust-intensity {choice!r}: expected 'shared' or 'per-input'")
    if choice == "shared" and gust_model != "dryden":
        raise FlexflightError(
            "--gust-intensity shared: needs --gust-model dryden (white noise has no ratios)"
        )
    return choice == "shared"


def _summary(result: BuildupResult) -> dict[str, Any]:
    return {
        "parameters": list(result.parameter_names),
        "fitted_outputs": list(result.fitted_outputs),
        "steps": [
            {
                "label": step.label,
                "cost": step.cost,
                "theil": dict(step.theil),
                "converged": step.result.converged,
                "parameters": {
                    name: {"value": step.estimate[name], "cramer_rao": step.cramer_rao[name]}
                    for name in result.parameter_names
                },
                "process_noise": {
                    name: {"sigma": sigma, "cramer_rao": bound}
                    for name, (sigma, bound) in step.process_noise.items()
                },
            }
            for step in result.steps
        ],
    }


def _section(result: BuildupResult, plots: bool) -> Section:
    from flexflight.report.html import Section, Table

    rows = [
        (step.label, f"{step.cost:.2f}", *step.estimate_cells(result.parameter_names))
        for step in result.steps
    ]
    noise = (f"σ {n}" for n in result.steps[0].process_noise)
    table = Table(("step", "cost J", *result.parameter_names, *noise), rows)
    figures = []
    if plots:
        from flexflight.report.buildup_plots import parameter_evolution, residual_figure

        figures = [
            parameter_evolution(result, title="Derivatives over the build-up (±2 CR)"),
            residual_figure(result, title="Residuals of the rigid and the final model"),
        ]
    notes = (
        "Modal data held at their a-priori values; each step re-trims and re-estimates the "
        "derivatives from the previous step (seed 000 §III.E).",
    )
    return Section("Mode build-up", notes, (table,), figures)
