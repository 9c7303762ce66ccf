"""``plan.geojson``: RFC 7946 lon/lat order, geodesic keep-out circles, one line per UAV."""

from __future__ import annotations

import json

import numpy as np
import pytest
from export_fixtures import make_file, make_plan
from pyproj import Geod

from missionplan.export.geojson import circle_ring, geojson_document, render_geojson
from missionplan.missions.mission import build_missions

_GEOD = Geod(ellps="WGS84")


def _doc() -> dict:  # type: ignore[type-arg]
    plan, sf = make_plan(), make_file()
    return json.loads(
        render_geojson(geojson_document(plan, sf.local_frame, build_missions(plan, sf)))
    )


def test_feature_kinds_and_counts() -> None:
    """One keep-out per radius>0 threat, every threat/target/start as a point, a route per UAV."""
    kinds = [f["properties"]["kind"] for f in _doc()["features"]]
    assert {k: kinds.count(k) for k in set(kinds)} == {
        "keep-out": 1,
        "threat": 2,
        "target": 3,
        "start": 3,
        "route": 3,
    }


def test_routes_are_lon_lat_linestrings_with_properties() -> None:
    """Route coordinates are [lon, lat] (lon ≈ 8.5, lat ≈ 47.4) and carry id/length/targets."""
    routes = [f for f in _doc()["features"] if f["properties"]["kind"] == "route"]
    u1 = routes[0]
    assert u1["geometry"]["type"] == "LineString"
    lon, lat = u1["geometry"]["coordinates"][0]
    assert 8 < lon < 9 and 47 < lat < 48
    assert u1["properties"]["id"] == "u1" and u1["properties"]["targets"] == ["t1", "t2"]
    assert u1["properties"]["length_m"] == pytest.approx(2186.188, abs=1e-3)
    assert routes[2]["geometry"]["type"] == "Point"  # idle UAV


def test_keep_out_ring_is_closed_ccw_at_the_radius() -> None:
    """Every ring vertex lies at the threat radius (geodesic), the ring closes, and turns CCW."""
    ring = circle_ring(47.4, 8.55, 150.0)
    assert ring.shape == (65, 2) and np.array_equal(ring[0], ring[-1])
    _, _, dist = _GEOD.inv(np.full(65, 8.55), np.full(65, 47.4), ring[:, 1], ring[:, 0])
    assert np.allclose(dist, 150.0, atol=1e-6)
    x, y = ring[:, 1], ring[:, 0]
    assert 0.5 * np.sum(x[:-1] * y[1:] - x[1:] * y[:-1]) > 0  # positive area = CCW
