"""One row of a benchmark: a (seed, targets, method, refine) run and how it went.

Rows are plain frozen dataclasses so worker processes can return them and the CSV writer,
the table and the figures all read the same fields. Lengths are km (the paper's 40 × 40
area units, §2), times seconds.
"""

from __future__ import annotations

import csv
import math
import os
from collections.abc import Iterable
from dataclasses import astuple, dataclass, fields
from pathlib import Path

__all__ = ["RunRecord", "RUN_COLUMNS", "write_runs_csv", "read_runs_csv", "sort_key"]


@dataclass(frozen=True)
class RunRecord:
    """One assignment run of the paper bench (§2).

    Attributes
    ----------
    seed, targets:
        The instance: :func:`missionplan.bench.instances.paper_instance(seed, targets)`.
    distances:
        ``"euclidean"`` (complete straight-line FPG) or ``"threat"`` (Voronoi/REG FPG).
    method:
        ``"te"``, ``"pe"`` or ``"two-stage"``.
    refine:
        Whether sub-path exchange refinement ran after the assignment.
    max_km, mean_km, max_minus_mean_km:
        max_i λ_i, mean_i λ_i and their difference (NaN when the run failed).
    graph_s:
        Seconds to build the instance's FPG (shared by its six runs).
    time_s:
        Seconds of this run: the assignment, plus the refinement when ``refine``.
    status:
        ``"ok"`` or ``"error"``.
    error:
        ``"ExceptionType: message"`` when ``status`` is not ``"ok"``, else empty.
    """

    seed: int
    targets: int
    distances: str
    method: str
    refine: bool
    max_km: float
    mean_km: float
    max_minus_mean_km: float
    graph_s: float
    time_s: float
    status: str
    error: str = ""

    @property
    def ok(self) -> bool:
        return self.status == "ok"


RUN_COLUMNS: tuple[str, ...] = tuple(f.name for f in fields(RunRecord))
_METHOD_ORDER = {"te": 0, "pe": 1, "two-stage": 2, "two-stage+polish": 3}


def sort_key(r: RunRecord) -> tuple[int, int, int, bool]:
    """Rows sort by targets, seed, method (TE, PE, Two-Stage), then refinement off/on."""
    return (r.targets, r.seed, _METHOD_ORDER.get(r.method, 99), r.refine)


def _cell(v: object) -> str:
    if isinstance(v, bool):
        return "1" if v else "0"
    if isinstance(v, float):
        return "" if math.isnan(v) else f"{v:.6f}"
    return str(v)


def write_runs_csv(records: Iterable[RunRecord], path: str | os.PathLike[str]) -> Path:
    """Write ``records`` sorted by :func:`sort_key`, one per line, header ``RUN_COLUMNS``.

    Floats are written with 6 decimals (mm for km, µs for seconds) so two runs of the same
    bench give byte-identical files apart from the timing columns.
    """
    out = Path(path)
    with out.open("w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(RUN_COLUMNS)
        for r in sorted(records, key=sort_key):
            w.writerow([_cell(v) for v in astuple(r)])
    return out


def read_runs_csv(path: str | os.PathLike[str]) -> list[RunRecord]:
    """Inverse of :func:`write_runs_csv` (empty float cells read back as NaN)."""

    def f(s: str) -> float:
        return float(s) if s else math.nan

    rows: list[RunRecord] = []
    with Path(path).open(newline="", encoding="utf-8") as fh:
        for d in csv.DictReader(fh):
            rows.append(
                RunRecord(
                    seed=int(d["seed"]),
                    targets=int(d["targets"]),
                    distances=d["distances"],
                    method=d["method"],
                    refine=d["refine"] == "1",
                    max_km=f(d["max_km"]),
                    mean_km=f(d["mean_km"]),
                    max_minus_mean_km=f(d["max_minus_mean_km"]),
                    graph_s=f(d["graph_s"]),
                    time_s=f(d["time_s"]),
                    status=d["status"],
                    error=d["error"],
                )
            )
    return rows
