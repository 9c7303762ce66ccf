"""Tests of the eq. (2) density grid behind the risk shading."""

from __future__ import annotations

import importlib

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from missionplan.plotting.risk_field import risk_field


def test_matches_hand_computed_sum() -> None:
    """Each grid value is Σ_j w_j / d_j⁴ for the threats given."""
    threats = np.array([[0.0, 0.0], [10.0, 0.0]])
    w = np.array([1.0, 3.0])
    f = risk_field(threats, w, np.array([5.0, 2.0]), np.array([0.0]), min_distance=1e-3)
    assert f.shape == (1, 2)
    assert np.isclose(f[0, 0], 1 / 5**4 + 3 / 5**4)
    assert np.isclose(f[0, 1], 1 / 2**4 + 3 / 8**4)


def test_no_threats_gives_zeros() -> None:
    """Without threats the field is all zeros of the grid's shape."""
    f = risk_field(np.zeros((0, 2)), np.zeros(0), np.arange(4.0), np.arange(3.0), 1.0)
    assert f.shape == (3, 4) and not f.any()


def test_distance_floor_keeps_a_threat_point_finite() -> None:
    """A grid point on a threat is finite: distances are floored at min_distance."""
    f = risk_field(np.array([[1.0, 1.0]]), np.ones(1), np.array([1.0]), np.array([1.0]), 2.0)
    assert np.isclose(f[0, 0], 1 / 2.0**4)


@settings(max_examples=25, deadline=None)
@given(
    pts=st.lists(st.tuples(st.floats(-1e4, 1e4), st.floats(-1e4, 1e4)), min_size=1, max_size=6),
    scale=st.floats(0.1, 10.0),
)
def test_field_is_linear_in_the_weights(pts: list[tuple[float, float]], scale: float) -> None:
    """Scaling every weight scales the field by the same factor."""
    xy = np.array(pts)
    w = np.linspace(0.5, 2.0, len(xy))
    grid = np.linspace(-1e4, 1e4, 7)
    a = risk_field(xy, w, grid, grid, 10.0)
    b = risk_field(xy, w * scale, grid, grid, 10.0)
    assert np.allclose(b, a * scale, rtol=1e-9, atol=0.0)


def test_blocking_does_not_change_the_result(monkeypatch) -> None:
    """Evaluating in small blocks gives the same field as one block."""
    # The package re-exports the function under the module's name, so fetch the module.
    rf = importlib.import_module("missionplan.plotting.risk_field")

    rng = np.random.default_rng(0)
    xy = rng.uniform(0, 100, (5, 2))
    grid = np.linspace(0, 100, 13)
    whole = rf.risk_field(xy, np.ones(5), grid, grid, 1.0)
    monkeypatch.setattr(rf, "_BLOCK_ELEMENTS", 7)
    assert np.array_equal(rf.risk_field(xy, np.ones(5), grid, grid, 1.0), whole)
