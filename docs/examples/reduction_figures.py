"""Figures and tables of docs/reduction.md, docs/frequency.md and docs/root-locus.md.

Run from the repository root: ``.venv/bin/python docs/examples/reduction_figures.py``.
Writes PNG and SVG files into docs/figures/ and prints the Markdown tables
and numbers quoted on the pages.
"""

from __future__ import annotations

import time
from pathlib import Path

import control
import numpy as np

from flexflight import catalog
from flexflight.analysis.response.frequency import (
    factorize,
    frequency_response,
    frequency_responses,
)
from flexflight.analysis.response.reduction import (
    compare,
    derivative_table,
    residualize,
    step_response,
    truncate,
)
from flexflight.analysis.stability.modes import modes
from flexflight.analysis.stability.root_locus import root_locus
from flexflight.assembly.options import ModeSelection
from flexflight.assembly.system import build_system
from flexflight.linearize import LinearModel, linearize
from flexflight.report.frequency_plots import bode_overlay, root_locus_figure, step_comparison
from flexflight.report.plots import save_figure
from flexflight.trim import TrimCondition, trim

FIGURES = Path(__file__).parents[1] / "figures"
CASES = {
    # name: (catalog name, speed [m/s], altitude [m], input, outputs, step duration [s])
    "ws": ("waszak-schmidt", 200.6, 1524.0, "elevator", ["q", "nz_pilot"], 10.0),
    "geri": ("mAEWing1", 23.0, 304.8, "midboard", ["q", "nz_iru"], 1.0),
}


def model(name: str, selection: ModeSelection, speed: float, altitude: float) -> LinearModel:
    system = build_system(catalog.load(name), modes=selection)
    return linearize(system, trim(system, TrimCondition.level(speed, altitude)))


def reduction() -> None:
    print("## reduction")
    for key, (name, speed, altitude, surface, outputs, duration) in CASES.items():
        full = model(name, ModeSelection.dynamic(), speed, altitude)
        rigid = model(name, ModeSelection.rigid(), speed, altitude)
        every = [s.removeprefix("eta_dot_") for s in full.states.names if s.startswith("eta_dot_")]
        models = {
            "rigid": rigid,
            "residualized": residualize(full, every),
            "truncated": truncate(full, every),
            "full order": full,
        }
        title = f"{name}, {speed:g} m/s, {altitude:g} m"
        print(f"\n### {name}\n")
        print(derivative_table(models, [surface]).to_markdown())
        band = np.logspace(-1.0, np.log10(5.0 if key == "ws" else 20.0), 200)
        times = np.linspace(0.0, duration, 501)
        print("\n| model | output | max dB | rms dB | max phase deg | DC gain err | step rms |")
        print("|---|---|---:|---:|---:|---:|---:|")
        for label in ("rigid", "residualized", "truncated"):
            for output in outputs:
                c = compare(full, models[label], surface, output, band, times)
                print(
                    f"| {label} | {output} | {c.max_magnitude_error_db:.3f} | "
                    f"{c.rms_magnitude_error_db:.3f} | {c.max_phase_error_deg:.2f} | "
                    f"{c.dc_gain_error:+.2%} | {c.step_rms_error:.2%} |"
                )
        print(f"band {band[0]:g}-{band[-1]:g} rad/s, steps over {duration:g} s")
        steps = {
            label: step_response(m, surface, outputs, times=times, amplitude=-1.0)
            for label, m in models.items()
            if label != "truncated"
        }
        save_figure(
            step_comparison(steps, outputs, title=f"{title}: step of −1 rad {surface}"),
            FIGURES / f"{key}_reduction_step",
        )
        save_figure(
            bode_overlay(
                frequency_responses(models, surface, outputs, np.logspace(-1.0, 2.5, 400)),
                outputs,
                title=title,
                band=(band[0], band[-1]),
            ),
            FIGURES / f"{key}_reduction_bode",
        )


def frequency() -> None:
    print("\n## frequency")
    for key, (name, speed, altitude, surface, outputs, _) in CASES.items():
        full = model(name, ModeSelection.dynamic(), speed, altitude)
        models = {
            "rigid": model(name, ModeSelection.rigid(), speed, altitude),
            "quasi-static": model(name, ModeSelection.quasi_static(), speed, altitude),
            "dynamic": full,
        }
        save_figure(
            bode_overlay(
                frequency_responses(models, surface, outputs, np.logspace(-1.0, 2.7, 500)),
                outputs,
                title=f"{name}, {speed:g} m/s, {altitude:g} m",
            ),
            FIGURES / f"{key}_bode_overlay",
        )
        for label, m in models.items():
            for output in outputs:
                print(f"{key} {label:12s} {output}/{surface} = {factorize(m, surface, output)}")
    # kernel timings on Geri (24 states, 157 outputs, 12 inputs)
    geri = model("mAEWing1", ModeSelection.dynamic(), 23.0, 304.8)
    deflated = geri.select(states=[s for s in geri.states.names if s not in ("psi", "x_n", "y_e")])
    for label, m, inputs, outputs in (
        ("full, all pairs", geri, None, None),
        ("full, 1×2", geri, "midboard", ["q", "nz_iru"]),
        ("no psi/x/y, all pairs", deflated, None, None),
        ("no psi/x/y, 1×2", deflated, "midboard", ["q", "nz_iru"]),
    ):
        for n in (400, 5000):
            grid = np.logspace(-1, 3, n)
            best = min(
                _timed(
                    lambda m=m, g=grid, i=inputs, o=outputs: frequency_response(
                        m, i, o, frequencies=g
                    )
                )
                for _ in range(5)
            )
            method = frequency_response(m, inputs, outputs, frequencies=grid).method
            sub = m if inputs is None else m.select(inputs=[inputs], outputs=outputs)

            ss = sub.to_control()
            reference = min(
                _timed(lambda s=ss, g=grid: control.frequency_response(s, g)) for _ in range(3)
            )
            print(
                f"| {label} | {n} | {method} | {best * 1e3:.2f} ms | "
                f"{reference * 1e3:.2f} ms | {reference / best:.1f} |"
            )


def _timed(call: object) -> float:
    start = time.perf_counter()
    call()  # type: ignore[operator]
    return time.perf_counter() - start


def locus() -> None:
    print("\n## root locus")
    geri = model("mAEWing1", ModeSelection.dynamic(), 23.0, 304.8)
    labelled = modes(geri)
    gains = np.linspace(0.0, 2.0, 401)
    for output, surface, label in (
        ("p", "bodyflap_asym", "elastic mode2"),
        ("p", "outboard_asym", "elastic mode2"),
        ("p_iru", "outboard_asym", "elastic mode4"),
        ("p_iru", "bodyflap_asym", "elastic mode2"),
    ):
        rl = root_locus(geri, output, surface, gains)
        branch = rl.branch_from(labelled.by_label(label).eigenvalue)
        path = rl.branches[:, branch]
        zeta = -path.real / np.abs(path)
        roll = rl.branches[:, rl.branch_from(labelled.by_label("roll").eigenvalue)]
        at = [0, 100, 200, 400]
        print(
            f"| {output} → {surface} | {label} | "
            + " | ".join(f"{zeta[i]:.4f}" for i in at)
            + f" | {roll[0].real:.2f} → {roll[-1].real:.2f} | "
            + (
                ", ".join(f"k={c.gain:.4f} at {c.frequency:.2f} rad/s" for c in rl.crossings())
                or "none"
            )
            + " |"
        )
        if (output, surface) in (("p", "bodyflap_asym"), ("p_iru", "outboard_asym")):
            omega = abs(labelled.by_label(label).eigenvalue)
            save_figure(
                root_locus_figure(
                    rl,
                    title=f"mAEWing1, 23 m/s: u = −k·{output} → {surface}",
                    marked_gains=(0.5, 1.0, 1.5, 2.0),
                    view=(-40.0, 10.0, -2.0, 1.25 * omega),
                ),
                FIGURES / f"geri_root_locus_{output}_{surface}",
            )


if __name__ == "__main__":
    reduction()
    frequency()
    locus()
