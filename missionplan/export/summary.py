"""``summary.json``: what was planned, per UAV and overall, byte-identical across reruns.

Per UAV (``"uavs"``, in scenario order; the link reads ``id`` and ``sysid`` from here):
``id``, ``sysid``, ``firmware``, ``vehicle``, ``targets`` (ordered ids, the target set Θ_i of
§1.1), ``length_m`` (the flown polyline, local metres), ``duration_s``, ``max_risk`` (ρ_i,
eq. (4)), ``items`` (the mission count as uploaded: ArduPilot's home placeholder included),
``fence_items``, ``rally_items``. Overall: ``max_length_m`` (the paper's objective, over
flown lengths), ``mean_length_m``, ``max_risk``, the ``thresholds`` in force and the
refinement counters.

Decisions:

- ``duration_s`` = ``length_m / speed`` + the loiter (service) time of each target. Takeoff
  and climb, landing, and an RTL return leg are **not** included: they depend on the
  airframe, and the paper's time is travel between targets (§1.1) plus task time.
- **Stage timings are not in this file**: they differ on every run and would break the
  "same scenario and seed → byte-identical output" guarantee. ``missionplan build --json``
  adds them under ``"timings"`` on stdout, and the progress display shows them.
- Rounding: metres and seconds to 3 decimals, risk and thresholds to 6 significant digits
  (θ_r can be ~1e-9 in eq. (2)'s units, so fixed decimals would erase it).
"""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

from missionplan.export.mavlink_items import fence_items, mission_items, rally_items
from missionplan.missions.mission import Mission

if TYPE_CHECKING:
    from missionplan.missions.plan import Plan
    from missionplan.scenario.config import ScenarioFile

__all__ = ["summary_document", "render_summary", "uav_duration", "TOOL"]

TOOL = "missionplan"


def _m(v: float) -> float:
    return round(float(v), 3) + 0.0


def _sig(v: float) -> float:
    return float(f"{float(v):.6g}") + 0.0


def uav_duration(length_m: float, speed: float, service_times: Sequence[float]) -> float:
    """Travel time at constant speed plus the targets' loiter times (s); see module doc."""
    return float(length_m) / float(speed) + float(sum(service_times))


def summary_document(
    plan: Plan, scenario_file: ScenarioFile, missions: Sequence[Mission]
) -> dict[str, Any]:
    """The ``summary.json`` object (deterministic: no timings, no paths, no dates)."""
    from missionplan import __version__

    service: Mapping[str, float] = {t.id: t.service_time for t in plan.scenario.targets}
    uavs: list[dict[str, Any]] = []
    lengths: list[float] = []
    for route, m in zip(plan.routes, missions, strict=True):
        length = route.geometric_length()
        lengths.append(length)
        uavs.append(
            {
                "id": m.uav_id,
                "sysid": m.sysid,
                "firmware": m.firmware,
                "vehicle": m.vehicle_type,
                "targets": list(route.target_ids),
                "length_m": _m(length),
                "duration_s": _m(
                    uav_duration(length, m.speed, [service[t] for t in route.target_ids])
                ),
                "max_risk": _sig(route.max_risk),
                "items": len(mission_items(m)),
                "fence_items": len(fence_items(m)),
                "rally_items": len(rally_items(m)),
            }
        )
    firmwares = sorted({m.firmware for m in missions})
    return {
        "tool": TOOL,
        "version": __version__,
        "scenario": scenario_file.name,
        "method": plan.params.method,
        "refine": bool(plan.params.refine),
        "polish": bool(plan.params.refine and plan.params.polish),
        "seed": int(plan.seed),
        "firmware": firmwares[0] if len(firmwares) == 1 else "mixed",
        "mission_end": scenario_file.mission.end,
        "origin": {
            "lat": float(scenario_file.origin.lat),
            "lon": float(scenario_file.origin.lon),
            "alt": float(scenario_file.origin.alt),
        },
        "area": _area(plan),
        "uavs": uavs,
        "max_length_m": _m(max(lengths, default=0.0)),
        "mean_length_m": _m(sum(lengths) / len(lengths) if lengths else 0.0),
        "max_risk": _sig(plan.max_risk),
        "thresholds": {
            k: (int(v) if k == "relaxations" else _sig(v))
            for k, v in plan.thresholds.as_dict().items()
        },
        "refinement": {k: int(v) for k, v in sorted(plan.refinement_stats.items())},
    }


def _area(plan: Plan) -> dict[str, list[float]]:
    """The planning rectangle in local metres (east, north of ``origin``)."""
    a = plan.scenario.area
    assert a is not None  # Scenario always fills it
    return {"min": [_m(a.min_x), _m(a.min_y)], "max": [_m(a.max_x), _m(a.max_y)]}


def render_summary(doc: Mapping[str, Any]) -> str:
    """The ``summary.json`` text: 2-space indent, trailing newline, no NaN tokens."""
    return json.dumps(doc, indent=2, allow_nan=False) + "\n"
