"""Tests of the rejection-window stopping rule."""

from __future__ import annotations

import pytest

from missionplan.refine.stopping import RejectionWindow


def test_needs_a_full_window() -> None:
    """Fewer attempts than the window never stop, even if all were rejected."""
    w = RejectionWindow(5, 0.8)
    for _ in range(4):
        w.push(True)
        assert not w.should_stop()
    w.push(True)
    assert w.should_stop()


def test_rate_over_sliding_window() -> None:
    """Only the last `window` attempts count: an old acceptance slides out."""
    w = RejectionWindow(4, 1.0)
    for r in (False, True, True, True):
        w.push(r)
    assert not w.should_stop()
    w.push(True)
    assert w.should_stop()


def test_fraction_at_threshold_stops() -> None:
    """3 rejected of 4 reaches a 0.75 rate."""
    w = RejectionWindow(4, 0.75)
    for r in (True, False, True, True):
        w.push(r)
    assert w.should_stop()


def test_bad_arguments() -> None:
    """A zero window or a rate outside (0, 1] is refused."""
    with pytest.raises(ValueError):
        RejectionWindow(0, 0.5)
    with pytest.raises(ValueError):
        RejectionWindow(3, 0.0)
