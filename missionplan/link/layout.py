"""Convert a mission between the ArduPilot and PX4 wire layouts (fact sheet §1.7, §3.10).

ArduPilot missions carry home as seq 0 (a placeholder the vehicle overwrites) and count it;
PX4 missions start with the first real item at seq 0. DO_JUMP (177) ``param1`` is a seq and
moves with the renumbering (gotcha 6/7). Fence and rally lists are the same on both.
"""

from __future__ import annotations

from dataclasses import replace

from missionplan.errors import LinkError
from missionplan.link.item_rules import home_item
from missionplan.missions.items import MISSION, MissionItem

__all__ = ["convert_layout", "DO_JUMP"]

DO_JUMP = 177


def _shift(items: tuple[MissionItem, ...], delta: int) -> tuple[MissionItem, ...]:
    out = []
    for i, it in enumerate(items):
        p1 = it.param1 + delta if it.command == DO_JUMP else it.param1
        out.append(replace(it, seq=i, param1=p1, current=int(i == 0)))
    return tuple(out)


def convert_layout(
    items: tuple[MissionItem, ...] | list[MissionItem],
    from_firmware: str,
    to_firmware: str,
    home: tuple[int, int, float],
) -> tuple[MissionItem, ...]:
    """Mission ``items`` laid out for ``from_firmware`` re-laid out for ``to_firmware``.

    ``home`` is ``(lat_e7, lon_e7, alt_m)``, used for the ArduPilot seq-0 placeholder.
    Fence/rally lists, empty missions (count 0 clears on both firmwares; adding a home
    item would upload a one-item mission instead) and equal firmwares are returned
    unchanged. Raises
    :class:`LinkError` when a DO_JUMP would target the dropped home item.
    """
    items = tuple(items)
    if from_firmware == to_firmware or not items or items[0].mission_type != MISSION:
        return items  # an empty list is "clear" (count 0) on both: no home to add
    if from_firmware == "ardupilot" and to_firmware == "px4":
        rest = items[1:]
        bad = [it.seq for it in rest if it.command == DO_JUMP and it.param1 < 1]
        if bad:
            raise LinkError(
                f"DO_JUMP at seq {bad[0]} targets the ArduPilot home item; cannot convert to PX4"
            )
        return _shift(rest, -1)
    if from_firmware == "px4" and to_firmware == "ardupilot":
        return _shift((home_item(*home), *items), +1)
    raise LinkError(f"cannot convert a mission from {from_firmware!r} to {to_firmware!r}")
