"""Tests of the FPG contract: node numbering, closure legs, polylines."""

from __future__ import annotations

import math

import numpy as np
import pytest

from missionplan.graph.fpg import FeasiblePathsGraph, Thresholds

INF = math.inf


def _chain_fpg() -> FeasiblePathsGraph:
    """1 UAV at (0,0), targets at (10,0), (20,0), (40,0); edges u-t1, t1-t2, t2-t3 only."""
    xy = np.array([[0.0, 0.0], [10.0, 0.0], [20.0, 0.0], [40.0, 0.0]])
    cost = np.full((4, 4), INF)
    risk = np.full((4, 4), INF)
    paths = {}
    for p, q, r in ((0, 1, 0.1), (1, 2, 0.5), (2, 3, 0.2)):
        cost[p, q] = cost[q, p] = float(np.hypot(*(xy[q] - xy[p])))
        risk[p, q] = risk[q, p] = r
        paths[(p, q)] = xy[[p, q]]
    th = Thresholds(1.0, 100.0, 100.0, 100.0, 5.0)
    return FeasiblePathsGraph(1, 3, xy, cost, risk, paths, th)


def test_leg_cost_is_the_shortest_path_closure() -> None:
    """A leg between nodes with no direct edge costs the sum of the hops between them."""
    f = _chain_fpg()
    assert f.leg_cost[0, 3] == pytest.approx(40.0)
    assert f.hops(0, 3) == [0, 1, 2, 3]


def test_leg_polyline_joins_hops_without_repeating_nodes() -> None:
    """The polyline of a multi-hop leg visits each hop node once, in order."""
    f = _chain_fpg()
    line = f.leg_polyline(3, 0)
    np.testing.assert_allclose(line, [[40, 0], [20, 0], [10, 0], [0, 0]])


def test_leg_risk_is_the_largest_hop_risk() -> None:
    """ρ of a leg is the max edge risk along its hops (eq. 4)."""
    f = _chain_fpg()
    assert f.leg_risk(0, 3) == pytest.approx(0.5)
    assert f.leg_risk(2, 3) == pytest.approx(0.2)


def test_disconnected_nodes_have_infinite_leg_cost() -> None:
    """Nodes in different FPG components cannot be joined and say so."""
    xy = np.array([[0.0, 0.0], [1.0, 0.0], [5.0, 5.0]])
    cost = np.full((3, 3), INF)
    cost[0, 1] = cost[1, 0] = 1.0
    f = FeasiblePathsGraph(
        1, 2, xy, cost, np.zeros((3, 3)), {(0, 1): xy[[0, 1]]}, Thresholds(1, 1, 1, 1, 1)
    )
    assert math.isinf(f.leg_cost[0, 2])
    with pytest.raises(ValueError, match="not connected"):
        f.leg_polyline(0, 2)


def test_zero_length_edge_is_kept() -> None:
    """Coincident nodes joined by a zero-length edge are connected, at cost zero."""
    xy = np.array([[0.0, 0.0], [0.0, 0.0]])
    cost = np.array([[0.0, 0.0], [0.0, 0.0]])
    f = FeasiblePathsGraph(
        1, 1, xy, cost, np.zeros((2, 2)), {(0, 1): xy}, Thresholds(1, 1, 1, 1, 1)
    )
    assert f.leg_cost[0, 1] == 0.0
    assert f.hops(0, 1) == [0, 1]


def test_wrong_cost_shape_is_refused() -> None:
    """An edge_cost matrix that does not match the node count is an error."""
    with pytest.raises(ValueError, match="edge_cost"):
        FeasiblePathsGraph(
            1,
            1,
            np.zeros((2, 2)),
            np.zeros((3, 3)),
            np.zeros((3, 3)),
            {},
            Thresholds(1, 1, 1, 1, 1),
        )
