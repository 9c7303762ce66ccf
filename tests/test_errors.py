"""Tests of the domain error messages."""

from __future__ import annotations

from missionplan.errors import PlanningError, ScenarioError


def test_scenario_error_is_one_line_naming_file_entry_and_fix() -> None:
    """A ScenarioError prints `file: entry: problem; fix` on one line."""
    err = ScenarioError(
        "latitude 123.0 is out of range",
        file="s.yaml",
        entry="targets[3] (id t4).position",
        fix="use a latitude between -90 and 90",
    )
    assert str(err) == (
        "s.yaml: targets[3] (id t4).position: latitude 123.0 is out of range; "
        "use a latitude between -90 and 90"
    )
    assert "\n" not in str(err)
    assert err.exit_code == 2


def test_missing_parts_are_left_out_and_exit_codes_differ() -> None:
    """Without file, entry or fix only the problem remains; planning errors exit 1."""
    assert str(ScenarioError("no UAVs")) == "no UAVs"
    assert PlanningError("x").exit_code == 1
