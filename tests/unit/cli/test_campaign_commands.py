"""``flexflight campaign`` writes a netCDF log whose maneuvers ``flexflight ident`` reads back."""

import json

import numpy as np
import pytest
from typer.testing import CliRunner

from flexflight.cli.main import app
from flexflight.identify.frequency_domain.frequency_response import WindowLengthWarning
from flexflight.io.flight_logs import read_netcdf, write_netcdf
from flexflight.model.flight_data import FlightData, Maneuver

runner = CliRunner()


def test_netcdf_round_trip_keeps_units_and_maneuvers(tmp_path):
    times = np.arange(0.0, 10.0, 0.1)
    data = FlightData(
        times,
        {"p": np.sin(times), "beta": 0.01 * np.cos(times)},
        {"p": "rad/s", "beta": "rad"},
        (Maneuver("a", 0.0, 4.0), Maneuver("b", 4.0, 9.9)),
        {"source": "test"},
    )
    path = write_netcdf(data, tmp_path / "log.nc")
    back = read_netcdf(path, {"p": "p", "beta": "beta"})
    assert back.maneuvers == data.maneuvers
    assert dict(back.units) == {"p": "1/s", "beta": "rad"}  # the reader's SI unit names
    np.testing.assert_array_equal(back.channel("p"), data.channel("p"))


def test_campaign_log_feeds_ident(tmp_path):
    log = tmp_path / "wb.nc"
    chosen = "automated_rudder_sweep_1,automated_rudder_sweep_2,manual_pedal_doublet_1"
    result = runner.invoke(
        app, ["campaign", "seed002", "--out", str(log), "--maneuvers", chosen, "--json"]
    )
    assert result.exit_code == 0, result.output
    summary = json.loads(result.stdout)
    assert [m["name"] for m in summary["maneuvers"]] == chosen.split(",")
    with pytest.warns(WindowLengthWarning, match="11/"):  # 80 s < 11/(ζω) = 90 s: told
        result = runner.invoke(
            app,
            ["ident", str(log), "--input", "rudder", "--output", "beta,r", "--verify",
             "manual_pedal_doublet_1", "--windows", "40,80", "--frequencies", "0.5:5:30",
             "--mode", "0.107:1.14", "--json"],
        )  # fmt: skip
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert data["maneuvers"]["identified"] == chosen.split(",")[:2]
    assert data["window_check_passed"] is False and "over-predicted" in data["warnings"][0]
    coherence = np.array(data["pairs"][0]["coherence"], dtype=float)
    assert np.nanmax(coherence) > 0.9
