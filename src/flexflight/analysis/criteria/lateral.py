"""Mode requirements: roll-mode time constant, Dutch roll, spiral and phugoid (MIL-F-8785C).

Values come from the labelled eigenvalues of :func:`flexflight.analysis.stability.modes`
(a rigid-body mode with a large elastic share is labelled ``elastic <name>``
and used the same way):

``roll``        τR = -1/λ [s]
``dutch roll``  ωd [rad/s], ζd [-], ζd ωd [rad/s]
``spiral``      time to double amplitude ln 2 / λ [s] (inf when stable or neutral)
``phugoid``     ζp [-], ωp [rad/s], time to double ln 2 / Re λ [s] (inf when stable)

Boundaries in ``data/lateral.yaml`` (all [L], ``notes/handling-qualities.md`` §2.7, §3).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from flexflight.analysis.criteria.levels import table
from flexflight.analysis.criteria.result import CriterionResult, quantities
from flexflight.analysis.stability.modes import ModalResult, Mode, modes
from flexflight.errors import ModelError
from flexflight.linearize.linear_model import LinearModel

MODES = ("roll", "dutch roll", "spiral", "phugoid")
"""The modes with requirements here."""


def _time_to_double(mode: Mode) -> float:
    growth = mode.eigenvalue.real
    return float(np.log(2.0) / growth) if growth > 0 else float("inf")


_QUANTITIES: dict[str, Callable[[Mode], list[tuple[str, float, str, str]]]] = {
    "roll": lambda m: [("tau_r", m.time_constant, "s", "roll-mode time constant")],
    "dutch roll": lambda m: [
        ("omega_d", m.frequency, "rad/s", "Dutch roll frequency"),
        ("zeta_d", m.damping, "-", "Dutch roll damping ratio"),
        ("zeta_omega_d", m.damping * m.frequency, "rad/s", "Dutch roll zeta omega"),
    ],
    "spiral": lambda m: [
        ("spiral_t2", _time_to_double(m), "s", "time to double amplitude"),
        ("eigenvalue", m.eigenvalue.real, "1/s", "spiral root"),
    ],
    "phugoid": lambda m: [
        ("zeta_p", m.damping, "-", "phugoid damping ratio"),
        ("omega_p", m.frequency, "rad/s", "phugoid frequency"),
        ("phugoid_t2", _time_to_double(m), "s", "time to double amplitude"),
    ],
}


def _find(result: ModalResult, name: str) -> Mode:
    for label in (name, f"elastic {name}"):
        for mode in result.modes:
            if mode.label == label:
                return mode
    raise ModelError(f"no {name!r} mode; labels: {[m.label for m in result.modes]}")


def mode_requirement(
    model: LinearModel | ModalResult,
    mode: str,
    *,
    aircraft_class: str,
    category: str,
) -> CriterionResult:
    """Level of one mode's requirement.

    Parameters
    ----------
    model
        Linear model, or its labelled modes.
    mode
        ``roll``, ``dutch roll``, ``spiral`` or ``phugoid``.
    aircraft_class, category
        MIL-F-8785C class and flight-phase category.

    Returns
    -------
    CriterionResult
        The mode's quantities (module docstring) and rating.
    """
    if mode not in _QUANTITIES:
        raise ModelError(f"no requirement for mode {mode!r}; known: {MODES}")
    labelled = model if isinstance(model, ModalResult) else modes(model)
    found = _find(labelled, mode)
    values = quantities(_QUANTITIES[mode](found))
    limits = table("lateral.yaml", aircraft_class, category, mode=mode)
    numbers = {k: q.value for k, q in values.items()}
    return CriterionResult(
        name=mode,
        values=values,
        rating=limits.rate(numbers) if limits is not None else None,
        boundaries=(limits,) if limits is not None else (),
        notes=(f"mode labelled {found.label!r}, eigenvalue {found.eigenvalue:.4g} 1/s",),
    )


def mode_requirements(
    model: LinearModel,
    *,
    aircraft_class: str,
    category: str,
    names: Sequence[str] = MODES,
) -> dict[str, CriterionResult]:
    """:func:`mode_requirement` for several modes, computing the eigenvalues once.

    A mode the model does not have (a longitudinal-only model has no roll, Dutch
    roll or spiral) gives a ``not rated`` result whose note says so; the other
    modes are still rated.
    """
    labelled = modes(model)
    found: dict[str, CriterionResult] = {}
    for name in names:
        try:
            found[name] = mode_requirement(
                labelled, name, aircraft_class=aircraft_class, category=category
            )
        except ModelError as error:
            if name not in _QUANTITIES:
                raise
            found[name] = CriterionResult(
                name=name, values={}, rating=None, notes=(f"not rated: {error}",)
            )
    return found
