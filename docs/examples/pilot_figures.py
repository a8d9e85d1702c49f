"""Figures and numbers of docs/pilot-models.md, docs/tracking-task.md and
docs/biodynamic-coupling.md.

Run from the repository root: ``.venv/bin/python docs/examples/pilot_figures.py``.
The aircraft is the synthetic test aircraft of ``tests/conftest.py`` (antisymmetric
mode asym1 at 18 rad/s in vacuo that moves the cockpit sideways), at 80 m/s and
1000 m. Writes PNG and SVG files into docs/figures/ and prints the numbers quoted
on the pages.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from flexflight.analysis.pilot.biodynamics import FeedthroughModel, elastic_poles, screen_coupling
from flexflight.analysis.pilot.coupling_detector import detect_coupling
from flexflight.analysis.pilot.models import AttitudeLoop, crossover_frequency, open_loop
from flexflight.assembly.options import ModeSelection
from flexflight.assembly.system import build_system
from flexflight.linearize import linearize
from flexflight.report.canvas import new_figure
from flexflight.report.pilot_plots import (
    acceleration_psd,
    coupling_locus_chart,
    detector_segments,
    stick_psd,
    tracking_histories,
)
from flexflight.report.plots import save_figure
from flexflight.studies.seed000.tracking_task import compare, pilot_for
from flexflight.trim import TrimCondition, trim

ROOT = Path(__file__).parents[2]
FIGURES = ROOT / "docs" / "figures"
sys.path.insert(0, str(ROOT / "tests"))
from conftest import synthetic_aircraft  # noqa: E402

SELECTIONS = {
    "rigid": ModeSelection.rigid(),
    "quasi-static": ModeSelection.quasi_static(),
    "flexible": ModeSelection.dynamic(),
    "extended flexible": ModeSelection(frequency_scale=0.5),
}


def models() -> dict:
    found = {}
    for label, selection in SELECTIONS.items():
        system = build_system(synthetic_aircraft(), modes=selection)
        found[label] = linearize(
            system, trim(system, TrimCondition.level(80.0, 1000.0)), check=False
        )
    return found


def pilot_figure(model) -> None:
    """|Yp Yc| and phase of the three pilot models on θ/δe, crossover 1.5 rad/s."""
    w = np.geomspace(0.1, 30.0, 400)
    fig = new_figure(7.0, 4.5)
    top, bottom = fig.subplots(2, 1, sharex=True)
    for kind in ("crossover", "precision", "structural"):
        pilot = pilot_for(kind, model, "elevator", "theta", 1.5, 0.25)
        loop = open_loop(pilot, model, "elevator", "theta", w)
        top.semilogx(w, 20 * np.log10(np.abs(loop)), label=kind)
        bottom.semilogx(w, np.degrees(np.unwrap(np.angle(loop))), label=kind)
        wc = crossover_frequency(pilot, model, "elevator", "theta", w)
        print(f"{kind:10s} parameters {pilot.parameters} crossover {wc:.3f} rad/s")
    top.axhline(0.0, color="k", lw=0.8)
    top.set_ylabel("|Yp Yc| [dB]")
    bottom.set_ylabel("phase [deg]")
    bottom.set_xlabel("ω [rad/s]")
    top.legend(fontsize=8)
    save_figure(fig, FIGURES / "pilot_open_loops")


def main() -> None:
    linear = models()
    pilot_figure(linear["flexible"])
    runs = compare(linear, remnant=0.002)
    print("tracking metrics (precision pilot, crossover 1.5/2.0 rad/s, remnant 0.002 rad):")
    for label, run in runs.items():
        print(f"  {label:18s}", {k: round(v, 4) for k, v in run.metrics().items()})
    save_figure(tracking_histories(runs), FIGURES / "tracking_histories")
    save_figure(acceleration_psd(runs), FIGURES / "tracking_seat_psd")
    save_figure(stick_psd(runs), FIGURES / "tracking_stick_psd")

    flexible = linear["flexible"]
    loops = [
        AttitudeLoop("theta", "elevator", runs["flexible"].pilots["theta"]),
        AttitudeLoop("phi", "aileron", runs["flexible"].pilots["phi"]),
    ]
    gains = np.linspace(0.0, 0.1, 101)
    loci, labels = [], []
    for label in ("quasi-static", "flexible"):
        for locus in screen_coupling(linear[label], loops, FeedthroughModel(), gains):
            loci.append(locus)
            labels.append(f"{label} P={locus.polarity:+.0f}")
            for mode in locus.elastic:
                print(
                    f"  {labels[-1]:22s} {mode}: ζ=0.02 at K_b={locus.onset(mode):.4f}, "
                    f"unstable at {locus.instability(mode):.4f} rad/(m/s²)"
                )
            print(f"  {labels[-1]:22s} least ζ above 6 rad/s: {locus.least_damped(6.0).min():.3f}")
    save_figure(coupling_locus_chart(loci, labels), FIGURES / "coupling_locus")

    frequency = abs(elastic_poles(flexible)["asym1"]) / (2 * np.pi)
    print(f"asym1 closed-loop-free frequency {frequency:.2f} Hz")
    for label in ("quasi-static", "flexible"):
        run = compare(
            {label: linear[label]},
            feedthrough=[FeedthroughModel(gain=0.03, polarity=-1.0)],
            remnant=0.005,
        )[label]
        stick, seat = run.signals["aileron_stick"], run.signals["ay_seat"]
        result = detect_coupling(stick, seat, run.sample_rate, elastic_frequencies=[frequency])
        print(f"detector on {label}: flagged {result.flagged_segments}")
        for segment in result.segments:
            print("   ", segment.reason)
        name = "detector_flexible" if label == "flexible" else "detector_quasi_static"
        save_figure(detector_segments(result, stick, seat, run.sample_rate), FIGURES / name)


if __name__ == "__main__":
    main()
