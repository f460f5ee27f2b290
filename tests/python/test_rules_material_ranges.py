"""The material ranges that ``adpack run`` checks are the ones the pair style checks (issue 13 item 5).

The C++ table of the ranges (the text of its error messages) is read from its source: the entries
``{"E", "E > 0", ...}`` of ``plugin/core/settings.hpp`` where that file exists, else the arrays
``material_keyword_names`` and ``material_keyword_ranges`` of ``plugin/lammps/jkr_marshall_keywords.cpp``.
Each range text is parsed into its bounds and compared with :data:`adpack.scenes.MATERIAL_RULES`.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from adpack import scenes

PLUGIN = Path(__file__).resolve().parents[2] / "plugin"
SETTINGS = PLUGIN / "core" / "settings.hpp"
KEYWORDS = PLUGIN / "lammps" / "jkr_marshall_keywords.cpp"

_STRING = re.compile(r'"((?:[^"\\]|\\.)*)"')
_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_BOTH = re.compile(rf"^({_NUMBER})\s*(<=?)\s*(\w+)\s*(<=?)\s*({_NUMBER})$")
_ONE = re.compile(rf"^(\w+)\s*(>=?|<=?)\s*({_NUMBER})$")


def _array_strings(source: str, name: str) -> list[str]:
    match = re.search(rf"\b{name}\s*\[[^\]]*\]\s*=\s*\{{(.*?)\}};", source, re.S)
    assert match, f"no array {name} in {KEYWORDS.name}"
    return _STRING.findall(match.group(1))


def cpp_ranges() -> dict[str, str]:
    """keyword -> range text, as the C++ source states it."""
    if SETTINGS.is_file():
        source = SETTINGS.read_text()
        entries = re.findall(r'\{\s*"(\w+)"\s*,\s*"([^"]*)"', source)
        # an entry of the range table names its keyword in its range text ({"E", "E > 0", ...})
        found = {name: text for name, text in entries if re.search(rf"\b{re.escape(name)}\b", text)}
        assert found, f'no {{"NAME", "range", ...}} entries in {SETTINGS}'
        return found
    source = KEYWORDS.read_text()
    names = _array_strings(source, "material_keyword_names")
    ranges = _array_strings(source, "material_keyword_ranges")
    assert len(names) == len(ranges) > 0
    return dict(zip(names, ranges))


def parse_range(name: str, text: str) -> tuple[float | None, bool, float | None, bool]:
    """``"0 < e <= 1"`` -> (low, low_open, high, high_open) = (0, True, 1, False); None = unbounded."""
    text = text.strip()
    both = _BOTH.match(text)
    if both:
        low, low_op, which, high_op, high = both.groups()
        assert which == name, f"range {text!r} is not about {name}"
        return float(low), low_op == "<", float(high), high_op == "<"
    one = _ONE.match(text)
    assert one, f"cannot read the range {text!r} of {name}"
    which, op, value = one.groups()
    assert which == name, f"range {text!r} is not about {name}"
    if op.startswith(">"):
        return float(value), op == ">", None, False
    return None, False, float(value), op == "<"


def test_the_cpp_table_has_the_python_material_keywords():
    assert set(cpp_ranges()) == set(scenes.MATERIAL_RULES)


@pytest.mark.parametrize("name", sorted(scenes.MATERIAL_RULES))
def test_the_python_range_is_the_cpp_one(name):
    text = cpp_ranges()[name]
    rule = scenes.MATERIAL_RULES[name]
    low, low_open, high, high_open = parse_range(name, text)
    assert rule.kind == "float"
    assert (rule.low, rule.high) == (low, high), f"{name}: C++ says {text!r}"
    assert (rule.low is None or rule.low_open == low_open) and (rule.high is None or rule.high_open == high_open), (
        f"{name}: C++ says {text!r}"
    )


@pytest.mark.parametrize(
    "name, text, expected",
    [
        ("E", "E > 0", (0.0, True, None, False)),
        ("w", "w >= 0", (0.0, False, None, False)),
        ("nu", "-1 < nu < 0.5", (-1.0, True, 0.5, True)),
        ("e", "0 < e <= 1", (0.0, True, 1.0, False)),
        ("x", "x < 2e-3", (None, False, 2e-3, True)),
    ],
)
def test_range_texts_are_read(name, text, expected):
    assert parse_range(name, text) == expected


def test_settings_entries_are_read(tmp_path, monkeypatch):
    # the layout the table is moving to: a constexpr array of {"keyword", "range", ...} entries
    settings = tmp_path / "settings.hpp"
    settings.write_text(
        "struct MaterialRange { const char* keyword; const char* range; double low; };\n"
        "constexpr MaterialRange material_ranges[] = {\n"
        '    {"E", "E > 0", 0.0}, {"nu", "-1 < nu < 0.5", -1.0},\n'
        '    {"note", "not a range", 0.0},\n'
        "};\n"
    )
    monkeypatch.setitem(globals(), "SETTINGS", settings)
    assert cpp_ranges() == {"E": "E > 0", "nu": "-1 < nu < 0.5"}
