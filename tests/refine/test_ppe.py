"""Tests of potential-point-of-exchange pair finding."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from missionplan.refine.ppe import close_pairs


def test_strictly_below_theta() -> None:
    """A pair exactly θ_e apart is not a PPE; closer pairs are, sorted a < b."""
    xy = np.array([(0.0, 0.0), (1.0, 0.0), (5.0, 0.0), (5.5, 0.0)])
    assert close_pairs(xy, 1.0).tolist() == [[2, 3]]
    assert close_pairs(xy, 1.0001).tolist() == [[0, 1], [2, 3]]


def test_empty_inputs() -> None:
    """Zero or one node gives no pairs."""
    assert close_pairs(np.empty((0, 2)), 1.0).shape == (0, 2)
    assert close_pairs(np.zeros((1, 2)), 1.0).shape == (0, 2)


@settings(max_examples=50, deadline=None)
@given(seed=st.integers(0, 10_000), theta=st.floats(0.05, 3.0))
def test_matches_brute_force(seed: int, theta: float) -> None:
    """The k-d tree pairs are exactly the brute-force pairs closer than θ_e."""
    xy = np.random.default_rng(seed).uniform(0, 5, (30, 2))
    d = np.hypot(*(xy[:, None, :] - xy[None, :, :]).transpose(2, 0, 1))
    a, b = np.nonzero(np.triu(d < theta, k=1))
    assert close_pairs(xy, theta).tolist() == np.column_stack([a, b]).tolist()
