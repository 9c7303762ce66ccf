"""Tests of bench run rows and their CSV file."""

from __future__ import annotations

import csv
import math
from pathlib import Path

from missionplan.bench.runs import RUN_COLUMNS, RunRecord, read_runs_csv, write_runs_csv


def _row(seed: int, method: str, refine: bool, ok: bool = True) -> RunRecord:
    v = 30.0 + seed if ok else math.nan
    return RunRecord(
        seed,
        8,
        "euclidean",
        method,
        refine,
        v,
        v / 2,
        v / 2,
        0.1,
        0.01,
        "ok" if ok else "error",
        "" if ok else "assignment: ValueError: boom",
    )


def test_columns_match_the_brief() -> None:
    """The CSV has seed, targets, method, refine, lengths, time and status/error."""
    for c in (
        "seed",
        "targets",
        "method",
        "refine",
        "max_km",
        "mean_km",
        "max_minus_mean_km",
        "time_s",
        "status",
        "error",
    ):
        assert c in RUN_COLUMNS


def test_round_trip_and_order(tmp_path: Path) -> None:
    """Rows come back equal, sorted by targets, seed, method and refinement."""
    rows = [_row(1, "two-stage", True), _row(0, "pe", False), _row(0, "te", True, ok=False)]
    path = write_runs_csv(rows, tmp_path / "runs.csv")
    with path.open() as fh:
        assert tuple(next(csv.reader(fh))) == RUN_COLUMNS
    back = read_runs_csv(path)
    assert [(r.seed, r.method) for r in back] == [(0, "te"), (0, "pe"), (1, "two-stage")]
    assert back[0].status == "error" and math.isnan(back[0].max_km)
    assert back[0].error.startswith("assignment: ValueError")
    assert back[2].max_km == 31.0 and back[2].refine is True
