"""Partial assignment shared by TE, PE and Two-Stage (paper §1.3).

Internal, mutable bookkeeping used inside one call of an assignment function; nothing of it
escapes (the functions return frozen tuples). It holds each UAV's target list, its last
FPG node, its path length so far and λ_i (path plus the way home when ``return_home``,
see :mod:`missionplan.assign.cost`), and which targets are still available.

"Nearest"/"best"/"closest" available target (TE step Ia, PE step IIb, Two-Stage step IIb)
is the one with the lowest leg cost ``leg_cost[last node, target]``, the paper's reading;
ties go to the lowest target index. The return leg does not influence which target is
nearest, but it is counted in λ_i and λ_i^+, the quantities that are compared.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from missionplan.assign.cost import Routes
from missionplan.errors import PlanningError
from missionplan.graph.fpg import FeasiblePathsGraph

__all__ = ["AssignmentState", "check_reachable", "run_assignment"]


def check_reachable(fpg: FeasiblePathsGraph) -> None:
    """Raise :class:`PlanningError` naming every target no UAV start can reach.

    ``leg_cost`` is a shortest-path closure, so a UAV that can reach a target from its
    start can reach it from any target it has visited: checking the starts once up front
    guarantees every assignment step below finds some UAV for every remaining target.

    The FPG knows no ids, so the entry is ``targets[j]`` (scenario order = file order);
    :func:`missionplan.graph.build.build_fpg` already refuses such scenarios with the
    cause, so this guards hand-built FPGs.
    """
    if fpg.n_targets == 0:
        return
    if fpg.n_uavs == 0:
        raise PlanningError(
            f"no UAV to visit the {fpg.n_targets} target(s)",
            entry="uavs",
            fix="list at least one UAV under uavs:",
        )
    reach = np.isfinite(fpg.leg_cost[: fpg.n_uavs, fpg.n_uavs :]).any(axis=0)
    if not reach.all():
        bad = np.flatnonzero(~reach)
        more = ""
        if len(bad) > 1:
            listed = ", ".join(f"targets[{int(j)}]" for j in bad[1:6])
            more = f" ({len(bad) - 1} more: {listed}{', ...' if len(bad) > 6 else ''})"
        raise PlanningError(
            f"cannot be reached from any UAV start on the feasible paths graph{more}",
            entry=f"targets[{int(bad[0])}]",
            fix="build the graph with build_fpg, which says why and what to change",
        )


class AssignmentState:
    """Targets assigned so far; see the module docstring."""

    def __init__(self, fpg: FeasiblePathsGraph, return_home: bool) -> None:
        self.leg = fpg.leg_cost
        self.return_home = return_home
        self.n_uavs = fpg.n_uavs
        self.routes: list[list[int]] = [[] for _ in range(fpg.n_uavs)]
        self.last = np.arange(fpg.n_uavs)
        self.path_len = np.zeros(fpg.n_uavs)
        self.lam = np.zeros(fpg.n_uavs)
        self.available = np.ones(fpg.n_targets, dtype=bool)
        self.target_nodes = fpg.n_uavs + np.arange(fpg.n_targets)

    @property
    def n_available(self) -> int:
        return int(self.available.sum())

    def xi(self) -> float:
        """ξ(t) = N_available(t) / N_U (eq. 5)."""
        return self.n_available / self.n_uavs

    def costs(self, uavs: np.ndarray) -> np.ndarray:
        """(len(uavs), N_T) leg costs from each UAV's last node; ``inf`` where taken."""
        c = self.leg[np.ix_(self.last[uavs], self.target_nodes)]
        return np.where(self.available, c, np.inf)

    def nearest(self, uav: int) -> tuple[int, float]:
        """The nearest available target of ``uav`` and its leg cost (``inf`` if none)."""
        c = self.costs(np.array([uav]))[0]
        j = int(np.argmin(c))
        return j, float(c[j])

    def lam_plus(self, uav: int, target: int, leg: float) -> float:
        """λ_i^+: λ_i after appending ``target`` reached over a leg of cost ``leg``."""
        home = self.leg[self.target_nodes[target], uav] if self.return_home else 0.0
        return float(self.path_len[uav] + leg + home)

    def append(self, uav: int, target: int, leg: float) -> None:
        """Give ``target`` to ``uav`` (PE step IIc: update its cumulative length)."""
        self.lam[uav] = self.lam_plus(uav, target, leg)
        self.path_len[uav] += leg
        self.routes[uav].append(int(target))
        self.last[uav] = self.target_nodes[target]
        self.available[target] = False

    def can_reach(self) -> np.ndarray:
        """Boolean per UAV: some available target is at finite cost from its last node."""
        if self.n_available == 0:
            return np.zeros(self.n_uavs, dtype=bool)
        return np.isfinite(self.costs(np.arange(self.n_uavs))).any(axis=1)

    def result(self) -> Routes:
        return tuple(tuple(r) for r in self.routes)


def run_assignment(
    fpg: FeasiblePathsGraph, return_home: bool, steps: Callable[[AssignmentState], None]
) -> Routes:
    """Check reachability, run ``steps`` on a fresh state, return the frozen routes.

    The frame every method (TE, PE, Two-Stage) shares: ``steps`` must assign every target.

    Raises
    ------
    missionplan.errors.PlanningError
        If some target cannot be reached by any UAV (:func:`check_reachable`).
    """
    check_reachable(fpg)
    state = AssignmentState(fpg, return_home)
    steps(state)
    return state.result()
