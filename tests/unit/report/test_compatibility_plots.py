"""Smoke test of the compatibility figure (regression: drawing and saving only)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from flexflight.identify.data.compatibility import compatibility_check, euler_attitudes
from flexflight.model.flight_data import FlightData
from flexflight.report.compatibility_plots import compatibility_plot
from flexflight.report.plots import save_figure


def test_compatibility_plot_draws_each_output_and_saves(tmp_path: Path) -> None:
    """One axis per matched output with measured and reconstructed lines; PNG and SVG."""
    times = np.arange(0.0, 10.0, 0.02)
    p, q, r = 0.1 * np.sin(times), 0.02 * np.cos(times), 0.01 * np.sin(0.5 * times)
    phi, theta = euler_attitudes(times, p, q, r, 0.0, 0.05)
    channels = {"p": p + 0.01, "q": q, "r": r, "phi": phi, "theta": theta}
    result = compatibility_check(FlightData(times, channels, dict.fromkeys(channels, "rad")))
    fig = compatibility_plot(result)
    assert len(fig.axes) == 2
    assert all(len(ax.get_lines()) == 2 for ax in fig.axes)
    paths = save_figure(fig, tmp_path / "compat")
    assert [p.suffix for p in paths] == [".png", ".svg"] and all(
        p.stat().st_size > 0 for p in paths
    )
