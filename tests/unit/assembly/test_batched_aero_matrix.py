"""A batch of coefficient matrices evaluates like separate systems (regression against the
2-D kernel, which the other assembly tests validate)."""

from __future__ import annotations

import numpy as np
import pytest

from flexflight import catalog
from flexflight.assembly import kernel
from flexflight.assembly.options import ModeSelection, ModeTreatment
from flexflight.assembly.parameters import LEADING_FEATURES
from flexflight.assembly.system import build_system
from flexflight.errors import ModelError


def _states(system, n: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    x = np.zeros((n, len(system.states)))
    x[:, 0] = 150.0 + rng.normal(0, 5, n)
    x[:, 1] = rng.normal(0, 2, n)
    x[:, 2] = 10.0 + rng.normal(0, 2, n)
    x[:, 3:6] = rng.normal(0, 0.1, (n, 3))
    quat = rng.normal(0, 0.05, (n, 4))
    quat[:, 0] = 1.0
    x[:, 6:10] = quat / np.linalg.norm(quat, axis=1, keepdims=True)
    x[:, 12] = -3000.0
    x[:, 13:] = rng.normal(0, 0.01, (n, x.shape[1] - 13))
    u = np.zeros((n, len(system.inputs)))
    u[:, 0] = rng.normal(0, 0.05, n)
    u[:, len(system.aircraft.controls)] = 0.5
    return x, u


def _perturbed(matrix: np.ndarray, n: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    batch = matrix * (1.0 + 0.3 * rng.normal(size=(n, *matrix.shape)))
    alpha_dot = LEADING_FEATURES.index("alpha_dot")
    batch[:, :6, alpha_dot] += rng.normal(0, 0.5, (n, 6))  # implicit α̇ terms everywhere
    return batch


@pytest.mark.parametrize("name", ["waszak-schmidt", "mAEWing1"])
def test_batch_equals_separate_systems(name: str) -> None:
    aircraft = catalog.load(name)
    modes = aircraft.mode_names
    selection = ModeSelection(
        ModeTreatment.QUASI_STATIC, {modes[0]: ModeTreatment.DYNAMIC, modes[-1]: ModeTreatment.OFF}
    )
    system = build_system(aircraft, modes=selection)
    assert system.params.quasi_static.size > 0
    batch = _perturbed(system.params.matrix, 3, 1)
    x, u = _states(system, 3, 2)
    batched = kernel.evaluate(x, u, system.params.with_matrix(batch))
    assert system.params.with_matrix(batch).has_implicit_rates
    for i in range(3):
        single = kernel.evaluate(x[i], u[i], system.params.with_matrix(batch[i]))
        scale = np.maximum(np.abs(single.derivative), 1.0)
        np.testing.assert_allclose(
            batched.derivative[i] / scale, single.derivative / scale, rtol=0, atol=1e-12
        )
        np.testing.assert_allclose(batched.eta[i], single.eta, rtol=1e-12, atol=1e-15)


def test_batch_broadcasts_over_time_axis_and_is_complex_step_safe() -> None:
    system = build_system(catalog.load("waszak-schmidt"), modes=ModeSelection.quasi_static())
    batch = _perturbed(system.params.matrix, 2, 3)
    x, u = _states(system, 2, 4)
    p = system.params.with_matrix(batch)
    stacked = kernel.evaluate(np.stack([x, x]), np.stack([u, u]), p).derivative
    np.testing.assert_array_equal(stacked[0], stacked[1])
    h = 1e-30
    dx = np.zeros_like(x, dtype=complex)
    dx[:, 2] = 1j * h
    slope = kernel.evaluate(x + dx, u, p).derivative.imag / h
    step = 1e-6
    x_plus, x_minus = x.copy(), x.copy()
    x_plus[:, 2] += step
    x_minus[:, 2] -= step
    central = kernel.evaluate(x_plus, u, p).derivative - kernel.evaluate(x_minus, u, p).derivative
    np.testing.assert_allclose(slope, central / (2 * step), rtol=1e-5, atol=1e-7)


def test_bad_batch_shapes_and_compiled_refusal() -> None:
    system = build_system(catalog.load("waszak-schmidt"))
    with pytest.raises(ModelError, match="coefficient matrix has shape"):
        system.params.with_matrix(np.zeros((2, 3)))
    pytest.importorskip("numba")
    from flexflight.assembly.compiled import compiled_parameters

    batch = np.stack([system.params.matrix] * 2)
    with pytest.raises(ModelError, match="compiled kernel takes one coefficient matrix"):
        compiled_parameters(system.params.with_matrix(batch))
