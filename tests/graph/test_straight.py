"""Tests of missionplan.graph.straight (the threat-free FPG)."""

from __future__ import annotations

import numpy as np
import pytest

from missionplan.graph.build import build_fpg
from missionplan.scenario.params import PlannerParams

from .scenarios import small_scenario


def test_no_threats_gives_complete_straight_fpg() -> None:
    """Without threats every UAV-target and target-target pair is one straight segment."""
    f = build_fpg(small_scenario(()), PlannerParams())
    assert len(f.edge_paths) == 2 * 3 + 3
    assert all(len(line) == 2 for line in f.edge_paths.values())
    assert np.all(f.edge_risk[np.isfinite(f.edge_cost)] == 0.0)
    d = np.hypot(*(f.node_xy[0] - f.node_xy[2]))
    assert f.edge_cost[0, 2] == pytest.approx(d)


def test_no_threats_honours_fixed_distance_threshold() -> None:
    """A fixed θ_t bounds the straight target pairs even without threats."""
    f = build_fpg(small_scenario(()), PlannerParams(theta_t=500.0))
    assert (2, 3) in f.edge_paths  # t1-t2: 412 m
    assert (2, 4) in f.edge_paths  # t1-t3: 447 m
    assert (3, 4) not in f.edge_paths  # t2-t3: 825 m
