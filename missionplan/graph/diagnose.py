"""Why a scenario cannot be planned, or why a UAV stays idle: one clear message per cause.

Every :class:`PlanningError` names the entry as the scenario file does (``targets[1] (id
t2)``, ``uavs[0] (id u1)``, indices in scenario order = file order), the cause in the
user's terms and a fix (``problem``, ``entry`` and ``fix`` of
:class:`~missionplan.errors.MissionplanError`); the CLI adds the file name. Causes: a start
or target inside a keep-out circle (both named), a target walled in by keep-out circles
(the threats named: reduce those radii or move it), cut off by the risk threshold θ_r
(§1.2 step 4; the least θ_r that would let an edge across, and whether θ_r was fixed or
how many relaxations preceded), or beyond the distance thresholds θ_d, θ_t, θ_p (step 5).

Not errors:

* A reachable target left with fewer than φ_eff FPG edges: a
  :class:`~missionplan.errors.ThresholdRelaxedWarning` naming it.
* A UAV that can reach no target on the FPG (walled in, cut off by θ_r, or no target
  within θ_d / θ_p): a :class:`~missionplan.errors.UAVIdleWarning` per UAV, with the same
  kind of cause and fix, since its mission will be empty. A UAV that merely gets no
  target because there are fewer targets than UAVs is normal and does not warn: neither
  at assignment, nor here when only a *derived* θ_d / θ_p leaves a spare UAV unjoined
  (the iteration stops once every target is served).
"""

from __future__ import annotations

import warnings
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree
from scipy.spatial.distance import cdist

from missionplan.errors import PlanningError, ThresholdRelaxedWarning, UAVIdleWarning
from missionplan.graph.awg import AugmentedGraph
from missionplan.graph.fpg import Thresholds
from missionplan.graph.iteration import ThresholdRound
from missionplan.graph.risk import keepout_pairs
from missionplan.scenario.model import Scenario

__all__ = [
    "Reason",
    "uav_entry",
    "target_entry",
    "check_anchors_clear",
    "why_unreachable",
    "why_idle",
    "straight_idle_reason",
    "finish_checks",
    "idle_uavs",
    "warn_idle_uavs",
]

_MAX_NAMED = 5  # entries named in one message before "and N more"


@dataclass(frozen=True, slots=True)
class Reason:
    """Why an anchor is cut off (``clause``) and what the user can do about it (``fix``)."""

    clause: str
    fix: str


def uav_entry(scenario: Scenario, i: int) -> str:
    """``uavs[i] (id X)``: UAV ``i`` named as the scenario file lists it."""
    return f"uavs[{i}] (id {scenario.uavs[i].id})"


def target_entry(scenario: Scenario, j: int) -> str:
    """``targets[j] (id X)``: target ``j`` named as the scenario file lists it."""
    return f"targets[{j}] (id {scenario.targets[j].id})"


def check_anchors_clear(scenario: Scenario) -> None:
    """PlanningError for a UAV start or target inside a keep-out circle (names both).

    The first such point in scenario order is the entry; the others are counted. (The
    file loader refuses these already, with the line; this guards scenarios built in code.)
    """
    r = scenario.threat_radius
    if not len(r) or not (r > 0).any():
        return
    anchors = np.vstack([scenario.uav_xy, scenario.target_xy.reshape(-1, 2)])
    d = cdist(anchors, scenario.threat_xy)
    inside = d < r[None, :]
    if not inside.any():
        return
    a, j = (int(v) for v in np.argwhere(inside)[0])
    n_u = len(scenario.uavs)
    if a < n_u:
        entry, what, mover = uav_entry(scenario, a), "starts", "the start"
    else:
        entry, what, mover = target_entry(scenario, a - n_u), "lies", "the target"
    th = scenario.threats[j]
    others = int(inside.any(axis=1).sum()) - 1
    more = f" (and {others} more point(s) inside keep-out circles)" if others else ""
    raise PlanningError(
        f"{what} inside the keep-out circle of threat {th.id} (threats[{j}]): "
        f"{d[a, j]:.1f} m from its centre, radius {th.radius:.1f} m{more}",
        entry=entry,
        fix=f"move {mover} at least {th.radius - d[a, j]:.1f} m further out, "
        f"or reduce threat {th.id}'s radius",
    )


def _threat_names(scenario: Scenario, idx: np.ndarray) -> str:
    ids = [scenario.threats[j].id for j in np.unique(idx)]
    return ", ".join(ids[:8]) + (f" and {len(ids) - 8} more" if len(ids) > 8 else "")


def _relax_fix(max_relaxations: int | None) -> str:
    now = f" (now {max_relaxations})" if max_relaxations is not None else ""
    return f"raise planner.max_relaxations{now}"


def _isolation(
    scenario: Scenario,
    awg: AugmentedGraph,
    rnd: ThresholdRound,
    node: int,
    partners: np.ndarray,
    fixed: frozenset[str],
    max_relaxations: int | None,
    partner: str,
    mover: str,
) -> Reason | None:
    """Why AWG ``node`` shares no REG component with any of ``partners``; ``None`` if it does."""
    th = rnd.thresholds
    e = awg.edges
    if not (e == node).any():
        wp = awg.xy[: awg.n_waypoints]
        _, near = cKDTree(wp).query(awg.xy[node], k=min(len(wp), 12))
        near = np.atleast_1d(near)
        hit = keepout_pairs(
            np.broadcast_to(awg.xy[node], (len(near), 2)),
            wp[near],
            scenario.threat_xy,
            scenario.threat_radius,
        )
        names = _threat_names(scenario, hit[:, 1])
        return Reason(
            f"walled in: every line to its nearest waypoints enters the keep-out circles "
            f"of threats {names}",
            f"reduce those radii or move {mover}",
        )
    inside = rnd.comp == rnd.comp[node]
    if inside[partners].any():
        return None
    cut = inside[e[:, 0]] != inside[e[:, 1]]
    parts, fixes = [], []
    ko = awg.blockers[np.isin(awg.blockers[:, 0], np.flatnonzero(cut))]
    if len(ko):
        names = _threat_names(scenario, ko[:, 1])
        parts.append(f"the keep-out circles of threats {names}")
        fixes.append("reduce those radii")
    risky = cut & ~awg.blocked & ~rnd.kept
    if risky.any():
        least = float(awg.risk[risky].min())
        if "theta_r" in fixed:
            parts.append(
                f"{int(risky.sum())} edge(s) with risk above θ_r = {th.theta_r:.3g} (fixed)"
            )
            fixes.append(f"raise planner.theta_r to at least {least:.3g} or leave it out")
        else:
            parts.append(
                f"{int(risky.sum())} edge(s) with risk above θ_r = {th.theta_r:.3g} "
                f"(after {th.relaxations} relaxation(s))"
            )
            fixes.append(
                f"{_relax_fix(max_relaxations)} or set planner.theta_r to at least {least:.3g}"
            )
    if not parts:
        return Reason(
            f"no {partner} is connected to its part of the waypoint graph", f"move {mover}"
        )
    return Reason(
        "cut off by " + " and ".join(parts),
        ", ".join(fixes) + f", or move {mover}",
    )


def _distance_fix(fixed: frozenset[str], names: tuple[str, ...], mr: int | None) -> str:
    mine = [f"planner.{n}" for n in names if n in fixed]
    if mine:
        return f"raise or leave out {', '.join(mine)}, or move the target nearer a UAV"
    return f"{_relax_fix(mr)}, or move the target nearer a UAV"


def why_unreachable(
    scenario: Scenario,
    awg: AugmentedGraph,
    rnd: ThresholdRound,
    j: int,
    fixed: frozenset[str],
    max_relaxations: int | None = None,
) -> Reason:
    """Why target ``j`` is in no FPG component with a UAV, and the fix."""
    n_u = len(scenario.uavs)
    w = awg.n_waypoints
    iso = _isolation(
        scenario,
        awg,
        rnd,
        w + n_u + j,
        np.arange(w, w + n_u),
        fixed,
        max_relaxations,
        "UAV",
        "the target",
    )
    if iso is not None:
        return iso
    th = rnd.thresholds
    names = ("theta_d", "theta_t", "theta_p")
    vals = ", ".join(
        f"{n.replace('theta_', 'θ_')} = {getattr(th, n):.1f} m"
        + (" (fixed)" if n in fixed else "")
        for n in names
    )
    return Reason(
        f"no UAV-target or target-target path fits the distance thresholds ({vals})",
        _distance_fix(fixed, names, max_relaxations),
    )


def _uav_distance_reason(
    scenario: Scenario, th: Thresholds, fixed: frozenset[str], i: int
) -> Reason | None:
    """A UAV with no FPG edge though not cut off: θ_d or θ_p too small for it.

    ``None`` (no warning) when that threshold was derived and there are fewer targets than
    UAVs: the iteration stops once every target is served, and a spare UAV far from the
    few targets would get none anyway, which is normal (decision).
    """
    d = float(np.hypot(*(scenario.target_xy.reshape(-1, 2) - scenario.uav_xy[i]).T).min())
    name = "theta_d" if d > th.theta_d else "theta_p"
    if name not in fixed and len(scenario.targets) < len(scenario.uavs):
        return None
    how = "fixed" if name in fixed else "derived"
    if name == "theta_d":
        return Reason(
            f"its nearest target is {d:.0f} m away, beyond θ_d = {th.theta_d:.0f} m ({how})",
            f"set planner.theta_d to at least {d:.0f} m, or move its start nearer a target",
        )
    return Reason(
        f"every path to a target within θ_d = {th.theta_d:.0f} m is longer than "
        f"θ_p = {th.theta_p:.0f} m ({how}) on the edges with risk ≤ θ_r = {th.theta_r:.3g}",
        f"set planner.theta_p above {th.theta_p:.0f} m or raise planner.theta_r, "
        "or move its start nearer a target",
    )


def why_idle(
    scenario: Scenario,
    awg: AugmentedGraph,
    rnd: ThresholdRound,
    i: int,
    fixed: frozenset[str],
    max_relaxations: int | None = None,
) -> Reason | None:
    """Why UAV ``i`` is in no FPG component with a target, and the fix (``None``: normal).

    The threshold iteration only relaxes for targets (a target has to be visited, a UAV
    need not fly), so a UAV's distance cause names θ_d or θ_p directly.
    """
    n_u = len(scenario.uavs)
    w = awg.n_waypoints
    n_t = len(scenario.targets)
    iso = _isolation(
        scenario,
        awg,
        rnd,
        w + i,
        np.arange(w + n_u, w + n_u + n_t),
        fixed,
        max_relaxations,
        "target",
        "its start",
    )
    return iso if iso is not None else _uav_distance_reason(scenario, rnd.thresholds, fixed, i)


def straight_idle_reason(
    scenario: Scenario, th: Thresholds, fixed: frozenset[str], i: int
) -> Reason | None:
    """Why UAV ``i`` has no leg in a threat-free (straight-leg) FPG: a fixed θ_d or θ_p."""
    return _uav_distance_reason(scenario, th, fixed, i)


def finish_checks(
    scenario: Scenario,
    reachable: np.ndarray,
    degree: np.ndarray,
    phi_eff: int,
    why: Callable[[int], str | Reason],
) -> None:
    """Raise for unreachable targets (``why(j)`` explains target ``j``); warn for thin ones.

    ``why`` may return a bare clause (then the fix is generic) or a :class:`Reason`.

    Raises
    ------
    missionplan.errors.PlanningError
        Its entry is the first unreachable target, with its cause and fix; up to five
        others are named in the problem.
    """
    bad = np.flatnonzero(~reachable)
    if len(bad):
        j = int(bad[0])
        reason = why(j)
        if isinstance(reason, str):
            reason = Reason(
                reason, "move the target nearer a UAV or change the planner: settings named"
            )
        more = ""
        if len(bad) > 1:
            others = ", ".join(scenario.targets[int(k)].id for k in bad[1 : 1 + _MAX_NAMED])
            extra = f" and {len(bad) - 1 - _MAX_NAMED} more" if len(bad) > 1 + _MAX_NAMED else ""
            more = f" ({len(bad) - 1} more target(s) cannot be reached either: {others}{extra})"
        raise PlanningError(
            f"cannot be reached from any UAV: {reason.clause}{more}",
            entry=target_entry(scenario, j),
            fix=reason.fix,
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


def idle_uavs(adj: np.ndarray, n_uavs: int) -> np.ndarray:
    """Indices of UAVs whose FPG component (over the anchors' adjacency) holds no target."""
    _, comp = connected_components(np.asarray(adj, dtype=bool), directed=False)
    with_target = np.isin(comp[:n_uavs], comp[n_uavs:])
    return np.flatnonzero(~with_target)


def warn_idle_uavs(
    scenario: Scenario,
    adj: np.ndarray,
    why: Callable[[int], Reason | None],
    stacklevel: int = 2,
) -> None:
    """One :class:`UAVIdleWarning` per UAV that can reach no target on the FPG ``adj``.

    ``adj`` is the (N_U + N_T)² FPG adjacency over the anchors, ``why(i)`` explains UAV
    ``i`` (``None``: nothing unusual, no warning). Each line reads ``uavs[i] (id X): reaches no target, so its mission will be
    empty: <cause>; <fix>`` (the CLI prefixes the file).
    """
    if not len(scenario.targets):
        return
    for i in idle_uavs(adj, len(scenario.uavs)):
        reason = why(int(i))
        if reason is None:
            continue
        warnings.warn(
            UAVIdleWarning(
                f"{uav_entry(scenario, int(i))}: reaches no target, so its mission will be "
                f"empty: {reason.clause}; {reason.fix}"
            ),
            stacklevel=stacklevel + 1,
        )
