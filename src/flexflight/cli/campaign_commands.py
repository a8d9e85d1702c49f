"""``flexflight campaign``: fly a simulated flight-test campaign with known truth to a log.

``seed002`` flies seed 002's Table 1 test matrix on the 747-class lateral-directional truth
with wing and fuselage bending (docs/wide-body-campaign.md) and writes a netCDF flight log
that keeps its maneuvers, ready for ``flexflight ident``.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Literal

import typer

from flexflight.cli.common import Json, app, console, emit
from flexflight.cli.log_options import names

Campaign = Literal["seed002"]


@app.command()
def campaign(
    name: Annotated[Campaign, typer.Argument(help="campaign: seed002 (wide-body lateral)")],
    out: Annotated[Path, typer.Option(help="flight log to write (.nc)")],
    seed: Annotated[int, typer.Option(help="seed of noise, turbulence and pilot irregularity")] = 1,
    maneuvers: Annotated[
        str | None, typer.Option(help="maneuvers to fly, comma separated (default: Table 1)")
    ] = None,
    turbulence: Annotated[
        Literal["none", "light", "moderate", "severe"], typer.Option(help="Dryden side gust")
    ] = "light",
    as_json: Json = False,
) -> None:
    """Fly a simulated campaign with known truth and write it as a flight log."""
    from flexflight.io.flight_logs import write_netcdf
    from flexflight.studies.seed002.campaign import fly_campaign
    from flexflight.studies.seed002.lateral_model import seed002_campaign, wide_body_lateral

    truth, modes = wide_body_lateral()
    spec = seed002_campaign(
        modes,
        names(maneuvers, "--maneuvers") if maneuvers else None,
        None if turbulence == "none" else turbulence,
    )
    data = fly_campaign(truth, spec, seed=seed)
    write_netcdf(data, out)
    summary = {
        "log": str(out),
        "channels": {name: data.units[name] for name in data.channels},
        "maneuvers": [{"name": m.name, "start": m.start, "end": m.end} for m in data.maneuvers],
        "truth": {
            "parameters": dict(zip(truth.parameter_names, truth.values.tolist(), strict=True))
        },
        "modes": [list(row) for row in modes.table()],
    }
    if as_json:
        emit(summary)
        return
    for mode, damping, frequency in modes.table():
        console.print(f"{mode}: ζ {damping}, {frequency}")
    for m in data.maneuvers:
        console.print(f"{m.name}: {m.start:.1f}–{m.end:.1f} s")
    console.print(f"wrote {out}: {len(data.maneuvers)} maneuvers, {data.times[-1]:.0f} s")
