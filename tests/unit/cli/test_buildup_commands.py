"""``flexflight buildup`` on a short simulated Waszak–Schmidt log (CLI plumbing; the method's
validation is tests/validation/test_waszak_schmidt_mode_buildup.py)."""

import json

import numpy as np
import pandas as pd
import pytest
from typer.testing import CliRunner

from flexflight import RK4, TrimCondition, build_system, catalog, simulate, trim
from flexflight.cli.main import app
from flexflight.errors import IdentificationError
from flexflight.simulate.inputs import doublet

runner = CliRunner()


def test_buildup_runs_the_steps_and_writes_figures(tmp_path):
    system = build_system(catalog.load("waszak-schmidt"))
    point = trim(system, TrimCondition.level(speed=150.0, altitude=3000.0))
    times = np.arange(0.0, 3.0 + 0.01, 0.02)
    command = doublet(times, np.radians(1.5), 0.5, 0.5)
    history = simulate(system, point, 3.0, {"elevator": command}, method=RK4(0.02), limits=False)
    log = tmp_path / "ws.csv"
    frame = {"time": history.times, "elevator": command}
    frame |= {name: history.signal(name) for name in ("q", "theta", "nz")}
    pd.DataFrame(frame).to_csv(log, index=False)
    result = runner.invoke(
        app,
        ["buildup", "waszak-schmidt", str(log), "--input", "elevator", "--output",
         "q,theta,nz", "--parameters", "Cm:alpha,Cm:control:elevator", "--modes", "mode1",
         "--dynamic", "1", "--speed", "150", "--altitude", "3000",
         "--plot", str(tmp_path / "bu"), "--json"],
    )  # fmt: skip
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert [s["label"] for s in data["steps"]] == ["rigid", "+qs mode1", "+dyn mode1"]
    assert len(data["figures"]) == 4
    bad = runner.invoke(
        app,
        ["buildup", "waszak-schmidt", str(log), "--input", "elevator", "--output", "q",
         "--parameters", "Cm:q", "--modes", "mode9"],
    )  # fmt: skip
    assert bad.exit_code != 0 and "mode9" in str(bad.exception)


def test_buildup_filter_error_reports_the_gust_intensity(tmp_path):
    """--process-noise gust_u,gust_w with the Dryden model: one shared σ (equal for both gusts,
    with its bound) in the JSON summary of every step, and a σ column in the report's table."""
    system = build_system(catalog.load("waszak-schmidt"))
    point = trim(system, TrimCondition.level(speed=150.0, altitude=3000.0))
    times = np.arange(0.0, 2.0 + 0.01, 0.02)
    command = doublet(times, np.radians(1.5), 0.5, 0.5)
    history = simulate(system, point, 2.0, {"elevator": command}, method=RK4(0.02), limits=False)
    noise = np.random.default_rng(4).normal(0.0, 1e-4, (times.size, 2))
    log = tmp_path / "ws.csv"
    frame = {"time": history.times, "elevator": command}
    frame |= {name: history.signal(name) + noise[:, i] for i, name in enumerate(("q", "nz"))}
    pd.DataFrame(frame).to_csv(log, index=False)
    arguments = ["buildup", "waszak-schmidt", str(log), "--input", "elevator", "--output",
                 "q,nz", "--parameters", "Cm:alpha", "--modes", "mode1", "--speed", "150",
                 "--altitude", "3000", "--process-noise", "gust_u,gust_w"]  # fmt: skip
    report = tmp_path / "buildup.html"
    result = runner.invoke(app, [*arguments, "--json", "--out", str(report)])
    assert result.exit_code == 0, result.output
    for step in json.loads(result.stdout)["steps"]:
        sigma = step["process_noise"]
        assert sigma["gust_u"] == sigma["gust_w"] and sigma["gust_u"]["cramer_rao"] > 0
    assert "σ gust_u" in report.read_text(encoding="utf-8")


def test_buildup_process_noise_must_be_an_unmeasured_system_input(tmp_path):
    times = np.arange(0.0, 1.0 + 0.01, 0.02)
    log = tmp_path / "ws.csv"
    pd.DataFrame({"time": times, "elevator": 0.0 * times, "q": 0.0 * times}).to_csv(log)
    bad = runner.invoke(
        app,
        ["buildup", "waszak-schmidt", str(log), "--input", "elevator", "--output", "q",
         "--parameters", "Cm:q", "--modes", "mode1", "--speed", "150", "--altitude", "3000",
         "--process-noise", "elevator"],
    )  # fmt: skip
    assert isinstance(bad.exception, IdentificationError)  # main maps it to exit status 2
    assert "not record inputs ['elevator']" in str(bad.exception)


@pytest.mark.parametrize(
    ("options", "message"),
    [
        (["--gust-model", "pink"], "--gust-model 'pink'"),
        (["--gust-intensity", "both"], "--gust-intensity 'both': expected 'shared' or"),
        (["--gust-model", "white", "--gust-intensity", "shared"], "needs --gust-model dryden"),
    ],
)
def test_buildup_gust_options_are_checked(tmp_path, options, message):
    times = np.arange(0.0, 1.0 + 0.01, 0.02)
    log = tmp_path / "ws.csv"
    pd.DataFrame({"time": times, "elevator": 0.0 * times, "q": 0.0 * times}).to_csv(log)
    bad = runner.invoke(
        app,
        ["buildup", "waszak-schmidt", str(log), "--input", "elevator", "--output", "q",
         "--parameters", "Cm:q", "--modes", "mode1", "--process-noise", "gust_w", *options],
    )  # fmt: skip
    assert bad.exception is not None and message in str(bad.exception)
