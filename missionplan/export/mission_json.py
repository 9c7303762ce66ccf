"""``<id>.mission.json``: the exact MISSION_ITEM_INT lists the uploader sends.

Stable layout, read by the MAVLink link (``missionplan upload``)::

    {"format": "missionplan.mission", "version": 1, "uav": id, "sysid": n,
     "firmware": "ardupilot" | "px4", "home": {"lat", "lon", "alt"},
     "mission": [MissionItem.to_json(), ...], "fence": [...], "rally": [...]}

``mission`` is laid out for the firmware (ArduPilot: home at seq 0; PX4: none); see
:mod:`missionplan.export.mavlink_items`. NaN params are ``null``. ``home.alt`` is AMSL.
"""

from __future__ import annotations

import json
from typing import Any

from missionplan.export.mavlink_items import fence_items, mission_items, rally_items
from missionplan.missions.mission import Mission

__all__ = ["mission_document", "render_mission_json", "FORMAT", "VERSION"]

FORMAT = "missionplan.mission"
VERSION = 1


def mission_document(m: Mission) -> dict[str, Any]:
    """The ``.mission.json`` object of one mission."""
    lat, lon, alt = m.home
    return {
        "format": FORMAT,
        "version": VERSION,
        "uav": m.uav_id,
        "sysid": m.sysid,
        "firmware": m.firmware,
        "home": {"lat": lat, "lon": lon, "alt": alt},
        "mission": [it.to_json() for it in mission_items(m)],
        "fence": [it.to_json() for it in fence_items(m)],
        "rally": [it.to_json() for it in rally_items(m)],
    }


def render_mission_json(m: Mission) -> str:
    """The ``.mission.json`` text: 2-space indent, field order kept, trailing newline."""
    return json.dumps(mission_document(m), indent=2, allow_nan=False) + "\n"
