"""Identification figures: FRF fits, Cramér–Rao chart, verification and spectra (smoke tests).

The data are a simulated first-order roll mode (invented values); the checks are that each
figure draws what it was given and writes PNG and SVG, plus one closed form: for one input
and one output the output autospectrum is ``G_yy = |H|² G_uu / γ²``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from flexflight.errors import ModelError
from flexflight.identify.frequency_domain.frequency_response import (
    EstimatedFrequencyResponse,
    estimate_frequency_response,
)
from flexflight.identify.frequency_domain.state_space_fit import StateSpaceFit, fit_state_space
from flexflight.identify.structures.linear_structure import LinearStructure, Parameter
from flexflight.identify.structures.parameterized_model import LinearStructureModel, ManeuverRecord
from flexflight.identify.time_domain.verification import verify
from flexflight.report.identification_plots import (
    cramer_rao_chart,
    frequency_response_fit,
    spectra_figure,
    verification_figure,
)
from flexflight.report.plots import save_figure
from flexflight.simulate.inputs import doublet, log_sweep

ROLL = LinearStructure(
    states=("p",),
    inputs=("aileron",),
    outputs=("p",),
    parameters=(Parameter("L_p", -1.5, "1/s"), Parameter("L_da", 4.0, "1/s²")),
    F={("p", "p"): "L_p"},
    G={("p", "aileron"): "L_da"},
    H0={("p", "p"): 1.0},
)
TIMES = np.arange(0.0, 60.0, 0.02)


@pytest.fixture(scope="module")
def frf() -> EstimatedFrequencyResponse:
    u = log_sweep(TIMES, 0.02, 0.3, 20.0, 0.0, TIMES[-1], fade=2.0)
    p = ROLL.simulate(None, TIMES, u[:, None])[0, :, 0]
    p = p + 0.02 * p.std() * np.random.default_rng(0).standard_normal(p.size)
    omega = np.geomspace(0.5, 15.0, 60)
    return estimate_frequency_response(TIMES, {"aileron": u}, {"p": p}, omega, [10.0, 20.0])


@pytest.fixture(scope="module")
def fit(frf: EstimatedFrequencyResponse) -> StateSpaceFit:
    return fit_state_space(ROLL.with_values({"L_p": -1.0, "L_da": 3.0}), frf)


def _written(paths: list[Path]) -> None:
    assert [p.suffix for p in paths] == [".png", ".svg"]
    assert all(p.stat().st_size > 1000 for p in paths)


def test_frequency_response_fit_figure(
    frf: EstimatedFrequencyResponse, fit: StateSpaceFit, tmp_path: Path
) -> None:
    fig = frequency_response_fit(frf, fit, title="roll")
    assert len(fig.get_axes()) == 3
    magnitude = fig.get_axes()[0]
    model_db = magnitude.get_lines()[1].get_ydata()
    expected = 20 * np.log10(np.abs(fit.response("p", "aileron", frf.frequencies)))
    np.testing.assert_allclose(model_db, expected)
    _written(save_figure(fig, tmp_path / "fit"))
    with pytest.raises(ModelError, match="at least one pair"):
        frequency_response_fit(frf, fit, title="roll", pairs=[])


def test_cramer_rao_chart(fit: StateSpaceFit, tmp_path: Path) -> None:
    fig = cramer_rao_chart(fit, title="accuracy")
    cr_axis, i_axis = fig.get_axes()
    widths = [bar.get_width() for bar in cr_axis.patches]
    np.testing.assert_allclose(widths, fit.cramer_rao_percent)
    assert [t.get_text() for t in cr_axis.get_yticklabels()] == ["L_p", "L_da"]
    assert i_axis.get_lines()[0].get_xdata()[0] == 10.0
    _written(save_figure(fig, tmp_path / "cr"))


def test_verification_figure(tmp_path: Path) -> None:
    u = doublet(TIMES, 0.02, 1.0, 1.0)
    p = ROLL.simulate(None, TIMES, u[:, None])[0]
    record = ManeuverRecord("doublet", TIMES, u[:, None], p, ("aileron",), ("p",))
    model = LinearStructureModel(ROLL)
    result = verify(model, model.start, [record])
    fig = verification_figure(result, title="roll", record="doublet", units={"p": "rad/s"})
    (axis,) = fig.get_axes()
    assert "J_rms" in axis.get_legend().get_texts()[1].get_text()
    assert axis.get_ylabel() == "p [rad/s]"
    _written(save_figure(fig, tmp_path / "verify"))
    with pytest.raises(ModelError, match="no verification record"):
        verification_figure(result, title="roll", record="sweep")


def test_spectra_figure_and_output_autospectrum(
    frf: EstimatedFrequencyResponse, tmp_path: Path
) -> None:
    assert frf.output_autospectra is not None
    h, gamma = frf.pair("p", "aileron"), frf.pair_coherence("p", "aileron")
    expected = np.abs(h) ** 2 * frf.input_autospectra[0] / gamma
    finite = np.isfinite(expected)
    np.testing.assert_allclose(frf.output_autospectra[0][finite], expected[finite], rtol=1e-9)
    fig = spectra_figure(frf, title="spectra")
    assert [ax.get_ylabel() for ax in fig.get_axes()] == [
        "G_uu [dB]",
        "G_yy [dB]",
        "coherence γ² [-]",
    ]
    _written(save_figure(fig, tmp_path / "spectra"))
