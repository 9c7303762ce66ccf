"""Tests of the plan map's content: layers, legend, title and view."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.collections import LineCollection
from plot_fixtures import hand_plan

from missionplan.plotting.plot_plan import plan_title, plot_plan
from missionplan.plotting.plot_routes import route_label


def test_legend_lists_each_uav_with_its_length() -> None:
    """Each UAV appears in the legend with its length in km."""
    ax = plot_plan(hand_plan())
    texts = [t.get_text() for t in ax.get_legend().get_texts()]
    plan = hand_plan()
    for r in plan.routes:
        assert any(t.startswith(r.uav_id) and f"{r.length / 1000:.1f} km" in t for t in texts)
    plt.close(ax.figure)


def test_duration_appears_when_speed_is_known() -> None:
    """With a speed the label adds h:mm including the targets' service time."""
    plan = hand_plan(routes=[[0, 1], [2]])
    label = route_label(plan, 1, speed=10.0)
    seconds = plan.routes[1].length / 10.0 + 60.0  # t3 has 60 s service time
    minutes = round(seconds / 60)
    assert label.endswith(f"{minutes // 60}:{minutes % 60:02d} h")
    assert "h" not in route_label(plan, 1, speed=None).split("km")[1]


def test_title_names_scenario_method_and_max_length() -> None:
    """The title carries the scenario name, the method and max λ_i."""
    plan = hand_plan()
    t = plan_title(plan)
    assert plan.scenario.name in t and "Two-Stage" in t
    assert f"{plan.max_length / 1000:.1f} km" in t


def test_graph_layers_draw_all_then_kept_edges() -> None:
    """The graph layer draws every AWG edge, the REG layer only the kept ones."""
    plan = hand_plan()
    ax = plot_plan(plan, layers=["graph", "reg"])
    sizes = sorted(len(c.get_segments()) for c in ax.collections if isinstance(c, LineCollection))
    wg = plan.fpg.waypoint_graph
    assert sizes == sorted([len(wg.edges), int(wg.kept.sum())])
    plt.close(ax.figure)


def test_target_numbers_follow_visiting_order() -> None:
    """Target labels 1..n are written for each route, in visiting order."""
    ax = plot_plan(hand_plan(routes=[[2, 0, 1], []]), layers=["routes", "numbers"])
    labels = [t.get_text() for t in ax.texts]
    assert labels == ["1", "2", "3"]
    positions = [t.xy for t in ax.texts]
    sc = hand_plan().scenario
    assert np.allclose(positions, [sc.targets[j].position for j in (2, 0, 1)])
    plt.close(ax.figure)


def test_numbers_are_off_without_the_layer() -> None:
    """Leaving out the numbers layer writes no target labels."""
    ax = plot_plan(hand_plan(), layers=["routes"])
    assert not ax.texts
    plt.close(ax.figure)


def test_unknown_layer_is_refused() -> None:
    """A misspelt layer name raises ValueError naming the choices."""
    with pytest.raises(ValueError, match="unknown layers"):
        plot_plan(hand_plan(), layers=["routs"])


def test_view_contains_every_flown_point() -> None:
    """A route leaving the area is still inside the axes limits."""
    plan = hand_plan()
    plan.routes[0].polyline[1] = (12_500.0, 6000.0)  # pretend a waypoint outside the area
    ax = plot_plan(plan)
    assert ax.get_xlim()[1] > 12_500.0
    plt.close(ax.figure)


def test_equal_aspect() -> None:
    """Metres east and north are drawn to the same scale."""
    ax = plot_plan(hand_plan())
    assert ax.get_aspect() == 1.0
    plt.close(ax.figure)
