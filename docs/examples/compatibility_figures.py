"""Figure of docs/identification.md: data compatibility check of simulated boeing-747 data.

Run ``python docs/examples/compatibility_figures.py``; it writes
docs/figures/identification_compatibility.png (and .svg) and prints the estimates.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

import flexflight
from flexflight.core.atmosphere import G0
from flexflight.identify.data.compatibility import compatibility_check
from flexflight.model.flight_data import FlightData
from flexflight.report.compatibility_plots import compatibility_plot
from flexflight.report.plots import save_figure
from flexflight.simulate.inputs import doublet

FIGURES = Path(__file__).resolve().parents[1] / "figures"
ERRORS = {"q_bias": -0.001, "az_bias": 0.08, "alpha_scale": 0.05, "alpha_bias": 0.01}
NOISE = {"speed": 0.1, "alpha": 1e-3, "beta": 1e-3, "phi": 1e-3, "theta": 1e-3, "h": 0.3}


def main() -> None:
    """Simulate doublets, corrupt the sensors, reconstruct the flight path, plot and print."""
    system = flexflight.build_system(flexflight.catalog.load("boeing-747"))
    point = flexflight.trim(system, flexflight.TrimCondition.level(speed=230.0, altitude=6000.0))
    inputs = {
        "elevator": lambda t: doublet(t, 0.03, 2.0, 2.0),
        "aileron": lambda t: doublet(t, 0.05, 8.0, 2.0),
    }
    th = flexflight.simulate(system, point, 30.0, inputs, method=flexflight.RK4(step=0.02))
    rng = np.random.default_rng(0)
    channels = {n: th.signal(n) for n in ("p", "q", "r", *NOISE)}
    channels |= {"ax": G0 * th.signal("nx"), "ay": G0 * th.signal("ny")}
    channels["az"] = -G0 * th.signal("nz")  # specific force from nz = -f_z/g0
    channels["alpha"] = (1 + ERRORS["alpha_scale"]) * channels["alpha"] + ERRORS["alpha_bias"]
    channels["q"] = channels["q"] + ERRORS["q_bias"]
    channels["az"] = channels["az"] + ERRORS["az_bias"]
    for name, sigma in NOISE.items():
        channels[name] = channels[name] + sigma * rng.standard_normal(th.times.size)
    data = FlightData(th.times, channels, dict.fromkeys(channels, "SI"))
    free = ["p_bias", "q_bias", "r_bias", "ax_bias", "ay_bias", "az_bias", *ERRORS]
    result = compatibility_check(data, free=list(dict.fromkeys(free)))
    for name, truth in ERRORS.items():
        estimate, error = result.estimate(name)
        print(f"{name}: injected {truth:g}, estimated {estimate:.5g} ± {error:.2g}")
    print(result.verdict)
    FIGURES.mkdir(exist_ok=True)
    save_figure(compatibility_plot(result), FIGURES / "identification_compatibility")


if __name__ == "__main__":
    main()
