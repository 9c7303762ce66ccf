"""Downloaded lists as .json, .waypoints and .plan: home, fence and the shared .plan layout."""

from __future__ import annotations

import json

import pytest

from missionplan.errors import ExportError
from missionplan.link.files import (
    download_format,
    plan_home,
    render_download_json,
    render_download_plan,
    render_download_wpl,
    vehicle_home,
)
from missionplan.link.fixtures import make_fence, make_mission, make_rally
from missionplan.link.item_rules import home_item, stored_item
from missionplan.missions.items import FENCE, MISSION, RALLY, MissionItem

ALT_KEYS = {"Altitude", "AltitudeMode", "AMSLAltAboveTerrain"}


def check_layout(text: str) -> dict:
    """The .plan rules a download shares with the exporter (fact sheet §1, gotchas 1-5).

    (Not the exporter's own checker: a vehicle's list may mix frames and hold inclusion
    fences, which planned missions never do.)
    """
    assert "NaN" not in text and "Infinity" not in text and text.endswith("}\n")
    doc = json.loads(text)
    assert text == json.dumps(doc, indent=4, sort_keys=True) + "\n"
    assert (doc["fileType"], doc["version"], doc["mission"]["version"]) == ("Plan", 1, 2)
    assert doc["geoFence"]["version"] == 2 and doc["rallyPoints"]["version"] == 2
    for k, it in enumerate(doc["mission"]["items"], start=1):
        assert it["doJumpId"] == k and len(it["params"]) == 7 and it["type"] == "SimpleItem"
        assert it["autoContinue"] in (True, False) and it["frame"] not in (5, 6, 11)
        assert ALT_KEYS & it.keys() in (set(), ALT_KEYS)
    return doc


REPORTED = (363500000, -1218500000, 12.5)
CIRCLE = MissionItem(4, 0, 5004, 0, 0, 150.0, 0.0, 0.0, 0.0, 363600000, -1218400000, 0.0, FENCE)


def test_px4_home_is_the_reported_home_position():
    """PX4 has no home item: the reported HOME_POSITION is the plan's and the WPL's home."""
    px4 = make_mission(3, "px4")
    doc = json.loads(render_download_plan({MISSION: px4}, firmware="px4", home=REPORTED))
    assert doc["mission"]["plannedHomePosition"] == [36.35, -121.85, 12.5]
    assert len(doc["mission"]["items"]) == len(px4)
    line0 = render_download_wpl(px4, firmware="px4", mission_type=MISSION, home=REPORTED)
    assert line0.split("\n")[1].split("\t")[8:11] == ["36.35000000", "-121.85000000", "12.500000"]


def test_px4_without_home_position_falls_back_to_the_first_positional_item():
    """No HOME_POSITION: the first positional item's lat/lon, altitude 0 (it is relative)."""
    px4 = make_mission(3, "px4")
    first = px4[0]  # takeoff, frame 3
    assert plan_home(px4, "px4", None) == (first.x, first.y, 0.0)
    doc = json.loads(render_download_plan({MISSION: px4}, firmware="px4"))
    assert doc["mission"]["plannedHomePosition"] == [first.x / 1e7, first.y / 1e7, 0]
    assert plan_home((), "px4", None) == (0, 0, 0.0)


def test_ardupilot_home_is_its_seq_0_and_not_an_item():
    """ArduPilot's seq 0 is the home: plannedHomePosition, and the items start after it."""
    ap = (home_item(1, 2, 3.0), *make_mission(2, "ardupilot")[1:])
    assert vehicle_home(ap, "ardupilot", REPORTED) == (1, 2, 3.0)
    doc = json.loads(render_download_plan({MISSION: ap}, firmware="ardupilot"))
    assert doc["mission"]["plannedHomePosition"] == [1e-7, 2e-7, 3]
    assert [i["doJumpId"] for i in doc["mission"]["items"]] == list(range(1, len(ap)))


def test_plan_holds_fence_polygons_circles_and_rally():
    """The fence list becomes geoFence polygons and circles; rally points are kept."""
    fence = (*make_fence(), CIRCLE)
    lists = {MISSION: make_mission(2, "px4"), FENCE: fence, RALLY: make_rally()}
    text = render_download_plan(lists, firmware="px4", home=REPORTED)
    doc = check_layout(text)
    (poly,) = doc["geoFence"]["polygons"]
    assert poly["inclusion"] is True and len(poly["polygon"]) == 4
    (circle,) = doc["geoFence"]["circles"]
    assert circle == {
        "circle": {"center": [36.36, -121.84], "radius": 150},
        "inclusion": False,
        "version": 1,
    }
    assert doc["rallyPoints"]["points"] == [[47.397842, 8.545594, 40]]


def test_downloaded_ardupilot_plan_follows_the_exporter_rules():
    """A download of ArduPilot's stored items (NaN → 0, INT frames) passes the .plan checker."""
    sent = make_mission(5, "ardupilot")
    stored = [stored_item(i, "ardupilot") for i in sent]
    check_layout(render_download_plan({MISSION: stored}, firmware="ardupilot"))


def test_json_home_is_never_guessed():
    """.json carries the vehicle's home (reported or seq 0) and null when unknown."""
    px4 = make_mission(2, "px4")
    j = json.loads(render_download_json(px4, sysid=1, firmware="px4", mission_type=MISSION))
    assert j["home"] is None
    j = json.loads(
        render_download_json(px4, sysid=1, firmware="px4", mission_type=MISSION, home=REPORTED)
    )
    assert j["home"] == {"lat": 36.35, "lon": -121.85, "alt": 12.5}


@pytest.mark.parametrize(
    ("path", "mt", "ok"),
    [("a.plan", FENCE, "plan"), ("a.JSON", MISSION, "json"), ("a.waypoints", FENCE, None)],
)
def test_download_format_is_checked_up_front(path, mt, ok):
    """The extension decides the format; .waypoints of a fence and unknown ones are refused."""
    if ok is None:
        with pytest.raises(ExportError, match="missions only"):
            download_format(path, mt)
    else:
        assert download_format(path, mt) == ok
    with pytest.raises(ExportError, match="unknown output extension"):
        download_format("a.kml")
