"""Write a downloaded item list as ``.json``, ``.waypoints`` (WPL 110) or ``.plan``.

* ``.json``: the ``<id>.mission.json`` layout (format ``missionplan.mission`` version 1) with
  the downloaded type filled in and the other two lists empty, so ``missionplan upload`` can
  send it back. ``home`` comes from ArduPilot's seq 0; for PX4 it is ``null`` (decision: we
  do not ask for HOME_POSITION).
* ``.waypoints``: reuses :func:`missionplan.export.waypoints.wpl_line` (tabs, 12 fields,
  LF, 8 decimals, no ``nan``). Line 0 is home: ArduPilot's seq 0, or for PX4 (no home item)
  an all-zero home line, as Mission Planner writes when home is unknown. Mission only.
* ``.plan``: the exporter's :mod:`missionplan.export.qgc_plan` builds from planned
  ``Mission`` objects, not from MissionItems, so a small writer lives here (report: merge
  later). It follows fact sheet §1 / gotchas 1-5: both ``geoFence`` and ``rallyPoints``
  version 2, SimpleItems with 7 params, JSON-bool ``autoContinue``, ``doJumpId`` from 1 and
  DO_JUMP targets converted to them, altitude keys for frames 0/3/10, NaN → ``null``,
  ``_INT`` frames written as 0/3/10. Fence polygons are rebuilt from consecutive vertices.
"""

from __future__ import annotations

import json
import math
import os
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from missionplan.errors import ExportError
from missionplan.link.item_rules import INT_FRAME_TO_PLAIN, POSITIONAL_COMMANDS
from missionplan.missions.items import FENCE, MISSION, RALLY, MissionItem

__all__ = ["write_download", "render_download_json", "render_download_wpl", "render_download_plan"]

_TYPE_KEYS = {MISSION: "mission", FENCE: "fence", RALLY: "rally"}
_AUTOPILOT = {"ardupilot": 3, "px4": 12}
_ALT_MODE = {0: 2, 3: 1, 10: 4}  # frame → QGC AltitudeMode (§1.2)


def _home(items: Sequence[MissionItem], firmware: str, mission_type: int) -> MissionItem | None:
    if firmware == "ardupilot" and mission_type == MISSION and items:
        return items[0]
    return None


def render_download_json(
    items: Sequence[MissionItem], *, sysid: int, firmware: str, mission_type: int
) -> str:
    """The ``.mission.json``-like text of a download."""
    home = _home(items, firmware, mission_type)
    doc: dict[str, Any] = {
        "format": "missionplan.mission",
        "version": 1,
        "uav": f"sysid-{sysid}",
        "sysid": sysid,
        "firmware": firmware,
        "home": None
        if home is None
        else {"lat": home.x / 1e7, "lon": home.y / 1e7, "alt": home.z},
        "mission": [],
        "fence": [],
        "rally": [],
    }
    doc[_TYPE_KEYS[mission_type]] = [it.to_json() for it in items]
    return json.dumps(doc, indent=2, allow_nan=False) + "\n"


def render_download_wpl(items: Sequence[MissionItem], *, firmware: str, mission_type: int) -> str:
    """QGC WPL 110 text; line 0 is home."""
    from missionplan.export.waypoints import HEADER, wpl_line

    if mission_type != MISSION:
        raise ExportError(".waypoints holds missions only; use .json or .plan for fence/rally")
    home = _home(items, firmware, mission_type)
    rest = list(items[1:]) if home is not None else list(items)
    if home is None:
        home = MissionItem(0, 0, 16, 1, 1, 0.0, 0.0, 0.0, 0.0, 0, 0, 0.0)
    lines = [HEADER, wpl_line(home, 0, 1)]
    lines += [wpl_line(it, k, 0) for k, it in enumerate(rest, start=1)]
    return "\n".join(lines) + "\n"


def _num(v: float) -> float | int | None:
    v = float(v)
    if not math.isfinite(v):
        return None
    return int(v) if v.is_integer() and abs(v) < 2**53 else v


def _simple_item(it: MissionItem, jump_id: int, jump_ids: dict[int, int]) -> dict[str, Any]:
    frame = INT_FRAME_TO_PLAIN.get(it.frame, it.frame)
    p1 = it.param1
    if it.command == 177:  # DO_JUMP: seq → doJumpId (gotcha 7)
        p1 = float(jump_ids.get(int(p1), int(p1)))
    global_xy = frame in (0, 3, 10)
    x, y = (it.x / 1e7, it.y / 1e7) if global_xy else (float(it.x), float(it.y))
    d: dict[str, Any] = {
        "autoContinue": bool(it.autocontinue),
        "command": it.command,
        "doJumpId": jump_id,
        "frame": frame,
        "params": [
            _num(p1),
            _num(it.param2),
            _num(it.param3),
            _num(it.param4),
            _num(x),
            _num(y),
            _num(it.z),
        ],
        "type": "SimpleItem",
    }
    if it.command in POSITIONAL_COMMANDS and frame in _ALT_MODE:
        d |= {
            "AMSLAltAboveTerrain": None,
            "Altitude": _num(it.z),
            "AltitudeMode": _ALT_MODE[frame],
        }
    return d


def _fence(items: Sequence[MissionItem]) -> dict[str, Any]:
    polygons: list[dict[str, Any]] = []
    circles: list[dict[str, Any]] = []
    i = 0
    while i < len(items):
        it = items[i]
        if it.command in (5001, 5002):
            n = max(int(it.param1), 1)
            verts = items[i : i + n]
            polygons.append(
                {
                    "inclusion": it.command == 5001,
                    "polygon": [[v.x / 1e7, v.y / 1e7] for v in verts],
                    "version": 1,
                }
            )
            i += n
            continue
        if it.command in (5003, 5004):
            circles.append(
                {
                    "circle": {"center": [it.x / 1e7, it.y / 1e7], "radius": _num(it.param1)},
                    "inclusion": it.command == 5003,
                    "version": 1,
                }
            )
        i += 1
    return {"circles": circles, "polygons": polygons, "version": 2}


def render_download_plan(items: Sequence[MissionItem], *, firmware: str, mission_type: int) -> str:
    """A QGC ``.plan`` holding the downloaded list (the other sections empty)."""
    home = _home(items, firmware, mission_type)
    mission_items = list(items[1:]) if home is not None else list(items)
    planned_home = [home.x / 1e7, home.y / 1e7, _num(home.z)] if home is not None else [0, 0, 0]
    mission: list[dict[str, Any]] = []
    fence: dict[str, Any] = {"circles": [], "polygons": [], "version": 2}
    rally: dict[str, Any] = {"points": [], "version": 2}
    if mission_type == MISSION:
        jump_ids = {it.seq: k + 1 for k, it in enumerate(mission_items)}
        mission = [_simple_item(it, k + 1, jump_ids) for k, it in enumerate(mission_items)]
    elif mission_type == FENCE:
        fence = _fence(items)
    else:
        rally["points"] = [[it.x / 1e7, it.y / 1e7, _num(it.z)] for it in items]
    doc = {
        "fileType": "Plan",
        "geoFence": fence,
        "groundStation": "QGroundControl",
        "mission": {
            "cruiseSpeed": 15,
            "firmwareType": _AUTOPILOT.get(firmware, 0),
            "globalPlanAltitudeMode": 0,
            "hoverSpeed": 5,
            "items": mission,
            "plannedHomePosition": planned_home,
            "vehicleType": 2,
            "version": 2,
        },
        "rallyPoints": rally,
        "version": 1,
    }
    return json.dumps(doc, indent=4, sort_keys=True, allow_nan=False) + "\n"


def write_download(
    path: str | Path, items: Sequence[MissionItem], *, sysid: int, firmware: str, mission_type: int
) -> Path:
    """Write ``items`` to ``path`` in the format its extension names, atomically."""
    p = Path(path)
    ext = p.suffix.lower()
    if ext == ".json":
        text = render_download_json(
            items, sysid=sysid, firmware=firmware, mission_type=mission_type
        )
    elif ext in (".waypoints", ".txt"):
        text = render_download_wpl(items, firmware=firmware, mission_type=mission_type)
    elif ext == ".plan":
        text = render_download_plan(items, firmware=firmware, mission_type=mission_type)
    else:
        raise ExportError(f"unknown output extension {ext!r}; use .json, .waypoints or .plan")
    tmp = p.with_name(f".{p.name}.tmp{os.getpid()}")
    tmp.write_text(text, newline="\n")
    os.replace(tmp, p)
    return p
