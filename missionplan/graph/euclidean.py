"""A complete straight-line feasible paths graph, for threat-free problems.

The paper's §2 figures note "Distances are Euclidean": assignment and refinement then run
on a complete FPG whose every edge is the straight segment between two nodes, with zero
risk. The same graph serves threat-free scenarios, unit tests and the min-max mTSP
benchmark (``benchmarks/bench_mtsp.py``).

Gap filled: θ_e (refinement's potential-point-of-exchange radius) has no graph to derive it
from here. Its default is ``2 ×`` the median nearest-neighbour distance over all nodes
(UAV starts and targets): scale-free, so the same rule works in metres or TSPLIB units, and
large enough that a typical vertex has a few PPE partners on neighbouring paths. Coincident
nodes (several UAVs at one depot) are ignored when taking that median; if every node
coincides the radius falls back to 1.0. θ_r, θ_d, θ_t and θ_p are ``inf`` (nothing is
thresholded away).
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping

import numpy as np
from scipy.spatial import cKDTree
from scipy.spatial.distance import cdist

from missionplan.graph.fpg import FeasiblePathsGraph, Thresholds

__all__ = ["euclidean_fpg", "default_theta_e"]

_THETA_E_FACTOR = 3.0


class _StraightEdges(Mapping[tuple[int, int], np.ndarray]):
    """``edge_paths`` of a complete straight-line graph, made on demand.

    A complete graph on N nodes has N(N-1)/2 edges; storing a (2, 2) array for each
    would cost hundreds of MB at benchmark sizes, so the two end points are sliced
    from ``node_xy`` when asked for.
    """

    def __init__(self, node_xy: np.ndarray) -> None:
        self._xy = node_xy
        self._n = len(node_xy)

    def __getitem__(self, key: tuple[int, int]) -> np.ndarray:
        p, q = key
        if not (0 <= p < q < self._n):
            raise KeyError(key)
        return self._xy[[p, q]].copy()

    def __iter__(self) -> Iterator[tuple[int, int]]:
        for p in range(self._n):
            for q in range(p + 1, self._n):
                yield (p, q)

    def __len__(self) -> int:
        return self._n * (self._n - 1) // 2


def default_theta_e(node_xy: np.ndarray) -> float:
    """θ_e default: 3 × the median distance from a node to its nearest distinct node."""
    xy = np.unique(np.asarray(node_xy, dtype=float).reshape(-1, 2), axis=0)
    if len(xy) < 2:
        return 1.0
    d, _ = cKDTree(xy).query(xy, k=2)
    return float(_THETA_E_FACTOR * np.median(d[:, 1]))


def euclidean_fpg(
    uav_xy: np.ndarray,
    target_xy: np.ndarray,
    *,
    theta_e: float | None = None,
) -> FeasiblePathsGraph:
    """Complete FPG with straight-line edges between every pair of nodes.

    Parameters
    ----------
    uav_xy:
        (N_U, 2) UAV start positions; they become FPG nodes ``0 .. N_U-1``.
    target_xy:
        (N_T, 2) target positions; they become nodes ``N_U .. N_U+N_T-1``.
    theta_e:
        Exchange radius stored in the thresholds; ``None`` uses :func:`default_theta_e`.

    Returns
    -------
    FeasiblePathsGraph
        ``edge_cost`` is the Euclidean distance matrix (so ``leg_cost`` equals it, up to
        rounding, by the triangle inequality), ``edge_risk`` is zero and each edge path
        is its two end points.
    """
    uav = np.asarray(uav_xy, dtype=float).reshape(-1, 2)
    tgt = np.asarray(target_xy, dtype=float).reshape(-1, 2)
    xy = np.vstack([uav, tgt])
    if not np.isfinite(xy).all():
        raise ValueError("node coordinates must be finite")
    cost = cdist(xy, xy)
    if theta_e is None:
        theta_e = default_theta_e(xy)
    elif not (np.isfinite(theta_e) and theta_e > 0):
        raise ValueError(f"theta_e must be a positive number, got {theta_e!r}")
    inf = float("inf")
    return FeasiblePathsGraph(
        n_uavs=len(uav),
        n_targets=len(tgt),
        node_xy=xy,
        edge_cost=cost,
        edge_risk=np.zeros_like(cost),
        edge_paths=_StraightEdges(xy),
        thresholds=Thresholds(
            theta_r=inf, theta_d=inf, theta_t=inf, theta_p=inf, theta_e=float(theta_e)
        ),
    )
