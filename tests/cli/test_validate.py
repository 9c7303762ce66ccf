"""Tests of ``missionplan validate``: a summary line on success, one error line on bad input."""

from __future__ import annotations

from pathlib import Path

import pytest
from click.testing import CliRunner

from missionplan.cli.main import cli

GOOD = """\
version: 1
name: ridge
origin: {lat: 47.3977, lon: 8.5456, alt: 488}
area: {min: [0, 0], max: [12000, 8000]}
uavs:
  - {id: a, start: [100, 100]}
  - {id: b, start: [200, 100]}
targets:
  - {id: t1, position: [5000, 5000]}
threats:
  - {id: d1, position: [3000, 3000], radius: 500}
  - {id: d2, position: [9000, 3000]}
"""


@pytest.fixture
def runner() -> CliRunner:
    """A click test runner."""
    return CliRunner()


def _write(tmp_path: Path, text: str, name: str = "s.yaml") -> str:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return str(path)


def test_valid_file_prints_summary_and_exits_0(runner: CliRunner, tmp_path: Path) -> None:
    """A valid file prints name, frame, counts and area size on one stdout line."""
    result = runner.invoke(cli, ["validate", _write(tmp_path, GOOD)])
    assert result.exit_code == 0, result.output
    assert result.stdout == (
        "ridge: local frame, 2 UAVs, 1 target, 2 threats, area 12.0 x 8.0 km\n"
    )
    assert result.stderr == ""


def test_small_area_is_given_in_metres(runner: CliRunner, tmp_path: Path) -> None:
    """An area under a kilometre a side is printed in metres."""
    text = GOOD.replace("max: [12000, 8000]", "max: [900, 600]").replace("5000, 5000", "500, 500")
    text = text.replace("[3000, 3000], radius: 500", "[700, 500]").replace(
        "[9000, 3000]", "[800, 100]"
    )
    result = runner.invoke(cli, ["validate", _write(tmp_path, text)])
    assert result.exit_code == 0, result.output
    assert result.stdout.endswith("area 900 x 600 m\n")


@pytest.mark.parametrize(
    ("text", "needle"),
    [
        (GOOD.replace("version: 1", "version: 3"), "version 3 is not supported"),
        (GOOD.replace("radius: 500", "radius: 500, wieght: 2"), "did you mean 'weight'"),
        (GOOD.replace("[5000, 5000]", "[3100, 3100]"), "inside the keep-out circle of threat d1"),
        (GOOD.replace("uavs:", "uavs: [\n"), "YAML syntax error"),
        ("", "the file is empty"),
    ],
    ids=["version", "unknown-key", "keep-out", "syntax", "empty"],
)
def test_bad_file_is_one_error_line_and_exit_2(
    runner: CliRunner, tmp_path: Path, text: str, needle: str
) -> None:
    """Bad input exits 2 with exactly one 'Error: ...' stderr line and no traceback."""
    path = _write(tmp_path, text)
    result = runner.invoke(cli, ["validate", path])
    assert result.exit_code == 2
    lines = result.stderr.splitlines()
    assert len(lines) == 1, result.stderr
    assert lines[0].startswith(f"Error: {path}") and needle in lines[0]
    assert "Traceback" not in result.output and result.stdout == ""


@pytest.mark.parametrize("kind", ["missing", "directory"])
def test_bad_path_is_one_error_line_and_exit_2(
    runner: CliRunner, tmp_path: Path, kind: str
) -> None:
    """A missing file or a directory exits 2 with one error line, not click's usage text."""
    path = str(tmp_path / "nope.yaml") if kind == "missing" else str(tmp_path)
    result = runner.invoke(cli, ["validate", path])
    assert result.exit_code == 2
    assert len(result.stderr.splitlines()) == 1 and result.stderr.startswith("Error: ")
    assert "Usage:" not in result.stderr and "Traceback" not in result.stderr


def test_rtl_warning_is_one_stderr_line_and_still_exits_0(
    runner: CliRunner, tmp_path: Path
) -> None:
    """end: rtl without return_home prints one 'Warning:' line and still succeeds."""
    result = runner.invoke(cli, ["validate", _write(tmp_path, GOOD + "mission: {end: rtl}\n")])
    assert result.exit_code == 0
    lines = result.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("Warning: ") and "ignores threats" in lines[0]
    assert result.stdout.startswith("ridge: local frame")


def test_validate_examples(runner: CliRunner) -> None:
    """Both bundled examples validate."""
    examples = Path(__file__).resolve().parents[2] / "examples"
    for name in ("valley.yaml", "coast.yaml"):
        result = runner.invoke(cli, ["validate", str(examples / name)])
        assert result.exit_code == 0, result.output
