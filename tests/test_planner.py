"""End-to-end properties of :func:`missionplan.plan` (paper §1.1 problem statement)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from missionplan import UAV, PlannerParams, Scenario, Target, Threat, plan
from missionplan.bench.instances import random_instance
from missionplan.scenario.model import Area

METHODS = ("te", "pe", "two-stage")


def _segment_point_distance(a: np.ndarray, b: np.ndarray, p: np.ndarray) -> float:
    ab = b - a
    denom = float(ab @ ab)
    t = 0.0 if denom == 0 else float(np.clip((p - a) @ ab / denom, 0.0, 1.0))
    return float(np.hypot(*(a + t * ab - p)))


def check_plan(scenario: Scenario, result) -> None:
    """Assert the invariants every plan must satisfy."""
    ids = [t for r in result.routes for t in r.target_ids]
    assert sorted(ids) == sorted(t.id for t in scenario.targets), "each target exactly once"
    by_id = {t.id: np.array(t.position) for t in scenario.targets}
    theta_r = result.thresholds.theta_r
    for uav, route in zip(scenario.uavs, result.routes, strict=True):
        assert route.uav_id == uav.id
        np.testing.assert_allclose(route.polyline[0], uav.start)
        visited = [
            ref
            for kind, ref in zip(route.vertex_kind, route.vertex_ref, strict=True)
            if kind == "target"
        ]
        assert tuple(visited) == route.target_ids, "targets visited in order"
        for kind, ref, xy in zip(route.vertex_kind, route.vertex_ref, route.polyline, strict=True):
            if kind == "target":
                np.testing.assert_allclose(xy, by_id[ref])
        assert route.length == pytest.approx(route.geometric_length(), rel=1e-9, abs=1e-6)
        assert all(r <= theta_r * (1 + 1e-9) for r in route.leg_risks), "no leg above θ_r"
        for d in scenario.threats:
            if d.radius > 0:
                c = np.array(d.position)
                for a, b in zip(route.polyline[:-1], route.polyline[1:], strict=True):
                    assert _segment_point_distance(a, b, c) >= d.radius * (1 - 1e-9)


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("refine", [False, True])
def test_paper_scale_instance_satisfies_every_invariant(method: str, refine: bool) -> None:
    """A 40-threat, 24-target, 8-UAV instance gives a valid plan with every method."""
    sc = random_instance(3, n_targets=24)
    check_plan(sc, plan(sc, PlannerParams(method=method, refine=refine), seed=1))


def _with_keepouts(sc: Scenario, radius: float, every: int = 2) -> Scenario:
    """Every ``every``-th threat gets a keep-out ``radius``; anchors inside (or near) one are dropped."""
    threats = tuple(
        replace(d, radius=radius if i % every == 0 else 0.0) for i, d in enumerate(sc.threats)
    )

    def clear(xy: tuple[float, float]) -> bool:
        return all(
            np.hypot(xy[0] - d.position[0], xy[1] - d.position[1]) > d.radius + 50 for d in threats
        )

    return replace(
        sc,
        threats=threats,
        uavs=tuple(u for u in sc.uavs if clear(u.start)),
        targets=tuple(t for t in sc.targets if clear(t.position)),
    )


def test_keep_out_circles_are_never_entered() -> None:
    """Routes go around keep-out circles placed between the UAV and its targets."""
    sc = _with_keepouts(random_instance(5, n_targets=12), 1500.0, every=3)
    check_plan(sc, plan(sc, seed=0))


def test_refinement_never_lengthens_the_longest_path() -> None:
    """For every method, refinement's max path length is at most the unrefined one."""
    for seed in range(3):
        sc = random_instance(seed, n_targets=32)
        for method in METHODS:
            base = plan(sc, PlannerParams(method=method, refine=False), seed=seed)
            ref = plan(sc, PlannerParams(method=method, refine=True), seed=seed)
            assert ref.max_length <= base.max_length * (1 + 1e-9)


@pytest.mark.parametrize("direct_legs", [False, True])
def test_same_seed_gives_identical_plans(direct_legs: bool) -> None:
    """Planning twice with the same scenario and seed yields the same routes and polylines."""
    sc = random_instance(7, n_targets=24)
    params = PlannerParams(direct_legs=direct_legs)
    a, b = plan(sc, params, seed=4), plan(sc, params, seed=4)
    for ra, rb in zip(a.routes, b.routes, strict=True):
        assert ra.target_ids == rb.target_ids
        np.testing.assert_array_equal(ra.polyline, rb.polyline)


def test_two_uavs_four_targets_no_threats_split_by_cluster() -> None:
    """Two UAVs each beside a cluster of two targets take their own cluster (optimal)."""
    sc = Scenario(
        uavs=(UAV("a", (0.0, 0.0)), UAV("b", (10_000.0, 0.0))),
        targets=(
            Target("a1", (0.0, 1000.0)),
            Target("b1", (10_000.0, 1000.0)),
            Target("a2", (0.0, 2000.0)),
            Target("b2", (10_000.0, 2000.0)),
        ),
    )
    for method in METHODS:
        res = plan(sc, PlannerParams(method=method), seed=0)
        assert res.route("a").target_ids == ("a1", "a2")
        assert res.route("b").target_ids == ("b1", "b2")
        assert res.max_length == pytest.approx(2000.0)


def test_one_threat_between_uav_and_target_is_avoided_with_risk_bounded() -> None:
    """A single weighted threat on the straight line forces a detour whose risk stays under θ_r."""
    sc = Scenario(
        uavs=(UAV("a", (0.0, 0.0)),),
        targets=(Target("t", (10_000.0, 0.0)),),
        threats=(Threat("d", (5000.0, 0.0), radius=1000.0),),
        area=Area(-5000, -5000, 15_000, 5000),
    )
    res = plan(sc, seed=0)
    check_plan(sc, res)
    assert res.max_length > 10_000.0


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    seed=st.integers(0, 10_000),
    n_targets=st.integers(0, 14),
    n_uavs=st.integers(1, 6),
    n_threats=st.integers(0, 12),
    method=st.sampled_from(METHODS),
)
def test_random_scenarios_give_valid_plans(seed, n_targets, n_uavs, n_threats, method) -> None:
    """Any small random scenario (even 0 targets, 0 threats, more UAVs than targets) plans validly."""
    sc = random_instance(
        seed, n_targets=n_targets, n_uavs=n_uavs, n_threats=n_threats, size=20_000.0
    )
    check_plan(sc, plan(sc, PlannerParams(method=method), seed=seed))


def test_routes_stay_inside_the_planning_area() -> None:
    """Every flown point lies inside the scenario's area (the Voronoi graph is clipped to it)."""
    for seed in range(4):
        sc = random_instance(seed, n_targets=24)
        res = plan(sc, seed=seed)
        a = sc.area
        for r in res.routes:
            assert np.all(r.polyline[:, 0] >= a.min_x - 1e-6) and np.all(
                r.polyline[:, 0] <= a.max_x + 1e-6
            )
            assert np.all(r.polyline[:, 1] >= a.min_y - 1e-6) and np.all(
                r.polyline[:, 1] <= a.max_y + 1e-6
            )


# --- opt-in direct legs between anchors (PlannerParams.direct_legs, not in the paper) ---


def _plan_direct(sc: Scenario, seed: int, **params):
    """plan() with direct legs on."""
    return plan(sc, PlannerParams(direct_legs=True, **params), seed=seed)


def test_direct_legs_give_the_straight_line_over_open_ground() -> None:
    """One UAV, one target 2 km away, threats far to the side: straight with direct legs, longer without."""
    sc = Scenario(
        uavs=(UAV("a", (0.0, 0.0)),),
        targets=(Target("t", (2000.0, 0.0)),),
        threats=(
            Threat("d1", (1000.0, 9000.0)),
            Threat("d2", (-4000.0, 10_000.0)),
            Threat("d3", (6000.0, 8000.0), radius=500.0),
        ),
        area=Area(-6000, -4000, 8000, 12_000),
    )
    off = plan(sc, PlannerParams(direct_legs=False), seed=0)
    on = _plan_direct(sc, seed=0)
    check_plan(sc, off)
    check_plan(sc, on)
    assert on.max_length == pytest.approx(2000.0, abs=1e-6)
    assert off.max_length > 2000.0 + 1.0


def test_direct_legs_paper_scale_with_keepouts_satisfy_every_invariant() -> None:
    """A 24-target instance with 1.5 km keep-outs plans validly (risk ≤ θ_r, no circle entered)."""
    sc = _with_keepouts(random_instance(5, n_targets=24), 1500.0)
    check_plan(sc, _plan_direct(sc, seed=0))


@settings(max_examples=10, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    seed=st.integers(0, 10_000),
    n_targets=st.integers(0, 12),
    n_uavs=st.integers(1, 5),
    n_threats=st.integers(1, 12),
    method=st.sampled_from(METHODS),
)
def test_direct_legs_random_scenarios_with_keepouts_give_valid_plans(
    seed, n_targets, n_uavs, n_threats, method
) -> None:
    """Small random scenarios with keep-out circles satisfy every plan invariant with direct legs."""
    sc = _with_keepouts(
        random_instance(
            seed, n_targets=n_targets, n_uavs=n_uavs, n_threats=n_threats, size=20_000.0
        ),
        900.0,
    )
    assume(len(sc.uavs) > 0)
    check_plan(sc, _plan_direct(sc, seed=seed, method=method))
