"""Abstract mission → the MISSION_ITEM_INT lists a firmware expects (fact sheet §1.7, §3.10).

- **ArduPilot**: seq 0 is a home placeholder (command 16, frame 0, home lat/lon, z = home
  AMSL); the first real item is seq 1, so the count is n + 1. **PX4**: no home item; the
  first real item is seq 0.
- A mission with no steps is an empty list on both (QGC sends a home-only plan as count 0,
  and count 0 means "clear").
- ``x``/``y`` = ``round(deg * 1e7)`` for global frames (fact sheet Gotcha 8: round, don't
  truncate), 0 for frame 2. ``current`` is 1 on seq 0 only, in every list.
- Fence (mission_type 1) and rally (mission_type 2) items have autocontinue 0, as QGC sends
  them; fence items are frame 0 (ArduPilot rejects frame 2 fences, Gotcha 9).
- NaN is only passed where :data:`missionplan.missions.mavcmd.NAN_ALLOWED` allows it;
  anything else raises :class:`~missionplan.errors.ExportError` rather than send a value the
  autopilot would refuse mid-upload.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from missionplan.errors import ExportError
from missionplan.missions import mavcmd as mc
from missionplan.missions.items import FENCE, MISSION, RALLY, MissionItem
from missionplan.missions.mission import Mission, MissionStep

__all__ = ["mission_items", "fence_items", "rally_items", "home_item", "degE7"]


def degE7(deg: float) -> int:
    """Degrees → int32 degE7, rounded to nearest (not truncated)."""
    return int(round(deg * 1e7))


def home_item(m: Mission) -> MissionItem:
    """ArduPilot's seq-0 home placeholder: command 16, frame 0, z = home AMSL, current 1."""
    lat, lon, alt = m.home
    return MissionItem(
        0, mc.FRAME_GLOBAL, mc.NAV_WAYPOINT, 1, 1, 0.0, 0.0, 0.0, 0.0, degE7(lat), degE7(lon), alt
    )


def _check_params(m: Mission, step: MissionStep) -> None:
    for i, v in enumerate(step.params, start=1):
        if math.isinf(v) or (math.isnan(v) and (step.command, i) not in mc.NAN_ALLOWED):
            raise ExportError(
                f"UAV {m.uav_id}: command {step.command} has param{i} = {v}, "
                "which the autopilot would reject"
            )
    if not all(math.isfinite(v) for v in (step.lat, step.lon, step.alt)):
        raise ExportError(f"UAV {m.uav_id}: command {step.command} has a non-finite position")


def _items(
    m: Mission, steps: Sequence[MissionStep], first_seq: int, mission_type: int
) -> list[MissionItem]:
    out: list[MissionItem] = []
    for k, s in enumerate(steps):
        _check_params(m, s)
        seq = first_seq + k
        positional = s.frame != mc.FRAME_MISSION
        out.append(
            MissionItem(
                seq=seq,
                frame=s.frame,
                command=s.command,
                current=1 if seq == 0 else 0,
                autocontinue=1 if s.autocontinue else 0,
                param1=float(s.param1),
                param2=float(s.param2),
                param3=float(s.param3),
                param4=float(s.param4),
                x=degE7(s.lat) if positional else 0,
                y=degE7(s.lon) if positional else 0,
                z=float(s.alt) if positional else 0.0,
                mission_type=mission_type,
            )
        )
    return out


def mission_items(m: Mission) -> list[MissionItem]:
    """The mission list (mission_type 0) laid out for ``m.firmware``."""
    if not m.steps:
        return []
    if m.firmware == "ardupilot":
        return [home_item(m), *_items(m, m.steps, 1, MISSION)]
    return _items(m, m.steps, 0, MISSION)


def fence_items(m: Mission) -> list[MissionItem]:
    """The fence list (mission_type 1): frame 0, autocontinue 0, seq from 0."""
    return _items(m, m.fence, 0, FENCE)


def rally_items(m: Mission) -> list[MissionItem]:
    """The rally list (mission_type 2): seq from 0."""
    return _items(m, m.rally, 0, RALLY)
