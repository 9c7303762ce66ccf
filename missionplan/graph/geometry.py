"""Small vectorized plane-geometry helpers shared by the graph stage.

Everything works on whole arrays of segments or points at once (no Python loops over
segments): Liang-Barsky clipping to a box, merging of near-coincident points, and the
segment-to-point distance used by the keep-out test of step 3.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

__all__ = ["Box", "clip_segments", "merge_close_points", "segment_point_distance"]


@dataclass(frozen=True, slots=True)
class Box:
    """An axis-aligned rectangle ``[min_x, max_x] × [min_y, max_y]`` in metres."""

    min_x: float
    min_y: float
    max_x: float
    max_y: float

    @property
    def diagonal(self) -> float:
        return float(np.hypot(self.max_x - self.min_x, self.max_y - self.min_y))

    @property
    def corners(self) -> np.ndarray:
        """(4, 2) corners, counter-clockwise from the lower left."""
        return np.array(
            [
                [self.min_x, self.min_y],
                [self.max_x, self.min_y],
                [self.max_x, self.max_y],
                [self.min_x, self.max_y],
            ]
        )

    def contains(self, xy: np.ndarray, tol: float = 0.0) -> np.ndarray:
        """Boolean mask of the rows of ``xy`` inside the box (grown by ``tol``)."""
        xy = np.asarray(xy, dtype=float).reshape(-1, 2)
        return (
            (xy[:, 0] >= self.min_x - tol)
            & (xy[:, 0] <= self.max_x + tol)
            & (xy[:, 1] >= self.min_y - tol)
            & (xy[:, 1] <= self.max_y + tol)
        )

    def snap(self, xy: np.ndarray, tol: float) -> np.ndarray:
        """Copy of ``xy`` with coordinates within ``tol`` of a side moved exactly onto it."""
        out = np.array(xy, dtype=float, copy=True).reshape(-1, 2)
        for col, lo, hi in ((0, self.min_x, self.max_x), (1, self.min_y, self.max_y)):
            v = out[:, col]
            v[np.abs(v - lo) <= tol] = lo
            v[np.abs(v - hi) <= tol] = hi
        return out

    def perimeter_parameter(self, xy: np.ndarray) -> np.ndarray:
        """Arc length along the border, counter-clockwise from the lower-left corner.

        Points are assumed to lie on the border (see :meth:`snap`).
        """
        xy = np.asarray(xy, dtype=float).reshape(-1, 2)
        w, h = self.max_x - self.min_x, self.max_y - self.min_y
        x, y = xy[:, 0] - self.min_x, xy[:, 1] - self.min_y
        bottom = (y == 0.0) & (x < w)
        right = ~bottom & (x == w) & (y < h)
        top = ~bottom & ~right & (y == h) & (x > 0.0)
        s = np.where(
            bottom,
            x,
            np.where(right, w + y, np.where(top, w + h + (w - x), 2 * w + h + (h - y))),
        )
        return s


def clip_segments(a: np.ndarray, b: np.ndarray, box: Box) -> tuple[np.ndarray, np.ndarray]:
    """Clip segments ``a[i]→b[i]`` to ``box`` (Liang-Barsky, all segments at once).

    Returns
    -------
    (ca, cb, keep):
        Clipped end points of the kept segments, and the boolean mask of segments that
        keep a part of positive length inside the box.
    """
    a = np.asarray(a, dtype=float).reshape(-1, 2)
    b = np.asarray(b, dtype=float).reshape(-1, 2)
    d = b - a
    t0 = np.zeros(len(a))
    t1 = np.ones(len(a))
    ok = np.ones(len(a), dtype=bool)
    for p, q in (
        (-d[:, 0], a[:, 0] - box.min_x),
        (d[:, 0], box.max_x - a[:, 0]),
        (-d[:, 1], a[:, 1] - box.min_y),
        (d[:, 1], box.max_y - a[:, 1]),
    ):
        parallel = p == 0.0
        ok &= ~(parallel & (q < 0.0))
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            r = q / p
        t0 = np.where(~parallel & (p < 0.0), np.maximum(t0, r), t0)
        t1 = np.where(~parallel & (p > 0.0), np.minimum(t1, r), t1)
    ok &= t1 > t0
    ca = a + t0[:, None] * d
    cb = a + t1[:, None] * d
    return ca[ok], cb[ok], ok


def merge_close_points(xy: np.ndarray, tol: float) -> tuple[np.ndarray, np.ndarray]:
    """Merge points closer than ``tol`` (transitively) into one representative each.

    The representative of a cluster is its lowest-index member, so the result depends
    only on the input order (deterministic).

    Returns
    -------
    (unique_xy, labels):
        ``unique_xy[labels[i]]`` is the representative of ``xy[i]``; representatives are
        numbered in order of first appearance.
    """
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    n = len(xy)
    if n == 0:
        return xy.copy(), np.zeros(0, dtype=np.intp)
    pairs = cKDTree(xy).query_pairs(r=tol, output_type="ndarray")
    if len(pairs) == 0:
        return xy.copy(), np.arange(n, dtype=np.intp)
    g = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    _, comp = connected_components(g, directed=False)
    # First member of each component, then renumber components by that first member.
    first = np.full(comp.max() + 1, n, dtype=np.intp)
    np.minimum.at(first, comp, np.arange(n))
    order = np.argsort(first, kind="stable")
    rank = np.empty_like(order)
    rank[order] = np.arange(len(order))
    return xy[first[order]], rank[comp].astype(np.intp)


def segment_point_distance(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """Exact distance from point ``c[i]`` to segment ``a[i]b[i]`` (broadcast row-wise)."""
    d = b - a
    dd = np.einsum("ij,ij->i", d, d)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.einsum("ij,ij->i", c - a, d) / dd
    t = np.clip(np.where(dd > 0.0, t, 0.0), 0.0, 1.0)
    closest = a + t[:, None] * d
    return np.hypot(*(c - closest).T)
