"""Tests of the bench's aggregation into means ± std and markdown."""

from __future__ import annotations

import math

import pytest

from missionplan.bench.runs import RunRecord
from missionplan.bench.table import SERIES, aggregate, aggregate_improvement, markdown_table


def _r(seed: int, method: str, refine: bool, mx: float, ok: bool = True) -> RunRecord:
    return RunRecord(
        seed,
        8,
        "euclidean",
        method,
        refine,
        mx if ok else math.nan,
        10.0,
        mx - 10.0 if ok else math.nan,
        0.0,
        0.0,
        "ok" if ok else "error",
        "",
    )


def test_mean_and_sample_std() -> None:
    """A cell's mean and ddof=1 standard deviation are over its ok runs only."""
    rows = [_r(0, "te", False, 30.0), _r(1, "te", False, 34.0), _r(2, "te", False, 0, ok=False)]
    c = aggregate(rows, lambda r: r.max_km)[(8, "te", False)]
    assert (c.mean, c.n, c.failed) == (32.0, 2, 1)
    assert c.std == pytest.approx(math.sqrt(8.0))
    assert "(n=2)" in c.text()


def test_improvement_is_paired_per_seed() -> None:
    """Improvement is unrefined minus refined max per seed; an unpaired seed is not used."""
    rows = [
        _r(0, "pe", False, 30.0),
        _r(0, "pe", True, 26.0),
        _r(1, "pe", False, 40.0),
        _r(1, "pe", True, 0.0, ok=False),
    ]
    c = aggregate_improvement(rows)[(8, "pe")]
    assert (c.mean, c.n, c.failed) == (4.0, 1, 1)


def test_markdown_has_a_row_per_target_count_and_a_column_per_series() -> None:
    """The table has a header of the six series and one row per target count."""
    rows = [_r(s, m, r, 30.0 + s) for s in range(2) for m, r in SERIES]
    text = markdown_table(aggregate(rows, lambda r: r.max_km), list(SERIES))
    lines = text.splitlines()
    assert lines[0].count("|") == 8 and "Two-Stage + ref." in lines[0]
    assert len(lines) == 3 and lines[2].startswith("| 8 | 30.50 ± 0.71")
