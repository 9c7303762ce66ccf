"""Tests of missionplan.graph.build.build_fpg (paper §1.2 steps 1-6)."""

from __future__ import annotations

import numpy as np
import pytest

from missionplan.errors import UAVIdleWarning
from missionplan.graph.build import build_fpg
from missionplan.scenario.model import UAV, Area, Scenario, Threat
from missionplan.scenario.params import PlannerParams

from .scenarios import ring, small_scenario


def test_polylines_join_the_right_nodes_and_match_costs(paper_fpg) -> None:
    """Each FPG polyline runs from node p to node q and its length is edge_cost."""
    f = paper_fpg
    assert f.edge_paths
    for (p, q), line in f.edge_paths.items():
        assert p < q
        np.testing.assert_array_equal(line[0], f.node_xy[p])
        np.testing.assert_array_equal(line[-1], f.node_xy[q])
        geo = np.hypot(*np.diff(line, axis=0).T).sum()
        assert geo == pytest.approx(f.edge_cost[p, q], rel=1e-12)
        assert f.edge_cost[q, p] == f.edge_cost[p, q]
    finite = np.isfinite(f.edge_cost)
    assert finite.sum() == 2 * len(f.edge_paths)
    assert not finite[: f.n_uavs, : f.n_uavs].any()  # no UAV-UAV edges


def test_fpg_edges_respect_thresholds(paper_fpg) -> None:
    """ρ_P ≤ θ_r, λ_P ≤ θ_p, and UAV/target pairs within θ_d/θ_t (steps 5-6)."""
    f, th = paper_fpg, paper_fpg.thresholds
    finite = np.isfinite(f.edge_cost)
    assert np.all(f.edge_risk[finite] <= th.theta_r)
    assert np.all(f.edge_cost[finite] <= th.theta_p)
    d = np.hypot(*(f.node_xy[:, None] - f.node_xy[None]).transpose(2, 0, 1))
    n_u = f.n_uavs
    assert np.all(d[:n_u][finite[:n_u]] <= th.theta_d)
    assert np.all(d[n_u:, n_u:][finite[n_u:, n_u:]] <= th.theta_t)


def test_edge_risk_is_max_reg_edge_risk_on_the_path(paper_fpg) -> None:
    """edge_risk is ρ_P: the largest eq. (2) risk of the REG edges along the polyline."""
    wg = paper_fpg.waypoint_graph
    key = {tuple(sorted(map(tuple, wg.xy[e]))): r for e, r in zip(wg.edges, wg.risk, strict=True)}
    for (p, q), line in list(paper_fpg.edge_paths.items())[:40]:
        risks = [
            key[tuple(sorted([tuple(a), tuple(b)]))]
            for a, b in zip(line[:-1], line[1:], strict=True)
        ]
        assert paper_fpg.edge_risk[p, q] == max(risks)


def test_reg_has_no_edge_above_theta_r(paper_fpg) -> None:
    """The REG mask keeps only edges with risk ≤ θ_r (step 4)."""
    wg = paper_fpg.waypoint_graph
    assert wg.kept.any()
    assert np.all(wg.risk[wg.kept] <= paper_fpg.thresholds.theta_r)
    assert (wg.risk[~wg.kept] > paper_fpg.thresholds.theta_r).all()


def test_every_target_has_phi_edges_and_a_uav(paper_fpg) -> None:
    """The accepted FPG gives each target ≥ φ edges and a finite leg from some UAV."""
    f = paper_fpg
    deg = np.isfinite(f.edge_cost[f.n_uavs :]).sum(axis=1)
    assert deg.min() >= 3
    assert np.isfinite(f.leg_cost[: f.n_uavs, f.n_uavs :]).any(axis=0).all()


def test_callbacks_and_timings(paper) -> None:
    """Stages "graph" then "paths" are announced, and both durations are in timings."""
    seen: list[tuple[str, str]] = []

    class Rec:
        def on_stage_start(self, stage: str) -> None:
            seen.append(("start", stage))

        def on_stage_end(self, stage: str, seconds: float) -> None:
            assert seconds >= 0
            seen.append(("end", stage))

    f = build_fpg(paper, PlannerParams(), callbacks=Rec())
    assert seen == [("start", "graph"), ("end", "graph"), ("start", "paths"), ("end", "paths")]
    assert set(f.timings) == {"graph", "paths"}


def test_deterministic(paper, paper_fpg) -> None:
    """Two builds of the same scenario are identical."""
    g = build_fpg(paper, PlannerParams())
    np.testing.assert_array_equal(g.edge_cost, paper_fpg.edge_cost)
    np.testing.assert_array_equal(g.edge_risk, paper_fpg.edge_risk)
    assert g.thresholds == paper_fpg.thresholds
    assert g.edge_paths.keys() == paper_fpg.edge_paths.keys()
    for k, v in g.edge_paths.items():
        np.testing.assert_array_equal(v, paper_fpg.edge_paths[k])


def test_k_shortest_keeps_least_risk_path(paper, paper_fpg) -> None:
    """With K = 4 no edge is riskier than K = 1's, and every path still fits θ_p."""
    f4 = build_fpg(paper, PlannerParams(k=4))
    assert f4.edge_paths.keys() == paper_fpg.edge_paths.keys()
    both = np.isfinite(paper_fpg.edge_cost)
    assert np.all(f4.edge_risk[both] <= paper_fpg.edge_risk[both])
    assert np.all(f4.edge_cost[both] <= f4.thresholds.theta_p)
    assert np.all(f4.edge_cost[both] >= paper_fpg.edge_cost[both] * (1 - 1e-12))


@pytest.mark.parametrize(
    "threats",
    [
        (),
        (Threat("d1", (500.0, 400.0)),),
        (Threat("d1", (500.0, 400.0)), Threat("d2", (200.0, 300.0))),
        tuple(Threat(f"d{i}", (100.0 * i, 100.0 * i + 50)) for i in range(5)),
        (Threat("a", (500.0, 400.0)), Threat("b", (500.0, 400.0)), Threat("c", (800.0, 500.0))),
    ],
    ids=["none", "one", "two", "collinear", "duplicates"],
)
def test_degenerate_threat_sets_plan(threats) -> None:
    """0, 1, 2, collinear and duplicate threats all give an FPG reaching every target."""
    f = build_fpg(small_scenario(threats), PlannerParams())
    assert np.isfinite(f.leg_cost[:2, 2:]).any(axis=0).all()
    for (p, q), line in f.edge_paths.items():
        assert np.hypot(*np.diff(line, axis=0).T).sum() == pytest.approx(f.edge_cost[p, q])


def test_uav_walled_in_is_allowed(paper) -> None:
    """A UAV sealed off by keep-outs gets no FPG edges, and a warning naming it."""
    sc = Scenario(
        uavs=(*small_scenario(()).uavs, UAV("u3", (600.0, 300.0))),
        targets=small_scenario(()).targets,
        threats=(*ring((600.0, 300.0), 100.0, 16, 30.0, "w"), Threat("x", (200.0, 200.0))),
        area=Area(-100.0, -100.0, 1100.0, 1100.0),
    )
    with pytest.warns(UAVIdleWarning, match=r"uavs\[2\] \(id u3\): reaches no target"):
        f = build_fpg(sc, PlannerParams())
    assert not np.isfinite(f.edge_cost[2]).any()
    assert np.isfinite(f.leg_cost[:2, 3:]).any(axis=0).all()
