"""Rebuild a drawable :class:`~missionplan.missions.plan.Plan` from a ``build`` output folder.

Gap filled: ``missionplan plot OUTDIR`` does not replan. Replanning from the scenario file
recorded in ``summary.json`` breaks as soon as that file is moved or edited, and the folder
already holds what was flown: ``plan.geojson`` has the threats (weight, radius), targets,
starts and every route's polyline; ``summary.json`` has the method, refinement flag, seed,
per-UAV length and duration (the legend shows that ``duration_s`` as is).

Axes: the lat/lon features are projected into a :class:`LocalFrame`. When ``summary.json``
carries ``"origin": {"lat", "lon"[, "alt"]}`` (the scenario's local frame origin) that is
the frame, so the map's coordinates are the scenario's own and the axes read "east/north
of origin"; ``"area": {"min": [x, y], "max": [x, y]}`` (local metres) then gives the
planning area too. Without them (current build folders do not record either) the frame is
centred on the middle of the features' bounding box, the axes truthfully read "east/north
of plan centre", and the area is the features' extent padded by 5 %.

What the folder does not hold is not drawn: the waypoint graph and REG (``plan.fpg`` is
``None``) and per-leg risks (zero); :meth:`OutdirPlan.note` says so under the title.
"""

from __future__ import annotations

import json
import math
import os
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from missionplan.errors import ScenarioError
from missionplan.graph.fpg import Thresholds
from missionplan.missions.plan import Plan, Route, VertexKind
from missionplan.scenario.config import Origin
from missionplan.scenario.geodesy import LocalFrame
from missionplan.scenario.model import UAV, Area, Scenario, Target, Threat
from missionplan.scenario.params import PlannerParams

__all__ = ["plan_from_outdir", "is_outdir", "OutdirPlan", "ORIGIN_REFERENCE", "CENTRE_REFERENCE"]

ORIGIN_REFERENCE = "origin"
CENTRE_REFERENCE = "plan centre"

_MATCH_M = 1.0  # a polyline vertex within this of a target is that target's visit


def is_outdir(path: str | os.PathLike[str]) -> bool:
    """True when ``path`` is a folder written by ``missionplan build`` (has summary.json)."""
    p = Path(path)
    return p.is_dir() and (p / "summary.json").is_file()


def _read_json(path: Path) -> Any:
    try:
        return json.loads(path.read_text("utf-8"))
    except FileNotFoundError:
        raise ScenarioError(
            "file is missing", file=str(path), fix="plot a complete missionplan build folder"
        ) from None
    except (OSError, json.JSONDecodeError) as exc:
        raise ScenarioError(f"cannot read JSON: {exc}", file=str(path)) from None


def _route(
    uav_id: str, line: np.ndarray, target_ids: list[str], target_xy: dict[str, np.ndarray]
) -> Route:
    kinds: list[VertexKind] = ["start"] + ["waypoint"] * (len(line) - 1)
    refs: list[str | None] = [None] * len(line)
    cuts = [0]
    k = 1
    for tid in target_ids:
        d = np.hypot(*(line[k:] - target_xy[tid]).T) if k < len(line) else np.zeros(0)
        hit = np.flatnonzero(d <= _MATCH_M)
        if hit.size == 0:
            continue
        k += int(hit[0])
        kinds[k], refs[k] = "target", tid
        cuts.append(k)
        k += 1
    if cuts[-1] < len(line) - 1:
        cuts.append(len(line) - 1)
    seg = np.hypot(*np.diff(line, axis=0).T) if len(line) > 1 else np.zeros(0)
    legs = tuple(float(seg[a:b].sum()) for a, b in zip(cuts[:-1], cuts[1:], strict=True))
    return Route(
        uav_id, tuple(target_ids), line, tuple(kinds), tuple(refs), legs, (0.0,) * len(legs)
    )


@dataclass(frozen=True)
class OutdirPlan:
    """What a build folder lets us draw.

    Attributes
    ----------
    plan:
        The plan rebuilt from ``plan.geojson`` and ``summary.json`` (``fpg`` is ``None``).
    durations:
        UAV id → ``duration_s`` of ``summary.json`` (travel plus loiter), for the legend.
    reference:
        What the local coordinates count from: :data:`ORIGIN_REFERENCE` when the folder
        records the scenario origin, else :data:`CENTRE_REFERENCE`.
    """

    plan: Plan
    durations: Mapping[str, float]
    reference: str

    def note(self, layers: Iterable[str]) -> str | None:
        """A line for under the title when ``layers`` ask for what the folder lacks.

        The waypoint graph and the REG are planner internals a build folder does not store;
        asking for them (the default layers do) would otherwise draw nothing without a word.
        """
        missing = [n for k, n in (("graph", "waypoint graph"), ("reg", "REG")) if k in layers]
        if not missing:
            return None
        what = " and ".join(missing)
        verb = "are" if len(missing) > 1 else "is"
        return f"drawn from a build folder: the {what} {verb} not stored there, so not shown"


def _origin(summary: Mapping[str, Any]) -> Origin | None:
    o = summary.get("origin")
    if not isinstance(o, Mapping):
        return None
    try:
        return Origin(float(o["lat"]), float(o["lon"]), float(o.get("alt", 0.0)))
    except (KeyError, TypeError, ValueError):
        return None


def _area(summary: Mapping[str, Any]) -> Area | None:
    a = summary.get("area")
    if not isinstance(a, Mapping):
        return None
    try:
        (x0, y0), (x1, y1) = a["min"], a["max"]
        return Area(float(x0), float(y0), float(x1), float(y1))
    except (KeyError, TypeError, ValueError):
        return None


def plan_from_outdir(path: str | os.PathLike[str]) -> OutdirPlan:
    """The plan drawn in a build folder, its legend durations and its axes' reference.

    See the module docstring for how the local frame and area are chosen. A malformed
    optional ``origin`` or ``area`` in ``summary.json`` is ignored (fallback, as if absent).

    Raises
    ------
    missionplan.errors.ScenarioError
        When ``summary.json`` or ``plan.geojson`` is missing or unreadable.
    """
    folder = Path(path)
    summary = _read_json(folder / "summary.json")
    doc = _read_json(folder / "plan.geojson")
    feats = [f for f in doc.get("features", []) if f.get("geometry")]
    coords = [
        np.asarray(f["geometry"]["coordinates"], float).reshape(-1, 2)
        for f in feats
        if f["geometry"]["type"] in ("Point", "LineString")
    ]
    if not coords:
        raise ScenarioError("no features to plot", file=str(folder / "plan.geojson"))
    origin = _origin(summary)
    if origin is None:
        allc = np.vstack(coords)
        lo, hi = allc.min(axis=0), allc.max(axis=0)
        origin = Origin(lat=float((lo[1] + hi[1]) / 2), lon=float((lo[0] + hi[0]) / 2))
        reference = CENTRE_REFERENCE
    else:
        reference = ORIGIN_REFERENCE
    frame = LocalFrame(origin)

    def local(f: dict[str, Any]) -> np.ndarray:
        c = np.asarray(f["geometry"]["coordinates"], float).reshape(-1, 2)
        x, y = frame.to_local(c[:, 1], c[:, 0])
        return np.column_stack([x, y])

    by_kind: dict[str, list[dict[str, Any]]] = {}
    for f in feats:
        by_kind.setdefault(f.get("properties", {}).get("kind", ""), []).append(f)
    threats = tuple(
        Threat(
            str(f["properties"]["id"]),
            tuple(local(f)[0]),  # type: ignore[arg-type]
            weight=float(f["properties"].get("weight", 1.0)),
            radius=float(f["properties"].get("radius", 0.0)),
        )
        for f in by_kind.get("threat", [])
    )
    targets = tuple(
        Target(
            str(f["properties"]["id"]),
            tuple(local(f)[0]),  # type: ignore[arg-type]
            service_time=float(f["properties"].get("service_time", 0.0)),
        )
        for f in by_kind.get("target", [])
    )
    uavs = tuple(
        UAV(str(f["properties"]["id"]), tuple(local(f)[0]))  # type: ignore[arg-type]
        for f in by_kind.get("start", [])
    )
    area = _area(summary) if reference == ORIGIN_REFERENCE else None
    if area is None:
        # Every feature's extent (routes included), padded by 5 %: the scenario's own area
        # is not recorded in the folder.
        every = np.vstack(
            [local(f) for f in feats if f["geometry"]["type"] in ("Point", "LineString")]
        )
        elo, ehi = every.min(axis=0), every.max(axis=0)
        pad = max(100.0, 0.05 * float(np.hypot(*(ehi - elo))))
        area = Area(elo[0] - pad, elo[1] - pad, ehi[0] + pad, ehi[1] + pad)
    scenario = Scenario(
        area=area,
        uavs=uavs,
        targets=targets,
        threats=threats,
        name=str(summary.get("scenario", folder.name)),
    )
    txy = {t.id: np.asarray(t.position) for t in targets}
    lines = {str(f["properties"]["id"]): f for f in by_kind.get("route", [])}
    routes = []
    for u in uavs:
        f = lines.get(u.id)
        line = local(f) if f is not None else np.asarray([u.start])
        tids = [str(t) for t in f["properties"].get("targets", [])] if f is not None else []
        routes.append(_route(u.id, line, tids, txy))
    durations = {
        str(u["id"]): float(u["duration_s"])
        for u in summary.get("uavs", [])
        if "id" in u and isinstance(u.get("duration_s"), int | float)
    }
    th = summary.get("thresholds", {})
    inf = math.inf
    thresholds = Thresholds(
        *(float(th.get(k, inf)) for k in ("theta_r", "theta_d", "theta_t", "theta_p", "theta_e")),
        relaxations=int(th.get("relaxations", 0)),
    )
    method = summary.get("method", "two-stage")
    params = PlannerParams(
        method=method if method in ("te", "pe", "two-stage") else "two-stage",
        refine=bool(summary.get("refine", True)),
        polish=bool(summary.get("polish", False)),
    )
    plan = Plan(
        scenario=scenario,
        params=params,
        seed=int(summary.get("seed", 0)),
        routes=tuple(routes),
        thresholds=thresholds,
        fpg=None,
    )  # type: ignore[arg-type]
    return OutdirPlan(plan=plan, durations=durations, reference=reference)
