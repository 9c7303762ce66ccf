"""Step 1 of the paper (§1.2): the waypoint graph G̃_W from a Voronoi tessellation of threats.

Each Voronoi ridge is the locus of points equidistant from its two nearest threats, so it is
the "minimal risk sub-path between a pair of threats"; ridge end points are the waypoints.

Gaps filled (decisions):

* **Box.** Ridges (finite and infinite) are clipped to the planning area, so routes never
  leave it (see :func:`padded_box`; the box grows only if a UAV start or target lies
  outside the area).
* **Border.** The box's border is part of the graph, split at every point where a ridge
  meets it and at its corners, so the graph is connected even where ridges are infinite.
* **Merging.** Points closer than ``MERGE_FRACTION`` (1e-9) of the box diagonal are one
  waypoint (co-circular threats give coincident Voronoi vertices). Threats closer than that
  are one site for the tessellation; their weights all still count in the risk of eq. (2)
  (:mod:`missionplan.graph.risk` always uses every threat).
* **Degenerate threat sets.** 0 threats: no waypoint graph at all (the caller plans
  straight legs). 1 threat: no Voronoi exists; the graph is the border plus a regular
  octagon around the threat at a quarter of the box's smaller side (at least 1.5 keep-out
  radii) with eight radial spokes out to the border, so paths can go round the threat on
  either side rather than only along the border. 2 threats, or collinear threats (Qhull
  cannot triangulate them): the perpendicular bisector of each pair of consecutive threats
  along their line, which is exactly their Voronoi diagram.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import QhullError, Voronoi

from missionplan.graph.geometry import Box, clip_segments, merge_close_points
from missionplan.scenario.model import Scenario

__all__ = [
    "PAD_FRACTION",
    "MERGE_FRACTION",
    "RawWaypointGraph",
    "padded_box",
    "voronoi_segments",
    "waypoint_graph",
    "build_waypoint_graph",
]

PAD_FRACTION = 0.05
MERGE_FRACTION = 1e-9


@dataclass(frozen=True, eq=False)
class RawWaypointGraph:
    """G̃_W: waypoint coordinates ``xy`` (W, 2) and undirected ``edges`` (E, 2), i < j.

    ``box`` is the padded box the ridges were clipped to; ``on_border`` marks waypoints on
    its border (all others are Voronoi vertices, or ring vertices for a single threat).
    """

    xy: np.ndarray
    edges: np.ndarray
    box: Box
    on_border: np.ndarray


def padded_box(scenario: Scenario, pad_fraction: float = PAD_FRACTION) -> Box:
    """The planning area, grown only where a UAV start or target lies outside it.

    Routes stay inside the scenario's area: an operator's area is the airspace cleared for
    the mission (a scenario without one already gets a padded bounding box). Points outside
    it (possible through the Python API; the file loader refuses them) grow the box to their
    bounding box padded by ``pad_fraction`` of its diagonal, so they stay strictly inside.
    """
    area = scenario.area
    assert area is not None  # Scenario always fills it
    pts = np.vstack([scenario.uav_xy, scenario.target_xy.reshape(-1, 2)])
    lo = np.array([area.min_x, area.min_y])
    hi = np.array([area.max_x, area.max_y])
    p_lo, p_hi = pts.min(axis=0), pts.max(axis=0)
    if np.any(p_lo < lo) or np.any(p_hi > hi):
        pad = pad_fraction * float(np.hypot(*(p_hi - p_lo)))
        lo = np.minimum(lo, p_lo - pad)
        hi = np.maximum(hi, p_hi + pad)
    return Box(float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1]))


def _unique_sites(threat_xy: np.ndarray, tol: float) -> np.ndarray:
    sites, _ = merge_close_points(threat_xy, tol)
    return sites


def _is_collinear(sites: np.ndarray) -> bool:
    if len(sites) < 3:
        return True
    s = np.linalg.svd(sites - sites.mean(axis=0), compute_uv=False)
    return bool(s[1] <= 1e-12 * s[0])


def _bisector_segments(sites: np.ndarray, far: float) -> tuple[np.ndarray, np.ndarray]:
    """Perpendicular bisectors of consecutive collinear sites, as long segments."""
    centre = sites.mean(axis=0)
    _, _, vt = np.linalg.svd(sites - centre)
    u = vt[0]
    s = np.sort((sites - centre) @ u)
    mid = centre + np.outer((s[:-1] + s[1:]) / 2.0, u)
    n = np.array([-u[1], u[0]])
    return mid - far * n, mid + far * n


def _voronoi_ridges(sites: np.ndarray, far: float) -> tuple[np.ndarray, np.ndarray]:
    """Finite ridges as they are, infinite ones as long segments from their finite vertex."""
    vor = Voronoi(sites)
    rv = np.asarray(vor.ridge_vertices, dtype=np.intp)
    rp = np.asarray(vor.ridge_points, dtype=np.intp)
    finite = (rv >= 0).all(axis=1)
    a = [vor.vertices[rv[finite, 0]]]
    b = [vor.vertices[rv[finite, 1]]]
    inf = ~finite & (rv.max(axis=1) >= 0)
    if inf.any():
        v = vor.vertices[rv[inf].max(axis=1)]
        p0, p1 = sites[rp[inf, 0]], sites[rp[inf, 1]]
        t = p1 - p0
        n = np.column_stack([-t[:, 1], t[:, 0]]) / np.hypot(t[:, 0], t[:, 1])[:, None]
        side = np.sign(np.einsum("ij,ij->i", (p0 + p1) / 2.0 - sites.mean(axis=0), n))
        side[side == 0.0] = 1.0
        a.append(v)
        b.append(v + (side * far)[:, None] * n)
    return np.vstack(a), np.vstack(b)


def _ring_segments(centre: np.ndarray, radius: float, far: float) -> tuple[np.ndarray, np.ndarray]:
    """Octagon round a single threat plus eight radial spokes (see module docstring)."""
    ang = np.arange(8) * (np.pi / 4.0) + np.pi / 8.0
    ring = centre + radius * np.column_stack([np.cos(ang), np.sin(ang)])
    spoke_end = centre + (radius + far) * np.column_stack([np.cos(ang), np.sin(ang)])
    a = np.vstack([ring, ring])
    b = np.vstack([np.roll(ring, -1, axis=0), spoke_end])
    return a, b


def voronoi_segments(
    threat_xy: np.ndarray, box: Box, keepout_radius: float = 0.0
) -> tuple[np.ndarray, np.ndarray]:
    """Step 1's ridges (or their degenerate-case stand-ins), before clipping.

    Parameters
    ----------
    threat_xy:
        (N_D, 2) threat positions; near-duplicates are merged here.
    box:
        The padded box; infinite ridges are extended well beyond it.
    keepout_radius:
        Largest keep-out radius, only used to size the single-threat ring.
    """
    tol = MERGE_FRACTION * box.diagonal
    sites = _unique_sites(np.asarray(threat_xy, dtype=float).reshape(-1, 2), tol)
    centre_box = np.array([(box.min_x + box.max_x) / 2.0, (box.min_y + box.max_y) / 2.0])
    far = 4.0 * (box.diagonal + float(np.abs(sites - centre_box).max(initial=0.0)))
    empty = np.zeros((0, 2))
    if len(sites) == 0:
        return empty, empty
    if len(sites) == 1:
        side = min(box.max_x - box.min_x, box.max_y - box.min_y)
        radius = max(0.25 * side, 1.5 * keepout_radius / np.cos(np.pi / 8.0))
        return _ring_segments(sites[0], radius, far)
    if _is_collinear(sites):
        return _bisector_segments(sites, far)
    try:
        return _voronoi_ridges(sites, far)
    except QhullError:  # numerically collinear sets Qhull still rejects
        return _bisector_segments(sites, far)


def waypoint_graph(a: np.ndarray, b: np.ndarray, box: Box) -> RawWaypointGraph:
    """Clip segments ``a→b`` to ``box``, join in the split border, merge close points.

    Returns a graph whose nodes are the clipped ridge end points plus the box corners, and
    whose edges are the clipped ridges plus the border pieces between consecutive border
    points (counter-clockwise).
    """
    tol = MERGE_FRACTION * box.diagonal
    ca, cb, _ = clip_segments(a, b, box)
    pts = np.vstack([box.corners, box.snap(ca, tol), box.snap(cb, tol)])
    xy, labels = merge_close_points(pts, tol)
    k = len(ca)
    ridge = np.column_stack([labels[4 : 4 + k], labels[4 + k :]])
    on_border = (
        (xy[:, 0] == box.min_x)
        | (xy[:, 0] == box.max_x)
        | (xy[:, 1] == box.min_y)
        | (xy[:, 1] == box.max_y)
    )
    bidx = np.flatnonzero(on_border)
    order = bidx[np.argsort(box.perimeter_parameter(xy[bidx]), kind="stable")]
    border = np.column_stack([order, np.roll(order, -1)])
    edges = np.vstack([ridge, border])
    edges = np.sort(edges, axis=1)
    edges = edges[edges[:, 0] != edges[:, 1]]
    edges = np.unique(edges, axis=0)
    return RawWaypointGraph(xy=xy, edges=edges, box=box, on_border=on_border)


def build_waypoint_graph(scenario: Scenario) -> RawWaypointGraph | None:
    """Step 1 for a scenario: ``None`` when it has no threats (legs are then straight)."""
    if not scenario.threats:
        return None
    box = padded_box(scenario)
    r = float(scenario.threat_radius.max(initial=0.0))
    a, b = voronoi_segments(scenario.threat_xy, box, keepout_radius=r)
    return waypoint_graph(a, b, box)
