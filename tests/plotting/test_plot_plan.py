"""Tests of the plan map's content: layers, legend, title and view."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from matplotlib.collections import LineCollection
from plot_fixtures import crowded_plan, hand_plan

from missionplan.plotting.plot_plan import LEGEND_ROWS, legend_layout, plan_title, plot_plan
from missionplan.plotting.plot_routes import hours_minutes, route_label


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


def test_title_says_which_improvements_ran() -> None:
    """Refinement and polish appear in the title only when they ran."""
    from dataclasses import replace

    plan = hand_plan()
    for refine, polish, words in (
        (False, True, ()),
        (True, False, ("refinement",)),
        (True, True, ("refinement", "polish")),
    ):
        t = plan_title(replace(plan, params=replace(plan.params, refine=refine, polish=polish)))
        assert all(w in t for w in words)
        assert ("polish" in t) == ("polish" in words) and ("refinement" in t) == bool(words)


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


def _legend_texts(ax) -> list[str]:
    return [t.get_text() for t in ax.get_legend().get_texts()]


def test_legend_at_50_uavs_has_length_and_duration_for_every_uav() -> None:
    """At 50 UAVs / 500 targets every UAV's legend line has its km and its h:mm."""
    plan = crowded_plan()
    speeds = {r.uav_id: 15.0 for r in plan.routes}
    ax = plot_plan(plan, speeds=speeds)
    texts = _legend_texts(ax)
    service = {t.id: t.service_time for t in plan.scenario.targets}
    for r in plan.routes:
        seconds = r.length / 15.0 + sum(service[t] for t in r.target_ids)
        want = f"{r.uav_id} {r.length / 1000:.1f} km · {hours_minutes(seconds)}"
        assert sum(t.startswith(want) for t in texts) == 1, want
    plt.close(ax.figure)


def test_legend_at_50_uavs_takes_durations_from_the_mapping() -> None:
    """Given durations (s) per UAV, each of the 50 legend lines shows its own."""
    plan = crowded_plan()
    durations = {r.uav_id: 600.0 + 60.0 * i for i, r in enumerate(plan.routes)}
    ax = plot_plan(plan, durations=durations, layers=["routes"])
    texts = _legend_texts(ax)
    for r in plan.routes:
        line = next(t for t in texts if t.split(" ")[0] == r.uav_id)
        assert f"· {hours_minutes(durations[r.uav_id])}" in line
    plt.close(ax.figure)


def test_legend_at_50_uavs_is_two_columns_of_small_type() -> None:
    """50 UAV lines plus the symbol entries fit two columns at 7 pt, not three."""
    plan = crowded_plan()
    ax = plot_plan(plan, speeds={r.uav_id: 15.0 for r in plan.routes})
    legend = ax.get_legend()
    n = len(legend.get_texts())
    assert 50 < n <= 2 * LEGEND_ROWS
    assert legend_layout(n) == (2, 7.0)
    assert {t.get_fontsize() for t in legend.get_texts()} == {7.0}
    plt.close(ax.figure)


@given(st.integers(min_value=0, max_value=400))
def test_legend_layout_uses_the_fewest_columns_that_hold_every_line(n: int) -> None:
    """Columns hold all lines at most LEGEND_ROWS each, and one fewer would not."""
    ncol, size = legend_layout(n)
    assert ncol * LEGEND_ROWS >= n
    assert ncol == 1 or (ncol - 1) * LEGEND_ROWS < n
    assert 6.0 <= size <= 8.0


def test_duration_mapping_wins_over_speed() -> None:
    """An explicit duration in seconds is shown as is, abbreviated h:mm."""
    plan = hand_plan()
    assert route_label(plan, 0, speed=1.0, duration=2820.0).endswith(" · 0:47 h")


def test_idle_uav_is_marked_idle() -> None:
    """A UAV with no targets gets 0:00 h and the word idle."""
    plan = hand_plan(routes=[[0, 1, 2], []])
    assert route_label(plan, 1, speed=12.0) == "u2 0.0 km · 0:00 h (idle)"


def test_hours_minutes_rounds_to_the_minute() -> None:
    """Seconds become h:mm, rounded to the nearest minute."""
    assert [hours_minutes(s) for s in (0.0, 29.0, 31.0, 3599.0, 36_000.0)] == [
        "0:00 h",
        "0:00 h",
        "0:01 h",
        "1:00 h",
        "10:00 h",
    ]


def test_target_entry_mentions_numbers_only_when_drawn() -> None:
    """Above LABEL_LIMIT targets no numbers are drawn, so the legend says just 'target'."""
    small = plot_plan(hand_plan())
    big = plot_plan(crowded_plan(n_uavs=5, n_targets=200), layers=["routes", "numbers"])
    assert "target (number: visiting order)" in _legend_texts(small)
    assert "target" in _legend_texts(big)
    assert not any("visiting order" in t for t in _legend_texts(big))
    plt.close(small.figure)
    plt.close(big.figure)


def test_reference_names_the_axes_and_note_sits_under_the_title() -> None:
    """The axis titles name the given reference and the note is drawn on the axes."""
    ax = plot_plan(hand_plan(), reference="plan centre", note="graph not stored")
    assert ax.get_xlabel() == "east of plan centre (km)"
    assert ax.get_ylabel() == "north of plan centre (km)"
    assert "graph not stored" in [t.get_text() for t in ax.texts]
    plt.close(ax.figure)


def test_default_axes_count_from_the_origin_without_a_note() -> None:
    """A planned scenario's axes read 'of origin' and carry no note."""
    ax = plot_plan(hand_plan(), layers=["threats", "routes"])
    assert ax.get_xlabel() == "east of origin (km)" and not ax.texts
    plt.close(ax.figure)
