"""One JSON convention: numpy to Python, complex to [re, im], non-finite to null."""

import json

import numpy as np

from flexflight.io.json_values import json_value


def test_numpy_values_become_python_values():
    value = json_value({"a": np.arange(3), "b": np.float64(1.5), "c": np.int64(2), "d": np.True_})
    assert value == {"a": [0, 1, 2], "b": 1.5, "c": 2, "d": True}
    assert type(value["a"][0]) is int and type(value["b"]) is float


def test_complex_numbers_are_pairs_and_non_finite_numbers_null():
    row = np.array([1.0 + 2.0j, complex(np.nan, np.nan), 3.0 - 1.0j])
    assert json_value(row) == [[1.0, 2.0], None, [3.0, -1.0]]
    assert json_value([np.inf, -np.inf, np.nan, 0.0]) == [None, None, None, 0.0]


def test_result_is_strict_json():
    text = json.dumps(json_value({"x": (np.nan, 1j)}), allow_nan=False)
    assert json.loads(text) == {"x": [None, [0.0, 1.0]]}
