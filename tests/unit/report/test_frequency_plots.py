"""Figures of frequency responses, step comparisons and root loci draw the analysis results."""

from __future__ import annotations

import numpy as np
import pytest

from flexflight.analysis.response.frequency import frequency_response, frequency_responses
from flexflight.analysis.response.reduction import step_response
from flexflight.analysis.stability.root_locus import root_locus
from flexflight.errors import ModelError
from flexflight.linearize import LinearModel
from flexflight.model.signals import SignalSet
from flexflight.report.frequency_plots import bode_overlay, root_locus_figure, step_comparison


def _oscillator(zeta: float) -> LinearModel:
    """ẍ + 2ζ·4ẋ + 16x = 16u; outputs x [rad] and ẋ [rad/s]."""
    return LinearModel(
        np.array([[0.0, 1.0], [-16.0, -8.0 * zeta]]),
        np.array([[0.0], [16.0]]),
        np.eye(2),
        np.zeros((2, 1)),
        SignalSet.of([("x", "rad", ""), ("x_dot", "rad/s", "")]),
        SignalSet.of([("u", "rad", "")]),
        SignalSet.of([("y", "rad", ""), ("y_dot", "rad/s", "")]),
    )


def test_bode_overlay_has_a_magnitude_and_phase_axis_per_output() -> None:
    omega = np.logspace(-1, 2, 50)
    models = {"a": _oscillator(0.1), "b": _oscillator(0.5)}
    responses = frequency_responses(models, "u", ["y", "y_dot"], omega)
    fig = bode_overlay(responses, ["y", "y_dot"], title="T", band=(0.1, 1.0))
    axes = fig.get_axes()
    assert len(axes) == 4  # row-major: |y|, |y_dot|, ∠y, ∠y_dot
    expected = frequency_response(models["b"], "u", "y_dot", frequencies=omega).magnitude_db()
    np.testing.assert_allclose(axes[1].get_lines()[1].get_ydata(), expected[0, 0])
    assert axes[1].get_ylabel() == "|y_dot/u| [dB re 1 rad/s per rad]"
    with pytest.raises(ModelError, match="positive"):
        bode_overlay(frequency_responses(models, "u", ["y"], [-1.0, 1.0]), ["y"], title="T")


def test_step_comparison_draws_each_response_per_unit_step() -> None:
    t = np.linspace(0, 3, 31)
    steps = {
        k: step_response(_oscillator(z), "u", times=t, amplitude=-2.0) for k, z in [("a", 0.1)]
    }
    (ax,) = step_comparison(steps, ["y"], title="T").get_axes()
    np.testing.assert_allclose(ax.get_lines()[0].get_ydata(), steps["a"].of("y") / 2.0)
    assert ax.get_ylabel() == "y per −u [rad per rad]"


def test_root_locus_figure_marks_the_crossing() -> None:
    # rate feedback with negative gain: ζ_cl = ζ + 2k crosses zero at k = −ζ/2
    locus = root_locus(_oscillator(0.1), "y_dot", "u", np.linspace(0.0, -0.1, 51))
    ax = root_locus_figure(locus, title="T", marked_gains=(-0.05,)).get_axes()[0]
    texts = [t.get_text() for t in ax.texts]
    assert texts.count("k=-0.05") == 2  # the gain mark on both branches of the pair
    assert "k=-0.05, ω=4 rad/s" in texts
