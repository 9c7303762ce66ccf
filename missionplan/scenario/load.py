"""``load_scenario``: a version-1 YAML scenario file → a validated :class:`ScenarioFile`.

The steps, each in its own module: read the text and YAML with node marks
(:mod:`~missionplan.scenario.source`), validate the structure with pydantic
(:mod:`~missionplan.scenario.schema`, errors translated by
:mod:`~missionplan.scenario.diagnostics`), convert geodetic positions into the local
frame (:mod:`~missionplan.scenario.geodesy`), run the cross-entry checks
(:mod:`~missionplan.scenario.checks`) and build the paper's scenario (§1.1) with the
planner parameters (§1.2-§1.3). Every problem is one
:class:`~missionplan.errors.ScenarioError` line.

Decisions (gap-filling):

* ``frame: geodetic`` without ``origin:`` uses the first UAV's start with ``alt: 0``
  (ground height unknown; give ``origin.alt`` when exporters need the home altitude).
* A geodetic ``area:`` is the local bounding box of its latitude/longitude rectangle,
  edges sampled (parallels curve in the tangent plane, so the four corners alone would
  cut a sliver off); areas crossing the antimeridian are not supported.
* The scenario's ``name`` defaults to the file name without its extension.
* A threat outside ``area:`` loads with a :class:`ThreatOutsideAreaWarning` (one line
  naming the first such threat): a SAM site just across the border still threatens, so
  it is kept and counts in the eq. (2) risk.
* ``mission: {end: rtl}`` without ``planner: {return_home: true}`` loads, with a
  :class:`RTLIgnoresThreatsWarning`: the autopilot flies RTL straight home, through any
  threat, since that leg was never planned.
"""

from __future__ import annotations

import os
import warnings
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray
from pydantic import ValidationError

from missionplan.errors import RTLIgnoresThreatsWarning, ScenarioError, ThreatOutsideAreaWarning
from missionplan.scenario import checks
from missionplan.scenario.config import MissionConfig, Origin, ScenarioFile, VehicleConfig
from missionplan.scenario.diagnostics import describe_value, scenario_error
from missionplan.scenario.geodesy import MAX_RANGE_M, LocalFrame
from missionplan.scenario.model import UAV, Area, Scenario, Target, Threat
from missionplan.scenario.schema import GeoPoint, ScenarioDocument, document_model
from missionplan.scenario.source import YamlDocument, read_yaml

# RTLIgnoresThreatsWarning lives in missionplan.errors; re-exported here for compatibility.
__all__ = ["load_scenario", "RTLIgnoresThreatsWarning"]

_EDGE_SAMPLES = 33  # points per geodetic area edge when taking its local bounding box


def load_scenario(path: str | os.PathLike[str]) -> ScenarioFile:
    """Read, validate and convert one scenario file (YAML, ``version: 1``).

    Parameters
    ----------
    path:
        The ``.yaml`` file, ``frame: local`` (``[x, y]`` metres east/north of ``origin``)
        or ``frame: geodetic`` (``{lat, lon}`` degrees, WGS 84).

    Returns
    -------
    ScenarioFile
        The scenario in the local frame, planner parameters, seed, per-UAV vehicle
        settings keyed by UAV id (in file order), the mission end and the frame itself.

    Raises
    ------
    missionplan.errors.ScenarioError
        For every bad input; its ``str`` is one line naming the file (with line and
        column where known), the entry and what to do.

    Warns
    -----
    RTLIgnoresThreatsWarning
        ``mission.end`` is ``rtl`` but ``planner.return_home`` is false.
    ThreatOutsideAreaWarning
        A threat's centre lies outside ``area:`` (it is kept and still counts in the risk).
    """
    doc = read_yaml(path)
    if not isinstance(doc.data, dict):
        raise ScenarioError(
            f"the top level must be a mapping of keys, got {describe_value(doc.data)}",
            file=doc.path,
            line=1,
            fix="start the file with 'version: 1' followed by uavs:, targets:, threats:",
        )
    raw_frame = doc.data.get("frame", "local")
    model = document_model(raw_frame if raw_frame in ("local", "geodetic") else "local")
    try:
        parsed = model.model_validate(doc.data)
    except ValidationError as exc:
        frame_name = raw_frame if raw_frame in ("local", "geodetic") else "local"
        raise scenario_error(exc, doc, model, frame_name) from None
    return _build(doc, parsed)


def _build(doc: YamlDocument, parsed: ScenarioDocument[Any]) -> ScenarioFile:
    origin = _origin(doc, parsed)
    frame = LocalFrame(origin)
    to_xy = _converter(parsed.frame, frame)

    uav_xy = to_xy([u.start for u in parsed.uavs])
    target_xy = to_xy([t.position for t in parsed.targets])
    threat_xy = to_xy([d.position for d in parsed.threats])
    area = _area(doc, parsed, frame)

    uav_ids = [u.id for u in parsed.uavs]
    target_ids = [t.id for t in parsed.targets]
    threat_ids = [d.id for d in parsed.threats]
    checks.check_unique_ids(doc, "uavs", uav_ids, "UAV")
    checks.check_unique_ids(doc, "targets", target_ids, "target")
    checks.check_unique_ids(doc, "threats", threat_ids, "threat")
    sysids = [u.sysid if u.sysid is not None else i + 1 for i, u in enumerate(parsed.uavs)]
    checks.check_sysids(doc, sysids, [u.sysid is not None for u in parsed.uavs])

    locs: list[checks.Loc] = [("uavs", i, "start") for i in range(len(uav_ids))]
    locs += [("targets", i, "position") for i in range(len(target_ids))]
    labels = [f"UAV {u}" for u in uav_ids] + [f"target {t}" for t in target_ids]
    points = np.vstack([uav_xy, target_xy])
    threat_locs: list[checks.Loc] = [("threats", i, "position") for i in range(len(threat_ids))]
    checks.check_range(doc, [*locs, *threat_locs], np.vstack([points, threat_xy]), MAX_RANGE_M)
    radius = np.array([d.radius for d in parsed.threats], dtype=float)
    checks.check_keep_out(doc, locs, labels, points, threat_xy, radius, threat_ids)
    if area is not None:
        checks.check_in_area(doc, locs, labels, points, area)
        outside = checks.threats_outside_message(doc, threat_locs, threat_ids, threat_xy, area)
        if outside is not None:
            warnings.warn(ThreatOutsideAreaWarning(outside), stacklevel=3)

    name = parsed.name or Path(doc.path).stem
    scenario = Scenario(
        uavs=tuple(
            UAV(u, (float(x), float(y))) for u, (x, y) in zip(uav_ids, uav_xy, strict=True)
        ),
        targets=tuple(
            Target(t.id, (float(x), float(y)), service_time=t.loiter)
            for t, (x, y) in zip(parsed.targets, target_xy, strict=True)
        ),
        threats=tuple(
            Threat(d.id, (float(x), float(y)), weight=d.weight, radius=d.radius)
            for d, (x, y) in zip(parsed.threats, threat_xy, strict=True)
        ),
        area=area,
        name=name,
    )
    try:
        params = parsed.planner.params()
    except ValueError as exc:  # a PlannerParams rule the schema does not mirror
        raise checks.located_error(
            doc, ("planner",), str(exc), "fix the planner: setting"
        ) from None

    base = parsed.vehicle.model_dump()
    vehicles: dict[str, VehicleConfig] = {}
    for u, sid in zip(parsed.uavs, sysids, strict=True):
        own = u.model_dump(include=set(base), exclude_none=True)
        vehicles[u.id] = VehicleConfig(**{**base, **own}, sysid=sid)

    mission = MissionConfig(end=parsed.mission.end)
    if mission.end == "rtl" and not params.return_home:
        warnings.warn(
            RTLIgnoresThreatsWarning(
                f"{doc.path}: mission.end is rtl but planner.return_home is false: the "
                "autopilot's straight RTL leg home ignores threats and keep-out circles; "
                "set planner: {return_home: true} to plan the way back"
            ),
            stacklevel=3,
        )
    return ScenarioFile(
        path=doc.path,
        name=name,
        frame=parsed.frame,
        origin=origin,
        local_frame=frame,
        scenario=scenario,
        params=params,
        seed=parsed.planner.seed,
        vehicles=vehicles,
        mission=mission,
    )


def _origin(doc: YamlDocument, parsed: ScenarioDocument[Any]) -> Origin:
    if parsed.origin is not None:
        o = parsed.origin
        return Origin(lat=o.lat, lon=o.lon, alt=o.alt)
    if parsed.frame == "local":
        raise checks.located_error(
            doc,
            ("origin",),
            "missing: a local frame needs an origin, the place on Earth of [0, 0]",
            "add origin: {lat: .., lon: .., alt: <ground height AMSL, m>}",
        )
    first: GeoPoint = parsed.uavs[0].start
    return Origin(lat=first.lat, lon=first.lon, alt=0.0)


def _converter(frame_kind: str, frame: LocalFrame) -> Any:
    """A function: list of schema points → (N, 2) local metres."""

    def local(points: list[tuple[float, float]]) -> NDArray[np.float64]:
        return np.array(points, dtype=float).reshape(-1, 2)

    def geodetic(points: list[GeoPoint]) -> NDArray[np.float64]:
        if not points:
            return np.zeros((0, 2))
        x, y = frame.to_local(np.array([p.lat for p in points]), np.array([p.lon for p in points]))
        return np.column_stack([x, y])

    return geodetic if frame_kind == "geodetic" else local


def _area(doc: YamlDocument, parsed: ScenarioDocument[Any], frame: LocalFrame) -> Area | None:
    a = parsed.area
    if a is None:
        return None
    if parsed.frame == "geodetic":
        lo, hi = a.min, a.max
        ok = hi.lat > lo.lat and hi.lon > lo.lon
        if ok:
            s = np.linspace(0.0, 1.0, _EDGE_SAMPLES)
            lat = np.concatenate(
                [np.full_like(s, lo.lat), np.full_like(s, hi.lat), lo.lat + s * (hi.lat - lo.lat)]
            )
            lat = np.concatenate([lat, lo.lat + s * (hi.lat - lo.lat)])
            lon = np.concatenate(
                [lo.lon + s * (hi.lon - lo.lon), lo.lon + s * (hi.lon - lo.lon)]
                + [np.full_like(s, lo.lon), np.full_like(s, hi.lon)]
            )
            x, y = frame.to_local(lat, lon)
            return Area(float(x.min()), float(y.min()), float(x.max()), float(y.max()))
    else:
        ok = a.max[0] > a.min[0] and a.max[1] > a.min[1]
        if ok:
            return Area(a.min[0], a.min[1], a.max[0], a.max[1])
    raise checks.located_error(
        doc,
        ("area", "max"),
        "area max must be north-east of min (greater on both axes)",
        "give min: the south-west corner and max: the north-east corner",
    )
