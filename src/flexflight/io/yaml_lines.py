"""YAML text with the 1-based line of every field path, and field-path formatting."""

from __future__ import annotations

import os
from collections.abc import Iterator
from pathlib import Path

import yaml

from flexflight.errors import SchemaError

FieldPath = tuple[str | int, ...]
"""Keys and list indices from the document root to a value."""

ROOT = "<document>"
"""Field path shown for errors of the whole document."""


class _Missing:
    """Stands for a value that is absent from the file."""

    def __repr__(self) -> str:
        return "nothing"


MISSING = _Missing()


def format_path(path: FieldPath) -> str:
    """Dotted field path, e.g. ``elastic.modes[1].frequency``."""
    text = ""
    for part in path:
        text += f"[{part}]" if isinstance(part, int) else (f".{part}" if text else part)
    return text or ROOT


class Lines:
    """1-based YAML line of each field path, falling back to the nearest parent.

    Parameters
    ----------
    marks
        Line of every path present in the document.
    """

    def __init__(self, marks: dict[FieldPath, int]) -> None:
        self._marks = marks

    def __contains__(self, path: FieldPath) -> bool:
        return path in self._marks

    def line(self, path: FieldPath) -> int | None:
        """Line of ``path`` or of its nearest present parent."""
        while path and path not in self._marks:
            path = path[:-1]
        return self._marks.get(path)


MAX_FILE_BYTES = 16 * 2**20
"""Largest input file read [bytes] (the largest catalog file is under 100 kB)."""
MAX_FIELDS = 100_000
"""Most field paths of one file, aliases expanded (the largest catalog file has ~3,200): a
bound on "billion laughs" alias expansion, which every later walk would repeat."""
MAX_DEPTH = 64
"""Deepest nesting of mappings and sequences (the formats nest fewer than 10 levels)."""


def _record_lines(node: yaml.Node, file: str) -> dict[FieldPath, int]:
    """Line of every mapping key and sequence item; duplicate keys are errors, and so are
    nesting deeper than :data:`MAX_DEPTH` and more than :data:`MAX_FIELDS` fields."""
    marks: dict[FieldPath, int] = {(): node.start_mark.line + 1}
    active: set[int] = set()

    def visit(current: yaml.Node, path: FieldPath) -> None:
        if id(current) in active:  # a recursive alias
            return
        if len(path) > MAX_DEPTH:
            raise SchemaError(
                file, format_path(path), current.start_mark.line + 1, "...",
                f"at most {MAX_DEPTH} levels of nesting",
            )  # fmt: skip
        active.add(id(current))
        for child_path, child, line in _children(current, path, file):
            marks[child_path] = line
            if len(marks) > MAX_FIELDS:
                raise SchemaError(
                    file, format_path(child_path), line, "...",
                    f"at most {MAX_FIELDS} fields with aliases expanded (an alias bomb?)",
                )  # fmt: skip
            visit(child, child_path)
        active.discard(id(current))

    visit(node, ())
    return marks


def _children(
    node: yaml.Node, path: FieldPath, file: str
) -> Iterator[tuple[FieldPath, yaml.Node, int]]:
    """Direct children of a node with their paths and lines."""
    if isinstance(node, yaml.SequenceNode):
        for index, item in enumerate(node.value):
            yield (*path, index), item, item.start_mark.line + 1
    elif isinstance(node, yaml.MappingNode):
        seen: set[str] = set()
        for key_node, value_node in node.value:
            key = str(key_node.value)
            line = key_node.start_mark.line + 1
            if key in seen:
                raise SchemaError(
                    file, format_path((*path, key)), line, key, "each key at most once"
                )
            seen.add(key)
            yield (*path, key), value_node, line


def _yaml_error(error: yaml.YAMLError, text: str, file: str) -> SchemaError:
    """A YAML syntax error as a SchemaError at its line."""
    mark = getattr(error, "problem_mark", None) or getattr(error, "context_mark", None)
    if isinstance(error, yaml.reader.ReaderError):  # a character YAML does not allow
        line = text.count("\n", 0, error.position) + 1
        return SchemaError(
            file, ROOT, line, chr(error.character) if isinstance(error.character, int)
            else error.character, "valid YAML (printable characters only)",
        )  # fmt: skip
    if mark is None:
        problem = " ".join(str(error).split())
        return SchemaError(file, ROOT, None, text[:40], f"valid YAML ({problem})")
    lines = text.splitlines()
    found = lines[mark.line].strip() if mark.line < len(lines) else ""
    problem = getattr(error, "problem", None) or str(error)
    return SchemaError(file, ROOT, mark.line + 1, found, f"valid YAML ({problem})")


def read_yaml(text: str, file: str) -> tuple[object, Lines]:
    """Parse YAML into plain data and the line of every field path."""
    try:
        loader = yaml.SafeLoader(text)  # its reader refuses unprintable characters at once
    except yaml.YAMLError as error:
        raise _yaml_error(error, text, file) from None
    try:
        node = loader.get_single_node()
        if node is None:
            return None, Lines({})
        marks = _record_lines(node, file)
        return loader.construct_document(node), Lines(marks)
    except yaml.YAMLError as error:
        raise _yaml_error(error, text, file) from None
    except RecursionError:  # the parser itself recurses on deep nesting
        raise SchemaError(
            file, ROOT, None, text[:40], f"valid YAML nested at most {MAX_DEPTH} levels"
        ) from None
    finally:
        loader.dispose()


def read_text(path: str | os.PathLike[str]) -> str:
    """The UTF-8 text of an input file; a SchemaError naming the file and the problem
    otherwise (not a file, larger than :data:`MAX_FILE_BYTES`, not UTF-8)."""
    source = Path(path)
    if not source.is_file():
        raise SchemaError(str(path), ROOT, None, str(path), "a file (not a folder)")
    size = source.stat().st_size
    if size > MAX_FILE_BYTES:
        raise SchemaError(
            str(path), ROOT, None, f"{size} bytes", f"a file of at most {MAX_FILE_BYTES} bytes"
        )
    raw = source.read_bytes()
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as error:
        raise SchemaError(
            str(path), ROOT, None, raw[error.start : error.end], "UTF-8 text"
        ) from None
