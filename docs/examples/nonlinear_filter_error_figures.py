"""Figures of the filter-error section of docs/flexible-identification.md (seed 000, turbulence).

Run: ``OPENBLAS_NUM_THREADS=1 python docs/examples/nonlinear_filter_error_figures.py`` (a few
seconds): it plots from ``docs/examples/data/nonlinear_filter_error_seed000.json`` and writes
``docs/figures/filter_error_buildup_estimates`` and ``filter_error_buildup_innovations``
(PNG and SVG). The fits behind the JSON take about a minute (compiled predictor), so they are
run on request: ``... nonlinear_filter_error_figures.py --fit`` flies the campaign of
``mode_buildup_figures.py`` in light Dryden turbulence, fits the +qs mode1 model by output
error and by filter error with the Dryden forming-filter states and one shared gust
intensity (``estimate_filter_error_nonlinear(gusts=GustShaping.dryden(V, h),
shared_intensity=True)``, started from the output-error estimate), does the same for the
build-up's final step (all four modes dynamic), and writes the JSON (estimates, bounds, σ̂,
and the +qs mode1 fit's 3-2-1-1: measured outputs, one-step predictions and innovations).
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

from flexflight.identify.time_domain.filter_error import FilterErrorResult
from flexflight.report.canvas import new_figure
from flexflight.report.plots import save_figure

HERE = Path(__file__).resolve().parent
FIGURES = HERE.parent / "figures"
DATA = HERE / "data" / "nonlinear_filter_error_seed000.json"
LABELS = {"CZ:alpha": "CZα", "Cm:alpha": "Cmα", "Cm:q": "Cmq", "Cm:control:elevator": "Cmδe"}
UNITS = {"q": "rad/s", "theta": "rad", "nz": "g", "alpha": "rad"}


def fit() -> dict[str, Any]:
    """Output error and Dryden filter error of the turbulent +qs mode1 step (module doc)."""
    sys.path.insert(0, str(HERE))
    from mode_buildup_figures import (  # type: ignore[import-not-found]
        PARAMETERS,
        fit_turbulent_step,
        step_model,
        turbulent_step,
    )

    def summary(fe: FilterErrorResult) -> dict[str, Any]:
        return {
            "estimate": fe.estimate.tolist(),
            "cramer_rao": fe.cramer_rao.tolist(),
            "cramer_rao_corrected": fe.cramer_rao_corrected.tolist(),
            "process_noise_inputs": list(fe.process_noise_inputs),
            "process_noise": fe.process_noise.tolist(),
            "process_noise_cramer_rao": fe.process_noise_cramer_rao.tolist(),
            "process_noise_cramer_rao_corrected": fe.process_noise_cramer_rao_corrected.tolist(),
            "iterations": fe.iterations,
            "converged": fe.converged,
            "message": fe.message,
        }

    def iteration(i: int, cost: float) -> None:
        print(f"filter error iteration {i}: J = {cost:.2f}", flush=True)

    begin = time.perf_counter()
    model, records, truth = turbulent_step()
    oe, fe = fit_turbulent_step(model, records, progress=iteration)
    oe.require_converged()
    _, final = fit_turbulent_step(step_model(final=True), records, progress=iteration)
    shown = records[0]
    return {
        "case": "seed 000 campaign in light Dryden turbulence",
        "parameters": list(PARAMETERS),
        "truth": truth.tolist(),
        "output_error": {
            "estimate": oe.estimate.tolist(),
            "cramer_rao": oe.cramer_rao.tolist(),
            "cramer_rao_corrected": oe.cramer_rao_corrected.tolist(),
        },
        "filter_error": summary(fe),
        "final_filter_error": summary(final),
        "maneuver": shown.name,
        "outputs": list(fe.fitted_outputs),
        "times": shown.times.tolist(),
        "measured": shown.outputs[:, [shown.output_names.index(o) for o in fe.fitted_outputs]]
        .round(8)
        .tolist(),
        "innovations": fe.innovations[shown.name].round(8).tolist(),
        "simulated_output_error": oe.simulated[shown.name][
            :, [oe.output_names.index(o) for o in fe.fitted_outputs]
        ]
        .round(8)
        .tolist(),
        "fit_seconds": round(time.perf_counter() - begin, 1),
    }


def plot(data: dict[str, Any]) -> None:
    """The two figures of the docs section from the saved fit."""
    truth = np.array(data["truth"])
    names = data["parameters"]
    fig = new_figure(9.0, 3.4)
    axes = fig.subplots(1, len(names))
    for i, (ax, name) in enumerate(zip(axes, names, strict=True)):
        for x, key, color, label in (
            (0, "output_error", "tab:red", "output error, +qs mode1"),
            (1, "filter_error", "tab:blue", "filter error, +qs mode1"),
            (2, "final_filter_error", "tab:green", "filter error, all modes dynamic"),
        ):
            value, bound = data[key]["estimate"][i], data[key]["cramer_rao"][i]
            ax.errorbar(x, value, yerr=2.0 * bound, fmt="o", color=color, capsize=4, label=label)
            ax.annotate(
                f"{(value - truth[i]) / bound:+.1f} σ",
                (x, value + 2.0 * bound),
                textcoords="offset points",
                xytext=(0, 4),
                ha="center",
                fontsize=8,
                bbox={"fc": "white", "ec": "none", "alpha": 0.8},
            )
        ax.axhline(truth[i], color="k", ls="--", lw=0.8, label="truth")
        ax.set_xlim(-0.6, 2.6)
        ax.set_xticks([0, 1, 2], ["OE", "FE", "FE final"])
        ax.set_title(LABELS.get(name, name))
        ax.margins(y=0.25)
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncol=4, fontsize=7)
    fig.suptitle(f"{data['case']}: estimates ± 2 CR bounds", fontsize=10)
    save_figure(fig, FIGURES / "filter_error_buildup_estimates")

    times = np.array(data["times"])
    measured = np.array(data["measured"])
    innovations = np.array(data["innovations"])
    simulated = np.array(data["simulated_output_error"])
    outputs = data["outputs"]
    fig = new_figure(9.0, 2.0 * len(outputs))
    axes = fig.subplots(len(outputs), 2, sharex=True, squeeze=False)
    for j, name in enumerate(outputs):
        left, right = axes[j]
        left.plot(times, measured[:, j], color="0.5", lw=1.2, label="measured")
        left.plot(times, simulated[:, j], color="tab:red", lw=0.8, label="output error (simulated)")
        left.plot(
            times,
            measured[:, j] - innovations[:, j],
            color="tab:blue",
            lw=0.8,
            label="filter error (one-step prediction)",
        )
        left.set_ylabel(f"{name} [{UNITS.get(name, '-')}]")
        right.plot(times, innovations[:, j], color="tab:blue", lw=0.7, label="innovation")
        right.plot(
            times, measured[:, j] - simulated[:, j], color="tab:red", lw=0.7, label="OE residual"
        )
        right.axhline(0.0, color="k", lw=0.5)
        right.set_ylabel(f"{name} error [{UNITS.get(name, '-')}]")
    axes[0][0].legend(loc="upper right", fontsize=7)
    axes[0][1].legend(loc="upper right", fontsize=7)
    axes[-1][0].set_xlabel("time [s]")
    axes[-1][1].set_xlabel("time [s]")
    fig.suptitle(f"{data['case']}, +qs mode1 step, maneuver {data['maneuver']}", fontsize=10)
    save_figure(fig, FIGURES / "filter_error_buildup_innovations")


def main() -> None:
    """``--fit``: run the fits and write the JSON; then plot from the JSON."""
    if "--fit" in sys.argv[1:]:
        DATA.write_text(json.dumps(fit(), indent=1) + "\n")
    plot(json.loads(DATA.read_text()))


if __name__ == "__main__":
    main()
