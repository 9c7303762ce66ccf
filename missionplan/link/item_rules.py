"""What a mock autopilot accepts and how it stores mission items, per firmware.

Pure functions over :class:`~missionplan.missions.items.MissionItem`. The rules follow the
fact sheet (``mavlink-mission-formats.md``): §3.2 (MAV_MISSION_RESULT), §4.1 (frames),
§4.2 (ArduPilot storage rounding), §4.3 (ArduPilot NaN rules), §3.10 (home at seq 0).

Decisions where the sheet is silent:

* PX4 accepts NaN in param1-4 (it uses NaN as "default"), but rejects ±Inf in any param and
  NaN/Inf in z of a positional item (INVALID_PARAM7).
* Both firmwares range-check lat/lon of positional items in global frames
  (INVALID_PARAM5_X / INVALID_PARAM6_Y), as ArduPilot does.
* ArduPilot storage keeps non-location frames as sent (real ArduPilot returns frame 0 for
  them; we do not imitate that so the verifier needs no extra tolerance).
"""

from __future__ import annotations

import math
from dataclasses import replace
from enum import IntEnum
from typing import Literal

from missionplan.missions.items import FENCE, MISSION, RALLY, MissionItem

__all__ = [
    "Result",
    "Firmware",
    "FIRMWARES",
    "POSITIONAL_COMMANDS",
    "KNOWN_COMMANDS",
    "FENCE_COMMANDS",
    "RALLY_COMMANDS",
    "check_item",
    "stored_item",
    "home_item",
    "INT_FRAME_TO_PLAIN",
]

Firmware = Literal["ardupilot", "px4"]
FIRMWARES: tuple[str, ...] = ("ardupilot", "px4")


class Result(IntEnum):
    """MAV_MISSION_RESULT (common.xml), the ``type`` of MISSION_ACK."""

    ACCEPTED = 0
    ERROR = 1
    UNSUPPORTED_FRAME = 2
    UNSUPPORTED = 3
    NO_SPACE = 4
    INVALID = 5
    INVALID_PARAM1 = 6
    INVALID_PARAM2 = 7
    INVALID_PARAM3 = 8
    INVALID_PARAM4 = 9
    INVALID_PARAM5_X = 10
    INVALID_PARAM6_Y = 11
    INVALID_PARAM7 = 12
    INVALID_SEQUENCE = 13
    DENIED = 14
    OPERATION_CANCELLED = 15


FENCE_COMMANDS = frozenset({5000, 5001, 5002, 5003, 5004})
RALLY_COMMANDS = frozenset({5100})
# Commands whose x/y/z are a position (MAV_CMD docs in common.xml).
POSITIONAL_COMMANDS = frozenset(
    {16, 17, 18, 19, 21, 22, 31, 82, 84, 85, 179, 189, 195, 201} | FENCE_COMMANDS | RALLY_COMMANDS
)
# Non-positional commands a waypoint mission may carry.
_OTHER_COMMANDS = frozenset(
    {20, 30, 93, 112, 113, 114, 115, 177, 178, 181, 183, 197, 203, 206, 2000, 2001, 2500, 2501}
)
KNOWN_COMMANDS = POSITIONAL_COMMANDS | _OTHER_COMMANDS

INT_FRAME_TO_PLAIN: dict[int, int] = {5: 0, 6: 3, 11: 10}
_GLOBAL_FRAMES = frozenset({0, 3, 5, 6, 10, 11})
_AP_LOCATION_FRAMES = frozenset({0, 2, 3, 5, 6, 10, 11})
_PX4_POSITION_FRAMES = frozenset({0, 3, 5, 6})
# §4.3: where ArduPilot allows NaN (param index 1-4 per command).
_AP_NAN_OK: dict[int, frozenset[int]] = {
    16: frozenset({4}),
    21: frozenset({4}),
    22: frozenset({4}),
    84: frozenset({4}),
    85: frozenset({3, 4}),
}
_PARAM_RESULT = (
    Result.INVALID_PARAM1,
    Result.INVALID_PARAM2,
    Result.INVALID_PARAM3,
    Result.INVALID_PARAM4,
)
_ALT_MAX_M = 83_000.0


def _check_command(item: MissionItem, firmware: str, mission_type: int) -> Result:
    cmd = item.command
    if cmd == 0:
        return Result.INVALID if firmware == "ardupilot" else Result.UNSUPPORTED
    if mission_type == FENCE:
        return Result.ACCEPTED if cmd in FENCE_COMMANDS else Result.UNSUPPORTED
    if mission_type == RALLY:
        return Result.ACCEPTED if cmd in RALLY_COMMANDS else Result.UNSUPPORTED
    if cmd in FENCE_COMMANDS or cmd in RALLY_COMMANDS:
        # PX4: "fence/rally command inside a mission" is ERROR; ArduPilot's mission
        # library does not know them at all.
        return Result.ERROR if firmware == "px4" else Result.UNSUPPORTED
    return Result.ACCEPTED if cmd in KNOWN_COMMANDS else Result.UNSUPPORTED


def _check_frame(item: MissionItem, firmware: str, mission_type: int) -> Result:
    positional = item.command in POSITIONAL_COMMANDS
    if firmware == "ardupilot":
        if mission_type == FENCE:
            ok = item.frame in _GLOBAL_FRAMES
        elif mission_type == RALLY:
            ok = item.frame in (3, 6)
        else:
            ok = (not positional) or item.frame in _AP_LOCATION_FRAMES
        return Result.ACCEPTED if ok else Result.UNSUPPORTED_FRAME
    if positional:
        return Result.ACCEPTED if item.frame in _PX4_POSITION_FRAMES else Result.UNSUPPORTED_FRAME
    # §4.1: PX4 non-positional commands need frame 2, else they fall through to UNSUPPORTED.
    return Result.ACCEPTED if item.frame == 2 else Result.UNSUPPORTED


def _check_values(item: MissionItem, firmware: str) -> Result:
    params = (item.param1, item.param2, item.param3, item.param4)
    nan_ok = _AP_NAN_OK.get(item.command, frozenset()) if firmware == "ardupilot" else None
    for i, p in enumerate(params, start=1):
        if math.isinf(p) or (math.isnan(p) and nan_ok is not None and i not in nan_ok):
            return _PARAM_RESULT[i - 1]
    positional = item.command in POSITIONAL_COMMANDS
    if not math.isfinite(item.z) and (firmware == "ardupilot" or positional):
        return Result.INVALID_PARAM7
    if positional and item.frame != 2:
        if abs(item.x) > 900_000_000:
            return Result.INVALID_PARAM5_X
        if abs(item.y) > 1_800_000_000:
            return Result.INVALID_PARAM6_Y
    if firmware == "ardupilot" and abs(item.z) >= _ALT_MAX_M:
        return Result.INVALID_PARAM7
    return Result.ACCEPTED


def check_item(item: MissionItem, firmware: str, mission_type: int = MISSION) -> Result:
    """The MAV_MISSION_RESULT a vehicle of ``firmware`` answers to ``item``.

    ``Result.ACCEPTED`` when the item would be stored. Order of checks: command (UNSUPPORTED /
    INVALID / ERROR), frame (UNSUPPORTED_FRAME), then values (INVALID_PARAMn), which is the
    order ArduPilot's ``mavlink_int_to_mission_cmd`` + ``sanity_check_params`` apply.
    """
    for check in (_check_command, _check_frame):
        res = check(item, firmware, mission_type)
        if res != Result.ACCEPTED:
            return res
    return _check_values(item, firmware)


def _nan0(v: float) -> float:
    return 0.0 if math.isnan(v) else v


def stored_item(item: MissionItem, firmware: str) -> MissionItem:
    """The item as the vehicle will return it on download (fact sheet §3.10, §4.2).

    ArduPilot: ``_INT`` frames become 0/3/10, z is rounded to cm, autocontinue is forced to
    1, NaN params come back as 0 and ``current`` as 0. PX4: unchanged except ``current`` 0.
    """
    if firmware != "ardupilot":
        return replace(item, current=0)
    return replace(
        item,
        frame=INT_FRAME_TO_PLAIN.get(item.frame, item.frame),
        z=round(item.z * 100.0) / 100.0 if math.isfinite(item.z) else item.z,
        autocontinue=1,
        current=0,
        param1=_nan0(item.param1),
        param2=_nan0(item.param2),
        param3=_nan0(item.param3),
        param4=_nan0(item.param4),
    )


def home_item(lat_e7: int, lon_e7: int, alt_m: float) -> MissionItem:
    """ArduPilot's seq 0 as downloaded: NAV_WAYPOINT in frame 0 at the current home."""
    return MissionItem(
        seq=0,
        frame=0,
        command=16,
        current=0,
        autocontinue=1,
        param1=0.0,
        param2=0.0,
        param3=0.0,
        param4=0.0,
        x=int(lat_e7),
        y=int(lon_e7),
        z=float(alt_m),
        mission_type=MISSION,
    )
