"""A route turned into an abstract per-UAV mission: firmware-neutral steps in lat/lon.

One :class:`Mission` per UAV path P_i (paper §1.1, eq. (1)): the polyline the planner
produced (start, every graph waypoint of each leg L_i^k, every target of Θ_i) becomes

1. a takeoff to the UAV's altitude (relative-altitude frame 3) at its start;
2. ``DO_CHANGE_SPEED`` (frame 2) to the configured speed;
3. one ``NAV_WAYPOINT`` per graph waypoint and per target; a target carries the paper's
   "task performance time" (§1.1, ``Target.service_time``) as a hold (param1) on copters
   and rovers, or as ``NAV_LOITER_TIME`` on planes and VTOLs when it is > 0;
4. the end action: ``loiter`` → ``NAV_LOITER_UNLIM`` at the last point, ``land`` →
   ``NAV_LAND`` (``NAV_VTOL_LAND`` for VTOLs) there, ``rtl`` → ``NAV_RETURN_TO_LAUNCH``.

Plus a fence: one ``NAV_FENCE_CIRCLE_EXCLUSION`` per keep-out threat (radius > 0).

Decisions (where the brief was silent):

- **A UAV with no targets gets an empty mission** (no takeoff, no end action): it has no
  work, so it stays on the ground. Uploading an empty mission clears any stale one (count 0
  is "clear" in the mission protocol, fact sheet §3.3). It still gets the fence.
- **No rally points.** Each UAV's home is its start, where RTL already returns; a rally
  point at the start would duplicate home, and there is no safer point we know of. The
  ``rally`` field and every exporter handle rally points, so a later option can add some.
- **NaN yaw.** param4 (yaw) of 16/21/22/84 and param3/4 of 85 are NaN ("keep the yaw
  mode"), on ArduPilot and PX4 alike (:data:`missionplan.missions.mavcmd.NAN_ALLOWED`);
  every other unused param is 0.
- **Vehicle types.** ``rover``: no takeoff, altitude 0, ``land`` ends with no extra item
  (a rover stops at its last waypoint). ``vtol``: ``NAV_VTOL_TAKEOFF`` / ``NAV_VTOL_LAND``.
  ``plane``: takeoff pitch 15° (QGC's default); ``land`` is a plain ``NAV_LAND`` at the
  last point without an approach, so give planes ``loiter`` or ``rtl``.
- **Speed type.** DO_CHANGE_SPEED param1 is 1 (ground speed) for copters and rovers, 0
  (airspeed) for planes and VTOLs, which fly the mission in fixed-wing mode.
- **RTL flies straight home.** It does not follow the threat-avoiding graph; plan with
  ``return_home: true`` for a routed way back (its ``home`` vertex becomes a waypoint).
- **Coordinates** are rounded to 1e-7 degrees once, here, so every output (``.plan``,
  ``.waypoints``, degE7 items) carries the same numbers.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Protocol

import numpy as np

from missionplan.missions import mavcmd as mc
from missionplan.scenario.config import Firmware, MissionConfig, VehicleConfig, VehicleType

if TYPE_CHECKING:
    from missionplan.missions.plan import Plan, Route
    from missionplan.scenario.config import ScenarioFile
    from missionplan.scenario.model import Scenario

__all__ = [
    "MissionStep",
    "Mission",
    "GeodeticFrame",
    "build_mission",
    "build_missions",
    "to_latlon",
    "fence_steps",
    "PLANE_TAKEOFF_PITCH_DEG",
]

#: NAV_TAKEOFF param1 (minimum pitch) for planes: QGC's default for fixed-wing takeoff.
PLANE_TAKEOFF_PITCH_DEG = 15.0

_NAN = math.nan


class GeodeticFrame(Protocol):
    """What the missions need of :class:`missionplan.scenario.geodesy.LocalFrame`."""

    def to_geodetic(self, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]: ...


@dataclass(frozen=True, slots=True)
class MissionStep:
    """One firmware-neutral mission command: MAV_CMD, MAV_FRAME, params, lat/lon/alt.

    ``alt`` is metres in ``frame`` (relative to home for frame 3). For frame 2 commands
    lat/lon/alt are 0. NaN marks "default" only where :data:`mavcmd.NAN_ALLOWED` says so.
    """

    command: int
    frame: int
    param1: float = 0.0
    param2: float = 0.0
    param3: float = 0.0
    param4: float = 0.0
    lat: float = 0.0
    lon: float = 0.0
    alt: float = 0.0
    autocontinue: bool = True

    @property
    def params(self) -> tuple[float, float, float, float]:
        return (self.param1, self.param2, self.param3, self.param4)

    @property
    def has_altitude(self) -> bool:
        """True for commands whose z is an altitude (QGC writes its altitude keys)."""
        return self.command in mc.ALTITUDE_COMMANDS


@dataclass(frozen=True, eq=False)
class Mission:
    """The abstract mission of one UAV.

    Attributes
    ----------
    home:
        ``(lat, lon, alt_amsl)``: the UAV's start at the origin's ground altitude.
    steps, fence, rally:
        Mission, fence (mission_type 1) and rally (mission_type 2) commands, in order.
    path:
        (n, 2) lat/lon of every flown polyline vertex (start first), 1e-7° rounded.
    """

    uav_id: str
    sysid: int
    firmware: Firmware
    vehicle_type: VehicleType
    speed: float
    altitude: float
    home: tuple[float, float, float]
    target_ids: tuple[str, ...]
    steps: tuple[MissionStep, ...]
    fence: tuple[MissionStep, ...] = ()
    rally: tuple[MissionStep, ...] = ()
    path: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))


def to_latlon(frame: GeodeticFrame, xy: np.ndarray) -> np.ndarray:
    """(n, 2) local metres → (n, 2) lat/lon degrees, rounded to 1e-7° (degE7 resolution)."""
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    lat, lon = frame.to_geodetic(xy[:, 0], xy[:, 1])
    out = np.column_stack([np.asarray(lat, dtype=float), np.asarray(lon, dtype=float)])
    return np.round(out * 1e7) / 1e7


def fence_steps(scenario: Scenario, frame: GeodeticFrame) -> tuple[MissionStep, ...]:
    """One NAV_FENCE_CIRCLE_EXCLUSION (5004, frame 0, param1 radius) per keep-out threat."""
    keep = [d for d in scenario.threats if d.radius > 0]
    if not keep:
        return ()
    ll = to_latlon(frame, np.array([d.position for d in keep]))
    return tuple(
        MissionStep(
            mc.NAV_FENCE_CIRCLE_EXCLUSION,
            mc.FRAME_GLOBAL,
            param1=float(d.radius),
            lat=float(la),
            lon=float(lo),
            autocontinue=False,
        )
        for d, (la, lo) in zip(keep, ll, strict=True)
    )


def _takeoff(v: VehicleConfig, lat: float, lon: float) -> list[MissionStep]:
    rel = mc.FRAME_GLOBAL_RELATIVE_ALT
    if v.type == "rover":
        return []
    if v.type == "vtol":
        return [MissionStep(mc.NAV_VTOL_TAKEOFF, rel, 0, 0, 0, _NAN, lat, lon, v.altitude)]
    pitch = PLANE_TAKEOFF_PITCH_DEG if v.type == "plane" else 0.0
    return [MissionStep(mc.NAV_TAKEOFF, rel, pitch, 0, 0, _NAN, lat, lon, v.altitude)]


def _speed(v: VehicleConfig) -> MissionStep:
    speed_type = 0.0 if v.type in ("plane", "vtol") else 1.0
    return MissionStep(mc.DO_CHANGE_SPEED, mc.FRAME_MISSION, speed_type, v.speed, -1.0, 0.0)


def _visit(v: VehicleConfig, lat: float, lon: float, alt: float, hold: float) -> MissionStep:
    rel = mc.FRAME_GLOBAL_RELATIVE_ALT
    if hold > 0 and v.type in ("plane", "vtol"):
        # p2 heading-required 0, p3 radius 0 = the autopilot's loiter radius, p4 xtrack 0.
        return MissionStep(mc.NAV_LOITER_TIME, rel, hold, 0, 0, 0, lat, lon, alt)
    return MissionStep(mc.NAV_WAYPOINT, rel, hold, v.acceptance_radius, 0, _NAN, lat, lon, alt)


def _end(v: VehicleConfig, end: str, lat: float, lon: float, alt: float) -> list[MissionStep]:
    rel = mc.FRAME_GLOBAL_RELATIVE_ALT
    if end == "rtl":
        return [MissionStep(mc.NAV_RETURN_TO_LAUNCH, mc.FRAME_MISSION)]
    if end == "loiter":
        return [MissionStep(mc.NAV_LOITER_UNLIM, rel, 0, 0, 0, 0, lat, lon, alt)]
    if v.type == "rover":
        return []
    if v.type == "vtol":
        return [MissionStep(mc.NAV_VTOL_LAND, rel, 0, 0, _NAN, _NAN, lat, lon, 0.0)]
    return [MissionStep(mc.NAV_LAND, rel, 0, 0, 0, _NAN, lat, lon, 0.0)]


def build_mission(
    route: Route,
    vehicle: VehicleConfig,
    end: MissionConfig,
    frame: GeodeticFrame,
    home_alt: float,
    service_time: Mapping[str, float],
    fence: Sequence[MissionStep] = (),
) -> Mission:
    """Turn one route into its abstract mission (see the module docstring for the layout).

    Parameters
    ----------
    route:
        The UAV's path P_i with its labelled polyline (local metres).
    vehicle:
        Firmware, type, altitude (m above home), speed (m/s), acceptance radius (m), sysid.
    end:
        The mission end action.
    frame:
        Converts local metres to lat/lon.
    home_alt:
        Ground altitude AMSL at the start (the scenario origin's altitude).
    service_time:
        Loiter seconds per target id (the paper's task performance time).
    fence:
        Fence steps shared by every UAV (:func:`fence_steps`).
    """
    path = to_latlon(frame, route.polyline)
    lat0, lon0 = (float(path[0, 0]), float(path[0, 1]))
    alt = 0.0 if vehicle.type == "rover" else float(vehicle.altitude)
    steps: list[MissionStep] = []
    if route.target_ids:
        steps += _takeoff(vehicle, lat0, lon0)
        steps.append(_speed(vehicle))
        for (la, lo), kind, ref in zip(
            path[1:], route.vertex_kind[1:], route.vertex_ref[1:], strict=True
        ):
            hold = float(service_time.get(ref, 0.0)) if kind == "target" and ref else 0.0
            steps.append(_visit(vehicle, float(la), float(lo), alt, hold))
        steps += _end(vehicle, end.end, float(path[-1, 0]), float(path[-1, 1]), alt)
    return Mission(
        uav_id=route.uav_id,
        sysid=int(vehicle.sysid),
        firmware=vehicle.firmware,
        vehicle_type=vehicle.type,
        speed=float(vehicle.speed),
        altitude=alt,
        home=(lat0, lon0, float(home_alt)),
        target_ids=tuple(route.target_ids),
        steps=tuple(steps),
        fence=tuple(fence),
        rally=(),
        path=path,
    )


def build_missions(
    plan: Plan, scenario_file: ScenarioFile, firmware: Firmware | None = None
) -> tuple[Mission, ...]:
    """One mission per route, in scenario UAV order; ``firmware`` overrides every vehicle's."""
    from dataclasses import replace

    sf = scenario_file
    fence = fence_steps(sf.scenario, sf.local_frame)
    service = {t.id: t.service_time for t in sf.scenario.targets}
    out: list[Mission] = []
    for route in plan.routes:
        vehicle = sf.vehicles.get(route.uav_id, VehicleConfig())
        if firmware is not None:
            vehicle = replace(vehicle, firmware=firmware)
        out.append(
            build_mission(
                route, vehicle, sf.mission, sf.local_frame, sf.origin.alt, service, fence
            )
        )
    return tuple(out)
