"""The one conversion of result values to JSON: what every ``to_dict`` and ``--json`` emits.

JSON has no NaN or infinity and no complex numbers; numpy values are not JSON types. The
convention, everywhere in flexflight's JSON: numpy arrays and scalars become lists and Python
numbers, a complex number becomes ``[re, im]``, a non-finite number (NaN, ±inf: "no value",
"never", "not found") becomes ``null``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np


def json_value(value: Any) -> Any:
    """A JSON-ready copy of ``value`` (mappings and sequences converted item by item)."""
    if isinstance(value, Mapping):
        return {str(key): json_value(item) for key, item in value.items()}
    if isinstance(value, np.ndarray):
        return [json_value(item) for item in value]
    if isinstance(value, (list, tuple)):
        return [json_value(item) for item in value]
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (complex, np.complexfloating)):
        number = complex(value)
        if not (math.isfinite(number.real) and math.isfinite(number.imag)):
            return None
        return [number.real, number.imag]
    if isinstance(value, (float, np.floating)):
        return float(value) if math.isfinite(value) else None
    return value
