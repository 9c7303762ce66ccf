"""Compare uploaded mission items with what the vehicle returns, item by item.

Tolerated, because real autopilots do it (fact sheet §3.10, §4.2, §4.4, gotchas 8 and 18):

* x/y within ±1 degE7 (truncating GCSs, float round trips) in global frames;
* ``_INT`` frames 5/6/11 equal to 0/3/10;
* ``current`` is ignored (the vehicle reports its own current item);
* a NaN param may come back as 0 (and NaN equals NaN);
* ArduPilot mission seq 0 is the vehicle's home, not what was sent: skipped;
* z equal after rounding to cm (ArduPilot stores cm) and float32 packing;
* on ArduPilot ``autocontinue`` is forced to 1: ignored;
* params equal within float32 precision (the wire carries float32);
* an empty mission (count 0, which means "clear") is verified by an ArduPilot vehicle that
  returns only its home at seq 0: ArduPilot always holds its home, so that is the cleared
  state (PX4 returns count 0).

Anything else (count, command, frame, a param, position, mission_type) is a mismatch naming
the item and the field.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from missionplan.link.item_rules import INT_FRAME_TO_PLAIN
from missionplan.missions.items import MISSION, MissionItem

__all__ = ["Mismatch", "compare_items", "format_mismatches"]

_GLOBAL_FRAMES = frozenset({0, 3, 5, 6, 10, 11})
_TYPE_NAMES = {0: "mission", 1: "fence", 2: "rally"}
_NAV_WAYPOINT = 16  # ArduPilot's home item at seq 0 (fact sheet §3.10)


@dataclass(frozen=True, slots=True)
class Mismatch:
    """One difference: ``seq`` (None for the count), field name, expected and actual."""

    mission_type: int
    seq: int | None
    field: str
    expected: Any
    actual: Any

    def __str__(self) -> str:
        kind = _TYPE_NAMES.get(self.mission_type, str(self.mission_type))
        where = f"{kind} item {self.seq}" if self.seq is not None else f"{kind} count"
        return f"{where} field {self.field}: expected {self.expected!r}, got {self.actual!r}"


def _f32_close(a: float, b: float) -> bool:
    return abs(a - b) <= 1e-6 * max(1.0, abs(a), abs(b))


def _param_ok(exp: float, act: float) -> bool:
    if math.isnan(exp):
        return math.isnan(act) or act == 0.0
    if math.isnan(act) or math.isinf(exp) or math.isinf(act):
        return exp == act
    return _f32_close(exp, act)


def _z_ok(exp: float, act: float) -> bool:
    if math.isnan(exp) or math.isnan(act):
        return math.isnan(exp) and math.isnan(act)
    return abs(exp - act) <= 0.005 + 1e-6 * max(1.0, abs(exp))


def _compare_one(e: MissionItem, a: MissionItem, firmware: str) -> list[Mismatch]:
    out: list[Mismatch] = []

    def bad(field: str, ev: Any, av: Any) -> None:
        out.append(Mismatch(e.mission_type, e.seq, field, ev, av))

    for name in ("seq", "command", "mission_type"):
        if getattr(e, name) != getattr(a, name):
            bad(name, getattr(e, name), getattr(a, name))
    ef = INT_FRAME_TO_PLAIN.get(e.frame, e.frame)
    af = INT_FRAME_TO_PLAIN.get(a.frame, a.frame)
    if ef != af:
        bad("frame", e.frame, a.frame)
    if firmware != "ardupilot" and e.autocontinue != a.autocontinue:
        bad("autocontinue", e.autocontinue, a.autocontinue)
    for name in ("param1", "param2", "param3", "param4"):
        if not _param_ok(getattr(e, name), getattr(a, name)):
            bad(name, getattr(e, name), getattr(a, name))
    tol = 1 if ef in _GLOBAL_FRAMES else 0
    for name in ("x", "y"):
        if abs(getattr(e, name) - getattr(a, name)) > tol:
            bad(name, getattr(e, name), getattr(a, name))
    if not _z_ok(e.z, a.z):
        bad("z", e.z, a.z)
    return out


def _only_home(actual: Sequence[MissionItem]) -> bool:
    """A cleared ArduPilot mission: exactly one item, seq 0, a NAV_WAYPOINT mission item."""
    return (
        len(actual) == 1
        and actual[0].seq == 0
        and actual[0].mission_type == MISSION
        and actual[0].command == _NAV_WAYPOINT
    )


def compare_items(
    expected: Sequence[MissionItem], actual: Sequence[MissionItem], firmware: str
) -> list[Mismatch]:
    """Every intolerable difference between ``expected`` (sent) and ``actual`` (downloaded).

    ``firmware`` is the vehicle's (``"ardupilot"`` enables the seq-0-home, cleared-mission
    and autocontinue tolerances). An empty list means verified.
    """
    mt = expected[0].mission_type if expected else (actual[0].mission_type if actual else MISSION)
    if not expected and firmware == "ardupilot" and _only_home(actual):
        return []  # cleared: ArduPilot keeps its home at seq 0
    if len(expected) != len(actual):
        return [Mismatch(mt, None, "count", len(expected), len(actual))]
    out: list[Mismatch] = []
    for e, a in zip(expected, actual, strict=True):
        if firmware == "ardupilot" and e.mission_type == MISSION and e.seq == 0:
            continue  # home: replaced by the vehicle's own home
        out.extend(_compare_one(e, a, firmware))
    return out


def format_mismatches(mismatches: Sequence[Mismatch], limit: int = 5) -> str:
    """A one-line summary of the first ``limit`` mismatches."""
    head = "; ".join(str(m) for m in mismatches[:limit])
    more = len(mismatches) - limit
    return head + (f"; and {more} more" if more > 0 else "")
