"""Figures and tables of docs/alignment.md and docs/cases.md.

Run: ``python docs/examples/alignment_figures.py`` (about half a minute). Writes
into ``docs/figures/``: the MAC heat maps, the case overlays, the synthetic
second mass case of Geri as an aircraft file, and ``alignment_tables.md`` with
every number the two pages quote.

The catalog has one mass case per aircraft, so the second mass case is
synthetic: Geri (mAEWing1) with its modes permuted, two signs flipped, the
frequencies perturbed by up to ±5 % and 2 % noise on every shape component.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np

from flexflight import catalog
from flexflight.analysis.response.alignment import align, mac_matrix, reorder
from flexflight.assembly.system import build_system
from flexflight.io.aircraft_file import save_aircraft
from flexflight.io.results import atomic_write
from flexflight.linearize import linearize
from flexflight.model.aircraft import Aircraft
from flexflight.report.alignment_plots import case_overlay, mac_comparison, mac_heatmap
from flexflight.report.plots import save_figure
from flexflight.simulate.inputs import doublet, step
from flexflight.studies.seed000.mode_cases import (
    CaseResponse,
    case_responses,
    extended_flexible,
    mode_cases,
)
from flexflight.trim import TrimCondition, trim

FIGURES = Path(__file__).resolve().parents[1] / "figures"
PERMUTATION = (2, 0, 5, 1, 4, 3)  # synthetic mode k = Geri mode PERMUTATION[k]
SIGNS = (1, -1, 1, -1, 1, 1)
NOMINAL = TrimCondition.level(23.0, 304.8)  # Geri's package nominal point
SLOW = TrimCondition.level(15.0, 304.8)  # where the extended-flexible Geri is stable
AMPLITUDE = np.radians(1.0)


def synthetic_mass_case(geri: Aircraft, seed: int = 0) -> Aircraft:
    """Geri's modes permuted and sign-flipped, frequencies ±5 %, 2 % shape noise.

    The copy of Geri's mode 6 gets an unrelated random shape (on the components
    Geri's shapes use): a mode the reference does not have, as the modes of
    seed 000 Table 1 that fall into the mass-case-dependent part.
    """
    rng = np.random.default_rng(seed)
    names = [f"b{k + 1}" for k in range(len(PERMUTATION))]
    shuffled = reorder(geri, PERMUTATION, names, SIGNS)
    modes = [
        replace(
            mode,
            frequency=mode.frequency * (1.0 + rng.uniform(-0.05, 0.05)),
            shapes={
                s: v + 0.02 * np.abs(v).max() * rng.standard_normal(6)
                for s, v in mode.shapes.items()
            },
        )
        for mode in shuffled.elastic.modes
    ]
    k = PERMUTATION.index(5)
    modes[k] = replace(
        modes[k],
        shapes={
            s: np.where(v != 0.0, rng.standard_normal(6) * np.abs(v).max(), 0.0)
            for s, v in modes[k].shapes.items()
        },
        description="synthetic mode without a counterpart in the reference",
    )
    return replace(
        shuffled,
        name="mAEWing1-synthetic",
        description="Geri with a synthetic second mass case (modes permuted and perturbed)",
        elastic=replace(shuffled.elastic, modes=tuple(modes)),
    )


def alignment_section(geri: Aircraft, lines: list[str]) -> None:
    """MAC heat maps and the alignment table."""
    other = synthetic_mass_case(geri)
    save_aircraft(other, FIGURES / "geri_synthetic_mass_case.yaml")
    auto = mac_matrix(geri.elastic.modes, geri.elastic.modes)
    save_figure(
        mac_heatmap(auto, geri.mode_names, geri.mode_names, title="Geri: MAC of its own modes"),
        FIGURES / "alignment_geri_auto_mac",
    )
    result = align(geri, [other])
    save_figure(
        mac_comparison(result, title="Geri and its synthetic second mass case"),
        FIGURES / "alignment_mac_before_after",
    )
    off = auto[~np.eye(len(auto), dtype=bool)]
    lines += [
        "## Alignment (docs/alignment.md)",
        "",
        f"Largest off-diagonal MAC of Geri with itself: {off.max():.3f}",
        "",
        "| new | part | mAEWing1 (original, mode, ω [rad/s]) | synthetic (original, mode, sign, "
        "ω [rad/s]) | MAC |",
        "|---|---|---|---|---|",
    ]
    ref, case = result.cases
    for k in range(len(ref.order)):
        part = "independent" if k < result.n_independent else "dependent"
        sign = "−" if case.signs[k] < 0 else "+"
        lines.append(
            f"| {k + 1} | {part} | {ref.order[k] + 1}, {geri.mode_names[ref.order[k]]}, "
            f"{ref.frequencies[k]:.2f} | {case.order[k] + 1}, {other.mode_names[case.order[k]]}, "
            f"{sign}, {case.frequencies[k]:.2f} | {case.mac[k]:.4f} |"
        )
    lines.append("")


def _peaks(responses: list[CaseResponse], signal: str) -> dict[str, float]:
    return {
        r.name: float(np.max(np.abs(r.history.signal(signal) - r.history.signal(signal)[0])))
        for r in responses
    }


def cases_section(geri: Aircraft, lines: list[str]) -> None:
    """Case overlays at 23 m/s and the extended-flexible variant at 15 m/s."""
    cases = mode_cases(geri, include_rigid=True)
    where = "Geri, 23 m/s, 1000 ft"
    step_outputs = ["nz_acc_cb_fwd", "nz_acc_tip_left_fwd"]
    symmetric = case_responses(
        geri,
        cases,
        NOMINAL,
        {"midboard": lambda t: step(t, AMPLITUDE, 0.5)},
        step_outputs,
        3.0,
    )
    save_figure(
        case_overlay(symmetric, step_outputs, title=f"{where}: 1 deg midboard step"),
        FIGURES / "cases_geri_step",
    )
    tip_outputs = ["nz_acc_tip_left_fwd", "ny_acc_tip_left_fwd"]
    antisymmetric = case_responses(
        geri,
        cases,
        NOMINAL,
        {"outboard_asym": lambda t: doublet(t, AMPLITUDE, 0.5, 0.1)},
        tip_outputs,
        2.0,
    )
    save_figure(
        case_overlay(antisymmetric, tip_outputs, title=f"{where}: ±1 deg outboard_asym doublet"),
        FIGURES / "cases_geri_doublet",
    )
    chosen = [cases[i] for i in (0, 1, 2, 7)]  # rigid, Case 0, Case 1, Case 6
    slow = case_responses(
        geri,
        [*chosen, *extended_flexible(chosen[1:])],
        SLOW,
        {"midboard": lambda t: step(t, AMPLITUDE, 0.5)},
        ["nz_acc_cb_fwd"],
        3.0,
    )
    save_figure(
        case_overlay(slow, ["nz_acc_cb_fwd"], title="Geri, 15 m/s, 1000 ft: 1 deg midboard step"),
        FIGURES / "cases_geri_extended",
    )
    lines += ["## Cases (docs/cases.md)", "", "Peak |deviation from trim| per case", ""]
    for title, responses, signals in (
        ("23 m/s, 1 deg midboard step at 0.5 s, 3 s", symmetric, step_outputs),
        ("23 m/s, ±1 deg outboard_asym doublet at 0.5 s, 2 × 0.1 s", antisymmetric, tip_outputs),
        ("15 m/s, 1 deg midboard step at 0.5 s, 3 s", slow, ["nz_acc_cb_fwd"]),
    ):
        peaks = {s: _peaks(responses, s) for s in signals}
        lines += [f"### {title}", "", "| case | " + " | ".join(signals) + " |"]
        lines.append("|---" * (len(signals) + 1) + "|")
        for r in responses:
            lines.append(
                f"| {r.name} | " + " | ".join(f"{peaks[s][r.name]:.4f}" for s in signals) + " |"
            )
        lines.append("")
    lines += ["### Unstable eigenvalues (real part > 0.05 1/s) of the extended-flexible cases", ""]
    for condition in (NOMINAL, SLOW):
        for case in extended_flexible(cases[1:]):
            system = build_system(geri, modes=case.selection)
            eigenvalues = linearize(system, trim(system, condition), check=False).eigenvalues()
            unstable = sorted(
                {
                    complex(round(e.real, 2), round(abs(e.imag), 2))
                    for e in eigenvalues
                    if e.real > 0.05
                },
                key=abs,
            )
            text = ", ".join(f"{e.real:.2f} ± {e.imag:.2f}j" for e in unstable) or "none"
            lines.append(f"- {condition.speed:g} m/s, {case.name}: {text}")
    lines.append("")


def main() -> None:
    """Write every figure and table into docs/figures."""
    geri = catalog.load("mAEWing1")
    lines = [
        "# Numbers of docs/alignment.md and docs/cases.md",
        "",
        "Generated by docs/examples/alignment_figures.py; do not edit.",
        "",
    ]
    alignment_section(geri, lines)
    cases_section(geri, lines)
    text = "\n".join(lines)
    atomic_write(FIGURES / "alignment_tables.md", lambda tmp: tmp.write_text(text, "utf-8"))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
