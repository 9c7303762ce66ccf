"""Tests of missionplan.graph.build.build_fpg (paper §1.2 steps 1-6 and the iteration)."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from missionplan.bench.instances import random_instance
from missionplan.errors import PlanningError, ThresholdRelaxedWarning
from missionplan.graph.awg import build_awg
from missionplan.graph.build import build_fpg
from missionplan.graph.geometry import segment_point_distance
from missionplan.scenario.model import UAV, Area, Scenario, Target, Threat
from missionplan.scenario.params import PlannerParams


@pytest.fixture(scope="module")
def paper() -> Scenario:
    return random_instance(1, n_targets=24)


@pytest.fixture(scope="module")
def paper_fpg(paper: Scenario):
    return build_fpg(paper, PlannerParams())


def _small(threats: tuple[Threat, ...], **kw) -> Scenario:
    return Scenario(
        uavs=(UAV("u1", (0.0, 0.0)), UAV("u2", (1000.0, 0.0))),
        targets=(
            Target("t1", (500.0, 800.0)),
            Target("t2", (900.0, 900.0)),
            Target("t3", (100.0, 600.0)),
        ),
        threats=threats,
        area=Area(-100.0, -100.0, 1100.0, 1100.0),
        **kw,
    )


def _ring(centre: tuple[float, float], r: float, n: int, radius: float, tag: str):
    ang = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
    return tuple(
        Threat(f"{tag}{i}", (centre[0] + r * np.cos(a), centre[1] + r * np.sin(a)), radius=radius)
        for i, a in enumerate(ang)
    )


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


def test_waypoint_graph_layout(paper, paper_fpg) -> None:
    """The AWG lists waypoints, then UAV starts, then targets at their exact positions."""
    wg = paper_fpg.waypoint_graph
    np.testing.assert_array_equal(wg.xy[wg.node_offset_uav : wg.node_offset_target], paper.uav_xy)
    np.testing.assert_array_equal(wg.xy[wg.node_offset_target :], paper.target_xy)
    np.testing.assert_array_equal(paper_fpg.node_xy, wg.xy[wg.node_offset_uav :])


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


def test_k_shortest_keeps_least_risk_path(paper, paper_fpg) -> None:
    """With K = 4 no edge is riskier than K = 1's, and every path still fits θ_p."""
    f4 = build_fpg(paper, PlannerParams(k=4))
    assert f4.edge_paths.keys() == paper_fpg.edge_paths.keys()
    both = np.isfinite(paper_fpg.edge_cost)
    assert np.all(f4.edge_risk[both] <= paper_fpg.edge_risk[both])
    assert np.all(f4.edge_cost[both] <= f4.thresholds.theta_p)
    assert np.all(f4.edge_cost[both] >= paper_fpg.edge_cost[both] * (1 - 1e-12))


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
    f = build_fpg(_small(threats), PlannerParams())
    assert np.isfinite(f.leg_cost[:2, 2:]).any(axis=0).all()
    for (p, q), line in f.edge_paths.items():
        assert np.hypot(*np.diff(line, axis=0).T).sum() == pytest.approx(f.edge_cost[p, q])


def test_no_threats_gives_complete_straight_fpg() -> None:
    """Without threats every UAV-target and target-target pair is one straight segment."""
    f = build_fpg(_small(()), PlannerParams())
    assert len(f.edge_paths) == 2 * 3 + 3
    assert all(len(line) == 2 for line in f.edge_paths.values())
    assert np.all(f.edge_risk[np.isfinite(f.edge_cost)] == 0.0)
    d = np.hypot(*(f.node_xy[0] - f.node_xy[2]))
    assert f.edge_cost[0, 2] == pytest.approx(d)


def test_no_threats_honours_fixed_distance_threshold() -> None:
    """A fixed θ_t bounds the straight target pairs even without threats."""
    f = build_fpg(_small(()), PlannerParams(theta_t=500.0))
    assert (2, 3) in f.edge_paths  # t1-t2: 412 m
    assert (2, 4) in f.edge_paths  # t1-t3: 447 m
    assert (3, 4) not in f.edge_paths  # t2-t3: 825 m


def test_walled_in_target_raises_naming_it_and_the_threats() -> None:
    """A target enclosed by keep-out circles is a PlanningError naming it and the wall."""
    wall = _ring((500.0, 800.0), 150.0, 16, 45.0, "w")
    with pytest.raises(
        PlanningError,
        match=r"target t1: cut off from every UAV by keep-out circles of threats w\d",
    ):
        build_fpg(_small((*wall, Threat("d", (300.0, 300.0)))), PlannerParams())


def test_target_inside_keepout_raises_naming_both() -> None:
    """A target inside a keep-out circle is reported with the threat's id."""
    with pytest.raises(PlanningError, match="target t2 .* threat big"):
        build_fpg(_small((Threat("big", (890.0, 880.0), radius=50.0),)), PlannerParams())


def test_uav_inside_keepout_raises_naming_both() -> None:
    """A UAV start inside a keep-out circle is reported with the threat's id."""
    with pytest.raises(PlanningError, match="UAV u1 starts inside .* threat z"):
        build_fpg(_small((Threat("z", (10.0, 10.0), radius=50.0),)), PlannerParams())


def test_fixed_low_theta_r_unreachable_target_names_risk() -> None:
    """With a fixed, tiny θ_r the error says the risk threshold is fixed."""
    sc = _small((Threat("d1", (500.0, 400.0)), Threat("d2", (200.0, 300.0))))
    with pytest.raises(PlanningError, match=r"risk above θ_r = 1e-20 \(fixed\)"):
        build_fpg(sc, PlannerParams(theta_r=1e-20))


def test_uav_walled_in_is_allowed(paper) -> None:
    """A UAV sealed off by keep-outs simply gets no FPG edges."""
    sc = Scenario(
        uavs=(*_small(()).uavs, UAV("u3", (600.0, 300.0))),
        targets=_small(()).targets,
        threats=(*_ring((600.0, 300.0), 100.0, 16, 30.0, "w"), Threat("x", (200.0, 200.0))),
        area=Area(-100.0, -100.0, 1100.0, 1100.0),
    )
    f = build_fpg(sc, PlannerParams())
    assert not np.isfinite(f.edge_cost[2]).any()
    assert np.isfinite(f.leg_cost[:2, 3:]).any(axis=0).all()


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


def test_thin_target_warns_and_keeps_theta_r() -> None:
    """Targets short of φ only because θ_d/θ_t are fixed warn, and θ_r is not raised."""
    sc = _small((Threat("d", (500.0, 400.0)),))
    base = build_fpg(sc, PlannerParams(theta_d=1000.0, theta_t=10.0, phi=1))
    with pytest.warns(ThresholdRelaxedWarning, match="fewer than φ = 3 FPG edges.*t1"):
        f = build_fpg(sc, PlannerParams(theta_d=1000.0, theta_t=10.0))
    assert f.thresholds.theta_r == base.thresholds.theta_r
    assert np.isfinite(f.leg_cost[:2, 2:]).any(axis=0).all()


def test_max_relaxations_bounds_the_iteration(paper) -> None:
    """The iteration stops after max_relaxations even when φ is not met yet."""
    with pytest.warns(ThresholdRelaxedWarning):
        f = build_fpg(paper, PlannerParams(phi=30, theta_t=900.0, max_relaxations=1))
    assert f.thresholds.relaxations == 1
