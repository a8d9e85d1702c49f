"""The main job: two flexible aircraft from trim to modes, responses and figures.

``python -m flexflight.workflows.demo --out DIR`` trims and linearizes the Waszak–Schmidt
generic elastic aircraft (seed 001, case study 1) and the mAEWing1 "Geri"
flying wing (seed 003) with their elastic modes off (rigid), quasi-static and
dynamic; prints each model's eigenvalues; simulates a ±1 deg pitch-control
doublet; and writes into DIR

- ``<ac>_pitch_response.{png,svg}``: seed 001 Fig. 1 analogue, pitch rate and
  load factor at a station, rigid vs quasi-static vs dynamic;
- ``<ac>_pitch_bode.{png,svg}``: seed 001 Fig. 2 analogue, q / pitch control
  from 0.1 to 100 rad/s;
- ``<ac>_eigenvalues.{png,svg}`` and ``<ac>_eigenvalues_zoom.{png,svg}``:
  s-plane maps (all modes; rigid-body range);
- ``<ac>_<model>.nc``: the time histories (netCDF);
- ``summary.md``: the files and the eigenvalue tables.
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from flexflight import catalog
from flexflight.analysis import modes
from flexflight.analysis.response.frequency import frequency_responses
from flexflight.assembly.options import ModeSelection
from flexflight.assembly.system import build_system
from flexflight.io.results import atomic_write
from flexflight.linearize import LinearModel, linearize
from flexflight.report.plots import bode, eigenvalue_map, save_figure, time_histories
from flexflight.simulate import TimeHistory, simulate
from flexflight.simulate.inputs import doublet
from flexflight.trim import TrimCondition, TrimPoint, trim

MODELS: dict[str, ModeSelection] = {
    "rigid": ModeSelection.rigid(),
    "quasi-static": ModeSelection.quasi_static(),
    "dynamic": ModeSelection.dynamic(),
}
"""The three elastic-mode treatments compared, by label."""

BODE_FREQUENCIES = np.logspace(-1.0, 2.0, 601)
"""Frequency grid of the Bode diagrams [rad/s]."""

ZERO_EIGENVALUE = 1e-6
"""Eigenvalues with |λ| below this [1/s] are counted as zero (heading, position ...)."""


@dataclass(frozen=True)
class DemoCase:
    """One aircraft of the demo and how it is exercised.

    Parameters
    ----------
    aircraft
        Catalog name.
    label
        Name in titles and tables.
    prefix
        File-name prefix.
    speed, altitude
        Level-flight trim condition [m/s], [m].
    pitch_input
        Input name of the pitch control.
    station
        Station whose load factor ``nz_<station>`` is plotted.
    amplitude, start, width
        Doublet amplitude [rad], start [s] and half-width [s].
    duration
        Simulated time [s].
    zoom
        Natural-frequency limit of the zoomed eigenvalue map [rad/s].
    """

    aircraft: str
    label: str
    prefix: str
    speed: float
    altitude: float
    pitch_input: str
    station: str
    amplitude: float
    start: float
    width: float
    duration: float
    zoom: float

    @property
    def condition(self) -> str:
        """Flight condition in words."""
        return f"{self.speed:g} m/s, {self.altitude:g} m"


CASES = (
    DemoCase(
        aircraft="waszak-schmidt",
        label="Waszak–Schmidt",
        prefix="ws",
        speed=200.6,
        altitude=1524.0,
        pitch_input="elevator",
        station="pilot",
        amplitude=np.radians(1.0),
        start=1.0,
        width=1.0,
        duration=10.0,
        zoom=4.0,
    ),
    DemoCase(
        aircraft="mAEWing1",
        label="Geri (mAEWing1)",
        prefix="geri",
        speed=23.0,
        altitude=305.0,
        pitch_input="midboard",
        station="acc_cb_fwd",
        amplitude=np.radians(1.0),
        start=1.0,
        width=1.0,
        duration=5.0,
        zoom=25.0,
    ),
)
"""The aircraft of the demo (seed 001 case study 1; seed 003)."""


@dataclass(frozen=True)
class CaseResult:
    """Everything the demo computed for one aircraft.

    Parameters
    ----------
    case
        The case.
    trims, models, histories
        Trim point, linear model and doublet response by model label.
    files
        Files written, in order.
    """

    case: DemoCase
    trims: dict[str, TrimPoint]
    models: dict[str, LinearModel]
    histories: dict[str, TimeHistory]
    files: list[Path]


def eigenvalue_table(model: LinearModel) -> str:
    """Labelled eigenvalue table: one row per real eigenvalue or conjugate pair.

    Parameters
    ----------
    model
        Linear model.

    Returns
    -------
    str
        Rows of mode label, eigenvalue [1/s], natural frequency ω_n [rad/s] and
        damping ratio ζ [-], by increasing ω_n; eigenvalues with
        |λ| < ``ZERO_EIGENVALUE`` are counted in a last line.
    """
    result = modes(model)
    kept = [m for m in result.modes if m.frequency >= ZERO_EIGENVALUE]
    zero = sum(1 if m.eigenvalue.imag == 0 else 2 for m in result.modes) - sum(
        1 if m.eigenvalue.imag == 0 else 2 for m in kept
    )
    lines = [f"{'mode':<18}{'eigenvalue [1/s]':>24}  {'ω_n [rad/s]':>11}  {'ζ [-]':>7}"]
    for mode in kept:
        value = mode.eigenvalue
        text = f"{value.real:.4g} ± {value.imag:.4g}j" if value.imag > 0 else f"{value.real:.4g}"
        lines.append(f"{mode.label:<18}{text:>24}  {mode.frequency:11.4g}  {mode.damping:7.3f}")
    lines.append(f"{'':<18}{'':>24}  plus {zero} eigenvalues at 0")
    return "\n".join(lines)


def run_case(case: DemoCase, out: Path) -> CaseResult:
    """Trim, linearize, simulate and plot one aircraft with the three mode treatments.

    Parameters
    ----------
    case
        The aircraft and its doublet.
    out
        Output folder.

    Returns
    -------
    CaseResult
        The results and the files written.
    """
    aircraft = catalog.load(case.aircraft)
    condition = TrimCondition.level(case.speed, case.altitude)
    trims: dict[str, TrimPoint] = {}
    models: dict[str, LinearModel] = {}
    histories: dict[str, TimeHistory] = {}
    files: list[Path] = []
    for label, selection in MODELS.items():
        system = build_system(aircraft, modes=selection)
        trims[label] = trim(system, condition)
        models[label] = linearize(system, trims[label])
        histories[label] = simulate(
            system,
            trims[label],
            case.duration,
            {case.pitch_input: lambda t: doublet(t, case.amplitude, case.start, case.width)},
        )
        path = out / f"{case.prefix}_{label.replace('-', '_')}.nc"
        files.append(histories[label].save(path))
        print(f"{case.label} {label}: trimmed, linearized, simulated -> {path.name}", flush=True)
        print(eigenvalue_table(models[label]), flush=True)
    where = f"{case.label}, level flight at {case.condition}"
    figures = {
        "pitch_response": time_histories(
            histories,
            ["q", f"nz_{case.station}", case.pitch_input],
            title=f"{where}: ±1 deg {case.pitch_input} doublet",
        ),
        "pitch_bode": bode(
            frequency_responses(models, case.pitch_input, ["q"], BODE_FREQUENCIES),
            "q",
            title=f"{where}: pitch rate q / {case.pitch_input}",
        ),
        "eigenvalues": eigenvalue_map(models, title=f"{where}: eigenvalues"),
        "eigenvalues_zoom": eigenvalue_map(
            models,
            title=f"{where}: eigenvalues with ω_n ≤ {case.zoom:g} rad/s",
            frequency_limit=case.zoom,
        ),
    }
    for name, figure in figures.items():
        files.extend(save_figure(figure, out / f"{case.prefix}_{name}"))
    print(f"{case.label}: figures written", flush=True)
    return CaseResult(case, trims, models, histories, files)


def summary(results: Sequence[CaseResult], out: Path) -> str:
    """The text of ``summary.md``: conditions, trims, eigenvalue tables and files."""
    lines = ["# flexflight demo", ""]
    for result in results:
        case = result.case
        lines += [f"## {case.label} — level flight at {case.condition}", ""]
        lines += [
            f"±{np.degrees(case.amplitude):g} deg `{case.pitch_input}` doublet, "
            f"{case.width:g} s each side from t = {case.start:g} s, {case.duration:g} s "
            f"simulated; load factor at station `{case.station}`.",
            "",
        ]
        for label, model in result.models.items():
            variables = ", ".join(
                f"{k} = {v:.4g}" for k, v in result.trims[label].variables.items()
            )
            lines += [
                f"### {label} ({len(model.states)} states)",
                "",
                f"Trim [rad, throttle 0–1, η -]: {variables}",
                "",
            ]
            lines += ["```", eigenvalue_table(model), "```", ""]
        lines += ["Files:", ""]
        lines += [f"- `{path.relative_to(out)}`" for path in result.files]
        lines.append("")
    return "\n".join(lines)


def main(argv: Sequence[str] | None = None) -> int:
    """Run the demo.

    Parameters
    ----------
    argv
        Command-line arguments (``--out DIR``); ``None`` reads ``sys.argv``.

    Returns
    -------
    int
        Exit status (0).
    """
    parser = argparse.ArgumentParser(
        prog="python -m flexflight.workflows.demo",
        description="Two flexible aircraft from trim to modes, responses and figures.",
    )
    parser.add_argument("--out", type=Path, required=True, help="output folder (created)")
    args = parser.parse_args(argv)
    out: Path = args.out
    out.mkdir(parents=True, exist_ok=True)
    started = time.perf_counter()
    results = [run_case(case, out) for case in CASES]
    text = summary(results, out)

    def write(tmp: Path) -> None:
        tmp.write_text(text, encoding="utf-8")

    path = atomic_write(out / "summary.md", write)
    print(f"wrote {path} ({time.perf_counter() - started:.1f} s)", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
