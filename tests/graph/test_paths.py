"""Tests of missionplan.graph.paths (step 5: shortest paths, λ_P and ρ_P)."""

from __future__ import annotations

import networkx as nx
import numpy as np
import pytest

from missionplan.graph.paths import (
    EdgeLookup,
    k_shortest_paths,
    least_risk_path,
    path_length,
    paths_length_risk,
    reg_matrix,
    shortest_paths,
    walk_path,
)

# A square 0-1-2-3 with a diagonal 0-2; node 4 isolated.
XY = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [5.0, 5.0]])
EDGES = np.array([[0, 1], [1, 2], [2, 3], [0, 3], [0, 2]])
LENGTH = np.hypot(*(XY[EDGES[:, 1]] - XY[EDGES[:, 0]]).T)
RISK = np.array([1.0, 1.0, 0.2, 0.2, 9.0])


def test_dijkstra_multi_source_and_walk() -> None:
    """Bulk Dijkstra takes the diagonal; without it the walk goes round the square."""
    reg = reg_matrix(5, EDGES, LENGTH, np.ones(5, dtype=bool))
    dist, pred = shortest_paths(reg, np.array([0, 1]))
    assert dist[0, 2] == pytest.approx(np.sqrt(2))
    assert walk_path(pred[0], 0, 2).tolist() == [0, 2]
    assert np.isinf(dist[0, 4])
    reg = reg_matrix(5, EDGES, LENGTH, np.array([True, True, True, True, False]))
    dist, pred = shortest_paths(reg, np.array([0]))
    assert dist[0, 2] == pytest.approx(2.0)
    assert walk_path(pred[0], 0, 2).tolist() in ([0, 1, 2], [0, 3, 2])


def test_limit_stops_the_search() -> None:
    """Nodes beyond ``limit`` read as unreachable."""
    reg = reg_matrix(5, EDGES, LENGTH, np.ones(5, dtype=bool))
    dist, _ = shortest_paths(reg, np.array([1]), limit=1.1)
    assert np.isfinite(dist[0, 0]) and np.isinf(dist[0, 3])


def test_walk_to_unreachable_node_raises() -> None:
    """Walking to a node the tree never reached is an error, not a silent short path."""
    reg = reg_matrix(5, EDGES, LENGTH, np.ones(5, dtype=bool))
    _, pred = shortest_paths(reg, np.array([0]))
    with pytest.raises(ValueError, match="not reachable"):
        walk_path(pred[0], 0, 4)


def test_zero_length_edge_is_still_an_edge() -> None:
    """Coincident nodes joined by a zero-length edge stay connected."""
    xy = np.array([[0.0, 0.0], [0.0, 0.0], [3.0, 0.0]])
    edges = np.array([[0, 1], [1, 2]])
    reg = reg_matrix(3, edges, np.array([0.0, 3.0]), np.ones(2, dtype=bool))
    dist, pred = shortest_paths(reg, np.array([0]))
    assert dist[0, 2] == pytest.approx(3.0)
    assert path_length(xy, walk_path(pred[0], 0, 2)) == 3.0


def test_edge_lookup_is_undirected_and_rejects_non_edges() -> None:
    """(u, v) and (v, u) give the same edge index; a non-edge raises."""
    lookup = EdgeLookup(5, EDGES)
    assert lookup(np.array([2, 0]), np.array([0, 3])).tolist() == [4, 3]
    with pytest.raises(KeyError):
        lookup(np.array([1]), np.array([3]))


def test_lengths_and_risks_of_many_paths() -> None:
    """λ_P sums lengths (eq. 3) and ρ_P takes the max risk (eq. 4) of each path."""
    lookup = EdgeLookup(5, EDGES)
    lam, rho = paths_length_risk(
        XY, RISK, lookup, [np.array([0, 1, 2]), np.array([0, 3, 2]), np.array([0, 2])]
    )
    np.testing.assert_allclose(lam, [2.0, 2.0, np.sqrt(2)])
    np.testing.assert_allclose(rho, [1.0, 0.2, 9.0])


def test_k_shortest_then_least_risk() -> None:
    """With K = 3 the risky diagonal loses to the safe detour 0-3-2 within θ_p."""
    g = nx.Graph()
    for (u, v), w in zip(EDGES.tolist(), LENGTH.tolist(), strict=True):
        g.add_edge(u, v, length=w)
    paths = k_shortest_paths(g, 0, 2, 3)
    assert paths[0] == [0, 2] and len(paths) == 3
    lookup = EdgeLookup(5, EDGES)
    nodes, lam, rho = least_risk_path(paths, XY, RISK, lookup, theta_p=2.5)
    assert nodes.tolist() == [0, 3, 2] and lam == pytest.approx(2.0) and rho == 0.2
    # A tight θ_p leaves only the diagonal.
    nodes, _, rho = least_risk_path(paths, XY, RISK, lookup, theta_p=1.5)
    assert nodes.tolist() == [0, 2] and rho == 9.0
    assert least_risk_path(paths, XY, RISK, lookup, theta_p=1.0) is None
    assert k_shortest_paths(g.copy(), 0, 0, 2) == [[0]]
