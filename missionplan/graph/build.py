"""The graph stage of the paper (§1.2, steps 1-6 and the threshold iteration): ``build_fpg``.

Stages reported to the callbacks and in ``FeasiblePathsGraph.timings``:

* ``"graph"``: WG (step 1), AWG (step 2), eq. (2) risk and keep-out test (step 3);
* ``"paths"``: REG (step 4), shortest paths (step 5), FPG (step 6), threshold iteration.

Acceptance (decisions): the FPG is accepted when every target has at least
φ_eff = min(φ, N_U + N_T − 1) FPG edges and lies in an FPG component holding a UAV start.
Each round that fails relaxes (see :mod:`missionplan.graph.thresholds`) θ_r for targets the
REG itself cuts off or starves (their REG component holds no UAV or fewer than φ_eff other
anchors), and θ_d, θ_t, θ_p for the others (θ_r too when θ_p is fixed or capped while
a candidate pair still lacks a short enough REG path; never when only θ_d / θ_t could
help). After ``params.max_relaxations`` relaxations, or when nothing can relax:

* a target in no FPG component with a UAV raises :class:`~missionplan.errors.PlanningError`
  naming it and why (the keep-out circles that wall it in, the risk threshold, or the
  fixed distance thresholds);
* a reachable target with fewer than φ_eff edges is accepted, with a
  :class:`~missionplan.errors.ThresholdRelaxedWarning` naming it (nothing is dropped
  silently). Ordinary relaxations do not warn: the thresholds in force and the number of
  relaxations are in ``FeasiblePathsGraph.thresholds`` for anyone to report.

UAVs that reach no target are allowed (they get no targets). A UAV start or a target
inside a keep-out circle is a PlanningError naming both. Without threats there is no graph:
the FPG joins every UAV-target and target-target pair by its straight segment (complete,
unless the user fixed a distance threshold, which is then honoured), with zero risk.
"""

from __future__ import annotations

import time
import warnings
from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Protocol

import networkx as nx
import numpy as np
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree
from scipy.spatial.distance import cdist

from missionplan.errors import PlanningError, ThresholdRelaxedWarning
from missionplan.graph.awg import AugmentedGraph, build_awg
from missionplan.graph.fpg import FeasiblePathsGraph, Thresholds, WaypointGraph
from missionplan.graph.paths import (
    EdgeLookup,
    k_shortest_paths,
    least_risk_path,
    paths_length_risk,
    reg_matrix,
    shortest_paths,
    walk_path,
)
from missionplan.graph.reduce import bottleneck_risk, reduced_edge_mask
from missionplan.graph.risk import keepout_pairs
from missionplan.graph.thresholds import (
    FLOOR_FRACTION,
    default_theta_e,
    fixed_names,
    relax_distance,
    relax_risk,
    risk_ladder,
    start_thresholds,
)
from missionplan.graph.voronoi import padded_box
from missionplan.scenario.model import Scenario
from missionplan.scenario.params import PlannerParams

__all__ = ["build_fpg", "StageCallbacks"]


class StageCallbacks(Protocol):
    """What ``build_fpg`` tells its observer (see :class:`missionplan.planner.PlanCallbacks`)."""

    def on_stage_start(self, stage: str) -> None: ...

    def on_stage_end(self, stage: str, seconds: float) -> None: ...


# ---------------------------------------------------------------------------- checks


def _check_anchors_clear(scenario: Scenario) -> None:
    """PlanningError for UAV starts and targets inside a keep-out circle (names both)."""
    r = scenario.threat_radius
    if not len(r) or not (r > 0).any():
        return
    anchors = np.vstack([scenario.uav_xy, scenario.target_xy.reshape(-1, 2)])
    d = cdist(anchors, scenario.threat_xy)
    ai, tj = np.nonzero(d < r[None, :])
    if not len(ai):
        return
    n_u = len(scenario.uavs)
    msgs = []
    for a, j in zip(ai[:5], tj[:5], strict=True):
        who = (
            f"UAV {scenario.uavs[a].id} starts"
            if a < n_u
            else f"target {scenario.targets[a - n_u].id} lies"
        )
        th = scenario.threats[j]
        msgs.append(
            f"{who} inside the keep-out circle of threat {th.id} "
            f"({d[a, j]:.1f} m from it, radius {th.radius:.1f} m)"
        )
    more = f" (and {len(ai) - 5} more)" if len(ai) > 5 else ""
    raise PlanningError("; ".join(msgs) + more)


# ---------------------------------------------------------------- one threshold round


@dataclass(frozen=True, eq=False)
class _Round:
    """Everything one set of thresholds gives: REG, anchor distances, FPG adjacency."""

    thresholds: Thresholds
    kept: np.ndarray  # (E,) REG mask
    comp: np.ndarray  # (V,) REG component of each AWG node
    pred: np.ndarray  # (n, V) Dijkstra predecessors from each anchor
    adj: np.ndarray  # (n, n) FPG adjacency over anchors
    reachable: np.ndarray  # (N_T,) target in an FPG component with a UAV
    degree: np.ndarray  # (N_T,)
    reg_limited: np.ndarray  # (N_T,) failing because of the REG itself
    failing: np.ndarray  # (N_T,)
    open_pairs: np.ndarray  # (N_T,) has a candidate pair that is not (yet) an FPG edge
    path_cap: float  # θ_p beyond which relaxing it changes nothing (inf: unknown, relax)


def _candidates(anchor_d: np.ndarray, n_u: int, th: Thresholds) -> np.ndarray:
    """Step 5's pairs: UAV→target within θ_d, target↔target within θ_t (straight line)."""
    n = len(anchor_d)
    cand = np.zeros((n, n), dtype=bool)
    cand[:n_u, n_u:] = anchor_d[:n_u, n_u:] <= th.theta_d
    cand[n_u:, n_u:] = anchor_d[n_u:, n_u:] <= th.theta_t
    np.fill_diagonal(cand, False)
    return cand | cand.T


def _fpg_status(adj: np.ndarray, n_u: int) -> tuple[np.ndarray, np.ndarray]:
    """(reachable, degree) of each target in the FPG adjacency ``adj``."""
    _, comp = connected_components(adj, directed=False)
    uav_comps = np.unique(comp[:n_u])
    return np.isin(comp[n_u:], uav_comps), adj[n_u:].sum(axis=1)


def _evaluate(
    awg: AugmentedGraph, th: Thresholds, n_u: int, anchor_d: np.ndarray, phi_eff: int
) -> _Round:
    """Steps 4-6 for one set of thresholds, plus the acceptance test of the iteration."""
    n = len(anchor_d)
    w = awg.n_waypoints
    anchors = np.arange(w, w + n)
    kept = reduced_edge_mask(awg.risk, awg.blocked, th.theta_r)
    reg = reg_matrix(len(awg.xy), awg.edges, awg.length, kept)
    _, comp = connected_components(reg, directed=False)
    dist, pred = shortest_paths(reg, anchors, limit=th.theta_p)
    d_anchor = dist[:, anchors]
    cand = _candidates(anchor_d, n_u, th)
    adj = cand & (d_anchor <= th.theta_p)
    reachable, degree = _fpg_status(adj, n_u)
    # REG components: how many anchors (and whether a UAV) each target could reach at all.
    ca = comp[anchors]
    same = ca[:, None] == ca[None, :]
    reg_uav = same[n_u:, :n_u].any(axis=1)
    reg_count = same[n_u:].sum(axis=1) - 1
    failing = (degree < phi_eff) | ~reachable
    reg_limited = failing & (~reg_uav | (reg_count < phi_eff))
    longer = (cand & same & ~adj).any()
    return _Round(
        thresholds=th,
        kept=kept,
        comp=comp,
        pred=pred,
        adj=adj,
        reachable=reachable,
        degree=degree,
        reg_limited=reg_limited,
        failing=failing,
        open_pairs=(cand & ~adj)[n_u:].any(axis=1),
        path_cap=np.inf if longer else th.theta_p,
    )


def _relax(
    rnd: _Round,
    fixed: frozenset[str],
    ladder: np.ndarray,
    caps: dict[str, float],
) -> Thresholds | None:
    """The next thresholds after a failed round, or ``None`` when nothing can relax."""
    th = rnd.thresholds
    new: dict[str, float] = {}
    want_risk = bool(rnd.reg_limited.any())
    dist_fail = rnd.failing & ~rnd.reg_limited
    if dist_fail.any():
        for name, cap in (
            ("theta_d", caps["theta_d"]),
            ("theta_t", caps["theta_t"]),
            ("theta_p", rnd.path_cap),
        ):
            if name not in fixed:
                v = relax_distance(getattr(th, name), cap)
                if v is not None:
                    new[name] = v
        # Candidate pairs that are no FPG edge yet need shorter (or any) REG paths: a
        # larger θ_r can give them when θ_p cannot grow. Without such pairs only θ_d / θ_t
        # help, and raising θ_r would add risk for nothing.
        if "theta_p" not in new and (dist_fail & rnd.open_pairs).any():
            want_risk = True
    if want_risk and "theta_r" not in fixed:
        v = relax_risk(th.theta_r, ladder)
        if v is not None:
            new["theta_r"] = v
    if not new:
        return None
    return replace(th, **new, relaxations=th.relaxations + 1)


# ------------------------------------------------------------------------ diagnostics


def _threat_names(scenario: Scenario, idx: np.ndarray) -> str:
    ids = [scenario.threats[j].id for j in np.unique(idx)]
    return ", ".join(ids[:8]) + (f" and {len(ids) - 8} more" if len(ids) > 8 else "")


def _why_unreachable(
    scenario: Scenario, awg: AugmentedGraph, rnd: _Round, j: int, fixed: frozenset[str]
) -> str:
    """One clause saying why target ``j`` is in no FPG component with a UAV."""
    n_u = len(scenario.uavs)
    node = awg.n_waypoints + n_u + j
    th = rnd.thresholds
    e = awg.edges
    incident = (e == node).any(axis=1)
    if not incident.any():
        wp = awg.xy[: awg.n_waypoints]
        _, near = cKDTree(wp).query(awg.xy[node], k=min(len(wp), 12))
        near = np.atleast_1d(near)
        hit = keepout_pairs(
            np.broadcast_to(awg.xy[node], (len(near), 2)),
            wp[near],
            scenario.threat_xy,
            scenario.threat_radius,
        )
        return (
            "walled in: every line to its nearest waypoints enters the keep-out circles "
            f"of threats {_threat_names(scenario, hit[:, 1])}"
        )
    inside = rnd.comp == rnd.comp[node]
    cut = inside[e[:, 0]] != inside[e[:, 1]]
    if not inside[awg.n_waypoints : awg.n_waypoints + n_u].any():
        parts = []
        ko = awg.blockers[np.isin(awg.blockers[:, 0], np.flatnonzero(cut))]
        if len(ko):
            parts.append(f"keep-out circles of threats {_threat_names(scenario, ko[:, 1])}")
        risky = cut & ~awg.blocked & ~rnd.kept
        if risky.any():
            how = "fixed" if "theta_r" in fixed else "after relaxing"
            parts.append(
                f"{int(risky.sum())} edge(s) with risk above θ_r = {th.theta_r:.3g} ({how})"
            )
        if not parts:
            return "no UAV start is connected to its part of the waypoint graph"
        return "cut off from every UAV by " + " and ".join(parts)
    names = [n for n in ("theta_d", "theta_t", "theta_p")]
    vals = ", ".join(
        f"{n.replace('theta_', 'θ_')} = {getattr(th, n):.1f} m"
        + (" (fixed)" if n in fixed else "")
        for n in names
    )
    return f"no UAV-target or target-target path fits the distance thresholds ({vals})"


def _finish_checks(
    scenario: Scenario,
    reachable: np.ndarray,
    degree: np.ndarray,
    phi_eff: int,
    why: Callable[[int], str],
) -> None:
    bad = np.flatnonzero(~reachable)
    if len(bad):
        clauses = [f"target {scenario.targets[j].id}: {why(int(j))}" for j in bad[:5]]
        more = f"; and {len(bad) - 5} more" if len(bad) > 5 else ""
        raise PlanningError(
            "cannot reach every target from some UAV: " + "; ".join(clauses) + more
        )
    thin = np.flatnonzero(degree < phi_eff)
    if len(thin):
        ids = ", ".join(scenario.targets[j].id for j in thin[:10])
        warnings.warn(
            f"{len(thin)} target(s) have fewer than φ = {phi_eff} FPG edges even after "
            f"relaxing the thresholds: {ids}",
            ThresholdRelaxedWarning,
            stacklevel=3,
        )


# ------------------------------------------------------------------------- assembly


def _anchor_distances(scenario: Scenario) -> np.ndarray:
    anchors = np.vstack([scenario.uav_xy, scenario.target_xy.reshape(-1, 2)])
    return cdist(anchors, anchors)


def _assemble_reg_fpg(
    awg: AugmentedGraph, rnd: _Round, k: int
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
    phi_eff = min(params.phi, n_u + n_t - 1)
    fixed = fixed_names(params)
    ladder = risk_ladder(awg.risk[~awg.blocked])
    w = awg.n_waypoints
    floor = bottleneck_risk(
        len(awg.xy),
        awg.edges,
        awg.risk,
        awg.blocked,
        np.arange(w, w + n_u),
        np.arange(w + n_u, w + n_u + n_t),
    )
    th = start_thresholds(
        params,
        scenario.uav_xy,
        scenario.target_xy.reshape(-1, 2),
        ladder,
        awg.box.diagonal,
        risk_floor=floor,
    )
    anchor_d = _anchor_distances(scenario)
    caps = {
        "theta_d": float(anchor_d[:n_u, n_u:].max(initial=0.0)),
        "theta_t": float(anchor_d[n_u:, n_u:].max(initial=0.0)),
    }
    rnd = _evaluate(awg, th, n_u, anchor_d, phi_eff)
    while rnd.failing.any() and rnd.thresholds.relaxations < params.max_relaxations:
        nxt = _relax(rnd, fixed, ladder, caps)
        if nxt is None:
            break
        rnd = _evaluate(awg, nxt, n_u, anchor_d, phi_eff)
    _finish_checks(
        scenario,
        rnd.reachable,
        rnd.degree,
        phi_eff,
        lambda j: _why_unreachable(scenario, awg, rnd, j, fixed),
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


def _straight_fpg(
    scenario: Scenario, params: PlannerParams, timings: dict[str, float]
) -> FeasiblePathsGraph:
    """No threats: straight legs between every candidate pair (module docstring)."""
    n_u, n_t = len(scenario.uavs), len(scenario.targets)
    anchors = np.vstack([scenario.uav_xy, scenario.target_xy.reshape(-1, 2)])
    diag = padded_box(scenario).diagonal
    floor = FLOOR_FRACTION * diag
    anchor_d = _anchor_distances(scenario)
    cap_d = max(float(anchor_d[:n_u, n_u:].max(initial=0.0)), floor)
    cap_t = max(float(anchor_d[n_u:, n_u:].max(initial=0.0)), floor)
    th = Thresholds(
        theta_r=params.theta_r if params.theta_r is not None else 0.0,
        theta_d=params.theta_d if params.theta_d is not None else cap_d,
        theta_t=params.theta_t if params.theta_t is not None else cap_t,
        theta_p=params.theta_p if params.theta_p is not None else max(cap_d, cap_t),
        theta_e=(
            params.theta_e
            if params.theta_e is not None
            else default_theta_e(scenario.uav_xy, scenario.target_xy.reshape(-1, 2), diag)
        ),
    )
    adj = _candidates(anchor_d, n_u, th) & (anchor_d <= th.theta_p)
    reachable, degree = _fpg_status(adj, n_u)
    fixed = fixed_names(params)
    _finish_checks(
        scenario,
        reachable,
        degree,
        min(params.phi, n_u + n_t - 1),
        lambda j: (
            "no straight UAV-target or target-target leg fits the fixed distance thresholds "
            f"({', '.join(sorted(fixed & {'theta_d', 'theta_t', 'theta_p'}))})"
        ),
    )
    cost = np.where(adj, anchor_d, np.inf)
    risk = np.where(adj, 0.0, np.inf)
    ps, qs = np.nonzero(np.triu(adj, 1))
    paths = {(p, q): anchors[[p, q]].copy() for p, q in zip(ps.tolist(), qs.tolist(), strict=True)}
    edges = np.column_stack([ps, qs]).astype(np.intp)
    wg = WaypointGraph(
        xy=anchors.copy(),
        edges=edges,
        length=anchor_d[ps, qs],
        risk=np.zeros(len(edges)),
        kept=np.ones(len(edges), dtype=bool),
        node_offset_uav=0,
        node_offset_target=n_u,
    )
    return FeasiblePathsGraph(
        n_uavs=n_u,
        n_targets=n_t,
        node_xy=anchors.copy(),
        edge_cost=cost,
        edge_risk=risk,
        edge_paths=paths,
        thresholds=th,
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
        within the thresholds after the threshold iteration.
    """
    cb = callbacks or _Silent()
    _check_anchors_clear(scenario)
    # Filled as the stages finish; the FPG keeps this very dict as its ``timings``.
    timings: dict[str, float] = {}
    cb.on_stage_start("graph")
    t0 = time.perf_counter()
    awg = build_awg(scenario, params.m) if scenario.threats else None
    timings["graph"] = time.perf_counter() - t0
    cb.on_stage_end("graph", timings["graph"])
    cb.on_stage_start("paths")
    t0 = time.perf_counter()
    if awg is None:
        fpg = _straight_fpg(scenario, params, timings)
    else:
        fpg = _fpg_with_threats(scenario, params, awg, timings)
    timings["paths"] = time.perf_counter() - t0
    cb.on_stage_end("paths", timings["paths"])
    return fpg
