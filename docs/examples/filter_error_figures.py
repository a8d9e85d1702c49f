"""Figure and table of the "Filter error (turbulence)" section of docs/output-error.md.

Run: ``OPENBLAS_NUM_THREADS=1 python docs/examples/filter_error_figures.py`` (a few
seconds). Writes ``docs/figures/filter_error_comparison.{png,svg}`` and prints the markdown
table. The data are simulated: short-period α, q (5 parameters) with a 3-2-1-1 elevator
input, 12 s at 25 Hz, white measurement noise and an unmeasured sample-held white vertical
gust α_g (σ = 0.06 rad) entering like α; five noise seeds (those of
tests/validation/test_filter_error_turbulence.py).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from scipy.signal import cont2discrete

from flexflight.identify.structures.linear_structure import LinearStructure, Parameter
from flexflight.identify.structures.parameterized_model import LinearStructureModel, ManeuverRecord
from flexflight.identify.time_domain.filter_error import FilterErrorResult, estimate_filter_error
from flexflight.identify.time_domain.output_error import OutputErrorResult, estimate_output_error
from flexflight.report.canvas import new_figure
from flexflight.report.plots import save_figure

FIGURES = Path(__file__).resolve().parents[1] / "figures"
TRUTH = {"Z_a": -1.2, "Z_d": -0.15, "M_a": -4.0, "M_q": -1.5, "M_d": -6.0}
NOISE = np.array([2e-3, 5e-3])  # [rad, rad/s]
GUST = 0.06  # [rad]
DT = 0.04  # [s]


def structure() -> LinearStructure:
    """α̇ = Z_α(α + α_g) + q + Z_δ δ, q̇ = M_α(α + α_g) + M_q q + M_δ δ; outputs α, q."""
    return LinearStructure(
        states=("alpha", "q"),
        inputs=("de", "ag"),
        outputs=("alpha", "q"),
        parameters=tuple(Parameter(k, v) for k, v in TRUTH.items()),
        F={
            ("alpha", "alpha"): "Z_a",
            ("alpha", "q"): 1.0,
            ("q", "alpha"): "M_a",
            ("q", "q"): "M_q",
        },
        G={("alpha", "de"): "Z_d", ("q", "de"): "M_d", ("alpha", "ag"): "Z_a", ("q", "ag"): "M_a"},
        H0={("alpha", "alpha"): 1.0, ("q", "q"): 1.0},
    )


def record(seed: int) -> ManeuverRecord:
    """The elevator response (first-order hold) plus the exact ZOH gust response and noise."""
    model = structure()
    t = np.arange(0.0, 12.0, DT)
    u = np.zeros((t.size, 2))
    edges = 1.0 + np.cumsum([0.0, 0.9, 0.6, 0.3, 0.3])
    for k, sign in enumerate((1, -1, 1, -1)):
        u[(t >= edges[k]) & (t < edges[k + 1]), 0] = 0.05 * sign
    rng = np.random.default_rng(seed)
    gust = rng.normal(size=t.size) * GUST
    y = model.simulate(None, t, u)[0]
    lin = model.linear_model()
    phi, gamma, c, d, _ = cont2discrete(
        (lin.A, lin.B[:, 1:], lin.C, lin.D[:, 1:]), DT, method="zoh"
    )
    x = np.zeros(2)
    for k in range(t.size):
        y[k] += c @ x + d[:, 0] * gust[k]
        x = phi @ x + gamma[:, 0] * gust[k]
    z = y + rng.normal(size=y.shape) * NOISE
    return ManeuverRecord("turbulent", t, u, z, model.inputs, model.outputs)


def main() -> None:
    truth = np.array(list(TRUTH.values()))
    runs: list[tuple[ManeuverRecord, OutputErrorResult, FilterErrorResult]] = []
    for seed in range(5):
        data = record(seed)
        oe = estimate_output_error(LinearStructureModel(structure()), [data]).require_converged()
        fe = estimate_filter_error(
            structure(), [data], process_noise_inputs=["ag"]
        ).require_converged()
        runs.append((data, oe, fe))
    print("| parameter | truth | output error ± CR | filter error ± CR |")
    print("|---|---:|---:|---:|")
    _, oe0, fe0 = runs[0]
    for i, name in enumerate(TRUTH):
        print(
            f"| {name} | {truth[i]:.4g} | {oe0.estimate[i]:.4g} ± {oe0.cramer_rao[i]:.2g} | "
            f"{fe0.estimate[i]:.4g} ± {fe0.cramer_rao[i]:.2g} |"
        )
    print(
        f"| σ_g [rad] | {GUST:.3g} | — | {fe0.process_noise[0]:.4g} ± "
        f"{fe0.process_noise_cramer_rao[0]:.2g} |"
    )
    for seed, (_, oe, fe) in enumerate(runs):
        worst_oe = np.max(np.abs(oe.estimate - truth) / oe.cramer_rao)
        worst_fe = np.max(np.abs(fe.estimate - truth) / fe.cramer_rao)
        print(f"seed {seed}: largest |error|/CR output error {worst_oe:.1f}, filter {worst_fe:.1f}")

    fig = new_figure(9.0, 6.0)
    top, bottom = fig.subplots(2, 1)
    offsets = np.linspace(-0.15, 0.15, len(runs))
    for j, (_, oe, fe) in enumerate(runs):
        x = np.arange(len(TRUTH)) + offsets[j]
        top.plot(
            x - 0.2,
            (oe.estimate - truth) / oe.cramer_rao,
            "o",
            color="tab:red",
            label="output error" if j == 0 else None,
        )
        top.plot(
            x + 0.2,
            (fe.estimate - truth) / fe.cramer_rao,
            "s",
            color="tab:blue",
            label="filter error" if j == 0 else None,
        )
    top.axhspan(-3, 3, color="0.9", zorder=0, label="±3 CR bounds")
    top.axhline(0.0, color="k", lw=0.6)
    top.set_xticks(range(len(TRUTH)), list(TRUTH))
    top.set_ylabel("(θ̂ − θ) / CR bound [-]")
    top.set_title(f"Five seeds, unmeasured white gust σ = {GUST} rad")
    top.legend(loc="upper left", fontsize=8)
    data, oe, fe = runs[0]
    q = data.output_names.index("q")
    bottom.plot(data.times, data.outputs[:, q], color="0.5", lw=0.8, label="measured")
    bottom.plot(
        data.times,
        oe.simulated["turbulent"][:, q],
        color="tab:red",
        label="output error (simulated)",
    )
    bottom.plot(
        data.times,
        fe.predicted["turbulent"][:, q],
        color="tab:blue",
        lw=0.8,
        label="filter error (one-step prediction)",
    )
    bottom.set_xlabel("time [s]")
    bottom.set_ylabel("q [rad/s]")
    bottom.legend(loc="upper right", fontsize=8)
    save_figure(fig, FIGURES / "filter_error_comparison")


if __name__ == "__main__":
    main()
