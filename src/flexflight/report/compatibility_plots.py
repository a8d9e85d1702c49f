"""Figure of a data compatibility check: measured against reconstructed channels.

One axis per matched output of a
:class:`~flexflight.identify.data.compatibility.CompatibilityResult`
(speed [m/s], angles in deg, h [m]), the measured channel in grey and the flight-path
reconstruction with the estimated biases and scale factors on top; the axis title gives the
residual RMS before and after the fit. Drawn on an Agg canvas without pyplot; save with
:func:`flexflight.report.plots.save_figure`.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from flexflight.identify.data.compatibility import AIR_DATA, CompatibilityResult
from flexflight.report.canvas import stacked_axes

_ANGLES = ("alpha", "beta", "phi", "theta", "psi")


def compatibility_plot(result: CompatibilityResult) -> Figure:
    """Measured vs reconstructed outputs, one axis each, over time [s].

    Parameters
    ----------
    result
        Outcome of :func:`flexflight.identify.data.compatibility.compatibility_check`.

    Returns
    -------
    matplotlib.figure.Figure
        The figure; angles are drawn in degrees, speed in m/s, altitude in m.
    """
    names = list(result.measured)
    fig, axes = stacked_axes(len(names), 1.6 * len(names) + 0.6)
    for ax, name in zip(axes, names, strict=True):
        factor, unit = (
            (np.degrees(1.0), "deg") if name in _ANGLES else (1.0, "m" if name == "h" else "m/s")
        )
        label = "measured" if name not in AIR_DATA else "measured (sensor)"
        ax.plot(result.times, factor * result.measured[name], color="0.6", lw=0.8, label=label)
        ax.plot(
            result.times,
            factor * result.reconstructed[name],
            color="tab:blue",
            lw=1.0,
            label="reconstructed",
        )
        ax.set_ylabel(f"{name} [{unit}]")
        before = factor * result.residual_rms_before[name]
        after = factor * result.residual_rms_after[name]
        ax.set_title(f"residual RMS {before:.3g} → {after:.3g} {unit}", fontsize=8, loc="right")
    axes[0].legend(fontsize=8, loc="upper left")
    axes[-1].set_xlabel("time [s]")
    fig.suptitle("Data compatibility: " + ("consistent" if result.consistent else "inconsistent"))
    return fig
