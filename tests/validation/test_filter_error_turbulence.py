"""Filter error against output error in strong unmeasured turbulence (known truth).

Source: the filter-error method of ``shared/notes/system-identification.md`` §2.7 (Maine &
Iliff RP-1168 and TP-1563; Jategaonkar 2015 ch. 5), whose point is that output error is
biased when process noise (turbulence) drives the aircraft while filter error is not. The
numbers are generated here (a statistical property, not published values): short-period
α, q with 5 parameters, a 3-2-1-1 elevator input, 12 s at 25 Hz, white measurement noise
(2·10⁻³ rad, 5·10⁻³ rad/s) and an unmeasured sample-held white vertical gust α_g of
σ = 0.06 rad entering like α, five seeds.

Measured (seeds 0–4, largest |θ̂ − θ|/CR over the 5 parameters): output error 9.6, 5.7,
4.4, 4.8, 16.7 (its bounds are also optimistic); filter error 0.9, 1.8, 1.1, 0.7, 1.4, with
σ̂ within 0.6 of its CR bound. The tolerances: every output-error case biased by more than
4 bounds (the smallest measured is 4.4) and every filter-error parameter within 3 bounds
(a 3σ band of an asymptotically normal estimate; the largest measured is 1.8).
"""

from __future__ import annotations

import numpy as np
import pytest

from flexflight.identify.structures.parameterized_model import LinearStructureModel
from flexflight.identify.time_domain.filter_error import estimate_filter_error
from flexflight.identify.time_domain.output_error import estimate_output_error
from gust_short_period import TRUTH, gust_record, gust_structure

GUST = 0.06  # [rad] standard deviation of the sample-held gust angle


@pytest.mark.parametrize("seed", range(5))
def test_filter_error_removes_the_turbulence_bias(seed: int) -> None:
    truth = np.array(list(TRUTH.values()))
    records = [gust_record(seed, gust=GUST)]
    oe = estimate_output_error(LinearStructureModel(gust_structure()), records)
    fe = estimate_filter_error(gust_structure(), records, process_noise_inputs=["ag"])
    assert oe.converged and fe.converged, fe.message
    assert np.max(np.abs(oe.estimate - truth) / oe.cramer_rao) > 4.0
    np.testing.assert_array_less(np.abs(fe.estimate - truth), 3.0 * fe.cramer_rao)
    assert abs(fe.process_noise[0] - GUST) < 3.0 * fe.process_noise_cramer_rao[0]
    assert fe.constrained_outputs == ()
