"""Frequency-response estimation of ten records with five windows, against a naive loop DFT.

Ten records of 120 s at 50 Hz, 2 inputs (log sweeps, partly correlated) × 3 outputs (a
second-order system per pair, with noise), five window lengths (10–60 s, 80 % overlap, Hann),
100 log-spaced frequencies 0.3–15 rad/s. Both paths in one process:

* **estimate_frequency_response**: :func:`flexflight.identify.frequency_domain.frequency_response.
  estimate_frequency_response` (vectorized zoom DFT over all windows, conditioned responses,
  coherence, random error and the composite);
* **naive loop**: for each record, window length, window and frequency a Python-loop DFT
  ``X(ω) = Δt Σ w_n x_n e^{-jω t_n}`` of all channels, the rough spectra ``2/(U T_win) X* X``
  averaged over windows, and per frequency the conditioned response ``H = G_uu⁻¹ G_uy`` of
  every output (no coherence, error or composite: the naive loop does less work).

The script checks that the per-window responses of both paths agree and prints the largest
difference. Usage::

    .venv/bin/python bench/frequency_response.py [--repeats 3] [--write docs/performance.md]
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
from report_sections import machine_lines, publish
from scipy import signal

RECORDS, DURATION, DT = 10, 120.0, 0.02  # [-, s, s]
WINDOWS = (10.0, 20.0, 30.0, 45.0, 60.0)  # [s]
OVERLAP = 0.8
OMEGA = np.logspace(np.log10(0.3), np.log10(15.0), 100)  # [rad/s]
AIM = 1.0  # [s] for the ten records


def best(function: Callable[[], Any], repeats: int) -> tuple[float, Any]:
    """Best wall time [s] of ``repeats`` calls and the last result."""
    times, result = [], None
    for _ in range(repeats):
        start = time.perf_counter()
        result = function()
        times.append(time.perf_counter() - start)
    return min(times), result


def records() -> list[tuple[np.ndarray, dict[str, np.ndarray], dict[str, np.ndarray]]]:
    """Ten seeded records: two sweeps (the second partly correlated) and three outputs."""
    from flexflight.simulate.inputs import log_sweep

    times = np.arange(0.0, DURATION, DT)
    systems = [
        signal.lti([w * w], [1.0, 2 * z * w, w * w])
        for w, z in ((2.0, 0.3), (4.0, 0.2), (6.0, 0.5))
    ]
    out = []
    for k in range(RECORDS):
        rng = np.random.default_rng(k)
        u1 = log_sweep(times, 1.0, 0.2, 20.0, 0.0, times[-1], fade=2.0)
        u2 = 0.3 * u1 + log_sweep(times, 0.5, 20.0, 0.2, 0.0, times[-1], fade=2.0)
        u2 += 0.1 * rng.standard_normal(times.size)
        outputs = {}
        for j, system in enumerate(systems):
            y = signal.lsim(system, u1, times)[1] + 0.5 * signal.lsim(systems[-1 - j], u2, times)[1]
            outputs[f"y{j}"] = y + 0.05 * np.std(y) * rng.standard_normal(times.size)
        out.append((times, {"u1": u1, "u2": u2}, outputs))
    return out


def naive(
    times: np.ndarray, inputs: dict[str, np.ndarray], outputs: dict[str, np.ndarray]
) -> np.ndarray:
    """Per-window, per-frequency loop DFT; conditioned H per window length, (n_win, n_y, n_u, ω)."""
    from flexflight.identify.frequency_domain.frequency_response import taper

    data = np.column_stack([*inputs.values(), *outputs.values()])
    basis = np.column_stack([np.ones_like(times), times - times.mean()])
    data = data - basis @ np.linalg.lstsq(basis, data, rcond=None)[0]
    n_u = len(inputs)
    result = np.empty((len(WINDOWS), len(outputs), n_u, OMEGA.size), dtype=complex)
    for i, length in enumerate(WINDOWS):
        n = round(length / DT)
        step = max(1, round(n * (1.0 - OVERLAP)))
        starts = range(0, data.shape[0] - n + 1, step)
        w = taper(n)
        tau = DT * np.arange(n)
        spectra = np.zeros((OMEGA.size, data.shape[1], data.shape[1]), dtype=complex)
        for start in starts:
            piece = data[start : start + n]
            piece = (piece - piece.mean(axis=0)) * w[:, None]
            for f, omega in enumerate(OMEGA):
                x = DT * (np.exp(-1j * omega * tau) @ piece)
                spectra[f] += np.outer(x.conj(), x)
        spectra *= 2.0 / (np.mean(w**2) * n * DT) / (2.0 * np.pi) / len(starts)
        for f in range(OMEGA.size):
            guu = spectra[f, :n_u, :n_u]
            for j in range(len(outputs)):
                result[i, j, :, f] = np.linalg.solve(guu, spectra[f, :n_u, n_u + j])
    return result


def main(argv: list[str] | None = None) -> int:
    """Run both paths, print the table and write the report section when asked."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeats", type=int, default=3, help="timings of the vectorized path")
    parser.add_argument("--write", type=Path, help="write the section to this markdown file")
    args = parser.parse_args(argv)

    from flexflight.identify.frequency_domain.frequency_response import estimate_frequency_response

    data = records()

    def fast() -> list[Any]:
        return [estimate_frequency_response(*r, OMEGA, WINDOWS, overlap=OVERLAP) for r in data]

    fast()  # warm-up
    t_fast, estimates = best(fast, args.repeats)
    start = time.perf_counter()
    references = [naive(*r) for r in data]
    t_naive = time.perf_counter() - start

    difference = 0.0
    for estimate, reference in zip(estimates, references, strict=True):
        resolved = np.isfinite(estimate.window_response)
        gap = np.abs(estimate.window_response[resolved] - reference[resolved])
        difference = max(difference, float(np.max(gap / np.abs(reference[resolved]))))
    lines = [
        "## Frequency-response estimation, ten records (`bench/frequency_response.py`)",
        "",
        *machine_lines(),
        "",
        f"{RECORDS} records of {DURATION:g} s at {1 / DT:g} Hz, 2 inputs × 3 outputs, windows "
        f"{', '.join(f'{w:g}' for w in WINDOWS)} s (Hann, {OVERLAP:.0%} overlap), "
        f"{OMEGA.size} log-spaced frequencies {OMEGA[0]:g}–{OMEGA[-1]:g} rad/s. "
        f"estimate_frequency_response: best of {args.repeats}; naive loop: one run.",
        "",
        "| method | wall [s] | per record [ms] | speed-up vs naive loop |",
        "|---|---:|---:|---:|",
        f"| estimate_frequency_response (responses, coherence, ε_r, composite) | {t_fast:.3f} "
        f"| {1e3 * t_fast / RECORDS:.1f} | {t_naive / t_fast:.1f} |",
        f"| naive loop DFT per window and frequency (per-window H only) | {t_naive:.3f} "
        f"| {1e3 * t_naive / RECORDS:.1f} | 1.0 |",
        "",
        f"Aim for the ten records: under {AIM:g} s — "
        f"{'met' if t_fast < AIM else 'not met'} ({t_fast:.2f} s).",
        f"Largest relative difference of the per-window responses of the two paths: "
        f"{difference:.1e}.",
        "The naive loop does less work (no coherence, random error or composite). One-minute "
        f"load average during the run: {os.getloadavg()[0]:.2f} (other work on the machine when "
        "above about 1).",
    ]
    report = "\n".join(lines)
    publish(report, args.write, "frequency-response")
    return 0


if __name__ == "__main__":
    sys.exit(main())
