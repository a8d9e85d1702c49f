"""The demo end to end: every figure, result file and the summary are written.

Self-generated checks (no published values): the file set is the demo's own
contract with ``make demo``; the eigenvalue rows are the demo's own output.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from flexflight.io.results import load_dataset
from flexflight.workflows.demo import CASES, MODELS, main

FIGURES = ("pitch_response", "pitch_bode", "eigenvalues", "eigenvalues_zoom")


@pytest.mark.slow
def test_demo_writes_figures_histories_and_summary(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["--out", str(tmp_path)]) == 0
    expected = {"summary.md"}
    for case in CASES:
        expected |= {f"{case.prefix}_{f}.{ext}" for f in FIGURES for ext in ("png", "svg")}
        expected |= {f"{case.prefix}_{m.replace('-', '_')}.nc" for m in MODELS}
    written = {p.name for p in tmp_path.iterdir()}
    assert written == expected  # nothing missing, no temporary files left
    assert all((tmp_path / name).stat().st_size > 0 for name in written)

    summary = (tmp_path / "summary.md").read_text()
    assert all(f"`{name}`" in summary for name in expected - {"summary.md"})
    assert "ω_n [rad/s]" in summary
    printed = capsys.readouterr().out
    assert "Waszak–Schmidt dynamic" in printed
    assert "wrote" in printed

    history = load_dataset(tmp_path / "ws_dynamic.nc")
    assert {"q", "nz_pilot", "input_elevator"} <= set(history.data_vars)
    assert float(history["time"][-1]) == pytest.approx(10.0)
    assert float(abs(history["q"]).max()) > 1e-3  # the doublet moved the aircraft
