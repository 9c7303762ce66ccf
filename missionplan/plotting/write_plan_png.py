"""Write a plan map to a PNG file (the ``missionplan plot`` and ``build --plot`` output)."""

from __future__ import annotations

import io
import os
import tempfile
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import TYPE_CHECKING

import matplotlib.pyplot as plt

from missionplan.missions.plan import Plan
from missionplan.plotting.plot_plan import LAYERS, legend_layout, plot_plan

if TYPE_CHECKING:
    from missionplan.scenario.config import ScenarioFile

__all__ = ["render_plan_png", "write_plan_png", "COLUMN_WIDTH_IN"]

# Width (inches) one legend column of "u50 63.4 km · 0:54 h" at 7 pt needs beside the map.
COLUMN_WIDTH_IN = 1.9


def render_plan_png(
    plan: Plan,
    scenario_file: ScenarioFile | None = None,
    dpi: int = 150,
    layers: Iterable[str] = LAYERS,
    speeds: Mapping[str, float] | None = None,
    *,
    durations: Mapping[str, float] | None = None,
    reference: str = "origin",
    note: str | None = None,
) -> bytes:
    """Render :func:`plot_plan` as PNG bytes (same bytes for the same plan).

    The figure widens by :data:`COLUMN_WIDTH_IN` per legend column (as laid out by
    :func:`~missionplan.plotting.plot_plan.legend_layout`) so the map itself keeps its
    size, and is cropped to its contents so the legend is never cut. Speeds for the
    legend's durations come from ``scenario_file.vehicles`` (UAV id →
    :class:`VehicleConfig`) when given, else from ``speeds`` (UAV id → m/s); ``durations``
    (UAV id → s) win over both. ``reference`` and ``note`` go to :func:`plot_plan`.
    """
    speeds = dict(speeds or {})
    if scenario_file is not None:
        speeds = {uid: float(v.speed) for uid, v in scenario_file.vehicles.items()}
    fig, ax = plt.subplots(figsize=(8.5 + COLUMN_WIDTH_IN, 8.0), layout="constrained")
    try:
        plot_plan(
            plan,
            ax=ax,
            layers=layers,
            speeds=speeds,
            durations=durations,
            reference=reference,
            note=note,
        )
        leg = ax.get_legend()
        ncol = legend_layout(len(leg.get_texts()))[0] if leg is not None else 0
        fig.set_size_inches(8.5 + COLUMN_WIDTH_IN * max(ncol, 1), 8.0)
        buf = io.BytesIO()
        fig.savefig(
            buf,
            dpi=dpi,
            format="png",
            metadata={"Software": None},
            bbox_inches="tight",
            pad_inches=0.15,
        )
    finally:
        plt.close(fig)
    return buf.getvalue()


def write_plan_png(
    plan: Plan,
    path: str | os.PathLike[str],
    scenario_file: ScenarioFile | None = None,
    dpi: int = 150,
    layers: Iterable[str] = LAYERS,
    speeds: Mapping[str, float] | None = None,
    *,
    durations: Mapping[str, float] | None = None,
    reference: str = "origin",
    note: str | None = None,
) -> Path:
    """Write :func:`render_plan_png` to ``path`` and return the path.

    The file is written to a temporary name beside ``path`` and renamed, so a reader
    never sees half a PNG.
    """
    data = render_plan_png(
        plan,
        scenario_file,
        dpi=dpi,
        layers=layers,
        speeds=speeds,
        durations=durations,
        reference=reference,
        note=note,
    )
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(suffix=".png", dir=out.parent, prefix=f".{out.name}.")
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.replace(tmp, out)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return out
