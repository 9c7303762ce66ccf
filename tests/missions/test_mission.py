"""Tests of route → abstract mission (takeoff, speed, waypoints, targets, end, fence)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from missionplan.missions import mavcmd as mc
from missionplan.missions.mission import build_mission, fence_steps, to_latlon
from missionplan.missions.plan import Route
from missionplan.scenario.config import MissionConfig, VehicleConfig
from missionplan.scenario.model import UAV, Scenario, Target, Threat


class FlatFrame:
    """1 m = 1e-5 degrees around (47, 8): a simple, exact stand-in for LocalFrame."""

    def to_geodetic(self, x, y):  # type: ignore[no-untyped-def]
        return 47.0 + np.asarray(y) * 1e-5, 8.0 + np.asarray(x) * 1e-5


def _route(n_wp_between: int = 1, targets: tuple[str, ...] = ("t1", "t2")) -> Route:
    pts = [(0.0, 0.0)]
    kinds = ["start"]
    refs: list[str | None] = [None]
    for k, t in enumerate(targets):
        for j in range(n_wp_between):
            pts.append((100.0 * k + 10.0 * (j + 1), 50.0))
            kinds.append("waypoint")
            refs.append(None)
        pts.append((100.0 * (k + 1), 0.0))
        kinds.append("target")
        refs.append(t)
    return Route(
        "u1",
        targets,
        np.array(pts),
        tuple(kinds),  # type: ignore[arg-type]
        tuple(refs),
        tuple(1.0 for _ in targets),
        tuple(0.1 for _ in targets),
    )


def _mission(route: Route | None = None, end: str = "loiter", **vehicle: object):  # type: ignore[no-untyped-def]
    v = VehicleConfig(**{"altitude": 60.0, "speed": 12.0, "acceptance_radius": 4.0, **vehicle})  # type: ignore[arg-type]
    return build_mission(
        route or _route(),
        v,
        MissionConfig(end),
        FlatFrame(),
        488.0,
        {"t1": 20.0, "t2": 0.0},  # type: ignore[arg-type]
    )


def test_copter_mission_layout() -> None:
    """Takeoff, speed, one waypoint per polyline row after the start, then loiter-unlimited."""
    m = _mission()
    cmds = [s.command for s in m.steps]
    assert cmds == [22, 178, 16, 16, 16, 16, 17]
    takeoff, speed = m.steps[0], m.steps[1]
    assert takeoff.frame == 3 and takeoff.alt == 60.0 and math.isnan(takeoff.param4)
    assert (takeoff.lat, takeoff.lon) == (47.0, 8.0)
    assert speed.frame == 2 and speed.params == (1.0, 12.0, -1.0, 0.0)
    assert (speed.lat, speed.lon, speed.alt) == (0.0, 0.0, 0.0)


def test_targets_hold_their_loiter_time_and_waypoints_do_not() -> None:
    """A copter target gets hold = loiter seconds in param1; a graph waypoint holds 0."""
    m = _mission()
    wps = m.steps[2:6]
    assert [s.param1 for s in wps] == [0.0, 20.0, 0.0, 0.0]
    assert all(s.param2 == 4.0 and s.frame == 3 and s.alt == 60.0 for s in wps)


def test_plane_loiters_with_loiter_time_only_when_loiter_is_positive() -> None:
    """Planes get NAV_LOITER_TIME (param4 0, not NaN) at a target with loiter > 0."""
    m = _mission(type="plane")
    assert [s.command for s in m.steps[2:6]] == [16, 19, 16, 16]
    lt = m.steps[3]
    assert lt.params == (20.0, 0.0, 0.0, 0.0)
    assert m.steps[0].param1 == 15.0  # takeoff pitch
    assert m.steps[1].param1 == 0.0  # airspeed


@pytest.mark.parametrize(
    ("end", "vtype", "last"),
    [
        ("loiter", "copter", 17),
        ("land", "copter", 21),
        ("rtl", "copter", 20),
        ("land", "vtol", 85),
    ],
)
def test_end_action(end: str, vtype: str, last: int) -> None:
    """The last step is the configured end action, at the last point where it has one."""
    m = _mission(end=end, type=vtype)
    s = m.steps[-1]
    assert s.command == last
    if last == 20:
        assert s.frame == 2 and (s.lat, s.lon, s.alt) == (0.0, 0.0, 0.0)
    else:
        assert (s.lat, s.lon) == (m.steps[-2].lat, m.steps[-2].lon)
        assert s.alt == (60.0 if last == 17 else 0.0)


def test_rover_has_no_takeoff_and_flies_at_zero_altitude() -> None:
    """A rover starts with DO_CHANGE_SPEED (ground speed) and its waypoints have z 0."""
    m = _mission(type="rover", end="land")
    assert m.steps[0].command == 178 and m.steps[0].param1 == 1.0
    assert m.steps[-1].command == 16
    assert all(s.alt == 0.0 for s in m.steps)


def test_uav_without_targets_gets_an_empty_mission() -> None:
    """No targets → no steps at all (it stays on the ground), but home is still its start."""
    r = Route("u9", (), np.array([[30.0, 40.0]]), ("start",), (None,), (), ())
    m = _mission(r)
    assert m.steps == ()
    assert m.home == (pytest.approx(47.0004), pytest.approx(8.0003), 488.0)


def test_nan_only_in_yaw_params() -> None:
    """NaN appears only where mavcmd.NAN_ALLOWED permits it."""
    for vtype in ("copter", "plane", "vtol", "rover"):
        for end in ("loiter", "land", "rtl"):
            m = _mission(type=vtype, end=end)
            for s in m.steps:
                for i, v in enumerate(s.params, start=1):
                    if math.isnan(v):
                        assert (s.command, i) in mc.NAN_ALLOWED


def test_fence_has_one_exclusion_circle_per_keep_out_threat() -> None:
    """Threats with radius > 0 become 5004 frame 0 items with param1 = radius; others none."""
    sc = Scenario(
        (UAV("u", (0, 0)),),
        (Target("t", (1, 1)),),
        (
            Threat("a", (100, 0), radius=50),
            Threat("b", (0, 100)),
            Threat("c", (0, -200), radius=7),
        ),
    )
    f = fence_steps(sc, FlatFrame())  # type: ignore[arg-type]
    assert [(s.command, s.frame, s.param1, s.autocontinue) for s in f] == [
        (5004, 0, 50.0, False),
        (5004, 0, 7.0, False),
    ]
    assert (f[0].lat, f[0].lon) == (47.0, 8.001)


@settings(max_examples=50, deadline=None)
@given(st.lists(st.tuples(st.floats(-5e4, 5e4), st.floats(-5e4, 5e4)), min_size=1, max_size=20))
def test_to_latlon_rounds_to_degE7(points: list[tuple[float, float]]) -> None:
    """Every converted coordinate is an exact multiple of 1e-7 degrees (within float ulp)."""
    ll = to_latlon(FlatFrame(), np.array(points))  # type: ignore[arg-type]
    assert np.allclose(ll * 1e7, np.round(ll * 1e7), atol=1e-6, rtol=0)


@settings(max_examples=30, deadline=None)
@given(st.integers(0, 5), st.lists(st.sampled_from(["t1", "t2"]), min_size=1, max_size=6))
def test_step_count_matches_polyline(n_wp: int, targets: list[str]) -> None:
    """Steps = takeoff + speed + (polyline rows - 1) + end, for any route shape."""
    r = _route(n_wp, tuple(targets))
    m = _mission(r)
    assert len(m.steps) == 2 + (len(r.polyline) - 1) + 1
    assert m.path.shape == (len(r.polyline), 2)
