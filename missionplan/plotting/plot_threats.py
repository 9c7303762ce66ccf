"""Threat markers and their keep-out circles."""

from __future__ import annotations

from matplotlib.axes import Axes
from matplotlib.collections import PatchCollection
from matplotlib.patches import Circle

from missionplan.plotting._style import get_ax
from missionplan.scenario.model import Scenario

__all__ = ["plot_threats"]


def plot_threats(scenario: Scenario, ax: Axes | None = None, marker_size: float = 30.0) -> Axes:
    """Draw each threat D_j as a dark-red triangle and its hard keep-out radius as a circle.

    Threats without a radius (the paper's point threats) get only the marker. The marker is
    labelled ``"threat"`` once for the legend.
    """
    ax = get_ax(ax)
    if not scenario.threats:
        return ax
    xy = scenario.threat_xy
    radius = scenario.threat_radius
    circles = [Circle((x, y), r) for (x, y), r in zip(xy, radius, strict=True) if r > 0]
    if circles:
        ax.add_collection(
            PatchCollection(
                circles,
                facecolor=(0.8, 0.1, 0.1, 0.08),
                edgecolor=(0.7, 0.0, 0.0, 0.7),
                linestyle="--",
                linewidth=0.8,
                zorder=2,
            )
        )
    ax.scatter(
        xy[:, 0],
        xy[:, 1],
        marker="^",
        s=marker_size,
        c="#8b0000",
        edgecolors="white",
        linewidths=0.5,
        zorder=5,
        label="threat",
    )
    return ax
