"""``missionplan bench scale``: seconds per pipeline stage as threats, targets and UAVs grow.

Three sweeps, each varying one size with the other two at a base value, on
:func:`~missionplan.bench.instances.random_instance` scenarios (uniform in a 40 km square,
the paper's §2 setting grown). Each point plans with :func:`missionplan.plan` (default
:class:`PlannerParams`: Two-Stage with refinement) and reads its stage timings ``graph``,
``paths``, ``assignment``, ``refinement``; ``export`` is the time to render and write every
exporter file (``.plan``, ``.waypoints``, ``.mission.json``, ``summary.json``,
``plan.geojson``) into a temporary folder, or NaN with a note when :mod:`missionplan.export`
is not available. A point that fails is kept with its error.

Gap filled: with ``repeat > 1`` each stage's time is the minimum over repeats (the least
disturbed measurement on a shared machine); the plans are identical across repeats.
"""

from __future__ import annotations

import math
import tempfile
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from missionplan.bench.fit import FASTER_MARGIN, loglog_slope, nlogn_slope
from missionplan.bench.instances import random_instance

__all__ = [
    "ScalePoint",
    "SCALE_STAGES",
    "DEFAULT_GRID",
    "run_scale_bench",
    "measure_point",
    "scale_table",
    "Sweep",
    "write_scale_outputs",
]

SCALE_STAGES: tuple[str, ...] = ("graph", "paths", "assignment", "refinement", "export")


@dataclass(frozen=True)
class Sweep:
    """One axis of the grid: ``vary`` ∈ {threats, targets, uavs} over ``values``."""

    vary: str
    values: tuple[int, ...]


@dataclass(frozen=True)
class ScalePoint:
    """Timings (s) of one (threats, targets, uavs) instance, by stage, and its status."""

    vary: str
    threats: int
    targets: int
    uavs: int
    seconds: dict[str, float]
    status: str = "ok"
    error: str = ""

    @property
    def size(self) -> int:
        return int(getattr(self, self.vary))


# Base sizes the other two axes sit at while one is swept.
BASE: dict[str, int] = {"threats": 160, "targets": 64, "uavs": 8}
DEFAULT_GRID: tuple[Sweep, ...] = (
    Sweep("threats", (40, 160, 640, 1280)),
    Sweep("targets", (16, 64, 256)),
    Sweep("uavs", (2, 8, 32)),
)


def _export_seconds(plan: object) -> float:
    try:
        from missionplan.export.bundle import render_bundle
        from missionplan.export.outdir import write_output_dir
        from missionplan.missions.mission import build_missions
        from missionplan.scenario.config import MissionConfig, Origin, ScenarioFile
        from missionplan.scenario.geodesy import LocalFrame
    except ImportError:
        return math.nan
    sc = plan.scenario  # type: ignore[attr-defined]
    origin = Origin(47.0, 8.0, 400.0)
    from missionplan.scenario.config import VehicleConfig

    sf = ScenarioFile(
        path="<bench>",
        name=sc.name,
        frame="local",
        origin=origin,
        local_frame=LocalFrame(origin),
        scenario=sc,
        params=plan.params,
        seed=plan.seed,  # type: ignore[attr-defined]
        vehicles={u.id: VehicleConfig(sysid=i + 1) for i, u in enumerate(sc.uavs)},
        mission=MissionConfig(),
    )
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="mp-scale-") as tmp:
        files = render_bundle(plan, sf, build_missions(plan, sf))  # type: ignore[arg-type]
        write_output_dir(f"{tmp}/out", files)
    return time.perf_counter() - t0


def measure_point(
    vary: str, threats: int, targets: int, uavs: int, seed: int = 0, repeat: int = 1
) -> ScalePoint:
    """Plan one random instance ``repeat`` times and keep each stage's fastest time."""
    from missionplan.planner import plan as make_plan

    sc = random_instance(
        seed,
        n_targets=targets,
        n_threats=threats,
        n_uavs=uavs,
        name=f"scale-d{threats}-t{targets}-u{uavs}",
    )
    best = {s: math.inf for s in SCALE_STAGES}
    try:
        for _ in range(max(1, repeat)):
            p = make_plan(sc, seed=seed)
            secs = {s: float(p.timings.get(s, math.nan)) for s in SCALE_STAGES[:4]}
            secs["export"] = _export_seconds(p)
            best = {
                s: min(best[s], secs[s]) if not math.isnan(secs[s]) else math.nan
                for s in SCALE_STAGES
            }
    except Exception as exc:  # recorded: a size the planner cannot do is a result
        text = f"{type(exc).__name__}: {exc}".replace("\n", " ")[:200]
        return ScalePoint(
            vary, threats, targets, uavs, {s: math.nan for s in SCALE_STAGES}, "error", text
        )
    return ScalePoint(vary, threats, targets, uavs, best)


def run_scale_bench(
    grid: Sequence[Sweep] = DEFAULT_GRID,
    base: dict[str, int] | None = None,
    repeat: int = 1,
    on_done: Callable[[ScalePoint], None] | None = None,
) -> list[ScalePoint]:
    """Measure every point of every sweep, in order (one process: timings stay clean)."""
    base = {**BASE, **(base or {})}
    out: list[ScalePoint] = []
    for sweep in grid:
        for v in sweep.values:
            sizes = {**base, sweep.vary: int(v)}
            pt = measure_point(
                sweep.vary, sizes["threats"], sizes["targets"], sizes["uavs"], repeat=repeat
            )
            out.append(pt)
            if on_done:
                on_done(pt)
    return out


def _fmt(v: float) -> str:
    return "—" if math.isnan(v) else f"{v * 1000:.1f}"


def _slope_row(name: str, pts: Sequence[ScalePoint], sizes: Sequence[int]) -> str:
    ref = nlogn_slope(sizes) if len(pts) > 1 else math.nan
    cells = []
    for s in SCALE_STAGES:
        b = loglog_slope(sizes, [p.seconds[s] for p in pts])
        text = "—" if math.isnan(b) else f"{b:.2f}"
        if not math.isnan(b) and not math.isnan(ref) and b > ref + FASTER_MARGIN:
            text = f"**{text}** (> n log n)"
        cells.append(text)
    tail = "—" if math.isnan(ref) else f"{ref:.2f}"
    return f"| {name} | | | " + " | ".join(cells) + f" | n log n: {tail} |"


def scale_table(points: Sequence[ScalePoint]) -> str:
    """Markdown: per sweep a table of ms per stage and fitted log-log slopes per stage.

    Two slope rows: ``slope`` fits every point of the sweep; ``last step`` is the slope
    between its two largest sizes, where super-linear growth shows first (a fit over the
    whole range averages it away). A slope is marked **bold** (and "> n log n") when it
    exceeds n log n's own slope over the same sizes by more than :data:`FASTER_MARGIN`.
    """
    parts: list[str] = []
    for vary in dict.fromkeys(p.vary for p in points):
        pts = [p for p in points if p.vary == vary]
        head = ["threats", "targets", "uavs", *(f"{s} (ms)" for s in SCALE_STAGES), "status"]
        lines = [
            f"### Varying {vary}",
            "",
            "| " + " | ".join(head) + " |",
            "|" + "|".join(["---:"] * (len(head) - 1) + ["---"]) + "|",
        ]
        for p in pts:
            cells = [
                str(p.threats),
                str(p.targets),
                str(p.uavs),
                *(_fmt(p.seconds[s]) for s in SCALE_STAGES),
                p.status if p.status == "ok" else f"{p.status}: {p.error}",
            ]
            lines.append("| " + " | ".join(cells) + " |")
        ok = [p for p in pts if p.status == "ok"]
        sizes = [p.size for p in ok]
        lines.append(_slope_row("slope", ok, sizes))
        if len(ok) > 2:
            lines.append(_slope_row("last step", ok[-2:], sizes[-2:]))
        parts.append("\n".join(lines))
    return "\n\n".join(parts) + "\n"


def write_scale_outputs(
    points: Sequence[ScalePoint], outdir: str, header: str = "", dpi: int = 120
) -> list[str]:
    """Write ``scale.md`` (tables and slopes), ``scale.csv`` and ``scale.png`` to ``outdir``."""
    import csv
    from pathlib import Path

    import matplotlib.pyplot as plt

    from missionplan.plotting.plot_scale import plot_scale

    out = Path(outdir)
    out.mkdir(parents=True, exist_ok=True)
    md, csv_path, png = out / "scale.md", out / "scale.csv", out / "scale.png"
    md.write_text((header + "\n\n" if header else "") + scale_table(points), "utf-8")
    with csv_path.open("w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(
            [
                "vary",
                "threats",
                "targets",
                "uavs",
                *(f"{s}_s" for s in SCALE_STAGES),
                "status",
                "error",
            ]
        )
        for p in points:
            w.writerow(
                [
                    p.vary,
                    p.threats,
                    p.targets,
                    p.uavs,
                    *(
                        "" if math.isnan(p.seconds[s]) else f"{p.seconds[s]:.6f}"
                        for s in SCALE_STAGES
                    ),
                    p.status,
                    p.error,
                ]
            )
    sweeps = list(dict.fromkeys(p.vary for p in points))
    fig, axes = plt.subplots(
        1,
        max(1, len(sweeps)),
        figsize=(5.5 * max(1, len(sweeps)), 4.6),
        layout="constrained",
        squeeze=False,
    )
    try:
        for ax, vary in zip(axes[0], sweeps, strict=False):
            plot_scale(points, vary, ax=ax)
        fig.suptitle("missionplan stage timings (log-log)", fontsize=11)
        fig.savefig(png, dpi=dpi, metadata={"Software": None})
    finally:
        plt.close(fig)
    return [str(md), str(csv_path), str(png)]
