"""Step 5 of the paper (§1.2): shortest paths on the REG, their λ_P (eq. 3) and ρ_P (eq. 4).

K = 1 (the default) is the hot path: one multi-source Dijkstra
(:func:`scipy.sparse.csgraph.dijkstra` with ``indices=`` every UAV and target node) gives
the distance from every anchor to every node and the predecessor tree; polylines are walked
out of it afterwards, only for the pairs that become FPG edges.

K > 1: the K shortest loopless paths by Yen's algorithm
(:func:`networkx.shortest_simple_paths` + :func:`itertools.islice`). The FPG holds one edge
per node pair, so the extra paths buy risk, not length: among the K shortest paths with
λ_P ≤ θ_p the edge keeps the one with the least ρ_P (ties: the shorter, then the earlier
found). With K = 1 that is just the shortest path.

Paths may pass over other anchors (a target or a UAV start is an ordinary AWG node); every
edge used is still in the REG, so ρ_P ≤ θ_r holds for every path.
"""

from __future__ import annotations

from itertools import islice

import networkx as nx
import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

__all__ = [
    "EdgeLookup",
    "reg_matrix",
    "shortest_paths",
    "walk_path",
    "path_length",
    "paths_length_risk",
    "k_shortest_paths",
    "least_risk_path",
]

_TINY = np.finfo(float).tiny


class EdgeLookup:
    """Vectorized (u, v) → AWG edge index lookup (undirected) by sorted integer keys."""

    def __init__(self, n_nodes: int, edges: np.ndarray) -> None:
        e = np.sort(np.asarray(edges, dtype=np.int64), axis=1)
        self._n = np.int64(n_nodes)
        keys = e[:, 0] * self._n + e[:, 1]
        self._order = np.argsort(keys, kind="stable")
        self._keys = keys[self._order]

    def __call__(self, u: np.ndarray, v: np.ndarray) -> np.ndarray:
        """Edge indices of node pairs (u[i], v[i]); every pair must be an edge."""
        u = np.asarray(u, dtype=np.int64)
        v = np.asarray(v, dtype=np.int64)
        keys = np.minimum(u, v) * self._n + np.maximum(u, v)
        pos = np.searchsorted(self._keys, keys)
        if len(keys) and (
            np.any(pos >= len(self._keys))
            or np.any(self._keys[np.minimum(pos, len(self._keys) - 1)] != keys)
        ):
            raise KeyError("node pair is not an edge")
        return self._order[pos]


def reg_matrix(
    n_nodes: int, edges: np.ndarray, length: np.ndarray, kept: np.ndarray
) -> csr_matrix:
    """The REG as a sparse upper-triangular weight matrix for csgraph (undirected use).

    Zero-length edges (coincident nodes) get the smallest positive float, because csgraph
    reads a stored zero as "no edge" in some code paths.
    """
    e = np.asarray(edges)[kept]
    w = np.maximum(np.asarray(length, dtype=float)[kept], _TINY)
    lo, hi = np.minimum(e[:, 0], e[:, 1]), np.maximum(e[:, 0], e[:, 1])
    return csr_matrix((w, (lo, hi)), shape=(n_nodes, n_nodes))


def shortest_paths(
    reg: csr_matrix, sources: np.ndarray, limit: float = np.inf
) -> tuple[np.ndarray, np.ndarray]:
    """Multi-source Dijkstra: ``(dist, pred)`` of shape (len(sources), n_nodes).

    ``limit`` stops each search at that distance (nodes beyond it read ``inf``); step 6
    only needs paths up to θ_p, so this bounds the work by the threshold, not the graph.
    """
    dist, pred = dijkstra(
        reg,
        directed=False,
        indices=np.asarray(sources),
        return_predecessors=True,
        limit=limit,
    )
    return np.atleast_2d(dist), np.atleast_2d(pred)


def walk_path(pred_row: np.ndarray, source: int, target: int) -> np.ndarray:
    """Node sequence from ``source`` to ``target`` in one predecessor row (both included)."""
    out = [target]
    node = target
    while node != source:
        node = int(pred_row[node])
        if node < 0:
            raise ValueError(f"node {target} is not reachable from {source}")
        out.append(node)
    return np.asarray(out[::-1], dtype=np.intp)


def path_length(xy: np.ndarray, nodes: np.ndarray) -> float:
    """λ_P (eq. 3): the sum of the path's edge lengths, from the node coordinates."""
    d = np.diff(xy[nodes], axis=0)
    return float(np.hypot(d[:, 0], d[:, 1]).sum())


def paths_length_risk(
    xy: np.ndarray, edge_risk: np.ndarray, lookup: EdgeLookup, paths: list[np.ndarray]
) -> tuple[np.ndarray, np.ndarray]:
    """λ_P (eq. 3) and ρ_P (eq. 4) of many node paths at once (each ≥ 2 nodes)."""
    if not paths:
        return np.zeros(0), np.zeros(0)
    u = np.concatenate([p[:-1] for p in paths])
    v = np.concatenate([p[1:] for p in paths])
    starts = np.concatenate([[0], np.cumsum([len(p) - 1 for p in paths])[:-1]])
    seg = np.hypot(*(xy[v] - xy[u]).T)
    lam = np.add.reduceat(seg, starts)
    rho = np.maximum.reduceat(edge_risk[lookup(u, v)], starts)
    return lam, rho


def k_shortest_paths(graph: nx.Graph, source: int, target: int, k: int) -> list[list[int]]:
    """Up to ``k`` shortest loopless paths by length (Yen), cheapest first."""
    try:
        gen = nx.shortest_simple_paths(graph, source, target, weight="length")
        return [list(p) for p in islice(gen, k)]
    except nx.NetworkXNoPath:
        return []


def least_risk_path(
    paths: list[list[int]],
    xy: np.ndarray,
    edge_risk: np.ndarray,
    lookup: EdgeLookup,
    theta_p: float,
) -> tuple[np.ndarray, float, float] | None:
    """Among ``paths`` with λ_P ≤ θ_p, the one with the least ρ_P (eq. 4).

    Returns ``(nodes, λ_P, ρ_P)``, or ``None`` when no path is short enough.
    """
    best: tuple[float, float, int] | None = None
    chosen: tuple[np.ndarray, float, float] | None = None
    for i, p in enumerate(paths):
        nodes = np.asarray(p, dtype=np.intp)
        lam = path_length(xy, nodes)
        if lam > theta_p:
            continue
        rho = float(edge_risk[lookup(nodes[:-1], nodes[1:])].max(initial=0.0))
        key = (rho, lam, i)
        if best is None or key < best:
            best, chosen = key, (nodes, lam, rho)
    return chosen
