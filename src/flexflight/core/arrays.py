"""Read-only arrays for frozen definitions and results.

Every frozen dataclass of the package (model definitions, operating points, linear models,
sweep results) holds its arrays through these two functions, so no caller can change a
value inside a result by writing into one of its arrays.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from flexflight.errors import ModelError

FloatArray = NDArray[np.float64]


def read_only(value: ArrayLike) -> NDArray[Any]:
    """A read-only copy of ``value`` as floats (complex values stay complex)."""
    array = np.asarray(value)
    copy: NDArray[Any] = array.astype(np.result_type(array.dtype, np.float64), copy=True)
    copy.setflags(write=False)
    return copy


def finite_array(value: object, shape: tuple[int, ...], what: str) -> FloatArray:
    """A read-only float copy of ``value`` of ``shape`` with finite values; otherwise a
    ModelError naming ``what``, the shape expected and the one found."""
    array = np.asarray(value, dtype=float)
    if array.shape != shape:
        raise ModelError(f"{what}: expected shape {shape}, got {array.shape}")
    if not np.all(np.isfinite(array)):
        raise ModelError(f"{what}: values must be finite, got {array}")
    finite: FloatArray = read_only(array)
    return finite
