"""The Voronoi waypoint graph (§1.2 steps 1-2) and its reduced edge graph (step 4)."""

from __future__ import annotations

from typing import Literal

import numpy as np
from matplotlib.axes import Axes
from matplotlib.collections import LineCollection

from missionplan.graph.fpg import WaypointGraph
from missionplan.plotting._style import get_ax

__all__ = ["plot_waypoint_graph"]

_STYLE = {
    "all": {"colors": "0.75", "linewidths": 0.4, "alpha": 0.7, "label": "waypoint graph"},
    "kept": {"colors": "0.5", "linewidths": 0.6, "alpha": 0.8, "label": "reduced graph (REG)"},
}


def plot_waypoint_graph(
    graph: WaypointGraph,
    ax: Axes | None = None,
    which: Literal["all", "kept"] = "all",
    fade: float = 1.0,
) -> Axes:
    """Draw the AWG edges faint (``which="all"``) or only the REG's kept edges darker.

    The two calls are layered: the whole augmented waypoint graph in light grey, then the
    edges that survive the eq. (2) risk threshold θ_r (``graph.kept``) in a darker grey, so
    the pruned edges read as the light ones. ``fade`` (0-1] scales the opacity down, for
    crowded plans.
    """
    ax = get_ax(ax)
    edges = np.asarray(graph.edges, dtype=int).reshape(-1, 2)
    if which == "kept":
        edges = edges[np.asarray(graph.kept, dtype=bool)]
    if len(edges) == 0:
        return ax
    segments = np.asarray(graph.xy, dtype=float)[edges]
    style = dict(_STYLE[which])
    style["alpha"] = float(style["alpha"]) * fade
    ax.add_collection(LineCollection(segments, zorder=1 if which == "all" else 2, **style))
    return ax
