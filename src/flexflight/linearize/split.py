"""Longitudinal / lateral-directional split of a linear model, where the model allows it."""

from __future__ import annotations

import numpy as np

from flexflight.errors import ModelError
from flexflight.linearize.linear_model import LinearModel

LONGITUDINAL_STATES = ("u", "w", "q", "theta", "x_n", "h")
LATERAL_STATES = ("v", "p", "r", "phi", "psi", "y_e")


def split_axes(lin: LinearModel, tolerance: float = 1e-8) -> tuple[LinearModel, LinearModel]:
    """(longitudinal, lateral) sub-models.

    Rigid states go to their usual axis; each elastic state (and each input)
    joins the axis it couples with. A ModelError names the largest coupling
    between the axes when it exceeds ``tolerance`` relative to the largest
    entry of A (e.g. a model whose elastic modes couple both axes).
    """
    A, B = lin.A, lin.B
    names = lin.states.names
    scale = float(np.max(np.abs(A)))
    lon = {names.index(n) for n in LONGITUDINAL_STATES if n in names}
    lat = {names.index(n) for n in LATERAL_STATES if n in names}
    others = [i for i in range(len(names)) if i not in lon | lat]
    coupled = np.abs(A) + np.abs(A.T) > tolerance * scale
    changed = True
    while changed and others:
        changed = False
        for i in list(others):
            to_lon = any(coupled[i, j] for j in lon)
            to_lat = any(coupled[i, j] for j in lat)
            if to_lon and to_lat:
                raise ModelError(f"state {names[i]!r} couples the longitudinal and lateral axes")
            if to_lon or to_lat:
                (lon if to_lon else lat).add(i)
                others.remove(i)
                changed = True
    lon |= set(others)  # uncoupled leftovers
    lon_idx, lat_idx = sorted(lon), sorted(lat)
    cross = max(
        float(np.max(np.abs(A[np.ix_(lon_idx, lat_idx)]), initial=0.0)),
        float(np.max(np.abs(A[np.ix_(lat_idx, lon_idx)]), initial=0.0)),
    )
    if cross > tolerance * scale:
        i, j = (
            int(k)
            for k in np.unravel_index(
                np.argmax(np.abs(A[np.ix_(lon_idx, lat_idx)])), (len(lon_idx), len(lat_idx))
            )
        )
        raise ModelError(
            f"axes are coupled: |A[{names[lon_idx[i]]}, {names[lat_idx[j]]}]| relative "
            f"{cross / scale:.2e} exceeds {tolerance:.1e}"
        )
    inputs_lon = [
        u
        for k, u in enumerate(lin.inputs.names)
        if np.any(np.abs(B[lon_idx, k]) > 0) or not np.any(np.abs(B[lat_idx, k]) > 0)
    ]
    inputs_lat = [u for u in lin.inputs.names if u not in inputs_lon]
    return (
        lin.select(states=[names[i] for i in lon_idx], inputs=inputs_lon),
        lin.select(states=[names[i] for i in lat_idx], inputs=inputs_lat),
    )
