"""Tests of missionplan.graph.augment (step 2, anchors join their m nearest waypoints)."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from missionplan.bench.instances import random_instance
from missionplan.graph.augment import DIRECT_FACTOR, anchor_edges, direct_edges
from missionplan.graph.awg import build_awg
from missionplan.graph.risk import keepout_pairs

WP = np.array([[float(x), float(y)] for x in range(0, 50, 10) for y in range(0, 50, 10)])


def test_joins_m_nearest_without_keepouts() -> None:
    """Without keep-out circles each anchor joins exactly its m nearest waypoints."""
    anchors = np.array([[21.0, 19.0], [3.0, 44.0]])
    pairs = anchor_edges(WP, anchors, 3, np.zeros((0, 2)), np.zeros(0))
    for a in range(2):
        got = pairs[pairs[:, 0] == a, 1]
        d = np.hypot(*(WP - anchors[a]).T)
        assert sorted(got.tolist()) == sorted(np.argsort(d)[:3].tolist())


def test_skips_waypoints_behind_a_keepout_circle() -> None:
    """Blocked lines are skipped and the next-nearest admissible waypoints are taken."""
    anchors = np.array([[21.0, 21.0]])
    threat, radius = np.array([[24.0, 24.0]]), np.array([2.5])
    pairs = anchor_edges(WP, anchors, 3, threat, radius)
    assert len(pairs) == 3
    assert len(keepout_pairs(anchors[pairs[:, 0]], WP[pairs[:, 1]], threat, radius)) == 0
    assert 18 not in pairs[:, 1].tolist()  # (30, 30) lies straight behind the circle


def test_falls_back_to_all_waypoints_when_candidates_run_short() -> None:
    """An anchor whose nearest candidates are all blocked still finds far admissible ones."""
    # A wall of keep-outs just east of the anchor blocks every near waypoint but those west.
    wp = np.vstack([np.column_stack([np.full(20, 10.0), np.arange(20.0)]), [[-50.0, 0.0]]])
    anchors = np.array([[5.0, 10.0]])
    threats = np.column_stack([np.full(30, 7.0), np.linspace(-20, 40, 30)])
    pairs = anchor_edges(wp, anchors, 1, threats, np.full(30, 1.5))
    assert pairs[:, 1].tolist() == [20]


def test_walled_in_anchor_gets_no_edges() -> None:
    """An anchor enclosed by keep-out circles joins nothing (the caller reports it)."""
    ang = np.linspace(0, 2 * np.pi, 16, endpoint=False)
    ring = 25.0 + 5.0 * np.column_stack([np.cos(ang), np.sin(ang)])
    pairs = anchor_edges(WP, np.array([[25.0, 25.0]]), 3, ring, np.full(16, 2.0))
    assert len(pairs) == 0


def _seg_point_dist(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> float:
    ab = b - a
    den = float(ab @ ab)
    t = 0.0 if den == 0 else float(np.clip((c - a) @ ab / den, 0.0, 1.0))
    return float(np.hypot(*(a + t * ab - c)))


def test_direct_edges_join_nearest_anchors_without_keepouts() -> None:
    """Without keep-outs every target is joined to its k nearest other anchors, never UAV↔UAV."""
    rng = np.random.default_rng(0)
    xy = rng.uniform(0, 1000, (20, 2))
    n_u, k = 5, 3
    pairs = direct_edges(xy, n_u, k, np.zeros((0, 2)), np.zeros(0))
    assert np.all(pairs[:, 0] < pairs[:, 1])
    assert not np.any(pairs[:, 1] < n_u), "no UAV↔UAV edge"
    assert len(np.unique(pairs, axis=0)) == len(pairs)
    edges = {tuple(p) for p in pairs.tolist()}
    for a in range(n_u, 20):
        d = np.hypot(*(xy - xy[a]).T)
        d[a] = np.inf
        for b in np.argsort(d, kind="stable")[:k].tolist():
            assert (min(a, b), max(a, b)) in edges
    for u in range(n_u):
        d = np.hypot(*(xy[n_u:] - xy[u]).T)
        for b in (np.argsort(d, kind="stable")[:k] + n_u).tolist():
            assert (u, b) in edges


def test_direct_edges_skip_a_leg_through_a_keepout() -> None:
    """A keep-out circle on the segment between two anchors removes exactly that direct leg."""
    xy = np.array([[0.0, 0.0], [100.0, 0.0], [0.0, 100.0]])
    free = direct_edges(xy, 1, 2, np.zeros((0, 2)), np.zeros(0))
    assert free.tolist() == [[0, 1], [0, 2], [1, 2]]
    blocked = direct_edges(xy, 1, 2, np.array([[50.0, 0.0]]), np.array([5.0]))
    assert blocked.tolist() == [[0, 2], [1, 2]]


def test_direct_edges_take_the_next_admissible_partner() -> None:
    """When the nearest partner is behind a keep-out, the next-nearest admissible one is taken."""
    xy = np.array([[0.0, 0.0], [10.0, 0.0], [0.0, 30.0], [0.0, 60.0]])
    pairs = direct_edges(xy, 1, 1, np.array([[5.0, 0.0]]), np.array([1.0]))
    assert [0, 2] in pairs.tolist()  # the UAV's nearest target (1) is blocked
    assert [0, 1] not in pairs.tolist()


@settings(max_examples=40, deadline=None)
@given(
    anchors=arrays(np.float64, (12, 2), elements=st.floats(0, 1000, width=32)),
    threats=arrays(np.float64, (6, 2), elements=st.floats(0, 1000, width=32)),
    radius=arrays(np.float64, 6, elements=st.floats(0, 150, width=32)),
    n_u=st.integers(0, 12),
    k=st.integers(1, 5),
)
def test_direct_edges_never_enter_a_keepout(anchors, threats, radius, n_u, k) -> None:
    """No direct edge comes strictly closer to any threat than its keep-out radius."""
    pairs = direct_edges(anchors, n_u, k, threats, radius)
    for i, j in pairs.tolist():
        assert not (i < n_u and j < n_u)
        for c, r in zip(threats, radius, strict=True):
            assert _seg_point_dist(anchors[i], anchors[j], c) >= r * (1 - 1e-9) - 1e-9


def test_build_awg_direct_legs_only_appends_anchor_edges() -> None:
    """direct_legs keeps the paper's AWG as a prefix and appends only anchor↔anchor edges."""
    sc = random_instance(2, n_targets=10)
    base = build_awg(sc, 3)
    ext = build_awg(sc, 3, direct_legs=True)
    n_e = len(base.edges)
    np.testing.assert_array_equal(ext.edges[:n_e], base.edges)
    np.testing.assert_array_equal(ext.risk[:n_e], base.risk)
    assert base.n_direct == 0 and ext.n_direct == len(ext.edges) - n_e
    extra = ext.edges[n_e:]
    assert len(extra) >= len(sc.targets) * DIRECT_FACTOR * 3 // 2
    assert np.all(extra >= base.n_waypoints), "direct legs join anchors only"
    assert np.all(ext.length[n_e:] > 0)
