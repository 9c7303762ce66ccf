"""Tests of missionplan.graph.reduce (step 4, the REG, and the bottleneck risk)."""

from __future__ import annotations

import numpy as np

from missionplan.graph.reduce import bottleneck_risk, reduced_edge_mask


def test_reg_keeps_edges_at_or_below_theta_r_and_clear() -> None:
    """Edges above θ_r, blocked edges and infinite-risk edges leave the REG."""
    risk = np.array([1.0, 2.0, 3.0, np.inf, 0.5])
    blocked = np.array([False, False, False, False, True])
    assert reduced_edge_mask(risk, blocked, 2.0).tolist() == [True, True, False, False, False]


def test_bottleneck_is_the_minimax_risk() -> None:
    """UAV 0 reaches target 3 by 0-1-3 (max 5) or 0-2-3 (max 4): the bottleneck is 4."""
    edges = np.array([[0, 1], [1, 3], [0, 2], [2, 3]])
    risk = np.array([1.0, 5.0, 4.0, 2.0])
    blocked = np.zeros(4, dtype=bool)
    assert bottleneck_risk(4, edges, risk, blocked, np.array([0]), np.array([3])) == 4.0


def test_bottleneck_ignores_unjoinable_targets_and_blocked_edges() -> None:
    """A target no clear edge reaches does not push the bottleneck up."""
    edges = np.array([[0, 1], [1, 2]])
    risk = np.array([3.0, 9.0])
    blocked = np.array([False, True])
    got = bottleneck_risk(3, edges, risk, blocked, np.array([0]), np.array([1, 2]))
    assert got == 3.0


def test_bottleneck_also_joins_every_uav() -> None:
    """A UAV reachable only over a risk-7 edge lifts the bottleneck to 7."""
    edges = np.array([[0, 2], [1, 2]])
    risk = np.array([1.0, 7.0])
    blocked = np.zeros(2, dtype=bool)
    assert bottleneck_risk(3, edges, risk, blocked, np.array([0, 1]), np.array([2])) == 7.0
