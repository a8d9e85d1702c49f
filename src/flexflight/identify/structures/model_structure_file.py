"""Model-structure files (``flexflight-model-structure``, version 1) for identification.

A model-structure file writes a
:class:`~flexflight.identify.structures.linear_structure.LinearStructure`
(``M ẋ = F x + G u(t−τ)``, ``y = H0 x + H1 ẋ + D u(t−τ)``) with named parameters, so the
identification commands of the CLI can fit a user's structure (seed 002 eqs 5–7 style) to
flight data. The format is documented in ``docs/model-structure-file.md``; errors name the
file, the dotted field, the line, the value and what was expected.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from pathlib import Path

from flexflight.identify.structures.expressions import ExpressionError, compile_expression
from flexflight.identify.structures.linear_structure import Entry, LinearStructure, Parameter
from flexflight.io.file_reader import FileReader
from flexflight.io.yaml_lines import FieldPath, read_text, read_yaml

FORMAT = "flexflight-model-structure"
VERSION = 1
MATRICES = {
    "F": ("states", "states"),
    "G": ("states", "inputs"),
    "H0": ("outputs", "states"),
    "H1": ("outputs", "states"),
    "D": ("outputs", "inputs"),
    "M": ("states", "states"),
}
"""Matrix blocks of the file: rows and columns, by signal list."""


def loads_model_structure(text: str, file: str = "<string>") -> LinearStructure:
    """Parse a model-structure file's text (see the module docstring)."""
    data, lines = read_yaml(text, file)
    reader = FileReader(
        file,
        data,
        lines,
        FORMAT,
        VERSION,
        required=("format", "version", "states", "inputs", "outputs", "parameters", "F", "G", "H0"),
        optional=("description", "constants", "H1", "D", "M", "delays", "units", "provenance"),
    )
    if reader.root["format"] != FORMAT:
        raise reader.error(("format",), reader.root["format"], f"'{FORMAT}'")
    if reader.root["version"] != VERSION:
        raise reader.error(("version",), reader.root["version"], f"{VERSION}")
    signals = {key: _names(reader, key) for key in ("states", "inputs", "outputs")}
    constants = _numbers(reader, ("constants",), reader.root.get("constants", {}))
    parameters = _parameters(reader)
    clash = sorted(set(constants) & {p.name for p in parameters})
    if clash:
        raise reader.error(("constants", clash[0]), clash[0], "a name not also a parameter")
    known = set(constants) | {p.name for p in parameters}
    blocks: dict[str, dict[tuple[str, str], Entry]] = {}
    for matrix, (row_kind, column_kind) in MATRICES.items():
        rows = reader.mapping(reader.root.get(matrix, {}), (matrix,), optional=signals[row_kind])
        block: dict[tuple[str, str], Entry] = {}
        for row, columns in rows.items():
            path: FieldPath = (matrix, row)
            entries = reader.mapping(columns, path, optional=signals[column_kind])
            for column, value in entries.items():
                block[(row, column)] = _entry(reader, (*path, column), value, known, constants)
        blocks[matrix] = block
    delay_block = reader.mapping(
        reader.root.get("delays", {}), ("delays",), optional=signals["inputs"]
    )
    delays = {
        name: _entry(reader, ("delays", name), value, known, constants)
        for name, value in delay_block.items()
    }
    units_block = reader.mapping(
        reader.root.get("units", {}),
        ("units",),
        optional=tuple(dict.fromkeys(signals["states"] + signals["inputs"] + signals["outputs"])),
    )
    units = {name: reader.text(value, ("units", name)) for name, value in units_block.items()}
    return LinearStructure(
        states=signals["states"],
        inputs=signals["inputs"],
        outputs=signals["outputs"],
        parameters=parameters,
        delays=delays,
        units=units,
        **blocks,
    )


def load_model_structure(path: str | os.PathLike[str]) -> LinearStructure:
    """Read a model-structure file."""
    return loads_model_structure(read_text(path), str(Path(path)))


def _names(reader: FileReader, key: str) -> tuple[str, ...]:
    items = reader.sequence(reader.root[key], (key,))
    names = tuple(reader.text(item, (key, i)) for i, item in enumerate(items))
    for i, name in enumerate(names):
        if not name.isidentifier():
            raise reader.error((key, i), name, "an identifier (letters, digits, _)")
        if name in names[:i]:
            raise reader.error((key, i), name, f"a name not already in {key}")
    if not names:
        raise reader.error((key,), items, f"at least one name in {key}")
    return names


def _numbers(reader: FileReader, path: FieldPath, value: object) -> dict[str, float]:
    block = reader.mapping(value, path, optional=tuple(str(k) for k in _keys(value)))
    out = {}
    for name, number in block.items():
        if not name.isidentifier():
            raise reader.error((*path, name), name, "an identifier (letters, digits, _)")
        out[name] = _number(reader, (*path, name), number)
    return out


def _keys(value: object) -> list[object]:
    return list(value) if isinstance(value, dict) else []


def _number(reader: FileReader, path: FieldPath, value: object) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise reader.error(path, value, "a number (SI: rad, m, s)")
    return float(value)


def _parameters(reader: FileReader) -> tuple[Parameter, ...]:
    path: FieldPath = ("parameters",)
    given = reader.root["parameters"]
    block = reader.mapping(given, path, optional=tuple(str(k) for k in _keys(given)))
    out = []
    for name, spec in block.items():
        where: FieldPath = (*path, name)
        if not name.isidentifier():
            raise reader.error(where, name, "an identifier (letters, digits, _)")
        if isinstance(spec, (int, float)) and not isinstance(spec, bool):
            out.append(Parameter(name, float(spec)))
            continue
        fields = reader.mapping(spec, where, ("value",), ("free", "unit", "description"))
        free = fields.get("free", True)
        if not isinstance(free, bool):
            raise reader.error((*where, "free"), free, "true or false")
        out.append(
            Parameter(
                name,
                _number(reader, (*where, "value"), fields["value"]),
                reader.text(fields.get("unit", ""), (*where, "unit")),
                free,
                reader.text(fields.get("description", ""), (*where, "description")),
            )
        )
    return tuple(out)


def _entry(
    reader: FileReader,
    path: FieldPath,
    value: object,
    known: set[str],
    constants: Mapping[str, float],
) -> Entry:
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return float(value)
    text = reader.text(value, path)
    try:
        evaluator = compile_expression(text, known)
    except ExpressionError as error:
        raise reader.error(path, value, f"an expression in declared names ({error})") from None
    if text.strip() in known - set(constants):
        return text.strip()
    fixed = dict(constants)
    return lambda values: evaluator({**fixed, **values})
