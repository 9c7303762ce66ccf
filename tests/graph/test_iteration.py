"""Tests of missionplan.graph.iteration (the threshold iteration of §1.2)."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from missionplan.bench.instances import random_instance
from missionplan.errors import ThresholdRelaxedWarning
from missionplan.graph.build import build_fpg
from missionplan.graph.fpg import Thresholds
from missionplan.graph.iteration import candidate_pairs
from missionplan.scenario.model import UAV, Scenario, Target, Threat
from missionplan.scenario.params import PlannerParams


def test_fixed_theta_r_is_never_changed(paper) -> None:
    """A θ_r given in params survives the iteration even when others relax."""
    f = build_fpg(paper, PlannerParams(theta_r=1e-6, theta_t=500.0))
    assert f.thresholds.theta_r == 1e-6
    assert f.thresholds.relaxations >= 1  # θ_d / θ_p had to grow


def test_derived_thresholds_relax_until_phi_holds(paper) -> None:
    """A fixed tight θ_t makes θ_d / θ_p relax until every target has φ edges."""
    f = build_fpg(paper, PlannerParams(phi=5, theta_t=1500.0))
    assert f.thresholds.relaxations >= 1
    assert f.thresholds.theta_t == 1500.0
    deg = np.isfinite(f.edge_cost[f.n_uavs :]).sum(axis=1)
    assert deg.min() >= 5


def test_phi_capped_by_what_can_exist() -> None:
    """One UAV and two targets cannot give φ = 3; the cap is N_U + N_T − 1 = 2, no warning."""
    sc = Scenario(
        uavs=(UAV("u", (0.0, 0.0)),),
        targets=(Target("a", (100.0, 0.0)), Target("b", (0.0, 100.0))),
        threats=(Threat("d", (60.0, 60.0)),),
    )
    with warnings.catch_warnings():
        warnings.simplefilter("error", ThresholdRelaxedWarning)
        f = build_fpg(sc, PlannerParams(phi=3))
    assert np.isfinite(f.edge_cost[1:]).sum(axis=1).tolist() == [2, 2]


def test_max_relaxations_bounds_the_iteration(paper) -> None:
    """The iteration stops after max_relaxations even when φ is not met yet."""
    with pytest.warns(ThresholdRelaxedWarning):
        f = build_fpg(paper, PlannerParams(phi=30, theta_t=900.0, max_relaxations=1))
    assert f.thresholds.relaxations == 1


def test_candidate_pairs_are_step5_pairs() -> None:
    """UAV-target pairs within θ_d and target pairs within θ_t; never UAV-UAV or self."""
    xy = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 5.0], [0.0, 7.0], [0.0, 20.0]])
    d = np.hypot(*(xy[:, None] - xy[None]).transpose(2, 0, 1))
    th = Thresholds(theta_r=1.0, theta_d=6.0, theta_t=2.5, theta_p=1.0, theta_e=1.0)
    cand = candidate_pairs(d, 2, th)
    assert np.array_equal(cand, cand.T)
    pairs = {(int(p), int(q)) for p, q in zip(*np.nonzero(np.triu(cand)), strict=True)}
    assert pairs == {(0, 2), (1, 2), (2, 3)}


@pytest.mark.parametrize(
    ("seed", "n_uavs", "n_targets", "n_threats"),
    [(3, 7, 8, 7), (19, 5, 15, 14), (52, 8, 21, 10), (126, 3, 3, 3), (136, 8, 10, 24)],
)
def test_every_uav_that_can_reach_a_target_gets_an_fpg_edge(
    seed: int, n_uavs: int, n_targets: int, n_threats: int
) -> None:
    """The iteration also relaxes until no UAV is cut off from every target (these seeds were)."""
    sc = random_instance(
        seed, n_targets=n_targets, n_uavs=n_uavs, n_threats=n_threats, size=20_000.0
    )
    fpg = build_fpg(sc, PlannerParams())
    reach = np.isfinite(fpg.leg_cost[:n_uavs, n_uavs:]).any(axis=1)
    assert reach.all()
