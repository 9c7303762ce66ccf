"""Tests of missionplan.graph.awg (steps 1-3 put together)."""

from __future__ import annotations

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from missionplan.bench.instances import random_instance
from missionplan.errors import PlanningError
from missionplan.graph.awg import build_awg
from missionplan.graph.geometry import segment_point_distance
from missionplan.scenario.model import Scenario, Threat


def test_waypoint_graph_layout(paper, paper_fpg) -> None:
    """The AWG lists waypoints, then UAV starts, then targets at their exact positions."""
    wg = paper_fpg.waypoint_graph
    np.testing.assert_array_equal(wg.xy[wg.node_offset_uav : wg.node_offset_target], paper.uav_xy)
    np.testing.assert_array_equal(wg.xy[wg.node_offset_target :], paper.target_xy)
    np.testing.assert_array_equal(paper_fpg.node_xy, wg.xy[wg.node_offset_uav :])


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, 10_000), st.floats(50.0, 900.0))
def test_no_reg_edge_enters_a_keepout(seed: int, radius: float) -> None:
    """Property: no edge kept in the REG comes closer to a threat than its keep-out radius."""
    rng = np.random.default_rng(seed)
    base = random_instance(seed % 7, n_targets=6, n_threats=12, n_uavs=2)
    threats = tuple(
        Threat(t.id, t.position, radius=float(radius * rng.uniform(0.2, 1.0)))
        for t in base.threats
    )
    sc = Scenario(base.uavs, base.targets, threats, base.area)
    try:
        awg = build_awg(sc, 3)
    except PlanningError:
        return
    a, b = awg.xy[awg.edges[:, 0]], awg.xy[awg.edges[:, 1]]
    clear = ~awg.blocked
    for t in threats:
        d = segment_point_distance(a[clear], b[clear], np.broadcast_to(t.position, a[clear].shape))
        assert np.all(d >= t.radius)
