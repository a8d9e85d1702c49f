"""Simulated flight-test campaigns for a known-truth linear model, and the FFT-window study.

A campaign flies a list of :class:`ManeuverSpec` on a truth :class:`LinearStructure` and records
what seed 002's instrumentation (Theodore et al., AIAA 2008-6894, Table 2) records: pilot
controls, surface commands and surface positions, and the response channels with sensor noise.
The chain per maneuver is

``pilot control or automated command → gearing → surface command → actuator → surface →
truth model (+ Dryden side gust) → outputs → sensor noise``.

- **Inputs.** Piloted sweeps (:func:`piloted_sweep`: a few long-period cycles at the lowest
  frequency, then a log progression with the irregular frequency and amplitude of a pilot
  following call-outs, amplitude held under the load limit), automated sweeps
  (:func:`~flexflight.identify.data.input_design.design_sweep`: log sweep with fades, amplitude
  ``min(A, A_max(ω))``), doublets and 3-2-1-1s
  (:func:`~flexflight.identify.data.input_design.design_doublet`, ``design_3211``). Piloted inputs
  pass through a first-order "neuromuscular" lag; piloted sweeps add small band-limited
  off-axis corrections on the other pilot control (modelled as random inputs, not as feedback).
- **Load limit.** Seed 002 §II.A: oscillatory input magnitudes limited "as a function of
  frequency", lower near the lightly damped rigid-body and structural modes; an
  :data:`~flexflight.identify.data.input_design.AmplitudeLimit` per driven control.
- **Actuators.** First-order lag of bandwidth ω_a with a rate limit, integrated exactly per
  sample for the unlimited lag: ``x⁺ = x + clip((c − x)(1 − e^{−ω_a Δt}), ±ṙ_max Δt)``.
- **Turbulence.** Dryden side gust of MIL-HDBK-1797 from
  :func:`flexflight.simulate.disturbances.turbulence` (exactly sampled forming filter).
- **Sensors.** White noise of a given standard deviation plus an optional constant bias.

:func:`window_study` is seed 002's Table 3 experiment: single-window frequency responses of one
pair from concatenated maneuvers for several window lengths, each fitted with eq. 1's 1st/2nd
order transfer function with delay, and the fitted mode's ζ and ω compared with the longest
window (and with the truth when known).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray
from scipy.signal import lfilter

from flexflight.errors import IdentificationError
from flexflight.identify.data.input_design import (
    AmplitudeLimit,
    design_3211,
    design_doublet,
    design_sweep,
    evaluate_limit,
)
from flexflight.identify.data.preprocess import concatenate, segment
from flexflight.identify.frequency_domain.frequency_response import (
    EstimatedFrequencyResponse,
    estimate_frequency_response,
)
from flexflight.identify.frequency_domain.transfer_function import (
    TransferFunctionFit,
    fit_transfer_function,
)
from flexflight.identify.structures.linear_structure import LinearStructure
from flexflight.identify.structures.parameterized_model import ManeuverRecord
from flexflight.model.flight_data import FlightData, Maneuver
from flexflight.simulate.disturbances import Severity, turbulence

FloatArray = NDArray[np.float64]

KINDS = ("piloted_sweep", "automated_sweep", "doublet", "3211")
"""Maneuver kinds a :class:`ManeuverSpec` can name."""


@dataclass(frozen=True)
class ManeuverSpec:
    """One maneuver of a campaign.

    Parameters
    ----------
    name
        Identifier (``"pedal_sweep_1"``).
    control
        Driven channel: a pilot control of :attr:`CampaignSpec.gearing` (``"wheel"``) or a
        surface command (``"aileron"`` drives ``aileron_command`` directly).
    kind
        One of :data:`KINDS`.
    duration
        Input length [s] (the sweep, or the record of a pulse input).
    f_start, f_end
        Sweep band [rad/s] (sweeps only).
    width
        Doublet half-width, or the 3-2-1-1 time unit [s] (pulse inputs only).
    amplitude
        Requested amplitude [control unit]; ``None`` follows the load limit.
    sign
        +1 or −1: direction of the first pulse (seed 002 flew one of each).
    lead, settle
        Quiet time before the input and free response after it [s].
    piloted
        The input is flown by a pilot (lag, and off-axis corrections on sweeps). Piloted
        sweeps are always piloted.
    """

    name: str
    control: str
    kind: str
    duration: float
    f_start: float = 0.0
    f_end: float = 0.0
    width: float = 1.0
    amplitude: float | None = None
    sign: float = 1.0
    lead: float = 5.0
    settle: float = 15.0
    piloted: bool = False

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise IdentificationError(
                f"maneuver {self.name!r}: kind = {self.kind!r}; expected one of {list(KINDS)}"
            )
        if self.duration <= 0 or self.lead < 0 or self.settle < 0:
            raise IdentificationError(
                f"maneuver {self.name!r}: duration = {self.duration!r} s must be > 0 and lead, "
                f"settle = {self.lead!r}, {self.settle!r} s >= 0"
            )
        if self.kind.endswith("sweep") and not 0 < self.f_start < self.f_end:
            raise IdentificationError(
                f"maneuver {self.name!r}: sweep band ({self.f_start!r}, {self.f_end!r}) rad/s; "
                "expected 0 < f_start < f_end"
            )


@dataclass(frozen=True)
class Actuator:
    """First-order actuator with a rate limit.

    Parameters
    ----------
    bandwidth
        ω_a [rad/s] of 1/(1 + s/ω_a).
    rate_limit
        Largest surface rate [rad/s].
    """

    bandwidth: float
    rate_limit: float


@dataclass(frozen=True)
class SensorNoise:
    """Measurement error of one channel.

    Parameters
    ----------
    sigma
        Standard deviation of the white noise [channel unit].
    bias
        Constant bias [channel unit].
    """

    sigma: float
    bias: float = 0.0


@dataclass(frozen=True)
class CampaignSpec:
    """What a campaign flies and how it is instrumented.

    Parameters
    ----------
    maneuvers
        The maneuvers, flown in this order on one time base.
    sample_interval
        Δt [s].
    speed, altitude
        True airspeed [m/s] (frozen turbulence) and altitude [m] (turbulence intensity).
    actuators
        Surface (an input of the truth) → :class:`Actuator`.
    gearing
        Pilot control → {surface: gain [rad per control unit]}.
    control_units
        Pilot control → unit text (``"rad"`` for the wheel, ``"m"`` for the pedal).
    limits
        Driven control (pilot control or surface) → load limit ``A_max(ω)``.
    noise
        Channel (truth outputs and surfaces) → :class:`SensorNoise`.
    turbulence
        Dryden severity (``"light"``, …) or ``None`` for still air.
    gust_input
        Name of the truth's side-gust input [m/s] (``None``: the truth has none).
    pilot_lag
        Time constant of the pilot's first-order lag [s].
    off_axis
        Pilot control → standard deviation of the off-axis corrections on sweeps flown on the
        other control [control unit].
    """

    maneuvers: tuple[ManeuverSpec, ...]
    sample_interval: float
    speed: float
    altitude: float
    actuators: Mapping[str, Actuator]
    gearing: Mapping[str, Mapping[str, float]]
    control_units: Mapping[str, str]
    limits: Mapping[str, AmplitudeLimit]
    noise: Mapping[str, SensorNoise] = field(default_factory=dict)
    turbulence: Severity | None = "light"
    gust_input: str | None = "gust_v"
    pilot_lag: float = 0.1
    off_axis: Mapping[str, float] = field(default_factory=dict)


def _smooth_noise(n: int, dt: float, time_constant: float, rng: np.random.Generator) -> FloatArray:
    """Unit-variance first-order low-passed white noise of ``n`` samples."""
    a = float(np.exp(-dt / time_constant))
    values = lfilter([np.sqrt(1.0 - a * a)], [1.0, -a], rng.standard_normal(n))
    return np.asarray(values, dtype=float)


def piloted_sweep(
    times: FloatArray,
    limit: AmplitudeLimit,
    f_start: float,
    f_end: float,
    amplitude: float | None,
    rng: np.random.Generator,
    long_cycles: float = 2.0,
    irregularity: float = 0.15,
) -> FloatArray:
    """A pilot's frequency sweep: long cycles, then an irregular log progression.

    The instantaneous frequency is ``f_start`` for ``long_cycles`` periods, then
    ``f_start (f_end/f_start)^(τ/T)`` times ``exp(irregularity · n_f(t))`` with n_f smooth
    unit-variance noise (time constant 4 s): the pilot speeds up and slows down around the
    call-outs. The amplitude is ``min(amplitude, A_max(ω(t)))·(1 + irregularity·n_a(t))``
    (test engineers call out the limit; the pilot holds it only roughly, and never above 1.15
    times the limit), with 2-s cosine fades; the phase is the integral of ω.

    Parameters
    ----------
    times
        Uniform grid from 0 [s]; its length is the sweep duration.
    limit
        Load limit ``A_max(ω)`` [control unit].
    f_start, f_end
        Band [rad/s].
    amplitude
        Requested amplitude [control unit]; ``None``: follow the limit.
    rng
        Random generator (reproducible).
    long_cycles
        Periods flown at ``f_start`` first.
    irregularity
        Relative frequency and amplitude scatter [-].

    Returns
    -------
    numpy.ndarray
        The control signal [control unit], shape of ``times``.
    """
    dt = float(times[1] - times[0])
    duration = float(times[-1] + dt)
    hold = min(long_cycles * 2.0 * np.pi / f_start, 0.5 * duration)
    tau = np.clip((times - hold) / (duration - hold), 0.0, 1.0)
    nominal = f_start * (f_end / f_start) ** tau
    omega = nominal * np.exp(irregularity * _smooth_noise(times.size, dt, 4.0, rng))
    omega = np.clip(omega, f_start, f_end)
    envelope = evaluate_limit(limit, omega)
    if amplitude is not None:
        envelope = np.minimum(envelope, amplitude)
    envelope = envelope * np.clip(
        1.0 + irregularity * _smooth_noise(times.size, dt, 3.0, rng), 0.5, 1.15
    )
    fade = np.clip(np.minimum(times, duration - times) / 2.0, 0.0, 1.0)
    taper = 0.5 * (1.0 - np.cos(np.pi * fade))
    phase = np.cumsum(omega) * dt
    return np.asarray(envelope * taper * np.sin(phase), dtype=float)


def _grid(n: int, dt: float) -> FloatArray:
    """``0, Δt, …, (n − 1) Δt`` [s]."""
    return np.asarray(np.arange(n) * dt, dtype=np.float64)


def _first_order(signal: FloatArray, dt: float, time_constant: float) -> FloatArray:
    """Exact zero-order-hold discretization of 1/(1 + T s)."""
    a = float(np.exp(-dt / time_constant))
    return np.asarray(lfilter([1.0 - a], [1.0, -a], signal), dtype=float)


def actuate(command: FloatArray, dt: float, actuator: Actuator) -> FloatArray:
    """Surface position from its command through a rate-limited first-order actuator [rad]."""
    gain = 1.0 - float(np.exp(-actuator.bandwidth * dt))
    step = actuator.rate_limit * dt
    position = np.zeros_like(command)
    x = 0.0
    for k in range(1, command.size):
        x += min(max((float(command[k - 1]) - x) * gain, -step), step)
        position[k] = x
    return position


def _driven_signal(
    spec: ManeuverSpec, campaign: CampaignSpec, times: FloatArray, rng: np.random.Generator
) -> FloatArray:
    """The driven control over the input part of the maneuver [control unit]."""
    dt = campaign.sample_interval
    limit = campaign.limits.get(spec.control)
    if limit is None:
        raise IdentificationError(
            f"maneuver {spec.name!r}: no load limit for control {spec.control!r}; "
            f"limits are given for {sorted(campaign.limits)}"
        )
    if spec.kind == "piloted_sweep":
        return piloted_sweep(times, limit, spec.f_start, spec.f_end, spec.amplitude, rng)
    if spec.kind == "automated_sweep":
        designed = design_sweep(
            limit, spec.f_start, spec.f_end, spec.duration, dt, spec.amplitude, "log", 3.0
        )
    elif spec.kind == "doublet":
        designed = design_doublet(limit, spec.width, spec.duration, dt, 0.0)
    else:
        designed = design_3211(limit, spec.width, spec.duration, dt, 0.0)
    signal = spec.sign * designed.signals[0][: times.size]
    if spec.amplitude is not None and spec.kind in ("doublet", "3211"):
        signal = np.clip(signal, -spec.amplitude, spec.amplitude)
    return np.asarray(signal, dtype=float)


def _fly(
    spec: ManeuverSpec, campaign: CampaignSpec, truth: LinearStructure, rng: np.random.Generator
) -> dict[str, FloatArray]:
    """Channels of one maneuver from trim (times from 0)."""
    dt = campaign.sample_interval
    n_input = round(spec.duration / dt)
    n_lead, n_settle = round(spec.lead / dt), round(spec.settle / dt)
    n = n_lead + n_input + n_settle
    driven = np.zeros(n)
    driven[n_lead : n_lead + n_input] = _driven_signal(spec, campaign, _grid(n_input, dt), rng)
    pilots = {name: np.zeros(n) for name in campaign.gearing}
    surfaces = tuple(campaign.actuators)
    commands = {name: np.zeros(n) for name in surfaces}
    piloted = spec.piloted or spec.kind == "piloted_sweep"
    if spec.control in pilots:
        pilots[spec.control] = driven
        if spec.kind == "piloted_sweep":
            for other, sigma in campaign.off_axis.items():
                if other != spec.control and other in pilots:
                    window = np.zeros(n)
                    window[n_lead : n_lead + n_input] = np.hanning(n_input)
                    pilots[other] = sigma * window * _smooth_noise(n, dt, 1.5, rng)
        if piloted:
            pilots = {k: _first_order(v, dt, campaign.pilot_lag) for k, v in pilots.items()}
        for control, gains in campaign.gearing.items():
            for surface, gain in gains.items():
                commands[surface] = commands[surface] + gain * pilots[control]
    elif spec.control in commands:
        commands[spec.control] = driven
    else:
        raise IdentificationError(
            f"maneuver {spec.name!r}: control {spec.control!r} is neither a pilot control "
            f"{sorted(pilots)} nor a surface {list(surfaces)}"
        )
    positions = {s: actuate(commands[s], dt, campaign.actuators[s]) for s in surfaces}
    times = _grid(n, dt)
    u = np.zeros((n, len(truth.inputs)))
    for k, name in enumerate(truth.inputs):
        if name in positions:
            u[:, k] = positions[name]
    gust = np.zeros(n)
    if campaign.turbulence is not None and campaign.gust_input is not None:
        seed = int(rng.integers(2**31))
        gust = turbulence(times, campaign.speed, campaign.altitude, campaign.turbulence, seed=seed)[
            "gust_v"
        ]
        u[:, truth.inputs.index(campaign.gust_input)] = gust
    y = truth.simulate(None, times, u)[0]
    channels: dict[str, FloatArray] = {name: pilots[name] for name in pilots}
    for s in surfaces:
        channels[f"{s}_command"] = commands[s]
        channels[s] = positions[s]
    for k, name in enumerate(truth.outputs):
        channels[name] = y[:, k]
    for name, error in campaign.noise.items():
        channels[name] = channels[name] + error.bias + error.sigma * rng.standard_normal(n)
    if campaign.gust_input is not None:
        channels[f"{campaign.gust_input}_truth"] = gust
    return channels


def fly_campaign(truth: LinearStructure, campaign: CampaignSpec, seed: int = 0) -> FlightData:
    """Fly every maneuver of ``campaign`` on ``truth`` and record it as flight data.

    Parameters
    ----------
    truth
        The known model; its inputs must include every actuated surface (and the gust input).
    campaign
        Maneuvers, instrumentation, actuators, turbulence.
    seed
        Seed of every random choice (pilot irregularity, turbulence, noise): the same seed
        gives the same data.

    Returns
    -------
    FlightData
        One record, maneuvers back to back (each from trim), one :class:`Maneuver` per run.
        Channels: pilot controls, ``<surface>_command``, ``<surface>`` (measured position),
        the truth's outputs (measured) and ``<gust_input>_truth`` (not a measurement).
    """
    missing = sorted(set(campaign.actuators) - set(truth.inputs))
    if missing:
        raise IdentificationError(
            f"actuated surfaces {missing} are not inputs of the truth {list(truth.inputs)}"
        )
    if campaign.gust_input is not None and campaign.gust_input not in truth.inputs:
        raise IdentificationError(
            f"gust_input = {campaign.gust_input!r} is not an input of the truth "
            f"{list(truth.inputs)}"
        )
    unknown = sorted(set(campaign.noise) - set(truth.outputs) - set(campaign.actuators))
    if unknown:
        raise IdentificationError(
            f"noise given for unknown channels {unknown}; expected truth outputs or surfaces"
        )
    rng = np.random.default_rng(seed)
    dt = campaign.sample_interval
    parts: list[dict[str, FloatArray]] = []
    maneuvers = []
    start = 0
    for spec in campaign.maneuvers:
        channels = _fly(spec, campaign, truth, rng)
        n = next(iter(channels.values())).size
        maneuvers.append(Maneuver(spec.name, start * dt, (start + n - 1) * dt))
        parts.append(channels)
        start += n
    names = parts[0].keys()
    data = {name: np.concatenate([p[name] for p in parts]) for name in names}
    units = {name: truth.units.get(name, "") for name in data}
    for name in campaign.gearing:
        units[name] = campaign.control_units.get(name, "")
    for s in campaign.actuators:
        units[f"{s}_command"] = truth.units.get(s, "rad")
    if campaign.gust_input is not None:
        units[f"{campaign.gust_input}_truth"] = truth.units.get(campaign.gust_input, "m/s")
    return FlightData(
        times=_grid(start, dt),
        channels=data,
        units=units,
        maneuvers=tuple(maneuvers),
        metadata={
            "source": "simulated campaign",
            "seed": str(seed),
            "turbulence": str(campaign.turbulence),
        },
    )


def maneuver_records(
    data: FlightData, names: Sequence[str], inputs: Sequence[str], outputs: Sequence[str]
) -> list[ManeuverRecord]:
    """One :class:`ManeuverRecord` per named maneuver (e.g. the doublets, for verification)."""
    return [ManeuverRecord.from_flight_data(data, inputs, outputs, name) for name in names]


def concatenated(data: FlightData, names: Sequence[str]) -> FlightData:
    """The named maneuvers, each detrended, joined end to end (for frequency responses)."""
    return concatenate([segment(data, name) for name in names])


@dataclass(frozen=True)
class WindowStudyRow:
    """One window length of :func:`window_study`.

    Parameters
    ----------
    window
        T_win [s].
    damping, frequency
        Fitted mode ζ [-] and ω [rad/s], averaged over the realizations.
    damping_spread, frequency_spread
        Standard deviation of ζ and ω over the realizations (0 for one).
    damping_vs_longest, frequency_vs_longest
        ``100 (x/x_longest − 1)`` [%] of the realization means (seed 002 Table 3's numbers).
    damping_vs_truth, frequency_vs_truth
        ``100 (x/x_truth − 1)`` [%]; NaN without a truth.
    cost
        Mean CIFER cost J of the fits [-].
    """

    window: float
    damping: float
    frequency: float
    damping_spread: float
    frequency_spread: float
    damping_vs_longest: float
    frequency_vs_longest: float
    damping_vs_truth: float
    frequency_vs_truth: float
    cost: float


def window_study(
    records: Sequence[FlightData],
    inputs: Sequence[str],
    output: str,
    input: str,
    windows: Sequence[float],
    frequency_range: tuple[float, float],
    n_frequencies: int = 120,
    truth_mode: tuple[float, float] | None = None,
    overlap: float = 0.8,
) -> list[WindowStudyRow]:
    """Mode damping and frequency from single-window responses (seed 002 Table 3 analogue).

    For each record (a realization: concatenated maneuvers) and each window length, the
    conditioned response ``output/input`` (conditioned on all ``inputs``) is estimated with that
    one window by :func:`estimate_frequency_response`, and seed 002 eq. 1,
    ``K (s + 1/T) e^{−τs} / [ζ, ω]``, is fitted over ``frequency_range`` by
    :func:`fit_transfer_function` (20 points, delay in [0, 0.5] s).

    Parameters
    ----------
    records
        Flight data, one per realization, each at least as long as the longest window.
    inputs
        Input channels for the conditioning (must include ``input``).
    output, input
        The pair (``"beta"``, ``"rudder"``).
    windows
        Window lengths T_win [s]; the longest is the reference.
    frequency_range
        Fit range [rad/s] (the rigid-body range around the mode).
    n_frequencies
        Log-spaced estimation frequencies over the fit range.
    truth_mode
        Reference (ζ, ω [rad/s]) for the columns against the truth: the eigenvalue, or
        eq. 1 fitted to :func:`exact_response` over the same range (what the study converges
        to when the window no longer limits it).
    overlap
        Window overlap fraction.

    Returns
    -------
    list of WindowStudyRow
        In the order of ``windows``.
    """
    if input not in inputs:
        raise IdentificationError(f"input = {input!r} must be one of inputs = {list(inputs)}")
    if not records:
        raise IdentificationError("window_study needs at least one record")
    omega = np.geomspace(*frequency_range, n_frequencies)
    found = np.zeros((len(windows), len(records), 3))
    for j, data in enumerate(records):
        for i, window in enumerate(windows):
            frf = estimate_frequency_response(
                data.times,
                {name: data.channel(name) for name in inputs},
                {output: data.channel(output)},
                omega,
                [window],
                overlap=overlap,
            )
            fit = fit_transfer_function(frf, output, input, 1, 2, frequency_range)
            found[i, j] = (*fitted_mode(fit), fit.cost)
    mean = found.mean(axis=1)
    spread = found.std(axis=1)
    longest = int(np.argmax(windows))
    truth = (np.nan, np.nan) if truth_mode is None else truth_mode
    return [
        WindowStudyRow(
            window=float(window),
            damping=float(mean[i, 0]),
            frequency=float(mean[i, 1]),
            damping_spread=float(spread[i, 0]),
            frequency_spread=float(spread[i, 1]),
            damping_vs_longest=float(100.0 * (mean[i, 0] / mean[longest, 0] - 1.0)),
            frequency_vs_longest=float(100.0 * (mean[i, 1] / mean[longest, 1] - 1.0)),
            damping_vs_truth=float(100.0 * (mean[i, 0] / truth[0] - 1.0)),
            frequency_vs_truth=float(100.0 * (mean[i, 1] / truth[1] - 1.0)),
            cost=float(mean[i, 2]),
        )
        for i, window in enumerate(windows)
    ]


def exact_response(
    truth: LinearStructure, frequencies: FloatArray, inputs: Sequence[str], outputs: Sequence[str]
) -> EstimatedFrequencyResponse:
    """The truth's frequency responses in the form of an estimate (coherence 1, no error).

    For plotting against estimates and for fitting seed 002 eq. 1 to the exact response
    (the value a window study converges to when the fit form, not the window, limits it).

    Parameters
    ----------
    truth
        The known model.
    frequencies
        ω [rad/s], shape (n_ω,).
    inputs, outputs
        Channel names of the truth.
    """
    omega = np.asarray(frequencies, dtype=float)
    full = truth.frequency_response(None, omega)[0]
    rows = [truth.outputs.index(name) for name in outputs]
    columns = [truth.inputs.index(name) for name in inputs]
    response = full[np.ix_(rows, columns)]
    ones = np.ones(response.shape)
    return EstimatedFrequencyResponse(
        frequencies=omega,
        input_names=tuple(inputs),
        output_names=tuple(outputs),
        response=response,
        coherence=ones,
        multiple_coherence=ones[:, 0],
        random_error=np.zeros(response.shape),
        window_lengths=np.array([np.inf]),
        window_response=response[None],
        window_coherence=ones[None],
        window_random_error=np.zeros((1, *response.shape)),
        input_autospectra=np.ones((len(columns), omega.size)),
        window_check_passed=True,
        warnings=(),
    )


def fitted_mode(fit: TransferFunctionFit) -> tuple[float, float]:
    """(ζ, ω [rad/s]) of the one complex pole pair of a seed 002 eq. 1 fit."""
    pairs = [f for f in fit.factors.poles if f.is_complex]
    if len(pairs) != 1:
        raise IdentificationError(
            f"{fit.output}/{fit.input}: the fit has {len(pairs)} complex pole pairs; expected "
            "one (seed 002 eq. 1); narrow the frequency range"
        )
    return pairs[0].damping, pairs[0].frequency
