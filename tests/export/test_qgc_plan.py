"""Every ``.plan`` obeys each QGC/MAVSDK/Mission Planner rule of the fact sheet §1."""

from __future__ import annotations

import json
import math

import pytest
from export_fixtures import make_file, make_plan
from plan_rules import check_plan_rules

from missionplan.export.qgc_plan import render_plan
from missionplan.missions.mission import build_missions


@pytest.mark.parametrize("end", ["loiter", "land", "rtl"])
@pytest.mark.parametrize("firmware", ["ardupilot", "px4"])
def test_every_plan_follows_the_rules(end: str, firmware: str) -> None:
    """All UAVs' plans, for each end action and firmware, pass the rule checker."""
    sf = make_file(end=end)
    for m in build_missions(make_plan(), sf, firmware):  # type: ignore[arg-type]
        check_plan_rules(render_plan(m))


def test_plan_content_matches_the_mission() -> None:
    """Firmware, vehicle type, home, NaN yaw as null and the fence circle are what we built."""
    ms = build_missions(make_plan(), make_file())
    doc = check_plan_rules(render_plan(ms[0]))
    m = doc["mission"]
    assert m["firmwareType"] == 3 and m["vehicleType"] == 2 and m["hoverSpeed"] == 12
    assert m["plannedHomePosition"] == [47.3977, 8.5456, 488]
    takeoff = m["items"][0]
    assert takeoff["command"] == 22 and takeoff["params"][3] is None
    assert m["items"][1]["params"] == [1, 12, -1, 0, 0, 0, 0]
    (circle,) = doc["geoFence"]["circles"]
    assert circle["circle"]["radius"] == 150
    plane = check_plan_rules(render_plan(ms[1]))["mission"]
    assert plane["firmwareType"] == 12 and plane["vehicleType"] == 1
    assert plane["cruiseSpeed"] == 18 and plane["hoverSpeed"] == 5


def test_idle_uav_plan_has_empty_items_but_fence_and_rally() -> None:
    """A UAV with no targets writes items [] with geoFence and rallyPoints still present."""
    doc = check_plan_rules(render_plan(build_missions(make_plan(), make_file())[2]))
    assert doc["mission"]["items"] == []
    assert len(doc["geoFence"]["circles"]) == 1


def test_checker_rejects_a_float_version() -> None:
    """The checker itself fails on a rule break (version 1.0), so it can catch regressions."""
    text = render_plan(build_missions(make_plan(), make_file())[0])
    bad = text.replace('"version": 1\n}', '"version": 1.0\n}')
    assert bad != text
    with pytest.raises(AssertionError):
        check_plan_rules(bad)


def test_integral_numbers_have_no_decimal_point() -> None:
    """Like Qt, integral doubles are written as 60, not 60.0."""
    text = render_plan(build_missions(make_plan(), make_file())[0])
    assert '"Altitude": 60,' in text and "60.0" not in text
    assert not math.isnan(json.loads(text)["mission"]["plannedHomePosition"][2])
