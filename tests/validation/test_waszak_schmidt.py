"""Waszak–Schmidt generic elastic aircraft against seed 001 (Schmidt), case study 1.

Reference: seed 001, "Modeling and Simulation of Flexible Flight Vehicles",
case study 1, text on Fig. 2 (pitch rate to elevator frequency response of
the elastic vehicle): "Note that the short-period modal frequency near
2 rad/s and the first aeroelastic modal frequency near 2 Hz are evident."

Quantity: frequencies of the local maxima of |q/elevator(jω)| of the model
with all four modes dynamic, at the reference condition (Mach 0.6,
200.6 m/s, 1524 m).

Tolerance: the paper gives the two frequencies only as "near" values read off
a plot, and the catalog's coefficients are readings of garbled tables (see
the catalog's provenance), so the test checks where each peak lies, not its
digits. Short period: 1.5–2.5 rad/s (2 rad/s ± 25 %). First aeroelastic mode:
11–14 rad/s (1.75–2.23 Hz, 2 Hz = 12.6 rad/s ± 12 %); the upper bound stays
below the second mode (in vacuo 14.1 rad/s), so a peak there cannot stand in
for the first.
"""

from __future__ import annotations

import numpy as np
import pytest
from numpy.typing import NDArray

from flexflight import catalog
from flexflight.analysis.response.frequency import frequency_response
from flexflight.assembly.options import ModeSelection
from flexflight.assembly.system import build_system
from flexflight.linearize import LinearModel, linearize
from flexflight.trim import TrimCondition, trim

OMEGA = np.logspace(np.log10(0.5), np.log10(30.0), 4001)  # [rad/s], 0.1 % spacing


@pytest.fixture(scope="module")
def dynamic_model() -> LinearModel:
    system = build_system(catalog.load("waszak-schmidt"), modes=ModeSelection.dynamic())
    return linearize(system, trim(system, TrimCondition.level(200.6, 1524.0)))


def _peaks(magnitude: NDArray[np.float64]) -> NDArray[np.float64]:
    """Frequencies [rad/s] of the strict interior local maxima of ``magnitude``."""
    inner = (magnitude[1:-1] > magnitude[:-2]) & (magnitude[1:-1] > magnitude[2:])
    return OMEGA[1:-1][inner]


@pytest.mark.parametrize(
    ("mode", "low", "high"),
    [("short period", 1.5, 2.5), ("first aeroelastic mode", 11.0, 14.0)],
)
def test_pitch_rate_response_peaks_at_short_period_and_first_elastic_mode(
    dynamic_model: LinearModel, mode: str, low: float, high: float
) -> None:
    response = frequency_response(dynamic_model, "elevator", "q", frequencies=OMEGA)
    magnitude = np.abs(response.of("q", "elevator"))
    peaks = _peaks(magnitude)
    assert np.any((peaks >= low) & (peaks <= high)), f"no {mode} peak; peaks at {peaks} rad/s"
