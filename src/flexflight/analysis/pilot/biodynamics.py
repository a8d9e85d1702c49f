"""Biodynamic feedthrough (BDFT) of the pilot's arm on a sidestick, and biodynamic coupling.

Cockpit accelerations move the pilot's body and arm; the arm moves the stick
(``notes/handling-qualities.md`` §5.3, §10 item 4). With an elastic mode that
shakes the cockpit, the loop

    elastic mode → seat acceleration → arm (BDFT) → stick → control surface → elastic mode

can become lightly damped or unstable: **biodynamic coupling**, seen in seed
001 case study 2 (Figs. 4–5) in the lateral axis, with a resonant peak of the
stick spectrum at the first antisymmetric mode, stronger when the pilot
tightens the grip.

Feedthrough model (per axis, SISO, additive to the voluntary pilot output)::

    δ_bdft(s) = −P · K_b · ωb² (s/z + 1) / (s² + 2 ζb ωb s + ωb²) · f(s)

with f the specific force at the seat along the axis [m/s²] (lateral
``g0·ny_<station>`` for the lateral stick, vertical ``g0·nz_<station>`` for
the longitudinal one), δ the control command [rad] (stick gearing 1) and K_b
the **grip gain** [rad/(m/s²)] and P = ±1 the **polarity**. With P = +1 the
minus sign is the arm's inertia below its resonance: the body and hand lag
the seat, so the stick moves opposite to the seat's acceleration. Whether a
given aircraft couples depends on the phase of its mode at the seat relative
to the control's modal force, and the net phase of real arm–torso–stick
systems (which hand, which side, torso resonances) is not established by the
sources read; P = −1 is the reversed path. Screen both polarities
(:func:`screen_coupling`) unless the arm's phase is known.

Parameters and their status (all **unconfirmed**):

- ωb, ζb, z: the shape of the Mayo (1989) collective BDFT model quoted in
  §5.3, ``(5.19 s + 452.3)/(s² + 13.7 s + 452.3)`` → ωb = 21.3 rad/s
  (3.4 Hz), ζb = 0.32, z = 87.1 rad/s; the note tags it [L, verify before
  use], and it is a *collective* (vertical) model borrowed here for a
  sidestick, inside the 2–8 Hz arm–inceptor band §5.3 gives;
- K_b: no value in the sources read; it is the swept variable ("grip");
- longitudinal axis: the same shape with :data:`LONGITUDINAL_GAIN_RATIO`
  times the lateral gain, reflecting seed 001's remark that the seat
  supports the body vertically and the fore–aft stick is less fed by
  vertical motion — a qualitative statement, the ratio is this module's.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from flexflight.analysis.pilot.models import (
    PADE_ORDER,
    AttitudeLoop,
    close_attitude_loops,
    connect,
    transfer_function_block,
)
from flexflight.analysis.stability.root_locus import RootLocus, root_locus
from flexflight.core.atmosphere import G0
from flexflight.errors import ModelError
from flexflight.linearize.linear_model import LinearModel
from flexflight.model.signals import Signal, SignalSet

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]

MAYO_NUMERATOR = (5.19, 452.3)
MAYO_DENOMINATOR = (1.0, 13.7, 452.3)
"""Mayo (1989) collective BDFT model as quoted in notes §5.3 [L, unconfirmed]."""
LONGITUDINAL_GAIN_RATIO = 0.25
"""Longitudinal/lateral grip-gain ratio (module docstring: an assumption, unconfirmed)."""
PROXIMITY = 0.25
"""A branch belongs to an elastic mode when it starts within this relative distance of the
aircraft's elastic pole (pilot and arm modes near the elastic mode mix with it)."""
COUPLING_DAMPING = 0.02
"""Damping ratio below which an elastic branch counts as lightly damped (coupled)."""
SOURCE = (
    "BDFT shape: Mayo (1989) collective model quoted in notes/handling-qualities.md §5.3 "
    "[L, unconfirmed; a collective model used for a sidestick]; mechanism: seed 001 case study 2"
)


@dataclass(frozen=True)
class FeedthroughModel:
    """Arm-on-stick feedthrough ``δ = −P K_b ωb² (s/z + 1)/(s² + 2ζb ωb s + ωb²) · f``.

    Parameters
    ----------
    axis
        ``lateral`` (seat f_y → ``control``, by default the aileron) or
        ``longitudinal`` (seat f_z → elevator).
    gain
        Grip gain K_b [rad/(m/s²)].
    omega
        Arm–stick natural frequency ωb [rad/s].
    zeta
        Arm–stick damping ratio ζb [-].
    zero
        Numerator zero z [rad/s].
    control
        Aircraft input the feedthrough adds to.
    polarity
        P = +1 (stick opposite to the seat force) or −1 (module docstring).
    """

    axis: str = "lateral"
    gain: float = 0.0
    omega: float = float(np.sqrt(MAYO_DENOMINATOR[2]))
    zeta: float = MAYO_DENOMINATOR[1] / (2.0 * np.sqrt(MAYO_DENOMINATOR[2]))
    zero: float = MAYO_DENOMINATOR[2] / MAYO_NUMERATOR[0]
    control: str = ""
    polarity: float = 1.0

    def __post_init__(self) -> None:
        if self.polarity not in (1.0, -1.0):
            raise ModelError(f"BDFT polarity must be +1 or -1, got {self.polarity}")
        if self.axis not in ("lateral", "longitudinal"):
            raise ModelError(f"BDFT axis must be 'lateral' or 'longitudinal', got {self.axis!r}")
        if not self.control:
            default = "aileron" if self.axis == "lateral" else "elevator"
            object.__setattr__(self, "control", default)

    @classmethod
    def longitudinal(cls, lateral_gain: float, polarity: float = 1.0) -> FeedthroughModel:
        """The longitudinal model with :data:`LONGITUDINAL_GAIN_RATIO` × ``lateral_gain``."""
        return cls("longitudinal", LONGITUDINAL_GAIN_RATIO * lateral_gain, polarity=polarity)

    def with_gain(self, gain: float) -> FeedthroughModel:
        """The same path with grip gain ``gain`` [rad/(m/s²)]."""
        return replace(self, gain=gain)

    @property
    def loop_gain(self) -> float:
        """P·K_b: the k of u = −k·(shape output) [rad/(m/s²)]."""
        return self.polarity * self.gain

    @property
    def numerator(self) -> FloatArray:
        """Unit-gain shape numerator ωb² (s/z + 1), descending powers of s."""
        return np.array([self.omega**2 / self.zero, self.omega**2])

    @property
    def denominator(self) -> FloatArray:
        """s² + 2ζb ωb s + ωb²."""
        return np.array([1.0, 2.0 * self.zeta * self.omega, self.omega**2])

    def response(self, omega: ArrayLike) -> ComplexArray:
        """δ/f (jω) [rad/(m/s²)] including −P K_b, at ω [rad/s]."""
        s = 1j * np.asarray(omega, dtype=float)
        shape = np.polyval(self.numerator, s) / np.polyval(self.denominator, s)
        return np.asarray(-self.loop_gain * shape)

    def seat_output(self, station: str) -> str:
        """The load-factor output that drives this axis at ``station`` (``ny_pilot``)."""
        return f"{'ny' if self.axis == 'lateral' else 'nz'}_{station}"

    def shape_block(self) -> LinearModel:
        """Unit-gain shape block: input ``<axis>_seat_force`` [m/s²], output ``<control>_bdft``."""
        return transfer_function_block(
            self.numerator,
            self.denominator,
            Signal(f"{self.axis}_seat_force", "m/s^2", "specific force at the seat"),
            Signal(f"{self.control}_bdft", "rad", "feedthrough shape output per unit grip"),
            f"arm_{self.axis}",
        )


def _with_feedthrough_open(
    loop_model: LinearModel, bdft: FeedthroughModel, station: str
) -> LinearModel:
    """Pilot-closed aircraft with the unit BDFT shape in series: control in, shape out."""
    block = bdft.shape_block()
    return connect(
        [loop_model, block],
        [(bdft.seat_output(station), block.inputs.names[0], G0)],
        list(loop_model.inputs.names),
        [*loop_model.outputs.names, block.outputs.names[0]],
    )


def coupled_model(
    aircraft: LinearModel,
    loops: Sequence[AttitudeLoop],
    feedthrough: Sequence[FeedthroughModel] = (),
    *,
    station: str = "pilot",
    pade_order: int = PADE_ORDER,
) -> LinearModel:
    """Aircraft + pilots on attitude errors + arm feedthrough, all loops closed.

    Parameters
    ----------
    aircraft
        Aircraft linear model with ``n{y,z}_<station>`` outputs.
    loops
        Voluntary pilot loops (:class:`~flexflight.analysis.pilot.models.AttitudeLoop`).
    feedthrough
        BDFT paths (at most one per axis), each closed with its grip gain.
    station
        Seat station name.
    pade_order
        Padé order of the pilot delays.

    Returns
    -------
    LinearModel
        As :func:`~flexflight.analysis.pilot.models.close_attitude_loops`, plus the
        outputs ``<control>_bdft`` (involuntary command [rad]) and
        ``<control>_stick`` (voluntary + involuntary [rad]) where a feedthrough
        path exists.
    """
    model = close_attitude_loops(aircraft, loops, pade_order)
    for bdft in feedthrough:
        open_model = _with_feedthrough_open(model, bdft, station)
        shape = f"{bdft.control}_bdft"
        k = open_model.outputs.index(shape)
        j = open_model.inputs.index(bdft.control)
        # close u = −k y (y: shape output, strictly proper) and report −k y as the command
        gain = bdft.loop_gain
        A = open_model.A - gain * np.outer(open_model.B[:, j], open_model.C[k])
        C = open_model.C - gain * np.outer(open_model.D[:, j], open_model.C[k])
        C[k] *= -gain
        D = open_model.D.copy()
        D[k] *= -gain
        model = LinearModel(
            A,
            open_model.B,
            C,
            D,
            open_model.states,
            open_model.inputs,
            open_model.outputs,
            model.point,
            {**model.diagnostics, f"bdft_{bdft.axis}_gain": bdft.gain},
        )
    return _with_stick_outputs(model, loops, feedthrough)


def _with_stick_outputs(
    model: LinearModel, loops: Sequence[AttitudeLoop], feedthrough: Sequence[FeedthroughModel]
) -> LinearModel:
    """Append ``<control>_stick`` = pilot + bdft (+ the external input on that control)."""
    rows_c, rows_d, signals = [], [], []
    for bdft in feedthrough:
        c = model.C[model.outputs.index(f"{bdft.control}_bdft")].copy()
        d = model.D[model.outputs.index(f"{bdft.control}_bdft")].copy()
        for loop in loops:
            if loop.control == bdft.control:
                c += model.C[model.outputs.index(f"{loop.control}_pilot")]
                d += model.D[model.outputs.index(f"{loop.control}_pilot")]
        d[model.inputs.index(bdft.control)] += 1.0
        rows_c.append(c)
        rows_d.append(d)
        signals.append(Signal(f"{bdft.control}_stick", "rad", "stick: voluntary + feedthrough"))
    if not signals:
        return model
    return LinearModel(
        model.A,
        model.B,
        np.vstack([model.C, *rows_c]),
        np.vstack([model.D, *rows_d]),
        model.states,
        model.inputs,
        SignalSet((*model.outputs.signals, *signals)),
        model.point,
        model.diagnostics,
    )


def elastic_poles(model: LinearModel) -> dict[str, complex]:
    """For each elastic mode (states ``eta_<m>``, ``eta_dot_<m>``), its eigenvalue (Im > 0).

    The 2×2 block of A on the mode's own two states (structure plus aerodynamic
    stiffness and damping) gives an estimate; the eigenvalue of A nearest to
    it is the mode's, each eigenvalue used once (modes in state order). Modes
    strongly coupled to each other can swap; the rigid-body roots lie far away.
    """
    values = np.linalg.eigvals(model.A)
    upper = [i for i in range(values.size) if values[i].imag > 1e-9]
    found: dict[str, complex] = {}
    for name in model.states.names:
        if not name.startswith("eta_") or name.startswith("eta_dot_"):
            continue
        mode = name.removeprefix("eta_")
        rows = model.states.indices([name, f"eta_dot_{mode}"])
        estimate = np.linalg.eigvals(model.A[np.ix_(rows, rows)])
        guess = estimate[np.argmax(estimate.imag)]
        free = [i for i in upper if complex(values[i]) not in found.values()]
        if free:
            found[mode] = complex(values[min(free, key=lambda i: abs(values[i] - guess))])
    return found


def damping(eigenvalues: ArrayLike) -> FloatArray:
    """ζ = −Re λ / |λ| [-] (1 for λ = 0)."""
    lam = np.asarray(eigenvalues, dtype=complex)
    size = np.abs(lam)
    return np.where(size > 0.0, -lam.real / np.where(size > 0.0, size, 1.0), 1.0)


@dataclass(frozen=True)
class CouplingLocus:
    """Closed-loop eigenvalues of pilot + feedthrough + aircraft over grip gains.

    Parameters
    ----------
    locus
        The root locus of u = −P K_b·(shape output) on the feedthrough control
        (:func:`~flexflight.analysis.stability.root_locus.root_locus`; its gains are P K_b).
    grip
        Grip gains K_b ≥ 0 [rad/(m/s²)], one per locus gain.
    polarity
        P of the feedthrough path.
    elastic
        Mode name → indices of its branches (:func:`_elastic_branches`: with
        the pilot in the loop, a neuromuscular mode of similar frequency mixes
        with the elastic mode, and both members of the pair are counted).
    threshold
        Damping ratio that marks coupling [-].
    """

    locus: RootLocus
    grip: FloatArray
    polarity: float
    elastic: dict[str, tuple[int, ...]]
    threshold: float = COUPLING_DAMPING

    @property
    def gains(self) -> FloatArray:
        """Grip gains K_b [rad/(m/s²)]."""
        return self.grip

    def branch(self, mode: str) -> ComplexArray:
        """Eigenvalues [1/s] of the branch of ``mode`` least damped at the largest gain."""
        branches = self.locus.branches[:, list(self.elastic[mode])]
        return np.asarray(branches[:, np.argmin(damping(branches[-1]))])

    def damping(self, mode: str) -> FloatArray:
        """Least ζ [-] over the branches of ``mode``, at each gain."""
        return np.asarray(damping(self.locus.branches[:, list(self.elastic[mode])]).min(axis=1))

    def onset(self, mode: str, threshold: float | None = None) -> float:
        """Smallest grip gain [rad/(m/s²)] where ζ of ``mode`` falls to ``threshold`` (nan: never).

        Linear interpolation between grid gains.
        """
        level = self.threshold if threshold is None else threshold
        zeta, gains = self.damping(mode), self.gains
        below = np.nonzero(zeta <= level)[0]
        if below.size == 0:
            return float("nan")
        i = int(below[0])
        if i == 0:
            return float(gains[0])
        fraction = (zeta[i - 1] - level) / (zeta[i - 1] - zeta[i])
        return float(gains[i - 1] + fraction * (gains[i] - gains[i - 1]))

    def instability(self, mode: str) -> float:
        """Grip gain where the elastic branch of ``mode`` crosses into Re λ > 0 (nan: never)."""
        return self.onset(mode, 0.0)

    def least_damped(self, above: float) -> FloatArray:
        """Smallest ζ [-] at each gain over all branches with |λ| > ``above`` [rad/s]."""
        lam = self.locus.branches
        zeta = np.where(np.abs(lam) > above, damping(lam), np.inf)
        return np.asarray(zeta.min(axis=1))


def coupling_locus(
    aircraft: LinearModel,
    loops: Sequence[AttitudeLoop],
    feedthrough: FeedthroughModel,
    gains: ArrayLike,
    *,
    station: str = "pilot",
    pade_order: int = PADE_ORDER,
    threshold: float = COUPLING_DAMPING,
) -> CouplingLocus:
    """Root locus of the feedthrough loop over grip gains, with the elastic branches named.

    Parameters
    ----------
    aircraft
        Aircraft linear model (rigid, quasi-static or with dynamic modes).
    loops
        Voluntary pilot loops, closed at their own gains.
    feedthrough
        The BDFT path (its ``gain`` is ignored: ``gains`` are swept; its
        polarity is kept).
    gains
        Grip gains K_b ≥ 0 [rad/(m/s²)], strictly increasing, from 0 for
        branches that start at the pilot-closed poles.
    station
        Seat station.
    pade_order
        Padé order of the pilot delays.
    threshold
        Damping ratio that marks coupling [-].
    """
    loop_model = close_attitude_loops(aircraft, loops, pade_order)
    open_model = _with_feedthrough_open(loop_model, feedthrough, station)
    grip = np.asarray(gains, dtype=float)
    if np.any(grip < 0.0):
        raise ModelError("grip gains must be ≥ 0: the polarity carries the sign")
    locus = root_locus(
        open_model, f"{feedthrough.control}_bdft", feedthrough.control, feedthrough.polarity * grip
    )
    elastic = _elastic_branches(open_model, locus, elastic_poles(aircraft))
    return CouplingLocus(locus, grip, feedthrough.polarity, elastic, threshold)


def _elastic_branches(
    model: LinearModel, locus: RootLocus, poles: dict[str, complex]
) -> dict[str, tuple[int, ...]]:
    """Branches of each elastic mode at the start of the locus.

    A starting pole (Im ≥ 0) within :data:`PROXIMITY` of an aircraft elastic
    pole belongs to the mode whose ``eta`` state dominates its eigenvector
    among the ``eta`` states (modal coordinates: comparable units); poles
    with no ``eta`` content (the arm, not yet fed back) belong to none.
    """
    values, vectors = np.linalg.eig(model.A)
    rows = {m: model.states.index(f"eta_{m}") for m in poles}
    found: dict[str, list[int]] = {m: [] for m in poles}
    for branch, start in enumerate(locus.branches[0]):
        if start.imag < 0.0 or not any(
            abs(start - p) <= PROXIMITY * abs(p) for p in poles.values()
        ):
            continue
        v = vectors[:, int(np.argmin(np.abs(values - start)))]
        content = {m: abs(v[r]) for m, r in rows.items()}
        if sum(content.values()) > 1e-9 * np.linalg.norm(v):
            found[max(content, key=content.__getitem__)].append(branch)
    return {m: tuple(b) for m, b in found.items() if b}


def screen_coupling(
    aircraft: LinearModel,
    loops: Sequence[AttitudeLoop],
    feedthrough: FeedthroughModel,
    gains: ArrayLike,
    **options: Any,
) -> tuple[CouplingLocus, CouplingLocus]:
    """:func:`coupling_locus` for polarity +1 and −1 (the arm's phase is unconfirmed).

    ``options`` go to :func:`coupling_locus`.
    """
    return (
        coupling_locus(aircraft, loops, replace(feedthrough, polarity=1.0), gains, **options),
        coupling_locus(aircraft, loops, replace(feedthrough, polarity=-1.0), gains, **options),
    )
