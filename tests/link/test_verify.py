"""Item-by-item verification with the tolerances real autopilots need."""

from __future__ import annotations

import math
from dataclasses import replace

import pytest

from missionplan.link.fixtures import make_mission
from missionplan.link.item_rules import stored_item
from missionplan.link.verify import compare_items, format_mismatches

AP = make_mission(3, "ardupilot")


def test_ardupilot_storage_changes_are_tolerated():
    """What ArduPilot's storage does (cm, NaN→0, autocontinue, INT frames, home) passes."""
    sent = [replace(i, frame={3: 6, 0: 5}.get(i.frame, i.frame), autocontinue=0) for i in AP]
    got = [stored_item(i, "ardupilot") for i in sent]
    got[0] = replace(got[0], x=1, y=2, z=3.0)  # vehicle home
    got[1] = replace(got[1], x=got[1].x + 1, current=1)
    assert compare_items(sent, got, "ardupilot") == []


@pytest.mark.parametrize(
    ("field", "value"),
    [("command", 17), ("frame", 10), ("param2", 3.0), ("x", 2), ("y", -2), ("z", 1.0)],
)
def test_other_differences_name_item_and_field(field, value):
    """A real difference fails and names the item and the field."""
    got = list(AP)
    cur = getattr(got[2], field)
    got[2] = replace(got[2], **{field: cur + value if field in ("x", "y", "z") else value})
    (m,) = compare_items(AP, got, "ardupilot")
    assert (m.seq, m.field) == (2, field)
    assert f"mission item 2 field {field}" in format_mismatches([m])


def test_count_and_px4_autocontinue_and_home_are_checked():
    """Count differences fail; PX4 checks autocontinue; PX4 seq 0 is a real item."""
    px = make_mission(2, "px4")
    assert compare_items(px, px[:-1], "px4")[0].field == "count"
    assert (
        compare_items(px, [replace(px[0], autocontinue=0), *px[1:]], "px4")[0].field
        == "autocontinue"
    )
    assert compare_items(px, [replace(px[0], x=px[0].x + 5), *px[1:]], "px4")[0].seq == 0


def test_nan_param_may_return_as_zero_but_not_as_other_value():
    """Expected NaN matches NaN or 0, nothing else."""
    px = list(make_mission(1, "px4"))
    assert math.isnan(px[1].param4)
    assert compare_items(px, [px[0], replace(px[1], param4=0.0), px[2]], "px4") == []
    assert (
        compare_items(px, [px[0], replace(px[1], param4=5.0), px[2]], "px4")[0].field == "param4"
    )


def test_cleared_ardupilot_mission_holding_only_home_verifies():
    """An empty upload (clear) matches ArduPilot's home-only list, on ArduPilot only."""
    from missionplan.link.item_rules import home_item

    home = (home_item(1, 2, 3.0),)
    assert compare_items((), home, "ardupilot") == []
    assert compare_items((), (), "ardupilot") == []
    (bad,) = compare_items((), home, "px4")
    assert (bad.field, bad.expected, bad.actual) == ("count", 0, 1)


def test_cleared_mission_with_more_than_home_is_a_mismatch():
    """A vehicle still holding real items after a clear fails verification."""
    (bad,) = compare_items((), AP[:2], "ardupilot")
    assert bad.field == "count" and bad.expected == 0
    fence_left = [replace(AP[0], mission_type=1)]
    assert compare_items((), fence_left, "ardupilot") != []
