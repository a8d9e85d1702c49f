"""Figures and tables of docs/handling-qualities.md and docs/ride-quality.md.

Run from the repository root: ``.venv/bin/python docs/examples/hq_figures.py``.
Writes PNG and SVG files into docs/figures/ and prints the Markdown tables
quoted on the pages.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from flexflight import catalog
from flexflight.analysis.criteria import (
    bandwidth,
    cap,
    cstar,
    dropback,
    mode_requirements,
    neal_smith,
    short_term,
    smith_geddes,
)
from flexflight.analysis.criteria.response import siso
from flexflight.analysis.criteria.result import CriterionResult
from flexflight.analysis.criteria.ride import psd, ride_quality, rms_from_psd, weighting
from flexflight.assembly.options import ModeSelection
from flexflight.assembly.system import build_system
from flexflight.core.turbulence import dryden_psd, turbulence_parameters
from flexflight.linearize import LinearModel, linearize
from flexflight.report.canvas import new_figure
from flexflight.report.hq_plots import cap_chart, cstar_chart, plane_chart, weighting_chart
from flexflight.report.plots import save_figure
from flexflight.trim import TrimCondition, trim

FIGURES = Path(__file__).parents[1] / "figures"
SELECTIONS = {
    "rigid": ModeSelection.rigid(),
    "quasi-static": ModeSelection.quasi_static(),
    "flexible": ModeSelection.dynamic(),
}


def model(name: str, selection: ModeSelection | None = None) -> LinearModel:
    speed, altitude = catalog.REFERENCE_CONDITIONS[name]
    system = build_system(catalog.load(name), modes=selection or ModeSelection.dynamic())
    return linearize(system, trim(system, TrimCondition.level(speed, altitude)), check=False)


def cell(result: CriterionResult, *names: str) -> str:
    numbers = ", ".join(f"{result.value(n):.3g}" for n in names)
    return f"{numbers} ({result.level_text})"


def boeing() -> None:
    print("## Boeing 747, Mach 0.8, 40,000 ft (class III, category B)\n")
    full = model("boeing-747")
    held = short_term(full)
    caps = [cap(m, aircraft_class="III", category="B") for m in (full, held)]
    print("| model | CAP | ωsp rad/s | ζsp | n/α g/rad | LOES M | level |")
    print("|---|---:|---:|---:|---:|---:|---|")
    for label, r in zip(("full", "short-term (u, h held)"), caps, strict=True):
        print(
            f"| {label} | {r.value('cap'):.4f} | {r.value('omega_sp'):.4f} | "
            f"{r.value('zeta_sp'):.4f} | {r.value('n_alpha'):.3f} | {r.value('mismatch'):.3g} | "
            f"{r.level_text} |"
        )
    print("\n| mode | values | level |\n|---|---|---|")
    for name, r in mode_requirements(full, aircraft_class="III", category="B").items():
        values = ", ".join(f"{k} = {q.value:.4g} {q.unit}" for k, q in r.values.items())
        print(f"| {name} | {values} | {r.level_text} |")
    save_figure(cap_chart(caps, ["747 full model", "747 short-term model"]), FIGURES / "hq_747_cap")
    pitch = bandwidth(full, aircraft_class="III", category="A")
    roll = bandwidth(full, "aileron", "phi", axis="roll", aircraft_class="III", category="B")
    for r in (pitch, roll):
        print(f"\n{r.name}: {cell(r, 'omega_bw', 'tau_p')}; notes: {'; '.join(r.notes)}")
    save_figure(plane_chart([pitch], ["747 pitch"]), FIGURES / "hq_747_bandwidth")


def waszak_schmidt() -> None:
    print("\n## Waszak-Schmidt, Mach 0.6, 5,000 ft (class III, category A)\n")
    models = {label: model("waszak-schmidt", sel) for label, sel in SELECTIONS.items()}
    rows: dict[str, list[CriterionResult]] = {
        "CAP (LOES of q)": [cap(m, aircraft_class="III", category="A") for m in models.values()],
        "pitch bandwidth (θ)": [bandwidth(m, aircraft_class="III") for m in models.values()],
        "Gibson dropback": [dropback(m) for m in models.values()],
        "C* (nz_pilot)": [cstar(m) for m in models.values()],
        "Neal-Smith ωBW 2.5": [
            neal_smith(m, aircraft_class="III", bandwidth_frequency=2.5) for m in models.values()
        ],
        "Smith-Geddes (nz_pilot)": [smith_geddes(m, aircraft_class="III") for m in models.values()],
    }
    shown = {
        "CAP (LOES of q)": ("cap", "omega_sp", "zeta_sp", "mismatch"),
        "pitch bandwidth (θ)": ("omega_bw", "tau_p", "crossings"),
        "Gibson dropback": ("dropback_ratio", "overshoot"),
        "C* (nz_pilot)": ("peak_ratio", "time_to_peak"),
        "Neal-Smith ωBW 2.5": ("compensation", "resonant_peak"),
        "Smith-Geddes (nz_pilot)": ("phi_theta", "psi"),
    }
    print("| criterion (values) | " + " | ".join(models) + " |")
    print("|---|" + "---|" * len(models))
    for name, results in rows.items():
        keys = shown[name]
        cells = [
            cell(r, *keys) if all(k in r.values for k in keys) else r.level_text for r in results
        ]
        print(f"| {name} ({', '.join(keys)}) | " + " | ".join(cells) + " |")
    for name in ("pitch bandwidth (θ)", "Neal-Smith ωBW 2.5"):
        for label, r in zip(models, rows[name], strict=True):
            extra = [n for n in r.notes if "not confirmed" not in n]
            if extra:
                print(f"\n{name}, {label}: {'; '.join(extra)}")
    labels = list(models)
    save_figure(plane_chart(rows["pitch bandwidth (θ)"], labels), FIGURES / "hq_ws_bandwidth")
    save_figure(cstar_chart(rows["C* (nz_pilot)"], labels), FIGURES / "hq_ws_cstar")
    save_figure(plane_chart(rows["Gibson dropback"], labels), FIGURES / "hq_ws_gibson")
    save_figure(plane_chart(rows["Neal-Smith ωBW 2.5"], labels), FIGURES / "hq_ws_neal_smith")
    save_figure(
        plane_chart(rows["Smith-Geddes (nz_pilot)"], labels), FIGURES / "hq_ws_smith_geddes"
    )
    ride(models)


def ride(models: dict[str, LinearModel]) -> None:
    """Vertical acceleration at the pilot seat in moderate Dryden turbulence (vertical gust)."""
    print("\n## Ride: Waszak-Schmidt pilot seat, moderate Dryden turbulence, vertical gust only\n")
    speed, altitude = catalog.REFERENCE_CONDITIONS["waszak-schmidt"]
    sigma, length = turbulence_parameters(altitude, "moderate")
    f = np.linspace(0.01, 50.0, 20000)  # [Hz]
    gust = dryden_psd(2 * np.pi * f, sigma, length, speed)[:, 2] * 2 * np.pi  # [(m/s)²/Hz]
    fig = new_figure(6.5, 4.5)
    ax = fig.subplots()
    fs, duration = 200.0, 600.0
    rng = np.random.default_rng(2631)
    print(
        "| model | a_z rms m/s² | Wk a_w (PSD) m/s² | Wk a_w (time) | VDV m/s^1.75 "
        "| MTVV | crest | comfort |"
    )
    print("|---|---:|---:|---:|---:|---:|---:|---|")
    for label, m in models.items():
        h = siso(m, "gust_w", "az_pilot", 2 * np.pi * f, sign=1.0)
        s_aa = np.abs(h) ** 2 * gust
        # a Gaussian record with that PSD: random phases on the FFT grid of the record
        grid = np.fft.rfftfreq(int(fs * duration), 1 / fs)
        amplitude = np.sqrt(np.interp(grid, f, s_aa, left=0.0, right=0.0) * fs * fs * duration / 2)
        spectrum = amplitude * np.exp(2j * np.pi * rng.random(grid.size))
        record = np.fft.irfft(spectrum, n=int(fs * duration))
        r = ride_quality(record, fs, "Wk")
        print(
            f"| {label} | {rms_from_psd(f, s_aa):.3f} | {rms_from_psd(f, s_aa, 'Wk'):.3f} | "
            f"{r.weighted_rms:.3f} | {r.vdv:.3f} | {r.mtvv:.3f} | {r.crest_factor:.2f} | "
            f"{r.comfort_wording} |"
        )
        fw, pw = psd(record, fs, segment=40.0)
        ax.semilogy(fw, pw * weighting("Wk").magnitude(fw) ** 2, label=f"{label}, Wk-weighted")
    ax.set(xlim=(0, 8), xlabel="frequency [Hz]", ylabel="PSD [(m/s²)²/Hz]")
    ax.set_title("Waszak-Schmidt pilot seat a_z, moderate turbulence (Welch, 40 s segments)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    save_figure(fig, FIGURES / "ride_ws_pilot_psd")
    save_figure(weighting_chart(), FIGURES / "ride_weightings")


if __name__ == "__main__":
    boeing()
    waszak_schmidt()
