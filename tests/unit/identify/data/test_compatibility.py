"""Data compatibility check: flight-path reconstruction with biases and scale factors."""

from __future__ import annotations

import numpy as np
import pytest

import flexflight
from flexflight.core.atmosphere import G0
from flexflight.errors import IdentificationError
from flexflight.identify.data.compatibility import compatibility_check, euler_attitudes
from flexflight.model.flight_data import FlightData
from flexflight.simulate.inputs import doublet

DURATION, STEP = 30.0, 0.02  # [s]: a 30 s record at 50 Hz
TRUTH = {
    "p_bias": 0.002,  # rad/s
    "q_bias": -0.001,
    "r_bias": 0.0015,
    "ax_bias": 0.05,  # m/s²
    "ay_bias": -0.03,
    "az_bias": 0.08,
    "alpha_scale": 0.05,  # -
    "alpha_bias": 0.01,  # rad
    "beta_scale": -0.04,
    "beta_bias": 0.005,
    "speed_bias": 1.0,  # m/s
}
NOISE = {"p": 2e-4, "q": 2e-4, "r": 2e-4, "ax": 0.01, "ay": 0.01, "az": 0.01}
NOISE |= {"speed": 0.1, "alpha": 1e-3, "beta": 1e-3, "phi": 1e-3, "theta": 1e-3, "psi": 1e-3}
NOISE |= {"h": 0.3}  # standard deviations [SI] of white sensor noise


@pytest.fixture(scope="module")
def true_channels() -> dict[str, np.ndarray]:
    """boeing-747 at 230 m/s, 6000 m: elevator, aileron and rudder doublets (nonlinear sim)."""
    system = flexflight.build_system(flexflight.catalog.load("boeing-747"))
    point = flexflight.trim(system, flexflight.TrimCondition.level(speed=230.0, altitude=6000.0))
    history = flexflight.simulate(
        system,
        point,
        DURATION,
        {
            "elevator": lambda t: doublet(t, 0.03, 2.0, 2.0),
            "aileron": lambda t: doublet(t, 0.05, 8.0, 2.0),
            "rudder": lambda t: doublet(t, 0.03, 14.0, 2.0),
        },
        method=flexflight.RK4(step=STEP),
    )
    names = ("p", "q", "r", "phi", "theta", "psi", "alpha", "beta", "speed", "h")
    channels = {n: history.signal(n) for n in names}
    channels["times"] = history.times
    # Specific force from the load factors: n = (f_x, f_y, -f_z)/g0.
    channels["ax"] = G0 * history.signal("nx")
    channels["ay"] = G0 * history.signal("ny")
    channels["az"] = -G0 * history.signal("nz")
    return channels


def _flight_data(channels: dict[str, np.ndarray]) -> FlightData:
    values = {n: v for n, v in channels.items() if n != "times"}
    return FlightData(channels["times"], values, dict.fromkeys(values, "SI"))


def _corrupted(channels: dict[str, np.ndarray]) -> FlightData:
    rng = np.random.default_rng(1)
    measured = {"times": channels["times"]}
    for name, values in channels.items():
        if name == "times":
            continue
        scale = TRUTH.get(f"{name}_scale", 0.0)
        measured[name] = (
            (1.0 + scale) * values
            + TRUTH.get(f"{name}_bias", 0.0)
            + NOISE[name] * rng.standard_normal(values.size)
        )
    return _flight_data(measured)


def test_recovers_injected_biases_and_scale_factors(true_channels: dict[str, np.ndarray]) -> None:
    """Regression against injected truth: the boeing-747 nonlinear simulation gives true data.

    Eleven sensor errors are injected with white noise (table above) and estimated with the
    initial states. Output noise alone makes the estimate unbiased with the quoted standard
    errors, so air-data and accelerometer errors must lie within 5 σ (5 rather than 3: the
    standard errors come from a linearisation and the Heun-integrated model differs slightly
    from the RK4 truth). Gyro noise is integrated into the reconstruction as a random walk,
    which the output-error standard errors ignore; the rate biases are then checked against
    the error of the mean gyro noise over the record, 3 σ_g √(Δt/T) (≈ 1.5e-5 rad/s), when
    that is larger. The speed scale factor is not estimated: V stays within 230 ± 1 m/s, so
    k_V·V cannot be told from b_V. After the fit every residual is at the noise level.
    """
    result = compatibility_check(_corrupted(true_channels), free=list(TRUTH))
    floor = 3.0 * NOISE["p"] * np.sqrt(STEP / DURATION)
    for name, truth in TRUTH.items():
        estimate, error = result.estimate(name)
        allowed = max(5.0 * error, floor if name[0] in "pqr" else 0.0)
        assert abs(estimate - truth) < allowed, (name, estimate, truth, error)
    for output, rms in result.residual_rms_after.items():
        assert rms == pytest.approx(NOISE[output], rel=0.1), output
        assert result.residual_rms_before[output] > 2.0 * rms, output
    assert result.consistent


def test_consistent_data_reconstruct_to_round_off(true_channels: dict[str, np.ndarray]) -> None:
    """Limiting case: noise-free simulated data are kinematically consistent.

    The biases come out near zero and the residuals are far below any sensor noise; the
    remaining error is the difference between the Heun reconstruction at 50 Hz and the RK4
    simulation (below 1e-4 rad, 0.01 m/s, 0.01 m here; regression bounds with margin).
    """
    result = compatibility_check(_flight_data(true_channels))
    for name in ("p_bias", "q_bias", "r_bias"):
        assert abs(result.estimate(name)[0]) < 1e-6
    after = result.residual_rms_after
    assert max(after[n] for n in ("alpha", "beta", "phi", "theta", "psi")) < 1e-4
    assert after["speed"] < 1e-2 and after["h"] < 1e-2
    assert result.consistent


def test_missing_channel_names_it_and_lists_available(
    true_channels: dict[str, np.ndarray],
) -> None:
    """Without accelerometers the translational kinematics cannot be integrated."""
    channels = {n: v for n, v in true_channels.items() if n != "az"}
    with pytest.raises(IdentificationError, match=r"'az'.*available: \['alpha'"):
        compatibility_check(_flight_data(channels), outputs=["speed", "alpha"])
    with pytest.raises(IdentificationError, match="alpha_scale"):
        compatibility_check(_flight_data(true_channels), outputs=["phi"], free=["alpha_scale"])


def test_rate_biases_from_attitudes_only() -> None:
    """Closed form: attitudes integrated from known rates; p, q, r measured with biases.

    Moved from the preprocessing tests. With φ and θ only, the Euler kinematics alone are
    integrated (no accelerometers needed); the same Heun scheme generates and reconstructs the
    data, so the biases are recovered to the optimiser tolerance (2e-4 rad/s bound kept).
    """
    times = np.arange(0.0, 20.0, 0.01)
    p_true = 0.2 * np.sin(0.8 * times)
    q_true = 0.05 * np.cos(0.5 * times)
    r_true = 0.03 * np.sin(0.3 * times)
    phi, theta = euler_attitudes(times, p_true, q_true, r_true, 0.1, 0.05)
    bias = np.array([0.01, -0.005, 0.003])  # rad/s
    channels = {"p": p_true + bias[0], "q": q_true + bias[1], "r": r_true + bias[2]}
    channels |= {"phi": phi, "theta": theta}
    result = compatibility_check(FlightData(times, channels, dict.fromkeys(channels, "rad")))
    estimates = [result.estimate(f"{s}_bias")[0] for s in "pqr"]
    np.testing.assert_allclose(estimates, bias, atol=2e-4)
    for output in ("phi", "theta"):
        assert result.residual_rms_after[output] < 1e-3 * result.residual_rms_before[output]
