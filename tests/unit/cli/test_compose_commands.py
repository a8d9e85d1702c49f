"""``flexflight compose``: the whole set of aircraft files or nothing, never outside --out."""

from pathlib import Path

from typer.testing import CliRunner

from flexflight.cli.main import app
from flexflight.io.aircraft_file import load_aircraft
from plank_composition import COMPOSITION, write

runner = CliRunner()


def test_compose_writes_one_loadable_aircraft_file_per_mass_case(tmp_path: Path) -> None:
    source = write(tmp_path)
    out = tmp_path / "out"
    result = runner.invoke(app, ["compose", str(source), "--out", str(out)])
    assert result.exit_code == 0, result.output
    (path,) = out.iterdir()
    aircraft = load_aircraft(path)
    assert path.name == f"{aircraft.name}.yaml" and aircraft.mode_names


def test_a_name_that_would_leave_the_output_folder_writes_nothing(tmp_path: Path) -> None:
    source = write(tmp_path, COMPOSITION.replace("name: plank\n", "name: ../escape/evil\n", 1))
    out = tmp_path / "out"
    result = runner.invoke(app, ["compose", str(source), "--out", str(out)])
    assert result.exit_code != 0 and "would write outside" in str(result.exception)
    assert not (tmp_path / "escape").exists() and not out.exists()


def test_a_cutoff_below_every_mode_is_an_error_and_writes_nothing(tmp_path: Path) -> None:
    source = write(tmp_path, COMPOSITION + "modes: {cutoff: 0.01 Hz}\n")
    out = tmp_path / "out"
    result = runner.invoke(app, ["compose", str(source), "--out", str(out)])
    assert result.exit_code != 0 and "keeps no elastic mode" in str(result.exception)
    assert not out.exists() or not list(out.iterdir())
