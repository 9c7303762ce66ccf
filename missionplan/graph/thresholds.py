"""Start values and relaxation of the FPG thresholds (paper §1.2, last paragraph).

The paper iterates "adjusting the thresholds heuristically until a reasonably dense FPG
with at least φ edges to each target is obtained". Our exact rule; every start value is
scale-free (derived from the scenario, never a constant in metres):

* θ_r starts at the larger of (a) the ``RISK_QUANTILES[0]`` (75 %) quantile of the risks
  of the AWG edges that are clear of keep-out circles and (b) the *bottleneck risk*, the
  least θ_r at which the REG joins every (joinable) target to some UAV start and every
  (joinable) UAV start to some target
  (:func:`missionplan.graph.reduce.bottleneck_risk`). (b) matters because eq. (2) is
  heavy-tailed: one target next to a threat would otherwise walk θ_r up the whole ladder.
  θ_r then relaxes up the ladder of quantiles ``RISK_QUANTILES`` (85, 90, 95, 98, 99,
  100 %); at 100 % every clear edge is in the REG and θ_r cannot relax further.
* θ_d starts at the largest distance from a target to its nearest UAV start, or from a UAV
  start to its nearest target if that is larger (so, in straight line, every target has a
  UAV within θ_d and every UAV a target).
* θ_t starts at the largest distance from a target to its k-th nearest other target,
  k = min(φ, N_T − 1) (so every target has k target neighbours within θ_t).
* θ_p starts at ``PATH_DETOUR`` (1.5) × max(θ_d, θ_t): paths may detour 50 % round threats.
* θ_d, θ_t and θ_p relax by ``DISTANCE_FACTOR`` (× 1.5), each capped where relaxing further
  changes nothing (the largest UAV-target / target-target distance, the longest finite REG
  path between anchors).
* θ_e (used by refinement, never relaxed) follows the project-wide rule of
  :func:`missionplan.graph.euclidean.default_theta_e`: 3 × the median nearest-distinct-node
  distance over UAV starts and targets.

A threshold given in :class:`~missionplan.scenario.params.PlannerParams` is fixed: used as
is and never relaxed. Non-positive derived values (coincident points) are floored at
``FLOOR_FRACTION`` of the padded box diagonal so relaxation by a factor can make progress.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from missionplan.graph.euclidean import default_theta_e as euclidean_default_theta_e
from missionplan.graph.fpg import Thresholds
from missionplan.scenario.params import PlannerParams

__all__ = [
    "RISK_QUANTILES",
    "DISTANCE_FACTOR",
    "PATH_DETOUR",
    "FLOOR_FRACTION",
    "risk_ladder",
    "start_thresholds",
    "default_theta_e",
    "relax_risk",
    "relax_distance",
    "fixed_names",
]

RISK_QUANTILES: tuple[float, ...] = (0.75, 0.85, 0.90, 0.95, 0.98, 0.99, 1.0)
DISTANCE_FACTOR = 1.5
PATH_DETOUR = 1.5
FLOOR_FRACTION = 1e-6


def fixed_names(params: PlannerParams) -> frozenset[str]:
    """Names of the thresholds the user fixed (given a number in ``params``)."""
    names = ("theta_r", "theta_d", "theta_t", "theta_p", "theta_e")
    return frozenset(n for n in names if getattr(params, n) is not None)


def risk_ladder(clear_risk: np.ndarray) -> np.ndarray:
    """Increasing distinct θ_r rungs: the ``RISK_QUANTILES`` of the finite clear-edge risks."""
    r = np.asarray(clear_risk, dtype=float)
    r = r[np.isfinite(r)]
    if len(r) == 0:
        return np.zeros(1)
    return np.unique(np.quantile(r, RISK_QUANTILES))


def _kth_nearest(xy: np.ndarray, query: np.ndarray, k: int, skip_self: bool) -> np.ndarray:
    kk = k + 1 if skip_self else k
    d, _ = cKDTree(xy).query(query, k=[kk])
    return np.asarray(d, dtype=float).reshape(-1)


def default_theta_e(uav_xy: np.ndarray, target_xy: np.ndarray) -> float:
    """θ_e: the project-wide rule of :func:`missionplan.graph.euclidean.default_theta_e`.

    3 × the median distance from an FPG node (UAV start or target) to its nearest distinct
    node; one rule for threat-free and threat scenarios, measured by refinement's owner.
    """
    return euclidean_default_theta_e(np.vstack([uav_xy, target_xy]))


def start_thresholds(
    params: PlannerParams,
    uav_xy: np.ndarray,
    target_xy: np.ndarray,
    ladder: np.ndarray,
    diagonal: float,
    risk_floor: float = 0.0,
) -> Thresholds:
    """Start values of θ_r, θ_d, θ_t, θ_p, θ_e (module docstring); fixed ones kept as given."""
    floor = FLOOR_FRACTION * diagonal
    n_t = len(target_xy)
    d0 = (
        max(
            float(_kth_nearest(uav_xy, target_xy, 1, skip_self=False).max()),
            float(_kth_nearest(target_xy, uav_xy, 1, skip_self=False).max()),
        )
        if n_t
        else floor
    )
    k = min(params.phi, n_t - 1)
    t0 = float(_kth_nearest(target_xy, target_xy, k, skip_self=True).max()) if k >= 1 else d0
    d0, t0 = max(d0, floor), max(t0, floor)
    th_d = params.theta_d if params.theta_d is not None else d0
    th_t = params.theta_t if params.theta_t is not None else t0
    p0 = PATH_DETOUR * max(th_d, th_t)
    return Thresholds(
        theta_r=(
            params.theta_r if params.theta_r is not None else max(float(ladder[0]), risk_floor)
        ),
        theta_d=th_d,
        theta_t=th_t,
        theta_p=params.theta_p if params.theta_p is not None else p0,
        theta_e=(
            params.theta_e if params.theta_e is not None else default_theta_e(uav_xy, target_xy)
        ),
    )


def relax_risk(theta_r: float, ladder: np.ndarray) -> float | None:
    """Next θ_r rung above ``theta_r``, or ``None`` at the top of the ladder."""
    above = ladder[ladder > theta_r]
    return float(above[0]) if len(above) else None


def relax_distance(theta: float, cap: float) -> float | None:
    """``theta × DISTANCE_FACTOR`` capped at ``cap``; ``None`` once ``theta >= cap``."""
    if not theta < cap:
        return None
    return float(min(theta * DISTANCE_FACTOR, cap))
