"""Hostile input files end in one clear SchemaError, quickly, whatever the format (all four
loaders read YAML through io.yaml_lines)."""

from pathlib import Path

import pytest

from flexflight.errors import SchemaError
from flexflight.io import yaml_lines
from flexflight.io.aircraft_file import load_aircraft
from flexflight.io.structure_file import load_structure


def _alias_bomb(levels: int) -> str:
    text = 'a: &a ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]\n'
    for i in range(1, levels):
        text += f"{chr(97 + i)}: &{chr(97 + i)} [" + ", ".join([f"*{chr(96 + i)}"] * 9) + "]\n"
    return text


@pytest.mark.parametrize("load", [load_aircraft, load_structure])
@pytest.mark.parametrize(
    ("text", "expected"),
    [
        (_alias_bomb(10), "alias bomb"),  # 9^10 nodes once expanded, 600 bytes written
        ("a: " + "[" * 5000 + "]" * 5000 + "\n", "nested at most"),
        ('name: "x\x00y"\n', "printable characters only"),
        ("format: flexflight-aircraft\n\x0c\n", "printable characters only"),
    ],
)
def test_hostile_yaml_is_one_schema_error(tmp_path: Path, load, text: str, expected: str) -> None:
    path = tmp_path / "hostile.yaml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(SchemaError, match=expected) as error:
        load(path)
    assert "\n" not in str(error.value) and str(path) in str(error.value)


def test_a_folder_or_an_oversized_file_is_refused_before_reading(tmp_path: Path, monkeypatch):
    with pytest.raises(SchemaError, match="a file"):
        load_aircraft(tmp_path)
    big = tmp_path / "big.yaml"
    big.write_text("a: 1\n" * 10, encoding="utf-8")
    monkeypatch.setattr(yaml_lines, "MAX_FILE_BYTES", 20)
    with pytest.raises(SchemaError, match="at most 20 bytes"):
        load_aircraft(big)
