"""Step 2 of the paper (§1.2): the augmented waypoint graph G_W (AWG).

Every target joins its ``m`` nearest waypoints by straight edges. Gaps filled:

* UAV starts join the same way as targets (the paper's step 5 searches paths *from each
  UAV*, so a start must be a graph node too).
* An edge that enters a keep-out circle (:func:`missionplan.graph.risk.keepout_pairs`) is
  not admissible, so each anchor takes the ``m`` nearest *admissible* waypoints: a cKDTree
  query asks for ``CANDIDATE_FACTOR · m`` candidates first; anchors left short are
  re-examined against every waypoint.
* If fewer than ``m`` admissible waypoints exist, the anchor joins all the admissible ones
  it has (possibly none: the caller reports a target walled in by keep-out circles).
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from missionplan.graph.risk import keepout_pairs

__all__ = ["CANDIDATE_FACTOR", "anchor_edges"]

CANDIDATE_FACTOR = 4


def _admissible(
    anchor_xy: np.ndarray,
    wp_xy: np.ndarray,
    rows: np.ndarray,
    cols: np.ndarray,
    threat_xy: np.ndarray,
    radius: np.ndarray,
) -> np.ndarray:
    blocked = np.zeros(len(rows), dtype=bool)
    pairs = keepout_pairs(anchor_xy[rows], wp_xy[cols], threat_xy, radius)
    blocked[pairs[:, 0]] = True
    return ~blocked


def _first_m(ok: np.ndarray, m: int) -> np.ndarray:
    """Mask of the first ``m`` True entries of each row of ``ok``."""
    return ok & (np.cumsum(ok, axis=1) <= m)


def anchor_edges(
    wp_xy: np.ndarray,
    anchor_xy: np.ndarray,
    m: int,
    threat_xy: np.ndarray,
    radius: np.ndarray,
) -> np.ndarray:
    """Edges from each anchor to its ``m`` nearest admissible waypoints.

    Parameters
    ----------
    wp_xy:
        (W, 2) waypoint positions.
    anchor_xy:
        (A, 2) anchor positions (UAV starts, then targets).
    m:
        Waypoints per anchor (paper's ``m``).
    threat_xy, radius:
        Threat positions and keep-out radii.

    Returns
    -------
    numpy.ndarray
        (k, 2) int pairs ``(anchor index, waypoint index)``, sorted by anchor then by
        distance (ties by waypoint index), at most ``m`` per anchor.
    """
    n_wp, n_a = len(wp_xy), len(anchor_xy)
    if n_wp == 0 or n_a == 0:
        return np.zeros((0, 2), dtype=np.intp)
    tree = cKDTree(wp_xy)
    k = min(n_wp, CANDIDATE_FACTOR * m)
    _, idx = tree.query(anchor_xy, k=k)
    idx = np.asarray(idx, dtype=np.intp).reshape(n_a, k)
    rows = np.repeat(np.arange(n_a, dtype=np.intp), k)
    ok = _admissible(anchor_xy, wp_xy, rows, idx.ravel(), threat_xy, radius).reshape(n_a, k)
    take = _first_m(ok, m)
    short = np.flatnonzero(take.sum(axis=1) < m) if k < n_wp else np.zeros(0, np.intp)
    out_rows = [np.repeat(np.arange(n_a), take.sum(axis=1))]
    out_cols = [idx[take]]
    if len(short):
        # Re-examine short anchors against every waypoint, nearest first.
        d = np.hypot(
            anchor_xy[short, None, 0] - wp_xy[None, :, 0],
            anchor_xy[short, None, 1] - wp_xy[None, :, 1],
        )
        order = np.argsort(d, axis=1, kind="stable")
        r2 = np.repeat(short, n_wp)
        ok2 = _admissible(anchor_xy, wp_xy, r2, order.ravel(), threat_xy, radius)
        take2 = _first_m(ok2.reshape(len(short), n_wp), m)
        keep = ~np.isin(out_rows[0], short)
        out_rows = [out_rows[0][keep], np.repeat(short, take2.sum(axis=1))]
        out_cols = [out_cols[0][keep], order[take2]]
    pairs = np.column_stack([np.concatenate(out_rows), np.concatenate(out_cols)])
    dist = np.hypot(*(anchor_xy[pairs[:, 0]] - wp_xy[pairs[:, 1]]).T)
    return pairs[np.lexsort((pairs[:, 1], dist, pairs[:, 0]))]
