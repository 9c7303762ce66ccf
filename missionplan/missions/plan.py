"""The planner's result: per-UAV routes and their polylines (paper eq. 1, λ_i, ρ_i)."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Literal

import numpy as np

if TYPE_CHECKING:
    from missionplan.graph.fpg import FeasiblePathsGraph, Thresholds
    from missionplan.scenario.model import Scenario
    from missionplan.scenario.params import PlannerParams

__all__ = ["Route", "Plan", "VertexKind"]

VertexKind = Literal["start", "waypoint", "target", "home"]


@dataclass(frozen=True, eq=False)
class Route:
    """The path P_i of one UAV.

    ``polyline`` is every point flown, in order: the start, each graph waypoint and each
    target; ``vertex_kind`` and ``vertex_ref`` (target id or ``None``) label its rows. A
    target that a leg merely passes over is a ``"waypoint"`` there. ``leg_lengths`` and
    ``leg_risks`` are λ_i^k and ρ_i^k for legs L_i^0 .. L_i^{n_i} (plus the way home when
    planned); ``length`` is λ_i and ``max_risk`` ρ_i.
    """

    uav_id: str
    target_ids: tuple[str, ...]
    polyline: np.ndarray
    vertex_kind: tuple[VertexKind, ...]
    vertex_ref: tuple[str | None, ...]
    leg_lengths: tuple[float, ...]
    leg_risks: tuple[float, ...]

    def __post_init__(self) -> None:
        n = len(self.polyline)
        if len(self.vertex_kind) != n or len(self.vertex_ref) != n:
            raise ValueError("vertex_kind and vertex_ref must label every polyline row")
        if len(self.leg_lengths) != len(self.leg_risks):
            raise ValueError("leg_lengths and leg_risks must have the same length")

    @property
    def length(self) -> float:
        """λ_i = Σ_k λ_i^k."""
        return float(sum(self.leg_lengths))

    @property
    def max_risk(self) -> float:
        """ρ_i = max_k ρ_i^k (0 for a UAV with no targets)."""
        return float(max(self.leg_risks, default=0.0))

    def geometric_length(self) -> float:
        """Length of ``polyline`` recomputed from its coordinates."""
        d = np.diff(self.polyline, axis=0)
        return float(np.hypot(d[:, 0], d[:, 1]).sum())


@dataclass(frozen=True, eq=False)
class Plan:
    """Everything :func:`missionplan.plan` produced, in scenario UAV order."""

    scenario: Scenario
    params: PlannerParams
    seed: int
    routes: tuple[Route, ...]
    thresholds: Thresholds
    fpg: FeasiblePathsGraph
    timings: Mapping[str, float] = field(default_factory=dict)
    refinement_stats: Mapping[str, int] = field(default_factory=dict)

    @property
    def max_length(self) -> float:
        """max_i λ_i, the paper's objective."""
        return max((r.length for r in self.routes), default=0.0)

    @property
    def mean_length(self) -> float:
        return float(np.mean([r.length for r in self.routes])) if self.routes else 0.0

    @property
    def max_risk(self) -> float:
        return max((r.max_risk for r in self.routes), default=0.0)

    def route(self, uav_id: str) -> Route:
        for r in self.routes:
            if r.uav_id == uav_id:
                return r
        raise KeyError(uav_id)
