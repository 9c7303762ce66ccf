"""The whole plan on one map: risk shading, graphs, threats and every UAV's route."""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping

import numpy as np
from matplotlib.axes import Axes
from matplotlib.lines import Line2D

from missionplan.missions.plan import Plan
from missionplan.plotting._style import LABEL_LIMIT, get_ax, set_metric_axes
from missionplan.plotting.plot_risk import plot_risk
from missionplan.plotting.plot_routes import plot_routes
from missionplan.plotting.plot_threats import plot_threats
from missionplan.plotting.plot_waypoint_graph import plot_waypoint_graph

__all__ = ["plot_plan", "LAYERS", "METHOD_LABELS", "plan_title", "legend_layout", "LEGEND_ROWS"]

LAYERS: tuple[str, ...] = ("risk", "graph", "reg", "threats", "routes", "numbers")
METHOD_LABELS: dict[str, str] = {"te": "TE", "pe": "PE", "two-stage": "Two-Stage"}


# Gap filled: at most this many legend lines per column. 34 lines of 7 pt text fill about
# two thirds of the 8 in figure height, so 50 UAVs (+ the symbol entries) take two columns
# of 28 rather than three of 25 beside a half-empty right margin.
LEGEND_ROWS = 34


def legend_layout(n_entries: int) -> tuple[int, float]:
    """``(columns, font size in pt)`` of a legend with ``n_entries`` lines.

    Columns are filled evenly, at most :data:`LEGEND_ROWS` lines each; the font drops from
    8 pt (up to 16 lines: a few UAVs, read at a glance) to 7 pt, and to 6.5 pt from three
    columns on (more than 68 lines), where width matters more than size.
    """
    ncol = max(1, math.ceil(n_entries / LEGEND_ROWS))
    if n_entries <= 16:
        size = 8.0
    elif ncol <= 2:
        size = 7.0
    else:
        size = 6.5
    return ncol, size


def plan_title(plan: Plan) -> str:
    """``"<scenario> · Two-Stage + refinement + polish · max path 52.3 km"``."""
    method = METHOD_LABELS.get(plan.params.method, plan.params.method)
    if plan.params.refine:
        method += " + refinement"
        if plan.params.polish:
            method += " + polish"
    return f"{plan.scenario.name} · {method} · max path {plan.max_length / 1000:.1f} km"


def plot_plan(
    plan: Plan,
    ax: Axes | None = None,
    layers: Iterable[str] = LAYERS,
    speeds: Mapping[str, float] | None = None,
    legend: bool = True,
    durations: Mapping[str, float] | None = None,
    reference: str = "origin",
    note: str | None = None,
) -> Axes:
    """Draw ``plan`` on ``ax`` layer by layer, with a title, legend and metric axes.

    Layers, bottom to top: ``risk`` (eq. (2) density, :func:`plot_risk`), ``graph`` (the
    AWG, faint), ``reg`` (REG kept edges, darker), ``threats``, ``routes`` and ``numbers``
    (visiting order of targets; drawn only up to ``LABEL_LIMIT`` targets). ``graph`` and
    ``reg`` are skipped when the plan has no waypoint graph (Euclidean FPG).

    The legend sits outside the axes on the right, one line per UAV with its length and,
    when ``durations`` (UAV id → s) or ``speeds`` (UAV id → m/s) are given, its duration
    (``"u1 49.8 km · 0:47 h"``, :func:`route_label`); :func:`legend_layout` picks its
    columns and font size so both numbers stay on every line at 50 UAVs.

    ``reference`` names the point the axes count from (``"origin"``, the scenario's local
    frame origin, or ``"plan centre"`` when that is unknown); ``note`` is a small grey line
    under the title, e.g. saying which layers a build folder cannot supply.
    """
    chosen = set(layers)
    unknown = chosen - set(LAYERS)
    if unknown:
        raise ValueError(f"unknown layers {sorted(unknown)}; choose from {', '.join(LAYERS)}")
    ax = get_ax(ax)
    scenario = plan.scenario
    area = scenario.area
    assert area is not None
    if "risk" in chosen:
        plot_risk(scenario, ax=ax)
    graph = plan.fpg.waypoint_graph if plan.fpg is not None else None
    # Many routes: the graphs recede further so the coloured routes stay readable.
    crowded = len(plan.routes) > 20 or len(scenario.targets) > 150
    if graph is not None:
        if "graph" in chosen:
            plot_waypoint_graph(graph, ax=ax, which="all", fade=0.6 if crowded else 1.0)
        if "reg" in chosen:
            plot_waypoint_graph(graph, ax=ax, which="kept", fade=0.5 if crowded else 1.0)
    if "threats" in chosen:
        many = len(scenario.threats) > 500
        plot_threats(scenario, ax=ax, marker_size=8.0 if many else 30.0)
    if "routes" in chosen:
        plot_routes(
            plan,
            ax=ax,
            speeds=speeds,
            durations=durations,
            numbers=None if "numbers" in chosen else False,
        )
    # The view is the area grown to every flown point: a route may leave the area through
    # a Voronoi vertex outside it, and it must not be cut off.
    pts = [np.array([[area.min_x, area.min_y], [area.max_x, area.max_y]])]
    pts += [np.asarray(r.polyline, float).reshape(-1, 2) for r in plan.routes]
    allp = np.vstack(pts)
    lo, hi = allp.min(axis=0), allp.max(axis=0)
    pad = 0.02 * float(max(hi - lo))
    ax.set_xlim(lo[0] - pad, hi[0] + pad)
    ax.set_ylim(lo[1] - pad, hi[1] + pad)
    set_metric_axes(ax, max(area.width, area.height), reference=reference)
    ax.set_title(plan_title(plan), fontsize=11, pad=16.0 if note else 6.0)
    if note:
        ax.text(
            0.5,
            1.008,
            note,
            transform=ax.transAxes,
            ha="center",
            va="bottom",
            fontsize=7.5,
            color="0.35",
        )
    if legend:
        handles, labels = ax.get_legend_handles_labels()
        if "routes" in chosen and plan.routes:
            handles += [
                Line2D([], [], ls="none", marker="s", mfc="white", mec="black", ms=7),
                Line2D([], [], ls="none", marker="o", mfc="white", mec="black", ms=5),
            ]
            numbered = "numbers" in chosen and len(scenario.targets) <= LABEL_LIMIT
            labels += ["UAV start", "target (number: visiting order)" if numbered else "target"]
        if handles:
            ncol, size = legend_layout(len(handles))
            ax.legend(
                handles,
                labels,
                loc="upper left",
                bbox_to_anchor=(1.01, 1.0),
                fontsize=size,
                ncol=ncol,
                frameon=False,
                borderaxespad=0.0,
                handlelength=1.5,
                handletextpad=0.5,
                columnspacing=1.2,
                labelspacing=0.35,
            )
    return ax
