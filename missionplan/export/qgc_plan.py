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

The JSON layout is in :func:`plan_json` and the item/fence helpers, shared with the
download writer :mod:`missionplan.link.files`.

Decision: ``cruiseSpeed`` is the UAV's speed (rounded) for planes/VTOLs and QGC's default 15
otherwise; ``hoverSpeed`` is the speed for copters/rovers and QGC's default 5 otherwise. The
exact speed is in the DO_CHANGE_SPEED item either way.
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterable, Sequence
from typing import Any

from missionplan.missions import mavcmd as mc
from missionplan.missions.mission import Mission, MissionStep

__all__ = [
    "plan_document",
    "render_plan",
    "ALT_MODE_RELATIVE",
    "json_number",
    "simple_item_json",
    "fence_circle_json",
    "fence_polygon_json",
    "plan_json",
    "dump_plan",
]

#: QGC AltMode "Relative" (frame 3), fact sheet §1.2.
ALT_MODE_RELATIVE = 1


def json_number(v: float) -> float | int | None:
    """A JSON number as QGC writes it: NaN/Inf → null (as Qt does), integral without ``.0``."""
    v = float(v)
    if not math.isfinite(v):
        return None
    if v.is_integer() and abs(v) < 2**53:
        return int(v)
    return v


def simple_item_json(
    *,
    command: int,
    frame: int,
    autocontinue: bool,
    params: Sequence[float],
    jump_id: int,
    altitude: float | None = None,
    altitude_mode: int = ALT_MODE_RELATIVE,
) -> dict[str, Any]:
    """One ``SimpleItem``: 7 ``params`` (p1-p4, lat, lon, alt), ``doJumpId`` from 1.

    With ``altitude`` the three altitude keys are added together (fact sheet §1.2); leave it
    ``None`` for commands without an altitude (DO_CHANGE_SPEED, RTL).
    """
    item: dict[str, Any] = {
        "autoContinue": bool(autocontinue),
        "command": int(command),
        "doJumpId": jump_id,
        "frame": int(frame),
        "params": [json_number(v) for v in params],
        "type": "SimpleItem",
    }
    if altitude is not None:
        item["AMSLAltAboveTerrain"] = None
        item["Altitude"] = json_number(altitude)
        item["AltitudeMode"] = altitude_mode
    return item


def fence_circle_json(lat: float, lon: float, radius: float, inclusion: bool) -> dict[str, Any]:
    """A ``geoFence`` circle (version 1, centre ``[lat, lon]``)."""
    return {
        "circle": {"center": [json_number(lat), json_number(lon)], "radius": json_number(radius)},
        "inclusion": bool(inclusion),
        "version": 1,
    }


def fence_polygon_json(vertices: Iterable[tuple[float, float]], inclusion: bool) -> dict[str, Any]:
    """A ``geoFence`` polygon (version 1, vertices ``[lat, lon]``)."""
    return {
        "inclusion": bool(inclusion),
        "polygon": [[json_number(a), json_number(b)] for a, b in vertices],
        "version": 1,
    }


def plan_json(
    *,
    items: Sequence[dict[str, Any]],
    planned_home: Sequence[float],
    firmware_type: int,
    vehicle_type: int,
    cruise_speed: int,
    hover_speed: int,
    altitude_mode: int,
    circles: Sequence[dict[str, Any]] = (),
    polygons: Sequence[dict[str, Any]] = (),
    rally_points: Sequence[Sequence[float]] = (),
) -> dict[str, Any]:
    """The whole ``.plan`` object around prepared items: the layout every plan shares.

    Used by :func:`plan_document` (planned missions) and by
    :mod:`missionplan.link.files` (lists downloaded from a vehicle), so both write the same
    file structure (fact sheet §1): ``geoFence`` and ``rallyPoints`` version 2 always
    present, ``plannedHomePosition`` ``[lat, lon, alt]``.
    """
    return {
        "fileType": "Plan",
        "geoFence": {"circles": list(circles), "polygons": list(polygons), "version": 2},
        "groundStation": "QGroundControl",
        "mission": {
            "cruiseSpeed": cruise_speed,
            "firmwareType": firmware_type,
            "globalPlanAltitudeMode": altitude_mode,
            "hoverSpeed": hover_speed,
            "items": list(items),
            "plannedHomePosition": [json_number(v) for v in planned_home],
            "vehicleType": vehicle_type,
            "version": 2,
        },
        "rallyPoints": {
            "points": [[json_number(v) for v in p] for p in rally_points],
            "version": 2,
        },
        "version": 1,
    }


def dump_plan(doc: dict[str, Any]) -> str:
    """``.plan`` text as QGC writes it: sorted keys, 4-space indent, trailing newline."""
    return json.dumps(doc, indent=4, sort_keys=True, allow_nan=False) + "\n"


def _simple_item(step: MissionStep, jump_id: int) -> dict[str, Any]:
    positional = step.frame != mc.FRAME_MISSION
    xyz = (step.lat, step.lon, step.alt) if positional else (0.0, 0.0, 0.0)
    return simple_item_json(
        command=step.command,
        frame=step.frame,
        autocontinue=bool(step.autocontinue),
        params=(*step.params, *xyz),
        jump_id=jump_id,
        altitude=step.alt if step.has_altitude else None,
    )


def plan_document(m: Mission) -> dict[str, Any]:
    """The ``.plan`` JSON object of one mission."""
    fixed_wing = m.vehicle_type in ("plane", "vtol")
    speed = int(round(m.speed))
    return plan_json(
        items=[_simple_item(s, k) for k, s in enumerate(m.steps, start=1)],
        planned_home=m.home,
        firmware_type=mc.AUTOPILOT[m.firmware],
        vehicle_type=mc.MAV_TYPE[m.vehicle_type],
        cruise_speed=speed if fixed_wing else 15,
        hover_speed=5 if fixed_wing else speed,
        altitude_mode=ALT_MODE_RELATIVE,
        circles=[
            fence_circle_json(s.lat, s.lon, s.param1, inclusion=False)
            for s in m.fence
            if s.command == mc.NAV_FENCE_CIRCLE_EXCLUSION
        ],
        rally_points=[(s.lat, s.lon, s.alt) for s in m.rally],
    )


def render_plan(m: Mission) -> str:
    """The ``.plan`` text: sorted keys, 4-space indent, trailing newline, no NaN tokens."""
    return dump_plan(plan_document(m))
