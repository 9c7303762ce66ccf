"""Synthetic build OUTDIRs (``summary.json`` + ``<id>.mission.json``) for tests and benchmarks.

Until ``missionplan build`` writes them, tests need missions in the exact exporter layout:
:func:`make_mission` lays out a takeoff, waypoints and an RTL for ArduPilot (home at seq 0)
or PX4; :func:`make_fence` one inclusion polygon; :func:`write_outdir` the files.
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from missionplan.missions.items import FENCE, MISSION, RALLY, MissionItem

__all__ = ["make_mission", "make_fence", "make_rally", "write_outdir", "DEFAULT_HOME"]

DEFAULT_HOME = (47.397742, 8.545594, 488.0)


def _item(
    seq: int, frame: int, cmd: int, p: Sequence[float], x: int, y: int, z: float, mt: int
) -> MissionItem:
    return MissionItem(
        seq, frame, cmd, int(seq == 0), 1, *map(float, p), int(x), int(y), float(z), mt
    )


def make_mission(
    n_waypoints: int,
    firmware: str = "ardupilot",
    *,
    home: tuple[float, float, float] = DEFAULT_HOME,
    rng: np.random.Generator | None = None,
) -> tuple[MissionItem, ...]:
    """Takeoff + ``n_waypoints`` NAV_WAYPOINTs (random 7-decimal offsets) + RTL.

    ArduPilot gets a home placeholder at seq 0 (frame 0, command 16). Yaw (param4) of
    takeoff/waypoints is NaN, allowed by both firmwares (fact sheet §4.3).
    """
    rng = rng or np.random.default_rng(0)
    lat0, lon0 = round(home[0] * 1e7), round(home[1] * 1e7)
    rows: list[tuple[int, int, tuple[float, ...], int, int, float]] = []
    if firmware == "ardupilot":
        rows.append((0, 16, (0, 0, 0, 0), lat0, lon0, home[2]))
    rows.append((3, 22, (0, 0, 0, math.nan), lat0, lon0, 30.0))
    d = rng.integers(-20000, 20000, size=(n_waypoints, 2))
    alt = np.round(rng.uniform(20, 120, size=n_waypoints), 2)
    for (dx, dy), z in zip(d, alt, strict=True):
        rows.append((3, 16, (0, 2.0, 0, math.nan), lat0 + int(dx), lon0 + int(dy), float(z)))
    rows.append((2, 20, (0, 0, 0, 0), 0, 0, 0.0))
    return tuple(_item(i, f, c, p, x, y, z, MISSION) for i, (f, c, p, x, y, z) in enumerate(rows))


def make_fence(
    home: tuple[float, float, float] = DEFAULT_HOME, size_e7: int = 50000
) -> tuple[MissionItem, ...]:
    """One inclusion polygon (4 vertices, command 5001, param1 = 4, frame 0) around home."""
    lat0, lon0 = round(home[0] * 1e7), round(home[1] * 1e7)
    corners = [(-1, -1), (-1, 1), (1, 1), (1, -1)]
    return tuple(
        MissionItem(
            i,
            0,
            5001,
            0,
            0,
            4.0,
            0.0,
            0.0,
            0.0,
            lat0 + a * size_e7,
            lon0 + b * size_e7,
            0.0,
            FENCE,
        )
        for i, (a, b) in enumerate(corners)
    )


def make_rally(home: tuple[float, float, float] = DEFAULT_HOME) -> tuple[MissionItem, ...]:
    """One rally point (command 5100, frame 3) near home."""
    lat0, lon0 = round(home[0] * 1e7), round(home[1] * 1e7)
    return (MissionItem(0, 3, 5100, 0, 0, 0.0, 0.0, 0.0, 0.0, lat0 + 1000, lon0, 40.0, RALLY),)


def write_outdir(
    outdir: str | Path,
    uavs: Sequence[
        tuple[str, int, str, Sequence[MissionItem], Sequence[MissionItem], Sequence[MissionItem]]
    ],
    home: tuple[float, float, float] = DEFAULT_HOME,
) -> Path:
    """Write ``summary.json`` and one ``<id>.mission.json`` per ``(id, sysid, firmware,
    mission, fence, rally)``; returns the folder."""
    out = Path(outdir)
    out.mkdir(parents=True, exist_ok=True)
    summary = {"uavs": [{"id": u, "sysid": s, "firmware": f} for u, s, f, *_ in uavs]}
    (out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    for u, s, f, mission, fence, rally in uavs:
        doc = {
            "format": "missionplan.mission",
            "version": 1,
            "uav": u,
            "sysid": s,
            "firmware": f,
            "home": {"lat": home[0], "lon": home[1], "alt": home[2]},
            "mission": [it.to_json() for it in mission],
            "fence": [it.to_json() for it in fence],
            "rally": [it.to_json() for it in rally],
        }
        (out / f"{u}.mission.json").write_text(json.dumps(doc, indent=1, allow_nan=False) + "\n")
    return out
