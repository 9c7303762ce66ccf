"""A small hand-made plan (2 UAVs, 3 targets, 4 threats) that needs no planner core.

Shared by tests/plotting and tests/cli/test_plot.py (imported by module name).
"""

from __future__ import annotations

import numpy as np

from missionplan.graph.fpg import FeasiblePathsGraph, Thresholds, WaypointGraph
from missionplan.missions.plan import Plan
from missionplan.planner import assemble_plan
from missionplan.scenario.model import UAV, Area, Scenario, Target, Threat
from missionplan.scenario.params import PlannerParams


def small_scenario(shift: float = 0.0) -> Scenario:
    """Two UAVs, three targets and four threats in a 10 km square."""
    return Scenario(
        uavs=(UAV("u1", (500.0, 500.0)), UAV("u2", (9500.0, 500.0))),
        targets=(
            Target("t1", (2000.0 + shift, 6000.0)),
            Target("t2", (4000.0, 8000.0)),
            Target("t3", (8000.0, 7000.0), service_time=60.0),
        ),
        threats=(
            Threat("d1", (3000.0, 3000.0)),
            Threat("d2", (7000.0, 3000.0), radius=800.0),
            Threat("d3", (5000.0, 5500.0), weight=2.0),
            Threat("d4", (6000.0, 9000.0)),
        ),
        area=Area(0.0, 0.0, 10_000.0, 10_000.0),
        name="hand-made",
    )


def hand_plan(
    routes: list[list[int]] | None = None, shift: float = 0.0, with_graph: bool = True
) -> Plan:
    """assemble_plan over a complete straight-line FPG with a toy waypoint graph."""
    sc = small_scenario(shift)
    nodes = np.vstack([sc.uav_xy, sc.target_xy])
    n = len(nodes)
    diff = nodes[:, None, :] - nodes[None, :, :]
    cost = np.hypot(diff[..., 0], diff[..., 1])
    paths = {(p, q): nodes[[p, q]] for p in range(n) for q in range(p + 1, n)}
    wg = None
    if with_graph:
        way = np.array([[5000.0, 2000.0], [5000.0, 7000.0], [2000.0, 4500.0], [8500.0, 5000.0]])
        xy = np.vstack([way, sc.uav_xy, sc.target_xy])
        edges = np.array(
            [[0, 1], [1, 2], [1, 3], [0, 2], [0, 3], [4, 2], [5, 0], [6, 2], [7, 1], [8, 3]]
        )
        length = np.hypot(*(xy[edges[:, 0]] - xy[edges[:, 1]]).T)
        risk = np.linspace(0.1, 1.0, len(edges))
        wg = WaypointGraph(
            xy=xy,
            edges=edges,
            length=length,
            risk=risk,
            kept=risk < 0.7,
            node_offset_uav=4,
            node_offset_target=6,
        )
    fpg = FeasiblePathsGraph(
        n_uavs=2,
        n_targets=3,
        node_xy=nodes,
        edge_cost=cost,
        edge_risk=np.zeros((n, n)),
        edge_paths=paths,
        thresholds=Thresholds(1.0, 1e5, 1e5, 1e5, 1000.0),
        waypoint_graph=wg,
    )
    return assemble_plan(sc, PlannerParams(), 0, fpg, routes or [[0, 1], [2]])


def crowded_plan(n_uavs: int = 50, n_targets: int = 500, seed: int = 7) -> Plan:
    """A plan of ``n_uavs`` straight-line routes over ``n_targets`` random targets (no FPG).

    Built directly from :class:`Route` (no planner) so a 50-UAV legend test stays fast;
    the last UAV is left idle to exercise the idle label.
    """
    from missionplan.missions.plan import Route

    rng = np.random.default_rng(seed)
    size = 60_000.0
    starts = rng.uniform(0.0, size, (n_uavs, 2))
    spots = rng.uniform(0.0, size, (n_targets, 2))
    sc = Scenario(
        uavs=tuple(UAV(f"u{i + 1}", (float(x), float(y))) for i, (x, y) in enumerate(starts)),
        targets=tuple(
            Target(f"t{j + 1}", (float(x), float(y)), service_time=30.0 * (j % 3))
            for j, (x, y) in enumerate(spots)
        ),
        threats=(Threat("d1", (size / 2, size / 2)),),
        area=Area(0.0, 0.0, size, size),
        name="crowded",
    )
    owner = np.arange(n_targets) % max(1, n_uavs - 1)
    routes = []
    for i in range(n_uavs):
        mine = np.flatnonzero(owner == i) if i < n_uavs - 1 else np.zeros(0, int)
        line = np.vstack([starts[i : i + 1], spots[mine]])
        legs = tuple(float(v) for v in np.hypot(*np.diff(line, axis=0).T))
        routes.append(
            Route(
                sc.uavs[i].id,
                tuple(sc.targets[j].id for j in mine),
                line,
                ("start",) + ("target",) * len(mine),
                (None,) + tuple(sc.targets[j].id for j in mine),
                legs,
                (0.0,) * len(legs),
            )
        )
    return Plan(
        scenario=sc,
        params=PlannerParams(),
        seed=seed,
        routes=tuple(routes),
        thresholds=Thresholds(1.0, 1e5, 1e5, 1e5, 1000.0),
        fpg=None,  # type: ignore[arg-type]
    )
