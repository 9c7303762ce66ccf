"""Files of ``missionplan bench paper``: runs.csv, table.md and the three §2 figures."""

from __future__ import annotations

import os
import platform
from collections.abc import Sequence
from pathlib import Path

import matplotlib.pyplot as plt

from missionplan.bench.runs import RunRecord, write_runs_csv
from missionplan.bench.table import SERIES, aggregate, aggregate_improvement, paper_tables
from missionplan.plotting.plot_bench_metric import plot_bench_metric

__all__ = ["write_paper_outputs", "machine_note", "PAPER_FILES"]

PAPER_FILES: tuple[str, ...] = (
    "runs.csv",
    "table.md",
    "fig_1_2_max_length.png",
    "fig_1_3_refinement_gain.png",
    "fig_1_4_max_minus_mean.png",
)


def machine_note() -> str:
    """``"Linux x86_64, 2 CPUs, Python 3.11.2"`` — stated with every timing table."""
    return (
        f"{platform.system()} {platform.machine()}, {os.cpu_count()} CPUs, "
        f"Python {platform.python_version()}"
    )


def _figure(path: Path, draw: object, dpi: int) -> None:
    fig, ax = plt.subplots(figsize=(7.0, 5.0), layout="constrained")
    try:
        draw(ax)  # type: ignore[operator]
        fig.savefig(path, dpi=dpi, metadata={"Software": None})
    finally:
        plt.close(fig)


def write_paper_outputs(
    records: Sequence[RunRecord],
    outdir: str | os.PathLike[str],
    header: str = "",
    dpi: int = 120,
) -> list[Path]:
    """Write :data:`PAPER_FILES` into ``outdir`` (created) and return their paths.

    ``header`` (configuration, wall time, machine) opens ``table.md``.
    """
    out = Path(outdir)
    out.mkdir(parents=True, exist_ok=True)
    paths = [out / name for name in PAPER_FILES]
    write_runs_csv(records, paths[0])
    paths[1].write_text((header + "\n\n" if header else "") + paper_tables(records), "utf-8")
    dist = records[0].distances if records else "euclidean"
    used = "threats unused" if dist == "euclidean" else "Voronoi/REG paths around threats"
    n_seeds = len({r.seed for r in records})
    note = f"8 UAVs, 40 threats, 40 km square, {n_seeds} seeds; {dist} distances ({used})"
    max_cells = aggregate(records, lambda r: r.max_km)
    gain_cells = aggregate_improvement(records)
    gap_cells = aggregate(records, lambda r: r.max_minus_mean_km)
    methods: list[tuple[str, bool | None]] = [(m, None) for m in ("te", "pe", "two-stage")]
    _figure(
        paths[2],
        lambda ax: plot_bench_metric(
            max_cells,
            list(SERIES),
            ax=ax,
            ylabel="max path length max λ_i (km)",
            title=f"Maximum path length (cf. Fig. 1.2)\n{note}",
        ),
        dpi,
    )
    _figure(
        paths[3],
        lambda ax: plot_bench_metric(
            gain_cells,
            methods,
            ax=ax,
            ylabel="max λ_i without − with refinement (km)",
            title=f"Improvement from refinement (cf. Fig. 1.3)\n{note}",
        ),
        dpi,
    )
    _figure(
        paths[4],
        lambda ax: plot_bench_metric(
            gap_cells,
            list(SERIES),
            ax=ax,
            ylabel="max λ_i − mean λ_i (km)",
            title=f"Max minus mean path length (cf. Fig. 1.4)\n{note}",
        ),
        dpi,
    )
    return paths
