"""Tests of the shared figure style: UAV colours and metric axes."""

from __future__ import annotations

import matplotlib

from missionplan.plotting._style import get_ax, set_metric_axes, uav_colours, use_km


def test_backend_is_headless() -> None:
    """Importing the plotting package selects the Agg backend (no display needed)."""
    import missionplan.plotting  # noqa: F401

    assert matplotlib.get_backend().lower() == "agg"


def test_fifty_uavs_get_fifty_distinct_colours() -> None:
    """Up to 60 UAVs every colour differs from every other."""
    for n in (1, 8, 10, 11, 20, 21, 50, 60):
        cols = uav_colours(n)
        assert len(cols) == n and len(set(cols)) == n


def test_neighbouring_uavs_differ_in_hue_beyond_ten() -> None:
    """With tab20, UAV 1 and UAV 2 are not two shades of the same colour."""
    a, b = uav_colours(12)[:2]
    assert abs(a[0] - b[0]) + abs(a[1] - b[1]) + abs(a[2] - b[2]) > 0.3


def test_km_ticks_on_large_areas_only() -> None:
    """A 40 km area is labelled in km, a 2 km one in metres."""
    assert use_km(40_000.0) and not use_km(2_000.0)
    ax = get_ax(None)
    set_metric_axes(ax, 40_000.0)
    assert "km" in ax.get_xlabel()
    assert ax.xaxis.get_major_formatter()(20_000.0, 0) == "20"
