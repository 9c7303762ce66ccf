"""Light shading of the eq. (2) threat density under a plan."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes
from matplotlib.colors import ListedColormap, LogNorm

from missionplan.plotting._style import get_ax
from missionplan.plotting.risk_field import risk_field
from missionplan.scenario.model import Scenario

__all__ = ["plot_risk"]

# The lower 70 % of "Reds": the darkest reds turn muddy brown under transparency.
_CMAP = ListedColormap(plt.get_cmap("Reds")(np.linspace(0.0, 0.7, 256)), name="risk")


def plot_risk(scenario: Scenario, ax: Axes | None = None, resolution: int = 300) -> Axes:
    """Shade Σ_j w_j/d⁴ (paper eq. (2)) over the scenario area, log-scaled, in light red.

    The density spans many decades (d⁻⁴), so the colour is logarithmic and clipped to the
    5th-99.5th percentile of the grid: the area between threats keeps a visible gradient
    and the spikes on the threats do not wash the rest out. Distances are floored at half a
    grid cell. Nothing is drawn when there are no threats.

    Parameters
    ----------
    scenario:
        Supplies the threats, their weights and the area.
    ax:
        Axes to draw on; a new figure when ``None``.
    resolution:
        Grid points along the longer side of the area.
    """
    ax = get_ax(ax)
    if not scenario.threats:
        return ax
    area = scenario.area
    assert area is not None
    longer = max(area.width, area.height)
    step = longer / max(2, resolution)
    xs = np.arange(area.min_x + step / 2, area.max_x, step)
    ys = np.arange(area.min_y + step / 2, area.max_y, step)
    field = risk_field(scenario.threat_xy, scenario.threat_weight, xs, ys, step / 2)
    positive = field[field > 0]
    if positive.size == 0:
        return ax
    lo, hi = np.percentile(positive, [5.0, 99.5])
    hi = max(hi, lo * 10)
    ax.imshow(
        np.clip(field, lo, hi),
        origin="lower",
        extent=(area.min_x, area.max_x, area.min_y, area.max_y),
        cmap=_CMAP,
        norm=LogNorm(vmin=lo, vmax=hi),
        alpha=0.45,
        interpolation="bilinear",
        zorder=0,
    )
    return ax
