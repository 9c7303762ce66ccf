"""Tests of the firmware layouts of MISSION_ITEM_INT lists (home at seq 0 or not)."""

from __future__ import annotations

import math

import pytest
from export_fixtures import make_file, make_plan
from hypothesis import given
from hypothesis import strategies as st

from missionplan.errors import ExportError
from missionplan.export.mavlink_items import degE7, fence_items, mission_items, rally_items
from missionplan.missions import mavcmd as mc
from missionplan.missions.mission import Mission, MissionStep, build_missions


def _missions(firmware: str) -> tuple[Mission, ...]:
    return build_missions(make_plan(), make_file(), firmware)  # type: ignore[arg-type]


def _assert_list_shape(items: list) -> None:  # type: ignore[type-arg]
    assert [it.seq for it in items] == list(range(len(items)))
    assert [it.current for it in items] == [1] + [0] * (len(items) - 1)


def test_ardupilot_layout_has_home_at_seq_0() -> None:
    """ArduPilot: seq 0 is command 16 frame 0 at the start, z = home AMSL; real items from 1."""
    m = _missions("ardupilot")[0]
    items = mission_items(m)
    _assert_list_shape(items)
    home = items[0]
    assert (home.command, home.frame, home.z) == (16, 0, 488.0)
    assert (home.x, home.y) == (degE7(m.home[0]), degE7(m.home[1]))
    assert items[1].command == mc.NAV_TAKEOFF
    assert len(items) == len(m.steps) + 1


def test_px4_layout_has_no_home_item() -> None:
    """PX4: the takeoff is seq 0 with current 1; the count equals the steps."""
    m = _missions("px4")[0]
    items = mission_items(m)
    _assert_list_shape(items)
    assert items[0].command == mc.NAV_TAKEOFF
    assert len(items) == len(m.steps)


@pytest.mark.parametrize("firmware", ["ardupilot", "px4"])
def test_coordinates_are_rounded_degE7_and_frame_2_has_none(firmware: str) -> None:
    """x/y are round(deg*1e7) ints for global frames, 0 for frame-2 commands."""
    m = _missions(firmware)[0]
    items = mission_items(m)
    real = items[1:] if firmware == "ardupilot" else items
    for it, s in zip(real, m.steps, strict=True):
        assert isinstance(it.x, int) and isinstance(it.y, int)
        if s.frame == 2:
            assert (it.x, it.y, it.z) == (0, 0, 0.0)
        else:
            assert it.x == round(s.lat * 1e7) and it.y == round(s.lon * 1e7)
        assert it.mission_type == 0 and it.autocontinue == 1


def test_fence_items_are_frame_0_without_autocontinue() -> None:
    """Fence: mission_type 1, frame 0, autocontinue 0, radius in param1, seq from 0."""
    items = fence_items(_missions("ardupilot")[0])
    _assert_list_shape(items)
    assert [(i.command, i.frame, i.autocontinue, i.mission_type) for i in items] == [
        (5004, 0, 0, 1)
    ]
    assert items[0].param1 == 150.0


def test_rally_items_when_present() -> None:
    """Rally points (none by default) come out as mission_type 2, frame 3, seq from 0."""
    base = _missions("ardupilot")[0]
    assert rally_items(base) == []
    pt = MissionStep(mc.NAV_RALLY_POINT, 3, lat=47.5, lon=8.5, alt=40.0, autocontinue=False)
    m = Mission(**{**base.__dict__, "rally": (pt, pt)})
    items = rally_items(m)
    _assert_list_shape(items)
    assert {(i.command, i.frame, i.mission_type, i.z) for i in items} == {(5100, 3, 2, 40.0)}


def test_idle_uav_has_an_empty_mission_list_on_both_firmwares() -> None:
    """No steps → count 0 (a clear), not a lone home item."""
    for fw in ("ardupilot", "px4"):
        assert mission_items(_missions(fw)[2]) == []


def test_nan_only_where_allowed() -> None:
    """NaN survives only in yaw params; a NaN elsewhere is refused with ExportError."""
    m = _missions("ardupilot")[0]
    for it in mission_items(m):
        for i, v in enumerate((it.param1, it.param2, it.param3, it.param4), start=1):
            if math.isnan(v):
                assert (it.command, i) in mc.NAN_ALLOWED
    bad = MissionStep(mc.NAV_LOITER_UNLIM, 3, param4=math.nan, lat=47.0, lon=8.0, alt=50.0)
    with pytest.raises(ExportError, match="param4"):
        mission_items(Mission(**{**m.__dict__, "steps": (bad,)}))


@given(st.floats(-90, 90, allow_nan=False))
def test_degE7_rounds_to_nearest(lat: float) -> None:
    """degE7 is within half a unit of deg*1e7 (rounded, never truncated toward zero)."""
    assert abs(degE7(lat) - lat * 1e7) <= 0.5 + 1e-6
