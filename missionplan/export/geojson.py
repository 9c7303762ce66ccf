"""``plan.geojson``: the whole plan on a map (RFC 7946, WGS84, ``[lon, lat]`` order).

Features, each with a ``kind`` property: ``keep-out`` (a threat's keep-out circle as a
polygon of :data:`CIRCLE_VERTICES` geodesic points, via :meth:`pyproj.Geod.fwd`, exterior
ring counter-clockwise as RFC 7946 §3.1.6 asks), ``threat`` (point; ``weight``,
``radius``), ``target`` (point; ``service_time``), ``start`` (point per UAV) and ``route``
(one LineString per UAV; ``id``, ``length_m``, ``targets``). A route of a UAV with no
targets is a single point, so it is written as a Point. Coordinates have 7 decimals.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
from pyproj import Geod

from missionplan.missions.mission import GeodeticFrame, Mission, to_latlon

if TYPE_CHECKING:
    from missionplan.missions.plan import Plan

__all__ = ["geojson_document", "render_geojson", "circle_ring", "CIRCLE_VERTICES"]

CIRCLE_VERTICES = 64
_GEOD = Geod(ellps="WGS84")


def _lonlat(latlon: np.ndarray) -> list[list[float]]:
    return [[round(float(lo), 7), round(float(la), 7)] for la, lo in np.asarray(latlon)]


def circle_ring(lat: float, lon: float, radius: float, n: int = CIRCLE_VERTICES) -> np.ndarray:
    """(n + 1, 2) lat/lon ring at geodesic distance ``radius`` (m), CCW, closed."""
    az = -np.linspace(0.0, 360.0, n, endpoint=False)  # decreasing azimuth = counter-clockwise
    lo, la, _ = _GEOD.fwd(np.full(n, lon), np.full(n, lat), az, np.full(n, float(radius)))
    ring = np.column_stack([la, lo])
    return np.vstack([ring, ring[:1]])


def _feature(geometry: dict[str, Any], **props: Any) -> dict[str, Any]:
    return {"type": "Feature", "geometry": geometry, "properties": props}


def _point(latlon: Sequence[float]) -> dict[str, Any]:
    return {"type": "Point", "coordinates": _lonlat(np.array([latlon]))[0]}


def geojson_document(
    plan: Plan, frame: GeodeticFrame, missions: Sequence[Mission]
) -> dict[str, Any]:
    """The FeatureCollection of threats, keep-outs, targets, starts and routes."""
    sc = plan.scenario
    feats: list[dict[str, Any]] = []
    if sc.threats:
        threat_ll = to_latlon(frame, sc.threat_xy)
        for d, ll in zip(sc.threats, threat_ll, strict=True):
            if d.radius > 0:
                ring = circle_ring(float(ll[0]), float(ll[1]), d.radius)
                geom = {"type": "Polygon", "coordinates": [_lonlat(ring)]}
                feats.append(_feature(geom, kind="keep-out", id=d.id, radius=d.radius))
        for d, ll in zip(sc.threats, threat_ll, strict=True):
            feats.append(
                _feature(_point(ll), kind="threat", id=d.id, weight=d.weight, radius=d.radius)
            )
    if sc.targets:
        for t, ll in zip(sc.targets, to_latlon(frame, sc.target_xy), strict=True):
            feats.append(_feature(_point(ll), kind="target", id=t.id, service_time=t.service_time))
    for u, ll in zip(sc.uavs, to_latlon(frame, sc.uav_xy), strict=True):
        feats.append(_feature(_point(ll), kind="start", id=u.id))
    for route, m in zip(plan.routes, missions, strict=True):
        if len(m.path) >= 2:
            geom: dict[str, Any] = {"type": "LineString", "coordinates": _lonlat(m.path)}
        else:
            geom = _point(m.path[0])
        feats.append(
            _feature(
                geom,
                kind="route",
                id=m.uav_id,
                length_m=round(route.geometric_length(), 3),
                targets=list(route.target_ids),
            )
        )
    return {"type": "FeatureCollection", "features": feats}


def render_geojson(doc: dict[str, Any]) -> str:
    """The ``plan.geojson`` text: 1-space indent (a map file, not read by people), trailing LF."""
    return json.dumps(doc, indent=1, allow_nan=False) + "\n"
