"""``flexflight ident`` on a simulated log: the estimate matches the model and a fit runs."""

import json
from pathlib import Path

import numpy as np
import pandas as pd
import scipy.signal
from typer.testing import CliRunner

from flexflight.cli.main import app
from flexflight.simulate.inputs import log_sweep

runner = CliRunner()


def test_ident_estimates_and_fits_a_second_order_system(tmp_path):
    # ẍ + 2ζω ẋ + ω² x = ω² u with ζ = 0.3, ω = 3 rad/s; 120 s log sweep at 50 Hz
    zeta, omega = 0.3, 3.0
    times = np.arange(0.0, 120.0, 0.02)
    u = log_sweep(times, 1.0, 0.2, 20.0, 0.0, 120.0, fade=2.0)
    system = scipy.signal.lti([omega**2], [1.0, 2 * zeta * omega, omega**2])
    _, y, _ = scipy.signal.lsim(system, u, times)
    log = tmp_path / "log.csv"
    pd.DataFrame({"time": times, "elevator": u, "q": y}).to_csv(log, index=False)
    out = tmp_path / "ident.html"
    result = runner.invoke(
        app,
        ["ident", str(log), "--input", "elevator", "--output", "q", "--frequencies",
         "0.5:10:60", "--windows", "30,60", "--fit", "q/elevator:0/2", "--out", str(out),
         "--json"],
    )  # fmt: skip
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    pair = data["pairs"][0]
    w = np.array(data["frequencies"])
    exact = 20 * np.log10(np.abs(omega**2 / ((1j * w) ** 2 + 2 * zeta * omega * 1j * w + omega**2)))
    coherent = np.array(pair["coherence"]) > 0.99
    # noise-free data: windowing bias only, a fraction of a dB where coherence is high
    assert np.max(np.abs(np.array(pair["magnitude_db"])[coherent] - exact[coherent])) < 0.5
    assert out.exists()
    assert "fit" in data


STRUCTURE = """\
format: flexflight-model-structure
version: 1
states: [w, q]
inputs: [elevator]
outputs: [q, nz]
constants: {U0: 100.0}
parameters:
  Z_w: {value: -1.2, unit: 1/s}
  M_w: -0.05
  M_q: {value: -1.5, unit: 1/s}
  Z_de: -8.0
  M_de: -6.0
F:
  w: {w: Z_w, q: U0}
  q: {w: M_w, q: M_q}
G:
  w: {elevator: Z_de}
  q: {elevator: M_de}
H0:
  q: {q: 1}
H1:
  nz: {w: -0.10197}
H0_placeholder: {}
""".replace("H0_placeholder: {}\n", "")


def test_ident_structure_fit_output_error_and_verification(tmp_path):
    """A short-period structure file: the state-space fit and output error recover the truth
    of noisy simulated data (within 3 CR bounds, regression check of the CLI plumbing) and the
    held-out doublet verifies with TIC well inside the 0.25 guideline."""
    from flexflight.identify.structures.model_structure_file import loads_model_structure
    from flexflight.simulate.inputs import doublet

    truth = loads_model_structure(STRUCTURE, "truth.yaml")
    dt = 0.02
    sweep_t = np.arange(0.0, 90.0, dt)
    sweep = np.radians(1.0) * log_sweep(sweep_t, 1.0, 0.3, 12.0, 0.0, 90.0, fade=3.0)
    pulse_t = np.arange(0.0, 15.0, dt)
    pulse = np.radians(2.0) * doublet(pulse_t, 1.0, 1.0, 1.0)
    u = np.concatenate([sweep, pulse])
    times = np.arange(u.size) * dt
    y = np.vstack(
        [
            truth.simulate(None, sweep_t, sweep[:, None])[0],
            truth.simulate(None, pulse_t, pulse[:, None])[0],
        ]
    )
    rng = np.random.default_rng(3)
    y = y + rng.standard_normal(y.shape) * 0.02 * y.std(axis=0)
    log = tmp_path / "log.csv"
    pd.DataFrame({"time": times, "elevator": u, "q": y[:, 0], "nz": y[:, 1]}).to_csv(
        log, index=False
    )
    start = tmp_path / "start.yaml"
    start.write_text(
        STRUCTURE.replace("-1.2", "-1.5").replace("-0.05", "-0.07").replace("-6.0", "-4.5")
    )
    out = tmp_path / "ident.html"
    split = f"{sweep_t[-1] + dt / 2:.3f}"
    result = runner.invoke(
        app,
        ["ident", str(log), "--input", "elevator", "--output", "q,nz", "--frequencies",
         "0.3:15:80", "--windows", "15,30,45", "--maneuver", f"sweep=0:{split}",
         "--maneuver", f"doublet={split}:{times[-1]:.3f}", "--verify", "doublet",
         "--structure", str(start), "--output-error", "--out", str(out),
         "--plot", str(tmp_path / "fig" / "ident"), "--json"],
    )  # fmt: skip
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert data["maneuvers"] == {"identified": ["sweep"], "verified": ["doublet"]}
    values = truth.values
    for key in ("state_space", "output_error"):
        block = data[key]["parameters"]
        for name, true in zip(truth.parameter_names, values, strict=True):
            bound = block[name].get("cramer_rao_corrected", block[name]["cramer_rao"])
            assert abs(block[name]["value"] - true) < 3 * bound + 1e-3 * abs(true), (key, name)
    assert data["verification"]["theil"] < 0.1
    assert out.exists() and out.stat().st_size > 10_000
    written = {Path(p).name for p in data["figures"]}
    assert {"ident_frequency_responses.png", "ident_time_domain_verification.svg"} <= written


def test_ident_errors_name_the_option(tmp_path):
    log = tmp_path / "log.csv"
    pd.DataFrame({"time": [0.0, 0.1, 0.2], "u": [0, 1, 0], "y": [0, 1, 0]}).to_csv(log, index=False)
    result = runner.invoke(
        app, ["ident", str(log), "--input", "u", "--output", "y", "--maneuver", "bad=3:1"]
    )
    assert result.exit_code != 0
    assert "--maneuver 'bad=3:1'" in str(result.exception)
    result = runner.invoke(app, ["ident", str(log), "--input", "u", "--output", "y",
                                 "--output-error"])  # fmt: skip
    assert "--output-error needs --structure" in str(result.exception)


def test_compat_recovers_a_rate_bias_from_attitudes(tmp_path):
    """Attitudes integrated from known rates; the logged q carries a 0.01 rad/s bias (closed
    form: the Euler kinematics are exact, so the estimate matches to the integration error)."""
    from flexflight.identify.data.compatibility import euler_attitudes

    times = np.arange(0.0, 20.0, 0.02)
    p = 0.1 * np.sin(0.7 * times)
    q = 0.05 * np.cos(0.4 * times)
    r = 0.02 * np.sin(0.3 * times)
    phi, theta = euler_attitudes(times, p, q, r, 0.05, 0.03)
    log = tmp_path / "log.csv"
    frame = {"time": times, "p": p, "q_meas": q + 0.01, "r": r, "phi": phi, "theta": theta}
    pd.DataFrame(frame).to_csv(log, index=False)
    out = tmp_path / "compat.html"
    result = runner.invoke(
        app,
        ["compat", str(log), "--channels", "p,q=q_meas,r,phi,theta", "--out", str(out),
         "--json"],
    )  # fmt: skip
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert abs(data["parameters"]["q_bias"]["value"] - 0.01) < 1e-4
    assert out.exists() and data["file"] == str(out)  # it says what it wrote
