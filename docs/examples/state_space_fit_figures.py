"""Figures and tables of docs/state-space-identification.md: a seed-002-style state-space fit.

A rigid lateral-directional model plus one wing asymmetric bending mode, written as seed 002
(Theodore et al., AIAA 2008, eqs 5–7) writes it, with MADE-UP values for a wide-body transport
(not the paper's, which it does not print). Two sweeps (aileron, then rudder) are simulated
with sensor noise, frequency responses estimated, the structure fitted from a start 30 % off,
reduced, and verified on a held-out doublet.

Run ``python docs/examples/state_space_fit_figures.py``; it writes docs/figures/state_space_*
(PNG+SVG) and docs/figures/state_space_tables.md.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from flexflight.identify.frequency_domain.frequency_response import estimate_frequency_response
from flexflight.identify.frequency_domain.state_space_fit import (
    StructureReduction,
    reduce_structure,
)
from flexflight.identify.structures.linear_structure import LinearStructure, Parameter
from flexflight.identify.structures.parameterized_model import LinearStructureModel, ManeuverRecord
from flexflight.identify.time_domain.verification import Verification, verify
from flexflight.report.identification_plots import (
    cramer_rao_chart,
    frequency_response_fit,
    spectra_figure,
    verification_figure,
)
from flexflight.report.plots import save_figure
from flexflight.simulate.inputs import doublet, log_sweep

FIGURES = Path(__file__).resolve().parents[1] / "figures"
G_OVER_U0 = 9.81 / 150.0  # g cos θ0 / U0 at 150 m/s, level [1/s]

MADE_UP_TRUTH = {
    "Y_b": -0.10, "L_b": -1.00, "L_p": -0.90, "L_r": 0.30,
    "N_b": 0.60, "N_p": -0.05, "N_r": -0.35,
    "L_da": 0.35, "N_da": 0.02, "Y_dr": 0.02, "L_dr": 0.10, "N_dr": -0.40,
    "omega_wb": 6.4, "zeta_wb": 0.03, "mu_wb_p": 0.5, "mu_wb_da": 3.0, "Phi_p1": 0.02,
    "mu_wb_dr": 0.0,
}  # fmt: skip
"""Plausible but invented values [1/s, 1/s², rad/s, -]; μ_wb_dr (rudder → bending) is 0."""


def lateral_with_wing_bending(values: dict[str, float]) -> LinearStructure:
    """Seed 002 eqs 5–7 with the wing bending mode only (η11 = λ̇1, η12 = λ1); Φ_azwt = 1."""
    parameters = (
        *(Parameter(k, v) for k, v in values.items()),
        Parameter("Phi_azwt", 1.0, free=False, description="sets the scale of λ1"),
    )
    return LinearStructure(
        states=("beta", "p", "r", "phi", "eta11", "eta12"),
        inputs=("aileron", "rudder"),
        outputs=("beta", "p", "r", "az_wt"),
        parameters=parameters,
        F={
            ("beta", "beta"): "Y_b",
            ("beta", "r"): -1.0,
            ("beta", "phi"): G_OVER_U0,
            ("p", "beta"): "L_b",
            ("p", "p"): "L_p",
            ("p", "r"): "L_r",
            ("r", "beta"): "N_b",
            ("r", "p"): "N_p",
            ("r", "r"): "N_r",
            ("phi", "p"): 1.0,
            ("eta12", "eta11"): 1.0,
            ("eta11", "p"): "mu_wb_p",
            ("eta11", "eta12"): lambda p: -(p["omega_wb"] ** 2),
            ("eta11", "eta11"): lambda p: -2 * p["zeta_wb"] * p["omega_wb"],
        },
        G={
            ("p", "aileron"): "L_da",
            ("r", "aileron"): "N_da",
            ("beta", "rudder"): "Y_dr",
            ("p", "rudder"): "L_dr",
            ("r", "rudder"): "N_dr",
            ("eta11", "aileron"): "mu_wb_da",
            ("eta11", "rudder"): "mu_wb_dr",
        },
        H0={("beta", "beta"): 1.0, ("p", "p"): 1.0, ("p", "eta11"): "Phi_p1", ("r", "r"): 1.0},
        H1={("az_wt", "eta11"): "Phi_azwt"},
        units={"beta": "rad", "p": "rad/s", "r": "rad/s", "az_wt": "m/s²"},
    )


def simulated_record(
    truth: LinearStructure, times: np.ndarray, inputs: np.ndarray, seed: int, name: str
) -> ManeuverRecord:
    """Outputs with 3 % (of each output's standard deviation) white sensor noise."""
    clean = truth.simulate(None, times, inputs)[0]
    rng = np.random.default_rng(seed)
    noisy = clean + 0.03 * clean.std(axis=0) * rng.standard_normal(clean.shape)
    return ManeuverRecord(name, times, inputs, noisy, truth.inputs, truth.outputs)


def main() -> None:
    """Simulate, estimate, fit, reduce, verify; write the figures and the tables."""
    truth = lateral_with_wing_bending(MADE_UP_TRUTH)
    dt, sweep = 0.04, 150.0
    times = np.arange(0.0, 2 * sweep, dt)
    first = times < sweep
    aileron = np.where(first, log_sweep(times, np.radians(2.0), 0.2, 15.0, 0.0, sweep, 3.0), 0.0)
    rudder = np.where(first, 0.0, log_sweep(times, np.radians(2.0), 0.2, 15.0, sweep, sweep, 3.0))
    sweeps = simulated_record(truth, times, np.column_stack([aileron, rudder]), 1, "sweeps")
    omega = np.geomspace(0.2, 20.0, 120)
    frf = estimate_frequency_response(
        times,
        dict(zip(truth.inputs, sweeps.inputs.T, strict=True)),
        dict(zip(truth.outputs, sweeps.outputs.T, strict=True)),
        omega,
        [30.0, 60.0, 100.0],
        modes=[(0.03, 6.4)],
    )
    ranges = {(y, u): (0.2, 15.0) for y in truth.outputs for u in truth.inputs}
    ranges[("az_wt", "aileron")] = (1.5, 15.0)  # a_wt ∝ ω² is lost in the noise below
    ranges[("az_wt", "rudder")] = (1.5, 15.0)
    start = {k: (v * 1.3 if k != "mu_wb_dr" else 0.5) for k, v in MADE_UP_TRUTH.items()}
    reduction = reduce_structure(
        lateral_with_wing_bending(start),
        frf,
        frequency_ranges=ranges,
        keep=("omega_wb", "zeta_wb"),
    )
    fit = reduction.final

    times_doublet = np.arange(0.0, 40.0, dt)
    doublets = np.column_stack(
        [
            doublet(times_doublet, np.radians(3.0), 2.0, 1.5),
            doublet(times_doublet, np.radians(3.0), 20.0, 2.0),
        ]
    )
    held_out = simulated_record(truth, times_doublet, doublets, 2, "doublets")
    model = LinearStructureModel(fit.structure)
    deg2 = np.degrees(1.0) ** 2
    weights = {"beta": deg2, "p": deg2, "r": deg2, "az_wt": (1 / 0.3048) ** 2}
    verification = verify(model, model.start, [held_out], weights)

    FIGURES.mkdir(exist_ok=True)
    title = "made-up wide-body, lateral + wing bending"
    save_figure(frequency_response_fit(frf, fit, title=title), FIGURES / "state_space_fit_frf")
    save_figure(cramer_rao_chart(fit, title="reduced model"), FIGURES / "state_space_cramer_rao")
    units = {"beta": "rad", "p": "rad/s", "r": "rad/s", "az_wt": "m/s²"}
    save_figure(
        verification_figure(verification, title=title, units=units),
        FIGURES / "state_space_verification",
    )
    save_figure(spectra_figure(frf, title="sweep spectra"), FIGURES / "state_space_spectra")
    (FIGURES / "state_space_tables.md").write_text(
        tables(reduction, verification, start), encoding="utf-8"
    )
    print(fit.guidance())
    print(verification.guidance())


def tables(
    reduction: StructureReduction, verification: Verification, start: dict[str, float]
) -> str:
    """Markdown: parameters of the final fit against the made-up truth, reduction, verification."""
    fit = reduction.final
    lines = [
        "| parameter | made-up truth | start | estimate | CR | CR % | I % |",
        "|---|---|---|---|---|---|---|",
    ]
    for i, name in enumerate(fit.parameter_names):
        lines.append(
            f"| {name} | {MADE_UP_TRUTH[name]:.4g} | {start[name]:.4g} | "
            f"{fit.parameters[i]:.4g} | {fit.cramer_rao[i]:.3g} | "
            f"{fit.cramer_rao_percent[i]:.3g} | {fit.insensitivity_percent[i]:.3g} |"
        )
    lines += ["", "| step | dropped | free parameters | J_ave | drop candidates |"]
    lines.append("|---|---|---|---|---|")
    for row in reduction.table():
        lines.append(
            f"| {row['step']} | {row['dropped'] or '-'} | {row['n_free']} | "
            f"{row['average_cost']:.3g} | {', '.join(row['drop_candidates']) or '-'} |"
        )
    lines += ["", f"Stopped: {reduction.reason}.", "", "| pair | J_l |", "|---|---|"]
    lines += [f"| {p.output}/{p.input} | {p.cost:.3g} |" for p in fit.pairs]
    lines += ["", f"J_ave = {fit.average_cost:.3g}; skipped pairs: {list(fit.skipped_pairs)}."]
    lines += ["", "| output | J_rms | TIC |", "|---|---|---|"]
    lines += [
        f"| {name} | {verification.cost_rms[i]:.3g} | {verification.theil[i]:.3g} |"
        for i, name in enumerate(verification.output_names)
    ]
    lines += [
        "",
        f"Overall J_rms = {verification.total_cost_rms:.3g}, TIC = {verification.total_theil:.3g}.",
    ]
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    main()
