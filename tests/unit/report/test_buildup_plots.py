"""Mode build-up figures: parameter evolution and residuals (smoke tests).

A two-step build-up (rigid, + quasi-static mode1) of the Waszak–Schmidt aircraft on one
2 s elevator doublet simulated with the flexible aircraft itself (no noise); the checks are
that each figure draws what it was given and writes PNG and SVG.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from flexflight import RK4, TrimCondition, build_system, catalog, simulate, trim
from flexflight.errors import IdentificationError
from flexflight.identify.structures.aircraft_model import read_derivatives
from flexflight.identify.structures.parameterized_model import ManeuverRecord
from flexflight.report.buildup_plots import parameter_evolution, residual_figure
from flexflight.report.plots import save_figure
from flexflight.simulate.inputs import doublet
from flexflight.studies.seed000.mode_buildup import BuildupResult, mode_buildup

PARAMETERS = ("Cm:alpha", "Cm:q")
OUTPUTS = ("q", "nz")


@pytest.fixture(scope="module")
def buildup() -> tuple[BuildupResult, dict[str, float]]:
    aircraft = catalog.load("waszak-schmidt")
    condition = TrimCondition.level(speed=150.0, altitude=3000.0)
    truth = build_system(aircraft)
    dt = 0.02
    times = np.arange(0.0, 2.0 + dt / 2, dt)
    elevator = doublet(times, np.radians(1.0), 0.2, 0.5)
    history = simulate(
        truth,
        trim(truth, condition),
        times[-1],
        {"elevator": elevator},
        method=RK4(dt),
        limits=False,
    )
    outputs = np.column_stack([history.signal(o) for o in OUTPUTS])
    record = ManeuverRecord("doublet", times, elevator[:, None], outputs, ("elevator",), OUTPUTS)
    values = read_derivatives(truth, PARAMETERS)
    result = mode_buildup(
        aircraft,
        None,
        condition,
        [record],
        PARAMETERS,
        ("mode1",),
        inputs=("elevator",),
        outputs=OUTPUTS,
        start={name: 1.1 * value for name, value in values.items()},
        max_iterations=2,
    )
    return result, values


def test_parameter_evolution_draws_every_step(
    buildup: tuple[BuildupResult, dict[str, float]], tmp_path: Path
) -> None:
    result, truth = buildup
    fig = parameter_evolution(result, truth, title="WS build-up")
    axes = fig.axes
    assert len(axes) == len(PARAMETERS) + 1
    assert [t.get_text() for t in axes[-1].get_xticklabels()] == ["rigid", "+qs mode1"]
    assert axes[0].get_ylabel() == "Cm:alpha"
    assert any(np.allclose(line.get_ydata(), truth["Cm:alpha"]) for line in axes[0].lines)
    written = save_figure(fig, tmp_path / "evolution")
    assert [p.suffix for p in written] == [".png", ".svg"]
    assert all(p.stat().st_size > 0 for p in written)


def test_residual_figure_has_time_and_spectrum_per_output(
    buildup: tuple[BuildupResult, dict[str, float]], tmp_path: Path
) -> None:
    result, _ = buildup
    fig = residual_figure(result, title="WS residuals", units={"q": "rad/s"})
    assert len(fig.axes) == 2 * len(OUTPUTS)
    assert fig.axes[0].get_ylabel() == "q residual [rad/s]"
    assert len(fig.axes[0].lines) == 2  # rigid and final step
    written = save_figure(fig, tmp_path / "residuals")
    assert [p.suffix for p in written] == [".png", ".svg"]


def test_unknown_step_and_maneuver_are_named(
    buildup: tuple[BuildupResult, dict[str, float]],
) -> None:
    result, _ = buildup
    with pytest.raises(IdentificationError, match=r"'\+dyn mode1'"):
        residual_figure(result, title="x", steps=["+dyn mode1"])
    with pytest.raises(IdentificationError, match="'3211'"):
        residual_figure(result, title="x", maneuver="3211")
