"""What every builder of model objects from a validated file shares.

A loader parses the YAML (:mod:`flexflight.io.yaml_lines`), checks it against
its schema (:func:`flexflight.io.schema_validation.validate_document`) and
hands the document to a subclass of :class:`FileBuilder`, which converts
values to SI once (through :mod:`flexflight.io.units`) and reports what the
schema cannot check (units, sizes that depend on other fields, names, the
physics) as a :class:`~flexflight.errors.SchemaError` naming the file, the
dotted field path, the line, the value found and what was expected.
"""

from __future__ import annotations

import contextlib
import math
from collections.abc import Iterable, Iterator, Mapping

import numpy as np

from flexflight.errors import ModelError, SchemaError
from flexflight.io.schema_blocks import ControlBlock, EngineBlock, Inertia, ProvenanceBlock, Units
from flexflight.io.schema_validation import unknown_key
from flexflight.io.units import (
    ANGLE,
    ANGULAR_RATE,
    DIMENSIONLESS,
    FORCE,
    INERTIA,
    LENGTH,
    MASS,
    TIME,
    Dimension,
    FileUnits,
    FloatArray,
    UnitsError,
    array_to_si,
    to_si,
)
from flexflight.io.yaml_lines import MISSING, FieldPath, Lines, format_path
from flexflight.model.aircraft import ControlSurface, Engine, Provenance


class FileBuilder:
    """Errors and SI conversion for the builder of one file.

    Parameters
    ----------
    file
        File name for error messages.
    data
        The parsed YAML (to show offending values as written).
    lines
        Line of every field path.
    units
        The file's ``units`` block; ``None`` for a file without one (values in SI).
    """

    def __init__(self, file: str, data: object, lines: Lines, units: Units | None = None) -> None:
        self.file = file
        self.data = data
        self.lines = lines
        self.units = FileUnits() if units is None else self.file_units(units)

    # errors ------------------------------------------------------------------

    def raw(self, path: FieldPath) -> object:
        """The value at ``path`` as written in the file (``MISSING`` when absent)."""
        value = self.data
        for part in path:
            try:
                value = value[part]  # type: ignore[index]
            except (KeyError, IndexError, TypeError):
                return MISSING
        return value

    def error(self, path: FieldPath, expected: str, value: object = MISSING) -> SchemaError:
        """A SchemaError at ``path``; the value shown defaults to the file's."""
        shown = self.raw(path) if value is MISSING else value
        return SchemaError(self.file, format_path(path), self.lines.line(path), shown, expected)

    def check_keys(self, given: Iterable[str], path: FieldPath, allowed: tuple[str, ...]) -> None:
        """Keys of the mapping at ``path`` that depend on other fields (e.g. signal names)."""
        for key in given:
            if key not in allowed:
                raise self.error((*path, key), unknown_key(key, allowed))

    @contextlib.contextmanager
    def model_errors(
        self, path: FieldPath, renamed: Mapping[str, FieldPath] | None = None
    ) -> Iterator[None]:
        """Turn a ModelError of the dataclasses into a SchemaError at or below ``path``.

        A message that starts with the dotted name of the offending field
        (``members.wing.up: ...``, ``controls.elevator.rate_limit must ...``)
        points into the file: its last part picks the field of the block at
        ``path`` when the file has it, its first parts a top-level block when
        ``path`` is the document. ``renamed`` gives the file path of model
        fields named otherwise in the file (``clamped`` is ``boundary.clamped``).
        """
        try:
            yield
        except ModelError as error:
            message = str(error)
            head = message.split(" ", 1)[0]
            named = head.removesuffix(":").split(".") if "." in head or head[-1:] == ":" else [""]
            candidates: list[FieldPath] = [(*path, named[-1])]
            if not path:
                candidates = [tuple(named[:k]) for k in range(len(named), 0, -1)]
                candidates += [renamed[named[0]]] if renamed and named[0] in renamed else []
            where = next((c for c in candidates if c in self.lines), path)
            raise self.error(where, f"a consistent value ({message})") from None

    # conversions -------------------------------------------------------------

    def scalar(
        self, value: object, dimension: Dimension, path: FieldPath, default: str | None = None
    ) -> float:
        """One value in SI; bare numbers in ``default`` or the file's unit."""
        unit = self.units.default(dimension) if default is None else default
        try:
            return to_si(value, dimension, unit)
        except UnitsError as error:
            raise self.error(path, error.expected) from None

    def array(
        self, value: object, dimension: Dimension, path: FieldPath, default: str | None = None
    ) -> FloatArray:
        """A (nested) array in SI; bare numbers in ``default`` or the file's unit."""
        unit = self.units.default(dimension) if default is None else default
        try:
            return array_to_si(value, dimension, unit)
        except UnitsError as error:
            raise self.error(path, error.expected) from None

    def vector(self, value: object, dimension: Dimension, path: FieldPath, size: int) -> FloatArray:
        """A list of ``size`` values in SI."""
        array = self.array(value, dimension, path)
        if array.shape != (size,):
            raise self.error(path, f"a list of {size} values, each {dimension.expected}")
        return array

    def unit(self, unit: str, dimension: Dimension, path: FieldPath) -> str:
        """``unit``, checked to be a unit of ``dimension``."""
        try:
            to_si(1.0, dimension, unit)
        except UnitsError as error:
            raise self.error(path, f"a unit of {error.expected}") from None
        return unit

    def file_units(self, units: Units) -> FileUnits:
        """The default units of the ``units`` block, checked."""
        path: FieldPath = ("units",)
        return FileUnits(
            length=self.unit(units.length, LENGTH, (*path, "length")),
            mass=self.unit(units.mass, MASS, (*path, "mass")),
            force=self.unit(units.force, FORCE, (*path, "force")),
            angle=self.unit(units.angle, ANGLE, (*path, "angle")),
            time=self.unit(units.time, TIME, (*path, "time")),
        )

    # blocks shared by several formats ------------------------------------------

    @staticmethod
    def provenance(block: ProvenanceBlock) -> Provenance:
        """Source, licence and notes."""
        return Provenance(block.source, block.license, tuple(block.notes))

    def inertia(self, block: Inertia, path: FieldPath) -> FloatArray:
        """Tensor ``[[Ixx,-Ixy,-Ixz],[-Ixy,Iyy,-Iyz],[-Ixz,-Iyz,Izz]]`` [kg m^2]."""
        i = {key: self.scalar(value, INERTIA, (*path, key)) for key, value in block}
        return np.array(
            [
                [i["Ixx"], -i["Ixy"], -i["Ixz"]],
                [-i["Ixy"], i["Iyy"], -i["Iyz"]],
                [-i["Ixz"], -i["Iyz"], i["Izz"]],
            ]
        )

    def control(self, index: int, block: ControlBlock) -> ControlSurface:
        """One control surface of ``controls``; limits [rad], rate limit [rad/s]."""
        path: FieldPath = ("controls", index)
        low, high = self.vector(block.limits, ANGLE, (*path, "limits"), 2)
        rate = math.inf
        if block.rate_limit is not None:
            rate = self.scalar(block.rate_limit, ANGULAR_RATE, (*path, "rate_limit"))
        with self.model_errors(path):
            return ControlSurface(block.name, float(low), float(high), rate, block.positive)

    def engine(self, index: int, block: EngineBlock) -> Engine:
        """One engine of ``propulsion``: thrust [N], position [m]; its direction is normalized."""
        path: FieldPath = ("propulsion", index)
        direction = self.vector(block.direction, DIMENSIONLESS, (*path, "direction"), 3)
        norm = float(np.linalg.norm(direction))
        if norm == 0.0:
            raise self.error((*path, "direction"), "a non-zero direction vector")
        if len(block.throttle) != 2:
            raise self.error((*path, "throttle"), "[min, max] throttle")
        with self.model_errors(path):
            return Engine(
                name=block.name,
                max_thrust=self.scalar(block.max_thrust, FORCE, (*path, "max_thrust")),
                position=self.vector(block.position, LENGTH, (*path, "position"), 3),
                direction=direction / norm,
                throttle_min=block.throttle[0],
                throttle_max=block.throttle[1],
                density_exponent=block.density_exponent,
            )
