"""Tests of missionplan.graph.thresholds (start values and relaxation rules)."""

from __future__ import annotations

import numpy as np
import pytest

from missionplan.graph.thresholds import (
    DISTANCE_FACTOR,
    PATH_DETOUR,
    default_theta_e,
    fixed_names,
    relax_distance,
    relax_risk,
    risk_ladder,
    start_thresholds,
)
from missionplan.scenario.params import PlannerParams

UAVS = np.array([[0.0, 0.0], [100.0, 0.0]])
TARGETS = np.array([[0.0, 10.0], [0.0, 30.0], [100.0, 60.0], [50.0, 0.0]])


def test_ladder_is_increasing_quantiles_of_finite_risks() -> None:
    """The θ_r ladder is the distinct 75..100 % quantiles, ignoring inf risks."""
    ladder = risk_ladder(np.array([*np.arange(1.0, 101.0), np.inf]))
    assert np.all(np.diff(ladder) > 0)
    assert ladder[0] == pytest.approx(np.quantile(np.arange(1.0, 101.0), 0.75))
    assert ladder[-1] == 100.0


def test_start_values_follow_the_documented_rule() -> None:
    """θ_d, θ_t, θ_p, θ_e start from the nearest-neighbour distances as documented."""
    th = start_thresholds(PlannerParams(phi=2), UAVS, TARGETS, np.array([5.0, 9.0]), 200.0)
    # Farthest target from its nearest UAV: (100, 60) at 60; farthest UAV from a target: 50.
    assert th.theta_d == pytest.approx(60.0)
    # 2nd nearest other target, worst case: (100, 60) → (0, 30) at √(100² + 30²).
    assert th.theta_t == pytest.approx(np.hypot(100.0, 30.0))
    assert th.theta_p == pytest.approx(PATH_DETOUR * max(th.theta_d, th.theta_t))
    # Nearest distinct node of u1, u2, t1..t4: 10, 50, 10, 20, 50, 50 → median 35, × 3.
    assert th.theta_e == pytest.approx(3 * 35.0)
    assert th.theta_r == 5.0 and th.relaxations == 0


def test_risk_floor_lifts_theta_r_start() -> None:
    """The bottleneck risk floor wins over a lower first ladder rung."""
    th = start_thresholds(PlannerParams(), UAVS, TARGETS, np.array([5.0, 9.0]), 200.0, 7.0)
    assert th.theta_r == 7.0


def test_fixed_values_are_used_as_given() -> None:
    """Thresholds given in params are taken verbatim and reported as fixed."""
    params = PlannerParams(theta_r=1.0, theta_d=2.0, theta_t=3.0, theta_p=4.0, theta_e=5.0)
    th = start_thresholds(params, UAVS, TARGETS, np.array([9.0]), 200.0, 99.0)
    assert (th.theta_r, th.theta_d, th.theta_t, th.theta_p, th.theta_e) == (1, 2, 3, 4, 5)
    assert fixed_names(params) == {"theta_r", "theta_d", "theta_t", "theta_p", "theta_e"}
    assert fixed_names(PlannerParams()) == frozenset()


def test_relax_rules() -> None:
    """θ_r climbs the ladder; distances grow by the factor up to their cap, then stop."""
    ladder = np.array([1.0, 2.0, 4.0])
    assert relax_risk(1.0, ladder) == 2.0
    assert relax_risk(1.5, ladder) == 2.0
    assert relax_risk(4.0, ladder) is None
    assert relax_distance(10.0, 100.0) == 10.0 * DISTANCE_FACTOR
    assert relax_distance(90.0, 100.0) == 100.0
    assert relax_distance(100.0, 100.0) is None


def test_theta_e_ignores_coincident_nodes() -> None:
    """θ_e is 3 × the median nearest *distinct* node distance."""
    uavs = np.array([[0.0, 0.0], [0.0, 0.0]])
    targets = np.array([[3.0, 4.0], [3.0, 4.0], [3.0, 8.0]])
    # Distinct nodes (0,0), (3,4), (3,8): nearest 5, 4, 4 → median 4.
    assert default_theta_e(uavs, targets) == pytest.approx(12.0)
