"""Model-structure files: parsing, expressions and errors that name the field and line."""

from __future__ import annotations

import numpy as np
import pytest

from flexflight.errors import SchemaError
from flexflight.identify.structures.expressions import ExpressionError, compile_expression
from flexflight.identify.structures.model_structure_file import loads_model_structure

TEXT = """\
format: flexflight-model-structure
version: 1
description: short period with one bending mode (seed 002 style blocks)
states: [w, q, eta_dot, eta]
inputs: [elevator]
outputs: [q, nz_pilot]
constants: {U0: 100.0}
parameters:
  Z_w: {value: -1.2, unit: 1/s}
  M_w: -0.05
  M_q: {value: -1.5, unit: 1/s}
  Z_de: -8.0
  M_de: -6.0
  omega_b: {value: 12.0, unit: rad/s, description: first wing bending}
  zeta_b: {value: 0.03, free: false}
  mu_b_de: 20.0
  phi_nz: 0.01
F:
  w: {w: Z_w, q: U0}
  q: {w: M_w, q: M_q}
  eta_dot: {eta_dot: -2*zeta_b*omega_b, eta: -omega_b**2}
  eta: {eta_dot: 1}
G:
  w: {elevator: Z_de}
  q: {elevator: M_de}
  eta_dot: {elevator: mu_b_de}
H0:
  q: {q: 1}
H1:
  nz_pilot: {w: -1/9.80665, eta_dot: phi_nz}
delays: {elevator: 0.05}
units: {q: rad/s, nz_pilot: "-"}
"""


def test_reads_entries_expressions_and_flags() -> None:
    structure = loads_model_structure(TEXT, "sp.yaml")
    assert structure.states == ("w", "q", "eta_dot", "eta")
    assert structure.free_names == (
        "Z_w",
        "M_w",
        "M_q",
        "Z_de",
        "M_de",
        "omega_b",
        "mu_b_de",
        "phi_nz",
    )
    mats = structure.matrices()
    assert mats.F[0, 0, 1] == 100.0
    assert mats.F[0, 2, 2] == pytest.approx(-2 * 0.03 * 12.0)
    assert mats.F[0, 2, 3] == pytest.approx(-144.0)
    assert mats.delays[0, 0] == 0.05
    # a batch of ω_b values evaluates element-wise through the expression
    theta = np.tile(structure.values[[p.free for p in structure.parameters]], (2, 1))
    theta[1, 5] = 10.0
    assert structure.matrices(theta).F[:, 2, 3] == pytest.approx([-144.0, -100.0])


@pytest.mark.parametrize(
    ("old", "new", "message"),
    [
        ("  q: {w: M_w, q: M_q}", "  q: {w: M_x, q: M_q}", r"sp.yaml:\d+: field 'F.q.w'.*M_x"),
        ("  q: {w: M_w, q: M_q}", "  r: {w: M_w}", r"field 'F.r'.*no key 'r'"),
        ("  M_w: -0.05", "  M_w: fast", r"field 'parameters.M_w'.*a mapping"),
        (
            "  eta: {eta_dot: 1}",
            "  eta: {eta_dot: __import__('os')}",
            r"F.eta.eta_dot.*not allowed",
        ),
        ("format: flexflight-model-structure", "format: other", r"field 'format'"),
        (
            "  M_w: -0.05",
            "  M_w: {value: 1, fre: true}",
            r"field 'parameters.M_w.fre'.*allowed keys: value, free, unit, description",
        ),
        ("delays: {elevator: 0.05}", "delays: {rudder: 0.05}", r"'delays.rudder'.*keys: elevator"),
        ("version: 1", "version: 1\ncolour: red", r"sp.yaml:3: field 'colour'.*no key 'colour'"),
        ("inputs: [elevator]", "inputs: [elevator, elevator]", r"'inputs\[1\]'.*not already in"),
        ("  w: {w: Z_w, q: U0}", "  w: {w: [1], q: U0}", r"'F.w.w'.*a number, a parameter name"),
    ],
)
def test_errors_name_file_field_and_line(old: str, new: str, message: str) -> None:
    with pytest.raises(SchemaError, match=message):
        loads_model_structure(TEXT.replace(old, new), "sp.yaml")


def test_expression_subset() -> None:
    f = compile_expression("sqrt(a)*cos(b) - 2**c", {"a", "b", "c"})
    assert f({"a": 4.0, "b": 0.0, "c": 3.0}) == pytest.approx(-6.0)
    with pytest.raises(ExpressionError, match="undeclared names"):
        compile_expression("a + d", {"a"})
    with pytest.raises(ExpressionError, match="not allowed"):
        compile_expression("a.real", {"a"})
