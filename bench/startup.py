"""Start-up time: ``import flexflight``, a core kernel, and ``flexflight --help``.

Each command runs in a fresh interpreter, ``--repeats`` times; the table gives the median
wall time and its ratio to ``python -c pass`` measured in the same run (the interpreter's own
start-up), and how many modules the import left in ``sys.modules``. Aims (issue 10):
``import flexflight`` under 0.5 s and ``flexflight --help`` under 0.3 s on the 2-core CI
machine. Usage::

    .venv/bin/python bench/startup.py [--repeats 15] [--write docs/performance.md]
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import time
from pathlib import Path

from report_sections import machine_lines, write_section

COUNT = "import sys; {stmt}; print(len(sys.modules))"
CASES = {
    "python -c pass (baseline)": "pass",
    "import flexflight": "import flexflight",
    "import flexflight.core.rotations": "import flexflight.core.rotations",
    "flexflight --help": None,
}
AIMS = {"import flexflight": 0.5, "flexflight --help": 0.3}


def _command(statement: str | None) -> list[str]:
    if statement is None:
        return [sys.executable, "-c", "from flexflight.cli.main import main; main()", "--help"]
    return [sys.executable, "-c", COUNT.format(stmt=statement)]


def _median_time(command: list[str], repeats: int) -> tuple[float, str]:
    times, output = [], ""
    for _ in range(repeats):
        start = time.perf_counter()
        done = subprocess.run(command, capture_output=True, text=True, check=True)
        times.append(time.perf_counter() - start)
        output = done.stdout
    return statistics.median(times), output


def main(argv: list[str] | None = None) -> int:
    """Time every case, print the table and write the report section when asked."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeats", type=int, default=15, help="runs of each command")
    parser.add_argument("--write", type=Path, help="write the section to this markdown file")
    args = parser.parse_args(argv)
    rows, baseline = [], None
    for label, statement in CASES.items():
        seconds, output = _median_time(_command(statement), args.repeats)
        baseline = seconds if baseline is None else baseline
        modules = output.strip() if statement is not None else "-"
        aim = f"< {AIMS[label]} s" if label in AIMS else ""
        met = "" if not aim else ("met" if seconds < AIMS[label] else "NOT met")
        rows.append(
            f"| {label} | {seconds:.3f} | {seconds / baseline:.1f}x | {modules} | {aim} {met} |"
        )
    table = [
        "| command | median [s] | ratio to `python -c pass` | modules loaded | aim |",
        "|---|---|---|---|---|",
        *rows,
    ]
    print("\n".join(table))
    if args.write:
        body = "\n".join(
            [
                "## Start-up",
                "",
                *machine_lines(),
                f"- Median of {args.repeats} fresh interpreters per command.",
                "",
                *table,
            ]
        )
        write_section(args.write, "startup", body)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
