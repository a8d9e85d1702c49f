"""Figure of docs/identification.md: q/δe of the boeing-747 estimated from a noisy log sweep.

Run ``python docs/examples/identification_figures.py``; it writes
docs/figures/identification_q_elevator.png.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from scipy import signal

import flexflight
from flexflight import TrimCondition
from flexflight.analysis.response.frequency import frequency_response
from flexflight.identify.frequency_domain.frequency_response import estimate_frequency_response
from flexflight.simulate.inputs import log_sweep

FIGURES = Path(__file__).resolve().parents[1] / "figures"


def main() -> None:
    """Linearize, sweep the elevator, add noise, estimate q/δe and plot it against the model."""
    system = flexflight.build_system(flexflight.catalog.load("boeing-747"))
    point = flexflight.trim(system, TrimCondition.level(speed=230.0, altitude=9000.0))
    lin = flexflight.linearize(system, point)
    times = np.arange(0.0, 150.0, 0.02)  # 50 Hz
    delta = log_sweep(times, np.radians(1.0), 0.1, 12.0, 0.0, times[-1], fade=3.0)
    k_in, k_out = lin.inputs.index("elevator"), lin.outputs.index("q")
    model = signal.StateSpace(lin.A, lin.B[:, [k_in]], lin.C[[k_out]], lin.D[[k_out]][:, [k_in]])
    q = signal.lsim(model, delta, times)[1]
    rng = np.random.default_rng(0)
    q_measured = q + 0.05 * np.std(q) * rng.standard_normal(q.size)  # 5 % sensor noise
    omega = np.logspace(-1, np.log10(10.0), 200)
    estimate = estimate_frequency_response(
        times, {"elevator": delta}, {"q": q_measured}, omega, [20.0, 40.0, 60.0, 90.0]
    )
    exact = frequency_response(lin, "elevator", "q", frequencies=omega).of("q", "elevator")
    figure, axes = plt.subplots(3, 1, sharex=True, figsize=(6.5, 7.0))
    axes[0].semilogx(omega, estimate.magnitude_db()[0, 0], label="estimate (composite)")
    axes[0].semilogx(omega, 20 * np.log10(np.abs(exact)), "k--", label="linear model")
    phase, model_phase = estimate.phase_deg()[0, 0], np.degrees(np.unwrap(np.angle(exact)))
    first = np.flatnonzero(np.isfinite(phase))[0]
    branch = 360.0 * np.round((model_phase[first] - phase[first]) / 360.0)  # same 360° branch
    axes[1].semilogx(omega, phase + branch)
    axes[1].semilogx(omega, model_phase, "k--")
    axes[2].semilogx(omega, estimate.coherence[0, 0])
    axes[0].set_ylabel("|q/δe| [dB]")
    axes[1].set_ylabel("phase [deg]")
    axes[2].set_ylabel("coherence γ²")
    axes[2].set_xlabel("ω [rad/s]")
    axes[0].legend()
    figure.tight_layout()
    FIGURES.mkdir(exist_ok=True)
    figure.savefig(FIGURES / "identification_q_elevator.png", dpi=120)
    good = estimate.coherence[0, 0] > 0.9
    error = np.abs(estimate.response[0, 0, good] / exact[good] - 1)
    print(
        f"γ² > 0.9 at {good.sum()} of {omega.size} frequencies; max |Ĥ/H - 1| = {error.max():.3f}"
    )


if __name__ == "__main__":
    main()
