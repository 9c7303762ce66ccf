"""``<id>.plan``: a QGroundControl plan file that QGC, MAVSDK and Mission Planner accept.

Follows every rule of the fact sheet §1 and its Gotchas 1-5: ``fileType`` "Plan", integer
``version`` 1, ``mission`` version 2 with ``firmwareType`` (3 ArduPilot / 12 PX4),
``vehicleType``, integral ``cruiseSpeed``/``hoverSpeed`` (Mission Planner reads them as C#
``int``), ``globalPlanAltitudeMode`` 1 (relative), ``plannedHomePosition`` = the start at
the origin's ground altitude; SimpleItems only, 7 params, JSON-bool ``autoContinue``,
``doJumpId`` from 1, the three altitude keys together for commands with an altitude and none
for DO_CHANGE_SPEED/RTL; ``geoFence`` version 2 (circles version 1, ``[lat, lon]``) and
``rallyPoints`` version 2 always present. NaN is written as ``null`` (``allow_nan=False``
guards the rest). Written like QGC: keys sorted, 4-space indent, trailing newline, integral
numbers without ``.0``.

Decision: ``cruiseSpeed`` is the UAV's speed (rounded) for planes/VTOLs and QGC's default 15
otherwise; ``hoverSpeed`` is the speed for copters/rovers and QGC's default 5 otherwise. The
exact speed is in the DO_CHANGE_SPEED item either way.
"""

from __future__ import annotations

import json
import math
from typing import Any

from missionplan.missions import mavcmd as mc
from missionplan.missions.mission import Mission, MissionStep

__all__ = ["plan_document", "render_plan", "ALT_MODE_RELATIVE"]

#: QGC AltMode "Relative" (frame 3), fact sheet §1.2.
ALT_MODE_RELATIVE = 1


def _num(v: float) -> float | int | None:
    """A JSON number as QGC writes it: NaN → null, integral values without ``.0``."""
    v = float(v)
    if math.isnan(v):
        return None
    if v.is_integer() and abs(v) < 2**53:
        return int(v)
    return v


def _simple_item(step: MissionStep, jump_id: int) -> dict[str, Any]:
    positional = step.frame != mc.FRAME_MISSION
    xyz = (step.lat, step.lon, step.alt) if positional else (0.0, 0.0, 0.0)
    item: dict[str, Any] = {
        "autoContinue": bool(step.autocontinue),
        "command": int(step.command),
        "doJumpId": jump_id,
        "frame": int(step.frame),
        "params": [_num(v) for v in (*step.params, *xyz)],
        "type": "SimpleItem",
    }
    if step.has_altitude:
        item["AMSLAltAboveTerrain"] = None
        item["Altitude"] = _num(step.alt)
        item["AltitudeMode"] = ALT_MODE_RELATIVE
    return item


def plan_document(m: Mission) -> dict[str, Any]:
    """The ``.plan`` JSON object of one mission."""
    fixed_wing = m.vehicle_type in ("plane", "vtol")
    speed = int(round(m.speed))
    lat, lon, alt = m.home
    circles = [
        {
            "circle": {"center": [_num(s.lat), _num(s.lon)], "radius": _num(s.param1)},
            "inclusion": False,
            "version": 1,
        }
        for s in m.fence
        if s.command == mc.NAV_FENCE_CIRCLE_EXCLUSION
    ]
    return {
        "fileType": "Plan",
        "geoFence": {"circles": circles, "polygons": [], "version": 2},
        "groundStation": "QGroundControl",
        "mission": {
            "cruiseSpeed": speed if fixed_wing else 15,
            "firmwareType": mc.AUTOPILOT[m.firmware],
            "globalPlanAltitudeMode": ALT_MODE_RELATIVE,
            "hoverSpeed": 5 if fixed_wing else speed,
            "items": [_simple_item(s, k) for k, s in enumerate(m.steps, start=1)],
            "plannedHomePosition": [_num(lat), _num(lon), _num(alt)],
            "vehicleType": mc.MAV_TYPE[m.vehicle_type],
            "version": 2,
        },
        "rallyPoints": {
            "points": [[_num(s.lat), _num(s.lon), _num(s.alt)] for s in m.rally],
            "version": 2,
        },
        "version": 1,
    }


def render_plan(m: Mission) -> str:
    """The ``.plan`` text: sorted keys, 4-space indent, trailing newline, no NaN tokens."""
    return json.dumps(plan_document(m), indent=4, sort_keys=True, allow_nan=False) + "\n"
