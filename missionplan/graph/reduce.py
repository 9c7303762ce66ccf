"""Step 4 of the paper (§1.2): the reduced edge graph (REG).

The REG keeps the AWG edges whose risk (eq. 2) is at most θ_r and which enter no keep-out
circle. It is represented as a boolean mask over the AWG's edge list, so relaxing θ_r
(the threshold iteration) never rebuilds the graph. :func:`bottleneck_risk` gives the
least θ_r at which the REG still joins every target to a UAV (the start of θ_r's
relaxation, see :mod:`missionplan.graph.thresholds`).
"""

from __future__ import annotations

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

__all__ = ["reduced_edge_mask", "bottleneck_risk"]


def reduced_edge_mask(risk: np.ndarray, blocked: np.ndarray, theta_r: float) -> np.ndarray:
    """REG mask: ``risk <= theta_r`` and not ``blocked`` by a keep-out circle.

    Parameters
    ----------
    risk:
        (E,) r_pq of each AWG edge, eq. (2); ``inf`` is never kept.
    blocked:
        (E,) True where the edge enters a keep-out circle.
    theta_r:
        θ_r, the risk threshold (m⁻³).
    """
    risk = np.asarray(risk, dtype=float)
    return (risk <= theta_r) & ~np.asarray(blocked, dtype=bool)


def _joined(
    n_nodes: int, edges: np.ndarray, mask: np.ndarray, uavs: np.ndarray, targets: np.ndarray
) -> np.ndarray:
    """Per target, then per UAV: shares a component with some UAV / target in ``edges[mask]``?"""
    e = edges[mask]
    g = coo_matrix((np.ones(len(e)), (e[:, 0], e[:, 1])), shape=(n_nodes, n_nodes))
    _, comp = connected_components(g, directed=False)
    return np.concatenate([np.isin(comp[targets], comp[uavs]), np.isin(comp[uavs], comp[targets])])


def bottleneck_risk(
    n_nodes: int,
    edges: np.ndarray,
    risk: np.ndarray,
    blocked: np.ndarray,
    uavs: np.ndarray,
    targets: np.ndarray,
) -> float:
    """Least θ_r at which every target and UAV that can be joined at all is joined.

        "Joined" means a target shares a REG component with some UAV start (the REG holds a
        path from a UAV to it with every edge risk ≤ θ_r: the minimax path risk), and a UAV
        start with some target. UAVs count too (decision) so that a *derived* θ_r never idles
        a UAV that some θ_r could put to work; a fixed θ_r may leave UAVs without targets.
        Found by bisection over the sorted distinct risks of the clear edges (each step one
        :func:`scipy.sparse.csgraph.connected_components`). Targets walled in by keep-out
        circles, which no θ_r joins, are ignored here and reported by the caller; so are
    walled-in UAVs.

        Returns ``0.0`` when there are no clear edges.
    """
    risk = np.asarray(risk, dtype=float)
    clear = ~np.asarray(blocked, dtype=bool) & np.isfinite(risk)
    levels = np.unique(risk[clear])
    if len(levels) == 0:
        return 0.0
    goal = _joined(n_nodes, edges, clear, uavs, targets)
    lo, hi = 0, len(levels) - 1
    while lo < hi:
        mid = (lo + hi) // 2
        ok = _joined(n_nodes, edges, clear & (risk <= levels[mid]), uavs, targets)
        if np.all(ok | ~goal):
            hi = mid
        else:
            lo = mid + 1
    return float(levels[lo])
