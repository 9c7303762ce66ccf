"""Tests of the Two Stage method."""

from __future__ import annotations

import numpy as np
import pytest

from missionplan.assign.state import AssignmentState
from missionplan.assign.two_stage import stage_two_step, two_stage
from missionplan.graph.euclidean import euclidean_fpg
from missionplan.scenario.params import PlannerParams


def test_two_clusters_each_uav_gets_its_cluster() -> None:
    """UAVs at (0,0), (10,0) with two targets above each get exactly their own pair."""
    fpg = euclidean_fpg([(0, 0), (10, 0)], [(0, 1), (10, 1), (0, 2), (10, 2)])
    assert two_stage(fpg, PlannerParams(method="two-stage")) == ((0, 2), (1, 3))


def test_stage_two_accepts_a_uav_below_the_longest_path() -> None:
    """IIb accepts the shortest UAV when λ_i^+ stays below the longest current path."""
    fpg = euclidean_fpg([(0, 0), (100, 0)], [(1, 0), (80, 0), (3, 0)])
    state = AssignmentState(fpg, return_home=False)
    state.append(0, 0, 1.0)  # λ_0 = 1
    state.append(1, 1, 20.0)  # λ_1 = 20
    assert stage_two_step(state) is True
    assert state.result() == ((0, 2), (1,))


def test_stage_two_skips_shortest_uav_whose_option_is_too_long() -> None:
    """The shortest UAV is removed from Ψ when its λ^+ would exceed the longest path."""
    # UAV 0 (λ=1) would reach t2 at λ 1+58=59 > 20: removed; then Ψ={1}, max=20, and
    # UAV 1's λ^+ = 20 + 21 = 41 ≥ 20: removed; step III picks the least bad, UAV 1.
    fpg = euclidean_fpg([(0, 0), (100, 0)], [(1, 0), (80, 0), (59, 0)])
    state = AssignmentState(fpg, return_home=False)
    state.append(0, 0, 1.0)
    state.append(1, 1, 20.0)
    assert stage_two_step(state) is False
    assert state.result() == ((0,), (1, 2))
    assert state.lam[1] == pytest.approx(41.0)


def test_stage_two_fallback_picks_least_bad_not_last_examined() -> None:
    """Step III picks the smallest λ^+ (λ* updated), not the last UAV examined."""
    # All λ=0 at the start: nothing is ever accepted (λ^+ > max λ = 0). The paper's text
    # without the λ* update would choose the last examined UAV (UAV 2, λ^+ = 9).
    fpg = euclidean_fpg([(0, 0), (100, 0), (200, 0)], [(105, 0), (209, 0), (7, 0)])
    state = AssignmentState(fpg, return_home=False)
    assert stage_two_step(state) is False
    assert state.result() == ((), (0,), ())


def test_whole_run_in_stage_two_when_xi_starts_below_threshold(random_fpg) -> None:
    """With θ_ξ above N_T/N_U, Stage II assigns everything and still covers each target."""
    fpg = random_fpg(5, 3, 7, side=50)
    out = two_stage(fpg, PlannerParams(method="two-stage", theta_xi=100.0))
    assert sorted(t for r in out for t in r) == list(range(7))


def test_theta_xi_zero_is_plain_pe(random_fpg) -> None:
    """With θ_ξ = 0, ξ ≥ θ_ξ always holds and Two-Stage reproduces PE exactly."""
    from missionplan.assign.pe import path_equalization

    fpg = random_fpg(11, 4, 30, side=50)
    p = PlannerParams(method="two-stage", theta_xi=0.0)
    assert two_stage(fpg, p) == path_equalization(fpg, p)


def test_two_stage_beats_pe_on_average(random_fpg) -> None:
    """Averaged over seeds, Two-Stage's max path is not worse than PE's (paper Fig. 2)."""
    from missionplan.assign.cost import route_lengths
    from missionplan.assign.pe import path_equalization

    p = PlannerParams()
    ts, pe = [], []
    for seed in range(10):
        fpg = random_fpg(seed, 8, 48)
        ts.append(route_lengths(fpg, two_stage(fpg, p), False).max())
        pe.append(route_lengths(fpg, path_equalization(fpg, p), False).max())
    assert np.mean(ts) < np.mean(pe)
