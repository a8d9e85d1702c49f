"""A short-period model with an unmeasured vertical gust, and simulated records of it.

Shared by the filter-error tests (tests/unit/identify/test_filter_error.py and
tests/validation/test_filter_error_turbulence.py); the true values are invented.
"""

from __future__ import annotations

import numpy as np
from scipy.signal import cont2discrete

from flexflight.identify.structures.linear_structure import LinearStructure, Parameter
from flexflight.identify.structures.parameterized_model import ManeuverRecord

TRUTH = {"Z_a": -1.2, "Z_d": -0.15, "M_a": -4.0, "M_q": -1.5, "M_d": -6.0}
DT = 0.04  # [s]


def gust_structure(nz: bool = False, delay: float = 0.0) -> LinearStructure:
    """α̇ = Z_α(α + α_g) + q + Z_δ δ, q̇ = M_α(α + α_g) + M_q q + M_δ δ; optional n_z."""
    outputs = ("alpha", "q", "nz") if nz else ("alpha", "q")
    return LinearStructure(
        states=("alpha", "q"),
        inputs=("de", "ag"),
        outputs=outputs,
        parameters=tuple(Parameter(k, v) for k, v in TRUTH.items()),
        F={
            ("alpha", "alpha"): "Z_a",
            ("alpha", "q"): 1.0,
            ("q", "alpha"): "M_a",
            ("q", "q"): "M_q",
        },
        G={
            ("alpha", "de"): "Z_d",
            ("q", "de"): "M_d",
            ("alpha", "ag"): "Z_a",
            ("q", "ag"): "M_a",
        },
        H0={("alpha", "alpha"): 1.0, ("q", "q"): 1.0} | ({("nz", "q"): 5.0} if nz else {}),
        H1={("nz", "alpha"): -5.0} if nz else {},
        delays={"de": delay} if delay else {},
    )


def gust_record(seed: int, gust: float = 0.0, nz: bool = False, name: str = "m1") -> ManeuverRecord:
    """A 3-2-1-1 elevator input, 12 s at 25 Hz, white noise and a sample-held white gust."""
    structure = gust_structure(nz)
    t = np.arange(0.0, 12.0, DT)
    u = np.zeros((t.size, 2))
    edges = 1.0 + np.cumsum([0.0, 0.9, 0.6, 0.3, 0.3])
    for k, sign in enumerate((1, -1, 1, -1)):
        u[(t >= edges[k]) & (t < edges[k + 1]), 0] = 0.05 * sign
    rng = np.random.default_rng(seed)
    u[:, 1] = rng.normal(size=t.size) * gust  # sample-held gust, exact under ZOH below
    y = structure.simulate(None, t, u * [1.0, 0.0])[0]
    model = structure.linear_model()
    phi, gamma, c, d, _ = cont2discrete(
        (model.A, model.B[:, 1:], model.C, model.D[:, 1:]), DT, method="zoh"
    )
    x = np.zeros(2)
    for k in range(t.size):
        y[k] += c @ x + d[:, 0] * u[k, 1]
        x = phi @ x + gamma[:, 0] * u[k, 1]
    noise = np.array([2e-3, 5e-3, 1e-2][: y.shape[1]])
    z = y + rng.normal(size=y.shape) * noise
    measured = u * [1.0, 0.0]  # the gust is not measured
    return ManeuverRecord(name, t, measured, z, structure.inputs, structure.outputs)
