"""Files of ``missionplan bench paper``: runs.csv, table.md and the three §2 figures."""

from __future__ import annotations

import os
import platform
from collections.abc import Mapping, Sequence
from pathlib import Path

import matplotlib.pyplot as plt

from missionplan.bench.runs import RunRecord, write_runs_csv
from missionplan.bench.table import SERIES, Cell, aggregate, aggregate_improvement, paper_tables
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


def _figure(
    path: Path,
    cells: Mapping[tuple, Cell],
    series: Sequence[tuple[str, bool | None]],
    ylabel: str,
    title: str,
    dpi: int,
) -> None:
    """One §2 figure (:func:`plot_bench_metric` on a 7 x 5 in canvas) saved to ``path``."""
    fig, ax = plt.subplots(figsize=(7.0, 5.0), layout="constrained")
    try:
        plot_bench_metric(cells, series, ax=ax, ylabel=ylabel, title=title)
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
    methods: list[tuple[str, bool | None]] = [(m, None) for m in ("te", "pe", "two-stage")]
    figures = (
        (
            aggregate(records, lambda r: r.max_km),
            list(SERIES),
            "max path length max λ_i (km)",
            "Maximum path length (cf. Fig. 1.2)",
        ),
        (
            aggregate_improvement(records),
            methods,
            "max λ_i without − with refinement (km)",
            "Improvement from refinement (cf. Fig. 1.3)",
        ),
        (
            aggregate(records, lambda r: r.max_minus_mean_km),
            list(SERIES),
            "max λ_i − mean λ_i (km)",
            "Max minus mean path length (cf. Fig. 1.4)",
        ),
    )
    for path, (cells, series, ylabel, title) in zip(paths[2:], figures, strict=True):
        _figure(path, cells, series, ylabel, f"{title}\n{note}", dpi)
    return paths
