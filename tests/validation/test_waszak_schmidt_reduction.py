"""Residualization beats truncation at low frequency on the Waszak–Schmidt aircraft.

Reference: Waszak, M. R. and Schmidt, D. K., "Flight Dynamics of Aeroelastic
Vehicles", Journal of Aircraft 25(6), 1988, pp. 563–571: a model whose
elastic degrees of freedom are residualized (static-elastic corrections to
the rigid-body derivatives) reproduces the low-frequency response of the full
aeroelastic model, while simply truncating the elastic modes does not; the
same construction is seed 003 eqs 11–13 and its Fig. 16.

Quantity: max |Δ magnitude| [dB] of q/elevator and nz_pilot/elevator over
0.1–5 rad/s (phugoid to above the short period, below the first elastic mode
at 12.4 rad/s) relative to the full model with all four modes dynamic, at
the reference condition (200.6 m/s, 1524 m); and the DC-gain error of nz.

Tolerance: the paper states the finding qualitatively, so the test asserts
the ordering, with margins taken from the measured values (docs/reduction.md:
q 0.16 dB residualized vs 1.15 dB truncated; nz_pilot 0.25 dB vs 2.34 dB):
residualized below 0.5 dB, truncated above 1 dB, a factor of at least 4
between them. The DC gain of the residualized model is exact (closed form),
the truncated one misses the static deflection (measured −15.6 %).
"""

from __future__ import annotations

import numpy as np
import pytest

from flexflight import catalog
from flexflight.analysis.response.reduction import compare, residualize, truncate
from flexflight.assembly.options import ModeSelection
from flexflight.assembly.system import build_system
from flexflight.linearize import LinearModel, linearize
from flexflight.trim import TrimCondition, trim

MODES = ["mode1", "mode2", "mode3", "mode4"]
BAND = np.logspace(-1.0, np.log10(5.0), 200)  # [rad/s]
TIMES = np.linspace(0.0, 10.0, 501)  # [s]


@pytest.fixture(scope="module")
def full() -> LinearModel:
    system = build_system(catalog.load("waszak-schmidt"), modes=ModeSelection.dynamic())
    return linearize(system, trim(system, TrimCondition.level(200.6, 1524.0)))


@pytest.mark.parametrize("output", ["q", "nz_pilot"])
def test_residualized_model_matches_the_low_frequency_response_better(
    full: LinearModel, output: str
) -> None:
    residualized = compare(full, residualize(full, MODES), "elevator", output, BAND, TIMES)
    truncated = compare(full, truncate(full, MODES), "elevator", output, BAND, TIMES)
    assert residualized.max_magnitude_error_db < 0.5
    assert truncated.max_magnitude_error_db > 1.0
    assert truncated.max_magnitude_error_db > 4.0 * residualized.max_magnitude_error_db
    assert residualized.step_rms_error < truncated.step_rms_error


def test_residualized_dc_gain_is_exact_and_truncated_is_not(full: LinearModel) -> None:
    residualized = compare(full, residualize(full, MODES), "elevator", "nz_pilot", BAND, TIMES)
    truncated = compare(full, truncate(full, MODES), "elevator", "nz_pilot", BAND, TIMES)
    assert residualized.dc_gain_error == pytest.approx(0.0, abs=1e-9)
    assert truncated.dc_gain_error < -0.1
