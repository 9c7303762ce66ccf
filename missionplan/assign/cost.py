"""Route length λ_i (paper §1.1), shared by assignment and refinement.

λ_i = Σ_k λ_i^k: the leg costs from the UAV start through its targets in order, each leg
``fpg.leg_cost[a, b]`` (the FPG shortest-path closure, ``inf`` where disconnected). When
``return_home`` is set the leg from the last target back to the start is part of λ_i, here
and therefore in every comparison assignment and refinement make (PE's "shortest
cumulative path", Two-Stage's λ_i^+, refinement's "more equal"). A UAV with no targets
has λ_i = 0 and does not fly home.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from missionplan.graph.fpg import FeasiblePathsGraph

__all__ = ["Routes", "route_nodes", "route_length", "route_lengths"]

Routes = tuple[tuple[int, ...], ...]
"""One tuple per UAV (scenario order) of target indices in visiting order."""


def route_nodes(fpg: FeasiblePathsGraph, uav: int, route: Sequence[int]) -> np.ndarray:
    """FPG nodes ``[s_i, T_{i_1}, .., T_{i_n}]`` of UAV ``uav`` visiting ``route`` (eq. 1)."""
    return np.concatenate(([fpg.uav_node(uav)], fpg.n_uavs + np.asarray(route, dtype=int)))


def route_length(
    fpg: FeasiblePathsGraph, uav: int, route: Sequence[int], return_home: bool
) -> float:
    """λ_i of UAV ``uav`` flying ``route`` (target indices); ``inf`` if a leg is infeasible."""
    if len(route) == 0:
        return 0.0
    nodes = route_nodes(fpg, uav, route)
    if return_home:
        nodes = np.append(nodes, nodes[0])
    return float(fpg.leg_cost[nodes[:-1], nodes[1:]].sum())


def route_lengths(
    fpg: FeasiblePathsGraph, routes: Sequence[Sequence[int]], return_home: bool
) -> np.ndarray:
    """λ_i of every UAV, in UAV order."""
    return np.array(
        [route_length(fpg, i, r, return_home) for i, r in enumerate(routes)], dtype=float
    )
