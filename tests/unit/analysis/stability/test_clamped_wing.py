"""Clamped-wing flutter analyses (flexflight.analysis.stability.clamped_wing).

The numbers against closed forms and published cases are in tests/unit/compose/test_strip.py
and tests/validation/test_{goland,hale}_flutter.py; here: the onsets carry the fields of the
aircraft sweep's onsets, and the names' old home still imports them for one release.
"""

import importlib

import numpy as np
import pytest
import scipy.linalg

from flexflight.analysis.stability import clamped_wing, onset
from flexflight.compose.strip import Quadrature
from flexflight.compose.unsteady import finite_state_wing
from flexflight.core import modal_assurance
from flexflight.model.lifting_surface import LiftingSurface
from flexflight.model.modal_basis import ModalBasis

RHO = 1.225


def section() -> tuple[ModalBasis, LiftingSurface]:
    """Two-mode plunge-pitch wing (test_strip.typical_section_basis, μ = 20)."""
    m = 20 * np.pi * RHO
    mass = np.array([[m, 0.1 * m], [0.1 * m, 0.25 * m]])
    stiffness = np.diag([m * 20.0**2, 0.25 * m * 50.0**2])
    omega2, vectors = scipy.linalg.eigh(stiffness, mass)
    shapes = np.zeros((2, 6, 2))
    shapes[:, 2, :] = vectors[0]
    shapes[:, 4, :] = vectors[1]
    basis = ModalBasis(
        ("root", "tip"),
        np.array([[0.0, 0.0, 0.0], [0.0, 1.0, 0.0]]),
        ("plunge", "pitch"),
        np.sqrt(omega2),
        np.ones(2),
        shapes,
        ("unknown",) * 2,
        ("",) * 2,
        np.zeros(2),
    )
    return basis, LiftingSurface("section", ("root", "tip"), np.full(2, 2.0), np.full(2, 0.3))


def test_pk_and_state_space_onsets_fill_the_aircraft_onset_fields() -> None:
    basis, wing = section()
    speeds = np.linspace(20.0, 200.0, 37)
    pk = clamped_wing.pk_analysis(basis, [wing], RHO, speeds, quadrature=Quadrature(1))
    model = finite_state_wing(basis, [wing], quadrature=Quadrature(1))
    finite = clamped_wing.state_space_onsets(lambda v: model.model(v, RHO).a, speeds, basis)
    flutters = [pk.flutter, next(o for o in finite if o.type == "flutter")]
    for found in flutters:
        assert isinstance(found, onset.Onset)
        low, high = found.bracket
        assert high - low == pytest.approx(5.0) and low <= found.speed <= high
        assert found.direction == "destabilizing" and not found.rigid_body
        assert abs(found.real_part) < 1e-5 * found.frequency  # the refinement residual
        assert found.evaluations >= 3
        assert found.to_dict()["type"] == "flutter"


@pytest.mark.parametrize(
    ("old", "name", "new"),
    [
        ("flexflight.compose.unsteady", "pk_analysis", clamped_wing),
        ("flexflight.compose.unsteady", "PKOptions", clamped_wing),
        ("flexflight.compose.unsteady", "PKResult", clamped_wing),
        ("flexflight.compose.unsteady", "state_space_onsets", clamped_wing),
        ("flexflight.compose.unsteady", "NEUTRAL_DAMPING", clamped_wing),
        ("flexflight.compose.unsteady", "Onset", onset),
        ("flexflight.analysis.stability.eigen_tracking", "mac", modal_assurance),
    ],
)
def test_moved_names_import_from_their_old_module_with_a_warning(old, name, new) -> None:
    module = importlib.import_module(old)
    with pytest.warns(DeprecationWarning, match=f"{old}.{name} moved to {new.__name__}"):
        value = getattr(module, name)
    assert value is getattr(new, name)
    with pytest.raises(AttributeError):
        module.no_such_name  # noqa: B018
