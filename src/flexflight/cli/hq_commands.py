"""``flexflight hq``, ``ride`` and ``track``: handling, ride and pilot-in-the-loop HTML reports.

The commands parse their options and call :mod:`flexflight.workflows.hq_evaluation`. The report
is written only when every step succeeded; on an error the command prints it and writes
nothing.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from flexflight.cli.common import (
    AircraftArg,
    Altitude,
    HtmlOut,
    Json,
    MassCase,
    Speed,
    aircraft_from,
    app,
    choice,
    console,
    emit,
    level_condition,
)
from flexflight.errors import FlexflightError

if TYPE_CHECKING:
    from flexflight.linearize.linear_model import LinearModel
    from flexflight.report.html import Section
    from flexflight.trim import TrimCondition

Variants = Annotated[
    str,
    typer.Option(
        "--modes", help="model variants, comma separated: rigid, quasi-static, flexible, extended"
    ),
]
Out = HtmlOut
AircraftClass = Annotated[
    str | None,
    typer.Option(
        "--class",
        help="aircraft class I, II-C, II-L, III or IV (default: inferred from the mass, never IV)",
    ),
]
Inputs = Annotated[
    str, typer.Option("--input", help="pitch and roll effectors PITCH,ROLL (model input names)")
]
Outputs = Annotated[
    str, typer.Option("--output", help="pilot-station normal load factor output [g]")
]
Category = Annotated[str, typer.Option(help="flight-phase category A, B or C")]


def linear_models(
    name: str, mass_case: str | None, variants: str, speed: str | None, altitude: str | None
) -> tuple[dict[str, LinearModel], str, TrimCondition]:
    """Trimmed linear models of the chosen variants, a title and the level condition."""
    from flexflight.assembly.system import build_system
    from flexflight.workflows import hq_evaluation

    aircraft = aircraft_from(name)
    condition = level_condition(build_system(aircraft, mass_case), speed, altitude)
    chosen = [v.strip() for v in variants.split(",") if v.strip()]
    models = hq_evaluation.linear_models(aircraft, mass_case, chosen, condition)
    title = f"{aircraft.name} at {condition.speed:.4g} m/s, {condition.altitude:.4g} m"
    return models, title, condition


def _write(out: Path, title: str, sections: list[Section]) -> None:
    from flexflight.report.html import write_report

    console.print(f"wrote {write_report(out, title, sections)}")


@app.command()
def hq(
    aircraft: AircraftArg,
    aircraft_class: AircraftClass = None,
    category: Category = "B",
    variants: Variants = "rigid,quasi-static,flexible,extended",
    inputs: Inputs = "elevator,aileron",
    output: Outputs = "nz_pilot",
    mass_case: MassCase = None,
    speed: Speed = None,
    altitude: Altitude = None,
    out: Out = Path("hq.html"),
    json_output: Json = False,
) -> None:
    """Handling-qualities criteria for each model variant, with level tables and charts."""
    from flexflight.workflows import hq_evaluation

    try:
        pitch, roll = (x.strip() for x in inputs.split(","))
    except ValueError as error:
        raise FlexflightError(f"--input {inputs!r}: expected PITCH,ROLL") from error
    models, title, _ = linear_models(aircraft, mass_case, variants, speed, altitude)
    hq_evaluation.check_signals(models, (pitch, roll), (output,))
    reason = f"class {aircraft_class} given"
    if aircraft_class is None:
        aircraft_class, reason = hq_evaluation.infer_class(aircraft_from(aircraft))
    signals = (pitch, roll, output)
    results = hq_evaluation.handling_results(models, aircraft_class, category, signals)
    if json_output:
        emit(
            {
                "aircraft_class": aircraft_class,
                "class_reason": reason,
                "category": category,
                "signals": dict(zip(("pitch", "roll", "nz"), signals, strict=True)),
                "variants": hq_evaluation.results_json(results),
            }
        )
        return
    sections = hq_evaluation.handling_sections(models, aircraft_class, category, signals, results)
    _write(out, f"Handling qualities: {title} ({reason})", sections)


@app.command()
def ride(
    aircraft: AircraftArg,
    turbulence: Annotated[str, typer.Option(help="light, moderate or severe")] = "moderate",
    variants: Variants = "rigid,quasi-static,flexible,extended",
    duration: Annotated[float, typer.Option(help="record length [s]")] = 120.0,
    seed: Annotated[int, typer.Option(help="turbulence seed")] = 0,
    mass_case: MassCase = None,
    speed: Speed = None,
    altitude: Altitude = None,
    out: Out = Path("ride.html"),
) -> None:
    """ISO 2631-1 ride quality at every station in turbulence, per model variant."""
    from flexflight.simulate.disturbances import Severity
    from flexflight.workflows import hq_evaluation

    severity: Severity = choice("--turbulence", turbulence, Severity)
    models, title, condition = linear_models(aircraft, mass_case, variants, speed, altitude)
    sections = hq_evaluation.ride_sections(models, condition, severity, duration, seed)
    _write(out, f"Ride quality: {title}", sections)


@app.command()
def track(
    aircraft: AircraftArg,
    variants: Variants = "quasi-static,flexible,extended",
    grip: Annotated[float, typer.Option(help="lateral feedthrough grip gain [rad/(m/s²)]")] = 0.0,
    polarity: Annotated[float, typer.Option(help="feedthrough polarity +1 or -1")] = 1.0,
    remnant: Annotated[float, typer.Option(help="pilot remnant r.m.s. [rad]")] = 0.002,
    crossover: Annotated[
        str, typer.Option(help="pilot crossover frequencies PITCH,ROLL [rad/s]")
    ] = "1.5,2.0",
    mass_case: MassCase = None,
    speed: Speed = None,
    altitude: Altitude = None,
    out: Out = Path("track.html"),
) -> None:
    """Synthetic pitch/bank tracking task flown by the pilot model, with the coupling detector."""
    from flexflight.workflows import hq_evaluation

    try:
        pitch_c, roll_c = (float(x) for x in crossover.split(","))
    except ValueError as error:
        raise FlexflightError(f"--crossover {crossover!r}: expected PITCH,ROLL") from error
    models, title, _ = linear_models(aircraft, mass_case, variants, speed, altitude)
    sections = hq_evaluation.tracking_sections(models, grip, polarity, remnant, (pitch_c, roll_c))
    _write(out, f"Tracking task: {title}", sections)
