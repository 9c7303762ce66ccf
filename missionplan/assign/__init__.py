"""Assignment of multiple-target paths (paper §1.3): TE, PE and the Two Stage method.

:func:`assign` is the entry point the planner calls; it dispatches on
``params.method``. Every method returns one tuple per UAV (scenario order) of target
indices ``0 .. n_targets-1`` in visiting order, assigns each target exactly once, breaks
ties by the lowest index and raises :class:`missionplan.errors.PlanningError` if a
target cannot be reached by any UAV.
"""

from __future__ import annotations

from collections.abc import Callable

from missionplan.assign.cost import Routes, route_length, route_lengths, route_nodes
from missionplan.assign.pe import path_equalization
from missionplan.assign.te import target_equalization
from missionplan.assign.two_stage import two_stage
from missionplan.graph.fpg import FeasiblePathsGraph
from missionplan.scenario.params import PlannerParams

__all__ = [
    "assign",
    "ASSIGNERS",
    "Routes",
    "route_length",
    "route_lengths",
    "route_nodes",
    "target_equalization",
    "path_equalization",
    "two_stage",
]

ASSIGNERS: dict[str, Callable[[FeasiblePathsGraph, PlannerParams], Routes]] = {
    "te": target_equalization,
    "pe": path_equalization,
    "two-stage": two_stage,
}


def assign(fpg: FeasiblePathsGraph, params: PlannerParams) -> Routes:
    """Target sets and visiting orders for every UAV by ``params.method``.

    Parameters
    ----------
    fpg:
        Feasible paths graph; leg costs are ``fpg.leg_cost``.
    params:
        ``method`` ("te", "pe", "two-stage"), ``theta_xi`` and ``return_home`` are used.

    Raises
    ------
    missionplan.errors.PlanningError
        If some target cannot be reached by any UAV.
    """
    return ASSIGNERS[params.method](fpg, params)
