"""Tests of the straight-line feasible paths graph."""

from __future__ import annotations

import numpy as np
import pytest

from missionplan.graph.euclidean import default_theta_e, euclidean_fpg


def test_leg_costs_are_straight_line_distances() -> None:
    """Every leg cost equals the Euclidean distance between its nodes."""
    fpg = euclidean_fpg([(0, 0), (3, 0)], [(3, 4), (0, 4)])
    assert fpg.leg_cost[0, 2] == pytest.approx(5.0)
    assert fpg.leg_cost[1, 3] == pytest.approx(5.0)
    assert fpg.leg_cost[2, 3] == pytest.approx(3.0)
    assert fpg.n_uavs == 2 and fpg.n_targets == 2


def test_edge_paths_are_the_two_end_points_and_risk_is_zero() -> None:
    """A leg's polyline is its two end points and its risk is zero."""
    fpg = euclidean_fpg([(0, 0)], [(1, 2), (5, 5)])
    np.testing.assert_allclose(fpg.leg_polyline(2, 0), [[5, 5], [0, 0]])
    assert fpg.leg_risk(0, 1) == 0.0
    assert len(fpg.edge_paths) == 3
    assert list(fpg.edge_paths) == [(0, 1), (0, 2), (1, 2)]
    with pytest.raises(KeyError):
        fpg.edge_paths[(2, 1)]


def test_default_theta_e_is_twice_median_nearest_neighbour_distance() -> None:
    """θ_e defaults to 3 × the median nearest-distinct-neighbour distance."""
    xy = np.array([(0, 0), (0, 0), (1, 0), (3, 0), (7, 0)], dtype=float)
    # distinct points 0, 1, 3, 7: nearest distances 1, 1, 2, 4 -> median 1.5
    assert default_theta_e(xy) == pytest.approx(4.5)
    assert euclidean_fpg(xy[:2], xy[2:]).thresholds.theta_e == pytest.approx(4.5)


def test_theta_e_override_and_validation() -> None:
    """An explicit θ_e is stored; a non-positive one is refused."""
    assert euclidean_fpg([(0, 0)], [(1, 1)], theta_e=7.5).thresholds.theta_e == 7.5
    with pytest.raises(ValueError):
        euclidean_fpg([(0, 0)], [(1, 1)], theta_e=0.0)


def test_zero_targets_and_coincident_nodes() -> None:
    """Zero targets and all-coincident UAVs still give a valid graph."""
    fpg = euclidean_fpg([(2, 2), (2, 2)], np.empty((0, 2)))
    assert fpg.n_targets == 0
    assert fpg.leg_cost[0, 1] == 0.0
    assert fpg.thresholds.theta_e == 1.0
