"""Report plots: figures and atomic saving (the frequency response is tested in
tests/unit/analysis/test_frequency.py, where it now lives)."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest
from matplotlib.figure import Figure

from flexflight import catalog
from flexflight.analysis.response.frequency import frequency_response, frequency_responses
from flexflight.assembly.options import ModeSelection
from flexflight.assembly.system import build_system
from flexflight.errors import ModelError
from flexflight.linearize import LinearModel, linearize
from flexflight.model.signals import SignalSet
from flexflight.report.plots import (
    bode,
    eigenvalue_map,
    save_figure,
    time_histories,
)
from flexflight.simulate import TimeHistory
from flexflight.trim import TrimCondition, trim

OMEGA = np.logspace(-1.0, 2.5, 97)  # [rad/s], through the rigid-body and elastic modes


@pytest.fixture(scope="module")
def geri() -> LinearModel:
    """Geri (mAEWing1), six dynamic modes, at 23 m/s and 305 m: 24 states, D ≠ 0 for n_z."""
    system = build_system(catalog.load("mAEWing1"), modes=ModeSelection.dynamic())
    return linearize(system, trim(system, TrimCondition.level(23.0, 305.0)))


def _history(scale: float) -> TimeHistory:
    times = np.linspace(0.0, 2.0, 21)
    q = scale * np.sin(times)[:, None, None]
    return TimeHistory(
        times=times,
        states=np.zeros((21, 1, 1)),
        inputs=np.zeros((21, 1, 1)),
        outputs=np.concatenate([q, 1.0 + q], axis=2),
        state_names=SignalSet.of([("u", "m/s", "")]),
        input_names=SignalSet.of([("elevator", "rad", "")]),
        output_names=SignalSet.of([("q", "rad/s", ""), ("nz_pilot", "-", "")]),
    )


def test_time_histories_one_axis_per_signal_with_units() -> None:
    fig = time_histories(
        {"a": _history(1.0), "b": _history(2.0)}, ["q", "nz_pilot", "elevator"], title="T"
    )
    axes = fig.get_axes()
    assert [ax.get_ylabel() for ax in axes] == ["q [rad/s]", "nz_pilot [-]", "elevator [rad]"]
    assert all(len(ax.get_lines()) == 2 for ax in axes)
    assert np.allclose(axes[0].get_lines()[1].get_ydata(), 2.0 * np.sin(np.linspace(0, 2, 21)))
    assert axes[-1].get_xlabel() == "time [s]"


def test_bode_draws_magnitude_in_db_and_unwrapped_phase(geri: LinearModel) -> None:
    fig = bode(frequency_responses({"dynamic": geri}, "midboard", ["q"], OMEGA), "q", title="T")
    ax_mag, ax_phase = fig.get_axes()
    response = frequency_response(geri, "midboard", "q", frequencies=OMEGA).of("q", "midboard")
    np.testing.assert_allclose(ax_mag.get_lines()[0].get_ydata(), 20 * np.log10(abs(response)))
    phase = np.asarray(ax_phase.get_lines()[0].get_ydata())
    assert np.max(np.abs(np.diff(phase))) < 180.0  # unwrapped: no ±360 deg jumps
    assert ax_mag.get_xscale() == "log"
    assert "rad/s per rad" in ax_mag.get_ylabel()
    with pytest.raises(ModelError, match="positive"):
        bode(frequency_responses({"dynamic": geri}, "midboard", ["q"], [-1.0, 1.0]), "q", title="T")


def test_eigenvalue_map_plots_every_eigenvalue_or_only_those_in_the_limit(
    geri: LinearModel,
) -> None:
    full = eigenvalue_map({"dynamic": geri}, title="T").get_axes()[0]
    assert len(full.collections[0].get_offsets()) == len(geri.states)
    zoom = eigenvalue_map({"dynamic": geri}, title="T", frequency_limit=25.0).get_axes()[0]
    kept = np.sum(np.abs(geri.eigenvalues()) <= 25.0)
    assert 0 < kept < len(geri.states)
    assert len(zoom.collections[0].get_offsets()) == kept


def _figure() -> Figure:
    fig = Figure()
    fig.subplots().plot([0, 1], [0, 1])
    return fig


def test_save_figure_writes_png_and_svg(tmp_path: Path) -> None:
    paths = save_figure(_figure(), tmp_path / "sub" / "line")
    assert paths == [tmp_path / "sub" / "line.png", tmp_path / "sub" / "line.svg"]
    assert paths[0].read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "<svg" in paths[1].read_text()
    assert sorted(p.name for p in (tmp_path / "sub").iterdir()) == ["line.png", "line.svg"]
    umask = os.umask(0)
    os.umask(umask)
    assert all(p.stat().st_mode & 0o777 == 0o666 & ~umask for p in paths)  # not 0600


@pytest.mark.parametrize("failing", ["png", "svg"])
def test_failed_save_leaves_no_partial_files(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, failing: str
) -> None:
    (tmp_path / "line.png").write_bytes(b"old png")
    real_savefig = Figure.savefig

    def savefig(self: Figure, fname: object, *args: object, **kwargs: object) -> None:
        if kwargs.get("format") == failing:
            Path(str(fname)).write_bytes(b"half")  # as if the renderer died mid-file
            raise RuntimeError("renderer failed")
        real_savefig(self, fname, *args, **kwargs)  # type: ignore[arg-type]

    monkeypatch.setattr(Figure, "savefig", savefig)
    with pytest.raises(RuntimeError, match="renderer failed"):
        save_figure(_figure(), tmp_path / "line")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["line.png"]
    assert (tmp_path / "line.png").read_bytes() == b"old png"
