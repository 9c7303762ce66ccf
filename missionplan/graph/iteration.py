"""The threshold iteration of the paper (§1.2, last paragraph): steps 4-6 until dense enough.

"We iterate over the algorithm above, adjusting the thresholds heuristically until a
reasonably dense FPG with at least ϕ edges to each target is obtained." Our rule
(decisions):

* **Acceptance.** Every target has at least φ_eff = min(φ, N_U + N_T − 1) FPG edges (a
  target cannot have more neighbours than that) and lies in an FPG component holding a UAV
  start; and every UAV whose REG component holds a target has at least one FPG edge (a UAV
  with none could never take a target, and min-max plans want every UAV usable). A UAV
  walled in by keep-out circles (no target in its REG component) is allowed; the graph stage
  warns about it (:class:`missionplan.errors.UAVIdleWarning`).
* **What relaxes.** A failing target whose REG component holds no UAV or fewer than φ_eff
  other anchors is *REG-limited*: only θ_r can help, and it climbs its ladder. Any other
  failing target is *distance-limited*: θ_d, θ_t and θ_p grow (× 1.5, capped where growing
  changes nothing); θ_r also climbs when θ_p is fixed or capped while a candidate pair
  still lacks a short enough REG path, never when only θ_d / θ_t could help (that would
  add risk for nothing). Fixed thresholds (given in params) never change.
* **Stop.** Accepted, or ``params.max_relaxations`` relaxations made, or nothing left to
  relax. Each round that changes any threshold counts as one relaxation.

Start values and relaxation steps are in :mod:`missionplan.graph.thresholds`. One round
costs one multi-source Dijkstra bounded by θ_p; the AWG is never rebuilt.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from scipy.sparse.csgraph import connected_components
from scipy.spatial.distance import cdist

from missionplan.graph.awg import AugmentedGraph
from missionplan.graph.fpg import Thresholds
from missionplan.graph.paths import reg_matrix, shortest_paths
from missionplan.graph.reduce import bottleneck_risk, reduced_edge_mask
from missionplan.graph.thresholds import (
    fixed_names,
    relax_distance,
    relax_risk,
    risk_ladder,
    start_thresholds,
)
from missionplan.scenario.model import Scenario
from missionplan.scenario.params import PlannerParams

__all__ = [
    "ThresholdRound",
    "anchor_distances",
    "candidate_pairs",
    "fpg_status",
    "evaluate_round",
    "relax_round",
    "iterate_thresholds",
]


def anchor_distances(scenario: Scenario) -> np.ndarray:
    """Straight-line distances between all anchors (UAV starts, then targets)."""
    anchors = np.vstack([scenario.uav_xy, scenario.target_xy.reshape(-1, 2)])
    return cdist(anchors, anchors)


@dataclass(frozen=True, eq=False)
class ThresholdRound:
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
    uav_failing: np.ndarray  # (N_U,) can reach a target in the REG but has no FPG edge
    open_pairs: np.ndarray  # (N_T,) has a candidate pair that is not (yet) an FPG edge
    path_cap: float  # θ_p beyond which relaxing it changes nothing (inf: unknown, relax)


def candidate_pairs(anchor_d: np.ndarray, n_u: int, th: Thresholds) -> np.ndarray:
    """Step 5's pairs: UAV→target within θ_d, target↔target within θ_t (straight line)."""
    n = len(anchor_d)
    cand = np.zeros((n, n), dtype=bool)
    cand[:n_u, n_u:] = anchor_d[:n_u, n_u:] <= th.theta_d
    cand[n_u:, n_u:] = anchor_d[n_u:, n_u:] <= th.theta_t
    np.fill_diagonal(cand, False)
    return cand | cand.T


def fpg_status(adj: np.ndarray, n_u: int) -> tuple[np.ndarray, np.ndarray]:
    """(reachable, degree) of each target in the FPG adjacency ``adj``."""
    _, comp = connected_components(adj, directed=False)
    uav_comps = np.unique(comp[:n_u])
    return np.isin(comp[n_u:], uav_comps), adj[n_u:].sum(axis=1)


def evaluate_round(
    awg: AugmentedGraph, th: Thresholds, n_u: int, anchor_d: np.ndarray, phi_eff: int
) -> ThresholdRound:
    """Steps 4-6 for one set of thresholds, plus the acceptance test of the iteration."""
    n = len(anchor_d)
    w = awg.n_waypoints
    anchors = np.arange(w, w + n)
    kept = reduced_edge_mask(awg.risk, awg.blocked, th.theta_r)
    reg = reg_matrix(len(awg.xy), awg.edges, awg.length, kept)
    _, comp = connected_components(reg, directed=False)
    dist, pred = shortest_paths(reg, anchors, limit=th.theta_p)
    d_anchor = dist[:, anchors]
    cand = candidate_pairs(anchor_d, n_u, th)
    adj = cand & (d_anchor <= th.theta_p)
    reachable, degree = fpg_status(adj, n_u)
    # REG components: how many anchors (and whether a UAV) each target could reach at all.
    ca = comp[anchors]
    same = ca[:, None] == ca[None, :]
    reg_uav = same[n_u:, :n_u].any(axis=1)
    reg_count = same[n_u:].sum(axis=1) - 1
    failing = (degree < phi_eff) | ~reachable
    reg_limited = failing & (~reg_uav | (reg_count < phi_eff))
    longer = (cand & same & ~adj).any()
    uav_failing = same[:n_u, n_u:].any(axis=1) & ~adj[:n_u, n_u:].any(axis=1)
    return ThresholdRound(
        thresholds=th,
        kept=kept,
        comp=comp,
        pred=pred,
        adj=adj,
        reachable=reachable,
        degree=degree,
        reg_limited=reg_limited,
        failing=failing,
        uav_failing=uav_failing,
        open_pairs=(cand & ~adj)[n_u:].any(axis=1),
        path_cap=np.inf if longer else th.theta_p,
    )


def relax_round(
    rnd: ThresholdRound,
    fixed: frozenset[str],
    ladder: np.ndarray,
    caps: dict[str, float],
) -> Thresholds | None:
    """The next thresholds after a failed round, or ``None`` when nothing can relax."""
    th = rnd.thresholds
    new: dict[str, float] = {}
    want_risk = bool(rnd.reg_limited.any())
    dist_fail = rnd.failing & ~rnd.reg_limited
    if dist_fail.any() or rnd.uav_failing.any():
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
        if "theta_p" not in new and ((dist_fail & rnd.open_pairs).any() or rnd.uav_failing.any()):
            want_risk = True
    if want_risk and "theta_r" not in fixed:
        v = relax_risk(th.theta_r, ladder)
        if v is not None:
            new["theta_r"] = v
    if not new:
        return None
    return replace(th, **new, relaxations=th.relaxations + 1)


def iterate_thresholds(
    scenario: Scenario, params: PlannerParams, awg: AugmentedGraph
) -> tuple[ThresholdRound, int]:
    """Run the iteration from the start thresholds; returns the last round and φ_eff."""
    n_u, n_t = len(scenario.uavs), len(scenario.targets)
    phi_eff = min(params.phi, n_u + n_t - 1)
    fixed = fixed_names(params)
    # The θ_r ladder comes from the paper's AWG edges only, so the opt-in direct legs
    # (long edges, hence high eq. (2) risk) cannot loosen the derived θ_r.
    n_paper = len(awg.edges) - awg.n_direct
    ladder = risk_ladder(awg.risk[:n_paper][~awg.blocked[:n_paper]])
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
    anchor_d = anchor_distances(scenario)
    caps = {
        "theta_d": float(anchor_d[:n_u, n_u:].max(initial=0.0)),
        "theta_t": float(anchor_d[n_u:, n_u:].max(initial=0.0)),
    }
    rnd = evaluate_round(awg, th, n_u, anchor_d, phi_eff)
    while (
        rnd.failing.any() or rnd.uav_failing.any()
    ) and rnd.thresholds.relaxations < params.max_relaxations:
        nxt = relax_round(rnd, fixed, ladder, caps)
        if nxt is None:
            break
        rnd = evaluate_round(awg, nxt, n_u, anchor_d, phi_eff)
    return rnd, phi_eff
