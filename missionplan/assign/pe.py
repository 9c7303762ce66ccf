"""Path Equalization (PE), paper §1.3.

* **I** a first target for every UAV, as in TE's first cycle (:func:`te_cycle`).
* **II** until all targets are assigned: **IIa** choose the UAV with the shortest
  cumulative path λ_i so far (ties: lowest index; λ_i includes the way home when
  ``return_home``); **IIb** give it its closest available target; **IIc** update λ_i.

A UAV whose remaining targets are all at ``inf`` cost is skipped in IIa (the next
shortest is taken).
"""

from __future__ import annotations

import numpy as np

from missionplan.assign.cost import Routes
from missionplan.assign.state import AssignmentState, run_assignment
from missionplan.assign.te import te_cycle
from missionplan.graph.fpg import FeasiblePathsGraph
from missionplan.scenario.params import PlannerParams

__all__ = ["equalize_paths", "path_equalization", "pe_step"]


def pe_step(state: AssignmentState) -> None:
    """One PE step II (IIa-IIc): the shortest reachable UAV takes its closest target."""
    for i in np.lexsort((np.arange(state.n_uavs), state.lam)):  # IIa
        j, leg = state.nearest(int(i))  # IIb
        if np.isfinite(leg):
            state.append(int(i), j, leg)  # IIc
            return
    raise AssertionError("unreachable target slipped past check_reachable")


def equalize_paths(state: AssignmentState, theta_xi: float = 0.0) -> None:
    """PE steps I and II while ξ(t) ≥ ``theta_xi`` (eq. 5).

    With the default ``theta_xi = 0`` (ξ ≥ 0 always holds) this is all of PE; with the
    Two Stage threshold it is that method's Stage I. ξ(t) never grows (each step assigns
    one target), so once it drops below ``theta_xi`` Stage I is over for good.
    """
    if state.n_available and state.xi() >= theta_xi:
        te_cycle(state)  # step I
    while state.n_available and state.xi() >= theta_xi:
        pe_step(state)  # step II


def path_equalization(fpg: FeasiblePathsGraph, params: PlannerParams) -> Routes:
    """Assign every target by PE (steps I and II).

    Raises
    ------
    missionplan.errors.PlanningError
        If some target cannot be reached by any UAV.
    """
    return run_assignment(fpg, params.return_home, equalize_paths)
