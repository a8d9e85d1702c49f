"""Figures and numbers of docs/output-error.md.

Run: ``python docs/examples/output_error_figures.py`` (about ten seconds). Writes into
``docs/figures/``: measured against fitted time histories of two maneuvers, the residuals
with their autocorrelation, Cramér–Rao bars (conventional and coloured-residual corrected),
and ``output_error_tables.md`` with the estimate table and the equation-error starts.

The data are simulated: a short-period model (α, q) with 5 parameters, two 3-2-1-1
elevator maneuvers with their own initial states and output biases, and first-order
low-pass (coloured) measurement noise, so the corrected bounds differ from the conventional.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from scipy.signal import lfilter

from flexflight.identify.structures.linear_structure import LinearStructure, Parameter
from flexflight.identify.structures.parameterized_model import LinearStructureModel, ManeuverRecord
from flexflight.identify.time_domain.coloured_residuals import residual_correlation
from flexflight.identify.time_domain.output_error import estimate_output_error
from flexflight.identify.time_domain.regression import equation_error
from flexflight.io.results import atomic_write
from flexflight.report.canvas import new_figure, stacked_axes
from flexflight.report.plots import save_figure

FIGURES = Path(__file__).resolve().parents[1] / "figures"
TRUTH = {"Z_a": -1.2, "Z_d": -0.15, "M_a": -4.0, "M_q": -1.5, "M_d": -6.0}
NOISE = np.array([2e-3, 5e-3])  # [rad, rad/s]


def model() -> LinearStructureModel:
    """α̇ = Z_α α + q + Z_δ δ, q̇ = M_α α + M_q q + M_δ δ; outputs α, q."""
    return LinearStructureModel(
        LinearStructure(
            states=("alpha", "q"),
            inputs=("de",),
            outputs=("alpha", "q"),
            parameters=tuple(Parameter(k, v, "1/s") for k, v in TRUTH.items()),
            F={
                ("alpha", "alpha"): "Z_a",
                ("alpha", "q"): 1.0,
                ("q", "alpha"): "M_a",
                ("q", "q"): "M_q",
            },
            G={("alpha", "de"): "Z_d", ("q", "de"): "M_d"},
            H0={("alpha", "alpha"): 1.0, ("q", "q"): 1.0},
            units={"alpha": "rad", "q": "rad/s", "de": "rad"},
        )
    )


def maneuver(
    name: str, seed: int, x0: tuple[float, float], bias: tuple[float, float]
) -> ManeuverRecord:
    """A 3-2-1-1 of 15 s at 25 Hz with coloured noise (τ = 0.2 s) and output biases."""
    t = np.arange(0.0, 15.0, 0.04)
    u = np.zeros_like(t)
    edges = 1.0 + np.cumsum([0.0, 0.9, 0.6, 0.3, 0.3])
    for k, sign in enumerate((1, -1, 1, -1)):
        u[(t >= edges[k]) & (t < edges[k + 1])] = 0.05 * sign
    clean = model().structure.simulate(None, t, u[:, None], np.array(x0))[0]
    pole = np.exp(-0.04 / 0.2)
    white = np.random.default_rng(seed).normal(size=clean.shape)
    noise = lfilter([np.sqrt(1 - pole**2)], [1.0, -pole], white, axis=0) * NOISE
    return ManeuverRecord(
        name, t, u[:, None], clean + noise + np.array(bias), ("de",), ("alpha", "q")
    )


def main() -> None:
    """Estimate, then write the figures and the tables."""
    records = [
        maneuver("elevator_3211_a", 1, (0.01, -0.02), (0.005, -0.01)),
        maneuver("elevator_3211_b", 2, (-0.02, 0.01), (-0.003, 0.008)),
    ]
    start = equation_error(records[0], "q", {"M_a": "alpha", "M_q": "q", "M_d": "de"}, window=0.3)
    theta0 = np.array([-0.6, -0.1, start.values["M_a"], start.values["M_q"], start.values["M_d"]])
    result = estimate_output_error(model(), records, theta0, free_initial=("alpha", "q"))
    result.require_converged()

    fig, axes = stacked_axes(4, 7.0)
    for record, (a_alpha, a_q) in zip(
        records, ((axes[0], axes[1]), (axes[2], axes[3])), strict=True
    ):
        fitted = result.simulated[record.name]
        for ax, j, unit in ((a_alpha, 0, "rad"), (a_q, 1, "rad/s")):
            ax.plot(record.times, record.outputs[:, j], color="0.6", lw=1.0, label="measured")
            ax.plot(record.times, fitted[:, j], color="C0", lw=1.2, label="fitted")
            ax.set_ylabel(f"{record.output_names[j]} [{unit}]")
            ax.set_title(record.name, fontsize=8, loc="left")
    axes[0].legend(loc="upper right", fontsize=8)
    axes[-1].set_xlabel("time [s]")
    save_figure(fig, FIGURES / "output_error_fit")

    fig = new_figure(8.0, 5.0)
    grid = fig.subplots(2, 2, squeeze=False)
    record = records[0]
    residual = result.residuals[record.name]
    lags = 50
    correlation = residual_correlation(residual - residual.mean(axis=0), lags)[lags:]
    band = 2 / np.sqrt(record.times.size)
    for j in range(2):
        grid[j, 0].plot(record.times, residual[:, j], color="C3", lw=0.8)
        grid[j, 0].set_ylabel(f"residual {record.output_names[j]}")
        rho = correlation[:, j, j] / correlation[0, j, j]
        grid[j, 1].bar(np.arange(lags + 1) * 0.04, rho, width=0.03, color="C0")
        grid[j, 1].axhspan(-band, band, color="0.85")
        grid[j, 1].set_ylabel("autocorrelation")
    grid[1, 0].set_xlabel("time [s]")
    grid[1, 1].set_xlabel("lag [s]")
    save_figure(fig, FIGURES / "output_error_residuals")

    fig = new_figure(7.0, 3.5)
    ax = fig.subplots()
    index = np.arange(len(result.parameter_names))
    truth = np.array(list(TRUTH.values()))
    ax.errorbar(
        index - 0.1, result.estimate - truth, 2 * result.cramer_rao, fmt="o", label="±2σ CR"
    )
    ax.errorbar(
        index + 0.1, result.estimate - truth, 2 * result.cramer_rao_corrected, fmt="s",
        label="±2σ corrected",
    )  # fmt: skip
    ax.axhline(0.0, color="0.5", lw=0.8)
    ax.set_xticks(index, result.parameter_names)
    ax.set_ylabel("estimate − truth [1/s]")
    ax.legend(fontsize=8)
    save_figure(fig, FIGURES / "output_error_bounds")

    lines = [
        "# Output-error example: numbers (generated by docs/examples/output_error_figures.py)",
        "",
        f"Equation-error start (q equation, R² = {start.r_squared:.4f}): "
        + ", ".join(f"{k} = {v:.3f}" for k, v in start.values.items()),
        "",
        f"Output error: {result.message}; truth {TRUTH}.",
        "",
        result.table(),
        "",
    ]
    text = "\n".join(lines)
    atomic_write(FIGURES / "output_error_tables.md", lambda tmp: tmp.write_text(text, "utf-8"))


if __name__ == "__main__":
    main()
