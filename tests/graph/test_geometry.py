"""Tests of missionplan.graph.geometry."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from missionplan.graph.geometry import (
    Box,
    clip_segments,
    merge_close_points,
    segment_point_distance,
)

BOX = Box(0.0, 0.0, 10.0, 5.0)
coords = arrays(float, (6, 2), elements=st.floats(-20, 20, allow_nan=False))


def test_clip_keeps_inside_segment_unchanged() -> None:
    """A segment fully inside the box comes back as it is."""
    ca, cb, keep = clip_segments(np.array([[1.0, 1.0]]), np.array([[2.0, 3.0]]), BOX)
    assert keep.tolist() == [True]
    np.testing.assert_allclose(ca, [[1.0, 1.0]])
    np.testing.assert_allclose(cb, [[2.0, 3.0]])


def test_clip_cuts_crossing_segment_at_the_border() -> None:
    """A segment crossing the box is cut at x = 0 and x = 10."""
    ca, cb, keep = clip_segments(np.array([[-5.0, 2.0]]), np.array([[15.0, 2.0]]), BOX)
    assert keep.all()
    np.testing.assert_allclose(np.vstack([ca, cb]), [[0.0, 2.0], [10.0, 2.0]])


def test_clip_drops_outside_segment() -> None:
    """A segment entirely outside the box is dropped."""
    _, _, keep = clip_segments(np.array([[-5.0, 7.0]]), np.array([[15.0, 9.0]]), BOX)
    assert not keep.any()


@settings(max_examples=60, deadline=None)
@given(coords, coords)
def test_clipped_segments_lie_inside_and_on_the_original(a: np.ndarray, b: np.ndarray) -> None:
    """Clipped end points are inside the box and on the original segment's line."""
    ca, cb, keep = clip_segments(a, b, BOX)
    assert BOX.contains(np.vstack([ca, cb]), tol=1e-9).all()
    d = (b - a)[keep]
    for p in (ca, cb):
        cross = d[:, 0] * (p - a[keep])[:, 1] - d[:, 1] * (p - a[keep])[:, 0]
        assert np.all(np.abs(cross) <= 1e-7 * (1 + np.hypot(*d.T) ** 2))


def test_merge_close_points_keeps_first_representative() -> None:
    """Points within tolerance merge onto the first of them; far points stay distinct."""
    xy = np.array([[0.0, 0.0], [5.0, 5.0], [1e-12, 0.0], [5.0, 5.0 + 1e-12]])
    uniq, labels = merge_close_points(xy, 1e-9)
    np.testing.assert_array_equal(uniq, [[0.0, 0.0], [5.0, 5.0]])
    assert labels.tolist() == [0, 1, 0, 1]


@settings(max_examples=60, deadline=None)
@given(coords, coords, coords)
def test_segment_point_distance_matches_dense_sampling(
    a: np.ndarray, b: np.ndarray, c: np.ndarray
) -> None:
    """The exact distance is never above, and close to, the best of 2001 sampled points."""
    d = segment_point_distance(a, b, c)
    t = np.linspace(0.0, 1.0, 2001)[None, :, None]
    pts = a[:, None, :] + t * (b - a)[:, None, :]
    sampled = np.hypot(*(pts - c[:, None, :]).transpose(2, 0, 1)).min(axis=1)
    assert np.all(d <= sampled + 1e-9)
    assert np.all(sampled - d <= np.hypot(*(b - a).T) / 2000 + 1e-9)
