"""Write downloaded item lists as ``.json``, ``.waypoints`` (WPL 110) or ``.plan``.

* ``.json``: the ``<id>.mission.json`` layout (format ``missionplan.mission`` version 1) with
  the downloaded type filled in and the other two lists empty, so ``missionplan upload`` can
  send it back. ``home`` is the vehicle's: ArduPilot's mission seq 0, else the
  HOME_POSITION the vehicle reported (``home=``); ``null`` when neither is known (decision:
  no guessing in a file meant for re-upload).
* ``.waypoints``: reuses :func:`missionplan.export.waypoints.wpl_line` (tabs, 12 fields,
  LF, 8 decimals, no ``nan``). Line 0 is home (:func:`plan_home`). Mission only.
* ``.plan``: QGC's plan holds the mission, the geofence and the rally points, so the
  ``download`` command fetches all three for a ``.plan`` and this writes them through
  :func:`missionplan.export.qgc_plan.plan_json` and its item/fence helpers (the exporter's
  layout, fact sheet §1 / gotchas 1-5): ``geoFence``/``rallyPoints`` version 2, SimpleItems
  with 7 params, JSON-bool ``autoContinue``, ``doJumpId`` from 1 with DO_JUMP targets
  converted to them (gotcha 7), altitude keys for positional items in frames 0/3/10, NaN/Inf
  → ``null``, ``_INT`` frames written as 0/3/10. Fence polygons are rebuilt from consecutive
  vertices (``param1`` = vertex count), circles from 5003/5004; a return point (5000) has no
  place in a QGC geoFence and is left out. ``globalPlanAltitudeMode`` is 0 (mixed: each item
  carries its own), ``vehicleType`` the heartbeat's MAV_TYPE, speeds QGC's defaults.

Home (:func:`plan_home`), for ``.plan``'s ``plannedHomePosition`` and WPL line 0: ArduPilot's
seq 0; else the reported HOME_POSITION; else (the vehicle did not answer) the first
positional item in a global frame, with altitude 0 unless that item is in frame 0 (AMSL),
since a relative altitude is not a home altitude; else ``[0, 0, 0]`` as Mission Planner
writes an unknown home.
"""

from __future__ import annotations

import json
import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from missionplan.errors import ExportError
from missionplan.export.qgc_plan import (
    dump_plan,
    fence_circle_json,
    fence_polygon_json,
    plan_json,
    simple_item_json,
)
from missionplan.link.item_rules import INT_FRAME_TO_PLAIN, POSITIONAL_COMMANDS
from missionplan.missions.items import FENCE, MISSION, RALLY, MissionItem

__all__ = [
    "write_download",
    "download_format",
    "render_download_json",
    "render_download_wpl",
    "render_download_plan",
    "vehicle_home",
    "plan_home",
    "Home",
]

_TYPE_KEYS = {MISSION: "mission", FENCE: "fence", RALLY: "rally"}
_AUTOPILOT = {"ardupilot": 3, "px4": 12}
_ALT_MODE = {0: 2, 3: 1, 10: 4}  # frame → QGC AltitudeMode (§1.2)
_GLOBAL = frozenset({0, 3, 10})
_FORMATS = {".json": "json", ".waypoints": "wpl", ".txt": "wpl", ".plan": "plan"}

Home = tuple[int, int, float]  # (lat degE7, lon degE7, alt m AMSL)


def download_format(path: str | Path, mission_type: int = MISSION) -> str:
    """``"json"``, ``"wpl"`` or ``"plan"`` for ``path``'s extension; checked before any I/O.

    Raises :class:`ExportError` for another extension, or a ``.waypoints`` of fence/rally.
    """
    ext = Path(path).suffix.lower()
    fmt = _FORMATS.get(ext)
    if fmt is None:
        raise ExportError(f"unknown output extension {ext!r}; use .json, .waypoints or .plan")
    if fmt == "wpl" and mission_type != MISSION:
        raise ExportError(".waypoints holds missions only; use .json or .plan for fence/rally")
    return fmt


def _ap_home(items: Sequence[MissionItem], firmware: str) -> MissionItem | None:
    if firmware == "ardupilot" and items and items[0].seq == 0:
        return items[0]
    return None


def _body(items: Sequence[MissionItem], firmware: str) -> list[MissionItem]:
    """The mission without ArduPilot's home item."""
    return list(items[1:]) if _ap_home(items, firmware) is not None else list(items)


def vehicle_home(
    mission: Sequence[MissionItem], firmware: str, reported: Home | None
) -> Home | None:
    """The home the vehicle itself holds: ArduPilot's seq 0, else HOME_POSITION, else None."""
    h = _ap_home(mission, firmware)
    if h is not None:
        return (h.x, h.y, h.z)
    return reported


def plan_home(mission: Sequence[MissionItem], firmware: str, reported: Home | None) -> Home:
    """Home for a ``.plan``/WPL: the vehicle's, else the first positional item, else zeros."""
    known = vehicle_home(mission, firmware, reported)
    if known is not None:
        return known
    for it in _body(mission, firmware):
        frame = INT_FRAME_TO_PLAIN.get(it.frame, it.frame)
        if it.command in POSITIONAL_COMMANDS and frame in _GLOBAL and (it.x or it.y):
            return (it.x, it.y, it.z if frame == 0 else 0.0)
    return (0, 0, 0.0)


def render_download_json(
    items: Sequence[MissionItem],
    *,
    sysid: int,
    firmware: str,
    mission_type: int,
    home: Home | None = None,
) -> str:
    """The ``.mission.json``-like text of a download (``home``: reported HOME_POSITION)."""
    h = vehicle_home(items if mission_type == MISSION else (), firmware, home)
    doc: dict[str, Any] = {
        "format": "missionplan.mission",
        "version": 1,
        "uav": f"sysid-{sysid}",
        "sysid": sysid,
        "firmware": firmware,
        "home": None if h is None else {"lat": h[0] / 1e7, "lon": h[1] / 1e7, "alt": h[2]},
        "mission": [],
        "fence": [],
        "rally": [],
    }
    doc[_TYPE_KEYS[mission_type]] = [it.to_json() for it in items]
    return json.dumps(doc, indent=2, allow_nan=False) + "\n"


def render_download_wpl(
    items: Sequence[MissionItem], *, firmware: str, mission_type: int, home: Home | None = None
) -> str:
    """QGC WPL 110 text; line 0 is home (:func:`plan_home`)."""
    from missionplan.export.waypoints import HEADER, wpl_line

    download_format("x.waypoints", mission_type)
    lat, lon, alt = plan_home(items, firmware, home)
    home_line = MissionItem(0, 0, 16, 1, 1, 0.0, 0.0, 0.0, 0.0, lat, lon, alt)
    lines = [HEADER, wpl_line(home_line, 0, 1)]
    lines += [wpl_line(it, k, 0) for k, it in enumerate(_body(items, firmware), start=1)]
    return "\n".join(lines) + "\n"


def _simple_item(it: MissionItem, jump_id: int, jump_ids: dict[int, int]) -> dict[str, Any]:
    frame = INT_FRAME_TO_PLAIN.get(it.frame, it.frame)
    p1 = it.param1
    if it.command == 177:  # DO_JUMP: seq → doJumpId (gotcha 7)
        p1 = float(jump_ids.get(int(p1), int(p1)))
    x, y = (it.x / 1e7, it.y / 1e7) if frame in _GLOBAL else (float(it.x), float(it.y))
    altitude = it.z if it.command in POSITIONAL_COMMANDS and frame in _ALT_MODE else None
    return simple_item_json(
        command=it.command,
        frame=frame,
        autocontinue=bool(it.autocontinue),
        params=(p1, it.param2, it.param3, it.param4, x, y, it.z),
        jump_id=jump_id,
        altitude=altitude,
        altitude_mode=_ALT_MODE.get(frame, 1),
    )


def _fence(items: Sequence[MissionItem]) -> tuple[list[dict[str, Any]], list[dict[str, Any]]]:
    """(circles, polygons) of a fence list, as ``geoFence`` entries."""
    polygons: list[dict[str, Any]] = []
    circles: list[dict[str, Any]] = []
    i = 0
    while i < len(items):
        it = items[i]
        if it.command in (5001, 5002):
            n = max(int(it.param1), 1)
            verts = items[i : i + n]
            polygons.append(
                fence_polygon_json(
                    [(v.x / 1e7, v.y / 1e7) for v in verts], inclusion=it.command == 5001
                )
            )
            i += n
            continue
        if it.command in (5003, 5004):
            circles.append(
                fence_circle_json(it.x / 1e7, it.y / 1e7, it.param1, inclusion=it.command == 5003)
            )
        i += 1
    return circles, polygons


def render_download_plan(
    lists: Mapping[int, Sequence[MissionItem]],
    *,
    firmware: str,
    home: Home | None = None,
    vehicle_type: int = 2,
) -> str:
    """A QGC ``.plan`` of the downloaded ``lists`` (mission type → items; missing = empty)."""
    mission = tuple(lists.get(MISSION, ()))
    body = _body(mission, firmware)
    jump_ids = {it.seq: k for k, it in enumerate(body, start=1)}
    circles, polygons = _fence(tuple(lists.get(FENCE, ())))
    lat, lon, alt = plan_home(mission, firmware, home)
    doc = plan_json(
        items=[_simple_item(it, k, jump_ids) for k, it in enumerate(body, start=1)],
        planned_home=(lat / 1e7, lon / 1e7, alt),
        firmware_type=_AUTOPILOT.get(firmware, 0),
        vehicle_type=vehicle_type,
        cruise_speed=15,
        hover_speed=5,
        altitude_mode=0,
        circles=circles,
        polygons=polygons,
        rally_points=[(it.x / 1e7, it.y / 1e7, it.z) for it in lists.get(RALLY, ())],
    )
    return dump_plan(doc)


def write_download(
    path: str | Path,
    lists: Mapping[int, Sequence[MissionItem]],
    *,
    sysid: int,
    firmware: str,
    mission_type: int,
    home: Home | None = None,
    vehicle_type: int = 2,
) -> Path:
    """Write the downloaded ``lists`` to ``path`` in the format its extension names, atomically.

    ``.json`` and ``.waypoints`` hold ``lists[mission_type]``; ``.plan`` holds every list
    given. ``home`` is the vehicle's reported HOME_POSITION, if any.
    """
    p = Path(path)
    fmt = download_format(p, mission_type)
    items = tuple(lists.get(mission_type, ()))
    if fmt == "json":
        text = render_download_json(
            items, sysid=sysid, firmware=firmware, mission_type=mission_type, home=home
        )
    elif fmt == "wpl":
        text = render_download_wpl(items, firmware=firmware, mission_type=mission_type, home=home)
    else:
        text = render_download_plan(lists, firmware=firmware, home=home, vehicle_type=vehicle_type)
    tmp = p.with_name(f".{p.name}.tmp{os.getpid()}")
    tmp.write_text(text, newline="\n")
    os.replace(tmp, p)
    return p
