"""HALE wing (catalog structure ``hale-wing``): linear flutter and divergence.

Source: Patil, M. J., Hodges, D. H. and Cesnik, C. E. S., "Nonlinear
aeroelasticity and flight dynamics of high-altitude long-endurance aircraft",
J. Aircraft 38(1), 2001: the linear (undeformed) flutter speed 32.21 m/s at
22.61 rad/s and the divergence speed 37.29 m/s at 20 km (ρ = 0.0889 kg/m³),
with Peters' finite-state inflow; as quoted in beam-benchmarks.md and widely
in the literature (not re-checked against the paper itself).

Here: the package's beam finite elements (16 elements) and strip theory with
a = 2π, a.c. at 25 % chord (0.25 m ahead of the elastic axis), p-k with
Theodorsen's function and Jones' two-lag finite state. Tolerance 3 % on speed
and frequency: Theodorsen/Jones strip theory vs Peters inflow (both 2-D,
no tip loss) differ by about 1 %; divergence is quasi-steady and must agree
closely (1 %).
"""

from __future__ import annotations

import numpy as np
import pytest

from flexflight import catalog
from flexflight.analysis.stability.clamped_wing import pk_analysis, state_space_onsets
from flexflight.compose.fem import solve_modes
from flexflight.compose.unsteady import JONES_WAGNER, finite_state_wing, quasi_steady_matrices
from flexflight.model.lifting_surface import LiftingSurface

DENSITY = 0.0889  # [kg/m^3], 20 km
SPEEDS = np.linspace(5.0, 45.0, 81)  # [m/s], from low speed so the p-k branches start near in-vacuo


@pytest.fixture(scope="module")
def wing():  # type: ignore[no-untyped-def]
    structure = catalog.load_structure("hale-wing")
    basis = solve_modes(structure, None, 6).basis
    nodes = structure.members[0].node_names
    surface = LiftingSurface("wing", nodes, np.full(len(nodes), 1.0), np.full(len(nodes), 0.25))
    return basis, surface


def test_pk_flutter_and_divergence(wing) -> None:  # type: ignore[no-untyped-def]
    basis, surface = wing
    result = pk_analysis(basis, [surface], DENSITY, SPEEDS)
    flutter = result.flutter
    assert flutter is not None and flutter.mode == "mode3"  # 1st torsion drives it
    assert flutter.speed == pytest.approx(32.21, rel=0.03)
    assert flutter.frequency == pytest.approx(22.61, rel=0.03)
    divergence = next(o for o in result.onsets if o.type == "divergence")
    assert divergence.speed == pytest.approx(37.29, rel=0.01)


def test_finite_state_agrees_with_pk(wing) -> None:  # type: ignore[no-untyped-def]
    basis, surface = wing
    model = finite_state_wing(basis, [surface], JONES_WAGNER)
    onsets = state_space_onsets(lambda v: model.model(v, DENSITY).a, SPEEDS, basis)
    flutter = next(o for o in onsets if o.type == "flutter")
    assert flutter.speed == pytest.approx(32.21, rel=0.03)
    qd = quasi_steady_matrices(basis, [surface]).divergence_dynamic_pressure()
    assert np.sqrt(2 * qd / DENSITY) == pytest.approx(37.29, rel=0.01)
