"""Method 1, Target Equalization (TE), paper §1.3.

Cycles of steps Ia-Ic until every target is assigned, so UAV target counts differ by at
most one (except for UAVs that cannot reach the remaining targets):

* **Ia** every UAV still waiting in the current cycle picks its best available target:
  the lowest leg cost from its current last node (ties: lowest target index).
* **Ib** several UAVs picking one target: the lowest cost wins (ties: lowest UAV index).
* **Ic** the losers pick again among the targets still available, until each UAV got a
  target in this cycle or no targets are left.

A UAV whose remaining targets are all at ``inf`` cost sits the cycle out (it is skipped).
"""

from __future__ import annotations

import numpy as np

from missionplan.assign.cost import Routes
from missionplan.assign.state import AssignmentState, run_assignment
from missionplan.graph.fpg import FeasiblePathsGraph
from missionplan.scenario.params import PlannerParams

__all__ = ["target_equalization", "te_cycle"]


def te_cycle(state: AssignmentState) -> None:
    """One cycle of TE (steps Ia-Ic): each reachable UAV gets at most one new target."""
    waiting = np.arange(state.n_uavs)
    while waiting.size and state.n_available:
        # Ia: each waiting UAV's best available target.
        cost = state.costs(waiting)
        best = np.argmin(cost, axis=1)
        best_cost = cost[np.arange(waiting.size), best]
        live = np.isfinite(best_cost)
        waiting, best, best_cost = waiting[live], best[live], best_cost[live]
        if not waiting.size:
            break
        # Ib: order by (cost, UAV index); the first proposal for each target wins.
        order = np.lexsort((waiting, best_cost))
        _, first = np.unique(best[order], return_index=True)
        winners = order[np.sort(first)]
        for k in winners:
            state.append(int(waiting[k]), int(best[k]), float(best_cost[k]))
        # Ic: losers try again within this cycle.
        waiting = np.delete(waiting, winners)


def target_equalization(fpg: FeasiblePathsGraph, params: PlannerParams) -> Routes:
    """Assign every target by TE (step I: repeat cycles Ia-Ic until all are assigned).

    Raises
    ------
    missionplan.errors.PlanningError
        If some target cannot be reached by any UAV.
    """
    return run_assignment(fpg, params.return_home, _te_cycles)


def _te_cycles(state: AssignmentState) -> None:
    """TE cycles until no target is available."""
    while state.n_available:
        te_cycle(state)
