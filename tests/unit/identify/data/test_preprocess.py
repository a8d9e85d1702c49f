"""Preprocessing: resample, detrend, low-pass, segment/concatenate."""

from __future__ import annotations

import numpy as np
import pytest

from flexflight.identify.data.preprocess import (
    concatenate,
    detrend,
    lowpass,
    resample,
    segment,
)
from flexflight.model.flight_data import FlightData, Maneuver

TIMES = np.arange(0.0, 20.0, 0.01)


def _data(**channels: np.ndarray) -> FlightData:
    return FlightData(TIMES, channels, dict.fromkeys(channels, "rad"), (Maneuver("m", 5.0, 10.0),))


def test_resample_detrend_lowpass() -> None:
    data = _data(x=2.0 + 0.5 * TIMES + np.sin(TIMES))
    coarse = resample(data, 20.0)
    assert coarse.sample_interval == pytest.approx(0.05)
    np.testing.assert_allclose(
        coarse.channel("x"), 2.0 + 0.5 * coarse.times + np.sin(coarse.times), atol=1e-4
    )
    flat = detrend(_data(x=2.0 + 0.5 * TIMES), "linear")
    assert np.max(np.abs(flat.channel("x"))) < 1e-10
    # 1 rad/s passes a 10 rad/s zero-phase low-pass unchanged (no lag); 100 rad/s is removed.
    mixed = _data(x=np.sin(TIMES) + np.sin(100.0 * TIMES))
    filtered = lowpass(mixed, 10.0).channel("x")
    interior = slice(200, -200)  # away from filtfilt's edge transients
    np.testing.assert_allclose(filtered[interior], np.sin(TIMES)[interior], atol=5e-3)


def test_segment_and_concatenate() -> None:
    data = _data(x=np.ones_like(TIMES))
    part = segment(data, "m")
    assert part.times[0] == pytest.approx(5.0) and part.times[-1] == pytest.approx(10.0)
    joined = concatenate([part, part])
    assert joined.times.size == 2 * part.times.size
    assert np.max(np.abs(joined.channel("x"))) < 1e-12  # each record detrended
