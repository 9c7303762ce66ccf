"""Small hand-made scenarios shared by the graph-stage tests."""

from __future__ import annotations

import numpy as np

from missionplan.scenario.model import UAV, Area, Scenario, Target, Threat

__all__ = ["small_scenario", "ring"]


def small_scenario(threats: tuple[Threat, ...]) -> Scenario:
    """Two UAVs along the south edge, three targets up north, in a 1.2 km box."""
    return Scenario(
        uavs=(UAV("u1", (0.0, 0.0)), UAV("u2", (1000.0, 0.0))),
        targets=(
            Target("t1", (500.0, 800.0)),
            Target("t2", (900.0, 900.0)),
            Target("t3", (100.0, 600.0)),
        ),
        threats=threats,
        area=Area(-100.0, -100.0, 1100.0, 1100.0),
    )


def ring(centre: tuple[float, float], r: float, n: int, radius: float, tag: str):
    """``n`` keep-out threats of ``radius`` evenly on a circle of radius ``r``."""
    ang = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
    return tuple(
        Threat(f"{tag}{i}", (centre[0] + r * np.cos(a), centre[1] + r * np.sin(a)), radius=radius)
        for i, a in enumerate(ang)
    )
