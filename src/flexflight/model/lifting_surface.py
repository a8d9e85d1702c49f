"""Lifting surfaces for strip theory: the aerodynamic description of a wing half,
a horizontal-tail half or a fin laid along a chain of structural nodes.

The reference line of a surface is its elastic axis: an ordered chain of node
names of a :class:`~flexflight.model.modal_basis.ModalBasis`, root to tip. Its
geometry (span, dihedral, sweep, position relative to the c.g.) is taken from
the nodes' positions; the surface adds what the structure does not know:
chords, the aerodynamic-centre offset e_W (seed 003, appendix), lift-curve
slopes, incidence, controls and tail downwash.

Each half of a symmetric surface is its own ``LiftingSurface`` on its own
nodes (``wing_right`` and ``wing_left``): a free-free aircraft's modal basis
holds both halves as separate nodes, an antisymmetric control is given as two
strips of opposite ``sign``, and a clamped half wing is simply one surface.

Signs (body axes x forward, y right, z down):

* the section normal ``n`` is perpendicular to x and to the reference line,
  pointing up (``n_z < 0``) on a ``horizontal`` surface and to the right
  (``n_y > 0``) on a ``vertical`` one; section lift acts along ``n``;
* the local angle of attack is positive when the air comes from the side
  opposite to ``n`` (from below on a wing, from the left on a fin);
* incidence and twist are positive leading edge towards ``n``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from flexflight.core.arrays import finite_array
from flexflight.errors import ModelError

FloatArray = NDArray[np.float64]
Orientation = Literal["horizontal", "vertical"]


def _per_node(value: FloatArray, n_nodes: int, what: str) -> FloatArray:
    return finite_array(value, (n_nodes,), f"{what} (one value per node)")


@dataclass(frozen=True)
class ControlStrip:
    """A control surface over part of a lifting surface's span.

    Parameters
    ----------
    control
        Input name of the control (``aileron``, ``elevator`` ...).
    span_range
        ``(start, end)`` as fractions of the reference-line length from the
        root, ``0 <= start < end <= 1``.
    effectiveness
        Flap effectiveness τ = dα/dδ [-]: the change of the section's
        effective angle of attack per unit deflection.
    section_moment
        dc_m,ac/dδ [1/rad]: section pitching-moment coefficient about the
        aerodynamic centre per unit deflection (negative for a trailing-edge
        down flap), positive leading edge towards the section normal.
    sign
        +1 or -1: how the input deflects this strip (an aileron is +1 on one
        half and -1 on the other).
    """

    control: str
    span_range: tuple[float, float]
    effectiveness: float
    section_moment: float = 0.0
    sign: float = 1.0

    def __post_init__(self) -> None:
        start, end = self.span_range
        if not 0.0 <= start < end <= 1.0:
            raise ModelError(
                f"control strip {self.control}: span_range {self.span_range} must satisfy "
                "0 <= start < end <= 1"
            )
        if self.sign not in (1.0, -1.0):
            raise ModelError(f"control strip {self.control}: sign must be +1 or -1")
        if not (np.isfinite(self.effectiveness) and np.isfinite(self.section_moment)):
            raise ModelError(f"control strip {self.control}: coefficients must be finite")


@dataclass(frozen=True)
class LiftingSurface:
    """One lifting surface (a wing half, a tail half or a fin) along structural nodes.

    Parameters
    ----------
    name
        Identifier (``wing_right``).
    nodes
        Node names of its reference (elastic) line in the modal basis, root to
        tip, at least two.
    chords
        Streamwise chord at each node [m], positive; linear in between.
    ac_offsets
        Distance of the aerodynamic centre ahead of the reference line at each
        node, e_W of seed 003 [m], positive forward (a.c. at 25 % chord and
        elastic axis at 33 % chord give +0.08 c).
    orientation
        ``"horizontal"`` (wing, horizontal tail: lift up) or ``"vertical"``
        (fin: side force to the right).
    lift_slopes
        Section lift-curve slope a at each node [1/rad]; ``None`` means the
        thin-airfoil value 2π everywhere.
    incidence
        Angle of the section's zero-lift line to the body x axis at each node
        [rad], positive leading edge towards the normal (geometric incidence
        plus twist minus the zero-lift angle); ``None`` means zero.
    controls
        Control strips on this surface.
    downwash_gradient
        dε/dα [-] of the downwash a wing ahead induces at this surface (a
        horizontal tail); 0 for none.
    downwash_lag
        Distance [m] the downwash travels from the wing to this surface (wing
        a.c. to tail a.c.): ε(t) = dε/dα · α(t − lag / V), giving an α̇ term.
    """

    name: str
    nodes: tuple[str, ...]
    chords: FloatArray
    ac_offsets: FloatArray
    orientation: Orientation = "horizontal"
    lift_slopes: FloatArray | None = None
    incidence: FloatArray | None = None
    controls: tuple[ControlStrip, ...] = ()
    downwash_gradient: float = 0.0
    downwash_lag: float = 0.0

    def __post_init__(self) -> None:
        where = f"lifting surface {self.name}"
        n = len(self.nodes)
        if n < 2:
            raise ModelError(f"{where}: at least two nodes are required, got {n}")
        if len(set(self.nodes)) != n:
            raise ModelError(f"{where}: node names must be unique")
        if self.orientation not in ("horizontal", "vertical"):
            raise ModelError(f"{where}: orientation must be 'horizontal' or 'vertical'")
        chords = _per_node(self.chords, n, f"{where}.chords")
        offsets = _per_node(self.ac_offsets, n, f"{where}.ac_offsets")
        if np.any(chords <= 0.0):
            raise ModelError(f"{where}.chords: chords must be positive")
        object.__setattr__(self, "chords", chords)
        object.__setattr__(self, "ac_offsets", offsets)
        if self.lift_slopes is not None:
            slopes = _per_node(self.lift_slopes, n, f"{where}.lift_slopes")
            if np.any(slopes <= 0.0):
                raise ModelError(f"{where}.lift_slopes: slopes must be positive")
            object.__setattr__(self, "lift_slopes", slopes)
        if self.incidence is not None:
            incidence = _per_node(self.incidence, n, f"{where}.incidence")
            object.__setattr__(self, "incidence", incidence)
        if not (np.isfinite(self.downwash_gradient) and 0.0 <= self.downwash_gradient < 1.0):
            raise ModelError(f"{where}.downwash_gradient: expected 0 <= dε/dα < 1")
        if not (np.isfinite(self.downwash_lag) and self.downwash_lag >= 0.0):
            raise ModelError(f"{where}.downwash_lag: expected a distance >= 0")
        if self.orientation == "vertical" and self.downwash_gradient != 0.0:
            raise ModelError(f"{where}: downwash applies to horizontal surfaces only")
        names = [strip.control for strip in self.controls]
        if len(set(names)) != len(names):
            raise ModelError(f"{where}: one control strip per control, got {names}")
