"""Tests of the assign() dispatcher and of properties all three methods share."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from missionplan.assign import ASSIGNERS, assign
from missionplan.errors import PlanningError
from missionplan.graph.euclidean import euclidean_fpg
from missionplan.scenario.params import PlannerParams


@settings(max_examples=60, deadline=None)
@given(
    method=st.sampled_from(sorted(ASSIGNERS)),
    n_uavs=st.integers(1, 6),
    n_targets=st.integers(0, 25),
    seed=st.integers(0, 2**32 - 1),
    home=st.booleans(),
)
def test_every_target_assigned_exactly_once(
    random_fpg, method: str, n_uavs: int, n_targets: int, seed: int, home: bool
) -> None:
    """Each method assigns every target to exactly one UAV, one route per UAV."""
    fpg = random_fpg(seed, n_uavs, n_targets, side=100)
    out = assign(fpg, PlannerParams(method=method, return_home=home))
    assert len(out) == n_uavs
    assert sorted(t for r in out for t in r) == list(range(n_targets))
    assert all(isinstance(t, int) for r in out for t in r)


@pytest.mark.parametrize("method", sorted(ASSIGNERS))
def test_more_uavs_than_targets(method: str) -> None:
    """With 2 targets and 5 UAVs, at most one target per UAV, both assigned."""
    fpg = euclidean_fpg([(i * 10.0, 0.0) for i in range(5)], [(0, 1), (40, 1)])
    out = assign(fpg, PlannerParams(method=method))
    assert max(len(r) for r in out) == 1
    assert out[0] == (0,) and out[4] == (1,)


@pytest.mark.parametrize("method", sorted(ASSIGNERS))
def test_one_uav_gets_nearest_neighbour_tour(method: str) -> None:
    """A single UAV visits all targets in nearest-neighbour order."""
    fpg = euclidean_fpg([(0, 0)], [(3, 0), (1, 0), (2, 0)])
    assert assign(fpg, PlannerParams(method=method)) == ((1, 2, 0),)


@pytest.mark.parametrize("method", sorted(ASSIGNERS))
def test_zero_targets(method: str) -> None:
    """No targets gives one empty route per UAV."""
    fpg = euclidean_fpg([(0, 0), (1, 1)], np.empty((0, 2)))
    assert assign(fpg, PlannerParams(method=method)) == ((), ())


@pytest.mark.parametrize("method", sorted(ASSIGNERS))
def test_unreachable_target_raises_naming_it(method: str, fpg_from_cost) -> None:
    """A target in no UAV's FPG component raises PlanningError naming its entry."""
    inf = np.inf
    cost = np.array([[0, 1, inf], [1, 0, inf], [inf, inf, 0]], dtype=float)
    with pytest.raises(PlanningError, match=r"^targets\[1\]: cannot be reached"):
        assign(fpg_from_cost(1, cost), PlannerParams(method=method))


def test_targets_but_no_uav_raises() -> None:
    """Targets with zero UAVs cannot be planned."""
    fpg = euclidean_fpg(np.empty((0, 2)), [(1, 1)])
    with pytest.raises(PlanningError):
        assign(fpg, PlannerParams())


@pytest.mark.parametrize("method", sorted(ASSIGNERS))
def test_deterministic(random_fpg, method: str) -> None:
    """Assignment is a pure function of its inputs."""
    fpg = random_fpg(9, 3, 20, side=9)
    p = PlannerParams(method=method)
    assert assign(fpg, p) == assign(fpg, p)


def test_dispatch_differs_by_method() -> None:
    """The three methods are really dispatched (they disagree on the collinear case)."""
    fpg = euclidean_fpg([(0, 0), (10, 0)], [(1, 0), (2, 0), (3, 0), (4, 0)])
    te = assign(fpg, PlannerParams(method="te"))
    pe = assign(fpg, PlannerParams(method="pe"))
    assert te != pe
