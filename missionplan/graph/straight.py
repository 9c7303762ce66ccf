"""The FPG of a scenario without threats: straight legs (no waypoint graph exists).

Without threats step 1 has nothing to tessellate and every straight segment is risk-free,
so the FPG joins each UAV-target and target-target pair by its straight segment: complete,
with zero risk. Decision: a distance threshold the user fixed (θ_d, θ_t, θ_p) is still
honoured; derived ones are set to the largest pair distance so nothing is cut. The
reported θ_r is 0 (no edge has any risk) unless fixed. UAV-UAV pairs get no edge, as in
step 5. ``waypoint_graph`` lists the FPG's own straight edges over the anchors.
"""

from __future__ import annotations

import numpy as np

from missionplan.graph.diagnose import finish_checks
from missionplan.graph.fpg import FeasiblePathsGraph, Thresholds, WaypointGraph
from missionplan.graph.iteration import anchor_distances, candidate_pairs, fpg_status
from missionplan.graph.thresholds import FLOOR_FRACTION, default_theta_e, fixed_names
from missionplan.graph.voronoi import padded_box
from missionplan.scenario.model import Scenario
from missionplan.scenario.params import PlannerParams

__all__ = ["straight_fpg"]


def straight_fpg(
    scenario: Scenario, params: PlannerParams, timings: dict[str, float]
) -> FeasiblePathsGraph:
    """No threats: straight legs between every candidate pair (module docstring)."""
    n_u, n_t = len(scenario.uavs), len(scenario.targets)
    anchors = np.vstack([scenario.uav_xy, scenario.target_xy.reshape(-1, 2)])
    diag = padded_box(scenario).diagonal
    floor = FLOOR_FRACTION * diag
    anchor_d = anchor_distances(scenario)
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
            else default_theta_e(scenario.uav_xy, scenario.target_xy.reshape(-1, 2))
        ),
    )
    adj = candidate_pairs(anchor_d, n_u, th) & (anchor_d <= th.theta_p)
    reachable, degree = fpg_status(adj, n_u)
    fixed = fixed_names(params)
    finish_checks(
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
