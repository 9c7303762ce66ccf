"""The paper's §2 experiment: TE, PE and Two-Stage, with and without refinement.

For every target count and seed, :func:`run_instance` builds one feasible paths graph of
:func:`~missionplan.bench.instances.paper_instance` and runs the three assignment methods on
it (§1.3); each assignment is then refined (sub-path exchange) from that very assignment,
so "with refinement" and "without" differ by the refinement alone and the improvement of
Fig. 1.3 is a paired difference.

Gap filled, distances: the paper's figures say "Distances are Euclidean", so the default
``distances="euclidean"`` plans on the complete straight-line FPG
(:func:`missionplan.graph.euclidean.euclidean_fpg`), threats unused; ``"threat"`` plans on
the Voronoi/REG FPG of §1.2 (:func:`missionplan.graph.build.build_fpg`) with default
thresholds, which is what ``missionplan build`` flies.

Gap filled, randomness: refinement of run (seed, method) gets
``numpy.random.default_rng(seed)``, the generator :func:`missionplan.plan` would make for
that seed, fresh for every run, so results do not depend on run order or ``jobs``.

A run that raises is recorded with ``status="error"`` and the exception text; if the FPG
itself cannot be built, all runs of that instance are recorded so. Nothing is hidden.

Not in the paper, opt-in (``polish=True``): one seventh run per instance, method
``"two-stage+polish"`` (:data:`missionplan.bench.table.POLISHED`), is the refined
Two-Stage routes of that very instance and seed, polished by
:func:`missionplan.refine.polish.polish`; its ``time_s`` is assignment + refinement +
polish. The paper's six runs are computed exactly as without it (refinement is called
directly, never through the planner, so they are never polished). Gap filled: the
library default stays the paper's six runs so callers and files that expect them are
unchanged; ``missionplan bench paper`` asks for the seventh.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass
from typing import Literal

import numpy as np

from missionplan.bench.instances import paper_instance
from missionplan.bench.runs import RunRecord, sort_key
from missionplan.bench.table import POLISHED
from missionplan.graph.fpg import FeasiblePathsGraph
from missionplan.scenario.model import Scenario
from missionplan.scenario.params import METHODS, PlannerParams

__all__ = [
    "Distances",
    "InstanceTask",
    "run_instance",
    "run_paper_bench",
    "route_lengths",
    "PAPER_TARGETS",
    "PAPER_SEEDS",
]

Distances = Literal["euclidean", "threat"]
PAPER_TARGETS: tuple[int, ...] = (8, 16, 24, 32, 40, 48)
PAPER_SEEDS = 20


@dataclass(frozen=True)
class InstanceTask:
    """One instance of the bench: ``paper_instance(seed, targets)`` planned on ``distances``.

    ``polish`` adds the seventh run (Two-Stage + ref. + polish, not in the paper).
    """

    seed: int
    targets: int
    distances: Distances = "euclidean"
    polish: bool = False

    def runs(self) -> list[tuple[str, bool]]:
        """(method, refine) of every run of this instance, in record order."""
        out = [(m, r) for m in METHODS for r in (False, True)]
        return out + [(POLISHED, True)] if self.polish else out


def _build_fpg(scenario: Scenario, distances: Distances) -> FeasiblePathsGraph:
    if distances == "euclidean":
        from missionplan.graph.euclidean import euclidean_fpg

        return euclidean_fpg(scenario.uav_xy, scenario.target_xy)
    from missionplan.graph.build import build_fpg

    return build_fpg(scenario, PlannerParams())


def _assign(fpg: FeasiblePathsGraph, params: PlannerParams) -> list[list[int]]:
    from missionplan.assign import assign

    return [list(r) for r in assign(fpg, params)]


def _refine(
    fpg: FeasiblePathsGraph, routes: list[list[int]], params: PlannerParams, seed: int
) -> list[list[int]]:
    from missionplan.refine import refine

    refined, _stats = refine(fpg, routes, params, np.random.default_rng(seed))
    return [list(r) for r in refined]


def _polish(
    fpg: FeasiblePathsGraph, routes: list[list[int]], params: PlannerParams
) -> list[list[int]]:
    from missionplan.refine.polish import polish

    polished, _stats = polish(fpg, routes, params)
    return [list(r) for r in polished]


def route_lengths(fpg: FeasiblePathsGraph, routes: Sequence[Sequence[int]]) -> np.ndarray:
    """λ_i of each route (eq. 3 summed over legs, via ``fpg.leg_cost``), in metres.

    Raises
    ------
    ValueError
        When the routes do not cover every target exactly once (§1.1 conditions 1-2) or a
        leg is infeasible (infinite cost).
    """
    flat = [int(j) for r in routes for j in r]
    if sorted(flat) != list(range(fpg.n_targets)):
        raise ValueError("routes must visit every target exactly once")
    out = np.zeros(len(routes))
    for i, seq in enumerate(routes):
        nodes = np.array([fpg.uav_node(i), *(fpg.target_node(int(j)) for j in seq)])
        out[i] = fpg.leg_cost[nodes[:-1], nodes[1:]].sum()
    if not np.isfinite(out).all():
        raise ValueError("a route uses an infeasible leg")
    return out


def _error_text(exc: BaseException) -> str:
    return f"{type(exc).__name__}: {exc}".replace("\n", " ")[:300]


def run_instance(task: InstanceTask) -> list[RunRecord]:
    """The six runs (3 methods × refinement off/on) of one instance, never raising.

    With ``task.polish`` a seventh: the refined Two-Stage routes, polished.
    """
    nan = math.nan

    def record(method: str, refine: bool, graph_s: float, **kw: object) -> RunRecord:
        base: dict[str, object] = {
            "max_km": nan,
            "mean_km": nan,
            "max_minus_mean_km": nan,
            "time_s": nan,
            "status": "error",
            "error": "",
        }
        base.update(kw)
        return RunRecord(
            task.seed, task.targets, task.distances, method, refine, graph_s=graph_s, **base
        )  # type: ignore[arg-type]

    scenario = paper_instance(task.seed, task.targets)
    t0 = time.perf_counter()
    try:
        fpg = _build_fpg(scenario, task.distances)
    except Exception as exc:  # recorded, not raised: a failed instance is a result
        graph_s = time.perf_counter() - t0
        text = "graph: " + _error_text(exc)
        return [record(m, r, graph_s, error=text) for m, r in task.runs()]
    graph_s = time.perf_counter() - t0

    def measured(lengths: np.ndarray, seconds: float) -> dict[str, object]:
        mx, mean = float(lengths.max()) / 1000, float(lengths.mean()) / 1000
        return {
            "max_km": mx,
            "mean_km": mean,
            "max_minus_mean_km": mx - mean,
            "time_s": seconds,
            "status": "ok",
        }

    out: list[RunRecord] = []
    for method in METHODS:
        params = PlannerParams(method=method, refine=False)  # type: ignore[arg-type]
        try:
            t1 = time.perf_counter()
            routes = _assign(fpg, params)
            assign_s = time.perf_counter() - t1
            out.append(
                record(method, False, graph_s, **measured(route_lengths(fpg, routes), assign_s))
            )
        except Exception as exc:
            text = "assignment: " + _error_text(exc)
            out += [record(m, r, graph_s, error=text) for m, r in task.runs() if m in _of(method)]
            continue
        params = PlannerParams(method=method, refine=True)  # type: ignore[arg-type]
        try:
            t1 = time.perf_counter()
            refined = _refine(fpg, routes, params, task.seed)
            refine_s = time.perf_counter() - t1
            lengths = route_lengths(fpg, refined)
            out.append(record(method, True, graph_s, **measured(lengths, assign_s + refine_s)))
        except Exception as exc:
            text = "refinement: " + _error_text(exc)
            out += [
                record(m, True, graph_s, error=text)
                for m, r in task.runs()
                if r and m in _of(method)
            ]
            continue
        if task.polish and method == "two-stage":
            try:
                t1 = time.perf_counter()
                polished = _polish(fpg, refined, params)
                polish_s = time.perf_counter() - t1
                lengths = route_lengths(fpg, polished)
                total_s = assign_s + refine_s + polish_s
                out.append(record(POLISHED, True, graph_s, **measured(lengths, total_s)))
            except Exception as exc:
                out.append(record(POLISHED, True, graph_s, error="polish: " + _error_text(exc)))
    return out


def _of(method: str) -> tuple[str, ...]:
    """The bench methods whose runs start from ``method``'s assignment."""
    return (method, POLISHED) if method == "two-stage" else (method,)


def run_paper_bench(
    seeds: Iterable[int],
    targets: Iterable[int],
    distances: Distances = "euclidean",
    jobs: int = 1,
    on_done: Callable[[InstanceTask], None] | None = None,
    polish: bool = False,
) -> list[RunRecord]:
    """Run every (seed, targets) instance, over ``jobs`` processes, and return sorted rows.

    ``polish`` adds each instance's seventh run, Two-Stage + ref. + polish (not in the
    paper; see the module docstring).

    ``jobs == 1`` runs in this process (no pool). With more, instances are spread over a
    :class:`~concurrent.futures.ProcessPoolExecutor`; a worker that dies is recorded as an
    error on all runs of its instance. ``on_done`` is called once per finished
    instance (the CLI's progress bar).
    """
    tasks = [InstanceTask(int(s), int(t), distances, polish) for t in targets for s in seeds]
    records: list[RunRecord] = []
    if jobs <= 1:
        for task in tasks:
            records += run_instance(task)
            if on_done:
                on_done(task)
    else:
        with ProcessPoolExecutor(max_workers=jobs) as pool:
            futures = {pool.submit(run_instance, t): t for t in tasks}
            for fut in as_completed(futures):
                task = futures[fut]
                try:
                    records += fut.result()
                except Exception as exc:  # the worker process itself failed
                    records += _failed(task, "worker: " + _error_text(exc))
                if on_done:
                    on_done(task)
    return sorted(records, key=sort_key)


def _failed(task: InstanceTask, text: str) -> list[RunRecord]:
    nan = math.nan
    return [
        RunRecord(
            task.seed, task.targets, task.distances, m, r, nan, nan, nan, nan, nan, "error", text
        )
        for m, r in task.runs()
    ]
