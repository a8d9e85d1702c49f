"""Options and helpers shared by the commands that read flight logs (ident, compat, buildup)."""

from __future__ import annotations

import re
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from flexflight.cli.common import html_report_path
from flexflight.errors import FlexflightError

if TYPE_CHECKING:
    from flexflight.model.flight_data import FlightData, Maneuver
    from flexflight.report.html import Section

LogArg = Annotated[Path, typer.Argument(help="flight log: .csv (column 'time'), .nc or .mat")]
Units = Annotated[
    str | None,
    typer.Option("--units", help="units in the file, e.g. 'beta=deg,p=deg/s' (default SI)"),
]
ManeuverOption = Annotated[
    list[str] | None,
    typer.Option("--maneuver", help="segment NAME=START:END [s]; repeat for several"),
]
Out = Annotated[
    Path | None,
    typer.Option(help="HTML report to write (figures embedded)", callback=html_report_path),
]
PlotStem = Annotated[
    Path | None,
    typer.Option("--plot", help="also write every figure as STEM_<name>.png and .svg"),
]


def names(text: str, option: str) -> list[str]:
    """Comma-separated names; an empty list is an error naming ``option``."""
    found = [n.strip() for n in text.split(",") if n.strip()]
    if not found:
        raise FlexflightError(f"{option}: give at least one name")
    return found


def units(text: str | None) -> dict[str, str]:
    """``CHANNEL=UNIT,…`` → {channel: unit}."""
    if not text:
        return {}
    out = {}
    for item in names(text, "--units"):
        name, sep, unit = item.partition("=")
        if not sep or not name.strip() or not unit.strip():
            raise FlexflightError(f"--units: {item!r} is not CHANNEL=UNIT (e.g. beta=deg)")
        out[name.strip()] = unit.strip()
    return out


def maneuvers(items: Sequence[str]) -> tuple[Maneuver, ...]:
    """``NAME=START:END`` items [s] → maneuvers."""
    from flexflight.model.flight_data import Maneuver

    out = []
    for item in items:
        name, sep, span = item.partition("=")
        start, colon, end = span.partition(":")
        try:
            if not (sep and colon and name.strip()):
                raise ValueError
            out.append(Maneuver(name.strip(), float(start), float(end)))
        except ValueError as error:
            raise FlexflightError(
                f"--maneuver {item!r}: expected NAME=START:END in seconds, start < end"
            ) from error
    return tuple(out)


def read_log(
    log: Path, channels: Sequence[str], file_units: dict[str, str], segments: Sequence[str]
) -> FlightData:
    """The named channels of a log in SI, with the ``--maneuver`` segments attached (without
    them, the maneuvers stored in the file: netCDF logs written by flexflight keep theirs)."""
    from flexflight.io.flight_logs import read_csv, read_mat, read_netcdf
    from flexflight.model.flight_data import FlightData

    channel_map = {n: n for n in dict.fromkeys(channels)}
    unknown = sorted(set(file_units) - set(channel_map))
    if unknown:
        raise FlexflightError(f"--units names channels not read: {unknown}")
    suffix = log.suffix.lower()
    if suffix == ".nc":
        data = read_netcdf(log, channel_map, file_units or None)
    elif suffix == ".mat":
        data = read_mat(log, channel_map, file_units)
    else:
        data = read_csv(log, channel_map, file_units)
    attached = maneuvers(segments) if segments else data.maneuvers
    try:
        return FlightData(data.times, data.channels, data.units, attached, data.metadata)
    except ValueError as error:
        raise FlexflightError(f"{log}: {error}") from error


def save_section_figures(sections: Sequence[Section], stem: Path) -> list[str]:
    """Write every figure of the report sections as ``STEM_<section>_<k>.png/.svg``."""
    from matplotlib.figure import Figure

    from flexflight.report.plots import save_figure

    written: list[str] = []
    for section in sections:
        slug = re.sub(r"[^a-z0-9]+", "_", section.title.lower()).strip("_")
        figures: Sequence[Figure] = section.figures
        for k, figure in enumerate(figures, start=1):
            suffix = f"_{k}" if len(figures) > 1 else ""
            target = stem.with_name(f"{stem.name}_{slug}{suffix}")
            written += [str(p) for p in save_figure(figure, target)]
    return written
