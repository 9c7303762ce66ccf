"""Tests of the domain error messages."""

from __future__ import annotations

from missionplan.errors import (
    ExportError,
    LinkError,
    PlanningError,
    RTLIgnoresThreatsWarning,
    ScenarioError,
    ThreatOutsideAreaWarning,
    ThresholdRelaxedWarning,
    UAVIdleWarning,
)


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


def test_scenario_error_with_line_and_column_prints_file_line_col() -> None:
    """With line and column the location reads file:line:col, the form editors link."""
    err = ScenarioError("bad", file="s.yaml", line=3, column=7, entry="uavs[0]", fix="fix it")
    assert str(err) == "s.yaml:3:7: uavs[0]: bad; fix it"
    assert str(ScenarioError("bad", file="s.yaml", line=3)) == "s.yaml:3: bad"
    assert str(ScenarioError("bad", line=3, column=7)) == "bad"  # no file: no position


def test_every_error_has_the_parts_and_one_line() -> None:
    """PlanningError, ExportError and LinkError take problem, entry and fix like ScenarioError."""
    for cls in (PlanningError, ExportError, LinkError):
        err = cls("cannot be reached", entry="targets[1] (id t2)", fix="move the target")
        assert (
            str(err) == err.one_line() == "targets[1] (id t2): cannot be reached; move the target"
        )
        assert (err.problem, err.file, err.entry) == (
            "cannot be reached",
            None,
            "targets[1] (id t2)",
        )


def test_with_file_returns_a_named_copy() -> None:
    """with_file gives a copy of the same class naming the file; the original is unchanged."""
    err = PlanningError("cannot be reached", entry="targets[1] (id t2)", fix="move it")
    named = err.with_file("valley.yaml")
    assert type(named) is PlanningError
    assert str(named) == "valley.yaml: targets[1] (id t2): cannot be reached; move it"
    assert named.args == (str(named),)
    assert err.file is None and str(err) == "targets[1] (id t2): cannot be reached; move it"
    assert named.exit_code == 1


def test_with_file_keeps_subclass_attributes() -> None:
    """A subclass with its own __init__ arguments (TransferError.result) survives with_file."""
    from missionplan.link.gcs import TransferError

    named = TransferError("refused", 3).with_file("m.plan")
    assert isinstance(named, TransferError) and named.result == 3
    assert str(named) == "m.plan: refused"


def test_error_pickles_with_its_fields() -> None:
    """Errors cross process boundaries (pickle) with their fields and text intact."""
    import pickle

    err = pickle.loads(pickle.dumps(ScenarioError("p", file="f", line=2, column=1, fix="x")))
    assert str(err) == "f:2:1: p; x" and err.line == 2 and err.exit_code == 2


def test_warning_classes_are_user_warnings() -> None:
    """Every missionplan warning is a UserWarning, so the CLI shows and filters them alike."""
    for cls in (
        ThresholdRelaxedWarning,
        RTLIgnoresThreatsWarning,
        UAVIdleWarning,
        ThreatOutsideAreaWarning,
    ):
        assert issubclass(cls, UserWarning)
