"""Expressions of model-structure files: hostile or meaningless ones are ExpressionErrors."""

import numpy as np
import pytest

from flexflight.identify.structures.expressions import ExpressionError, compile_expression


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("9**9**9", "not finite"),
        ("exp(1000)", "not finite"),
        ("1e400", "not finite"),
        ("sin", "is a function"),
        ("-" * 100_000 + "1", "at most 2000"),
        ("+".join(["1"] * 50_000), "at most 2000"),
        ("(" * 900 + "1" + ")" * 900, "not valid arithmetic"),  # the parser's own limit
    ],
)
def test_hostile_expressions_are_refused_when_compiled(text, message):
    with pytest.raises(ExpressionError, match=message):
        compile_expression(text, {"M_q"})


def test_a_division_by_zero_is_named_when_evaluated():
    evaluate = compile_expression("M_q/Z_w", {"M_q", "Z_w"})
    np.testing.assert_allclose(evaluate({"M_q": np.array([2.0]), "Z_w": np.array([4.0])}), [0.5])
    with pytest.raises(ExpressionError, match="'M_q/Z_w' is not finite"):
        evaluate({"M_q": np.array([2.0]), "Z_w": np.array([0.0])})
