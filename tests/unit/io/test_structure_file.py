"""Structure files: units, node and section forms, and errors with file, field and line.

Unit factors are exact (international foot and pound), so converted values
are compared to 1e-12 relative.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import flexflight.catalog
from flexflight.errors import SchemaError
from flexflight.io.structure_file import load_structure, loads_structure

FT = 0.3048  # m
LBF = 4.4482216152605  # N
SLUG = LBF / FT  # kg

IMPERIAL = """\
format: flexflight-structure
version: 1
name: imperial
units: {length: ft, mass: slug, force: lbf}
provenance: {source: invented for a test, notes: [a note]}
sections:
  inboard:
    EA: 1.0e9
    GJ: 2.0e6              # lbf ft^2
    EI_flap: "3.0e6 N*m^2"
    EI_chord: 4.0e7
    mass_per_length: 0.5   # slug/ft
    torsional_inertia: 0.8 # slug ft
    cg_offset: [-0.2, 0.0]
members:
  - name: wing_right
    component: wing
    up: [0, 0, -1]
    mirror: wing_left
    nodes:
      - {name: fus_1, position: [0, 0, 0]}   # joined to the fuselage
      - {name: wing_right_1, position: [0, 10, 0]}
      - {name: wing_right_2, position: [0, 20, 0]}
    sections:
      - inboard
      - {EA: 1.0e9, GJ: 1.0e6, EI_flap: 1.0e6, EI_chord: 2.0e7, mass_per_length: 0.25,
         torsional_inertia: 0.4}
      - inboard
  - name: fuselage
    component: fuselage
    up: [0, 0, -1]
    nodes: {start: [10, 0, 0], end: [-20, 0, 0], elements: 3, prefix: fus_}
    section: inboard
lumped_masses:
  - {name: engine_r, node: wing_right_1, mass: "100 kg", offset: [2, 0, 0],
     inertia: {Ixx: 1.0, Iyy: 2.0, Izz: 2.0, Ixz: 0.1}}
mass_cases:
  full:
    description: fuel in the wings
    lumped_masses:
      - {name: fuel_l, node: wing_left_2, mass: 10}
stations:
  - {name: pilot, node: fus_0, offset: [0, 0, -2], kind: pilot}
"""


def test_imperial_file_is_converted_to_si() -> None:
    structure = loads_structure(IMPERIAL)
    assert structure.name == "imperial" and structure.free
    assert structure.provenance is not None and structure.provenance.notes == ("a note",)
    wing, fuselage = structure.members
    section = wing.sections[0]
    torsion_stiffness = section.GJ
    assert torsion_stiffness == pytest.approx(2.0e6 * LBF * FT**2, rel=1e-12)
    assert section.EI_flap == pytest.approx(3.0e6, rel=1e-12)
    assert section.mass_per_length == pytest.approx(0.5 * SLUG / FT, rel=1e-12)
    assert section.torsional_inertia == pytest.approx(0.8 * SLUG * FT, rel=1e-12)
    assert section.cg_offset == pytest.approx([-0.2 * FT, 0.0], rel=1e-12)
    assert wing.per_node and wing.sections[1].EI_chord == pytest.approx(2.0e7 * LBF * FT**2)
    assert wing.node_positions[2] == pytest.approx([0, 20 * FT, 0], rel=1e-12)
    assert fuselage.node_names == ("fus_0", "fus_1", "fus_2", "fus_3")
    assert fuselage.node_positions[1] == pytest.approx([0, 0, 0], abs=1e-12)
    engine = structure.lumped_masses[0]
    assert engine.mass == pytest.approx(100.0)
    assert engine.offset == pytest.approx([2 * FT, 0, 0], rel=1e-12)
    assert engine.inertia[0, 2] == pytest.approx(-0.1 * SLUG * FT**2, rel=1e-12)
    assert structure.mass_cases["full"].lumped_masses[0].mass == pytest.approx(10 * SLUG)
    assert structure.stations[0].kind == "pilot"
    assert "wing_left_2" in structure.node_names and "fus_3" in structure.node_names


def test_separate_pieces_are_rejected_at_the_members() -> None:
    # A wing root named apart from the fuselage node at the same place is no joint.
    with pytest.raises(SchemaError, match="separate pieces") as caught:
        loads_structure(
            IMPERIAL.replace("name: fus_1, position", "name: root, position"), "ac.yaml"
        )
    assert caught.value.field == "members"
    assert caught.value.line == IMPERIAL.splitlines().index("members:") + 1


def line_of(text: str, fragment: str) -> int:
    return next(i for i, line in enumerate(text.splitlines(), 1) if fragment in line)


@pytest.mark.parametrize(
    ("old", "new", "field", "expected", "at"),
    [
        ("    EA: 1.0e9\n", "    EA: 1.0e9\n    EB: 1\n", "sections.inboard.EB", "no key 'EB'", "EB: 1"),
        ("    GJ: 2.0e6 ", "    GJ: '2 m' ", "sections.inboard.GJ", "stiffness", "GJ: '2 m'"),
        ("  - inboard\n      - {EA", "  - outboard\n      - {EA", "members[0].sections[0]",
         "a section name", "- outboard"),
        ("component: wing", "component: wig", "members[0].component", "one of wing", "wig"),
        ("up: [0, 0, -1]\n    mirror", "up: [0, 1, 0]\n    mirror", "members[0].up", "parallel",
         "up: [0, 1, 0]"),
        ("node: wing_left_2", "node: nowhere", "mass_cases.full.lumped_masses", "no node",
         "    lumped_masses:"),
        ("version: 1", "version: 2", "version", "1", "version: 2"),
        ("elements: 3", "elements: 0", "members[1].nodes.elements", "positive whole",
         "elements: 0"),
        ("prefix: fus_", "prefx: fus_", "members[1].nodes.prefx",
         "allowed keys: start, end, elements, prefix", "prefx: fus_"),
        ("  - inboard\n      - {EA", "  - 5\n      - {EA", "members[0].sections[0]",
         "a section name or an inline mapping", "- 5"),
        ("kind: pilot}", "kind: pilots}", "stations[0].kind", "one of pilot, iru", "kind: pilots"),
        ('mass: "100 kg"', 'mass: "100 m"', "lumped_masses[0].mass", "a mass", "100 m"),
        ("    section: inboard\n", "    section: inboard\n    sections: [inboard]\n",
         "members[1]", "exactly one of 'section'", "- name: fuselage"),
    ],
)  # fmt: skip
def test_errors_name_file_field_and_line(
    old: str, new: str, field: str, expected: str, at: str
) -> None:
    assert old in IMPERIAL
    broken = IMPERIAL.replace(old, new, 1)
    with pytest.raises(SchemaError) as caught:
        loads_structure(broken, "wing.yaml")
    error = caught.value
    assert error.file == "wing.yaml"
    assert error.field == field, error
    assert expected in error.expected, error
    assert error.line == line_of(broken, at), error


def test_missing_field_and_boundary() -> None:
    text = IMPERIAL
    with pytest.raises(SchemaError, match="required field 'up'"):
        loads_structure(text.replace("    up: [0, 0, -1]\n    mirror", "    mirror"))
    with pytest.raises(SchemaError, match="no node 'tip'") as caught:
        loads_structure(text + "boundary: {clamped: [tip]}\n")
    assert caught.value.field == "boundary.clamped"
    clamped = loads_structure(text + "boundary: {clamped: [fus_1]}\n")
    assert clamped.clamped == ("fus_1",) and not clamped.free
    with pytest.raises(SchemaError, match="no key 'clampd' here; allowed keys: clamped") as caught:
        loads_structure(text + "boundary: {clampd: [fus_1]}\n")
    assert caught.value.field == "boundary.clampd"
    with pytest.raises(SchemaError, match=r"'free' or \{clamped") as caught:
        loads_structure(text + "boundary: fixed\n")
    assert caught.value.field == "boundary"


def test_unquoted_number_names() -> None:
    structure = loads_structure(IMPERIAL.replace("  full:\n", "  2:\n"))
    assert list(structure.mass_cases) == ["2"]


def test_catalog_structures_load() -> None:
    folder = Path(flexflight.catalog.__file__).parent / "structures"
    goland = load_structure(folder / "goland-wing.structure.yaml")
    assert goland.clamped == ("wing_0",)
    assert goland.members[0].sections[0].cg_offset == pytest.approx([-0.18288, 0.0])
    assert np.ptp(goland.members[0].node_positions[:, 1]) == pytest.approx(6.096)
    hale = load_structure(folder / "hale-wing.structure.yaml")
    assert hale.members[0].sections[0].EI_chord == pytest.approx(4.0e6)
