"""Tests of the prefix-sum path representation and O(1) splice pricing."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from missionplan.assign.cost import route_length
from missionplan.graph.euclidean import euclidean_fpg
from missionplan.refine.paths import make_path, splice_length, splice_nodes

RNG = np.random.default_rng(0)
FPG = euclidean_fpg(RNG.uniform(0, 10, (2, 2)), RNG.uniform(0, 10, (12, 2)))


def test_make_path_length_matches_route_length() -> None:
    """A path's λ equals assign.cost.route_length, with and without the way home."""
    for home in (False, True):
        p = make_path(FPG.leg_cost, np.array([0, 2, 5, 3]), home)
        assert p.length == pytest.approx(route_length(FPG, 0, [0, 3, 1], home))
        assert p.n == 3


def test_splice_nodes_hand_example() -> None:
    """nodes[:lo] + other[s:e] + nodes[hi:] on a hand example."""
    a = make_path(FPG.leg_cost, np.array([0, 2, 3, 4]), False)
    b = make_path(FPG.leg_cost, np.array([1, 5, 6, 7]), False)
    assert splice_nodes(a, 2, 3, b, 1, 3).tolist() == [0, 2, 5, 6, 4]


@settings(max_examples=200, deadline=None)
@given(data=st.data(), home=st.booleans())
def test_splice_length_equals_full_recomputation(data: st.DataObject, home: bool) -> None:
    """Pricing any splice in O(1) gives the same λ as recomputing the new route."""
    targets = data.draw(st.permutations(list(range(12))))
    cut = data.draw(st.integers(0, 12))
    a = make_path(FPG.leg_cost, np.array([0, *(2 + t for t in targets[:cut])]), home)
    b = make_path(FPG.leg_cost, np.array([1, *(2 + t for t in targets[cut:])]), home)
    lo = data.draw(st.integers(1, len(a.nodes)))
    hi = data.draw(st.integers(lo, len(a.nodes)))
    s = data.draw(st.integers(1, len(b.nodes)))
    e = data.draw(st.integers(s, len(b.nodes)))
    new = splice_nodes(a, lo, hi, b, s, e)
    expected = route_length(FPG, 0, (new[1:] - 2).tolist(), home)
    assert splice_length(FPG.leg_cost, home, a, lo, hi, b, s, e) == pytest.approx(expected)
