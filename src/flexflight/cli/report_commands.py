"""``flexflight report``: one HTML page with every plot and table for an aircraft."""

from __future__ import annotations

from pathlib import Path

from flexflight.cli.common import (
    AircraftArg,
    Altitude,
    HtmlOut,
    MassCase,
    Speed,
    aircraft_from,
    app,
    console,
    error_console,
    level_condition,
)


@app.command()
def report(
    aircraft: AircraftArg,
    mass_case: MassCase = None,
    speed: Speed = None,
    altitude: Altitude = None,
    out: HtmlOut = Path("report.html"),
) -> None:
    """Write an HTML report: trim, modes, eigenvectors, frequency and time responses."""
    from flexflight.assembly.system import build_system
    from flexflight.report.html import write_report
    from flexflight.workflows.aircraft_report import aircraft_report

    ac = aircraft_from(aircraft)
    condition = level_condition(build_system(ac, mass_case), speed, altitude)
    sections = aircraft_report(
        ac, condition, mass_case=mass_case, progress=lambda text: error_console.print(text)
    )
    title = f"{ac.name} at {condition.speed:.4g} m/s, {condition.altitude:.4g} m"
    console.print(f"wrote {write_report(out, title, sections)}")
