"""Each UAV's flown path in its own colour, its start marked, its targets numbered."""

from __future__ import annotations

from collections.abc import Mapping

import matplotlib.patheffects as pe
import numpy as np
from matplotlib.axes import Axes

from missionplan.missions.plan import Plan
from missionplan.plotting._style import LABEL_LIMIT, get_ax, uav_colours

__all__ = ["plot_routes", "route_label", "hours_minutes"]


def hours_minutes(seconds: float) -> str:
    """``seconds`` as ``"h:mm h"`` rounded to the minute: 2820 s → ``"0:47 h"``."""
    minutes = int(round(seconds / 60.0))
    return f"{minutes // 60}:{minutes % 60:02d} h"


def route_label(
    plan: Plan, index: int, speed: float | None = None, duration: float | None = None
) -> str:
    """Legend text of route ``index``: ``"u1 49.8 km · 0:47 h"``, or the length alone.

    The duration is ``duration`` (seconds, e.g. ``summary.json``'s ``duration_s``) when
    given, else λ_i / ``speed`` plus the service times of the route's targets (the paper's
    optional task performance time, §1.1) when the speed is known; without either only the
    length is shown. Gap filled: the label is kept this short (one space, a middle dot, h:mm)
    so 50 UAVs fit the legend in two columns with both numbers on every line.
    """
    route = plan.routes[index]
    text = f"{route.uav_id} {route.length / 1000:.1f} km"
    if duration is None and speed is not None and speed > 0:
        service = {t.id: t.service_time for t in plan.scenario.targets}
        duration = route.length / speed + sum(service[t] for t in route.target_ids)
    if duration is not None:
        text += f" · {hours_minutes(duration)}"
    if not route.target_ids:
        text += " (idle)"
    return text


def plot_routes(
    plan: Plan,
    ax: Axes | None = None,
    speeds: Mapping[str, float] | None = None,
    numbers: bool | None = None,
    durations: Mapping[str, float] | None = None,
) -> Axes:
    """Draw every route's polyline, start (square) and targets (dots numbered 1, 2, ...).

    Each line carries its :func:`route_label` for the legend. Marker sizes and line widths
    shrink as the plan grows so 50 UAVs / 500 targets stay legible.

    Parameters
    ----------
    plan:
        The plan to draw.
    ax:
        Axes to draw on; a new figure when ``None``.
    speeds:
        UAV id → cruise speed (m/s), for durations in the legend.
    durations:
        UAV id → mission duration (s), used as is in the legend (wins over ``speeds``).
    numbers:
        Write each target's visiting order beside it; default: only when the scenario has
        at most ``LABEL_LIMIT`` targets (above that they overlap).
    """
    ax = get_ax(ax)
    speeds = speeds or {}
    durations = durations or {}
    n_targets = len(plan.scenario.targets)
    if numbers is None:
        numbers = n_targets <= LABEL_LIMIT
    big = n_targets > 150 or len(plan.routes) > 20
    line_width = 1.1 if big else 1.8
    dot = 12.0 if big else 28.0
    colours = uav_colours(len(plan.routes))
    halo = [pe.withStroke(linewidth=2.0, foreground="white")]

    assigned = {t for r in plan.routes for t in r.target_ids}
    free = [t.position for t in plan.scenario.targets if t.id not in assigned]
    if free:
        xy = np.asarray(free)
        ax.scatter(
            xy[:, 0],
            xy[:, 1],
            s=dot * 1.5,
            marker="x",
            c="black",
            zorder=6,
            label="unassigned target",
        )

    for i, (route, colour) in enumerate(zip(plan.routes, colours, strict=True)):
        line = np.asarray(route.polyline, dtype=float)
        ax.plot(
            line[:, 0],
            line[:, 1],
            color=colour,
            lw=line_width,
            zorder=4,
            solid_joinstyle="round",
            label=route_label(plan, i, speeds.get(route.uav_id), durations.get(route.uav_id)),
        )
        ax.scatter(
            line[0, 0],
            line[0, 1],
            marker="s",
            s=dot * 2.2,
            color=colour,
            edgecolors="black",
            linewidths=0.8,
            zorder=7,
        )
        is_target = np.array([k == "target" for k in route.vertex_kind], dtype=bool)
        pts = line[is_target]
        if len(pts):
            ax.scatter(
                pts[:, 0],
                pts[:, 1],
                s=dot,
                color=colour,
                edgecolors="black",
                linewidths=0.4,
                zorder=6,
            )
        if numbers:
            for order, (x, y) in enumerate(pts, start=1):
                ax.annotate(
                    str(order),
                    (x, y),
                    xytext=(3, 3),
                    textcoords="offset points",
                    fontsize=7,
                    color=colour,
                    fontweight="bold",
                    zorder=8,
                    path_effects=halo,
                )
    return ax
