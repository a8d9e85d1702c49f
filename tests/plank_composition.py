"""A small composition (a two-element plank wing) written to a folder, for the tests of
composition files and of ``flexflight compose``."""

from __future__ import annotations

from pathlib import Path

STRUCTURE = """\
format: flexflight-structure
version: 1
name: plank
sections:
  box: {EA: 1.0e+9, GJ: 1.0e+5, EI_flap: 1.0e+5, EI_chord: 1.0e+7, mass_per_length: 5,
        torsional_inertia: 0.1}
members:
  - name: wing_right
    component: wing
    up: [0, 0, -1]
    mirror: wing_left
    nodes: {start: [0, 0, 0], end: [0, 4, 0], elements: 2, prefix: wing_right_}
    section: box
mass_cases:
  empty: {description: structure only}
"""

COMPOSITION = """\
format: flexflight-composition
version: 1
name: plank
structure: plank.structure.yaml
units: {length: ft, force: lbf, angle: deg}
reference: {area: 80 ft^2, span: 26.2, chord: 3}
controls:
  - {name: aileron, limits: [-20, 20], rate_limit: 60 deg/s}
propulsion:
  - {name: motor, max_thrust: 10, position: [1, 0, 0]}
surfaces:
  - name: wing_right
    nodes: [wing_right_0, wing_right_1, wing_right_2]
    chords: [3, 3, 3]
    ac_offsets: [0.5, 0.5, 0.5]
    incidence: [2, 1, 0]
    controls:
      - {control: aileron, span_range: [0.5, 1.0], effectiveness: 0.5}
drag: {zero: 0.03}
"""


def write(folder: Path, composition: str = COMPOSITION) -> Path:
    (folder / "plank.structure.yaml").write_text(STRUCTURE, encoding="utf-8")
    path = folder / "plank.composition.yaml"
    path.write_text(composition, encoding="utf-8")
    return path
