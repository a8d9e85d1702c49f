"""Data compatibility check: flight-path reconstruction by output-error least squares.

The measured body rates p, q, r and specific forces a_x, a_y, a_z (accelerometers at the c.g.)
drive the rigid-body kinematics (Klein & Morelli 2006 ch. 10; Jategaonkar 2015 ch. 10; SIDPAC
``compat.m`` and Jategaonkar's test cases 22/32/33, note §1a)::

    u̇ = r v − q w − g sinθ + a_x
    v̇ = p w − r u + g cosθ sinφ + a_y
    ẇ = q u − p v + g cosθ cosφ + a_z
    φ̇ = p + (q sinφ + r cosφ) tanθ,   θ̇ = q cosφ − r sinφ,   ψ̇ = (q sinφ + r cosφ) / cosθ
    ḣ = u sinθ − v sinφ cosθ − w cosφ cosθ

with every sensor ``measured = true + bias`` (constant biases of p, q, r, a_x, a_y, a_z). The
reconstructed states give the outputs through the measurement equations
``V_m = (1 + k_V) V + b_V``, ``α_m = (1 + k_α) α + b_α``, ``β_m = (1 + k_β) β + b_β`` with
``V = |(u, v, w)|``, ``α = atan2(w, u)``, ``β = asin(v/V)``, and φ, θ, ψ, h directly.

The free biases, scale factors and the initial conditions that the matched outputs determine
are estimated by ``scipy.optimize.least_squares`` on the residuals of the outputs present, each
weighted by its noise level (first from the first differences, then from the residuals of a first
fit: the relaxation step of maximum-likelihood output error, note §2.7). Standard errors are
``sqrt(diag((JᵀJ)⁻¹))`` of the weighted Jacobian at the solution.

Not modelled: accelerometers away from the c.g. (the ω×(ω×r) + ω̇×r correction) and the
lever-arm terms of the air-data vanes; move such data to the c.g. first. Wind is taken as zero
(air-relative equals inertial velocity).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy import optimize

from flexflight.core.atmosphere import G0
from flexflight.errors import IdentificationError
from flexflight.model.flight_data import FlightData

FloatArray = NDArray[np.float64]

RATES = ("p", "q", "r")
ACCELERATIONS = ("ax", "ay", "az")
AIR_DATA = ("speed", "alpha", "beta")
OUTPUTS = (*AIR_DATA, "phi", "theta", "psi", "h")
"""Outputs the reconstruction can be matched against (flight-data quantity names)."""

PARAMETERS = (
    *(f"{s}_bias" for s in (*RATES, *ACCELERATIONS)),
    "u0",
    "v0",
    "w0",
    "phi0",
    "theta0",
    "psi0",
    "h0",
    *(f"{s}_{kind}" for s in AIR_DATA for kind in ("scale", "bias")),
)
"""All parameters: sensor biases (SI), initial states [m/s, rad, m], air-data scales [-], biases."""

_TYPICAL = dict(
    zip(PARAMETERS, (1e-3,) * 3 + (1e-2,) * 3 + (1.0,) * 3 + (1e-2,) * 3 + (1.0,), strict=False)
) | {"speed_scale": 1e-2, "speed_bias": 0.1, "alpha_scale": 1e-2, "alpha_bias": 1e-3}
_TYPICAL |= {"beta_scale": 1e-2, "beta_bias": 1e-3}
"""Typical magnitude of each parameter (SI), for x_scale and finite-difference steps."""

CONSISTENT_RATIO = 3.0
"""Verdict: consistent when every residual RMS is at most this multiple of its noise level."""


@dataclass(frozen=True)
class CompatibilityResult:
    """Outcome of a flight-path reconstruction.

    Parameters
    ----------
    parameter_names
        Names of the estimated parameters (from :data:`PARAMETERS`).
    estimates, standard_errors
        Their values and standard errors (SI: rad/s, m/s², m/s, rad, m; scale factors [-]).
    parameters
        Every parameter of :data:`PARAMETERS` used in the final reconstruction (fixed ones
        at their set values).
    times
        Sample times [s].
    measured, reconstructed
        Output name → measured values and the model outputs with the estimated parameters.
    attitudes
        Reconstructed φ, θ, ψ [rad] by name (also when not matched).
    residual_rms_before, residual_rms_after
        Output name → RMS of measured minus reconstructed (SI units of the output), with the
        starting parameters (no biases, no scale errors) and with the estimates.
    noise_level
        Output name → noise standard deviation estimated from first differences (SI).
    consistent
        True when every residual RMS after the fit is at most :data:`CONSISTENT_RATIO` times
        the noise level.
    verdict
        One line per output: residual RMS, noise level and their ratio.
    """

    parameter_names: tuple[str, ...]
    estimates: FloatArray
    standard_errors: FloatArray
    parameters: Mapping[str, float]
    times: FloatArray
    measured: Mapping[str, FloatArray]
    reconstructed: Mapping[str, FloatArray]
    attitudes: Mapping[str, FloatArray]
    residual_rms_before: Mapping[str, float]
    residual_rms_after: Mapping[str, float]
    noise_level: Mapping[str, float]
    consistent: bool
    verdict: str

    def estimate(self, name: str) -> tuple[float, float]:
        """Estimate and standard error of parameter ``name``."""
        if name not in self.parameter_names:
            raise IdentificationError(
                f"parameter {name!r} was not estimated; estimated: {list(self.parameter_names)}"
            )
        k = self.parameter_names.index(name)
        return float(self.estimates[k]), float(self.standard_errors[k])


def _integrate(
    times: FloatArray, drive: Mapping[str, FloatArray], x: FloatArray, translational: bool
) -> FloatArray:
    """Heun integration of the kinematics for a batch of parameter vectors.

    ``drive`` holds the measured p, q, r (and a_x, a_y, a_z when ``translational``) [SI];
    ``x`` the parameters in :data:`PARAMETERS` order, shape (m, n_par). Returns the states
    (u, v, w, φ, θ, ψ, h), shape (m, n_t, 7); u, v, w, h stay at their initial values when not
    ``translational``.
    """
    index = {name: k for k, name in enumerate(PARAMETERS)}
    sensors = (*RATES, *ACCELERATIONS) if translational else RATES
    corrected = {s: drive[s][:, None] - x[None, :, index[f"{s}_bias"]] for s in sensors}
    zero = np.zeros((times.size, x.shape[0]))
    p, q, r = corrected["p"], corrected["q"], corrected["r"]
    ax, ay, az = (corrected.get(s, zero) for s in ACCELERATIONS)

    def rate(k: int, s: FloatArray) -> FloatArray:
        u, v, w, phi, theta = s[0], s[1], s[2], s[3], s[4]
        sp, cp, st, ct = np.sin(phi), np.cos(phi), np.sin(theta), np.cos(theta)
        turn = q[k] * sp + r[k] * cp
        euler = [p[k] + turn * st / ct, q[k] * cp - r[k] * sp, turn / ct]
        if not translational:
            return np.stack([zero[0], zero[0], zero[0], *euler, zero[0]])
        return np.stack(
            [
                r[k] * v - q[k] * w - G0 * st + ax[k],
                p[k] * w - r[k] * u + G0 * ct * sp + ay[k],
                q[k] * u - p[k] * v + G0 * ct * cp + az[k],
                *euler,
                u * st - v * sp * ct - w * cp * ct,
            ]
        )

    first = index["u0"]
    states = np.empty((times.size, 7, x.shape[0]))
    states[0] = x[:, first : first + 7].T
    for k in range(times.size - 1):
        h = times[k + 1] - times[k]
        d1 = rate(k, states[k])
        d2 = rate(k + 1, states[k] + h * d1)
        states[k + 1] = states[k] + 0.5 * h * (d1 + d2)
    return np.transpose(states, (2, 0, 1))


def _outputs(states: FloatArray, x: FloatArray, names: Sequence[str]) -> FloatArray:
    """Measurement equations: the named outputs, shape (m, n_t, n_out)."""
    index = {name: k for k, name in enumerate(PARAMETERS)}
    u, v, w = states[..., 0], states[..., 1], states[..., 2]
    speed = np.sqrt(u * u + v * v + w * w)
    true = {
        "speed": speed,
        "alpha": np.arctan2(w, u),
        "beta": np.arcsin(np.clip(v / np.where(speed > 0, speed, 1.0), -1.0, 1.0)),
        "phi": states[..., 3],
        "theta": states[..., 4],
        "psi": states[..., 5],
        "h": states[..., 6],
    }
    columns = []
    for name in names:
        value = true[name]
        if name in AIR_DATA:
            scale = x[:, index[f"{name}_scale"], None]
            value = (1.0 + scale) * value + x[:, index[f"{name}_bias"], None]
        columns.append(value)
    return np.stack(columns, axis=-1)


def euler_attitudes(
    times: FloatArray,
    p: FloatArray,
    q: FloatArray,
    r: FloatArray,
    phi0: float,
    theta0: float,
) -> tuple[FloatArray, FloatArray]:
    """Integrate φ̇ = p + (q sinφ + r cosφ) tanθ, θ̇ = q cosφ − r sinφ (Heun, per sample).

    Rates in rad/s, sampled at ``times`` [s]; returns φ, θ [rad].
    """
    x = np.zeros((1, len(PARAMETERS)))
    x[0, PARAMETERS.index("phi0")], x[0, PARAMETERS.index("theta0")] = phi0, theta0
    states = _integrate(np.asarray(times, dtype=float), {"p": p, "q": q, "r": r}, x, False)
    return states[0, :, 3], states[0, :, 4]


def _noise_level(values: FloatArray) -> float:
    """White-noise standard deviation from first differences (smooth signal assumed)."""
    return float(np.std(np.diff(values)) / np.sqrt(2.0))


def _default_free(outputs: Sequence[str], translational: bool) -> tuple[str, ...]:
    sensors = (*RATES, *ACCELERATIONS) if translational else RATES
    return (*(f"{s}_bias" for s in sensors), *(f"{o}_bias" for o in outputs if o in AIR_DATA))


def compatibility_check(
    data: FlightData,
    outputs: Sequence[str] | None = None,
    free: Sequence[str] | None = None,
    channels: Mapping[str, str] | None = None,
    fixed: Mapping[str, float] | None = None,
) -> CompatibilityResult:
    """Reconstruct the flight path from rates and accelerations and estimate sensor errors.

    Parameters
    ----------
    data
        Flight data in SI: rates [rad/s], specific forces [m/s²] (accelerometers at the c.g.),
        speed [m/s], α, β, φ, θ, ψ [rad], h [m].
    outputs
        Outputs to match, from :data:`OUTPUTS`; default: those present in the data. The
        translational kinematics (and the accelerometer channels) are used only when speed,
        α, β or h is matched; otherwise only the Euler kinematics are integrated.
    free
        Sensor biases and air-data scale factors/biases to estimate, from :data:`PARAMETERS`
        (``"q_bias"``, ``"alpha_scale"``); default: biases of the rates, of the accelerometers
        (when used) and of each matched air-data output. Initial states are estimated when the
        matched outputs determine them (u0, v0, w0 with the translational kinematics, φ0, θ0
        always, ψ0 with ψ, h0 with h).
    channels
        Quantity → channel name in ``data`` for the names that differ
        (``{"speed": "tas", "ax": "ax_cg"}``); quantities are :data:`RATES`,
        :data:`ACCELERATIONS` and :data:`OUTPUTS`.
    fixed
        Values [SI] of parameters that are not free (default 0; initial states that are not
        estimated start from the measured outputs at the first sample, else 0).

    Returns
    -------
    CompatibilityResult
        Estimates with standard errors, reconstructed outputs, residuals and a verdict.

    Raises
    ------
    IdentificationError
        For a missing channel (naming it and listing the available ones), an unknown output
        or parameter, or a free scale factor/bias of an output that is not matched.
    """
    mapping = {name: name for name in (*RATES, *ACCELERATIONS, *OUTPUTS)} | dict(channels or {})
    if outputs is None:
        outputs = tuple(o for o in OUTPUTS if mapping[o] in data.channels)
    unknown = [o for o in outputs if o not in OUTPUTS]
    if unknown or not outputs:
        raise IdentificationError(
            f"outputs {list(outputs)} must be a non-empty subset of {list(OUTPUTS)}"
        )
    translational = any(o in (*AIR_DATA, "h") for o in outputs)

    def channel(quantity: str) -> FloatArray:
        name = mapping[quantity]
        if name not in data.channels:
            raise IdentificationError(
                f"compatibility check needs channel {name!r} ({quantity}); "
                f"available: {sorted(data.channels)}"
            )
        return data.channels[name]

    drive = {s: channel(s) for s in (*RATES, *(ACCELERATIONS if translational else ()))}
    measured = {o: channel(o) for o in outputs}
    free = tuple(_default_free(outputs, translational) if free is None else free)
    for name in (*free, *(fixed or {})):
        if name not in PARAMETERS:
            raise IdentificationError(f"unknown parameter {name!r}; choose from {PARAMETERS}")
        sensor = name.rsplit("_", 1)[0]
        if sensor in AIR_DATA and sensor not in outputs:
            raise IdentificationError(f"parameter {name!r} needs output {sensor!r} to be matched")
        if sensor in ACCELERATIONS and not translational:
            raise IdentificationError(
                f"parameter {name!r} needs the translational kinematics: match speed, alpha, "
                "beta or h"
            )

    start = _starting_values(measured, translational, fixed or {})
    estimated = [*free]
    estimated += [s for s in ("u0", "v0", "w0") if translational]
    estimated += ["phi0", "theta0"]
    estimated += [s for s, o in (("psi0", "psi"), ("h0", "h")) if o in outputs]
    names = tuple(n for n in dict.fromkeys(estimated) if n in free or n not in (fixed or {}))
    columns = [PARAMETERS.index(n) for n in names]
    scales = np.array([_TYPICAL[n] for n in names])
    t = data.times
    target: FloatArray = np.stack([measured[o] for o in outputs], axis=-1)

    def model(batch: FloatArray) -> FloatArray:
        x = np.repeat(start[None], batch.shape[0], axis=0)
        x[:, columns] = batch
        return _outputs(_integrate(t, drive, x, translational), x, outputs)

    noise = {o: max(_noise_level(measured[o]), 1e-12) for o in outputs}
    weights: FloatArray = 1.0 / np.array([noise[o] for o in outputs])
    x0 = start[columns]

    def residual(z: FloatArray) -> FloatArray:
        weighted: FloatArray = (model(z[None])[0] - target) * weights
        return weighted.ravel()

    def jacobian(z: FloatArray) -> FloatArray:
        steps = 1e-6 * np.maximum(np.abs(z), scales)
        batch = np.vstack([z, z + np.diag(steps)])
        values = (model(batch) - target) * weights
        derivative: FloatArray = (values[1:] - values[0]).reshape(len(z), -1) / steps[:, None]
        return derivative.T

    before = model(x0[None])[0]
    solution = optimize.least_squares(residual, x0, jac=jacobian, x_scale=scales)
    rms = np.sqrt(np.mean((model(solution.x[None])[0] - target) ** 2, axis=0))
    weights[:] = 1.0 / np.maximum(rms, 1e-12)  # relaxation: weights from the first fit's residuals
    solution = optimize.least_squares(residual, solution.x, jac=jacobian, x_scale=scales)
    covariance = np.linalg.pinv(solution.jac.T @ solution.jac)
    final = start.copy()
    final[columns] = solution.x
    states = _integrate(t, drive, final[None], translational)[0]
    after = _outputs(states[None], final[None], outputs)[0]
    rms_before = {
        o: float(np.sqrt(np.mean((before[:, k] - target[:, k]) ** 2)))
        for k, o in enumerate(outputs)
    }
    rms_after = {
        o: float(np.sqrt(np.mean((after[:, k] - target[:, k]) ** 2))) for k, o in enumerate(outputs)
    }
    ratios = {o: rms_after[o] / noise[o] for o in outputs}
    verdict = "\n".join(
        f"{o}: residual RMS {rms_after[o]:.3g} (before {rms_before[o]:.3g}), noise "
        f"{noise[o]:.3g}, ratio {ratios[o]:.2f}"
        for o in outputs
    )
    return CompatibilityResult(
        parameter_names=names,
        estimates=solution.x,
        standard_errors=np.sqrt(np.diag(covariance)),
        parameters=dict(zip(PARAMETERS, final.tolist(), strict=True)),
        times=t,
        measured=measured,
        reconstructed={o: after[:, k] for k, o in enumerate(outputs)},
        attitudes={"phi": states[:, 3], "theta": states[:, 4], "psi": states[:, 5]},
        residual_rms_before=rms_before,
        residual_rms_after=rms_after,
        noise_level=noise,
        consistent=all(r <= CONSISTENT_RATIO for r in ratios.values()),
        verdict=verdict,
    )


def _starting_values(
    measured: Mapping[str, FloatArray], translational: bool, fixed: Mapping[str, float]
) -> FloatArray:
    """Parameter vector: ``fixed`` values, else initial states from the first samples, else 0."""
    first = {o: float(v[0]) for o, v in measured.items()}
    x = dict.fromkeys(PARAMETERS, 0.0)
    for state in ("phi", "theta", "psi", "h"):
        x[f"{state}0"] = first.get(state, 0.0)
    if translational:
        speed = first.get("speed", 0.0)
        alpha, beta = first.get("alpha", 0.0), first.get("beta", 0.0)
        x["u0"] = speed * np.cos(alpha) * np.cos(beta)
        x["v0"] = speed * np.sin(beta)
        x["w0"] = speed * np.sin(alpha) * np.cos(beta)
    x.update(fixed)
    return np.array([x[n] for n in PARAMETERS])
