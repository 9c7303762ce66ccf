"""The whole plan on one map: risk shading, graphs, threats and every UAV's route."""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping

import numpy as np
from matplotlib.axes import Axes
from matplotlib.lines import Line2D

from missionplan.missions.plan import Plan
from missionplan.plotting._style import get_ax, set_metric_axes
from missionplan.plotting.plot_risk import plot_risk
from missionplan.plotting.plot_routes import plot_routes
from missionplan.plotting.plot_threats import plot_threats
from missionplan.plotting.plot_waypoint_graph import plot_waypoint_graph

__all__ = ["plot_plan", "LAYERS", "METHOD_LABELS", "plan_title"]

LAYERS: tuple[str, ...] = ("risk", "graph", "reg", "threats", "routes", "numbers")
METHOD_LABELS: dict[str, str] = {"te": "TE", "pe": "PE", "two-stage": "Two-Stage"}


def plan_title(plan: Plan) -> str:
    """``"<scenario> · Two-Stage + refinement · max path 52.3 km"``."""
    method = METHOD_LABELS.get(plan.params.method, plan.params.method)
    if plan.params.refine:
        method += " + refinement"
    return f"{plan.scenario.name} · {method} · max path {plan.max_length / 1000:.1f} km"


def plot_plan(
    plan: Plan,
    ax: Axes | None = None,
    layers: Iterable[str] = LAYERS,
    speeds: Mapping[str, float] | None = None,
    legend: bool = True,
) -> Axes:
    """Draw ``plan`` on ``ax`` layer by layer, with a title, legend and metric axes.

    Layers, bottom to top: ``risk`` (eq. (2) density, :func:`plot_risk`), ``graph`` (the
    AWG, faint), ``reg`` (REG kept edges, darker), ``threats``, ``routes`` and ``numbers``
    (visiting order of targets; drawn only up to ``LABEL_LIMIT`` targets). ``graph`` and
    ``reg`` are skipped when the plan has no waypoint graph (Euclidean FPG).

    The legend sits outside the axes on the right, one line per UAV with its length and,
    when ``speeds`` are given, its duration; it wraps into columns of 25 entries.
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
        plot_routes(plan, ax=ax, speeds=speeds, numbers=None if "numbers" in chosen else False)
    # The view is the area grown to every flown point: a route may leave the area through
    # a Voronoi vertex outside it, and it must not be cut off.
    pts = [np.array([[area.min_x, area.min_y], [area.max_x, area.max_y]])]
    pts += [np.asarray(r.polyline, float).reshape(-1, 2) for r in plan.routes]
    allp = np.vstack(pts)
    lo, hi = allp.min(axis=0), allp.max(axis=0)
    pad = 0.02 * float(max(hi - lo))
    ax.set_xlim(lo[0] - pad, hi[0] + pad)
    ax.set_ylim(lo[1] - pad, hi[1] + pad)
    set_metric_axes(ax, max(area.width, area.height))
    ax.set_title(plan_title(plan), fontsize=11)
    if legend:
        handles, labels = ax.get_legend_handles_labels()
        if "routes" in chosen and plan.routes:
            handles += [
                Line2D([], [], ls="none", marker="s", mfc="white", mec="black", ms=7),
                Line2D([], [], ls="none", marker="o", mfc="white", mec="black", ms=5),
            ]
            labels += ["UAV start", "target (number: visiting order)"]
        if handles:
            ncol = max(1, math.ceil(len(handles) / 25))
            ax.legend(
                handles,
                labels,
                loc="upper left",
                bbox_to_anchor=(1.01, 1.0),
                fontsize=7 if len(handles) > 12 else 8,
                ncol=ncol,
                frameon=False,
                borderaxespad=0.0,
            )
    return ax
