"""``<id>.mission.json``: the stable layout the uploader reads."""

from __future__ import annotations

import json

from export_fixtures import make_file, make_plan

from missionplan.export.mavlink_items import fence_items, mission_items
from missionplan.export.mission_json import render_mission_json
from missionplan.missions.items import MissionItem
from missionplan.missions.mission import build_missions


def test_layout_and_round_trip() -> None:
    """Top-level keys in order, null for NaN, and from_json gives back the exact items."""
    for m in build_missions(make_plan(), make_file()):
        text = render_mission_json(m)
        assert "NaN" not in text and text.endswith("}\n")
        doc = json.loads(text)
        assert list(doc) == [
            "format",
            "version",
            "uav",
            "sysid",
            "firmware",
            "home",
            "mission",
            "fence",
            "rally",
        ]
        assert doc["format"] == "missionplan.mission" and doc["version"] == 1
        assert (doc["uav"], doc["sysid"], doc["firmware"]) == (m.uav_id, m.sysid, m.firmware)
        assert doc["home"] == {"lat": m.home[0], "lon": m.home[1], "alt": m.home[2]}
        back = [MissionItem.from_json(d) for d in doc["mission"]]
        assert [b.to_json() for b in back] == [i.to_json() for i in mission_items(m)]
        assert [MissionItem.from_json(d) for d in doc["fence"]] == fence_items(m)
        assert all(d["mission_type"] == 1 for d in doc["fence"])


def test_firmware_override_changes_the_layout() -> None:
    """--firmware px4 drops ArduPilot's home item from the u1 list."""
    ap = json.loads(render_mission_json(build_missions(make_plan(), make_file())[0]))
    px = json.loads(render_mission_json(build_missions(make_plan(), make_file(), "px4")[0]))
    assert ap["firmware"] == "ardupilot" and px["firmware"] == "px4"
    assert len(ap["mission"]) == len(px["mission"]) + 1
    assert ap["mission"][0]["command"] == 16 and px["mission"][0]["command"] == 22
