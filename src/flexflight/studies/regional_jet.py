"""Seed 000's analysis on the catalog regional jet: the computations behind
``docs/regional-jet-analysis.md`` and ``tests/validation/test_regional_jet_seed000.py``.

Seed 000 (DLR/Embraer) aligns the modes of five mass cases by MAC (§II.B, Table 1), builds an
"extended flexible" model by halving every in-vacuo frequency (§II.C, eq. 6), makes the modes
dynamic one after another (§IV, Table 2) and reads the pilot-seat lateral acceleration in
turbulence (§V, Fig. 16). This module runs those steps on the conceptual E190-class
``regional-jet-<mass case>`` aircraft of the catalog at its reference condition (224.6 m/s,
10,000 m): the alignment, the n_y spectra at the pilot seat (nonlinear simulation and linear
model), their elastic peaks, the ringing after a control input and the aeroelastic pole of
each mode.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.signal
from numpy.typing import NDArray
from scipy.optimize import linear_sum_assignment

from flexflight import catalog
from flexflight.analysis.criteria.ride import psd
from flexflight.analysis.response.alignment import Alignment, align
from flexflight.analysis.response.frequency import frequency_response
from flexflight.assembly.options import ModeSelection
from flexflight.assembly.system import build_system
from flexflight.core.linear_simulation import simulate_linear
from flexflight.core.turbulence import dryden_psd, turbulence_parameters
from flexflight.linearize import linearize
from flexflight.model.aircraft import Aircraft
from flexflight.simulate import RK4, simulate
from flexflight.simulate.disturbances import Severity, turbulence
from flexflight.studies.seed000.mode_cases import CaseResponse
from flexflight.trim import TrimCondition, trim

FloatArray = NDArray[np.float64]

#: The five nominal mass cases, the reference (seed 000's 47 t, medium c.g.) first.
MASS_CASES = ("reference", "light", "full_payload_half_fuel", "mtow_full_fuel", "aft_cg")
SPEED = 224.6  # [m/s], the catalog's reference condition (seed 004)
ALTITUDE = 10_000.0  # [m]
CONDITION = TrimCondition.level(SPEED, ALTITUDE)
#: Seed 000 Table 2: 14 modes, the last 6 always quasi-static -> Cases 0-8.
N_QUASI_STATIC = 6
METHOD = RK4(0.005, compiled=True)
SAMPLE_RATE = 1.0 / METHOD.step  # [Hz]
SEVERITY: Severity = "moderate"
ELASTIC_BAND = (1.0, 10.0)  # [Hz]: above the rigid-body modes, below seed 000's cut-off
HIGH_PASS = 1.5  # [Hz] corner that separates elastic from rigid-body response in the cases
PEAK_PROMINENCE = 5.0  # a PSD peak must stand a factor 5 above its separating valleys
PEAK_COUNT = 3
FINE_GRID = np.arange(0.02, 10.0 + 1e-9, 0.01)  # [Hz] of the linear-model spectra
PSD_SEGMENT = 20.0  # [s] Welch segments: 0.05 Hz resolution


def mass_cases() -> dict[str, Aircraft]:
    """The catalog aircraft of the five nominal mass cases, by mass-case name."""
    return {case: catalog.load(f"regional-jet-{case}") for case in MASS_CASES}


def align_mass_cases(aircraft: dict[str, Aircraft], threshold: float = 0.8) -> Alignment:
    """The modes of every mass case aligned by MAC to the ``reference`` case's."""
    return align(aircraft["reference"], [aircraft[c] for c in MASS_CASES[1:]], threshold=threshold)


@dataclass(frozen=True)
class Spectrum:
    """PSD of n_y at the pilot seat of one model in turbulence.

    Parameters
    ----------
    name
        Model name.
    frequencies, simulated
        Welch PSD of the simulated n_y [Hz, 1/Hz].
    peaks
        Main elastic peaks of ``simulated`` (:func:`elastic_peaks`).
    linear
        ``Σ_i |G(n_y, gust_i)|² Φ_i`` of the linearized model on :data:`FINE_GRID` [1/Hz].
    linear_peaks
        Main elastic peaks of ``linear``.
    rms
        r.m.s. of the simulated n_y about its mean [-].
    drift
        Largest |Δu| [m/s] and |Δh| [m] from trim over the run.
    """

    name: str
    frequencies: FloatArray
    simulated: FloatArray
    peaks: tuple[tuple[float, float], ...]
    linear: FloatArray
    linear_peaks: tuple[tuple[float, float], ...]
    rms: float
    drift: tuple[float, float]


def elastic_peaks(
    frequencies: FloatArray, density: FloatArray, band: tuple[float, float] = ELASTIC_BAND
) -> tuple[tuple[float, float], ...]:
    """The main peaks of a PSD inside ``band`` [Hz], highest first.

    A peak is a local maximum that stands out by at least a factor
    :data:`PEAK_PROMINENCE` above the valleys that separate it from any higher
    peak (prominence on a log scale), so that the ripple of a Welch estimate
    does not count; at most :data:`PEAK_COUNT` peaks.

    Parameters
    ----------
    frequencies, density
        A one-sided PSD [Hz, unit²/Hz].
    band
        Lowest and highest frequency [Hz].

    Returns
    -------
    tuple of (float, float)
        (frequency [Hz], density).
    """
    inside = (frequencies >= band[0]) & (frequencies <= band[1])
    f, log_density = frequencies[inside], np.log10(density[inside])
    found, _ = scipy.signal.find_peaks(log_density, prominence=np.log10(PEAK_PROMINENCE))
    top = found[np.argsort(log_density[found])[::-1][:PEAK_COUNT]]
    return tuple((float(f[i]), float(10 ** log_density[i])) for i in top)


def ringing_rms(response: CaseResponse, signal: str, after: float) -> float:
    """r.m.s. of ``signal`` above :data:`HIGH_PASS` from ``after`` [s] to the end of the run.

    The whole record is high-passed (4th-order Butterworth, zero phase) and
    the r.m.s. taken once the input has ended, so that the broadband content
    of the input's edges does not count: what is left is the free elastic
    oscillation (the rigid-body modes lie below 0.4 Hz).
    """
    sos = scipy.signal.butter(4, HIGH_PASS, "highpass", fs=SAMPLE_RATE, output="sos")
    history = response.history
    filtered = scipy.signal.sosfiltfilt(sos, history.signal(signal))
    return float(np.sqrt(np.mean(filtered[history.times >= after] ** 2)))


def linear_pilot_ny_psd(
    aircraft: Aircraft,
    selection: ModeSelection,
    duration: float,
    step: float = METHOD.step,
    segment: float = PSD_SEGMENT,
    seed: int = 0,
) -> tuple[FloatArray, FloatArray]:
    """Welch PSD [Hz, 1/Hz] of n_y at the pilot seat of the linearized model in ``duration``
    [s] of moderate Dryden gusts (all three components), sampled every ``step`` [s] with
    ``segment`` [s] Welch segments; no compiled integrator needed."""
    system = build_system(aircraft, modes=selection)
    model = linearize(system, trim(system, CONDITION), check=False)
    gusts = ["gust_u", "gust_v", "gust_w"]
    sub = model.select(inputs=gusts, outputs=["ny_pilot"])
    times = np.arange(0.0, duration, step)
    series = turbulence(times, SPEED, ALTITUDE, SEVERITY, "dryden", seed=seed)
    u = np.column_stack([series[g] for g in gusts])
    ny = simulate_linear(sub.A, sub.B, sub.C, sub.D, step, u, hold="zero")
    return psd(ny[:, 0], 1.0 / step, segment)


def dominant_elastic_peak(frequencies: FloatArray, density: FloatArray) -> float:
    """Frequency [Hz] of the largest PSD value inside :data:`ELASTIC_BAND`."""
    inside = (frequencies >= ELASTIC_BAND[0]) & (frequencies <= ELASTIC_BAND[1])
    return float(frequencies[inside][np.argmax(density[inside])])


def spectrum(
    aircraft: Aircraft,
    name: str,
    selection: ModeSelection,
    gusts: dict[str, FloatArray],
    duration: float,
) -> Spectrum:
    """Simulate one model ``duration`` [s] in the gust series (sampled every
    :data:`METHOD` step) and take the PSD of n_y at the pilot seat."""
    system = build_system(aircraft, modes=selection)
    point = trim(system, CONDITION)
    history = simulate(system, point, duration, gusts, method=METHOD)
    ny = history.signal("ny_pilot")
    frequencies, density = psd(ny - ny.mean(), SAMPLE_RATE, PSD_SEGMENT)
    model = linearize(system, point, check=False)
    omega = 2 * np.pi * FINE_GRID
    gain = frequency_response(model, list(gusts), "ny_pilot", frequencies=omega).response[0]
    sigma, scale = turbulence_parameters(ALTITUDE, SEVERITY, "dryden")
    # one-sided Φ_i(ω) [(m/s)²/(rad/s)] × 2π -> per Hz; the three components are independent
    gust = dryden_psd(omega, sigma, scale, SPEED).T * 2 * np.pi
    linear = np.sum(np.abs(gain) ** 2 * gust, axis=0)
    u, h = history.signal("u"), history.signal("h")
    return Spectrum(
        name=name,
        frequencies=frequencies,
        simulated=density,
        peaks=elastic_peaks(frequencies, density),
        linear=linear,
        linear_peaks=elastic_peaks(FINE_GRID, linear),
        rms=float(np.std(ny)),
        drift=(float(np.max(np.abs(u - u[0]))), float(np.max(np.abs(h - h[0])))),
    )


def modal_poles(aircraft: Aircraft, scale: float) -> dict[str, complex]:
    """The aeroelastic pole of each elastic mode (all modes dynamic, frequencies × ``scale``).

    Each mode gets the oscillatory pole (positive imaginary part, above 0.8 Hz)
    whose eigenvector it dominates, by a one-to-one assignment on the modal
    participation ``|η_k|² + |η̇_k / λ|²`` (normalized per pole).

    Parameters
    ----------
    aircraft
        The aircraft (aligned).
    scale
        Frequency factor (1 flexible, 0.5 extended flexible).

    Returns
    -------
    dict
        Pole [1/s] by mode name.
    """
    system = build_system(aircraft, modes=ModeSelection(frequency_scale=scale))
    model = linearize(system, trim(system, CONDITION), check=False)
    values, vectors = np.linalg.eig(model.A)
    keep = values.imag > 2 * np.pi * 0.8
    values, vectors = values[keep], vectors[:, keep]
    names = aircraft.mode_names
    eta = np.abs(vectors[model.states.indices([f"eta_{n}" for n in names])]) ** 2
    rate = np.abs(vectors[model.states.indices([f"eta_dot_{n}" for n in names])] / values) ** 2
    share = (eta + rate) / np.sum(eta + rate, axis=0)
    modes, poles = linear_sum_assignment(share, maximize=True)
    return {names[i]: complex(values[j]) for i, j in zip(modes, poles, strict=True)}
