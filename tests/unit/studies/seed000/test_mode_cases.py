"""Mode cases (seed 000 section IV, Table 2), the extended-flexible variant (section II.C,
eq. 6) and case responses of Geri (mAEWing1) at its nominal 23 m/s, 1000 ft."""

import json

import numpy as np
import pytest
from typer.testing import CliRunner

from flexflight import catalog
from flexflight.assembly.options import ModeTreatment
from flexflight.cli.main import app
from flexflight.errors import ModelError
from flexflight.simulate.inputs import doublet
from flexflight.studies.seed000.mode_cases import (
    EXTENDED_FLEXIBLE_SCALE,
    case_responses,
    extended_flexible,
    mode_cases,
)
from flexflight.trim import TrimCondition

DYN, QS, OFF = ModeTreatment.DYNAMIC, ModeTreatment.QUASI_STATIC, ModeTreatment.OFF
TIP = "nz_acc_tip_left_fwd"


@pytest.fixture(scope="module")
def geri():
    return catalog.load("mAEWing1")


def treatments(aircraft, case):
    return [case.selection.treatment(m) for m in aircraft.mode_names]


def test_cases_follow_table_2(geri):
    """Case k: listed modes 1..k dynamic ("QS + flex"), the other listed modes QS.

    Case 0 is the quasi-static aircraft, not the rigid one (Table 2's first row is all QS).
    """
    cases = mode_cases(geri)
    assert [c.name for c in cases] == [f"Case {k}" for k in range(7)]
    for k, case in enumerate(cases):
        assert treatments(geri, case) == [DYN] * k + [QS] * (6 - k)
        assert case.selection.frequency_scale == 1.0
    name, selection = cases[0]  # a (name, ModeSelection) pair
    assert name == "Case 0" and selection.treatment("mode1") is QS


def test_trailing_modes_stay_quasi_static_and_unlisted_modes_are_off(geri):
    """Seed 000 lists 14 modes, 9-14 quasi-static in every case: Cases 0-8. Here 4 of 5 listed
    modes may be dynamic, mode 5 stays QS, and the unlisted mode 4 is off."""
    order = ["mode2", "mode1", "mode3", "mode6", "mode5"]
    cases = mode_cases(geri, order, n_quasi_static=1, include_rigid=True)
    assert [c.name for c in cases] == ["rigid"] + [f"Case {k}" for k in range(5)]
    assert treatments(geri, cases[0]) == [OFF] * 6
    by_mode = [dict(zip(geri.mode_names, treatments(geri, c), strict=True)) for c in cases[1:]]
    for k, treatment in enumerate(by_mode):
        assert [treatment[m] for m in order] == [DYN] * k + [QS] * (5 - k)
        assert treatment["mode4"] is OFF
    with pytest.raises(ModelError, match="distinct modes"):
        mode_cases(geri, ["mode1", "mode1"])
    with pytest.raises(ModelError, match="n_quasi_static"):
        mode_cases(geri, n_quasi_static=7)


def test_extended_flexible_halves_every_frequency(geri):
    cases = extended_flexible(mode_cases(geri))
    assert EXTENDED_FLEXIBLE_SCALE == 0.5  # seed 000 eq. 6
    for k, case in enumerate(cases):
        assert case.name == f"Case {k}, extended flexible"
        assert case.selection.frequency_scale == 0.5
        assert all(case.selection.scale(m) == 0.5 for m in geri.mode_names)
        assert treatments(geri, case) == [DYN] * k + [QS] * (6 - k)


def test_tip_response_of_rigid_and_full_dynamic_cases_differ(geri):
    """A ±1 deg outboard_asym doublet (0.1 s pulses), 1 s, RK4 5 ms: the antisymmetric
    analogue of seed 000 Fig. 12. Geri's shapes have no lateral components, so n_z at a tip
    accelerometer shows the elastic modes, not n_y. Peak tip n_z deviations measured:
    rigid 0.282, Case 0 0.280, Case 3 0.277, Case 4 0.330, Case 6 0.334 — the antisymmetric
    wing bending (mode 4) adds ~17 % at the tip once it is dynamic; quasi-static, nothing.
    The margins below are a third or more of the measured differences."""
    cases = mode_cases(geri, include_rigid=True)
    chosen = [cases[i] for i in (0, 1, 4, 5, 7)]  # rigid, Case 0, 3, 4, 6
    responses = case_responses(
        geri,
        chosen,
        TrimCondition.level(23.0, 304.8),
        {"outboard_asym": lambda t: doublet(t, np.radians(1.0), 0.1, 0.1)},
        [TIP, "nz_acc_cb_fwd"],
        1.0,
    )
    assert [r.name for r in responses] == ["rigid", "Case 0", "Case 3", "Case 4", "Case 6"]
    assert responses[-1].history.output_names.names == (TIP, "nz_acc_cb_fwd")
    assert all(r.trim.converged for r in responses)
    peak = {
        r.name: np.max(np.abs(r.history.signal(TIP) - r.history.signal(TIP)[0])) for r in responses
    }
    assert peak["Case 6"] > 1.1 * peak["rigid"]
    assert abs(peak["Case 0"] - peak["rigid"]) < 0.02 * peak["rigid"]
    assert abs(peak["Case 6"] - peak["Case 4"]) < 0.25 * abs(peak["Case 4"] - peak["Case 3"])
    # the centre-body accelerometer sees far less of it (measured spread 0.0085 vs 0.052)
    cb = [np.max(np.abs(r.history.signal("nz_acc_cb_fwd") - 1.0)) for r in responses]
    assert np.ptp(cb) < 0.2 * (peak["Case 6"] - peak["rigid"])
    with pytest.raises(ModelError, match="no outputs"):
        case_responses(geri, chosen[:1], TrimCondition.level(23.0, 304.8), {}, ["nz_nowhere"], 1.0)


def test_cli_cases_lists_table_2_and_plots_overlays_with_non_si_input(tmp_path):
    """``flexflight cases`` (kept here with its library; the CLI suite is tests/unit/cli)."""
    runner = CliRunner()
    listed = runner.invoke(app, ["cases", "mAEWing1", "--extended", "--json"])
    assert listed.exit_code == 0, listed.output
    entries = json.loads(listed.stdout)["cases"]
    assert [e["name"] for e in entries[:8]] == ["rigid"] + [f"Case {k}" for k in range(7)]
    assert entries[2]["dynamic"] == ["mode1"] and entries[2]["quasi_static"][0] == "mode2"
    assert entries[-1]["frequency_scale"] == 0.5
    plot = tmp_path / "cases"
    args = ["cases", "mAEWing1", "--n-quasi-static", "5", "--no-rigid", "--speed", "45kt"]
    args += ["--altitude", "1000ft", "--amplitude", "0.5deg", "--duration", "0.3"]
    result = runner.invoke(app, [*args, "--json", "--plot", str(plot)])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert sorted(data["responses"]["step"]["peak_deviation"]) == ["Case 0", "Case 1"]
    assert data["responses"]["doublet"]["output"] == "ny_acc_cb_fwd"
    assert all(
        (tmp_path / f"cases_{kind}.{fmt}").exists()
        for kind in ("step", "doublet")
        for fmt in ("png", "svg")
    )
