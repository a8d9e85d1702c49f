"""One onset type and one refinement (flexflight.analysis.stability.onset)."""

import math

import pytest

from flexflight.analysis.stability import flutter
from flexflight.analysis.stability.onset import Onset, refine_crossing


def test_refinement_finds_the_zero_of_the_real_part_and_counts_evaluations() -> None:
    calls: list[float] = []

    def root(speed: float) -> complex:
        calls.append(speed)
        return complex(math.log(speed / 30.0), 2.0 * speed)  # Re crosses zero at 30 m/s

    crossing = refine_crossing(root, 20.0, 40.0, 1e-9)
    assert crossing.speed == pytest.approx(30.0, abs=1e-8)
    assert crossing.value.imag == pytest.approx(60.0, abs=1e-6)
    assert crossing.bracket == (20.0, 40.0)
    assert crossing.evaluations == len(set(calls)) == len(calls)  # each speed once


def test_refinement_needs_a_bracket() -> None:
    with pytest.raises(ValueError):
        refine_crossing(lambda v: complex(v - 50.0, 1.0), 20.0, 40.0, 1e-6)


def test_the_aircraft_and_the_clamped_wing_share_the_onset_type() -> None:
    onset = Onset(
        "flutter", 31.0, 33.5, "elastic mode1", "destabilizing", False, (30.9, 31.1), 0.0, 7
    )
    assert flutter.Onset is Onset
    assert onset.to_dict()["type"] == "flutter" and onset.to_dict()["bracket"] == [30.9, 31.1]
    with pytest.warns(DeprecationWarning, match="Onset.type"):
        assert onset.kind == "flutter"
