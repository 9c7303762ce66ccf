"""The MAVLink command, frame and vehicle-type numbers the missions use, named once.

Values are from ``mavlink/mavlink:message_definitions/v1.0/common.xml`` (see
/work/shared/reference/mavlink-mission-formats.md §4): keeping them here means no exporter
carries a bare ``16`` or ``5004``.
"""

from __future__ import annotations

__all__ = [
    "NAV_WAYPOINT",
    "NAV_LOITER_UNLIM",
    "NAV_LOITER_TIME",
    "NAV_RETURN_TO_LAUNCH",
    "NAV_LAND",
    "NAV_TAKEOFF",
    "NAV_VTOL_TAKEOFF",
    "NAV_VTOL_LAND",
    "DO_CHANGE_SPEED",
    "NAV_FENCE_CIRCLE_EXCLUSION",
    "NAV_RALLY_POINT",
    "FRAME_GLOBAL",
    "FRAME_MISSION",
    "FRAME_GLOBAL_RELATIVE_ALT",
    "ALTITUDE_COMMANDS",
    "NAN_ALLOWED",
    "AUTOPILOT",
    "MAV_TYPE",
]

NAV_WAYPOINT = 16
NAV_LOITER_UNLIM = 17
NAV_LOITER_TIME = 19
NAV_RETURN_TO_LAUNCH = 20
NAV_LAND = 21
NAV_TAKEOFF = 22
NAV_VTOL_TAKEOFF = 84
NAV_VTOL_LAND = 85
DO_CHANGE_SPEED = 178
NAV_FENCE_CIRCLE_EXCLUSION = 5004
NAV_RALLY_POINT = 5100

FRAME_GLOBAL = 0
FRAME_MISSION = 2
FRAME_GLOBAL_RELATIVE_ALT = 3

#: Commands whose x/y/z are a position with an altitude: QGC writes its three altitude keys
#: for exactly these (fact sheet §1.3), and they are the ones with a non-zero z.
ALTITUDE_COMMANDS: frozenset[int] = frozenset(
    {
        NAV_WAYPOINT,
        NAV_LOITER_UNLIM,
        NAV_LOITER_TIME,
        NAV_LAND,
        NAV_TAKEOFF,
        NAV_VTOL_TAKEOFF,
        NAV_VTOL_LAND,
    }
)

#: (command, param index 1..4) pairs where NaN ("use the default") may be sent: ArduPilot's
#: ``sanity_check_params`` allows NaN only in param4 of 16, 21, 22, 84 and param3/param4 of
#: 85 (fact sheet §4.3). We use the same set for PX4, which QGC's own PX4 plans show
#: accepting a NaN yaw on 16 and 22 (§1.4); a 0 there would mean "face north".
NAN_ALLOWED: frozenset[tuple[int, int]] = frozenset(
    {
        (NAV_WAYPOINT, 4),
        (NAV_LAND, 4),
        (NAV_TAKEOFF, 4),
        (NAV_VTOL_TAKEOFF, 4),
        (NAV_VTOL_LAND, 3),
        (NAV_VTOL_LAND, 4),
    }
)

#: MAV_AUTOPILOT per firmware (QGC's ``firmwareType``).
AUTOPILOT: dict[str, int] = {"ardupilot": 3, "px4": 12}

#: MAV_TYPE per vehicle type (QGC's ``vehicleType``): quad rotor, fixed wing, ground rover,
#: VTOL quad rotor (ArduPilot QuadPlane's usual heartbeat type).
MAV_TYPE: dict[str, int] = {"copter": 2, "plane": 1, "rover": 10, "vtol": 20}
