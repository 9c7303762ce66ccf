"""One metric of the paper bench against the number of targets (the style of Figs. 1.2-1.4)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
from matplotlib.axes import Axes

from missionplan.bench.table import EXTRA_SERIES, POLISHED, Cell, series_label
from missionplan.plotting._style import get_ax

__all__ = ["plot_bench_metric"]

_COLOUR = {"te": "tab:red", "pe": "tab:blue", "two-stage": "tab:green", POLISHED: "black"}
_MARKER = {"te": "o", "pe": "s", "two-stage": "^", POLISHED: "D"}
_EXTRA = {m for m, _ in EXTRA_SERIES}


def plot_bench_metric(
    cells: Mapping[tuple, Cell],
    series: Sequence[tuple[str, bool | None]],
    ax: Axes | None = None,
    ylabel: str = "",
    title: str = "",
) -> Axes:
    """Mean of each series vs targets, error bars ± one standard error of the mean.

    Colour and marker tell the method (TE red circles, PE blue squares, Two-Stage green
    triangles); refined runs are solid lines, unrefined dashed, like the paper's figures
    pair each method with its refined version. Series are nudged apart on the x axis so
    their error bars do not overlap. ``cells`` is keyed ``(targets, method, refine)``, or
    ``(targets, method)`` for series given with ``refine=None``.

    Series not in the paper (:data:`~missionplan.bench.table.EXTRA_SERIES`, the polished
    Two-Stage run) are appended whenever ``cells`` hold them, drawn black, dotted, with
    diamonds and an asterisked label, so every bench figure shows them beside the
    paper's series without being mistaken for one.
    """
    ax = get_ax(ax, figsize=(7.0, 5.0))
    targets = sorted({k[0] for k in cells})
    keyed = {k[1] for k in cells}
    by_refine = bool(series) and series[0][1] is not None
    series = list(series) + [
        (m, r if by_refine else None)
        for m, r in EXTRA_SERIES
        if m in keyed and all(m != s for s, _ in series)
    ]
    step = min(np.diff(targets)) if len(targets) > 1 else 1.0
    for i, (method, refine) in enumerate(series):
        keys = [(t, method) if refine is None else (t, method, refine) for t in targets]
        got = [(t, cells[k]) for t, k in zip(targets, keys, strict=True) if k in cells]
        got = [(t, c) for t, c in got if c.n > 0]
        if not got:
            continue
        x = np.array([t for t, _ in got], float) + (i - (len(series) - 1) / 2) * 0.04 * step
        y = np.array([c.mean for _, c in got])
        e = np.array([c.sem for _, c in got])
        ax.errorbar(
            x,
            y,
            yerr=e,
            color=_COLOUR.get(method),
            marker=_MARKER.get(method, "o"),
            ms=5,
            lw=1.6,
            capsize=2.5,
            ls=":" if method in _EXTRA else ("--" if refine is False else "-"),
            mfc="white" if refine is False else _COLOUR.get(method),
            label=series_label(method, refine),
        )
    ax.set_xticks(targets)
    ax.set_xlabel("number of targets")
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title, fontsize=10)
    ax.grid(True, alpha=0.3)
    if ax.get_legend_handles_labels()[0]:
        # Below the axes, in columns: inside, it would hide points of some series.
        ax.legend(
            fontsize=8, frameon=False, loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=3
        )
    return ax
