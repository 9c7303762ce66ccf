"""ArduPilot ⇄ PX4 mission layout conversion."""

from __future__ import annotations

from dataclasses import replace

import pytest

from missionplan.errors import LinkError
from missionplan.link.fixtures import make_fence, make_mission
from missionplan.link.layout import convert_layout
from missionplan.link.verify import compare_items

HOME = (473977420, 85455940, 488.0)


def test_ardupilot_to_px4_drops_home_and_shifts_jumps():
    """AP → PX4 removes seq 0, renumbers from 0 and moves DO_JUMP targets down by one."""
    ap = list(make_mission(3, "ardupilot"))
    ap.append(replace(ap[-1], seq=len(ap), command=177, frame=2, param1=2.0, param2=1.0))
    px = convert_layout(ap, "ardupilot", "px4", HOME)
    assert [i.seq for i in px] == list(range(len(ap) - 1))
    assert px[0].command == 22 and px[-1].param1 == 1.0


def test_round_trip_is_identity_within_tolerance():
    """PX4 → AP → PX4 gives back the same items."""
    px = make_mission(4, "px4")
    back = convert_layout(convert_layout(px, "px4", "ardupilot", HOME), "ardupilot", "px4", HOME)
    assert compare_items(px, back, "px4") == []


def test_fence_unchanged_and_jump_to_home_refused():
    """Fences need no conversion; a DO_JUMP to AP's home cannot go to PX4."""
    f = make_fence()
    assert convert_layout(f, "ardupilot", "px4", HOME) == f
    ap = list(make_mission(1, "ardupilot"))
    ap.append(replace(ap[-1], seq=len(ap), command=177, frame=2, param1=0.0))
    with pytest.raises(LinkError, match="DO_JUMP"):
        convert_layout(ap, "ardupilot", "px4", HOME)


@pytest.mark.parametrize(("src", "dst"), [("px4", "ardupilot"), ("ardupilot", "px4")])
def test_empty_mission_stays_empty_so_it_clears(src, dst):
    """An empty mission is count 0 (clear) on both layouts: no home item is added."""
    assert convert_layout((), src, dst, HOME) == ()
