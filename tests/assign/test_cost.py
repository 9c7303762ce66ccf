"""Tests of the shared route length λ_i."""

from __future__ import annotations

import numpy as np
import pytest

from missionplan.assign.cost import route_length, route_lengths, route_nodes
from missionplan.graph.euclidean import euclidean_fpg


@pytest.fixture
def fpg():
    """UAVs at (0,0) and (10,0); targets at (0,3), (4,3), (10,3)."""
    return euclidean_fpg([(0, 0), (10, 0)], [(0, 3), (4, 3), (10, 3)])


def test_route_nodes_numbering(fpg) -> None:
    """The start is node i and target j is node n_uavs + j."""
    assert route_nodes(fpg, 1, [2, 0]).tolist() == [1, 4, 2]


def test_open_route_length_sums_legs(fpg) -> None:
    """λ_i without return is start→t0→t1: 3 + 4."""
    assert route_length(fpg, 0, [0, 1], return_home=False) == pytest.approx(7.0)


def test_return_home_adds_the_way_back(fpg) -> None:
    """With return_home the leg t1→start (5) is added."""
    assert route_length(fpg, 0, [0, 1], return_home=True) == pytest.approx(12.0)


def test_empty_route_has_zero_length_even_with_return_home(fpg) -> None:
    """A UAV with no targets neither flies nor returns."""
    assert route_length(fpg, 0, [], return_home=True) == 0.0


def test_route_lengths_vector(fpg) -> None:
    """route_lengths gives λ_i per UAV in order."""
    np.testing.assert_allclose(route_lengths(fpg, [(0,), (2,)], False), [3.0, 3.0])


def test_disconnected_leg_is_infinite(fpg_from_cost) -> None:
    """A leg between FPG components makes the route length inf."""
    inf = np.inf
    cost = np.array([[0, 1, inf], [1, 0, inf], [inf, inf, 0]])
    f = fpg_from_cost(1, cost)
    assert route_length(f, 0, [0], False) == 1.0
    assert route_length(f, 0, [0, 1], False) == inf
