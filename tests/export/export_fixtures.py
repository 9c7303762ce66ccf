"""Hand-made scenario files and plans for the exporter and build tests (helpers).

The plan is assembled by :func:`missionplan.planner.assemble_plan` over a hand-made
feasible paths graph, so these tests do not depend on the planner core.
"""

from __future__ import annotations

import math

import numpy as np
from pyproj import Proj

from missionplan.graph.fpg import FeasiblePathsGraph, Thresholds
from missionplan.missions.plan import Plan
from missionplan.planner import assemble_plan
from missionplan.scenario.config import (
    MissionConfig,
    Origin,
    ScenarioFile,
    VehicleConfig,
)
from missionplan.scenario.model import UAV, Scenario, Target, Threat
from missionplan.scenario.params import PlannerParams

ORIGIN = Origin(47.3977, 8.5456, 488.0)


class AeqdFrame:
    """Minimal stand-in for LocalFrame: azimuthal equidistant at the origin, vectorized."""

    def __init__(self, origin: Origin) -> None:
        self.origin = origin
        self._p = Proj(proj="aeqd", lat_0=origin.lat, lon_0=origin.lon, ellps="WGS84")

    def to_geodetic(self, x, y):  # type: ignore[no-untyped-def]
        lon, lat = self._p(np.asarray(x, float), np.asarray(y, float), inverse=True)
        return np.asarray(lat), np.asarray(lon)

    def to_local(self, lat, lon):  # type: ignore[no-untyped-def]
        x, y = self._p(np.asarray(lon, float), np.asarray(lat, float))
        return np.asarray(x), np.asarray(y)


def make_scenario() -> Scenario:
    """Three UAVs (u3 gets nothing), three targets, a keep-out threat and a soft one."""
    return Scenario(
        uavs=(UAV("u1", (0.0, 0.0)), UAV("u2", (2000.0, 0.0)), UAV("u3", (-1000.0, 500.0))),
        targets=(
            Target("t1", (500.0, 800.0), service_time=10.0),
            Target("t2", (1500.0, 1500.0)),
            Target("t3", (2500.0, 900.0), service_time=30.0),
        ),
        threats=(Threat("d1", (1000.0, 400.0), 1.0, 150.0), Threat("d2", (0.0, 2500.0), 2.0)),
        name="unit",
    )


def make_fpg(sc: Scenario) -> FeasiblePathsGraph:
    """FPG edges u1-t1 (via a waypoint), t1-t2 (via one), u2-t3, t3-t2, u3-t1."""
    xy = np.vstack([sc.uav_xy, sc.target_xy])
    n = len(xy)
    cost = np.full((n, n), math.inf)
    risk = np.full((n, n), math.inf)
    paths: dict[tuple[int, int], np.ndarray] = {}
    via = {
        (0, 3): [(200.0, 500.0)],
        (3, 4): [(1000.0, 1200.0)],
        (1, 5): [],
        (4, 5): [],
        (2, 3): [],
    }
    for (p, q), mid in via.items():
        line = np.array([xy[p], *mid, xy[q]], dtype=float)
        d = np.diff(line, axis=0)
        cost[p, q] = cost[q, p] = float(np.hypot(d[:, 0], d[:, 1]).sum())
        risk[p, q] = risk[q, p] = 0.001 * (p + q)
        paths[(p, q)] = line
    th = Thresholds(0.01, 5000.0, 3000.0, 6000.0, 100.0, relaxations=1)
    return FeasiblePathsGraph(3, 3, xy, cost, risk, paths, th)


def make_plan(sc: Scenario | None = None, routes=((0, 1), (2,), ())) -> Plan:  # type: ignore[no-untyped-def]
    """u1 → t1, t2; u2 → t3; u3 idle."""
    sc = sc or make_scenario()
    return assemble_plan(
        sc,
        PlannerParams(),
        7,
        make_fpg(sc),
        [list(r) for r in routes],
        {"graph": 0.1},
        {"accepted": 3, "rejected": 9},
    )


def make_file(
    sc: Scenario | None = None, end: str = "loiter", **vehicles: VehicleConfig
) -> ScenarioFile:
    """A ScenarioFile for ``sc`` with per-UAV vehicles (u2 a PX4 plane by default)."""
    sc = sc or make_scenario()
    vs = {
        "u1": VehicleConfig("ardupilot", "copter", 60.0, 12.0, 5.0, 1),
        "u2": VehicleConfig("px4", "plane", 100.0, 18.5, 30.0, 2),
        "u3": VehicleConfig("ardupilot", "copter", 50.0, 10.0, 5.0, 3),
    }
    vs.update(vehicles)
    return ScenarioFile(
        path="unit.yaml",
        name="unit",
        frame="local",
        origin=ORIGIN,
        local_frame=AeqdFrame(ORIGIN),  # type: ignore[arg-type]
        scenario=sc,
        params=PlannerParams(),
        seed=7,
        vehicles=vs,
        mission=MissionConfig(end),  # type: ignore[arg-type]
    )
