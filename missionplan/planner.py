"""The whole pipeline as one free function: scenario → FPG → assignment → refinement → plan.

Stages (the names used in timings, progress and ``summary.json``):
``graph`` (Voronoi WG, AWG, eq. (2) risk), ``paths`` (REG, step-5 searches, FPG and the
threshold iteration), ``assignment`` (§1.3 TE / PE / Two-Stage) and ``refinement``
(sub-path exchange).
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from typing import Protocol

import numpy as np

from missionplan.graph.fpg import FeasiblePathsGraph
from missionplan.missions.plan import Plan, Route, VertexKind
from missionplan.scenario.model import Scenario
from missionplan.scenario.params import PlannerParams

__all__ = ["plan", "assemble_plan", "PlanCallbacks", "STAGES"]

STAGES: tuple[str, ...] = ("graph", "paths", "assignment", "refinement")


class PlanCallbacks(Protocol):
    """Observer of the pipeline; the CLI's progress display implements it."""

    def on_stage_start(self, stage: str) -> None: ...

    def on_stage_end(self, stage: str, seconds: float) -> None: ...


class _Silent:
    def on_stage_start(self, stage: str) -> None:
        pass

    def on_stage_end(self, stage: str, seconds: float) -> None:
        pass


def plan(
    scenario: Scenario,
    params: PlannerParams | None = None,
    seed: int = 0,
    callbacks: PlanCallbacks | None = None,
) -> Plan:
    """Plan missions for every UAV of ``scenario`` (paper §1.2-§1.3).

    Parameters
    ----------
    scenario:
        UAVs, targets and threats in the local metric frame.
    params:
        Paper parameters; defaults are documented on :class:`PlannerParams`.
    seed:
        Seeds the one :class:`numpy.random.Generator` used (refinement's operator choice).
    callbacks:
        Told when each stage starts and ends.

    Raises
    ------
    missionplan.errors.PlanningError
        When no threshold relaxation lets every target be reached.
    """
    from missionplan.assign import assign
    from missionplan.graph.build import build_fpg
    from missionplan.refine import refine

    params = params or PlannerParams()
    cb = callbacks or _Silent()
    rng = np.random.default_rng(seed)
    timings: dict[str, float] = {}

    # build_fpg runs and reports the "graph" and "paths" stages itself.
    fpg = build_fpg(scenario, params, callbacks=cb)
    timings.update({k: float(v) for k, v in fpg.timings.items()})

    cb.on_stage_start("assignment")
    t0 = time.perf_counter()
    routes = assign(fpg, params)
    timings["assignment"] = time.perf_counter() - t0
    cb.on_stage_end("assignment", timings["assignment"])

    stats: dict[str, int] = {}
    if params.refine:
        cb.on_stage_start("refinement")
        t0 = time.perf_counter()
        routes, stats = refine(fpg, routes, params, rng)
        if params.polish:
            from missionplan.refine.polish import polish

            routes, polish_stats = polish(fpg, routes, params)
            stats.update({f"polish_{k}": v for k, v in polish_stats.items()})
        timings["refinement"] = time.perf_counter() - t0
        cb.on_stage_end("refinement", timings["refinement"])
    return assemble_plan(scenario, params, seed, fpg, routes, timings, stats)


def assemble_plan(
    scenario: Scenario,
    params: PlannerParams,
    seed: int,
    fpg: FeasiblePathsGraph,
    routes: Sequence[Sequence[int]],
    timings: dict[str, float] | None = None,
    stats: dict[str, int] | None = None,
) -> Plan:
    """Turn target orders (indices into ``scenario.targets``) into flown polylines."""
    if len(routes) != fpg.n_uavs:
        raise ValueError(f"need one route per UAV ({fpg.n_uavs}), got {len(routes)}")
    out: list[Route] = []
    for i, seq in enumerate(routes):
        uav = scenario.uavs[i]
        nodes = [fpg.uav_node(i), *(fpg.target_node(j) for j in seq)]
        if params.return_home and seq:
            nodes.append(fpg.uav_node(i))
        pts: list[np.ndarray] = [fpg.node_xy[[nodes[0]]]]
        kinds: list[VertexKind] = ["start"]
        refs: list[str | None] = [None]
        lengths: list[float] = []
        risks: list[float] = []
        for k, (a, b) in enumerate(zip(nodes[:-1], nodes[1:], strict=True)):
            line = fpg.leg_polyline(a, b)
            lengths.append(float(fpg.leg_cost[a, b]))
            risks.append(fpg.leg_risk(a, b))
            pts.append(line[1:])
            inner = len(line) - 2
            kinds.extend(["waypoint"] * inner)
            refs.extend([None] * inner)
            if params.return_home and seq and k == len(nodes) - 2:
                kinds.append("home")
                refs.append(None)
            else:
                kinds.append("target")
                refs.append(scenario.targets[b - fpg.n_uavs].id)
        out.append(
            Route(
                uav_id=uav.id,
                target_ids=tuple(scenario.targets[j].id for j in seq),
                polyline=np.vstack(pts),
                vertex_kind=tuple(kinds),
                vertex_ref=tuple(refs),
                leg_lengths=tuple(lengths),
                leg_risks=tuple(risks),
            )
        )
    return Plan(
        scenario=scenario,
        params=params,
        seed=seed,
        routes=tuple(out),
        thresholds=fpg.thresholds,
        fpg=fpg,
        timings=dict(timings or {}),
        refinement_stats=dict(stats or {}),
    )
