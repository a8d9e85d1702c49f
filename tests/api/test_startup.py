"""What start-up loads: ``import flexflight`` and the command line's help import none of the
numeric, units, schema or plotting libraries (they come with the first command that needs
them). Timings are measured in bench/startup.py, not asserted here."""

import subprocess
import sys

import pytest

HEAVY = ("numpy", "scipy", "pint", "matplotlib", "pydantic", "xarray", "pandas", "numba", "yaml")


def _loaded(statement: str) -> set[str]:
    program = f"import sys; {statement}; print(' '.join(sys.modules))"
    done = subprocess.run([sys.executable, "-c", program], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return set(done.stdout.split())


@pytest.mark.parametrize(
    "statement",
    ["import flexflight", "import flexflight.analysis", "from flexflight.cli.main import app"],
)
def test_start_up_loads_no_heavy_library(statement):
    assert _loaded(statement).isdisjoint(HEAVY)


def test_help_loads_no_heavy_library_and_lists_every_command():
    program = (
        "import sys\nfrom flexflight.cli.main import main\nsys.argv = ['flexflight', '--help']\n"
        "try:\n    main()\nexcept SystemExit:\n    pass\n"
        f"print('LOADED', *[m for m in {HEAVY!r} if m in sys.modules])"
    )
    done = subprocess.run([sys.executable, "-c", program], capture_output=True, text=True)
    assert done.stdout.strip().splitlines()[-1] == "LOADED"
    for command in ("simulate", "flutter", "hq", "ident", "compose", "report"):
        assert f"  {command} " in done.stdout


def test_first_use_of_a_lazy_name_imports_it():
    loaded = _loaded("import flexflight; flexflight.trim")
    assert "scipy" in loaded and "flexflight.trim.solve" in loaded
