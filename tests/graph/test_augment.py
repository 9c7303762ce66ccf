"""Tests of missionplan.graph.augment (step 2, anchors join their m nearest waypoints)."""

from __future__ import annotations

import numpy as np

from missionplan.graph.augment import anchor_edges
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
