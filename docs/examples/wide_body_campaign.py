"""Seed 002's simulated wide-body campaign: truth, maneuvers, responses, window study.

Run: ``.venv/bin/python docs/examples/wide_body_campaign.py``; figures go to docs/figures/.
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from flexflight.identify.frequency_domain.frequency_response import estimate_frequency_response
from flexflight.identify.frequency_domain.transfer_function import fit_transfer_function
from flexflight.report.canvas import stacked_axes
from flexflight.report.plots import save_figure
from flexflight.report.window_study_plots import (
    SEED002_TABLE3,
    response_versus_truth,
    window_study_figure,
)
from flexflight.studies.seed002.campaign import (
    concatenated,
    exact_response,
    fitted_mode,
    fly_campaign,
    window_study,
)
from flexflight.studies.seed002.lateral_model import (
    seed002_campaign,
    seed002_maneuvers,
    wide_body_lateral,
)

FIGURES = Path(__file__).resolve().parents[1] / "figures"
FIT_RANGE = (0.4, 4.0)
PEDAL = [m.name for m in seed002_maneuvers() if "pedal_sweep" in m.name or "rudder_sweep" in m.name]
ROLL = [
    m.name
    for m in seed002_maneuvers()
    if "wheel_sweep" in m.name or "aileron_sweep" in m.name or "flaperon_sweep" in m.name
]


def main() -> None:
    clock = time.perf_counter()
    truth, modes = wide_body_lateral()
    print(f"truth model: {time.perf_counter() - clock:.2f} s")
    print(
        f"N_r scale k = {modes.yaw_damping_scale:.4f}, alpha0 = {np.degrees(modes.alpha):.2f} deg"
    )
    for row in modes.table():
        print(" | ".join(row))
    print(f"11/(zeta omega) = {modes.window_rule:.2f} s")

    clock = time.perf_counter()
    data = fly_campaign(truth, seed002_campaign(modes), seed=1)
    print(
        f"campaign (18 maneuvers, {data.times[-1]:.0f} s at 20 Hz): "
        f"{time.perf_counter() - clock:.2f} s"
    )
    for m in data.maneuvers:
        print(f"  {m.name:28s} {m.start:7.1f} - {m.end:7.1f} s")

    # time histories of three maneuvers
    for name, channels in (
        ("manual_pedal_sweep_1", ("pedal", "rudder", "beta", "r", "ay")),
        ("automated_aileron_sweep_1", ("aileron_command", "aileron", "p", "daz_wt")),
        ("manual_wheel_doublet_1", ("wheel", "aileron", "p", "phi", "beta")),
    ):
        segment = data.maneuver(name)
        keep = (data.times >= segment.start) & (data.times <= segment.end)
        fig, axes = stacked_axes(len(channels), 1.4, 8.0)
        for ax, channel in zip(axes, channels, strict=True):
            ax.plot(data.times[keep] - segment.start, data.channel(channel)[keep], linewidth=0.7)
            ax.set_ylabel(f"{channel}\n[{data.units[channel]}]", fontsize=8)
            ax.grid(True, alpha=0.3)
        axes[-1].set_xlabel("time [s]")
        axes[0].set_title(name)
        save_figure(fig, FIGURES / f"wide_body_{name}")

    # frequency responses of the campaign against the truth
    clock = time.perf_counter()
    omega = np.geomspace(0.2, 40.0, 300)
    roll = concatenated(data, ROLL)
    pedal = concatenated(data, PEDAL)
    roll_frf = estimate_frequency_response(
        roll.times,
        {n: roll.channel(n) for n in ("aileron", "flaperon", "rudder")},
        {n: roll.channel(n) for n in ("p", "daz_wt")},
        omega,
        [20.0, 40.0, 80.0, 140.0],
    )
    pedal_frf = estimate_frequency_response(
        pedal.times,
        {n: pedal.channel(n) for n in ("aileron", "rudder")},
        {n: pedal.channel(n) for n in ("beta", "day_fs")},
        omega,
        [20.0, 40.0, 80.0, 140.0],
    )
    print(f"composite frequency responses: {time.perf_counter() - clock:.2f} s")
    exact = exact_response(truth, omega, ["aileron", "rudder"], ["p", "daz_wt", "beta", "day_fs"])
    fig = response_versus_truth(
        roll_frf, exact, [("p", "aileron"), ("daz_wt", "aileron")], title="roll-surface sweeps"
    )
    save_figure(fig, FIGURES / "wide_body_roll_responses")
    fig = response_versus_truth(
        pedal_frf, exact, [("beta", "rudder"), ("day_fs", "rudder")], title="pedal/rudder sweeps"
    )
    save_figure(fig, FIGURES / "wide_body_rudder_responses")

    # the window study
    clock = time.perf_counter()
    seeds = (1, 2, 3)
    spec = seed002_campaign(modes, maneuvers=PEDAL)
    records = [concatenated(fly_campaign(truth, spec, seed), PEDAL) for seed in seeds]
    exact_fit = fit_transfer_function(
        exact_response(truth, np.geomspace(*FIT_RANGE, 120), ["rudder"], ["beta"]),
        "beta",
        "rudder",
        1,
        2,
        FIT_RANGE,
    )
    reference = fitted_mode(exact_fit)
    windows = [50.0 + 10.0 * k for k in range(10)]
    rows = window_study(
        records, ["aileron", "rudder"], "beta", "rudder", windows, FIT_RANGE, truth_mode=reference
    )
    print(
        f"window study ({len(seeds)} realizations x {len(windows)} windows): "
        f"{time.perf_counter() - clock:.2f} s"
    )
    print(
        f"eq. 1 fit to the exact response: zeta = {reference[0]:.4f}, omega = {reference[1]:.4f}"
        f" (eigenvalue: {modes.zeta_dr:.4f}, {modes.omega_dr:.4f})"
    )
    print("T_win | zeta % | omega % | seed 002 zeta % | omega % | zeta vs exact fit % | omega %")
    for row, (_, paper_z, paper_w) in zip(rows, SEED002_TABLE3, strict=True):
        print(
            f"{row.window:5.0f} | {row.damping_vs_longest:+6.1f} | {row.frequency_vs_longest:+6.2f}"
            f" | {paper_z:+6.1f} | {paper_w:+6.2f} | {row.damping_vs_truth:+6.1f}"
            f" | {row.frequency_vs_truth:+6.2f}"
        )
    fig = window_study_figure(
        rows, modes.window_rule, title="Dutch roll from β/δ_rud vs FFT window"
    )
    save_figure(fig, FIGURES / "wide_body_window_study")


if __name__ == "__main__":
    main()
