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

Direct legs (not in the paper, opt-in through ``PlannerParams.direct_legs``):
:func:`direct_edges` joins each anchor straight to its ``DIRECT_FACTOR · m`` nearest other
anchors, so a target 2 km away over open ground is reached by its straight segment
instead of a detour over Voronoi vertices. Decisions:

* ``k_direct = DIRECT_FACTOR · m`` (6 with the default ``m = 3``): twice the anchor's
  waypoint degree, so the direct legs offer about as many ways out of an anchor as the
  waypoints do, without the O(A²) edges of joining every anchor pair.
* No UAV↔UAV edges (a start-to-start leg is never a useful mission leg), so a UAV
  start's candidates are targets only; a target's candidates are all other anchors.
* "Nearest" means nearest *admissible* (clear of every keep-out circle, the same
  :func:`~missionplan.graph.risk.keepout_pairs` test as every edge), looked for among the
  ``CANDIDATE_FACTOR · k_direct`` nearest partners only: no fall-back scan, because a
  missing direct leg costs only optimality (the waypoint edges still connect the anchor).
* The edges are undirected and deduplicated (an edge chosen by both its ends appears once,
  ``(lower anchor index, higher anchor index)``).
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from missionplan.graph.risk import keepout_pairs

__all__ = ["CANDIDATE_FACTOR", "DIRECT_FACTOR", "anchor_edges", "direct_edges"]

CANDIDATE_FACTOR = 4
DIRECT_FACTOR = 2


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


def _nearest_partners(query_xy: np.ndarray, partner_xy: np.ndarray, k: int) -> np.ndarray:
    """(Q, k') indices of the k' = min(k, P) nearest partners of each query, nearest first."""
    kk = min(k, len(partner_xy))
    if kk == 0 or len(query_xy) == 0:
        return np.zeros((len(query_xy), 0), np.intp)
    _, idx = cKDTree(partner_xy).query(query_xy, k=kk)
    return np.asarray(idx, dtype=np.intp).reshape(len(query_xy), kk)


def direct_edges(
    anchor_xy: np.ndarray,
    n_uavs: int,
    k_direct: int,
    threat_xy: np.ndarray,
    radius: np.ndarray,
) -> np.ndarray:
    """Straight anchor↔anchor edges clear of every keep-out circle (not in the paper).

    Each anchor keeps its ``k_direct`` nearest admissible partners among its
    ``CANDIDATE_FACTOR · k_direct`` nearest ones (UAV starts partner with targets only).

    Parameters
    ----------
    anchor_xy:
        (A, 2) anchor positions (UAV starts first, then targets).
    n_uavs:
        Number of UAV starts at the head of ``anchor_xy``.
    k_direct:
        Direct legs kept per anchor (the caller uses ``DIRECT_FACTOR · m``).
    threat_xy, radius:
        Threat positions and keep-out radii.

    Returns
    -------
    numpy.ndarray
        (k, 2) int pairs ``(i, j)`` of anchor indices with ``i < j`` and not both UAV
        starts, unique, sorted lexicographically.
    """
    n_a = len(anchor_xy)
    targets = anchor_xy[n_uavs:]
    n_c = CANDIDATE_FACTOR * k_direct
    # UAV starts: candidates among the targets only (no UAV↔UAV legs).
    u_idx = _nearest_partners(anchor_xy[:n_uavs], targets, n_c) + n_uavs
    # Targets: candidates among all anchors; one extra for the target itself.
    t_idx = _nearest_partners(targets, anchor_xy, n_c + 1)
    blocks = []
    for first, idx in ((0, u_idx), (n_uavs, t_idx)):
        q, kk = idx.shape
        if q == 0 or kk == 0:
            continue
        rows = np.repeat(np.arange(first, first + q, dtype=np.intp), kk).reshape(q, kk)
        ok = idx != rows
        flat_ok = _admissible(anchor_xy, anchor_xy, rows.ravel(), idx.ravel(), threat_xy, radius)
        take = _first_m(ok & flat_ok.reshape(q, kk), k_direct)
        blocks.append(np.column_stack([rows[take], idx[take]]))
    if not blocks or n_a < 2:
        return np.zeros((0, 2), dtype=np.intp)
    pairs = np.sort(np.vstack(blocks), axis=1)
    return np.unique(pairs, axis=0).astype(np.intp)
