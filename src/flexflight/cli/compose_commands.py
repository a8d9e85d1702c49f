"""``flexflight compose``: one aircraft file per mass case from a composition file."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from flexflight.cli.common import Json, app, console, emit, error_console


@app.command()
def compose(
    composition: Annotated[Path, typer.Argument(help="composition file (.yaml)")],
    out: Annotated[Path, typer.Option(help="folder for the aircraft files")] = Path("."),
    as_json: Json = False,
) -> None:
    """Compose the aircraft of every mass case (FE modes + strip theory) and write them.

    Every aircraft is composed before any file is written, so a failure
    leaves no partial set; each file is written atomically.
    """
    from flexflight.compose.aircraft import compose_all
    from flexflight.io.aircraft_file import save_aircraft
    from flexflight.io.composition_file import load_composition

    spec = load_composition(composition)
    error_console.print(f"composing {spec.name}: {len(spec.structure.mass_cases)} mass cases")
    aircraft = compose_all(spec)
    written = []
    for case, ac in aircraft.items():
        path = out / f"{ac.name}.yaml"
        save_aircraft(ac, path)
        written.append(
            {
                "mass_case": case,
                "file": str(path),
                "mass": ac.mass_case(case).mass,
                "modes": len(ac.mode_names),
                "first_frequency": ac.elastic.modes[0].frequency if ac.elastic else None,
            }
        )
    if as_json:
        emit({"aircraft": written})
        return
    for entry in written:
        console.print(
            f"wrote {entry['file']}: {entry['mass']:.0f} kg, {entry['modes']} elastic modes"
        )
