"""The local metric frame of a scenario: WGS 84 latitude/longitude ↔ metres east/north.

The paper plans in a flat 2-D environment (§1.1); real missions are flown in WGS 84. A
:class:`LocalFrame` is the bridge, used at the file boundary only: the loader converts
geodetic scenario files into the local frame, and the exporters convert planned local
waypoints back to latitude/longitude.

Choice of projection (documented decision)
------------------------------------------
The frame is the ellipsoidal **azimuthal equidistant** projection (PROJ ``aeqd``) centred
on the origin, on the WGS 84 ellipsoid, built once per frame as one
:class:`pyproj.Transformer` used in both directions:

* it is tangent to the ellipsoid at the origin, with ``x`` metres east and ``y`` metres
  north there, as :mod:`missionplan.scenario.model` requires;
* distance and bearing *from the origin* are exactly the geodesic ones, and the scale
  error elsewhere grows only as (s/R)²/6 (4·10⁻⁵ at 100 km, 0.1 % at about 500 km), so
  planned leg lengths are true ground distances to far better than the planner needs;
  an orthographic projection errs three times more (cos(s/R)) and ENU via a geocentric
  topocentric frame is 3-D (a 2-D point of the tangent plane is not on the ground, so a
  round trip through latitude/longitude at height zero does not return the same x, y);
* it has an exact inverse, so local → geodetic → local round-trips to well under 1 mm.

Not supported: frames whose points are more than a few hundred km from the origin (the
loader rejects points beyond :data:`MAX_RANGE_M`).
"""

from __future__ import annotations

from typing import Any, overload

import numpy as np
from numpy.typing import ArrayLike, NDArray
from pyproj import CRS, Transformer
from pyproj.crs import ProjectedCRS
from pyproj.crs.coordinate_operation import AzimuthalEquidistantConversion
from pyproj.enums import TransformDirection

from missionplan.scenario.config import Origin

__all__ = ["LocalFrame", "MAX_RANGE_M", "check_lat_lon"]

#: Farthest a point may be from the origin (m): the projection's scale error reaches
#: 0.1 % there, the tolerance of the paper-scale distance checks.
MAX_RANGE_M: float = 500_000.0

_WGS84 = CRS.from_epsg(4326)


def check_lat_lon(lat: ArrayLike, lon: ArrayLike) -> None:
    """Raise :class:`ValueError` unless every latitude is in [-90, 90] and longitude in [-180, 180]."""
    la = np.asarray(lat, dtype=float)
    lo = np.asarray(lon, dtype=float)
    if not np.all(np.isfinite(la)) or not np.all(np.isfinite(lo)):
        raise ValueError("latitude and longitude must be finite numbers")
    if np.any(np.abs(la) > 90.0):
        raise ValueError(f"latitude {float(la.flat[np.argmax(np.abs(la))])} is out of range")
    if np.any(np.abs(lo) > 180.0):
        raise ValueError(f"longitude {float(lo.flat[np.argmax(np.abs(lo))])} is out of range")


class LocalFrame:
    """A tangent plane at ``origin``: x metres east, y metres north (azimuthal equidistant).

    Parameters
    ----------
    origin:
        The tangent point. ``origin.alt`` (ground height AMSL there, the home altitude) is
        carried for the exporters; the 2-D conversion does not use it.

    Raises
    ------
    ValueError
        If the origin's latitude or longitude is out of range or not finite.

    Examples
    --------
    >>> f = LocalFrame(Origin(47.3977, 8.5456, 488.0))
    >>> x, y = f.to_local(47.3977, 8.5456)
    >>> round(x, 6), round(y, 6)
    (0.0, 0.0)
    >>> lat, lon = f.to_geodetic(1000.0, 0.0)
    >>> round(lat, 4), lon > 8.5456
    (47.3977, True)
    """

    __slots__ = ("_origin", "_crs", "_transformer")

    def __init__(self, origin: Origin) -> None:
        check_lat_lon(origin.lat, origin.lon)
        self._origin = origin
        self._crs = ProjectedCRS(
            conversion=AzimuthalEquidistantConversion(
                latitude_natural_origin=origin.lat, longitude_natural_origin=origin.lon
            ),
            geodetic_crs=_WGS84,
            name=f"missionplan local frame at {origin.lat}, {origin.lon}",
        )
        # One transformer per frame, used forwards (to_local) and inversely (to_geodetic).
        self._transformer = Transformer.from_crs(_WGS84, self._crs, always_xy=True)

    @property
    def origin(self) -> Origin:
        """The tangent point (latitude, longitude in degrees; ``alt`` metres AMSL)."""
        return self._origin

    @property
    def crs(self) -> CRS:
        """The projected CRS of the frame (e.g. for ``crs.to_wkt()`` in exported metadata)."""
        return self._crs

    @overload
    def to_local(self, lat: float, lon: float) -> tuple[float, float]: ...

    @overload
    def to_local(
        self, lat: ArrayLike, lon: ArrayLike
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]: ...

    def to_local(self, lat: Any, lon: Any) -> tuple[Any, Any]:
        """Latitude/longitude (degrees, WGS 84) → (x east, y north) metres.

        Vectorized: arrays of any (matching) shape give arrays of that shape; two Python
        numbers give two floats.

        Raises
        ------
        ValueError
            If a latitude or longitude is out of range or not finite.
        """
        check_lat_lon(lat, lon)
        x, y = self._transformer.transform(
            np.asarray(lon, dtype=float), np.asarray(lat, dtype=float)
        )
        return _like(lat, x), _like(lat, y)

    @overload
    def to_geodetic(self, x: float, y: float) -> tuple[float, float]: ...

    @overload
    def to_geodetic(
        self, x: ArrayLike, y: ArrayLike
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]: ...

    def to_geodetic(self, x: Any, y: Any) -> tuple[Any, Any]:
        """(x east, y north) metres → latitude/longitude (degrees, WGS 84).

        Vectorized like :meth:`to_local`. Returns ``(lat, lon)`` in that order, the order
        MAVLink and both mission file formats use.

        Raises
        ------
        ValueError
            If a coordinate is not finite.
        """
        xa = np.asarray(x, dtype=float)
        ya = np.asarray(y, dtype=float)
        if not (np.all(np.isfinite(xa)) and np.all(np.isfinite(ya))):
            raise ValueError("local coordinates must be finite numbers")
        lon, lat = self._transformer.transform(xa, ya, direction=TransformDirection.INVERSE)
        return _like(x, lat), _like(x, lon)

    def __repr__(self) -> str:
        o = self._origin
        return f"LocalFrame(Origin(lat={o.lat!r}, lon={o.lon!r}, alt={o.alt!r}))"

    def __eq__(self, other: object) -> bool:
        return isinstance(other, LocalFrame) and other._origin == self._origin

    def __hash__(self) -> int:
        return hash(self._origin)

    def __reduce__(self) -> tuple[type[LocalFrame], tuple[Origin]]:
        # Rebuild from the origin: a frame is defined by it alone (pickle/multiprocessing).
        return (LocalFrame, (self._origin,))


def _like(template: Any, values: Any) -> Any:
    """Return ``values`` as a float when ``template`` was a scalar, else as an ndarray."""
    arr = np.asarray(values, dtype=float)
    if np.ndim(template) == 0:
        return float(arr)
    return arr
