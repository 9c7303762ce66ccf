"""A loaded scenario file: the planning scenario plus everything the missions need.

:func:`missionplan.scenario.load.load_scenario` returns a :class:`ScenarioFile`; the
exporters and ``missionplan build`` consume it. Planning itself only needs
``scenario`` and ``params``.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Literal

from missionplan.scenario.model import Scenario
from missionplan.scenario.params import PlannerParams

if TYPE_CHECKING:
    from missionplan.scenario.geodesy import LocalFrame

__all__ = ["Origin", "VehicleConfig", "MissionConfig", "ScenarioFile", "Firmware", "VehicleType"]

Firmware = Literal["ardupilot", "px4"]
VehicleType = Literal["copter", "plane", "rover", "vtol"]
MissionEnd = Literal["loiter", "land", "rtl"]


@dataclass(frozen=True, slots=True)
class Origin:
    """Tangent point of the local frame; ``alt`` is the ground height AMSL there (home)."""

    lat: float
    lon: float
    alt: float = 0.0


@dataclass(frozen=True, slots=True)
class VehicleConfig:
    """Per-UAV flight settings (the file's ``vehicle:`` defaults, overridden per UAV)."""

    firmware: Firmware = "ardupilot"
    type: VehicleType = "copter"
    altitude: float = 60.0
    speed: float = 12.0
    acceptance_radius: float = 5.0
    sysid: int = 1


@dataclass(frozen=True, slots=True)
class MissionConfig:
    """How each mission ends: loiter at the last target, land there, or RTL."""

    end: MissionEnd = "loiter"


@dataclass(frozen=True, eq=False)
class ScenarioFile:
    """Everything read from one scenario file, validated."""

    path: str
    name: str
    frame: Literal["local", "geodetic"]
    origin: Origin
    local_frame: LocalFrame
    scenario: Scenario
    params: PlannerParams
    seed: int
    vehicles: Mapping[str, VehicleConfig]
    mission: MissionConfig
