"""Tests of missionplan.scenario.source: any bytes in, a one-line ScenarioError out."""

from __future__ import annotations

import tempfile
import warnings
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from missionplan.errors import ScenarioError
from missionplan.scenario.load import load_scenario
from missionplan.scenario.source import read_yaml

# Fragments that reach the parser, composer, constructor and schema, not only the reader.
_FRAGMENTS = [
    "version: 1\n",
    "frame: geodetic\n",
    "origin: {lat: 1, lon: 2}\n",
    "uavs:\n",
    "targets:\n",
    "threats:\n",
    "area: {min: [0, 0], max: [9, 9]}\n",
    "- ",
    "  ",
    "{",
    "}",
    "[",
    "]",
    ", ",
    ": ",
    "id: a",
    "start: [0, 0]",
    "position: [5, 5]",
    "position: {lat: 1}",
    "&a ",
    "*a",
    "<<: *a\n",
    "? ",
    "!!python/object:os.system ",
    "!!binary ",
    "1e6",
    ".nan",
    "2001-12-14",
    "~",
    '"',
    "'",
    "#",
    "\t",
    "\x07",
    "\x00",
    "\ufeff",
    "\u2028",
    "---\n",
    "%YAML 1.1\n",
    "\n",
]

_INPUTS = st.one_of(
    st.binary(max_size=300),
    st.text(max_size=300).map(lambda t: t.encode("utf-8", "surrogatepass")),
    st.lists(st.sampled_from(_FRAGMENTS), max_size=40).map(lambda p: "".join(p).encode()),
)


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(raw=_INPUTS)
def test_any_input_raises_only_a_one_line_scenario_error(raw: bytes) -> None:
    """Random bytes, text or YAML fragments either load or raise a one-line ScenarioError."""
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "fuzz.yaml"
        path.write_bytes(raw)
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                load_scenario(path)
        except ScenarioError as exc:
            assert "\n" not in str(exc)
            assert str(exc).startswith(str(path))


@pytest.mark.parametrize(
    ("text", "where", "what"),
    [
        ("version: 1\nname: \x07x\n", (2, 7), "the control character U+0007"),
        ("a: 1\n\x00", (2, 1), "a NUL byte (U+0000)"),
        ("a: \x7f\n", (1, 4), "the control character U+007F"),
        ("a: b\uffff\n", (1, 5), "the character U+FFFF"),
    ],
    ids=["bell", "nul", "del", "non-character"],
)
def test_refused_character_is_located(
    tmp_path: Path, text: str, where: tuple[int, int], what: str
) -> None:
    """A character YAML refuses is a ScenarioError with its line and column, not a traceback."""
    path = tmp_path / "s.yaml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(ScenarioError) as info:
        read_yaml(path)
    assert (info.value.line, info.value.column) == where
    assert f"contains {what}, which YAML does not allow" in str(info.value)
    assert str(info.value).startswith(f"{path}:{where[0]}:{where[1]}: ")


def test_too_deep_nesting_is_a_scenario_error(tmp_path: Path) -> None:
    """Pathologically nested YAML is refused in one line instead of a RecursionError."""
    path = tmp_path / "deep.yaml"
    path.write_text("version: 1\nuavs: " + "[" * 5000 + "]" * 5000 + "\n", encoding="utf-8")
    with pytest.raises(ScenarioError, match="nested too deeply"):
        load_scenario(path)


def test_node_lookup_is_exact(tmp_path: Path) -> None:
    """YamlDocument.node finds the written node (with its quoting) and None for absent keys."""
    path = tmp_path / "s.yaml"
    path.write_text("a: {b: '1e6', c: 1e6}\n", encoding="utf-8")
    doc = read_yaml(path)
    assert doc.node(("a", "b")).style == "'"  # type: ignore[union-attr]
    assert doc.node(("a", "c")).style is None  # type: ignore[union-attr]
    assert doc.node(("a", "d")) is None
    assert doc.node(("a", "c", 0)) is None
