"""Route representation shared by the polish moves (not in the paper).

Route ``i`` is the node array ``[s_i, T.., e]``: the FPG node of the UAV start, its target
nodes in visiting order, and an end node ``e``. With ``return_home`` ``e = s_i`` (the leg
home is part of λ_i); without, ``e`` is a virtual node (index ``n_nodes`` of the augmented
matrix from :func:`augmented_costs`) at zero cost from everything, so the last leg costs
nothing. An empty route is ``[s_i, e]`` with λ_i = 0 either way, the semantics of
:func:`missionplan.assign.cost.route_length`. Every route length is then
``D[P[:-1], P[1:]].sum()`` and every move is "cut legs, add legs" on one uniform array.

Leg costs are taken as symmetric (``FeasiblePathsGraph.leg_cost`` is the shortest-path
closure of an undirected graph): that is what lets a reversed segment keep its inner cost.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["Move", "augmented_costs", "path_length", "oriented", "beats"]


@dataclass(frozen=True)
class Move:
    """A chosen move: its kind, predicted (max λ, Σ λ) and the new node arrays it makes."""

    kind: str
    max_length: float
    total_length: float
    paths: dict[int, np.ndarray]


def augmented_costs(leg_cost: np.ndarray) -> np.ndarray:
    """``(n+1, n+1)`` copy of ``leg_cost`` plus the zero-cost virtual end node ``n``."""
    n = len(leg_cost)
    d = np.zeros((n + 1, n + 1))
    d[:n, :n] = leg_cost
    return d


def path_length(d: np.ndarray, path: np.ndarray) -> float:
    """λ of one node array (the sum of its legs)."""
    return float(d[path[:-1], path[1:]].sum())


def oriented(d: np.ndarray, chain: np.ndarray, a: int, b: int) -> np.ndarray:
    """``chain`` or its reverse, whichever is cheaper to fly between nodes ``a`` and ``b``."""
    fwd = d[a, chain[0]] + d[chain[-1], b]
    rev = d[a, chain[-1]] + d[chain[0], b]
    return chain[::-1].copy() if rev < fwd else chain


def beats(a: Move, b: Move | None) -> bool:
    """Is ``a`` lexicographically better than ``b`` (or ``b`` missing)?"""
    return b is None or (a.max_length, a.total_length) < (b.max_length, b.total_length)
