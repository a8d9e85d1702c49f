"""The compiled (numba) right-hand side and RK4 equal the numpy reference."""

from __future__ import annotations

import sys

import numpy as np
import pytest
from numpy.typing import NDArray

pytest.importorskip("numba")

from flexflight.assembly import compiled, kernel
from flexflight.assembly.options import ModeSelection
from flexflight.assembly.parameters import LEADING_FEATURES
from flexflight.assembly.system import System, build_system
from flexflight.core.integrators import rk4
from flexflight.errors import FlexflightError, FlightEnvelopeError, ModelError
from flexflight.model.aircraft import (
    BODY_ROWS,
    STABILITY_ROWS,
    AeroModel,
    Aircraft,
    CoefficientSet,
    CoefficientTable,
    ControlSurface,
    ElasticMode,
    ElasticModel,
    Engine,
    MassCase,
    Provenance,
    ReferenceGeometry,
    Station,
)

FloatArray = NDArray[np.float64]
CONTROLS = ("elevator", "aileron", "rudder", "flap")
MODES = ("bend1", "torsion1", "bend2")
SPAN, CHORD = 10.0, 1.6
# Plausible stability-axis derivatives (rate terms carry their reference length [m]).
STABILITY = {
    "CD": {"1": 0.03, "alpha": 0.2, "control:flap": 0.02},
    "CY": {"beta": -0.5, "beta_dot": -0.1 * SPAN / 2, "r": 0.2 * SPAN / 2, "control:rudder": 0.1},
    "CL": {"1": 0.3, "alpha": 5.0, "alpha_dot": 2.0 * CHORD / 2, "q": 5.0 * CHORD / 2},
    "Cl": {"beta": -0.08, "p": -0.4 * SPAN / 2, "r": 0.1 * SPAN / 2, "control:aileron": 0.15},
    "Cm": {"1": 0.02, "alpha": -1.0, "alpha_dot": -4.0 * CHORD / 2, "q": -12.0 * CHORD / 2},
    "Cn": {"beta": 0.1, "beta_dot": -0.02 * SPAN / 2, "r": -0.15 * SPAN / 2, "p": -0.03},
}


def _features(elastic: bool) -> tuple[str, ...]:
    names = MODES if elastic else ()
    return (
        *LEADING_FEATURES,
        *(f"control:{c}" for c in CONTROLS),
        *(f"eta:{m}" for m in names),
        *(f"eta_dot:{m}" for m in names),
    )


def _aero_matrix(
    rng: np.random.Generator, axes: str, implicit: bool, elastic: bool
) -> CoefficientSet:
    """Plausible derivatives plus small seeded perturbations in every column."""
    features = _features(elastic)
    rows = STABILITY_ROWS if axes == "stability" else BODY_ROWS
    matrix = 0.01 * rng.standard_normal((6, len(features)))
    for i, row in enumerate(STABILITY_ROWS):
        sign = -1.0 if axes == "body" and row in ("CD", "CL") else 1.0
        for feature, value in STABILITY[row].items():
            matrix[i, features.index(feature)] += sign * value
    matrix[4, features.index("control:elevator")] += -1.2
    matrix[2, features.index("control:elevator")] += 0.4 if axes == "stability" else -0.4
    if not implicit:
        matrix[:, features.index("alpha_dot")] = 0.0
        matrix[:, features.index("beta_dot")] = 0.0
    return CoefficientSet(rows, features, matrix, np.zeros(matrix.shape, dtype=bool))


def _elastic(rng: np.random.Generator, stations: tuple[str, ...]) -> ElasticModel:
    features = _features(True)
    matrix = 0.002 * rng.standard_normal((len(MODES), len(features)))
    for i, mode in enumerate(MODES):
        matrix[i, features.index("alpha")] += 0.05
        matrix[i, features.index(f"eta:{mode}")] += -0.01
        matrix[i, features.index(f"eta_dot:{mode}")] += -0.02
    modes = tuple(
        ElasticMode(
            name,
            frequency=omega,
            damping=0.02,
            generalized_mass=mass,
            shapes={s: 0.01 * rng.standard_normal(6) for s in stations},
        )
        for name, omega, mass in zip(MODES, (15.0, 25.0, 40.0), (5.0, 3.0, 2.0), strict=True)
    )
    gf = CoefficientSet(MODES, features, matrix, np.zeros(matrix.shape, dtype=bool))
    return ElasticModel(modes, force_length=2.0, generalized_forces=gf)


def _tables(axes: str) -> tuple[CoefficientTable, ...]:
    alpha = np.linspace(-0.1, 0.1, 5)
    beta = np.array([-0.1, 0.0, 0.1])
    mach = np.array([0.1, 0.3, 0.6])
    a, m = np.meshgrid(alpha, mach, indexing="ij")
    lift = "CL" if axes == "stability" else "CZ"
    return (
        CoefficientTable(lift, ("alpha", "mach"), (alpha, mach), 0.1 * a**2 + 0.05 * m * a),
        CoefficientTable("Cm", ("alpha",), (alpha,), -0.02 * np.sin(8 * alpha)),
        CoefficientTable(
            "Cn",
            ("beta", "mach", "alpha"),
            (beta, mach, alpha[:3]),
            0.01 * np.arange(27.0).reshape(3, 3, 3) ** 0.5,
        ),
    )


def _aircraft(
    axes: str, *, implicit: bool, elastic: bool, engines: int, tables: bool, seed: int
) -> Aircraft:
    rng = np.random.default_rng(seed)
    stations = ("pilot", "tip")
    inertia = np.array([[1000.0, 0.0, -100.0], [0.0, 3000.0, 0.0], [-100.0, 0.0, 3500.0]])
    direction = np.array([1.0, 0.02, 0.05]) / np.linalg.norm([1.0, 0.02, 0.05])
    return Aircraft(
        name=f"synthetic-{axes}",
        description="synthetic test aircraft",
        provenance=Provenance("test"),
        reference=ReferenceGeometry(16.0, SPAN, CHORD, np.array([0.3, 0.0, 0.1])),
        mass_cases={"nominal": MassCase("nominal", 1000.0, np.zeros(3), inertia)},
        controls=tuple(ControlSurface(c, -0.5, 0.5) for c in CONTROLS),
        engines=tuple(
            Engine(
                f"e{i}",
                3000.0,
                np.array([1.0, (-1.0) ** i * 2.0, 0.2]),
                direction,
                density_exponent=0.7 + 0.3 * i,
            )
            for i in range(engines)
        ),
        aero=AeroModel(
            axes,  # type: ignore[arg-type]
            _aero_matrix(rng, axes, implicit, elastic),
            _tables(axes) if tables else (),
        ),
        elastic=_elastic(rng, stations) if elastic else None,
        stations=tuple(Station(s, rng.standard_normal(3)) for s in stations),
    )


def _systems() -> dict[str, System]:
    wind = np.array([5.0, -3.0, 1.0])
    stability = _aircraft("stability", implicit=True, elastic=True, engines=2, tables=True, seed=1)
    body = _aircraft("body", implicit=True, elastic=True, engines=2, tables=True, seed=2)
    plain = _aircraft("body", implicit=False, elastic=True, engines=1, tables=False, seed=3)
    rigid = _aircraft("stability", implicit=False, elastic=False, engines=0, tables=False, seed=4)
    mixed = ModeSelection.from_list(MODES, ["dynamic", "quasi-static", "quasi-static"])
    return {
        "stability-dynamic-wind": build_system(stability, wind_e=wind),
        "stability-all-quasi-static": build_system(stability, modes=ModeSelection.quasi_static()),
        "body-mixed-modes-wind": build_system(body, modes=mixed, wind_e=wind),
        "body-one-mode-off-no-implicit": build_system(
            plain, modes=ModeSelection.from_list(MODES, ["dynamic", "off", "quasi-static"])
        ),
        "rigid-glider": build_system(rigid),
    }


SYSTEMS = _systems()


def _random_states(system: System, n: int, seed: int) -> tuple[FloatArray, FloatArray]:
    """Random flight states over all atmosphere layers, inputs and gusts."""
    rng = np.random.default_rng(seed)
    n_d = len(system.dynamic_modes)
    x = np.empty((n, len(system.states)))
    x[:, 0] = rng.uniform(30.0, 90.0, n)
    x[:, 1:3] = rng.uniform(-10.0, 10.0, (n, 2))
    x[:, 3:6] = rng.uniform(-1.0, 1.0, (n, 3))
    quat = rng.standard_normal((n, 4))
    x[:, 6:10] = (
        quat / np.linalg.norm(quat, axis=1, keepdims=True) * rng.uniform(0.99, 1.01, (n, 1))
    )
    x[:, 10:12] = rng.uniform(-1e4, 1e4, (n, 2))
    altitude = rng.uniform(-600.0, 31900.0, n)
    altitude[:4] = (0.0, 11000.0, 20000.0, -610.0)  # layer bases and the floor
    x[:, 12] = -altitude
    x[:, 13 : 13 + n_d] = rng.uniform(-0.1, 0.1, (n, n_d))
    x[:, 13 + n_d :] = rng.uniform(-1.0, 1.0, (n, n_d))
    n_c, n_e = len(CONTROLS), len(system.aircraft.engines)
    u = np.empty((n, len(system.inputs)))
    u[:, :n_c] = rng.uniform(-0.3, 0.3, (n, n_c))
    u[:, n_c : n_c + n_e] = rng.uniform(0.0, 1.0, (n, n_e))
    u[:, n_c + n_e :] = rng.uniform(-5.0, 5.0, (n, 3))
    return x, u


@pytest.mark.parametrize("name", SYSTEMS)
def test_derivative_equals_numpy_kernel(name: str) -> None:
    system = SYSTEMS[name]
    x, u = _random_states(system, 200, seed=len(name))
    expected = kernel.evaluate(x, u, system.params).derivative
    assert np.all(np.isfinite(expected))
    got = compiled.derivative_compiled(compiled.compiled_parameters(system.params), x, u)
    np.testing.assert_allclose(got, expected, rtol=1e-12, atol=1e-12)


def test_configurations_cover_the_kernel_features() -> None:
    params = [s.params for s in SYSTEMS.values()]
    assert {p.stability_axes for p in params} == {True, False}
    assert {p.has_implicit_rates for p in params} == {True, False}
    assert any(p.quasi_static.size and p.dynamic.size for p in params)
    assert any(p.quasi_static.size and p.has_implicit_rates for p in params)
    assert {len(p.tables) for p in params} >= {0, 3}
    assert {p.n_engines for p in params} == {0, 1, 2}
    assert any(np.any(p.wind_e) for p in params)
    assert any(np.any(p.moment_arm) for p in params)


@pytest.mark.parametrize("name", ["stability-dynamic-wind", "body-mixed-modes-wind"])
def test_rk4_equals_numpy_rk4(name: str) -> None:
    system = SYSTEMS[name]
    times = np.arange(0.0, 2.0 + 0.0025, 0.005)
    x0 = np.zeros((3, len(system.states)))
    x0[:, 0], x0[:, 2] = 60.0, 3.0
    x0[:, 6], x0[:, 8] = np.cos(0.025), np.sin(0.025)
    x0[:, 12] = -1000.0 - 500.0 * np.arange(3)
    u = np.zeros((times.size, 3, len(system.inputs)))
    u[:, :, 4] = 0.5  # throttles
    u[:, :, 5] = 0.5
    for run, amplitude in enumerate((0.0, 0.05, -0.1)):
        u[(times >= 0.5) & (times < 1.0), run, 0] = amplitude
        u[(times >= 1.0) & (times < 1.5), run, 0] = -amplitude
    u[:, 2, 8] = 2.0 * np.sin(3.0 * times)  # vertical gust on the last run
    expected = rk4(system.rhs, times, x0, u)
    assert np.all(np.isfinite(expected))
    got = compiled.compiled_rk4(system, times, x0, u)
    assert got.shape == expected.shape
    np.testing.assert_allclose(got, expected, rtol=1e-10, atol=1e-10)


@pytest.mark.parametrize(("runs", "samples"), [(17, 3), (4, 21)])
@pytest.mark.parametrize("name", SYSTEMS)
def test_outputs_equal_system_output(name: str, runs: int, samples: int) -> None:
    """The compiled outputs equal System.output (numpy) at the states reached, every layer:
    17 runs of 3 samples (a block of 16 SIMD lanes and a single run, outputs in the step
    loop) and 4 runs of 21 samples (no block: the 84 samples as lanes after the
    integration, the last block padded)."""
    system = SYSTEMS[name]
    x, u = _random_states(system, runs, seed=len(name) + 1)
    x[3, 12] = 500.0  # not at the floor of the atmosphere, where a step may leave it
    times = 0.002 * np.arange(samples)
    commands = np.broadcast_to(u, (times.size, *u.shape))
    p = compiled.compiled_parameters(system.params)
    states, outputs = compiled.rk4_outputs_compiled(p, times, x, commands)
    np.testing.assert_allclose(states, rk4(system.rhs, times, x, commands), rtol=1e-12, atol=1e-12)
    assert outputs.shape == (samples, runs, len(system.outputs))
    assert outputs.shape[2] == compiled.output_count(p)
    expected = system.output(0.0, states, commands)
    np.testing.assert_allclose(outputs, expected, rtol=1e-12, atol=1e-12)
    columns = [compiled.output_count(p) - 1, 0, 7]
    _, chosen = compiled.rk4_outputs_compiled(p, times, x, commands, columns=columns)
    np.testing.assert_allclose(chosen, expected[..., columns], rtol=1e-12, atol=1e-12)


def test_output_columns_store_those_outputs_and_bad_columns_are_refused() -> None:
    """``columns`` stores the chosen outputs in their order, bitwise the same columns of all
    outputs (the same evaluation), for a block of 16 lanes and a single run; none stores an
    empty array. Indices out of range, repeated or not integers are one-line errors."""
    system = SYSTEMS["body-mixed-modes-wind"]
    x, u = _random_states(system, 17, seed=5)
    x[:, 12] = -1000.0
    times = np.array([0.0, 0.002, 0.004])
    commands = np.broadcast_to(u, (times.size, *u.shape))
    p = compiled.compiled_parameters(system.params)
    states, every = compiled.rk4_outputs_compiled(p, times, x, commands)
    columns = [compiled.output_count(p) - 1, 0, 7]
    chosen_states, chosen = compiled.rk4_outputs_compiled(p, times, x, commands, columns=columns)
    assert np.array_equal(chosen, every[..., columns])
    assert np.array_equal(chosen_states, states)
    _, none = compiled.rk4_outputs_compiled(p, times, x, commands, columns=[])
    assert none.shape == (times.size, 17, 0)
    for bad in ([0, 0], [-1], [compiled.output_count(p)], [0.5], [[0]]):
        with pytest.raises(ModelError, match=r"^columns: expected distinct indices of the "):
            compiled.rk4_outputs_compiled(p, times, x, commands, columns=bad)


def test_a_batch_of_blocks_equals_numpy_and_stops_a_failing_lane_alone() -> None:
    """35 runs (two blocks of 16 lanes and three single runs); one run per block climbs out
    of the atmosphere: the error names the first, at the numpy path's time."""
    system = SYSTEMS["body-mixed-modes-wind"]
    x, u = _random_states(system, 35, seed=11)
    x[:, 6:10] = (1.0, 0.0, 0.0, 0.0)
    x[:, 12] = -1000.0
    times = np.arange(0.0, 0.3, 0.01)
    commands = np.broadcast_to(u, (times.size, *u.shape))
    expected = rk4(system.rhs, times, x, commands)
    p = compiled.compiled_parameters(system.params)
    np.testing.assert_allclose(
        compiled.rk4_compiled(p, times, x, commands), expected, rtol=1e-10, atol=1e-10
    )
    x[[5, 20], 12] = -84842.0
    x[[5, 20], 2] = -50.0  # climbing at 50 m/s
    with pytest.raises(FlightEnvelopeError, match=r"element 5 at t = 0\.205 s"):
        rk4(system.rhs, times, x, commands)
    with pytest.raises(FlightEnvelopeError, match=r"run 5 at t = 0\.205 s: altitude 8485"):
        compiled.rk4_compiled(p, times, x, commands)


def test_altitude_outside_the_atmosphere_raises() -> None:
    system = SYSTEMS["rigid-glider"]
    p = compiled.compiled_parameters(system.params)
    x, u = _random_states(system, 4, seed=0)
    x, u = x[:2], u[:2]
    x[1, 12] = -90000.0
    with pytest.raises(FlightEnvelopeError, match="element 1: altitude 90000 m is outside"):
        compiled.derivative_compiled(p, x, u)
    x[:, 6:10] = (1.0, 0.0, 0.0, 0.0)
    x[:, 12] = (-1000.0, -84842.0)
    x[:, 2] = -50.0  # climbing at 50 m/s
    times = np.arange(0.0, 1.0, 0.01)
    commands = np.broadcast_to(u, (times.size, *u.shape))
    with pytest.raises(FlightEnvelopeError, match=r"run 1 at t = 0\.2.* s: altitude 8485") as info:
        compiled.rk4_compiled(p, times, x, commands)
    assert isinstance(info.value, FlexflightError) and "\n" not in str(info.value)
    with pytest.raises(FlightEnvelopeError, match=r"element 1 at t = 0\.2.* s: altitude 8485"):
        rk4(system.rhs, times, x, commands)  # the numpy path stops at the same stage


def test_rejects_complex_and_mis_sized_arrays() -> None:
    system = SYSTEMS["rigid-glider"]
    p = compiled.compiled_parameters(system.params)
    x, u = _random_states(system, 4, seed=0)
    with pytest.raises(ModelError, match="real"):
        compiled.derivative_compiled(p, x + 0j, u)
    with pytest.raises(ModelError, match="expected"):
        compiled.derivative_compiled(p, x[:, :-1], u)
    with pytest.raises(ModelError, match="expected"):
        compiled.rk4_compiled(p, np.arange(3.0), x, u)


def test_missing_numba_gives_a_clear_error(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "numba", None)
    with pytest.raises(ModelError, match=r"pip install flexflight\[fast\]"):
        compiled._compiled.__wrapped__()


@pytest.mark.parametrize("name", SYSTEMS)
def test_derivative_equals_numpy_kernel_in_every_quadrant(name: str) -> None:
    """Tail-first and sideslipping air velocities, gusts that turn the air velocity into
    another quadrant than the inertial one: the same α, β, α_gust on both paths."""
    system = SYSTEMS[name]
    x, u = _random_states(system, 60, seed=7)
    x[:, 0] *= np.where(np.arange(60) % 2, -1.0, 1.0)  # half of them tail first
    x[:6, 2] = 0.0
    u[:6, -3:] = [[100, 0, 0], [0, 0, -30], [0, 25, 0], [-100, 1, 0], [0, 0, 9], [0, 0, 0]]
    expected = kernel.evaluate(x, u, system.params).derivative
    assert np.all(np.isfinite(expected))
    got = compiled.derivative_compiled(compiled.compiled_parameters(system.params), x, u)
    np.testing.assert_allclose(got, expected, rtol=1e-12, atol=1e-12)


def _gust_to_standstill(system: System) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Two glides; from t = 0.1 s run 1 meets a gust equal to its own velocity (airspeed 0)."""
    times = np.arange(0.0, 0.5, 0.01)
    x0 = np.zeros((2, len(system.states)))
    x0[:, 0], x0[:, 2], x0[:, 6], x0[:, 12] = 60.0, 3.0, 1.0, -1000.0
    u = np.zeros((times.size, 2, len(system.inputs)))
    free = rk4(system.rhs, times, x0, u)
    gust = len(system.aircraft.controls) + len(system.aircraft.engines)
    u[10:, 1, gust : gust + 3] = free[10, 1, 0:3]
    return times, x0, u


def test_airspeed_near_zero_stops_both_paths_with_the_time_and_the_state() -> None:
    system = SYSTEMS["rigid-glider"]
    times, x0, u = _gust_to_standstill(system)
    with pytest.raises(FlightEnvelopeError) as reference:
        rk4(system.rhs, times, x0, u)
    with pytest.raises(FlightEnvelopeError) as info:
        compiled.compiled_rk4(system, times, x0, u)
    for error in (reference.value, info.value):
        message = str(error)
        assert isinstance(error, FlexflightError) and "\n" not in message
        assert "t = 0.1 s" in message and "airspeed" in message
    assert "run 1" in str(info.value) and "element 1" in str(reference.value)
    # the same state is named (compiled equals numpy to round-off: compare the numbers)
    state = [float(v) for v in str(info.value).rsplit("[", 1)[1].rstrip("]").split(",")]
    expected = [float(v) for v in str(reference.value).rsplit("[", 1)[1].rstrip("]").split(",")]
    np.testing.assert_allclose(state, expected, rtol=1e-5, atol=1e-9)
    p = compiled.compiled_parameters(system.params)
    x = x0.copy()
    x[1, 0:3] = 0.0
    with pytest.raises(FlightEnvelopeError, match=r"element 1.*airspeed"):
        compiled.derivative_compiled(p, x, u[0])


def test_compiling_does_not_change_the_module_namespace() -> None:
    """Importing and compiling leave compiled.py's globals as they were (fresh interpreter:
    the kernels of this process may be compiled already)."""
    import subprocess
    import textwrap

    script = textwrap.dedent(
        """
        import numpy as np
        from flexflight import catalog
        from flexflight.assembly import compiled, kernel
        from flexflight.assembly.system import build_system

        before = dict(vars(compiled))
        system = build_system(catalog.load("mAEWing1"))
        x = np.zeros((2, len(system.states)))
        x[:, 0], x[:, 6], x[:, 12] = (23.0, 25.0), 1.0, -300.0
        u = np.zeros((2, len(system.inputs)))
        p = compiled.compiled_parameters(system.params)
        got = compiled.derivative_compiled(p, x, u)
        np.testing.assert_allclose(got, kernel.evaluate(x, u, system.params).derivative,
                                   rtol=1e-12, atol=1e-12)
        compiled.rk4_compiled(p, np.arange(0.0, 0.1, 0.01), x, np.zeros((10, *u.shape)))
        after = vars(compiled)
        changed = sorted(k for k in before.keys() | after.keys()
                         if k not in before or k not in after or after[k] is not before[k])
        print(changed)
        """
    )
    result = subprocess.run(
        [sys.executable, "-c", script], capture_output=True, text=True, timeout=300, check=False
    )
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "[]"


def test_arithmetic_atan2_equals_the_library_to_round_off() -> None:
    """The vectorizable ``_atan2`` of the batch builds (plain Python here, the code numba
    compiles) against ``math.atan2``, and ``asin`` through it, in every octant, near the
    reduction boundaries (tan π/8, the diagonal), at tiny and signed-zero arguments.
    Tolerance 1e-15 rad: the reductions and the series each add at most about one rounding
    of an angle up to π (ulp(π) = 4.4e-16)."""
    import math

    rng = np.random.default_rng(7)
    angles = np.concatenate(
        [rng.uniform(-np.pi, np.pi, 2000), np.pi / 8 + np.array([-1e-12, 0.0, 1e-12])]
    )
    points = [(r * math.sin(a), r * math.cos(a)) for a in angles for r in (1e-9, 1.0, 3e4)]
    points += [(0.0, 0.0), (0.0, 1.0), (0.0, -1.0), (-0.0, -1.0), (1.0, 1.0), (-2.0, 2.0)]
    for y, x in points:
        assert abs(compiled._atan2(y, x) - math.atan2(y, x)) <= 1e-15, (y, x)
    for s in np.concatenate([rng.uniform(-1.0, 1.0, 500), 1 - np.logspace(-16, -1, 50), [1.0]]):
        root = math.sqrt((1 - s) * (1 + s))
        assert abs(compiled._atan2(s, root) - math.asin(s)) <= 1e-15, s
