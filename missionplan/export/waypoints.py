"""``<id>.waypoints``: the QGC WPL 110 text that Mission Planner, MAVProxy and QGC load.

Layout (fact sheet §2 and Gotchas 10-11): the header ``QGC WPL 110``; line 0 is home
(seq 0, current 1, frame 0, command 16, lat/lon of the start, z = home AMSL); then the
mission items from seq 1. Exactly 12 tab-separated fields, LF endings, no blank lines or
comments; p1-p4 and lat/lon with 8 decimals and z with 6, as Mission Planner writes them;
NaN is written as 0 (a ``nan`` token breaks Mission Planner, pymavlink #1096).

The same file is written for ArduPilot and PX4: WPL line 0 is home by convention either
way. A UAV with no mission holds only the home line. The file carries the mission only;
fence and rally are in the ``.plan`` and ``.mission.json``.
"""

from __future__ import annotations

import math

from missionplan.export.mavlink_items import home_item, mission_items
from missionplan.missions.items import MissionItem
from missionplan.missions.mission import Mission

__all__ = ["render_waypoints", "wpl_line", "HEADER"]

HEADER = "QGC WPL 110"


def _f(v: float, decimals: int) -> str:
    return f"{0.0 if math.isnan(v) else v:.{decimals}f}"


def wpl_line(item: MissionItem, seq: int, current: int) -> str:
    """One WPL line of ``item``, renumbered to ``seq`` (x/y degE7 back to degrees)."""
    fields = [
        str(seq),
        str(current),
        str(item.frame),
        str(item.command),
        *(_f(p, 8) for p in (item.param1, item.param2, item.param3, item.param4)),
        _f(item.x / 1e7, 8),
        _f(item.y / 1e7, 8),
        _f(item.z, 6),
        str(item.autocontinue),
    ]
    return "\t".join(fields)


def render_waypoints(m: Mission) -> str:
    """The whole ``.waypoints`` text, ending with one LF."""
    items = mission_items(m)
    if items and items[0].seq == 0 and m.firmware == "ardupilot":
        items = items[1:]  # our own home placeholder; line 0 is written from m.home
    lines = [HEADER, wpl_line(home_item(m), 0, 1)]
    lines += [wpl_line(it, k, 0) for k, it in enumerate(items, start=1)]
    return "\n".join(lines) + "\n"
