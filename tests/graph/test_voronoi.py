"""Tests of missionplan.graph.voronoi (step 1, the waypoint graph)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

from missionplan.graph.geometry import Box
from missionplan.graph.voronoi import (
    build_waypoint_graph,
    padded_box,
    voronoi_segments,
    waypoint_graph,
)
from missionplan.scenario.model import UAV, Area, Scenario, Target, Threat


def _scenario(threats: list[tuple[float, float]]) -> Scenario:
    return Scenario(
        uavs=(UAV("u1", (100.0, 100.0)),),
        targets=(Target("t1", (900.0, 900.0)), Target("t2", (500.0, 100.0))),
        threats=tuple(Threat(f"d{i}", xy) for i, xy in enumerate(threats)),
        area=Area(0.0, 0.0, 1000.0, 1000.0),
    )


def _n_components(g) -> int:
    n = len(g.xy)
    m = coo_matrix((np.ones(len(g.edges)), (g.edges[:, 0], g.edges[:, 1])), shape=(n, n))
    return connected_components(m, directed=False)[0]


CASES = {
    "one": [(500.0, 500.0)],
    "two": [(300.0, 400.0), (700.0, 600.0)],
    "collinear": [(100.0 * i, 50.0 + 90.0 * i) for i in range(1, 8)],
    "duplicates": [(300.0, 300.0), (300.0, 300.0), (700.0, 400.0), (500.0, 800.0)],
    "grid": [(x, y) for x in (200.0, 500.0, 800.0) for y in (200.0, 500.0, 800.0)],
    "random": [tuple(p) for p in np.random.default_rng(3).uniform(0, 1000, (40, 2))],
}


def test_box_is_the_area_when_every_point_lies_inside_it() -> None:
    """With all starts and targets inside the area, the graph is clipped to the area itself."""
    assert padded_box(_scenario([(500.0, 500.0)])) == Box(0.0, 0.0, 1000.0, 1000.0)


def test_box_grows_past_the_area_only_for_points_outside_it() -> None:
    """A target outside the area grows the box to the points' bounding box plus a margin."""
    sc = Scenario(
        uavs=(UAV("u1", (100.0, 100.0)),),
        targets=(Target("t1", (1200.0, 900.0)),),
        area=Area(0.0, 0.0, 1000.0, 1000.0),
    )
    box = padded_box(sc)
    pad = 0.05 * np.hypot(1100.0, 800.0)
    assert box == Box(0.0, 0.0, 1200.0 + pad, 1000.0)


def test_no_threats_means_no_graph() -> None:
    """Without threats step 1 has nothing to tessellate."""
    assert build_waypoint_graph(_scenario([])) is None


@pytest.mark.parametrize("name", sorted(CASES))
def test_waypoint_graph_is_connected_and_inside_the_box(name: str) -> None:
    """Every threat layout gives one connected graph inside the padded box."""
    g = build_waypoint_graph(_scenario(CASES[name]))
    assert g is not None
    assert len(g.edges) >= 4
    assert _n_components(g) == 1
    assert g.box.contains(g.xy).all()
    assert np.all(g.edges[:, 0] < g.edges[:, 1])
    assert len(np.unique(g.edges, axis=0)) == len(g.edges)


@pytest.mark.parametrize("name", ["random", "grid", "duplicates"])
def test_inner_vertices_are_equidistant_from_three_threats(name: str) -> None:
    """Every waypoint off the border is a Voronoi vertex: its 3 nearest threats tie."""
    threats = np.array(CASES[name])
    g = build_waypoint_graph(_scenario(CASES[name]))
    inner = g.xy[~g.on_border]
    assert len(inner) > 0
    sites = np.unique(threats, axis=0)
    d = np.sort(np.hypot(*(inner[:, None, :] - sites[None, :, :]).transpose(2, 0, 1)), axis=1)
    np.testing.assert_allclose(d[:, 1], d[:, 0], rtol=1e-7)
    np.testing.assert_allclose(d[:, 2], d[:, 0], rtol=1e-7)


def test_two_threats_give_their_perpendicular_bisector() -> None:
    """With two threats the inner edges are on the perpendicular bisector."""
    pts = np.array(CASES["two"])
    g = build_waypoint_graph(_scenario(CASES["two"]))
    # Border nodes where the bisector meets the border are equidistant from both threats.
    d = np.hypot(*(g.xy[:, None, :] - pts[None]).transpose(2, 0, 1))
    on_bisector = np.isclose(d[:, 0], d[:, 1], rtol=1e-9)
    assert on_bisector.sum() == 2
    a, b = np.flatnonzero(on_bisector)
    assert [a, b] in g.edges.tolist()


def test_collinear_threats_give_parallel_bisectors() -> None:
    """Collinear threats (Qhull rejects them) give one bisector per consecutive pair."""
    pts = np.array(CASES["collinear"])
    a, b = voronoi_segments(pts, Box(-100, -100, 1100, 1100))
    assert len(a) == len(pts) - 1
    mid = (a + b) / 2
    np.testing.assert_allclose(mid, (pts[:-1] + pts[1:]) / 2, atol=1e-6)


def test_single_threat_ring_encloses_the_threat() -> None:
    """One threat: the inner nodes form an octagon round it."""
    g = build_waypoint_graph(_scenario([(500.0, 500.0)]))
    inner = g.xy[~g.on_border]
    assert len(inner) == 8
    r = np.hypot(*(inner - 500.0).T)
    np.testing.assert_allclose(r, r[0])


def test_single_threat_ring_clears_its_keepout() -> None:
    """The single-threat ring is sized to stay outside the keep-out circle."""
    a, b = voronoi_segments(np.array([[0.0, 0.0]]), Box(-100, -100, 100, 100), 90.0)
    ring_a, ring_b = a[:8], b[:8]
    mid = (ring_a + ring_b) / 2
    assert np.hypot(*mid.T).min() > 90.0


def test_ridge_meeting_the_border_splits_it() -> None:
    """A ridge crossing the box adds two border nodes and splits the border there."""
    box = Box(0.0, 0.0, 10.0, 10.0)
    g = waypoint_graph(np.array([[5.0, -5.0]]), np.array([[5.0, 15.0]]), box)
    assert len(g.xy) == 6
    assert len(g.edges) == 7  # the ridge + 6 border pieces
    assert _n_components(g) == 1


def test_waypoint_graph_is_deterministic() -> None:
    """Building the same graph twice gives identical arrays."""
    g1 = build_waypoint_graph(_scenario(CASES["random"]))
    g2 = build_waypoint_graph(_scenario(CASES["random"]))
    np.testing.assert_array_equal(g1.xy, g2.xy)
    np.testing.assert_array_equal(g1.edges, g2.edges)


@settings(max_examples=25, deadline=None)
@given(st.integers(0, 2**32 - 1), st.integers(3, 60), st.floats(0.0, 0.5))
def test_random_threat_sets_give_connected_voronoi_graphs(seed: int, n: int, spill: float) -> None:
    """Property: any random threat set (some outside the area) gives a connected WG whose
    inner vertices are equidistant from their three nearest threats."""
    rng = np.random.default_rng(seed)
    pts = rng.uniform(-spill * 1000, (1 + spill) * 1000, (n, 2))
    g = build_waypoint_graph(_scenario([tuple(p) for p in pts]))
    assert _n_components(g) == 1
    assert g.box.contains(g.xy).all()
    inner = g.xy[~g.on_border]
    d = np.sort(np.hypot(*(inner[:, None, :] - pts[None]).transpose(2, 0, 1)), axis=1)
    np.testing.assert_allclose(d[:, 2], d[:, 0], rtol=1e-6)


def test_threats_far_outside_the_box_leave_a_connected_graph() -> None:
    """Threats whose ridges all miss the box still leave the border as a connected graph."""
    g = build_waypoint_graph(_scenario([(-5e5, 0.0), (-5e5, 10.0), (-5e5 + 7.0, 3.0)]))
    assert _n_components(g) == 1
    assert len(g.edges) >= 4
