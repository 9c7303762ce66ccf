"""Tests of Path Equalization (PE)."""

from __future__ import annotations

import numpy as np

from missionplan.assign.pe import path_equalization, pe_step
from missionplan.assign.state import AssignmentState
from missionplan.graph.euclidean import euclidean_fpg
from missionplan.scenario.params import PlannerParams

P = PlannerParams(method="pe")


def test_two_clusters_each_uav_gets_its_cluster() -> None:
    """UAVs at (0,0), (10,0) with two targets above each get exactly their own pair."""
    fpg = euclidean_fpg([(0, 0), (10, 0)], [(0, 1), (10, 1), (0, 2), (10, 2)])
    assert path_equalization(fpg, P) == ((0, 2), (1, 3))


def test_step_two_serves_the_shortest_uav() -> None:
    """IIa picks the UAV with the shortest cumulative path, IIb its closest target."""
    fpg = euclidean_fpg([(0, 0), (100, 0)], [(1, 0), (90, 0), (2, 0), (50, 0)])
    state = AssignmentState(fpg, return_home=False)
    state.append(0, 0, 1.0)  # λ_0 = 1
    state.append(1, 1, 10.0)  # λ_1 = 10
    pe_step(state)
    assert state.result() == ((0, 2), (1,))
    assert state.lam.tolist() == [2.0, 10.0]


def test_return_home_counts_in_cumulative_length() -> None:
    """With return_home, λ_i includes the way back, which changes who IIa picks."""
    fpg = euclidean_fpg([(0, 0), (100, 0)], [(10, 0), (100, 8), (100, 0.5), (50, 0)])
    chosen = []
    for home in (False, True):
        state = AssignmentState(fpg, return_home=home)
        state.append(0, 0, 10.0)  # open 10, closed 20
        state.append(1, 1, 8.0)
        state.append(1, 2, 7.5)  # open 15.5, closed 16
        pe_step(state)
        chosen.append(next(i for i, r in enumerate(state.routes) if 3 in r))
    assert chosen == [0, 1]


def test_pe_balances_better_than_te_on_random_instances(random_fpg) -> None:
    """Averaged over random instances PE's max path is below TE's (paper Fig. 2)."""
    from missionplan.assign.cost import route_lengths
    from missionplan.assign.te import target_equalization

    te_max, pe_max = [], []
    for seed in range(20):
        fpg = random_fpg(seed, 8, 48)
        te_max.append(route_lengths(fpg, target_equalization(fpg, P), False).max())
        pe_max.append(route_lengths(fpg, path_equalization(fpg, P), False).max())
    assert np.mean(pe_max) < np.mean(te_max)
