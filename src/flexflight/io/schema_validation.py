"""Check a parsed file against its pydantic schema; the first problem as a SchemaError.

:func:`validate_document` is the one translator of pydantic validation errors
for every file format: the error names the file, the dotted field path (the
tags of :data:`~flexflight.io.schema_blocks.BY_KIND` unions left out), the
1-based line, the value found and what was expected; unknown keys list the
keys allowed there and choices list their options.
"""

from __future__ import annotations

import types
import typing
from collections.abc import Iterable
from typing import Annotated, Literal, TypeVar, Union, get_args, get_origin

from pydantic import BaseModel, Tag, ValidationError
from pydantic_core import ErrorDetails

from flexflight.errors import SchemaError
from flexflight.io.yaml_lines import MISSING, FieldPath, Lines, format_path

Document = TypeVar("Document", bound=BaseModel)


def unknown_key(key: object, allowed: Iterable[str]) -> str:
    """What is expected instead of an unknown ``key``: no such key, and the allowed ones."""
    names = ", ".join(allowed)
    return f"no key '{key}' here" + (f"; allowed keys: {names}" if names else "")


def _alternatives(annotation: object) -> list[object]:
    """The types an annotation allows, through Annotated and unions."""
    origin = get_origin(annotation)
    if origin is Union or origin is types.UnionType:
        return [alt for arg in get_args(annotation) for alt in _alternatives(arg)]
    if origin is Annotated:
        return _alternatives(get_args(annotation)[0])
    return [annotation]


def _tagged(annotation: object) -> dict[str, object]:
    """Alternatives of a tagged (``BY_KIND``) union by tag; empty for other annotations."""
    origin = get_origin(annotation)
    if origin is Union or origin is types.UnionType:
        return {tag: alt for arg in get_args(annotation) for tag, alt in _tagged(arg).items()}
    if origin is Annotated:
        inner, *metadata = get_args(annotation)
        tags = [item.tag for item in metadata if isinstance(item, Tag)]
        return dict.fromkeys(tags, inner) if tags else _tagged(inner)
    return {}


def _fields(model: type[BaseModel]) -> dict[str, object]:
    """Annotations of a block's fields, with their Annotated metadata."""
    hints = typing.get_type_hints(model, include_extras=True)
    return {name: hints[name] for name in model.model_fields}


def _child(annotation: object, part: str | int) -> object:
    """Annotation of the child ``part`` of a value of type ``annotation``."""
    for option in _alternatives(annotation):
        if isinstance(option, type) and issubclass(option, BaseModel):
            fields = _fields(option)
            if part in fields:
                return fields[str(part)]
        elif get_origin(option) is dict and isinstance(part, str):
            return get_args(option)[1]
        elif get_origin(option) is list and isinstance(part, int):
            return get_args(option)[0]
    return None


def _resolve(document: type[BaseModel], loc: tuple[str | int, ...]) -> tuple[FieldPath, object]:
    """Field path of a pydantic error location, and the annotation found there."""
    annotation: object = document
    path: list[str | int] = []
    for part in loc:
        if part == "[key]":  # pydantic's mark of a key (not a value) of a mapping
            continue
        tagged = _tagged(annotation)
        if tagged and part in tagged:
            annotation = tagged[str(part)]
            continue
        annotation = _child(annotation, part)
        path.append(part)
    return tuple(path), annotation


def _keys(annotation: object) -> list[str]:
    """Field names of the block at an annotation (empty when not a block)."""
    for option in _alternatives(annotation):
        if isinstance(option, type) and issubclass(option, BaseModel):
            return list(option.model_fields)
    return []


def _choices(annotation: object) -> list[object]:
    """Values of the Literal choices at an annotation."""
    return [
        value
        for option in _alternatives(annotation)
        if get_origin(option) is Literal
        for value in get_args(option)
    ]


def _expected(detail: ErrorDetails, document: type[BaseModel]) -> tuple[FieldPath, str]:
    """Field path and what was expected for one pydantic error."""
    path, annotation = _resolve(document, tuple(detail["loc"]))
    kind = detail["type"]
    if "[key]" in detail["loc"]:
        return path, "a name (text) as the key"
    if kind == "missing":
        return path, f"the required field '{path[-1]}'"
    if kind == "extra_forbidden":
        return path, unknown_key(path[-1], _keys(_resolve(document, path[:-1])[1]))
    if kind in ("model_type", "model_attributes_type", "dict_type") and _keys(annotation):
        return path, f"a mapping with keys {', '.join(_keys(annotation))}"
    if kind == "literal_error" and _choices(annotation):
        choices = _choices(annotation)
        if len(choices) == 1:
            return path, repr(choices[0]) if isinstance(choices[0], str) else str(choices[0])
        return path, f"one of {', '.join(str(choice) for choice in choices)}"
    if kind == "too_short":
        count = detail["ctx"]["min_length"]
        return path, f"at least {count} item{'' if count == 1 else 's'}"
    return path, str(detail["msg"]).removeprefix("Input should be ")


def _first(details: list[ErrorDetails]) -> ErrorDetails:
    """The error to report: the first, or an unknown key beside a missing one (a typo)."""
    first = details[0]
    if first["type"] == "missing":
        parent = tuple(first["loc"][:-1])
        typos = (d for d in details if d["type"] == "extra_forbidden" and d["loc"][:-1] == parent)
        return next(typos, first)
    return first


def validate_document(document: type[Document], data: object, lines: Lines, file: str) -> Document:
    """Check parsed YAML against the schema ``document``.

    Parameters
    ----------
    document
        The pydantic model of the whole file.
    data
        The parsed YAML.
    lines
        Line of every field path.
    file
        File name for error messages.

    Returns
    -------
    Document
        The validated document.

    Raises
    ------
    SchemaError
        At the first problem: file, dotted field path, line, the value found
        and what was expected.
    """
    try:
        return document.model_validate(data)
    except ValidationError as error:
        detail = _first(error.errors(include_url=False))
    path, expected = _expected(detail, document)
    value = MISSING if detail["type"] == "missing" else detail["input"]
    raise SchemaError(file, format_path(path), lines.line(path), value, expected) from None
