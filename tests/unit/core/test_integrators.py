"""The one fixed-step RK4: stage inputs at their own times, or held over each step."""

import numpy as np

from flexflight.core.integrators import rk4


def test_stage_inputs_integrate_a_ramp_input_exactly():
    # ẋ = u, u = t: with each stage's input at its own time RK4 is Simpson's rule, exact for
    # x = t²/2; held inputs give the left Riemann sum Σ t_k Δt instead
    times = np.linspace(0.0, 2.0, 11)
    ramp = times[:, None, None]
    midpoints = (0.5 * (times[:-1] + times[1:]))[:, None, None]
    exact = rk4(lambda t, x, u: u, times, np.zeros((1, 1)), ramp, midpoint_inputs=midpoints)
    np.testing.assert_allclose(exact[:, 0, 0], times**2 / 2, atol=1e-14)
    held = rk4(lambda t, x, u: u, times, np.zeros((1, 1)), ramp)
    np.testing.assert_allclose(held[:, 0, 0], np.concatenate([[0.0], np.cumsum(times[:-1] * 0.2)]))
