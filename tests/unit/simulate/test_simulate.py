"""Simulation: trim is an equilibrium, RK4 vs adaptive, batch runs, limits, result files."""

import numpy as np
import pytest

from flexflight.assembly.system import build_system
from flexflight.errors import ModelError
from flexflight.io.results import load_dataset
from flexflight.linearize import linearize
from flexflight.simulate import RK4, Adaptive, simulate
from flexflight.simulate.inputs import doublet
from flexflight.trim import TrimCondition, trim


@pytest.fixture(scope="module")
def trimmed(aircraft):
    system = build_system(aircraft)
    return system, trim(system, TrimCondition.level(120.0, 1000.0))


def test_trim_point_stays_put(trimmed):
    system, tp = trimmed
    th = simulate(system, tp, 2.0)
    assert np.max(np.abs(th.states[-1, 0] - th.states[0, 0])[13:]) < 1e-9
    assert np.max(np.abs(th.signal("q"))) < 1e-10


def test_rk4_converges_to_the_adaptive_solution(trimmed):
    """Free response from a perturbed state: RK4's global error is O(dt^4)."""
    system, tp = trimmed
    from dataclasses import replace

    state = tp.point.state.copy()
    state[2] += 2.0  # vertical velocity perturbation [m/s]
    state[13] += 0.05  # first dynamic mode
    start = replace(tp.point, state=state)
    fine = simulate(system, start, 2.0, method=Adaptive(sample=0.01, rtol=1e-11, atol=1e-12))
    errors = []
    for step in (0.01, 0.005):
        coarse = simulate(system, start, 2.0, method=RK4(step))
        every = round(0.01 / step)
        errors.append(np.max(np.abs(coarse.signal("nz_pilot")[::every] - fine.signal("nz_pilot"))))
    assert errors[1] < 1e-4 * np.max(np.abs(fine.signal("nz_pilot") - fine.signal("nz_pilot")[-1]))
    assert errors[0] / errors[1] > 10.0  # fourth order: halving the step divides the error by ~16


@pytest.mark.parametrize("compiled", [False, True], ids=["numpy", "compiled"])
def test_linear_input_hold_integrates_the_interpolated_input(trimmed, compiled):
    """A 2 Hz elevator sine sampled at 10 ms: the adaptive solver integrates its linear
    interpolation; RK4 with ``input_hold="linear"`` sees that same input at every stage (its
    error is RK4's own, O(dt^4)), the zero-order hold a staircase that lags by dt/2."""
    system, tp = trimmed
    inputs = {"elevator": lambda t: 0.01 * np.sin(2 * np.pi * 2.0 * t)}
    reference = simulate(
        system, tp, 2.0, inputs, method=Adaptive(sample=0.01, rtol=1e-11, atol=1e-12)
    )
    errors = {}
    for hold in ("zero-order", "linear"):
        run = simulate(system, tp, 2.0, inputs, method=RK4(0.01, compiled, hold))
        errors[hold] = np.max(np.abs(run.signal("q") - reference.signal("q")))
    assert errors["linear"] < 0.01 * errors["zero-order"]


def test_an_unknown_input_hold_is_a_one_line_error():
    with pytest.raises(
        ModelError, match="input_hold: expected 'zero-order' or 'linear', got 'cubic'"
    ):
        RK4(input_hold="cubic")  # type: ignore[arg-type]


def test_small_response_matches_the_linear_model(trimmed):
    system, tp = trimmed
    lin = linearize(system, tp, check=False).select(inputs=["elevator"], outputs=["q", "nz_pilot"])
    times = np.arange(0.0, 2.0 + 1e-9, 0.005)
    du = 1e-4 * (times >= 0.1)
    th = simulate(system, tp, 2.0, {"elevator": du}, limits=False)
    import scipy.signal

    # the exact zero-order-hold discretization matches RK4's held input; what remains is
    # the nonlinearity of a 1e-4 rad step (relative ~1e-4) and RK4's O(dt^4) error
    discrete = scipy.signal.cont2discrete((lin.A, lin.B, lin.C, lin.D), 0.005, method="zoh")
    _, linear, _ = scipy.signal.dlsim(discrete, du[:, None], t=times)
    for k, name in enumerate(("q", "nz_pilot")):
        nonlinear = th.signal(name) - th.signal(name)[0]
        assert np.allclose(nonlinear, linear[:, k], atol=1e-3 * np.max(np.abs(nonlinear)))


def test_batch_runs_equal_single_runs(trimmed):
    system, tp = trimmed
    times = np.arange(0.0, 1.0 + 1e-9, 0.005)
    amplitudes = np.array([0.0, 0.01, -0.02])
    batch = simulate(
        system, tp, 1.0, {"elevator": np.outer(doublet(times, 1.0, 0.2, 0.2), amplitudes)}
    )
    assert batch.n_runs == 3
    single = simulate(system, tp, 1.0, {"elevator": doublet(times, -0.02, 0.2, 0.2)})
    assert np.allclose(
        batch.signal("nz_pilot", run=2), single.signal("nz_pilot"), rtol=1e-12, atol=1e-12
    )


def test_actuator_limits(trimmed, aircraft):
    system, tp = trimmed
    big = {"elevator": lambda t: 10.0 * (t > 0.1)}
    th = simulate(system, tp, 1.0, big)
    elevator = th.signal("elevator")
    control = aircraft.controls[0]
    assert np.max(elevator) == pytest.approx(control.maximum)
    assert np.max(np.diff(elevator)) <= control.rate_limit * 0.005 + 1e-12


def test_bad_input_shape_is_rejected(trimmed):
    system, tp = trimmed
    with pytest.raises(ModelError, match="samples"):
        simulate(system, tp, 1.0, {"elevator": np.zeros(7)})
    with pytest.raises(ModelError, match="unknown signal"):
        simulate(system, tp, 1.0, {"flaps": np.zeros(201)})


@pytest.mark.parametrize("spec", [0.01, lambda t: 0.01], ids=["value", "function"])
def test_a_single_input_value_is_a_one_line_error(trimmed, spec):
    """A scalar (or a function returning one) is not a signal: it used to raise IndexError."""
    system, tp = trimmed
    with pytest.raises(ModelError, match=r"'elevator': got the single value 0\.01; expected 201"):
        simulate(system, tp, 1.0, {"elevator": spec})


@pytest.mark.parametrize("suffix", [".nc", ".csv"])
def test_results_round_trip(trimmed, tmp_path, suffix):
    system, tp = trimmed
    th = simulate(system, tp, 0.5, {"elevator": lambda t: 0.01 * (t > 0.1)})
    path = th.save(tmp_path / f"run{suffix}")
    back = load_dataset(path)
    assert np.allclose(np.asarray(back["nz_pilot"]).ravel(), th.signal("nz_pilot"))
    assert list(tmp_path.iterdir()) == [path]


def test_compiled_rk4_equals_the_numpy_path(trimmed):
    system, tp = trimmed
    inputs = {"elevator": lambda t: doublet(t, 0.01, 0.2, 0.2)}
    numpy_run = simulate(system, tp, 1.0, inputs)
    compiled_run = simulate(system, tp, 1.0, inputs, method=RK4(compiled=True))
    assert np.allclose(compiled_run.states, numpy_run.states, rtol=1e-11, atol=1e-11)
    # the outputs come from the compiled step loop: the numpy outputs to round-off
    assert np.allclose(compiled_run.outputs, numpy_run.outputs, rtol=1e-10, atol=1e-10)


def test_compiled_batch_with_outputs_equals_the_numpy_path(trimmed):
    """17 runs: one block of 16 SIMD lanes and one single run, outputs fused in the loop."""
    system, tp = trimmed
    times = np.arange(0.0, 0.5 + 0.0025, 0.005)
    inputs = {"elevator": doublet(times, 1.0, 0.1, 0.1)[:, None] * np.linspace(-0.02, 0.02, 17)}
    numpy_run = simulate(system, tp, 0.5, inputs)
    compiled_run = simulate(system, tp, 0.5, inputs, method=RK4(compiled=True))
    assert compiled_run.outputs.shape == (times.size, 17, len(system.outputs))
    assert np.allclose(compiled_run.states, numpy_run.states, rtol=1e-11, atol=1e-11)
    assert np.allclose(compiled_run.outputs, numpy_run.outputs, rtol=1e-10, atol=1e-10)


@pytest.mark.parametrize("compiled", [False, True], ids=["numpy", "compiled"])
def test_an_output_selection_keeps_those_outputs_in_that_order(trimmed, compiled):
    """outputs=(names) stores only those outputs, equal to the same columns of a full run;
    17 runs cover the compiled block of 16 lanes and a single run."""
    system, tp = trimmed
    times = np.arange(0.0, 0.2 + 0.0025, 0.005)
    inputs = {"elevator": doublet(times, 1.0, 0.05, 0.05)[:, None] * np.linspace(-0.02, 0.02, 17)}
    method = RK4(compiled=compiled)
    names = [system.outputs.names[i] for i in (7, 0, len(system.outputs) - 1)]
    full = simulate(system, tp, 0.2, inputs, method=method)
    chosen = simulate(system, tp, 0.2, inputs, method=method, outputs=names)
    assert chosen.output_names.names == tuple(names)
    assert chosen.outputs.shape == (times.size, 17, 3)
    columns = [system.outputs.index(n) for n in names]
    assert np.array_equal(chosen.outputs, full.outputs[..., columns])
    assert np.array_equal(chosen.states, full.states)
    none = simulate(system, tp, 0.2, inputs, method=method, outputs=())
    assert none.outputs.shape == (times.size, 17, 0)


@pytest.mark.parametrize(
    ("outputs", "message"),
    [
        (
            ["alpha", "alpah"],
            r"^outputs: unknown output 'alpah'; the outputs are speed, alpha, beta, ",
        ),
        (["alpha", "q", "alpha"], r"^outputs: 'alpha' given more than once$"),
        ("alpha", r"^outputs: expected a sequence of output names, got the string 'alpha'$"),
    ],
    ids=["unknown", "repeated", "string"],
)
def test_a_bad_output_selection_is_a_one_line_error(trimmed, outputs, message):
    system, tp = trimmed
    with pytest.raises(ModelError, match=message) as error:
        simulate(system, tp, 0.1, outputs=outputs)
    assert "\n" not in str(error.value)
