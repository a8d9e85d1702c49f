"""Criterion charts mark boundaries that are not confirmed against the primary document."""

import numpy as np

from flexflight.analysis.criteria import UNCONFIRMED, bandwidth, cap, transfer_function_model
from flexflight.report.hq_plots import cap_chart, plane_chart, weighting_chart


def texts(fig):
    return [t.get_text() for ax in fig.axes for t in ax.texts]


def test_charts_say_when_boundaries_are_unconfirmed():
    sp = transfer_function_model({"q": [1.0, 0.9]}, [1.0, 3.5, 6.25])
    fig = cap_chart(cap(sp, "delta", aircraft_class="IV", category="A", speed=120.0))
    assert UNCONFIRMED in texts(fig)
    lines = fig.axes[0].get_lines()
    point = next(ln for ln in lines if ln.get_marker() == "o")
    assert np.allclose(point.get_ydata(), [2.5], rtol=1e-6)  # ωsp of the model
    integrator = transfer_function_model({"theta": [1.0]}, [1.0, 0.0])
    fig = plane_chart(bandwidth(integrator, "delta", "theta", delay=0.1))
    assert UNCONFIRMED in texts(fig)


def test_weighting_chart_has_no_unconfirmed_mark():
    fig = weighting_chart(("Wk", "Wd"))
    assert UNCONFIRMED not in texts(fig) and len(fig.axes[0].get_lines()) == 2
