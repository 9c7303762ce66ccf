"""The planning scenario in a local metric frame (paper §1.1).

All coordinates are metres in a local tangent plane: ``x`` east, ``y`` north. Geodetic input
is converted to this frame at the file boundary (:mod:`missionplan.scenario.geodesy`).
Values are frozen dataclasses so a scenario can be shared, hashed and varied with
:func:`dataclasses.replace`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["UAV", "Target", "Threat", "Area", "Scenario"]


def _finite_xy(name: str, xy: tuple[float, float]) -> tuple[float, float]:
    if len(xy) != 2 or not all(math.isfinite(float(v)) for v in xy):
        raise ValueError(f"{name} must be two finite numbers, got {xy!r}")
    return (float(xy[0]), float(xy[1]))


@dataclass(frozen=True, slots=True)
class UAV:
    """A UAV U_i with its start position (x_i^U(0), y_i^U(0))."""

    id: str
    start: tuple[float, float]

    def __post_init__(self) -> None:
        object.__setattr__(self, "start", _finite_xy(f"UAV {self.id} start", self.start))


@dataclass(frozen=True, slots=True)
class Target:
    """A target T_i; ``service_time`` is the paper's optional task performance time (s)."""

    id: str
    position: tuple[float, float]
    service_time: float = 0.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "position", _finite_xy(f"target {self.id}", self.position))
        if not (math.isfinite(self.service_time) and self.service_time >= 0):
            raise ValueError(f"target {self.id} service_time must be >= 0")


@dataclass(frozen=True, slots=True)
class Threat:
    """A threat D_j. ``weight`` scales its term in eq. (2); ``radius`` is a hard keep-out (m)."""

    id: str
    position: tuple[float, float]
    weight: float = 1.0
    radius: float = 0.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "position", _finite_xy(f"threat {self.id}", self.position))
        if not (math.isfinite(self.weight) and self.weight >= 0):
            raise ValueError(f"threat {self.id} weight must be >= 0")
        if not (math.isfinite(self.radius) and self.radius >= 0):
            raise ValueError(f"threat {self.id} radius must be >= 0")


@dataclass(frozen=True, slots=True)
class Area:
    """The planning rectangle, metres."""

    min_x: float
    min_y: float
    max_x: float
    max_y: float

    def __post_init__(self) -> None:
        if not (self.max_x > self.min_x and self.max_y > self.min_y):
            raise ValueError("area max must be greater than min on both axes")

    @property
    def width(self) -> float:
        return self.max_x - self.min_x

    @property
    def height(self) -> float:
        return self.max_y - self.min_y

    def contains(self, xy: tuple[float, float]) -> bool:
        return self.min_x <= xy[0] <= self.max_x and self.min_y <= xy[1] <= self.max_y


@dataclass(frozen=True, slots=True)
class Scenario:
    """UAVs, targets, threats and the planning area (paper §1.1).

    ``area`` defaults to the bounding box of every point, padded by 5 % of its diagonal
    (at least 100 m), so a scenario without an explicit area still has one.
    """

    uavs: tuple[UAV, ...]
    targets: tuple[Target, ...]
    threats: tuple[Threat, ...] = ()
    area: Area | None = None
    name: str = "scenario"

    def __post_init__(self) -> None:
        object.__setattr__(self, "uavs", tuple(self.uavs))
        object.__setattr__(self, "targets", tuple(self.targets))
        object.__setattr__(self, "threats", tuple(self.threats))
        if not self.uavs:
            raise ValueError("a scenario needs at least one UAV")
        for kind, items in (
            ("UAV", self.uavs),
            ("target", self.targets),
            ("threat", self.threats),
        ):
            ids = [it.id for it in items]
            if len(set(ids)) != len(ids):
                dup = sorted({i for i in ids if ids.count(i) > 1})
                raise ValueError(f"duplicate {kind} ids: {', '.join(dup)}")
        if self.area is None:
            pts = np.vstack(
                [self.uav_xy, self.target_xy.reshape(-1, 2), self.threat_xy.reshape(-1, 2)]
            )
            lo, hi = pts.min(axis=0), pts.max(axis=0)
            pad = max(100.0, 0.05 * float(np.hypot(*(hi - lo))))
            object.__setattr__(
                self, "area", Area(lo[0] - pad, lo[1] - pad, hi[0] + pad, hi[1] + pad)
            )

    @property
    def uav_xy(self) -> np.ndarray:
        """(N_U, 2) start positions."""
        return np.array([u.start for u in self.uavs], dtype=float).reshape(-1, 2)

    @property
    def target_xy(self) -> np.ndarray:
        """(N_T, 2) target positions."""
        return np.array([t.position for t in self.targets], dtype=float).reshape(-1, 2)

    @property
    def threat_xy(self) -> np.ndarray:
        """(N_D, 2) threat positions."""
        return np.array([d.position for d in self.threats], dtype=float).reshape(-1, 2)

    @property
    def threat_weight(self) -> np.ndarray:
        return np.array([d.weight for d in self.threats], dtype=float)

    @property
    def threat_radius(self) -> np.ndarray:
        return np.array([d.radius for d in self.threats], dtype=float)

    @property
    def service_time(self) -> np.ndarray:
        return np.array([t.service_time for t in self.targets], dtype=float)
