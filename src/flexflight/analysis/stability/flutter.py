"""Flutter and divergence sweeps of the full flexible aircraft (rigid-body freedoms included).

A sweep linearizes the nonlinear system at each speed — re-trimmed at every
point by default (:func:`flexflight.trim.trim_many`,
:func:`flexflight.linearize.linearize_many`), or at one fixed trim — tracks
the eigenvalues across the speeds (:mod:`flexflight.analysis.stability.eigen_tracking`, never
by sorting) and finds where a tracked branch's real part changes sign:

* **flutter**: a complex branch (oscillatory root) crosses the imaginary axis;
* **divergence**: a real root crosses zero.

Where the tracking between two sweep points is ambiguous (a reported branch's
root keeps a MAC below :data:`CONFIDENT_MAC` with its root at the previous
point: coarse grids, closely spaced modes), the midpoint is linearized and
added, up to :data:`MAX_INSERTIONS` times, so that branch labels and crossings
do not depend on the grid; ``diagnostics["inserted_speeds"]`` counts them.

Each crossing is refined by Brent's method
(:func:`flexflight.analysis.stability.onset.refine_crossing`) on the real part
of the tracked branch, the system re-trimmed and re-linearized
at every trial speed, to ``refine_tolerance`` in speed. Because the rigid-body
degrees of freedom are in the model, body-freedom flutter (short period
coupling with first wing bending) appears as an ordinary flutter onset.

Neutral branches (heading, position: ``|λ| < 1e-6`` at every speed) are not
tracked into onsets. Onsets of rigid-body branches (a spiral or phugoid root
crossing) are reported like the elastic ones, each with the label of its
branch and ``rigid_body=True``; :attr:`FlutterResult.elastic_onsets` keeps
the elastic ones.

Labels are those of :func:`flexflight.analysis.stability.modes` at the first speed of
the sweep, kept along each branch: a branch that is ``elastic mode1`` at low
speed is called so even where it has become the coupled body-freedom-flutter
root.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from flexflight.analysis.stability.eigen_tracking import NEUTRAL, REAL, TrackedSweep, track
from flexflight.analysis.stability.onset import Direction as Direction
from flexflight.analysis.stability.onset import Onset as Onset
from flexflight.analysis.stability.onset import OnsetType as OnsetType
from flexflight.analysis.stability.onset import refine_crossing
from flexflight.assembly.system import OperatingPoint, System, build_system
from flexflight.core.arrays import read_only
from flexflight.errors import ModelError, TrimError
from flexflight.io.json_values import json_value
from flexflight.linearize import LinearModel, linearize_many
from flexflight.model.aircraft import Aircraft
from flexflight.trim import TrimCondition, TrimPoint, trim_many

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]
Progress = Callable[[int, int], None]

#: Points linearized together when a progress callback is given.
CHUNK = 100
#: Tracking between two sweep points is trusted when every reported branch's root keeps a
#: MAC of at least this with its root at the previous point; elsewhere the midpoint is added.
CONFIDENT_MAC = 0.9
#: Rounds of midpoint insertion (each at most halves the ambiguous intervals).
MAX_INSERTIONS = 6
#: Label prefixes of elastic branches.
ELASTIC_PREFIXES = ("elastic ", "aeroelastic ")


@dataclass(frozen=True)
class FlutterResult:
    """Tracked eigenvalues of a speed sweep and the refined onsets.

    Parameters
    ----------
    speeds
        Sweep speeds [n_speed] [m/s]: the speeds given, and the midpoints inserted
        where the tracking between two of them was ambiguous (``inserted_speeds``).
    eigenvalues
        λ of each tracked branch [n_branch, n_speed] [1/s] (``NaN`` where the
        branch is the lower member of a complex pair; see
        :mod:`flexflight.analysis.stability.eigen_tracking`).
    labels
        Branch labels (from the first speed).
    crossings
        Every refined zero crossing, destabilizing and stabilizing, by speed.
    aircraft, mass_case
        What was swept.
    altitude
        Altitude [m].
    retrim
        True when every point was re-trimmed; False for a fixed trim.
    diagnostics
        Trim (``trim_converged``, ``trim_max_residual``), tracking (``min_mac``,
        ``max_relative_jump``, ...) and refinement (``refine_tolerance``)
        diagnostics, and the mode selection.
    tracking
        The tracked sweep (eigenvectors, all roots).
    """

    speeds: FloatArray
    eigenvalues: ComplexArray
    labels: tuple[str, ...]
    crossings: tuple[Onset, ...]
    aircraft: str
    mass_case: str
    altitude: float
    retrim: bool
    diagnostics: Mapping[str, Any]
    tracking: TrackedSweep = field(repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "speeds", read_only(self.speeds))
        object.__setattr__(self, "eigenvalues", read_only(self.eigenvalues))
        object.__setattr__(self, "diagnostics", MappingProxyType(dict(self.diagnostics)))

    @property
    def frequencies(self) -> FloatArray:
        """Natural frequency |λ| of each branch [n_branch, n_speed] [rad/s]."""
        return np.asarray(np.abs(self.eigenvalues))

    @property
    def damping_ratios(self) -> FloatArray:
        """Damping ratio ζ = −Re λ/|λ| [n_branch, n_speed] [-] (±1 for real roots)."""
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.asarray(-self.eigenvalues.real / np.abs(self.eigenvalues))

    @property
    def onsets(self) -> tuple[Onset, ...]:
        """Destabilizing crossings (stable below the speed, unstable above), by speed."""
        return tuple(c for c in self.crossings if c.direction == "destabilizing")

    @property
    def elastic_onsets(self) -> tuple[Onset, ...]:
        """Destabilizing crossings of elastic/aeroelastic branches, by speed."""
        return tuple(c for c in self.onsets if not c.rigid_body)

    @property
    def rigid_body_onsets(self) -> tuple[Onset, ...]:
        """Destabilizing crossings of rigid-body branches (spiral, phugoid ...), by speed."""
        return tuple(c for c in self.onsets if c.rigid_body)

    def branch(self, label: str) -> ComplexArray:
        """Eigenvalues [n_speed] [1/s] of the branch labelled ``label``."""
        return self.tracking.branch(label)

    def to_dict(self) -> dict[str, object]:
        """JSON-ready dict with ``onsets`` (each ``type``, ``speed`` [m/s], ``frequency``
        [rad/s], ``mode``), ``restabilizations``, ``speeds`` and ``branches``."""
        return {
            "aircraft": self.aircraft,
            "mass_case": self.mass_case,
            "altitude": self.altitude,
            "retrim": self.retrim,
            "onsets": [o.to_dict() for o in self.onsets],
            "restabilizations": [
                c.to_dict() for c in self.crossings if c.direction == "stabilizing"
            ],
            "speeds": self.speeds.tolist(),
            "branches": [
                {
                    "label": label,
                    "eigenvalues": json_value(row),
                }
                for label, row in zip(self.labels, self.eigenvalues, strict=True)
            ],
            "diagnostics": dict(self.diagnostics),
        }


@dataclass(frozen=True)
class FlutterBoundary:
    """Onset speed against altitude.

    Parameters
    ----------
    altitudes
        Altitudes [n] [m].
    speeds
        Onset speed at each altitude [n] [m/s]; ``NaN`` where the sweep found none.
    frequencies
        Onset frequency [n] [rad/s]; ``NaN`` where none.
    modes
        Branch label of each onset (``""`` where none).
    results
        The sweep at each altitude.
    """

    altitudes: FloatArray
    speeds: FloatArray
    frequencies: FloatArray
    modes: tuple[str, ...]
    results: tuple[FlutterResult, ...] = field(repr=False, compare=False)

    def __post_init__(self) -> None:
        for name in ("altitudes", "speeds", "frequencies"):
            object.__setattr__(self, name, read_only(getattr(self, name)))

    def to_dict(self) -> dict[str, object]:
        """JSON-ready dict: ``altitudes``, ``speeds``, ``frequencies`` (null: none), ``modes``."""
        return {
            "altitudes": self.altitudes.tolist(),
            "speeds": json_value(self.speeds),
            "frequencies": json_value(self.frequencies),
            "modes": list(self.modes),
        }


@dataclass(frozen=True)
class _Linearizer:
    """Linear models of one system at any speed: re-trimmed, or about one fixed trim."""

    system: System
    altitude: float
    point: TrimPoint | None

    def models(self, speeds: Sequence[float]) -> tuple[list[LinearModel], list[TrimPoint]]:
        if self.point is None:
            conditions = [TrimCondition.level(v, self.altitude) for v in speeds]
            trims = trim_many(self.system, conditions, raise_on_failure=False)
            return linearize_many(self.system, trims, outputs=False), trims
        base = self.point.point
        points = []
        for v in speeds:
            state = base.state.copy()
            state[0:3] *= v / self.point.condition.speed
            state[12] = -self.altitude
            points.append(OperatingPoint(state, base.input.copy(), base.time))
        return linearize_many(self.system, points, outputs=False), []


class UntrimmedSpeedsWarning(UserWarning):
    """Some speeds of a re-trimmed sweep could not be trimmed; the sweep went on without them."""


def _trimmed_only(
    speeds: FloatArray, models: list[LinearModel], trims: list[TrimPoint]
) -> tuple[FloatArray, list[LinearModel], list[TrimPoint], list[float]]:
    """The points whose trim converged (all of them for a fixed-trim sweep), and the speeds
    [m/s] dropped, with a warning that names them and why the first one failed."""
    if not trims:
        return speeds, models, trims, []
    keep = np.array([t.converged for t in trims])
    dropped = [float(s) for s in speeds[~keep]]
    if dropped:
        first = trims[int(np.flatnonzero(~keep)[0])]
        worst = max(first.residuals, key=lambda name: abs(first.residuals[name]))
        why = f"{worst} residual {first.residuals[worst]:.3g}" + (
            f", limits hit: {', '.join(first.limits_hit)}" if first.limits_hit else ""
        )
        if keep.sum() < 2:
            raise TrimError(
                f"flutter sweep: only {int(keep.sum())} of {keep.size} speeds trim; first "
                f"failure at {dropped[0]:.6g} m/s: {why}"
            )
        warnings.warn(
            f"flutter sweep: {len(dropped)} speed(s) do not trim and are left out: "
            f"{[round(s, 4) for s in dropped]} m/s (at {dropped[0]:.6g} m/s: {why})",
            UntrimmedSpeedsWarning,
            stacklevel=3,
        )
    kept = [i for i in range(keep.size) if keep[i]]
    return speeds[keep], [models[i] for i in kept], [trims[i] for i in kept], dropped


def flutter_sweep(
    system: System,
    speeds: ArrayLike,
    altitude: float | None = None,
    *,
    retrim: bool = True,
    point: TrimPoint | None = None,
    refine_tolerance: float = 1e-3,
    continuity_weight: float = 1.0,
    progress: Progress | None = None,
) -> FlutterResult:
    """Flutter and divergence onsets of ``system`` over a speed sweep.

    Parameters
    ----------
    system
        The flexible aircraft (rigid-body states included).
    speeds
        True airspeeds [m/s], strictly increasing (at least two).
    altitude
        Altitude [m]. May be left out only for a fixed trim, which then uses
        the altitude of ``point``.
    retrim
        Re-trim in level flight at every speed (default). With ``False``, every
        point is linearized about one fixed trim (``point``, or the level trim
        at the first speed): its attitude, elastic deflections, controls and
        throttle are kept and only the speed changes — the body velocity
        (u, v, w) is scaled by V/V_trim, so α and β stay — and the altitude
        is set. Such points are not equilibria; the linear model is the
        Jacobian there, the classical fixed-trim flutter model in which the
        aerodynamic stiffness grows with q̄ while the trim shape does not
        change. Only in still air (the airspeed is scaled through the body
        velocity).
    point
        Fixed trim point (only with ``retrim=False``).
    refine_tolerance
        Tolerance [m/s] of each refined crossing speed.
    continuity_weight
        Weight of eigenvalue continuity against eigenvector correlation in
        the tracking (:func:`flexflight.analysis.stability.eigen_tracking.track`).
    progress
        Called as ``progress(done, total)`` after each chunk of points.

    Returns
    -------
    FlutterResult
        Tracked branches and refined crossings.

    Raises
    ------
    ModelError
        For bad speeds, a point with ``retrim=True``, a fixed trim in wind, or
        no altitude.
    TrimError
        When a sweep point cannot be trimmed.
    """
    v = np.asarray(speeds, dtype=float)
    if v.ndim != 1 or v.size < 2 or not np.all(np.diff(v) > 0) or not np.all(v > 0):
        raise ModelError("flutter_sweep needs at least two positive, strictly increasing speeds")
    if retrim and point is not None:
        raise ModelError("a fixed trim point is used only with retrim=False")
    if not retrim and np.any(system.params.wind_e != 0):
        raise ModelError("a fixed-trim sweep scales the body velocity: it needs still air")
    if altitude is None:
        if point is None:
            raise ModelError("give the altitude [m] of the sweep")
        altitude = float(point.condition.altitude)
    if not retrim and point is None:
        (point,) = trim_many(system, [TrimCondition.level(float(v[0]), altitude)])
    linearizer = _Linearizer(system, float(altitude), None if retrim else point)
    models: list[LinearModel] = []
    trims: list[TrimPoint] = []
    chunk = CHUNK if progress is not None else v.size
    for start in range(0, v.size, chunk):
        new_models, new_trims = linearizer.models(list(v[start : start + chunk]))
        models += new_models
        trims += new_trims
        if progress is not None:
            progress(len(models), v.size)
    v, models, trims, untrimmed = _trimmed_only(v, models, trims)
    given = v.size
    tracking = track(models, v, continuity_weight=continuity_weight)
    for _ in range(MAX_INSERTIONS):
        ambiguous = np.flatnonzero(tracking.assigned_mac[1:] < CONFIDENT_MAC)
        if ambiguous.size == 0:
            break
        middle = 0.5 * (v[ambiguous] + v[ambiguous + 1])
        new = linearizer.models(list(middle))
        middle, new_models, new_trims, failed = _trimmed_only(middle, *new)
        untrimmed += failed
        order = np.argsort(np.concatenate([v, middle]), kind="stable")
        v = np.concatenate([v, middle])[order]
        models = [(models + new_models)[i] for i in order]
        if trims:
            trims = [(trims + new_trims)[i] for i in order]
        tracking = track(models, v, continuity_weight=continuity_weight)
    crossings = _crossings(tracking, linearizer, refine_tolerance)
    diagnostics: dict[str, Any] = {
        "modes": repr(system.modes),
        "refine_tolerance": refine_tolerance,
        "trim_converged": all(t.converged for t in trims),
        "trim_max_residual": max((t.max_residual for t in trims), default=0.0),
        "fixed_trim_speed": None if point is None else float(point.condition.speed),
        "inserted_speeds": int(v.size - given),
        "untrimmed_speeds": sorted(untrimmed),
        **tracking.diagnostics,
    }
    return FlutterResult(
        speeds=v,
        eigenvalues=tracking.eigenvalues,
        labels=tracking.labels,
        crossings=crossings,
        aircraft=system.aircraft.name,
        mass_case=system.mass_case,
        altitude=float(altitude),
        retrim=retrim,
        diagnostics=diagnostics,
        tracking=tracking,
    )


def altitude_sweep(
    system: System, speeds: ArrayLike, altitudes: ArrayLike, **options: Any
) -> tuple[FlutterResult, ...]:
    """One :func:`flutter_sweep` per altitude [m] (density effect); ``options`` are passed on."""
    return tuple(
        flutter_sweep(system, speeds, float(h), **options)
        for h in np.atleast_1d(np.asarray(altitudes, dtype=float))
    )


def mass_case_sweep(
    system: System,
    speeds: ArrayLike,
    altitude: float,
    mass_cases: Sequence[str] | None = None,
    **options: Any,
) -> dict[str, FlutterResult]:
    """One :func:`flutter_sweep` per mass case of ``system.aircraft`` (all by default).

    Each system is rebuilt with :func:`flexflight.assembly.system.build_system`
    from the same aircraft, mode selection and steady wind.
    """
    aircraft: Aircraft = system.aircraft
    names = list(aircraft.mass_cases) if mass_cases is None else list(mass_cases)
    return {
        name: flutter_sweep(
            build_system(aircraft, name, system.modes, system.params.wind_e),
            speeds,
            altitude,
            **options,
        )
        for name in names
    }


def flutter_boundary(
    system: System,
    altitudes: ArrayLike,
    speeds: ArrayLike,
    *,
    mode: str | None = None,
    rigid_body: bool = False,
    **options: Any,
) -> FlutterBoundary:
    """Lowest onset speed at each altitude.

    Parameters
    ----------
    system
        The flexible aircraft.
    altitudes
        Altitudes [m].
    speeds
        Speed sweep [m/s] used at every altitude.
    mode
        Follow the onset of the branch with this label (e.g. ``"elastic
        mode2"``); by default the lowest onset of any elastic branch.
    rigid_body
        Also count rigid-body onsets (when ``mode`` is not given).
    options
        Passed on to :func:`flutter_sweep`.
    """
    results = altitude_sweep(system, speeds, altitudes, **options)
    found: list[Onset | None] = []
    for result in results:
        onsets = result.onsets if rigid_body else result.elastic_onsets
        if mode is not None:
            onsets = tuple(o for o in result.onsets if o.mode == mode)
        found.append(onsets[0] if onsets else None)
    return FlutterBoundary(
        altitudes=np.array([r.altitude for r in results]),
        speeds=np.array([np.nan if o is None else o.speed for o in found]),
        frequencies=np.array([np.nan if o is None else o.frequency for o in found]),
        modes=tuple("" if o is None else o.mode for o in found),
        results=results,
    )


def _crossings(
    tracking: TrackedSweep, linearizer: _Linearizer, tolerance: float
) -> tuple[Onset, ...]:
    """Refined sign changes of the real part of every reported branch."""
    speeds = tracking.parameter
    found = []
    for b, row in enumerate(tracking.eigenvalues):
        real = row.real
        for k in range(speeds.size - 1):
            a, c = real[k], real[k + 1]
            if not (np.isfinite(a) and np.isfinite(c)) or max(abs(a), abs(c)) < NEUTRAL:
                continue
            if (a < 0) == (c < 0):
                continue
            found.append(_refine(tracking, linearizer, b, k, tolerance, a < 0))
    return tuple(sorted(found, key=lambda o: (o.speed, o.mode)))


def _refine(
    tracking: TrackedSweep,
    linearizer: _Linearizer,
    branch: int,
    k: int,
    tolerance: float,
    destabilizing: bool,
) -> Onset:
    speeds = tracking.parameter

    def value(speed: float) -> complex:
        (model,), _ = linearizer.models([speed])
        return complex(tracking.continue_at(k, model, speed)[branch])

    crossing = refine_crossing(value, float(speeds[k]), float(speeds[k + 1]), tolerance)
    eigenvalue = crossing.value
    real = abs(eigenvalue.imag) <= REAL * max(abs(eigenvalue), 1.0)
    label = tracking.labels[branch]
    return Onset(
        type="divergence" if real else "flutter",
        speed=crossing.speed,
        frequency=float(abs(eigenvalue.imag)),
        mode=label,
        direction="destabilizing" if destabilizing else "stabilizing",
        rigid_body=not label.startswith(ELASTIC_PREFIXES),
        bracket=crossing.bracket,
        real_part=float(eigenvalue.real),
        evaluations=crossing.evaluations,
    )
