"""The Two Stage method, paper §1.3, eq. (5).

ξ(t) = N_available(t) / N_U. While ξ(t) ≥ θ_ξ (Stage I) a PE step is taken; once
ξ(t) < θ_ξ (Stage II) each assignment is made by :func:`stage_two_step`:

* **I** Ψ = all UAVs, λ* = ∞, i* unset.
* **II** until an assignment is accepted or Ψ is empty: **IIa** pick U_i ∈ Ψ with the
  shortest λ_i(t) (ties: lowest index); **IIb** find its nearest available target and
  λ_i^+(t); if λ_i^+ < λ*, set i* = i *and λ* = λ_i^+*; if λ_i^+ < max_{j∈Ψ} λ_j(t) accept
  the assignment, else remove U_i from Ψ.
* **III** if nothing was accepted, U_{i*} takes its nearest target.

Gaps filled (documented decisions):

* The paper's IIb sets i* but never updates λ*, which would make i* simply the last UAV
  examined. We update λ* too, so i* is the UAV whose assignment yields the shortest
  updated path, "the least bad choice" step III's text asks for.
* PE's step I (one first target per UAV, as TE's first cycle) belongs to Stage I: it runs
  once at the start if ξ(0) ≥ θ_ξ. If ξ(0) < θ_ξ (few targets per UAV) the whole
  assignment is Stage II from the start.
* UAVs whose remaining targets are all at ``inf`` cost are left out of Ψ (they have no
  nearest target). The max in IIb is over the current Ψ, exactly as written.
"""

from __future__ import annotations

import numpy as np

from missionplan.assign.cost import Routes
from missionplan.assign.pe import equalize_paths
from missionplan.assign.state import AssignmentState, run_assignment
from missionplan.graph.fpg import FeasiblePathsGraph
from missionplan.scenario.params import PlannerParams

__all__ = ["two_stage", "stage_two_step"]


def stage_two_step(state: AssignmentState) -> bool:
    """One Stage II assignment (steps I-III); True if step II accepted, False if III ran."""
    psi = [int(i) for i in np.flatnonzero(state.can_reach())]  # I
    best_lam, i_star, t_star, leg_star = np.inf, -1, -1, np.inf
    while psi:  # II
        i = min(psi, key=lambda u: (state.lam[u], u))  # IIa
        j, leg = state.nearest(i)  # IIb
        lam_plus = state.lam_plus(i, j, leg)
        if lam_plus < best_lam:
            best_lam, i_star, t_star, leg_star = lam_plus, i, j, leg
        if lam_plus < max(state.lam[u] for u in psi):
            state.append(i, j, leg)
            return True
        psi.remove(i)
    if i_star < 0:
        raise AssertionError("unreachable target slipped past check_reachable")
    state.append(i_star, t_star, leg_star)  # III
    return False


def two_stage(fpg: FeasiblePathsGraph, params: PlannerParams) -> Routes:
    """Assign every target by the Two Stage method with threshold ``params.theta_xi``.

    Stage I is PE while ξ(t) ≥ θ_ξ (:func:`~missionplan.assign.pe.equalize_paths`);
    ξ never grows, so the rest is Stage II.

    Raises
    ------
    missionplan.errors.PlanningError
        If some target cannot be reached by any UAV.
    """

    def steps(state: AssignmentState) -> None:
        equalize_paths(state, params.theta_xi)  # Stage I
        while state.n_available:
            stage_two_step(state)  # Stage II

    return run_assignment(fpg, params.return_home, steps)
