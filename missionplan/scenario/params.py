"""Every parameter of the paper's pipeline, with documented defaults.

Thresholds left as ``None`` are derived from the scenario by
:mod:`missionplan.graph.thresholds` (scale-free start values) and relaxed until the
feasible paths graph is dense enough (paper §1.2, last paragraph). A threshold given a
number is fixed: it is never relaxed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from typing import Literal

__all__ = ["PlannerParams", "METHODS"]

Method = Literal["te", "pe", "two-stage"]
METHODS: tuple[str, ...] = ("te", "pe", "two-stage")


@dataclass(frozen=True, slots=True)
class PlannerParams:
    """Parameters of FPG construction (§1.2), assignment (§1.3) and refinement.

    Attributes
    ----------
    method:
        ``"te"`` Target Equalization, ``"pe"`` Path Equalization, ``"two-stage"``.
    refine:
        Run the sub-path exchange refinement after assignment.
    m:
        Step 2: each target (and UAV start) joins its ``m`` nearest waypoints.
    k:
        Step 5: number of shortest loopless paths kept per node pair (Yen when > 1).
    phi:
        φ: every target needs at least this many FPG edges.
    theta_r:
        θ_r, edge risk threshold of step 4 (units of eq. (2): m⁻³). ``None``: derived.
    theta_d:
        θ_d, step 5: UAV→target pairs searched only within this straight-line distance (m).
    theta_t:
        Step 5's "sufficiently close" targets: target pairs within this distance (m).
    theta_p:
        θ_p, step 6: a path becomes an FPG edge only if its length λ_P ≤ θ_p (m).
    theta_xi:
        θ_ξ of the Two-Stage method (eq. (5)): Stage II once ξ(t) < θ_ξ.
    theta_e:
        θ_e, refinement: vertices closer than this form a potential point of exchange (m).
    max_iterations:
        Refinement iteration cap.
    rejection_window, rejection_rate:
        Refinement stops when, over the last ``rejection_window`` attempts, the fraction
        rejected is at least ``rejection_rate``.
    max_relaxations:
        How many times the threshold iteration may relax before giving up.
    return_home:
        Plan (and count in the objective) the way back to each UAV's start.
    polish:
        After the paper's exchange refinement, run a classic min-max local search
        (:mod:`missionplan.refine.polish`: within-route 2-opt and or-opt, between-route
        relocate and swap) that only accepts moves lowering (max λ_i, Σ λ_i). Not in the
        paper; on by default because operators want the shortest longest route. Only runs
        when ``refine`` is on, so ``refine=False`` is always the paper's raw assignment.
    direct_legs:
        Step 2 also joins each anchor (UAV start or target) by a straight edge to its
        ``2·m`` nearest other anchors that are clear of every keep-out circle (no UAV↔UAV
        edges; :func:`missionplan.graph.augment.direct_edges`). Not in the paper: it
        removes the detours over Voronoi vertices between anchors with open ground
        between them. The edges get their eq. (2) risk and pass step 4's θ_r like every
        edge, so the risk bound is unchanged. Off by default (the paper's graph).
    """

    method: Method = "two-stage"
    refine: bool = True
    m: int = 3
    k: int = 1
    phi: int = 3
    theta_r: float | None = None
    theta_d: float | None = None
    theta_t: float | None = None
    theta_p: float | None = None
    theta_xi: float = 2.0
    theta_e: float | None = None
    max_iterations: int = 2000
    rejection_window: int = 200
    rejection_rate: float = 0.98
    max_relaxations: int = 12
    return_home: bool = False
    polish: bool = True
    direct_legs: bool = False

    def __post_init__(self) -> None:
        if self.method not in METHODS:
            raise ValueError(f"method must be one of {', '.join(METHODS)}, got {self.method!r}")
        for name in ("m", "k", "phi", "max_relaxations", "rejection_window"):
            if getattr(self, name) < 1:
                raise ValueError(f"{name} must be >= 1")
        if self.max_iterations < 0:
            raise ValueError("max_iterations must be >= 0")
        if not 0.0 < self.rejection_rate <= 1.0:
            raise ValueError("rejection_rate must be in (0, 1]")
        for name in ("theta_r", "theta_d", "theta_t", "theta_p", "theta_e"):
            v = getattr(self, name)
            if v is not None and not (math.isfinite(v) and v > 0):
                raise ValueError(f"{name} must be a positive number or None")
        if not (math.isfinite(self.theta_xi) and self.theta_xi >= 0):
            raise ValueError("theta_xi must be >= 0")

    @classmethod
    def names(cls) -> tuple[str, ...]:
        return tuple(f.name for f in fields(cls))
