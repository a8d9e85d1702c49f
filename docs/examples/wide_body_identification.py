"""Figures and tables of docs/wide-body-campaign.md, "State-space identification (seed 002 §IV)".

The simulated campaign (seed 002's test matrix without the manual wheel sweeps, light
turbulence, sensor noise, campaign seed 1) is identified with
:func:`~flexflight.studies.seed002.identification.identify_wide_body` (two passes) and
drawn as seed 002 draws its results: the frequency-response fits for the aileron and rudder
columns (Figs 8–9), the Cramér–Rao/insensitivity chart, the time-domain verification on a
wheel and a pedal doublet (Figs 10–11) and on the automated wheel and rudder sweeps
(Figs 12–13), and the root locus of p/δ_ail with roll-rate feedback (Fig. 14).

Run ``OPENBLAS_NUM_THREADS=1 python docs/examples/wide_body_identification.py``; it writes
docs/figures/wide_body_* (PNG+SVG) and prints the tables of the page.
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from flexflight.analysis.stability.root_locus import root_locus
from flexflight.report.frequency_plots import root_locus_figure
from flexflight.report.identification_plots import (
    cramer_rao_chart,
    frequency_response_fit,
    verification_figure,
)
from flexflight.report.plots import save_figure
from flexflight.studies.seed002.campaign import fly_campaign
from flexflight.studies.seed002.identification import (
    SURFACES,
    WideBodyIdentification,
    identify_wide_body,
    modal_table,
)
from flexflight.studies.seed002.lateral_model import (
    seed002_campaign,
    seed002_maneuvers,
    wide_body_lateral,
)

FIGURES = Path(__file__).resolve().parents[1] / "figures"
FLOWN = [m.name for m in seed002_maneuvers() if not m.name.startswith("manual_wheel_sweep")]
UNITS = {
    "beta": "rad",
    "p": "rad/s",
    "r": "rad/s",
    "phi": "rad",
    "ay": "m/s²",
    "daz_wt": "m/s²",
    "day_fs": "m/s²",
}


def tables(result: WideBodyIdentification) -> None:
    """The pairs, the reduction history and the Table 4 analogue (both passes)."""
    _, modes = wide_body_lateral()
    print("\n| pair | range [rad/s] | J_l |\n|---|---|---|")
    for p in result.fit.pairs:
        low, high = result.frequency_ranges[(p.output, p.input)]
        print(f"| {p.output}/δ_{p.input[:3]} | {low:.2f}–{high:.1f} | {p.cost:.0f} |")
    print(f"\nJ_ave = {result.fit.average_cost:.1f}")
    for k, run in enumerate(result.passes, start=1):
        history = run.reduction
        print(
            f"\npass {k}: {len(history.fits[0].parameter_names)} → "
            f"{len(history.final.parameter_names)} parameters, dropped {', '.join(history.dropped)}"
            f"; J_ave {history.fits[0].average_cost:.1f} → {history.final.average_cost:.1f}; "
            f"{history.reason}"
        )
    print("\n| figure | truth | pass 1 | pass 2 | CR (pass 2) | error (pass 2) |")
    print("|---|---|---|---|---|---|")
    first = modal_table(result.passes[0].reduction.final, modes)
    for before, after in zip(first, result.modes, strict=True):
        print(
            f"| {after.name} [{after.unit}] | {after.truth:.4g} | {before.identified:.4g} "
            f"| {after.identified:.4g} | {after.cramer_rao:.2g} | {after.error_percent:+.1f} % "
            f"({after.error_in_bounds:.1f} CR) |"
        )
    for name, verification in (("doublets", result.doublets), ("sweeps", result.sweeps)):
        print(
            f"\n{name}: J_rms {verification.total_cost_rms:.2f}, TIC "
            + ", ".join(
                f"{n} {t:.2f}"
                for n, t in zip(verification.output_names, verification.theil, strict=True)
            )
        )


def figures(result: WideBodyIdentification) -> None:
    """The PNG+SVG files of the page."""
    fit, frf = result.fit, result.frequency_response
    fitted = [(p.output, p.input) for p in fit.pairs]
    for surface, label in (("aileron", "aileron"), ("rudder", "rudder")):
        pairs = [pair for pair in fitted if pair[1] == surface]
        fig = frequency_response_fit(
            frf,
            fit,
            title=f"Wide-body campaign (seed 002 Fig. {8 if surface == 'aileron' else 9}): "
            f"{label} input, identified model vs flight-data responses",
            pairs=pairs,
        )
        save_figure(fig, FIGURES / f"wide_body_fit_{surface}")
    save_figure(
        cramer_rao_chart(fit, title="Wide-body campaign: reduced model, CR and insensitivity"),
        FIGURES / "wide_body_cramer_rao",
    )
    for verification, record, figure in (
        (result.doublets, "manual_wheel_doublet_1", "Fig. 10"),
        (result.doublets, "manual_pedal_doublet_1", "Fig. 11"),
        (result.sweeps, "automated_wheel_sweep_1", "Fig. 12"),
        (result.sweeps, "automated_rudder_sweep_1", "Fig. 13"),
    ):
        fig = verification_figure(
            verification,
            title=f"Wide-body campaign (seed 002 {figure})",
            record=record,
            units=UNITS,
        )
        save_figure(fig, FIGURES / f"wide_body_verification_{record.rsplit('_', 1)[0]}")
    model = fit.structure.linear_model()
    roll_control = fit.structure.parameter("L_ail").value
    # root_locus closes u = −k y; k L_ail > 0 damps the roll (ṗ = L_p p − k L_ail p)
    gains = np.sign(roll_control) * np.linspace(0.0, 3.0, 601)
    locus = root_locus(model, "p", "aileron", gains)
    fig = root_locus_figure(
        locus,
        title="Wide-body campaign (seed 002 Fig. 14): identified p/δ_ail, roll-rate feedback "
        "δ_ail = −k p",
        marked_gains=[float(g) for g in gains[[0, 200, 400, 600]]],
        view=(-3.0, 0.5, -1.0, 9.0),
    )
    save_figure(fig, FIGURES / "wide_body_root_locus")
    omega, damping = result.mode("omega_wb").identified, result.mode("zeta_wb").identified
    pole = complex(-damping * omega, omega * np.sqrt(1.0 - damping**2))
    wing = locus.branches[:, locus.branch_from(pole)]
    zeta = -wing.real / np.abs(wing)
    print(
        "\nwing-bending pole under roll-rate feedback: ζ "
        + ", ".join(f"k={abs(gains[i]):.1f}: {zeta[i]:.4f}" for i in (0, 100, 200, 400, 600))
    )


def main() -> None:
    truth, modes = wide_body_lateral()
    started = time.perf_counter()
    data = fly_campaign(truth, seed002_campaign(modes, maneuvers=FLOWN), seed=1)
    flown = time.perf_counter()
    result = identify_wide_body(truth, modes, data)
    identified = time.perf_counter()
    print(f"fly {flown - started:.1f} s, identify {identified - flown:.1f} s ({SURFACES})")
    tables(result)
    figures(result)
    print(f"figures {time.perf_counter() - identified:.1f} s")


if __name__ == "__main__":
    main()
