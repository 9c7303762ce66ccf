"""The feasible paths graph F (paper §1.2, step 6): the contract between graph and assignment.

Nodes ``0 .. n_uavs-1`` are the UAV starts, nodes ``n_uavs .. n_uavs+n_targets-1`` the
targets, in scenario order. An FPG edge (p, q) exists where a REG path P between p and q
has λ_P ≤ θ_p; it carries λ_P (eq. 3), ρ_P (eq. 4) and the REG polyline behind it.

Gap filled: the paper notes that exchanges "require a local search on the FPG because the
graph is not fully connected". We make that search explicit once: ``leg_cost`` is the
shortest-path closure of the FPG edges (every hop itself a feasible REG path, so every
hop's risk stays under θ_r), and ``leg_polyline`` joins the hops. Two nodes in different
FPG components have ``leg_cost = inf``: such a leg is infeasible and is never chosen.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

__all__ = ["Thresholds", "WaypointGraph", "FeasiblePathsGraph"]


@dataclass(frozen=True, slots=True)
class Thresholds:
    """The thresholds in force when the FPG was accepted, and how many relaxations it took."""

    theta_r: float
    theta_d: float
    theta_t: float
    theta_p: float
    theta_e: float
    relaxations: int = 0

    def as_dict(self) -> dict[str, float | int]:
        return {
            "theta_r": self.theta_r,
            "theta_d": self.theta_d,
            "theta_t": self.theta_t,
            "theta_p": self.theta_p,
            "theta_e": self.theta_e,
            "relaxations": self.relaxations,
        }


@dataclass(frozen=True, eq=False)
class WaypointGraph:
    """The augmented waypoint graph G_W (steps 1-3) with the REG mask of step 4.

    ``xy`` holds every node: Voronoi/border waypoints first, then the UAV starts, then the
    targets (``node_offset_uav``, ``node_offset_target`` say where each block starts).
    ``edges`` is (E, 2) int node pairs, ``length`` and ``risk`` per edge (eq. 2), and
    ``kept`` the REG mask (risk ≤ θ_r and clear of every keep-out circle).
    """

    xy: np.ndarray
    edges: np.ndarray
    length: np.ndarray
    risk: np.ndarray
    kept: np.ndarray
    node_offset_uav: int
    node_offset_target: int


@dataclass(frozen=True, eq=False)
class FeasiblePathsGraph:
    """F ≡ {V_F, E_F}; see the module docstring for the node numbering."""

    n_uavs: int
    n_targets: int
    node_xy: np.ndarray
    edge_cost: np.ndarray
    edge_risk: np.ndarray
    edge_paths: Mapping[tuple[int, int], np.ndarray]
    thresholds: Thresholds
    waypoint_graph: WaypointGraph | None = None
    timings: Mapping[str, float] = field(default_factory=dict)
    leg_cost: np.ndarray = field(init=False)
    _pred: np.ndarray = field(init=False, repr=False)

    def __post_init__(self) -> None:
        from scipy.sparse import csr_array
        from scipy.sparse.csgraph import shortest_path

        n = self.n_uavs + self.n_targets
        cost = np.asarray(self.edge_cost, dtype=float)
        if cost.shape != (n, n):
            raise ValueError(f"edge_cost must be ({n}, {n}), got {cost.shape}")
        # Sparse input: explicit zeros stay edges (coincident nodes), inf means no edge.
        rows, cols = np.nonzero(np.isfinite(cost) & ~np.eye(n, dtype=bool))
        graph = csr_array((cost[rows, cols], (rows, cols)), shape=(n, n))
        dist, pred = shortest_path(graph, method="D", directed=False, return_predecessors=True)
        object.__setattr__(self, "leg_cost", dist)
        object.__setattr__(self, "_pred", pred)

    # ---- node numbering -------------------------------------------------------------
    @property
    def n_nodes(self) -> int:
        return self.n_uavs + self.n_targets

    def uav_node(self, i: int) -> int:
        return i

    def target_node(self, j: int) -> int:
        return self.n_uavs + j

    # ---- legs -------------------------------------------------------------------------
    def hops(self, a: int, b: int) -> list[int]:
        """FPG nodes from ``a`` to ``b`` along the leg (both included)."""
        if a == b:
            return [a]
        if not np.isfinite(self.leg_cost[a, b]):
            raise ValueError(f"FPG nodes {a} and {b} are not connected")
        out = [b]
        while out[-1] != a:
            out.append(int(self._pred[a, out[-1]]))
        return out[::-1]

    def edge_polyline(self, p: int, q: int) -> np.ndarray:
        """REG polyline of FPG edge (p, q), oriented from p to q."""
        if p < q:
            return self.edge_paths[(p, q)]
        return self.edge_paths[(q, p)][::-1]

    def leg_polyline(self, a: int, b: int) -> np.ndarray:
        """(k, 2) polyline flown from node ``a`` to node ``b``, both endpoints included."""
        hops = self.hops(a, b)
        if len(hops) == 1:
            return self.node_xy[[a]].copy()
        parts = [self.edge_polyline(p, q) for p, q in zip(hops[:-1], hops[1:], strict=True)]
        return np.vstack([parts[0], *[pt[1:] for pt in parts[1:]]])

    def leg_risk(self, a: int, b: int) -> float:
        """ρ of the leg from ``a`` to ``b``: the largest edge risk along its hops (eq. 4)."""
        h = self.hops(a, b)
        er = self.edge_risk
        return max((float(er[p, q]) for p, q in zip(h[:-1], h[1:], strict=True)), default=0.0)
