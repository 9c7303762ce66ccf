"""Write a plan map to a PNG file (the ``missionplan plot`` and ``build --plot`` output)."""

from __future__ import annotations

import math
import os
import tempfile
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import TYPE_CHECKING

import matplotlib.pyplot as plt

from missionplan.missions.plan import Plan
from missionplan.plotting.plot_plan import LAYERS, plot_plan

if TYPE_CHECKING:
    from missionplan.scenario.config import ScenarioFile

__all__ = ["write_plan_png"]


def write_plan_png(
    plan: Plan,
    path: str | os.PathLike[str],
    scenario_file: ScenarioFile | None = None,
    dpi: int = 150,
    layers: Iterable[str] = LAYERS,
    speeds: Mapping[str, float] | None = None,
) -> Path:
    """Render :func:`plot_plan` to ``path`` as PNG and return the path.

    The figure widens with the number of legend columns (25 entries each) so the map
    itself keeps its size, and is cropped to its contents so the legend is never cut. Speeds for the legend's durations come from
    ``scenario_file.vehicles`` (UAV id → :class:`VehicleConfig`) when given, else from
    ``speeds`` (UAV id → m/s). The file is
    written to a temporary name beside ``path`` and renamed, so a reader never sees half a
    PNG.
    """
    speeds = dict(speeds or {})
    if scenario_file is not None:
        speeds = {uid: float(v.speed) for uid, v in scenario_file.vehicles.items()}
    ncol = max(1, math.ceil((len(plan.routes) + 5) / 25))
    fig, ax = plt.subplots(figsize=(8.5 + 2.3 * ncol, 8.0), layout="constrained")
    try:
        plot_plan(plan, ax=ax, layers=layers, speeds=speeds)
        out = Path(path)
        out.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(suffix=".png", dir=out.parent, prefix=f".{out.name}.")
        os.close(fd)
        try:
            fig.savefig(
                tmp,
                dpi=dpi,
                format="png",
                metadata={"Software": None},
                bbox_inches="tight",
                pad_inches=0.15,
            )
            os.replace(tmp, out)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise
    finally:
        plt.close(fig)
    return out
