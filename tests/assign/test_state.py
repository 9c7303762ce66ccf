"""Tests of missionplan.assign.state.check_reachable: the error names the entry and a fix."""

from __future__ import annotations

import numpy as np
import pytest

from missionplan.assign.state import check_reachable
from missionplan.errors import PlanningError
from missionplan.graph.euclidean import euclidean_fpg


def test_unreachable_targets_name_the_first_entry_and_count_the_rest(fpg_from_cost) -> None:
    """Several unreachable targets: the first is the entry, the others are listed."""
    inf = np.inf
    cost = np.full((4, 4), inf)
    np.fill_diagonal(cost, 0.0)
    cost[0, 1] = cost[1, 0] = 1.0
    with pytest.raises(PlanningError) as info:
        check_reachable(fpg_from_cost(1, cost))
    err = info.value
    assert err.entry == "targets[1]"
    assert err.problem.endswith("(1 more: targets[2])")
    assert err.fix and "build_fpg" in err.fix
    assert str(err).startswith("targets[1]: cannot be reached from any UAV start")


def test_no_uav_names_the_uavs_entry() -> None:
    """Targets with no UAV at all point at uavs: with the fix to list one."""
    with pytest.raises(PlanningError) as info:
        check_reachable(euclidean_fpg(np.empty((0, 2)), [(1, 1)]))
    assert info.value.entry == "uavs"
    assert info.value.fix == "list at least one UAV under uavs:"


def test_reachable_targets_pass(fpg_from_cost) -> None:
    """A connected FPG raises nothing."""
    cost = np.array([[0.0, 1.0, 2.0], [1.0, 0.0, 1.0], [2.0, 1.0, 0.0]])
    check_reachable(fpg_from_cost(1, cost))
