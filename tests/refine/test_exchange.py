"""Tests of the refinement loop: acceptance, invariants, determinism, stopping."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from missionplan.assign import assign
from missionplan.assign.cost import route_lengths
from missionplan.graph.euclidean import euclidean_fpg
from missionplan.refine import more_equal, refine
from missionplan.scenario.params import PlannerParams


def test_more_equal_rule() -> None:
    """Accept a strictly shorter pair maximum, or an equal maximum with a smaller total."""
    assert more_equal((10.0, 4.0), (9.0, 8.0))
    assert not more_equal((10.0, 4.0), (10.0 + 1e-6, 1.0))
    assert more_equal((10.0, 4.0), (10.0, 3.0))
    assert not more_equal((10.0, 4.0), (10.0, 4.0))
    assert not more_equal((10.0, 4.0), (10.0 * (1 - 1e-12), 4.0))
    assert not more_equal((10.0, 4.0), (np.inf, 1.0))


@settings(max_examples=40, deadline=None)
@given(
    seed=st.integers(0, 10_000),
    n_uavs=st.integers(1, 5),
    n_targets=st.integers(0, 30),
    method=st.sampled_from(["te", "pe", "two-stage"]),
    home=st.booleans(),
)
def test_never_increases_max_and_keeps_targets(
    random_fpg, seed: int, n_uavs: int, n_targets: int, method: str, home: bool
) -> None:
    """Refinement keeps each target exactly once and never lengthens the longest path."""
    fpg = random_fpg(seed, n_uavs, n_targets)
    p = PlannerParams(method=method, return_home=home, max_iterations=300)
    routes = assign(fpg, p)
    out, stats = refine(fpg, routes, p, np.random.default_rng(seed))
    assert len(out) == n_uavs
    assert sorted(t for r in out for t in r) == list(range(n_targets))
    before = route_lengths(fpg, routes, home).max(initial=0.0)
    after = route_lengths(fpg, out, home).max(initial=0.0)
    assert after <= before
    assert stats["accepted"] + stats["rejected"] == stats["iterations"]


def test_improves_te_on_paper_sized_instance(random_fpg) -> None:
    """At 48 targets / 8 UAVs refinement shortens TE's max path (paper Fig. 3)."""
    fpg = random_fpg(1, 8, 48)
    p = PlannerParams(method="te")
    routes = assign(fpg, p)
    out, stats = refine(fpg, routes, p, np.random.default_rng(0))
    assert stats["accepted"] > 0
    assert route_lengths(fpg, out, False).max() < route_lengths(fpg, routes, False).max()


def test_same_seed_same_result_other_seed_other_trajectory(random_fpg) -> None:
    """Same seed gives identical routes and stats; other seeds (usually) differ."""
    fpg = random_fpg(2, 6, 40)
    p = PlannerParams(method="te")
    routes = assign(fpg, p)
    a = refine(fpg, routes, p, np.random.default_rng(7))
    b = refine(fpg, routes, p, np.random.default_rng(7))
    assert a == b
    others = [refine(fpg, routes, p, np.random.default_rng(s)) for s in range(8, 12)]
    assert any(o != a for o in others)


def test_iteration_cap_is_respected(random_fpg) -> None:
    """With a window too long to fill, refinement stops exactly at max_iterations."""
    fpg = random_fpg(3, 4, 30)
    p = PlannerParams(max_iterations=37, rejection_window=1000)
    _, stats = refine(fpg, assign(fpg, p), p, np.random.default_rng(0))
    assert stats["iterations"] == 37
    assert stats["stopped_by_cap"] == 1 and stats["stopped_by_window"] == 0


def test_zero_iterations_returns_input(random_fpg) -> None:
    """max_iterations = 0 leaves the routes untouched."""
    fpg = random_fpg(3, 4, 30)
    p = PlannerParams(max_iterations=0)
    routes = assign(fpg, p)
    out, stats = refine(fpg, routes, p, np.random.default_rng(0))
    assert out == routes and stats["iterations"] == 0


def test_rejection_window_stops_early(random_fpg) -> None:
    """A small window with rate 1 stops at the first run of `window` rejections."""
    fpg = random_fpg(4, 4, 30)
    p = PlannerParams(max_iterations=100_000, rejection_window=20, rejection_rate=1.0)
    _, stats = refine(fpg, assign(fpg, p), p, np.random.default_rng(0))
    assert stats["stopped_by_window"] == 1
    assert stats["iterations"] < 100_000
    assert stats["rejected"] >= 20


def test_infeasible_exchange_is_rejected(fpg_from_cost) -> None:
    """An exchange needing a leg between FPG components is rejected, routes unchanged."""
    inf = np.inf
    # nodes: u0, u1, t0 (component of u0), t1 (component of u1); t0 and t1 are close.
    cost = np.array(
        [[0, inf, 10, inf], [inf, 0, inf, 1], [10, inf, 0, inf], [inf, 1, inf, 0]],
        dtype=float,
    )
    xy = np.array([(0, 0), (20, 0), (10, 0), (10.5, 0)])
    fpg = fpg_from_cost(2, cost, xy, 2.0)
    p = PlannerParams(max_iterations=50, rejection_window=1000)
    out, stats = refine(fpg, ((0,), (1,)), p, np.random.default_rng(0))
    assert out == ((0,), (1,))
    assert stats["accepted"] == 0
    assert stats["rejected_infeasible"] == stats["iterations"] == 50


def test_hand_case_moves_target_to_idle_uav() -> None:
    """UAV 0 flies to t0 then far t1; UAV 1 sits next to t1: refinement hands t1 over."""
    fpg = euclidean_fpg([(0, 0), (100, 1)], [(1, 0), (100, 0)], theta_e=2.0)
    p = PlannerParams(max_iterations=200)
    out, stats = refine(fpg, ((0, 1), ()), p, np.random.default_rng(0))
    assert out == ((0,), (1,))
    assert route_lengths(fpg, out, False).tolist() == pytest.approx([1.0, 1.0])


def test_theta_e_override_from_params(random_fpg) -> None:
    """params.theta_e overrides the FPG's θ_e (a tiny radius leaves no PPE at all)."""
    fpg = random_fpg(5, 3, 20)
    p = PlannerParams(theta_e=1e-6)
    routes = assign(fpg, p)
    out, stats = refine(fpg, routes, p, np.random.default_rng(0))
    assert out == routes
    assert stats["ppe_pairs"] == 0 and stats["stopped_no_ppe"] == 1


def test_wrong_route_count_is_refused(random_fpg) -> None:
    """One route per UAV is required."""
    fpg = random_fpg(5, 3, 5)
    with pytest.raises(ValueError):
        refine(fpg, ((0, 1, 2, 3, 4),), PlannerParams(), np.random.default_rng(0))
