"""Tests of missionplan.scenario.geodesy: the local tangent-plane frame."""

from __future__ import annotations

import pickle

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from pyproj import Geod

from missionplan.scenario.config import Origin
from missionplan.scenario.geodesy import LocalFrame, check_lat_lon

GEOD = Geod(ellps="WGS84")
ZURICH = Origin(47.3977, 8.5456, 488.0)

lats = st.floats(-85.0, 85.0)
lons = st.floats(-180.0, 180.0)
metres = st.floats(-100_000.0, 100_000.0)


@settings(max_examples=60, deadline=None)
@given(lat0=lats, lon0=lons, x=st.lists(metres, min_size=1, max_size=20), data=st.data())
def test_round_trip_local_geodetic_local_within_1mm(
    lat0: float, lon0: float, x: list[float], data: st.DataObject
) -> None:
    """Local → geodetic → local returns every point within 1 mm anywhere within 100 km."""
    y = data.draw(st.lists(metres, min_size=len(x), max_size=len(x)))
    frame = LocalFrame(Origin(lat0, lon0))
    lat, lon = frame.to_geodetic(np.array(x), np.array(y))
    x2, y2 = frame.to_local(lat, lon)
    assert np.max(np.abs(x2 - np.array(x))) < 1e-3
    assert np.max(np.abs(y2 - np.array(y))) < 1e-3


@settings(max_examples=40, deadline=None)
@given(
    lat0=lats,
    lon0=lons,
    az1=st.floats(-180, 180),
    az2=st.floats(-180, 180),
    s1=st.floats(1_000, 100_000),
    s2=st.floats(1_000, 100_000),
)
def test_local_distances_match_geodesic_within_0_1_percent(
    lat0: float, lon0: float, az1: float, az2: float, s1: float, s2: float
) -> None:
    """The plane distance between two points within 100 km equals the geodesic one to 0.1 %."""
    frame = LocalFrame(Origin(lat0, lon0))
    lon1, lat1, _ = GEOD.fwd(lon0, lat0, az1, s1)
    lon2, lat2, _ = GEOD.fwd(lon0, lat0, az2, s2)
    _, _, true = GEOD.inv(lon1, lat1, lon2, lat2)
    x, y = frame.to_local(np.array([lat1, lat2]), np.array([lon1, lon2]))
    plane = float(np.hypot(x[1] - x[0], y[1] - y[0]))
    assert plane == pytest.approx(true, rel=1e-3, abs=1e-3)


def test_origin_maps_to_zero() -> None:
    """The origin itself is (0, 0) in its frame."""
    x, y = LocalFrame(ZURICH).to_local(ZURICH.lat, ZURICH.lon)
    assert abs(x) < 1e-9 and abs(y) < 1e-9


@pytest.mark.parametrize(
    ("azimuth", "sign_x", "sign_y"), [(0, 0, 1), (90, 1, 0), (180, 0, -1), (270, -1, 0)]
)
def test_axes_point_east_and_north(azimuth: float, sign_x: int, sign_y: int) -> None:
    """A point 10 km due north/east/south/west lands on the matching axis, 10 km out."""
    lon, lat, _ = GEOD.fwd(ZURICH.lon, ZURICH.lat, azimuth, 10_000.0)
    x, y = LocalFrame(ZURICH).to_local(lat, lon)
    assert x == pytest.approx(sign_x * 10_000.0, abs=1e-6)
    assert y == pytest.approx(sign_y * 10_000.0, abs=1e-6)


def test_scalars_give_floats_and_arrays_keep_shape() -> None:
    """Scalar inputs give Python floats; a (2, 3) array gives (2, 3) arrays."""
    frame = LocalFrame(ZURICH)
    lat, lon = frame.to_geodetic(100.0, 200.0)
    assert isinstance(lat, float) and isinstance(lon, float)
    grid = np.arange(6, dtype=float).reshape(2, 3) * 1000
    la, lo = frame.to_geodetic(grid, grid)
    assert la.shape == (2, 3) and lo.shape == (2, 3)


def test_to_geodetic_returns_lat_first() -> None:
    """to_geodetic returns (lat, lon): 1 km north raises the latitude, not the longitude."""
    lat, lon = LocalFrame(ZURICH).to_geodetic(0.0, 1000.0)
    assert lat > ZURICH.lat and lon == pytest.approx(ZURICH.lon, abs=1e-9)


@pytest.mark.parametrize(("lat", "lon"), [(91.0, 0.0), (-90.5, 0.0), (0.0, 181.0), (np.nan, 0.0)])
def test_out_of_range_coordinates_are_refused(lat: float, lon: float) -> None:
    """Latitudes beyond ±90, longitudes beyond ±180 and NaN raise ValueError."""
    with pytest.raises(ValueError):
        LocalFrame(ZURICH).to_local(lat, lon)
    with pytest.raises(ValueError):
        check_lat_lon(lat, lon)


def test_bad_origin_is_refused() -> None:
    """A frame cannot be centred on an impossible latitude."""
    with pytest.raises(ValueError, match="latitude"):
        LocalFrame(Origin(95.0, 0.0))


def test_frame_pickles_equal_and_keeps_origin() -> None:
    """A pickled frame comes back equal, with the same origin and the same conversion."""
    frame = LocalFrame(ZURICH)
    back = pickle.loads(pickle.dumps(frame))
    assert back == frame and back.origin == ZURICH
    assert back.to_geodetic(1234.0, -567.0) == frame.to_geodetic(1234.0, -567.0)


def test_crs_axes_are_east_north_metres() -> None:
    """The frame's CRS is projected, in metres, with east then north axes."""
    crs = LocalFrame(ZURICH).crs
    assert [a.direction for a in crs.axis_info] == ["east", "north"]
    assert crs.axis_info[0].unit_name == "metre"
