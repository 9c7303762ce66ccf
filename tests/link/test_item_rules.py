"""Per-firmware acceptance rules and storage rounding of mission items."""

from __future__ import annotations

import math
from dataclasses import replace

from hypothesis import given
from hypothesis import strategies as st

from missionplan.link.item_rules import Result, check_item, home_item, stored_item
from missionplan.missions.items import FENCE, MISSION, RALLY, MissionItem

WP = MissionItem(1, 3, 16, 0, 1, 0.0, 2.0, 0.0, math.nan, 473977420, 85455940, 50.0)


def test_waypoint_with_nan_yaw_is_accepted_by_both():
    """NaN param4 of NAV_WAYPOINT is allowed on ArduPilot and PX4 (§4.3)."""
    assert check_item(WP, "ardupilot") == Result.ACCEPTED
    assert check_item(WP, "px4") == Result.ACCEPTED


def test_px4_non_positional_needs_frame_2():
    """PX4 answers RTL in a global frame with UNSUPPORTED, ArduPilot accepts it (§4.1)."""
    rtl = MissionItem(2, 3, 20, 0, 1, 0.0, 0.0, 0.0, 0.0, 0, 0, 0.0)
    assert check_item(rtl, "px4") == Result.UNSUPPORTED
    assert check_item(rtl, "ardupilot") == Result.ACCEPTED
    assert check_item(replace(rtl, frame=2), "px4") == Result.ACCEPTED


def test_fence_and_rally_rules():
    """Fence needs fence commands in a global frame; rally needs 5100 in frame 3 on AP."""
    v = MissionItem(0, 0, 5001, 0, 0, 4.0, 0.0, 0.0, 0.0, 1, 1, 0.0, FENCE)
    assert check_item(v, "ardupilot", FENCE) == Result.ACCEPTED
    assert check_item(replace(v, frame=2), "ardupilot", FENCE) == Result.UNSUPPORTED_FRAME
    assert check_item(replace(v, command=16), "ardupilot", FENCE) == Result.UNSUPPORTED
    assert check_item(v, "px4", MISSION) == Result.ERROR
    r = MissionItem(0, 0, 5100, 0, 0, 0.0, 0.0, 0.0, 0.0, 1, 1, 10.0, RALLY)
    assert check_item(r, "ardupilot", RALLY) == Result.UNSUPPORTED_FRAME
    assert check_item(replace(r, frame=3), "ardupilot", RALLY) == Result.ACCEPTED


def test_loiter_time_nan_param4_is_invalid_on_ardupilot():
    """ArduPilot rejects NaN xtrack (param4) of LOITER_TIME with INVALID_PARAM4."""
    lt = replace(WP, command=19, param4=math.nan)
    assert check_item(lt, "ardupilot") == Result.INVALID_PARAM4
    assert check_item(lt, "px4") == Result.ACCEPTED


def test_ardupilot_storage_rounds_like_the_autopilot():
    """INT frame → plain, z to cm, autocontinue 1, NaN → 0 on ArduPilot; PX4 unchanged."""
    it = replace(WP, frame=6, z=12.3456, autocontinue=0, current=1)
    s = stored_item(it, "ardupilot")
    assert (s.frame, s.z, s.autocontinue, s.param4, s.current) == (3, 12.35, 1, 0.0, 0)
    p = stored_item(it, "px4")
    assert (p.frame, p.z, p.autocontinue) == (6, 12.3456, 0) and math.isnan(p.param4)


def test_home_item_shape():
    """Home is NAV_WAYPOINT, frame 0, seq 0 at the given position."""
    h = home_item(1, 2, 3.0)
    assert (h.seq, h.frame, h.command, h.x, h.y, h.z) == (0, 0, 16, 1, 2, 3.0)


floats = st.floats(allow_nan=True, allow_infinity=True, width=32)


@given(
    cmd=st.integers(0, 70000),
    frame=st.integers(0, 20),
    p=st.tuples(floats, floats, floats, floats, floats),
    x=st.integers(-(2**31), 2**31 - 1),
    fw=st.sampled_from(["ardupilot", "px4"]),
    mt=st.sampled_from([MISSION, FENCE, RALLY]),
)
def test_check_item_is_total_and_storage_idempotent(cmd, frame, p, x, fw, mt):
    """Any item gets a valid result without raising; storing twice equals storing once."""
    it = MissionItem(0, frame, cmd, 0, 1, p[0], p[1], p[2], p[3], x, x, p[4], mt)
    assert isinstance(check_item(it, fw, mt), Result)
    s = stored_item(it, fw)
    assert repr(stored_item(s, fw)) == repr(s)
