"""Seconds per pipeline stage against problem size, log-log (``bench scale``)."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from matplotlib.axes import Axes
from matplotlib.ticker import NullFormatter

from missionplan.bench.fit import loglog_slope
from missionplan.bench.scale import SCALE_STAGES, ScalePoint
from missionplan.plotting._style import get_ax

__all__ = ["plot_scale"]

_COLOUR = {
    "graph": "tab:purple",
    "paths": "tab:blue",
    "assignment": "tab:green",
    "refinement": "tab:orange",
    "export": "tab:brown",
}


def plot_scale(points: Sequence[ScalePoint], vary: str, ax: Axes | None = None) -> Axes:
    """One line per stage over the sweep ``vary``, with its fitted slope in the legend.

    Grey reference lines show n and n log n through the first point of the slowest stage, so
    a stage steeper than them stands out. Points that failed or stages that were not
    measured (NaN, e.g. no exporter) are left out.
    """
    ax = get_ax(ax, figsize=(6.0, 4.5))
    pts = [p for p in points if p.vary == vary and p.status == "ok"]
    if not pts:
        ax.set_title(f"varying {vary}: no successful points", fontsize=9)
        return ax
    n = np.array([p.size for p in pts], dtype=float)
    top = 0.0
    for s in SCALE_STAGES:
        t = np.array([p.seconds[s] for p in pts])
        ok = np.isfinite(t) & (t > 0)
        if not ok.any():
            continue
        b = loglog_slope(n, t)
        label = f"{s} (slope {b:.2f})" if not math.isnan(b) else s
        ax.loglog(n[ok], t[ok], marker="o", ms=4, color=_COLOUR[s], label=label)
        top = max(top, float(t[ok][0]))
    if top > 0 and len(n) > 1:
        ref = n / n[0]
        ax.loglog(n, top * ref, color="0.6", ls=":", lw=1, label="∝ n")
        nl = n * np.log(np.maximum(n, 2.0))
        ax.loglog(n, top * nl / nl[0], color="0.4", ls="--", lw=1, label="∝ n log n")
    base = pts[0]
    others = ", ".join(
        f"{k}={getattr(base, k)}" for k in ("threats", "targets", "uavs") if k != vary
    )
    ax.set_xlabel(f"{vary} ({others})")
    ax.set_xticks(n, [str(int(v)) for v in n])
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.set_ylabel("seconds")
    ax.grid(True, which="both", alpha=0.25)
    ax.legend(fontsize=7, frameon=False)
    return ax
