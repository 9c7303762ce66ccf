"""Shared look of every missionplan figure: the headless backend, UAV colours, km ticks.

Importing this module selects matplotlib's ``Agg`` backend before ``pyplot`` is loaded,
so plotting never needs (or opens) a display. Every other plotting module imports it
first.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.axes import Axes  # noqa: E402
from matplotlib.colors import to_rgba  # noqa: E402
from matplotlib.ticker import FuncFormatter  # noqa: E402

__all__ = [
    "uav_colours",
    "get_ax",
    "use_km",
    "set_metric_axes",
    "LABEL_LIMIT",
    "KM_THRESHOLD",
]

# Gap filled: target numbers are drawn only up to this many targets; above it the numbers
# overlap into a grey smear at any sensible figure size, and the line colour plus order
# along the line already tell the story.
LABEL_LIMIT = 80

# Gap filled: axes whose larger extent is at least this many metres get km tick labels
# (a 40 km square reads "0 10 20 30 40" rather than "0 10000 ..."); smaller ones stay in m.
KM_THRESHOLD = 5_000.0


def uav_colours(n: int) -> list[tuple[float, float, float, float]]:
    """``n`` distinct RGBA colours, one per UAV, in a fixed order.

    Up to 10 UAVs get ``tab10`` (the most distinct set); up to 20 get ``tab20`` and up to
    60 the categorical colours of ``tab20``, ``tab20b`` and ``tab20c``, reordered so
    neighbours in UAV order differ in hue; beyond 60 the colours repeat (the legend still
    names each UAV).
    """
    if n <= 10:
        names: tuple[str, ...] = ("tab10",)
    elif n <= 20:
        names = ("tab20",)
    else:
        names = ("tab20", "tab20b", "tab20c")
    maps = [list(plt.get_cmap(name).colors) for name in names]  # type: ignore[attr-defined]
    if names == ("tab10",):
        base = [to_rgba(c) for c in maps[0]]
    else:
        # tab20* list shades of one hue next to each other; take every other shade of all
        # maps first, then the rest, so consecutive UAVs differ in hue, not just lightness.
        base = [to_rgba(c) for shade in (0, 1) for cmap in maps for c in cmap[shade::2]]
    return [base[i % len(base)] for i in range(n)]


def get_ax(ax: Axes | None, figsize: tuple[float, float] = (9.0, 8.0)) -> Axes:
    """``ax`` itself, or the axes of a new figure when ``ax`` is ``None``."""
    if ax is not None:
        return ax
    _, new_ax = plt.subplots(figsize=figsize)
    return new_ax


def use_km(extent_m: float) -> bool:
    """Whether an axis spanning ``extent_m`` metres is labelled in km (see KM_THRESHOLD)."""
    return extent_m >= KM_THRESHOLD


def set_metric_axes(ax: Axes, extent_m: float, reference: str = "origin") -> None:
    """Equal aspect, metre data with m or km tick labels, east/north axis titles.

    ``reference`` names the point (0, 0) stands for, so the axis titles stay true: the
    scenario's ``"origin"`` (the local frame's tangent point) when it is known, else e.g.
    ``"plan centre"`` (a build folder that does not record the origin).
    """
    ax.set_aspect("equal", adjustable="box")
    if use_km(extent_m):
        fmt = FuncFormatter(lambda v, _pos: f"{v / 1000:g}")
        ax.xaxis.set_major_formatter(fmt)
        ax.yaxis.set_major_formatter(fmt)
        unit = "km"
    else:
        unit = "m"
    ax.set_xlabel(f"east of {reference} ({unit})")
    ax.set_ylabel(f"north of {reference} ({unit})")
