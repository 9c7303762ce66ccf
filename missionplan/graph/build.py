"""The graph stage of the paper (§1.2, steps 1-6 and the threshold iteration): ``build_fpg``.

Stages reported to the callbacks and in ``FeasiblePathsGraph.timings``:

* ``"graph"``: WG (step 1), AWG (step 2), eq. (2) risk and keep-out test (step 3);
* ``"paths"``: REG (step 4), shortest paths (step 5), FPG (step 6), threshold iteration.

The threshold iteration and its acceptance rule are in
:mod:`missionplan.graph.iteration`; the errors and the warning it can end with in
:mod:`missionplan.graph.diagnose`. Ordinary relaxations do not warn (they are normal on
most runs): the thresholds in force and the number of relaxations are in
``FeasiblePathsGraph.thresholds`` for anyone to report.

UAVs that reach no target on the FPG are allowed (they get no targets), each with a
:class:`~missionplan.errors.UAVIdleWarning` naming it, the cause and the fix. A UAV start or
a target inside a keep-out circle is a PlanningError naming both. Without threats there is no graph:
the FPG joins every UAV-target and target-target pair by its straight segment
(:mod:`missionplan.graph.straight`).
"""

from __future__ import annotations

import time
from typing import Protocol

import networkx as nx
import numpy as np

from missionplan.graph.awg import AugmentedGraph, build_awg
from missionplan.graph.diagnose import (
    check_anchors_clear,
    finish_checks,
    straight_idle_reason,
    warn_idle_uavs,
    why_idle,
    why_unreachable,
)
from missionplan.graph.fpg import FeasiblePathsGraph, WaypointGraph
from missionplan.graph.iteration import ThresholdRound, iterate_thresholds
from missionplan.graph.paths import (
    EdgeLookup,
    k_shortest_paths,
    least_risk_path,
    paths_length_risk,
    walk_path,
)
from missionplan.graph.straight import straight_fpg
from missionplan.graph.thresholds import fixed_names
from missionplan.scenario.model import Scenario
from missionplan.scenario.params import PlannerParams

__all__ = ["build_fpg", "StageCallbacks"]


class StageCallbacks(Protocol):
    """What ``build_fpg`` tells its observer (see :class:`missionplan.planner.PlanCallbacks`)."""

    def on_stage_start(self, stage: str) -> None: ...

    def on_stage_end(self, stage: str, seconds: float) -> None: ...


def _assemble_reg_fpg(
    awg: AugmentedGraph, rnd: ThresholdRound, k: int
) -> tuple[np.ndarray, np.ndarray, dict[tuple[int, int], np.ndarray]]:
    """Edge cost / risk matrices and polylines of the accepted FPG (steps 5-6).

    Polylines are walked out of the Dijkstra predecessor trees only for FPG edges; with
    ``k > 1`` each is replaced by the least-risk of its K shortest paths within θ_p
    (:func:`missionplan.graph.paths.least_risk_path`).
    """
    n = len(rnd.adj)
    cost, risk = np.full((n, n), np.inf), np.full((n, n), np.inf)
    lookup = EdgeLookup(len(awg.xy), awg.edges)
    w = awg.n_waypoints
    ps, qs = np.nonzero(np.triu(rnd.adj, 1))
    pairs = list(zip(ps.tolist(), qs.tolist(), strict=True))
    node_paths = [walk_path(rnd.pred[p], w + p, w + q) for p, q in pairs]
    if k > 1:
        graph = nx.Graph()
        e = awg.edges[rnd.kept]
        graph.add_weighted_edges_from(
            zip(e[:, 0].tolist(), e[:, 1].tolist(), awg.length[rnd.kept].tolist(), strict=True),
            weight="length",
        )
        for i, (p, q) in enumerate(pairs):
            cands = k_shortest_paths(graph, w + p, w + q, k)
            best = least_risk_path(cands, awg.xy, awg.risk, lookup, rnd.thresholds.theta_p)
            if best is not None:
                node_paths[i] = best[0]
    lam, rho = paths_length_risk(awg.xy, awg.risk, lookup, node_paths)
    cost[ps, qs] = cost[qs, ps] = lam
    risk[ps, qs] = risk[qs, ps] = rho
    paths = {pq: awg.xy[nodes] for pq, nodes in zip(pairs, node_paths, strict=True)}
    return cost, risk, paths


def _fpg_with_threats(
    scenario: Scenario, params: PlannerParams, awg: AugmentedGraph, timings: dict[str, float]
) -> FeasiblePathsGraph:
    n_u, n_t = len(scenario.uavs), len(scenario.targets)
    fixed = fixed_names(params)
    rnd, phi_eff = iterate_thresholds(scenario, params, awg)
    finish_checks(
        scenario,
        rnd.reachable,
        rnd.degree,
        phi_eff,
        lambda j: why_unreachable(scenario, awg, rnd, j, fixed, params.max_relaxations),
    )
    warn_idle_uavs(
        scenario,
        rnd.adj,
        lambda i: why_idle(scenario, awg, rnd, i, fixed, params.max_relaxations),
        stacklevel=3,  # _fpg_with_threats ← build_fpg ← caller
    )
    cost, risk, paths = _assemble_reg_fpg(awg, rnd, params.k)
    wg = WaypointGraph(
        xy=awg.xy,
        edges=awg.edges,
        length=awg.length,
        risk=awg.risk,
        kept=rnd.kept,
        node_offset_uav=awg.n_waypoints,
        node_offset_target=awg.n_waypoints + n_u,
    )
    return FeasiblePathsGraph(
        n_uavs=n_u,
        n_targets=n_t,
        node_xy=awg.xy[awg.n_waypoints :].copy(),
        edge_cost=cost,
        edge_risk=risk,
        edge_paths=paths,
        thresholds=rnd.thresholds,
        waypoint_graph=wg,
        timings=timings,
    )


class _Silent:
    def on_stage_start(self, stage: str) -> None:
        pass

    def on_stage_end(self, stage: str, seconds: float) -> None:
        pass


def build_fpg(
    scenario: Scenario, params: PlannerParams, callbacks: StageCallbacks | None = None
) -> FeasiblePathsGraph:
    """Build the feasible paths graph F of ``scenario`` (paper §1.2, steps 1-6).

    Parameters
    ----------
    scenario:
        UAVs, targets and threats in the local metric frame.
    params:
        ``m``, ``k``, ``phi``, the thresholds (``None``: derived and relaxed) and
        ``max_relaxations``.
    callbacks:
        Told when the ``"graph"`` and ``"paths"`` stages start and end.

    Returns
    -------
    FeasiblePathsGraph
        With ``waypoint_graph`` (the AWG and the REG mask in force), the accepted
        ``thresholds`` and ``timings`` ``{"graph": s, "paths": s}``.

    Raises
    ------
    missionplan.errors.PlanningError
        A UAV start or target inside a keep-out circle, or a target no UAV can reach
        within the thresholds after the threshold iteration; ``entry`` names it
        (``targets[i] (id X)``) and ``fix`` says what to change.

    Warns
    -----
    UAVIdleWarning
        A UAV can reach no target on the FPG (its mission will be empty).
    ThresholdRelaxedWarning
        A target has fewer than φ_eff FPG edges even after relaxing.
    """
    cb = callbacks or _Silent()
    check_anchors_clear(scenario)
    # Filled as the stages finish; the FPG keeps this very dict as its ``timings``.
    timings: dict[str, float] = {}
    cb.on_stage_start("graph")
    t0 = time.perf_counter()
    awg = build_awg(scenario, params.m, params.direct_legs) if scenario.threats else None
    timings["graph"] = time.perf_counter() - t0
    cb.on_stage_end("graph", timings["graph"])
    cb.on_stage_start("paths")
    t0 = time.perf_counter()
    if awg is None:
        fpg = straight_fpg(scenario, params, timings)
        n = fpg.n_uavs + fpg.n_targets
        warn_idle_uavs(
            scenario,
            np.isfinite(fpg.edge_cost) & ~np.eye(n, dtype=bool),
            lambda i: straight_idle_reason(scenario, fpg.thresholds, fixed_names(params), i),
        )
    else:
        fpg = _fpg_with_threats(scenario, params, awg, timings)
    timings["paths"] = time.perf_counter() - t0
    cb.on_stage_end("paths", timings["paths"])
    return fpg
