"""The step sequence of seed 000's build-up (§III.E, Figs 4 and 6)."""

from __future__ import annotations

import pytest

from flexflight.assembly.options import ModeTreatment
from flexflight.errors import IdentificationError
from flexflight.studies.seed000.mode_buildup import buildup_selections


def test_rigid_then_quasi_static_then_dynamic_one_at_a_time() -> None:
    """Seed 000 Fig. 4 then Fig. 6: one mode changes per step, in the given order."""
    steps = buildup_selections(["mode2", "mode1", "mode3"], ["mode2"])
    assert [label for label, _ in steps] == [
        "rigid",
        "+qs mode2",
        "+qs mode1",
        "+qs mode3",
        "+dyn mode2",
    ]
    names = ("mode1", "mode2", "mode3", "mode4")
    treatments = [[s.treatment(m) for m in names] for _, s in steps]
    off, qs, dyn = ModeTreatment.OFF, ModeTreatment.QUASI_STATIC, ModeTreatment.DYNAMIC
    assert treatments[0] == [off] * 4
    assert treatments[2] == [qs, qs, off, off]
    assert treatments[4] == [qs, dyn, qs, off]


def test_dynamic_modes_must_be_among_the_modes() -> None:
    with pytest.raises(IdentificationError, match="mode4"):
        buildup_selections(["mode1"], ["mode4"])
