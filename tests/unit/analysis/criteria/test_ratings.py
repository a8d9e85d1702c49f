"""Rating scales: the seed 001 Table 5 wording and validation of recorded ratings."""

import pytest

from flexflight.analysis.criteria.ratings import record_rating, scale, scales
from flexflight.errors import ModelError


def test_scales_have_their_points():
    assert set(scales()) == {"cooper-harper", "pio", "rqr", "cir"}
    assert [p.value for p in scale("cooper-harper").points] == list(range(1, 11))
    assert [p.value for p in scale("pio").points] == list(range(1, 7))


def test_rqr_and_cir_wording_is_verbatim_from_seed_001_table_5():
    cir, rqr = scale("cir"), scale("rqr")
    assert cir.point(1).descriptor == (
        "Pilot does not alter control inputs as a result of aircraft flexibility"
    )
    assert cir.point(6).descriptor == (
        "Cockpit vibrations cause sustained involuntary control inputs or loss of control"
    )
    assert rqr.point(6).descriptor == "Cockpit vibrations cause abandonment of task"
    assert [p.assessment for p in rqr.points] == ["Acceptable"] * 2 + ["Marginal"] * 2 + [
        "Unacceptable"
    ] * 2
    assert [p.assessment for p in cir.points][:3] == ["Acceptable", "Marginal", "Unacceptable"]
    assert cir.confirmed and not scale("cooper-harper").confirmed


def test_recording_validates_against_the_scale():
    r = record_rating("cooper-harper", 4.5, pilot="B", task="landing")
    assert r.level == 2 and r.descriptor.startswith("minor but annoying")
    assert record_rating("cooper-harper", 3.5).level == 1  # the 3.5/6.5 split
    assert record_rating("pio", 5).level == 3
    assert record_rating("cir", 4).level is None
    for scale_name, value in (("cooper-harper", 11), ("cooper-harper", 4.25), ("rqr", 2.5)):
        with pytest.raises(ModelError, match="not on the scale"):
            record_rating(scale_name, value)
    with pytest.raises(ModelError, match="unknown rating scale"):
        record_rating("bedford", 3)
