"""Why a scenario cannot be planned: one clear :class:`PlanningError` per cause.

Messages name the UAV / target / threat ids involved, so a user can fix the scenario:
a start or target inside a keep-out circle (both named), a target walled in by keep-out
circles (the threats named), cut off by the risk threshold (θ_r and whether it was fixed)
or beyond fixed distance thresholds. A reachable target left with fewer than φ_eff FPG
edges is not an error; it is a :class:`ThresholdRelaxedWarning` naming it.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable

import numpy as np
from scipy.spatial import cKDTree
from scipy.spatial.distance import cdist

from missionplan.errors import PlanningError, ThresholdRelaxedWarning
from missionplan.graph.awg import AugmentedGraph
from missionplan.graph.iteration import ThresholdRound
from missionplan.graph.risk import keepout_pairs
from missionplan.scenario.model import Scenario

__all__ = ["check_anchors_clear", "why_unreachable", "finish_checks"]


def check_anchors_clear(scenario: Scenario) -> None:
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


def _threat_names(scenario: Scenario, idx: np.ndarray) -> str:
    ids = [scenario.threats[j].id for j in np.unique(idx)]
    return ", ".join(ids[:8]) + (f" and {len(ids) - 8} more" if len(ids) > 8 else "")


def why_unreachable(
    scenario: Scenario, awg: AugmentedGraph, rnd: ThresholdRound, j: int, fixed: frozenset[str]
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
            how = "fixed" if "theta_r" in fixed else f"after {th.relaxations} relaxation(s)"
            parts.append(
                f"{int(risky.sum())} edge(s) with risk above θ_r = {th.theta_r:.3g} ({how})"
            )
        if not parts:
            return "no UAV start is connected to its part of the waypoint graph"
        return "cut off from every UAV by " + " and ".join(parts)
    names = ("theta_d", "theta_t", "theta_p")
    vals = ", ".join(
        f"{n.replace('theta_', 'θ_')} = {getattr(th, n):.1f} m"
        + (" (fixed)" if n in fixed else "")
        for n in names
    )
    return f"no UAV-target or target-target path fits the distance thresholds ({vals})"


def finish_checks(
    scenario: Scenario,
    reachable: np.ndarray,
    degree: np.ndarray,
    phi_eff: int,
    why: Callable[[int], str],
) -> None:
    """Raise for unreachable targets (``why(j)`` explains target ``j``); warn for thin ones.

    Raises
    ------
    missionplan.errors.PlanningError
        Naming up to five targets that no UAV can reach, each with its reason.
    """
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
            stacklevel=4,  # finish_checks ← FPG builder ← build_fpg ← caller
        )
