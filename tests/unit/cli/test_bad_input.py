"""Bad input reaches the user as one line on stderr and exit status 2, never a traceback."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

MAIN = "from flexflight.cli.main import main; main()"


def _files(folder: Path) -> None:
    (folder / "text.csv").write_text("time,elevator,q\n0,1,a\n0.1,2,b\n")
    (folder / "empty.csv").write_text("time,elevator,q\n")
    noise = np.random.default_rng(0).integers(0, 256, 300, dtype=np.uint8).tobytes()
    (folder / "garbage.nc").write_bytes(noise)
    (folder / "garbage.mat").write_bytes(noise)
    t = np.arange(0.0, 20.0, 0.02)
    rows = "".join(f"{a},0.0,{np.sin(a)}\n" for a in t)
    (folder / "constant.csv").write_text("time,elevator,q\n" + rows)
    (folder / "gap.csv").write_text(
        "time,elevator,q\n" + "".join(f"{a},{np.sin(a)},{'nan' if i == 7 else 0.1}\n"
                                      for i, a in enumerate(t))
    )  # fmt: skip


CASES = {
    "text in a column": (["ident", "text.csv", "--input", "elevator", "--output", "q"],
                         "channel 'q', sample 1: 'a' is not a number"),
    "empty CSV": (["ident", "empty.csv", "--input", "elevator", "--output", "q"],
                  "empty.csv"),
    "garbage netCDF": (["ident", "garbage.nc", "--input", "elevator", "--output", "q"],
                       "not a readable netCDF/HDF5 file"),
    "garbage MAT": (["ident", "garbage.mat", "--input", "elevator", "--output", "q"],
                    "not a readable MATLAB file"),
    "constant input": (["ident", "constant.csv", "--input", "elevator", "--output", "q",
                        "--windows", "5"], "input 'elevator' does not vary"),
    "NaN in a log": (["ident", "gap.csv", "--input", "elevator", "--output", "q",
                      "--windows", "5"], "channel 'q': sample 7"),
    "missing csv() file": (["simulate", "waszak-schmidt", "--duration", "1",
                            "--input", "elevator=csv(path=nope.csv,column=x)"], "nope.csv"),
    "a folder as aircraft": (["info", "."], "a file (not a folder)"),
    "altitude outside the ISA": (["trim", "waszak-schmidt", "--altitude", "90km"],
                                 "outside the standard atmosphere"),
    "missing input key": (["simulate", "waszak-schmidt", "--input", "elevator=step()"],
                          "step needs ['amplitude'"),
}  # fmt: skip


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_input_is_one_error_line_and_exit_2(tmp_path, case):
    _files(tmp_path)
    arguments, expected = CASES[case]
    done = subprocess.run(
        [sys.executable, "-c", MAIN, *arguments], cwd=tmp_path, capture_output=True, text=True
    )
    lines = done.stderr.strip().splitlines()
    assert done.returncode == 2, done.stderr
    assert len(lines) == 1 and lines[0].startswith("error: "), done.stderr
    assert expected in lines[0]


@pytest.mark.parametrize(
    "arguments",
    [
        ["hq", "boeing-747", "--out", "x.txt"],
        ["ride", "boeing-747", "--out", "blocker/ride.html"],
        ["report", "waszak-schmidt", "--out", "report.pdf"],
        ["ident", "constant.csv", "--input", "elevator", "--output", "q", "--out", "x.txt"],
    ],
)
def test_a_bad_report_path_is_refused_before_computing(tmp_path, arguments):
    _files(tmp_path)
    (tmp_path / "blocker").write_text("a file where a folder is expected")
    before = sorted(p.name for p in tmp_path.iterdir())
    done = subprocess.run(
        [sys.executable, "-c", MAIN, *arguments], cwd=tmp_path, capture_output=True, text=True
    )
    assert done.returncode == 2 and done.stderr.startswith("error: --out "), done.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == before
