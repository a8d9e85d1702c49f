"""Exception types of flexflight.

Every error says what was wrong, where, and what to try. This module sits
outside the layers and imports nothing from the package.
"""

from __future__ import annotations


class FlexflightError(Exception):
    """Base class of every error raised by flexflight."""


class ModelError(FlexflightError, ValueError):
    """An aircraft definition or system option is inconsistent."""


class SchemaError(FlexflightError, ValueError):
    """An input file does not follow its schema.

    Parameters
    ----------
    file
        Path of the offending file (or ``"<string>"``).
    field
        Dotted field path, e.g. ``elastic.modes[2].shapes.pilot``.
    line
        1-based line in the file, or ``None`` when unknown.
    value
        The value that was found (its ``repr`` is shown).
    expected
        What was expected instead.
    """

    def __init__(
        self, file: str, field: str, line: int | None, value: object, expected: str
    ) -> None:
        self.file = file
        self.field = field
        self.line = line
        self.value = value
        self.expected = expected
        where = f"{file}:{line}" if line is not None else file
        shown = repr(value)
        if len(shown) > 120:
            shown = shown[:117] + "..."
        super().__init__(f"{where}: field '{field}': got {shown}; expected {expected}")


class FlightEnvelopeError(FlexflightError, ValueError):
    """A state lies where the model is undefined: altitude outside the standard atmosphere or
    airspeed near zero; the message names the time (when known) and the state."""


class TrimError(FlexflightError, RuntimeError):
    """A trim could not be found; the message names the unmet equation and any limit hit."""


class ConvergenceError(FlexflightError, RuntimeError):
    """An iterative solver did not converge."""


class IdentificationError(FlexflightError, RuntimeError):
    """A parameter estimation failed or is ill-posed."""
