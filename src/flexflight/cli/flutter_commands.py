"""``flexflight flutter``: speed sweep with tracked eigenvalues and refined onsets."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from flexflight.cli.common import (
    AircraftArg,
    Altitude,
    FrequencyScale,
    Json,
    MassCase,
    Modes,
    app,
    console,
    emit,
    error_console,
    quantity,
    system_from,
)
from flexflight.errors import FlexflightError

if TYPE_CHECKING:
    import numpy as np

    from flexflight.analysis.stability.flutter import FlutterResult

#: Sweeps with more points than this show a progress bar on stderr.
PROGRESS_POINTS = 50

Speeds = Annotated[
    str,
    typer.Option(help="START:STOP:COUNT true airspeeds, units allowed: 15:40:251, 30kt:80kt:101"),
]
PlotPath = Annotated[
    Path | None,
    typer.Option("--plot", help="figure prefix: writes PREFIX_vg, _vf, _locus (.png, .svg)"),
]
FixedTrim = Annotated[
    bool,
    typer.Option("--fixed-trim", help="linearize about the trim at the first speed, not re-trim"),
]


def parse_speeds(text: str) -> np.ndarray:
    """``START:STOP:COUNT`` (each speed with an optional unit) → speeds [m/s]."""
    import numpy as np

    parts = text.split(":")
    if len(parts) != 3:
        raise FlexflightError(f"--speeds {text!r}: expected START:STOP:COUNT, e.g. 15:40:251")
    start, stop = (quantity("--speeds", p, "speed") for p in parts[:2])
    try:
        count = int(parts[2])
    except ValueError as error:
        raise FlexflightError(f"--speeds {text!r}: COUNT {parts[2]!r} is not an integer") from error
    if count < 2 or not 0 < start < stop:
        raise FlexflightError(
            f"--speeds {text!r}: need 0 < START < STOP and COUNT >= 2 (got {start:g} m/s, "
            f"{stop:g} m/s, {count})"
        )
    return np.linspace(start, stop, count)


@app.command()
def flutter(
    aircraft: AircraftArg,
    speeds: Speeds,
    altitude: Altitude = None,
    mass_case: MassCase = None,
    modes: Modes = "dynamic",
    frequency_scale: FrequencyScale = 1.0,
    fixed_trim: FixedTrim = False,
    as_json: Json = False,
    plot: PlotPath = None,
) -> None:
    """Flutter and divergence onsets over a speed sweep (re-trimmed at each speed).

    Every onset (a tracked branch whose real part turns positive) is listed
    with its type (flutter: complex root, divergence: real root), speed
    [m/s], frequency [rad/s] and the label of its branch, rigid-body branches
    included.
    """
    from rich.progress import Progress

    from flexflight import catalog
    from flexflight.analysis.stability.flutter import flutter_sweep

    system = system_from(aircraft, mass_case, modes, frequency_scale)
    v = parse_speeds(speeds)
    if altitude is not None:
        h = quantity("--altitude", altitude, "length")
    elif system.aircraft.name in catalog.REFERENCE_CONDITIONS:
        h = catalog.REFERENCE_CONDITIONS[system.aircraft.name][1]
    else:
        raise FlexflightError(f"{system.aircraft.name} has no reference condition: give --altitude")
    quiet = v.size <= PROGRESS_POINTS
    with Progress(console=error_console.rich, transient=True, disable=quiet) as bar:
        task = bar.add_task("flutter sweep", total=v.size)
        result = flutter_sweep(
            system,
            v,
            h,
            retrim=not fixed_trim,
            progress=lambda done, total: bar.update(task, completed=done, total=total),
        )
    written = []
    if plot is not None:
        from flexflight.report.flutter_plots import save_flutter_figures

        written = save_flutter_figures(result, plot.with_suffix("") if plot.suffix else plot)
    if as_json:
        data = result.to_dict()
        data["figures"] = [str(p) for p in written]
        emit(data)
        return
    _print(result)
    if written:
        console.print("wrote " + ", ".join(map(str, written)))


def _print(result: FlutterResult) -> None:
    from rich.table import Table

    trim = "re-trimmed" if result.retrim else "fixed trim"
    console.print(
        f"{result.aircraft} ({result.mass_case}), {result.altitude:.1f} m, "
        f"{result.speeds[0]:.3f} to {result.speeds[-1]:.3f} m/s, {result.speeds.size} points, "
        f"{trim}"
    )
    table = Table(
        "type",
        "speed [m/s]",
        "speed [kt]",
        "frequency [rad/s]",
        "mode",
        "kind",
        title="onsets (stable below, unstable above)",
    )
    for onset in result.onsets:
        table.add_row(
            onset.type,
            f"{onset.speed:.3f}",
            f"{onset.speed / 0.514444:.2f}",
            f"{onset.frequency:.3f}",
            onset.mode,
            "rigid body" if onset.rigid_body else "elastic",
        )
    console.print(table if result.onsets else "no onset in the sweep")
    back = [c for c in result.crossings if c.direction == "stabilizing"]
    for c in back:
        console.print(f"restabilizes: {c.mode} ({c.type}) at {c.speed:.3f} m/s")
