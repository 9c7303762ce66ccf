"""Every output file of ``missionplan build``, rendered in memory (no I/O).

Per UAV ``<id>.plan``, ``<id>.waypoints`` and ``<id>.mission.json``; overall
``summary.json`` and ``plan.geojson``. :func:`missionplan.export.outdir.write_output_dir`
then writes them atomically. Rendering never reads a clock or the environment, so the same
plan gives the same bytes.

UAV ids become file names, so an id must be a plain name (letters, digits, ``.``, ``_``,
``-``, not starting with ``.``) and ids must differ ignoring case (case-insensitive file
systems); otherwise :class:`~missionplan.errors.ExportError` names the UAV's entry
(``uavs[i] (id X)``) and the fix; the CLI adds the scenario file.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from typing import TYPE_CHECKING

from missionplan.errors import ExportError
from missionplan.export.geojson import geojson_document, render_geojson
from missionplan.export.mavlink_items import mission_items
from missionplan.export.mission_json import render_mission_json
from missionplan.export.qgc_plan import render_plan
from missionplan.export.summary import render_summary, summary_document
from missionplan.export.waypoints import render_waypoints
from missionplan.missions.mission import Mission

if TYPE_CHECKING:
    from missionplan.missions.plan import Plan
    from missionplan.scenario.config import ScenarioFile

__all__ = ["render_bundle", "check_item_limit", "check_file_names", "SUMMARY", "GEOJSON"]

SUMMARY = "summary.json"
GEOJSON = "plan.geojson"
_SAFE = re.compile(r"[A-Za-z0-9_-][A-Za-z0-9._-]*")


def _uav_entry(i: int, m: Mission) -> str:
    """``uavs[i] (id X)``: missions come in scenario UAV order (file order)."""
    return f"uavs[{i}] (id {m.uav_id})"


def check_file_names(missions: Sequence[Mission]) -> None:
    """Raise :class:`ExportError` for a UAV id that cannot be a file name."""
    seen: dict[str, tuple[int, str]] = {}
    for i, m in enumerate(missions):
        if not _SAFE.fullmatch(m.uav_id):
            raise ExportError(
                f"id {m.uav_id!r} cannot be used as a file name",
                entry=_uav_entry(i, m),
                fix="rename the UAV using letters, digits, '.', '_' and '-' "
                "(not starting with '.')",
            )
        j, other = seen.setdefault(m.uav_id.lower(), (i, m.uav_id))
        if other != m.uav_id:
            raise ExportError(
                f"id {m.uav_id!r} differs only in case from uavs[{j}] (id {other}); "
                "their files would collide on case-insensitive file systems",
                entry=_uav_entry(i, m),
                fix="give the UAVs ids that differ in more than case",
            )


def check_item_limit(missions: Sequence[Mission], max_items: int) -> None:
    """Raise :class:`ExportError` naming the first UAV whose mission has > ``max_items``.

    Items are counted as uploaded (with ArduPilot's home item); the fix names both ways
    out: a larger ``--max-items`` for an autopilot that holds more, or more UAVs.
    """
    for i, m in enumerate(missions):
        n = len(mission_items(m))
        if n > max_items:
            raise ExportError(
                f"mission has {n} items (as uploaded), more than --max-items {max_items}",
                entry=_uav_entry(i, m),
                fix="raise --max-items if the autopilot holds more, or add UAVs to share "
                "its targets",
            )


def render_bundle(
    plan: Plan, scenario_file: ScenarioFile, missions: Sequence[Mission]
) -> dict[str, str]:
    """File name → text of every output file."""
    check_file_names(missions)
    files: dict[str, str] = {}
    for m in missions:
        files[f"{m.uav_id}.plan"] = render_plan(m)
        files[f"{m.uav_id}.waypoints"] = render_waypoints(m)
        files[f"{m.uav_id}.mission.json"] = render_mission_json(m)
    files[SUMMARY] = render_summary(summary_document(plan, scenario_file, missions))
    files[GEOJSON] = render_geojson(geojson_document(plan, scenario_file.local_frame, missions))
    return files
