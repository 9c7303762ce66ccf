"""Means ± standard deviations of the paper bench, per target count and method (§2).

Pure aggregation over :class:`~missionplan.bench.runs.RunRecord` rows; the markdown is
what ``table.md`` holds and the figures plot the same :class:`Cell` values.

Beside the paper's six series, rows of method :data:`POLISHED` (Two-Stage, refined, then
polished by :mod:`missionplan.refine.polish`: NOT in the paper) get their own column,
marked with an asterisk and a footnote, whenever the records hold them.
"""

from __future__ import annotations

import math
from collections import defaultdict
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass

import numpy as np

from missionplan.bench.runs import RunRecord

__all__ = [
    "Cell",
    "aggregate",
    "aggregate_improvement",
    "markdown_table",
    "paper_tables",
    "SERIES",
    "POLISHED",
    "EXTRA_SERIES",
    "series_label",
    "series_in",
]

# (method, refine) in the order of the paper's legends.
SERIES: tuple[tuple[str, bool], ...] = tuple(
    (m, r) for m in ("te", "pe", "two-stage") for r in (False, True)
)
_LABEL = {"te": "TE", "pe": "PE", "two-stage": "Two-Stage"}

POLISHED = "two-stage+polish"
"""Method name of the bench's one run that is not in the paper: Two-Stage + ref. + polish."""
EXTRA_SERIES: tuple[tuple[str, bool], ...] = ((POLISHED, True),)
"""Series beyond the paper's six, shown when the records hold them."""
_EXTRA_LABEL = {POLISHED: "Two-Stage + ref. + polish*"}
_BASE = {POLISHED: "two-stage"}  # its unrefined counterpart, for the paired improvement
_FOOTNOTE = (
    "\\* Not in the paper: the Two-Stage run, refined, then polished by a min-max local "
    "search (2-opt, or-opt, relocate, swap; `missionplan.refine.polish`)."
)


def series_label(method: str, refine: bool | None) -> str:
    """``"PE"``, ``"PE + ref."``; ``refine=None`` gives the method name alone."""
    if method in _EXTRA_LABEL:
        return _EXTRA_LABEL[method]
    name = _LABEL.get(method, method)
    return f"{name} + ref." if refine else name


def series_in(records: Iterable[RunRecord]) -> list[tuple[str, bool]]:
    """The paper's six series, then each of :data:`EXTRA_SERIES` that ``records`` hold."""
    methods = {r.method for r in records}
    return [*SERIES, *(s for s in EXTRA_SERIES if s[0] in methods)]


@dataclass(frozen=True)
class Cell:
    """Statistics of one metric over the ok runs of a (targets, series) cell.

    ``std`` is the sample standard deviation (0 for a single run); ``sem`` the standard
    error of the mean; ``failed`` counts the runs of the cell that did not finish.
    """

    mean: float
    std: float
    n: int
    failed: int

    @property
    def sem(self) -> float:
        return self.std / math.sqrt(self.n) if self.n > 0 else math.nan

    def text(self, digits: int = 2) -> str:
        """``"52.31 ± 4.02"``; ``"(n=19)"`` appended when runs failed; ``"—"`` if none ran."""
        if self.n == 0:
            return f"— ({self.failed} failed)"
        s = f"{self.mean:.{digits}f} ± {self.std:.{digits}f}"
        return s + f" (n={self.n})" if self.failed else s


def _cell(values: Sequence[float], failed: int) -> Cell:
    v = np.asarray(values, dtype=float)
    if v.size == 0:
        return Cell(math.nan, math.nan, 0, failed)
    std = float(v.std(ddof=1)) if v.size > 1 else 0.0
    return Cell(float(v.mean()), std, int(v.size), failed)


def aggregate(
    records: Iterable[RunRecord], metric: Callable[[RunRecord], float]
) -> dict[tuple[int, str, bool], Cell]:
    """``(targets, method, refine) → Cell`` of ``metric`` over the ok runs."""
    ok: dict[tuple[int, str, bool], list[float]] = defaultdict(list)
    bad: dict[tuple[int, str, bool], int] = defaultdict(int)
    for r in records:
        key = (r.targets, r.method, r.refine)
        if r.ok:
            ok[key].append(metric(r))
        else:
            bad[key] += 1
    return {k: _cell(ok.get(k, []), bad.get(k, 0)) for k in sorted(set(ok) | set(bad))}


def aggregate_improvement(records: Iterable[RunRecord]) -> dict[tuple[int, str], Cell]:
    """``(targets, method) → Cell`` of max λ without refinement minus max λ with it (km).

    Paired per seed (Fig. 1.3): a seed counts only when both of its runs are ok. The
    polished run (:data:`POLISHED`) is paired with the unrefined Two-Stage run of its
    seed: its cell is the gain of refinement and polish together.
    """
    records = list(records)
    by: dict[tuple[int, str, int], dict[bool, RunRecord]] = defaultdict(dict)
    for r in records:
        by[(r.targets, r.method, r.seed)][r.refine] = r
    for r in records:
        if r.method in _BASE:
            base = by.get((r.targets, _BASE[r.method], r.seed), {}).get(False)
            if base is not None:
                by[(r.targets, r.method, r.seed)][False] = base
    ok: dict[tuple[int, str], list[float]] = defaultdict(list)
    bad: dict[tuple[int, str], int] = defaultdict(int)
    for (t, m, _s), pair in by.items():
        a, b = pair.get(False), pair.get(True)
        if a is not None and b is not None and a.ok and b.ok:
            ok[(t, m)].append(a.max_km - b.max_km)
        else:
            bad[(t, m)] += 1
    return {k: _cell(ok.get(k, []), bad.get(k, 0)) for k in sorted(set(ok) | set(bad))}


def markdown_table(
    cells: dict[tuple[int, str, bool], Cell] | dict[tuple[int, str], Cell],
    columns: Sequence[tuple[str, bool | None]],
    digits: int = 2,
) -> str:
    """A markdown table: one row per target count, one column per (method, refine)."""
    targets = sorted({k[0] for k in cells})
    head = ["targets", *(series_label(m, r) for m, r in columns)]
    lines = ["| " + " | ".join(head) + " |", "|" + "|".join(["---:"] * len(head)) + "|"]
    for t in targets:
        row = [str(t)]
        for m, r in columns:
            key = (t, m) if r is None else (t, m, r)
            c = cells.get(key)  # type: ignore[call-overload]
            row.append(c.text(digits) if c is not None else "")
        lines.append("| " + " | ".join(row) + " |")
    return "\n".join(lines)


def paper_tables(records: Sequence[RunRecord]) -> str:
    """The three tables of §2 (Figs. 1.2-1.4) as markdown sections, plus failures if any.

    A polished column (not in the paper) is added when the records hold one, with a
    footnote saying what it is.
    """
    series = series_in(records)
    methods: list[tuple[str, bool | None]] = [(m, None) for m, r in series if r]
    parts = [
        "### Maximum path length max λ_i (km), mean ± std over seeds (Fig. 1.2)",
        markdown_table(aggregate(records, lambda r: r.max_km), series),
        "### Improvement of max λ_i from refinement (km), paired per seed (Fig. 1.3)",
        markdown_table(aggregate_improvement(records), methods),
        "### max λ_i − mean λ_i (km) (Fig. 1.4)",
        markdown_table(aggregate(records, lambda r: r.max_minus_mean_km), series),
        "### Run time per run (s): assignment, plus refinement where refined "
        "(plus polish where polished)",
        markdown_table(aggregate(records, lambda r: r.time_s), series, digits=4),
    ]
    if len(series) > len(SERIES):
        parts.append(_FOOTNOTE)
    failed = [r for r in records if not r.ok]
    if failed:
        parts.append(f"### Failed runs ({len(failed)} of {len(records)})")
        parts.append("| seed | targets | method | refine | error |\n|---:|---:|---|---|---|")
        parts.extend(
            f"| {r.seed} | {r.targets} | {r.method} | {int(r.refine)} | {r.error} |"
            for r in failed
        )
    return "\n\n".join(parts) + "\n"
