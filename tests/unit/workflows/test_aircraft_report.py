"""The aircraft report: its numbers are the analyses' numbers, its figures are drawn; atomic
write."""

import pytest

from flexflight import ModeSelection, build_system, catalog, linearize, modes, trim
from flexflight.report.html import Section, Table, render, write_report
from flexflight.trim import TrimCondition
from flexflight.workflows.aircraft_report import aircraft_report
from report_reading import assert_drawn, read_report


def test_report_of_the_waszak_schmidt_aircraft(tmp_path):
    aircraft = catalog.load("waszak-schmidt")
    condition = TrimCondition.level(200.6, 1524.0)
    sections = aircraft_report(aircraft, condition)
    assert [s.title for s in sections][:3] == ["Aircraft", "Trim", "Modes"]
    path = write_report(tmp_path / "ws.html", "WS", sections)
    assert [p.name for p in tmp_path.iterdir()] == ["ws.html"]
    report = read_report(path)
    assert report.headings[:4] == ["WS", "Aircraft", "Trim", "Modes"]

    # the trim table holds the trim's own α for each model
    system = build_system(aircraft, modes=ModeSelection.dynamic())
    point = trim(system, condition)
    trim_rows = {row[0]: row[1:] for row in report.table_after("unknown")}
    assert float(trim_rows["alpha"][2]) == pytest.approx(point.variables["alpha"], rel=1e-5)

    # the dynamic model's mode table holds its short period and first elastic mode
    result = modes(linearize(system, point))
    mode_rows = {row[0]: row for row in report.table_after("dynamic mode")}
    for label in ("short period", "elastic mode1"):
        (mode,) = [m for m in result.modes if m.label == label]
        assert float(mode_rows[label][2]) == pytest.approx(mode.frequency, rel=1e-5)
        assert float(mode_rows[label][3]) == pytest.approx(mode.damping, rel=1e-5)

    # every figure decodes and is drawn; the titles say what and where
    for title in ("eigenvalues, 200.6 m/s, 1524 m", "q / elevator, 200.6 m/s", "step, 200.6 m/s"):
        assert_drawn(report.figure(title))
    assert len(report.figures) >= 8
    assert "Flutter and divergence sweep" in report.headings


def test_failed_write_leaves_no_file(tmp_path, monkeypatch):
    import os

    def fail(_):
        raise OSError("disk full")

    monkeypatch.setattr(os, "fsync", fail)
    with pytest.raises(OSError, match="disk full"):
        write_report(tmp_path / "x.html", "x", [Section("s", ("text",))])
    assert not list(tmp_path.iterdir())


def test_tables_escape_their_cells():
    html = render("t", [Section("s", ("a < b",), (Table(("h",), [("<x>",)]),))])
    assert "&lt;x&gt;" in html and "a &lt; b" in html
