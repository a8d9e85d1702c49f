"""Tests of flexflight.io.aircraft_file: SI conversion, error reports, round trip."""

from __future__ import annotations

import builtins
import io
import math
import os
from pathlib import Path

import numpy as np
import pytest

from flexflight.errors import SchemaError
from flexflight.io import aircraft_file
from flexflight.io.aircraft_file import (
    G0,
    dumps_aircraft,
    load_aircraft,
    loads_aircraft,
    save_aircraft,
)
from flexflight.model.aircraft import BODY_ROWS, Aircraft

FT = 0.3048
INCH = 0.0254
SLUG = 14.593902937206364
LBF = 4.4482216152605
DEG = math.pi / 180.0
FILE = "test.yaml"

# A small flexible aircraft in a foot/slug/degree file. Line numbers matter to
# the error tests below: keep the lines marked "# L<n>" where they are.
AIRCRAFT = """\
format: flexflight-aircraft
version: 1
name: testbird
description: small test aircraft
provenance:
  source: "unit test"
  notes: ["estimate: everything"]
units: {length: ft, mass: slug, force: lbf, angle: deg}
reference:
  area: 1946 ft^2
  span: 70
  chord: 15.3
  moment_reference: [2, 0, 0]
mass_cases:
  heavy:
    mass: 10
    cg: [1, 0, 0.5]
    inertia: {Ixx: 100, Iyy: 200, Izz: 280, Ixz: -5}
  light:
    weight: 200 lbf
    cg: {value: [12, 0, 6], unit: in}
    inertia: {Ixx: 90, Iyy: 190, Izz: 270}
controls:
  - name: elevator
    limits: [-25, 15 deg]
    rate_limit: 60 deg/s
  - name: aileron
    limits: [-0.3 rad, 0.3 rad]
propulsion:
  - name: motor
    max_thrust: 6
    position: [0, 0, -1]
    direction: [2, 0, 0]
aerodynamics:
  axes: body
  normalization: {angle: deg, longitudinal_rate: c/2V}
  coefficients:
    CZ:
      "0": -0.34
      alpha: -0.051
      q: {value: -14.7, per: c/2V}
      elevator: {value: -0.43, per: rad}
      eta: [-0.0288, 0.306]
      eta_dot: {values: [0.5, null], per: 1/V}
    Cm:
      alpha: "-0.6 1/rad"
      p: -0.5
      aileron: null
  tables:
    - coefficient: CX
      variables: [alpha, mach]
      alpha: {value: [-5, 0, 5], unit: deg}
      mach: [0.2, 0.6]
      values: [[0.01, 0.02], [0.0, 0.0], [0.03, 0.04]]
elastic:
  generalized_force_length: chord
  shape_units: {translation: in}
  modes:
    - name: bend1
      frequency: 49.06 rad/s
      damping: 0.02
      generalized_mass: 0.083333
      symmetry: symmetric
      shapes:
        pilot: [0, 0, 1, 0, 0.5, 0]
        tip: [0, 0, 10, "2 deg", 0, 0]
    - name: twist1
      frequency: 2 Hz
      damping: 0.03
      generalized_mass: 0.5
      shapes:
        pilot: [0, 0, 0, 0, 0, 0]
        tip: [0, 1, 0, 0, 0, 1]
  generalized_forces:
    "0": [0.1, 0.2]
    alpha: [1.0, 2.0]
    q: {values: [3.0, 4.0], per: 1/V}
    eta: [[-1.0, 0.5], [0.25, null]]
    eta_dot: {values: [[0.1, 0.0], [0.0, 0.2]], per: c/V}
stations:
  - name: pilot
    position: {value: [30, 0, -2], unit: ft}
    kind: pilot
  - name: tip
    position: [0, 35, 0]
"""


def lines_of(text: str) -> list[str]:
    return text.splitlines()


def line_of(fragment: str, text: str = AIRCRAFT) -> int:
    """1-based line of the first line containing ``fragment``."""
    for number, line in enumerate(lines_of(text), start=1):
        if fragment in line:
            return number
    raise AssertionError(f"{fragment!r} not in the test file")


def replace(old: str, new: str, text: str = AIRCRAFT) -> str:
    assert text.count(old) == 1, old
    return text.replace(old, new)


@pytest.fixture(scope="module")
def aircraft() -> Aircraft:
    return loads_aircraft(AIRCRAFT, FILE)


def coefficient(ac: Aircraft, row: str, feature: str) -> float:
    return ac.aero.coefficients.value(row, feature)


# ---------------------------------------------------------------- conversion


def test_reference_geometry_is_si(aircraft: Aircraft) -> None:
    assert aircraft.reference.area == pytest.approx(180.79, abs=0.01)
    assert aircraft.reference.span == pytest.approx(70 * FT)
    assert aircraft.reference.chord == pytest.approx(15.3 * FT)
    assert aircraft.reference.moment_reference is not None
    np.testing.assert_allclose(aircraft.reference.moment_reference, [2 * FT, 0, 0])


def test_mass_cases_are_si(aircraft: Aircraft) -> None:
    heavy, light = aircraft.mass_cases["heavy"], aircraft.mass_cases["light"]
    assert heavy.mass == pytest.approx(10 * SLUG)
    np.testing.assert_allclose(heavy.cg, [FT, 0, 0.5 * FT])
    slug_ft2 = SLUG * FT**2
    expected = np.array([[100, 0, 5], [0, 200, 0], [5, 0, 280]]) * slug_ft2
    np.testing.assert_allclose(heavy.inertia, expected)
    assert light.mass == pytest.approx(200 * LBF / G0)
    np.testing.assert_allclose(light.cg, [12 * INCH, 0, 6 * INCH])


def test_controls_and_engine_are_si(aircraft: Aircraft) -> None:
    elevator, aileron = aircraft.controls
    assert elevator.minimum == pytest.approx(-25 * DEG)
    assert elevator.maximum == pytest.approx(15 * DEG)
    assert elevator.rate_limit == pytest.approx(60 * DEG)
    assert aileron.maximum == pytest.approx(0.3)
    assert math.isinf(aileron.rate_limit)
    (motor,) = aircraft.engines
    assert motor.max_thrust == pytest.approx(6 * LBF)
    np.testing.assert_allclose(motor.direction, [1, 0, 0])
    np.testing.assert_allclose(motor.position, [0, 0, -FT])


def test_coefficient_layout(aircraft: Aircraft) -> None:
    coefficients = aircraft.aero.coefficients
    assert coefficients.rows == BODY_ROWS
    assert coefficients.features == aircraft.feature_names()
    assert aircraft.elastic is not None
    assert aircraft.elastic.generalized_forces.features == aircraft.feature_names()
    assert aircraft.elastic.generalized_forces.rows == ("bend1", "twist1")


def test_angle_coefficients_become_per_rad(aircraft: Aircraft) -> None:
    assert coefficient(aircraft, "CZ", "1") == pytest.approx(-0.34)
    assert coefficient(aircraft, "CZ", "alpha") == pytest.approx(-0.051 * 57.2958, rel=1e-6)
    assert coefficient(aircraft, "CZ", "control:elevator") == pytest.approx(-0.43)
    assert coefficient(aircraft, "Cm", "alpha") == pytest.approx(-0.6)


def test_rate_coefficients_are_times_reference_length(aircraft: Aircraft) -> None:
    chord, span = 15.3 * FT, 70 * FT
    assert coefficient(aircraft, "CZ", "q") == pytest.approx(-14.7 * chord / 2)
    assert coefficient(aircraft, "Cm", "p") == pytest.approx(-0.5 * span / 2)
    assert coefficient(aircraft, "CZ", "eta_dot:bend1") == pytest.approx(0.5 * FT)


def test_modal_terms_and_unknowns(aircraft: Aircraft) -> None:
    coefficients = aircraft.aero.coefficients
    assert coefficient(aircraft, "CZ", "eta:bend1") == pytest.approx(-0.0288)
    assert coefficient(aircraft, "CZ", "eta:twist1") == pytest.approx(0.306)
    unknown = {
        (coefficients.rows[i], coefficients.features[j])
        for i, j in zip(*np.nonzero(coefficients.unknown), strict=True)
    }
    assert unknown == {("CZ", "eta_dot:twist1"), ("Cm", "control:aileron")}
    assert coefficient(aircraft, "CZ", "eta_dot:twist1") == 0.0


def test_generalized_forces(aircraft: Aircraft) -> None:
    assert aircraft.elastic is not None
    forces = aircraft.elastic.generalized_forces
    chord = 15.3 * FT
    assert aircraft.elastic.force_length == pytest.approx(chord)
    assert forces.value("bend1", "1") == pytest.approx(0.1)
    assert forces.value("twist1", "alpha") == pytest.approx(2.0 / DEG)
    assert forces.value("twist1", "q") == pytest.approx(4.0 * FT)
    assert forces.value("bend1", "eta:twist1") == pytest.approx(0.5)
    assert forces.value("twist1", "eta:bend1") == pytest.approx(0.25)
    assert forces.value("twist1", "eta_dot:twist1") == pytest.approx(0.2 * chord)
    j = forces.features.index("eta:twist1")
    assert forces.unknown[1, j] and forces.unknown.sum() == 1


def test_modes_and_shapes(aircraft: Aircraft) -> None:
    assert aircraft.elastic is not None
    bend, twist = aircraft.elastic.modes
    assert bend.frequency == pytest.approx(49.06)
    assert twist.frequency == pytest.approx(4 * math.pi)
    assert bend.generalized_mass == pytest.approx(0.083333 * SLUG * FT**2)
    assert bend.symmetry == "symmetric" and twist.symmetry == "unknown"
    np.testing.assert_allclose(bend.shapes["pilot"], [0, 0, INCH, 0, 0.5 * DEG, 0])
    np.testing.assert_allclose(bend.shapes["tip"], [0, 0, 10 * INCH, 2 * DEG, 0, 0])


def test_table_and_stations(aircraft: Aircraft) -> None:
    (table,) = aircraft.aero.tables
    assert table.row == "CX" and table.variables == ("alpha", "mach")
    np.testing.assert_allclose(table.breakpoints[0], np.array([-5, 0, 5]) * DEG)
    np.testing.assert_allclose(table.breakpoints[1], [0.2, 0.6])
    assert table.values.shape == (3, 2)
    pilot, tip = aircraft.stations
    np.testing.assert_allclose(pilot.position, [30 * FT, 0, -2 * FT])
    assert pilot.kind == "pilot" and tip.kind == "generic"
    np.testing.assert_allclose(tip.position, [0, 35 * FT, 0])


def test_provenance_and_defaults(aircraft: Aircraft) -> None:
    assert aircraft.name == "testbird"
    assert aircraft.provenance.source == "unit test"
    assert aircraft.provenance.notes == ("estimate: everything",)
    assert aircraft.provenance.license == ""


def test_rigid_aircraft_without_elastic_block() -> None:
    start, end = AIRCRAFT.index("      eta: ["), AIRCRAFT.index("    Cm:")
    text = AIRCRAFT[:start] + AIRCRAFT[end:]
    text = text[: text.index("elastic:")] + text[text.index("stations:") :]
    aircraft = loads_aircraft(text, FILE)
    assert aircraft.elastic is None
    assert not any(f.startswith("eta") for f in aircraft.aero.coefficients.features)


def test_stability_axes_rows() -> None:
    text = replace("axes: body", "axes: stability")
    text = replace("    CZ:\n", "    CL:\n", text)
    text = replace("coefficient: CX", "coefficient: CD", text)
    aircraft = loads_aircraft(text, FILE)
    assert aircraft.aero.coefficients.value("CL", "alpha") == pytest.approx(-0.051 / DEG)


def test_unquoted_zero_key_is_the_constant_term() -> None:
    aircraft = loads_aircraft(replace('"0": -0.34', "0: -0.34"), FILE)
    assert aircraft.aero.coefficients.value("CZ", "1") == pytest.approx(-0.34)


# -------------------------------------------------------------------- errors


def schema_error(text: str) -> SchemaError:
    with pytest.raises(SchemaError) as info:
        loads_aircraft(text, FILE)
    return info.value


def assert_reported(error: SchemaError, field: str, line: int, expected: str) -> None:
    message = str(error)
    assert FILE in message
    assert f"'{field}'" in message, message
    assert f"{FILE}:{line}:" in message, message
    assert expected in message, message
    assert (error.file, error.field, error.line) == (FILE, field, line)


def test_yaml_syntax_error_names_its_line() -> None:
    text = replace("  span: 70\n", "  span: [70\n")
    assert_reported(schema_error(text), "<document>", line_of("chord:"), "valid YAML (expected ','")


def test_yaml_tab_error_names_its_line() -> None:
    text = replace("version: 1\n", "version: 1\n\tname: x\n")
    assert_reported(schema_error(text), "<document>", 3, "valid YAML (found character '\\t'")


def test_missing_required_field() -> None:
    error = schema_error(replace("  chord: 15.3\n", ""))
    assert_reported(error, "reference.chord", line_of("reference:"), "required field 'chord'")


def test_missing_name_reports_document_line() -> None:
    error = schema_error(replace("name: testbird\n", ""))
    assert_reported(error, "name", 1, "required field 'name'")


def test_wrong_unit_for_frequency() -> None:
    error = schema_error(replace("frequency: 2 Hz", "frequency: 14.1 kg"))
    assert_reported(
        error, "elastic.modes[1].frequency", line_of("frequency: 2 Hz"), "a frequency (rad/s"
    )
    assert "'14.1 kg'" in str(error)


def test_wrong_unit_for_reference_area() -> None:
    error = schema_error(replace("area: 1946 ft^2", "area: 1946 ft"))
    assert_reported(error, "reference.area", line_of("area: 1946"), "an area")


def test_eta_list_of_wrong_length() -> None:
    error = schema_error(replace("eta: [-0.0288, 0.306]", "eta: [-0.0288, 0.306, 0.1]"))
    field = "aerodynamics.coefficients.CZ.eta"
    assert_reported(error, field, line_of("eta: [-0.0288"), "a list of 2 values")


def test_generalized_force_matrix_of_wrong_size() -> None:
    error = schema_error(replace("eta: [[-1.0, 0.5], [0.25, null]]", "eta: [[-1.0, 0.5]]"))
    field = "elastic.generalized_forces.eta"
    assert_reported(error, field, line_of("eta: [[-1.0"), "a 2x2 matrix")


def test_generalized_force_matrix_row_of_wrong_size() -> None:
    error = schema_error(replace("[0.25, null]]", "[0.25]]"))
    field = "elastic.generalized_forces.eta[1]"
    assert_reported(error, field, line_of("eta: [[-1.0"), "a list of 2 values")


def test_generalized_force_list_of_wrong_size() -> None:
    error = schema_error(replace('"0": [0.1, 0.2]', '"0": [0.1, 0.2, 0.3]'))
    assert_reported(error, "elastic.generalized_forces.0", line_of('"0": [0.1'), "2 values")


def test_vector_of_wrong_length() -> None:
    error = schema_error(replace("cg: [1, 0, 0.5]", "cg: [1, 0]"))
    assert_reported(error, "mass_cases.heavy.cg", line_of("cg: [1, 0"), "a list of 3 values")


def test_unknown_top_level_key() -> None:
    error = schema_error(AIRCRAFT + "colour: red\n")
    assert_reported(error, "colour", len(lines_of(AIRCRAFT)) + 1, "no key 'colour' here")
    assert "stations" in error.expected


def test_unknown_nested_key() -> None:
    error = schema_error(replace("      damping: 0.03\n", "      damping: 0.03\n      dampng: 1\n"))
    line = line_of("damping: 0.03") + 1
    assert_reported(error, "elastic.modes[1].dampng", line, "allowed keys: name, frequency")


def test_unknown_term_key() -> None:
    error = schema_error(replace("      p: -0.5\n", "      rudder: -0.5\n"))
    field = "aerodynamics.coefficients.Cm.rudder"
    assert_reported(error, field, line_of("p: -0.5"), "a term key, one of 0, alpha")


def test_unknown_coefficient_row() -> None:
    error = schema_error(replace("    Cm:\n", "    CL:\n"))
    assert_reported(
        error, "aerodynamics.coefficients.CL", line_of("    Cm:"), "a coefficient of body axes"
    )


def test_mode_shape_missing_a_station() -> None:
    error = schema_error(replace("        tip: [0, 1, 0, 0, 0, 1]\n", ""))
    field = "elastic.modes[1].shapes"
    assert_reported(error, field, line_of("pilot: [0, 0, 0, 0, 0, 0]") - 1, "missing tip")


def test_mode_shape_of_unknown_station() -> None:
    text = replace("  - name: tip\n    position: [0, 35, 0]\n", "")
    error = schema_error(text)
    assert_reported(error, "elastic.modes[0].shapes.tip", line_of("tip: [0, 0, 10"), "a station")


def test_mode_shape_of_wrong_length() -> None:
    error = schema_error(replace("pilot: [0, 0, 1, 0, 0.5, 0]", "pilot: [0, 0, 1]"))
    field = "elastic.modes[0].shapes.pilot"
    assert_reported(error, field, line_of("pilot: [0, 0, 1,"), "6 values")


@pytest.mark.parametrize(
    ("old", "new", "field", "expected"),
    [
        (
            "format: flexflight-aircraft",
            "format: flexflight-plane",
            "format",
            "flexflight-aircraft",
        ),
        ("version: 1", "version: 2", "version", "1"),
    ],
)
def test_wrong_format_or_version(old: str, new: str, field: str, expected: str) -> None:
    error = schema_error(replace(old, new))
    assert_reported(error, field, line_of(old), expected)


def test_wrong_per_for_an_angle_term() -> None:
    error = schema_error(replace("per: rad}", "per: c/2V}"))
    field = "aerodynamics.coefficients.CZ.elevator.per"
    assert_reported(error, field, line_of("elevator: {value"), "one of rad, deg")


def test_wrong_type_in_term() -> None:
    error = schema_error(replace("p: -0.5", "p: [[{a: 1}]]"))
    assert_reported(error, "aerodynamics.coefficients.Cm.p", line_of("p: -0.5"), "a number or null")


def test_mass_and_weight_together() -> None:
    error = schema_error(replace("    mass: 10\n", "    mass: 10\n    weight: 3 lbf\n"))
    assert_reported(error, "mass_cases.heavy", line_of("  heavy:"), "exactly one of 'mass'")


def test_duplicate_key() -> None:
    error = schema_error(replace("  span: 70\n", "  span: 70\n  span: 71\n"))
    assert_reported(error, "reference.span", line_of("span: 70") + 1, "each key at most once")


def test_duplicate_control_name() -> None:
    error = schema_error(replace("  - name: aileron", "  - name: elevator"))
    field = "controls[1].name"
    assert_reported(error, field, line_of("name: aileron"), "a unique input name")


def test_bad_units_block() -> None:
    error = schema_error(replace("mass: slug,", "mass: furlong,"))
    assert_reported(error, "units.mass", line_of("units:"), "a mass")


def test_table_values_of_wrong_shape() -> None:
    error = schema_error(replace("[0.03, 0.04]]", "[0.03, 0.04], [0, 0]]"))
    field = "aerodynamics.tables[0].values"
    assert_reported(error, field, line_of("values: [[0.01"), "shape (3, 2)")


def test_model_error_becomes_schema_error() -> None:
    error = schema_error(replace("damping: 0.02", "damping: -0.02"))
    field = "elastic.modes[0].damping"
    assert_reported(error, field, line_of("damping: 0.02"), ">= 0")


def test_non_positive_definite_inertia() -> None:
    error = schema_error(replace("Ixx: 100,", "Ixx: -100,"))
    assert_reported(error, "mass_cases.heavy.inertia", line_of("Ixx: 100"), "positive definite")


def test_document_that_is_not_a_mapping() -> None:
    error = schema_error("- 1\n- 2\n")
    assert error.line == 1 and "a mapping" in str(error)


def test_load_reports_the_path(tmp_path: Path) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text(replace("version: 1", "version: 3"), encoding="utf-8")
    with pytest.raises(SchemaError, match=r"bad\.yaml:2: field 'version'"):
        load_aircraft(path)


# ---------------------------------------------------------- reading, writing


def test_loading_writes_nothing(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    path = tmp_path / "aircraft.yaml"
    path.write_text(AIRCRAFT, encoding="utf-8")
    before = {p: p.stat().st_mtime_ns for p in tmp_path.rglob("*")}
    real_open = builtins.open

    def read_only_open(file: object, mode: str = "r", *args: object, **kwargs: object) -> object:
        assert not set(mode) & set("wax+"), f"loader opened {file} with mode {mode}"
        return real_open(file, mode, *args, **kwargs)  # type: ignore[call-overload]

    monkeypatch.setattr(builtins, "open", read_only_open)
    monkeypatch.setattr(io, "open", read_only_open)
    monkeypatch.setattr(os, "replace", _forbidden)
    monkeypatch.setattr(os, "rename", _forbidden)
    load_aircraft(path)
    monkeypatch.undo()
    assert {p: p.stat().st_mtime_ns for p in tmp_path.rglob("*")} == before


def _forbidden(*args: object, **kwargs: object) -> None:
    raise AssertionError("the loader must not write")


def assert_same_aircraft(first: Aircraft, second: Aircraft) -> None:
    assert first.reference.area == second.reference.area
    np.testing.assert_array_equal(
        first.reference.moment_reference,  # type: ignore[arg-type]
        second.reference.moment_reference,  # type: ignore[arg-type]
    )
    for name, case in first.mass_cases.items():
        np.testing.assert_array_equal(case.inertia, second.mass_cases[name].inertia)
        np.testing.assert_array_equal(case.cg, second.mass_cases[name].cg)
        assert case.mass == second.mass_cases[name].mass
    assert first.controls == second.controls
    for one, two in zip(first.engines, second.engines, strict=True):
        np.testing.assert_array_equal(one.direction, two.direction)
        assert one.max_thrust == two.max_thrust
    sets = [(first.aero.coefficients, second.aero.coefficients)]
    assert first.elastic is not None and second.elastic is not None
    sets.append((first.elastic.generalized_forces, second.elastic.generalized_forces))
    for one, two in sets:
        assert (one.rows, one.features) == (two.rows, two.features)
        np.testing.assert_array_equal(one.matrix, two.matrix)
        np.testing.assert_array_equal(one.unknown, two.unknown)
    for one, two in zip(first.aero.tables, second.aero.tables, strict=True):
        np.testing.assert_array_equal(one.values, two.values)
        for a, b in zip(one.breakpoints, two.breakpoints, strict=True):
            np.testing.assert_array_equal(a, b)
    assert first.elastic.force_length == second.elastic.force_length
    for one, two in zip(first.elastic.modes, second.elastic.modes, strict=True):
        assert (one.frequency, one.generalized_mass, one.damping) == (
            two.frequency,
            two.generalized_mass,
            two.damping,
        )
        for station, shape in one.shapes.items():
            np.testing.assert_array_equal(shape, two.shapes[station])
    for one, two in zip(first.stations, second.stations, strict=True):
        np.testing.assert_array_equal(one.position, two.position)
        assert (one.name, one.kind) == (two.name, two.kind)
    assert first.provenance == second.provenance


def test_round_trip(tmp_path: Path, aircraft: Aircraft) -> None:
    path = tmp_path / "saved.yaml"
    save_aircraft(aircraft, path)
    reloaded = load_aircraft(path)
    assert_same_aircraft(aircraft, reloaded)
    assert "per: 1/V" in path.read_text(encoding="utf-8")
    assert os.listdir(tmp_path) == ["saved.yaml"]
    save_aircraft(reloaded, path)
    assert_same_aircraft(aircraft, load_aircraft(path))


@pytest.mark.parametrize(("key", "metres"), [("span", 70 * FT), ("unit", FT)])
def test_generalized_force_length(tmp_path: Path, key: str, metres: float) -> None:
    aircraft = loads_aircraft(replace("length: chord", f"length: {key}"), FILE)
    assert aircraft.elastic is not None
    assert aircraft.elastic.force_length == pytest.approx(metres)
    save_aircraft(aircraft, tmp_path / "saved.yaml")
    reloaded = load_aircraft(tmp_path / "saved.yaml").elastic
    assert reloaded is not None
    before = aircraft.elastic.force_length * aircraft.elastic.generalized_forces.matrix
    np.testing.assert_allclose(reloaded.force_length * reloaded.generalized_forces.matrix, before)
    np.testing.assert_array_equal(
        reloaded.generalized_forces.unknown, aircraft.elastic.generalized_forces.unknown
    )


def test_saved_file_is_si(aircraft: Aircraft) -> None:
    text = dumps_aircraft(aircraft)
    assert "units: {length: m, mass: kg, force: N, angle: rad, time: s}" in text
    assert "aileron: null" in text


def test_failed_write_leaves_no_partial_file(
    tmp_path: Path, aircraft: Aircraft, monkeypatch: pytest.MonkeyPatch
) -> None:
    path = tmp_path / "saved.yaml"

    def fail(descriptor: int) -> None:
        raise OSError("disk full")

    monkeypatch.setattr(aircraft_file.os, "fsync", fail)
    with pytest.raises(OSError, match="disk full"):
        save_aircraft(aircraft, path)
    assert list(tmp_path.iterdir()) == []


def test_failed_write_keeps_the_old_file(
    tmp_path: Path, aircraft: Aircraft, monkeypatch: pytest.MonkeyPatch
) -> None:
    path = tmp_path / "saved.yaml"
    path.write_text("old\n", encoding="utf-8")

    def fail(source: object, destination: object) -> None:
        raise OSError("rename failed")

    monkeypatch.setattr(aircraft_file.os, "replace", fail)
    with pytest.raises(OSError, match="rename failed"):
        save_aircraft(aircraft, path)
    assert path.read_text(encoding="utf-8") == "old\n"
    assert list(tmp_path.iterdir()) == [path]


def test_save_into_missing_directory_creates_it(tmp_path: Path, aircraft: Aircraft) -> None:
    target = tmp_path / "absent" / "saved.yaml"
    save_aircraft(aircraft, target)
    assert [p.name for p in target.parent.iterdir()] == ["saved.yaml"]
    assert load_aircraft(target).name == aircraft.name


def test_non_utf8_file(tmp_path: Path) -> None:
    path = tmp_path / "latin1.yaml"
    path.write_bytes(AIRCRAFT.replace("small test", "caf\xe9").encode("latin-1"))
    with pytest.raises(SchemaError, match=r"latin1\.yaml: field '<document>'.*UTF-8"):
        load_aircraft(path)


def test_empty_document() -> None:
    assert "a mapping" in str(schema_error(""))


def test_inertia_breaking_the_triangle_inequality() -> None:
    # Izz = ∫(x² + y²) dm <= Ixx + Iyy = ∫(y² + z² + x² + z²) dm for every mass distribution
    error = schema_error(replace("Izz: 280,", "Izz: 400,"))
    assert_reported(error, "mass_cases.heavy.inertia", line_of("Ixx: 100"), "triangle inequality")
