"""One MAVLink mission item as it goes on the wire (MISSION_ITEM_INT fields).

Shared by the exporters (``<id>.mission.json``), the link (uploader, mock vehicle,
verifier) and ``--save`` files of the mock, so all of them agree on one layout.
``x``/``y`` are degE7 integers for global frames; NaN params are written as JSON ``null``.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any

__all__ = ["MissionItem", "MISSION", "FENCE", "RALLY", "MISSION_TYPES"]

MISSION, FENCE, RALLY = 0, 1, 2
MISSION_TYPES: dict[str, int] = {"mission": MISSION, "fence": FENCE, "rally": RALLY}


def _json_float(v: float) -> float | None:
    return None if math.isnan(v) else v


@dataclass(frozen=True, slots=True)
class MissionItem:
    """MISSION_ITEM_INT without the target ids (which belong to the link, not the plan)."""

    seq: int
    frame: int
    command: int
    current: int
    autocontinue: int
    param1: float
    param2: float
    param3: float
    param4: float
    x: int
    y: int
    z: float
    mission_type: int = MISSION

    def to_json(self) -> dict[str, Any]:
        """A JSON-ready dict: NaN → ``None``; key order is the field order."""
        d = asdict(self)
        for k in ("param1", "param2", "param3", "param4", "z"):
            d[k] = _json_float(float(d[k]))
        return d

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> MissionItem:
        """Inverse of :meth:`to_json` (``None`` → NaN)."""

        def f(k: str) -> float:
            v = d.get(k)
            return math.nan if v is None else float(v)

        return cls(
            seq=int(d["seq"]),
            frame=int(d["frame"]),
            command=int(d["command"]),
            current=int(d["current"]),
            autocontinue=int(d["autocontinue"]),
            param1=f("param1"),
            param2=f("param2"),
            param3=f("param3"),
            param4=f("param4"),
            x=int(d["x"]),
            y=int(d["y"]),
            z=f("z"),
            mission_type=int(d.get("mission_type", MISSION)),
        )
