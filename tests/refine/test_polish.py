"""Tests of the min-max polish local search (not in the paper): invariants and hand cases."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from missionplan.assign import assign
from missionplan.assign.cost import route_lengths
from missionplan.graph.euclidean import euclidean_fpg
from missionplan.refine import refine
from missionplan.refine.polish import polish
from missionplan.refine.polish_intra import best_or_opt, best_two_opt
from missionplan.refine.polish_objective import improves, others_max
from missionplan.refine.polish_paths import augmented_costs, path_length
from missionplan.scenario.params import PlannerParams

OPEN = PlannerParams(return_home=False)
HOME = PlannerParams(return_home=True)


def objective(fpg, routes, home: bool) -> tuple[float, float]:
    lengths = route_lengths(fpg, routes, home)
    return float(lengths.max(initial=0.0)), float(lengths.sum())


def test_improves_is_strict_lexicographic_with_no_upward_tolerance() -> None:
    """A lower max, or the same max with a lower sum, improves; ties and rises do not."""
    assert improves(10.0, 30.0, 9.0, 40.0)
    assert improves(10.0, 30.0, 10.0, 29.0)
    assert not improves(10.0, 30.0, 10.0, 30.0)
    assert not improves(10.0, 30.0, 10.0 * (1 + 1e-12), 20.0)
    assert not improves(10.0, 30.0, 10.0, 30.0 * (1 - 1e-12))
    assert not improves(10.0, 30.0, np.nan, np.nan)


def test_others_max_excludes_both_routes() -> None:
    """others_max(l, a)[b] is the longest route that is neither a nor b."""
    out = others_max(np.array([5.0, 9.0, 7.0, 1.0]), 1)
    assert list(out[[0, 2, 3]]) == [7.0, 5.0, 7.0]


@settings(max_examples=40, deadline=None)
@given(
    seed=st.integers(0, 10_000),
    n_uavs=st.integers(1, 5),
    n_targets=st.integers(0, 30),
    method=st.sampled_from(["te", "pe", "two-stage"]),
    home=st.booleans(),
)
def test_never_worse_and_keeps_every_target_once(
    random_fpg, seed: int, n_uavs: int, n_targets: int, method: str, home: bool
) -> None:
    """Polish keeps each target exactly once and never raises max λ (nor (max, Σ))."""
    fpg = random_fpg(seed, n_uavs, n_targets)
    params = PlannerParams(method=method, return_home=home)
    routes = assign(fpg, params)
    out, stats = polish(fpg, routes, params)
    assert len(out) == n_uavs
    assert sorted(t for r in out for t in r) == list(range(n_targets))
    before, after = objective(fpg, routes, home), objective(fpg, out, home)
    assert after[0] <= before[0]
    assert after <= before
    assert stats["capped"] == 0


def test_lowers_the_max_after_two_stage_and_refinement(random_fpg) -> None:
    """On a paper-sized instance (48 targets, 8 UAVs) polish shortens the longest route."""
    fpg = random_fpg(3, 8, 48)
    params = PlannerParams()
    refined, _ = refine(fpg, assign(fpg, params), params, np.random.default_rng(3))
    out, stats = polish(fpg, refined, params)
    assert objective(fpg, out, False)[0] < objective(fpg, refined, False)[0] - 1e-6
    assert stats["relocate"] + stats["swap"] > 0


def test_never_uses_a_missing_leg(fpg_from_cost) -> None:
    """With two FPG components, no target crosses to the other one though it would help."""
    inf = np.inf
    # nodes: UAV 0, UAV 1, targets 0-2 (component of UAV 0), target 3 (component of UAV 1)
    xy = np.array([[0, 0], [1, 0], [0, 5], [0, 6], [0, 7], [1, 1]], dtype=float)
    cost = np.full((6, 6), inf)
    np.fill_diagonal(cost, 0.0)
    for a, b, w in [(0, 2, 5.0), (2, 3, 1.0), (3, 4, 1.0), (0, 4, 7.0), (1, 5, 1.0)]:
        cost[a, b] = cost[b, a] = w
    fpg = fpg_from_cost(2, cost, xy, 1.0)
    out, _ = polish(fpg, [(2, 0, 1), (3,)], OPEN)
    assert sorted(out[0]) == [0, 1, 2] and out[1] == (3,)
    assert np.isfinite(route_lengths(fpg, out, False)).all()
    assert objective(fpg, out, False)[0] == pytest.approx(7.0)  # 5 + 1 + 1, untangled


def test_two_opt_untangles_a_crossing_tour() -> None:
    """A tour over points on a circle, visited crosswise, becomes the circle (the optimum)."""
    angles = np.linspace(0, 2 * np.pi, 9)[:-1]
    pts = np.c_[np.cos(angles), np.sin(angles)] * 10
    fpg = euclidean_fpg(pts[:1], pts[1:])
    tangled = (0, 4, 2, 6, 1, 5, 3)  # targets = circle points 1..7
    d = augmented_costs(fpg.leg_cost)
    path = np.array([0, *(fpg.target_node(t) for t in tangled), 0])
    lengths = np.array([path_length(d, path)])
    assert best_two_opt(d, [path], lengths, 0) is not None
    out, stats = polish(fpg, [tangled], HOME)
    perimeter = 8 * np.linalg.norm(pts[0] - pts[1])
    assert objective(fpg, out, True)[0] == pytest.approx(perimeter)
    assert out[0] in ((0, 1, 2, 3, 4, 5, 6), (6, 5, 4, 3, 2, 1, 0))
    assert stats["two_opt"] >= 1


def test_or_opt_moves_a_misplaced_target_back_in_line() -> None:
    """On a line, a target visited too late is moved to its place by or-opt."""
    fpg = euclidean_fpg(np.array([[0.0, 0.0]]), np.array([[1.0, 0], [2, 0], [3, 0], [4, 0]]))
    d = augmented_costs(fpg.leg_cost)
    path = np.array([0, 1, 3, 4, 2, fpg.n_nodes])  # targets 0, 2, 3, 1, open end
    move = best_or_opt(d, [path], np.array([path_length(d, path)]), 0)
    assert move is not None and move.kind == "or_opt"
    assert list(move.paths[0]) == [0, 1, 2, 3, 4, fpg.n_nodes]
    assert move.max_length == pytest.approx(4.0)


def test_relocate_moves_a_target_from_the_long_route_to_the_short_one() -> None:
    """A far target of the only busy UAV goes to the idle UAV next to it."""
    fpg = euclidean_fpg(
        np.array([[0.0, 0.0], [10.0, 0.0]]), np.array([[1.0, 0.0], [2.0, 0.0], [9.0, 0.0]])
    )
    out, stats = polish(fpg, [(0, 1, 2), ()], OPEN)
    assert out == ((0, 1), (2,))
    assert stats["relocate"] == 1
    assert objective(fpg, out, False) == pytest.approx((2.0, 3.0))


def test_return_home_counts_the_leg_back() -> None:
    """Visiting the near target last saves 9 on an open route but nothing on a closed one."""
    fpg = euclidean_fpg(np.array([[0.0, 0.0]]), np.array([[-1.0, 0.0], [10.0, 0.0]]))
    assert polish(fpg, [(1, 0)], OPEN)[0] == ((0, 1),)
    assert polish(fpg, [(1, 0)], HOME)[0] == ((1, 0),)


def test_is_deterministic_and_idempotent(random_fpg) -> None:
    """Same input, same output; polishing a polished plan changes nothing."""
    fpg = random_fpg(11, 6, 60)
    for params in (OPEN, HOME):
        routes = assign(fpg, params)
        once, stats = polish(fpg, routes, params)
        assert polish(fpg, routes, params) == (once, stats)
        twice, again = polish(fpg, once, params)
        assert twice == once
        assert sum(again[k] for k in ("two_opt", "or_opt", "relocate", "swap")) == 0


def test_needs_one_route_per_uav(random_fpg) -> None:
    """A routes tuple of the wrong length is refused."""
    fpg = random_fpg(0, 2, 3)
    with pytest.raises(ValueError, match="one route per UAV"):
        polish(fpg, [(0, 1, 2)], OPEN)


def test_paper_bench_polished_row_is_the_refined_two_stage_polished() -> None:
    """The bench's opt-in seventh run is never above its instance's refined Two-Stage run."""
    from missionplan.bench.paper import InstanceTask, run_instance
    from missionplan.bench.table import POLISHED

    plain = run_instance(InstanceTask(4, 24))
    rows = run_instance(InstanceTask(4, 24, polish=True))
    assert [r.max_km for r in rows[:6]] == [r.max_km for r in plain]
    by = {(r.method, r.refine): r for r in rows}
    assert len(rows) == 7 and by[(POLISHED, True)].ok
    assert by[(POLISHED, True)].max_km <= by[("two-stage", True)].max_km
