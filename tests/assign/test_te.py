"""Tests of Target Equalization (TE)."""

from __future__ import annotations

import numpy as np

from missionplan.assign.cost import route_lengths
from missionplan.assign.state import AssignmentState
from missionplan.assign.te import target_equalization, te_cycle
from missionplan.graph.euclidean import euclidean_fpg
from missionplan.scenario.params import PlannerParams

P = PlannerParams(method="te")


def test_two_clusters_each_uav_gets_its_cluster() -> None:
    """UAVs at (0,0), (10,0) with two targets above each get exactly their own pair."""
    fpg = euclidean_fpg([(0, 0), (10, 0)], [(0, 1), (10, 1), (0, 2), (10, 2)])
    assert target_equalization(fpg, P) == ((0, 2), (1, 3))


def test_counts_differ_by_at_most_one(random_fpg) -> None:
    """TE gives every UAV the same number of targets, up to one."""
    fpg = random_fpg(3, 4, 23, side=100)
    counts = [len(r) for r in target_equalization(fpg, P)]
    assert max(counts) - min(counts) <= 1
    assert sum(counts) == 23


def test_conflict_goes_to_lower_cost() -> None:
    """Both UAVs want the same target; the closer one wins it, the other re-picks (Ic)."""
    # target 0 at x=4 is best for both; UAV 1 at x=5 is closer (1 < 4).
    fpg = euclidean_fpg([(0, 0), (5, 0)], [(4, 0), (20, 0)])
    state = AssignmentState(fpg, return_home=False)
    te_cycle(state)
    assert state.result() == ((1,), (0,))


def test_conflict_tie_goes_to_lower_uav_index() -> None:
    """At equal cost the lower-indexed UAV wins the contested target."""
    fpg = euclidean_fpg([(-1, 0), (1, 0)], [(0, 0), (0, 5)])
    assert target_equalization(fpg, P) == ((0,), (1,))


def test_collinear_te_is_worse_than_pe() -> None:
    """UAVs at 0 and 10, targets at 1..4: TE balances counts (max 7), PE lengths (max 6)."""
    from missionplan.assign.pe import path_equalization

    fpg = euclidean_fpg([(0, 0), (10, 0)], [(1, 0), (2, 0), (3, 0), (4, 0)])
    te = target_equalization(fpg, P)
    pe = path_equalization(fpg, PlannerParams(method="pe"))
    assert te == ((0, 1), (3, 2))
    assert route_lengths(fpg, te, False).max() == 7.0
    assert route_lengths(fpg, pe, False).max() == 6.0


def test_unreachable_uav_is_skipped(fpg_from_cost) -> None:
    """A UAV in another FPG component gets nothing; the others take every target."""
    inf = np.inf
    # nodes: u0, u1 (isolated), t0, t1
    cost = np.array(
        [[0, inf, 1, 2], [inf, 0, inf, inf], [1, inf, 0, 1], [2, inf, 1, 0]], dtype=float
    )
    assert target_equalization(fpg_from_cost(2, cost), P) == ((0, 1), ())
