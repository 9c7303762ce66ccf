"""The scenario file format, version 1, as pydantic v2 models (structure and types only).

This module says what a well-formed file looks like; :mod:`missionplan.scenario.checks`
then checks what the structure cannot (duplicate ids, points inside keep-out circles or
outside the area), and :mod:`missionplan.scenario.load` builds the model objects.

The same models serve both frames: they are generic in the point type ``P``, which is
:data:`LocalXY` (``[x, y]`` metres) for ``frame: local`` and :class:`GeoPoint`
(``{lat, lon}`` degrees) for ``frame: geodetic``; :func:`document_model` picks one.

Decisions (where the format left a gap):

* Every mapping forbids unknown keys (``extra="forbid"``) so a typo is an error, not a
  silently ignored setting.
* Numbers are strict: ``"12"`` or ``true`` is not a number, integers are accepted where
  a float is expected; NaN and infinity (YAML ``.nan``, ``.inf``) are refused.
* Ids are strings of ``[A-Za-z0-9_-]+``; an unquoted ``id: 1`` (a YAML integer) is refused
  rather than converted, since YAML would also turn ``010`` into 8 and ``yes`` into true.
* ``null`` for a per-UAV setting means "use the ``vehicle:`` default"; ``null`` for a
  θ threshold means "derive it from the scenario" (the :class:`PlannerParams` default);
  ``threats:`` (or ``uavs:``/``targets:``) left empty means an empty list.
* At least one target is required: a scenario with nothing to visit is a mistake.
* ``altitude`` (metres above home) and ``speed`` must be positive; ``acceptance_radius``
  may be 0, which lets the autopilot use its own default radius.
"""

from __future__ import annotations

import dataclasses
from typing import Annotated, Any, Generic, Literal, TypeVar

from pydantic import (
    AllowInfNan,
    BaseModel,
    ConfigDict,
    Field,
    Strict,
    StrictBool,
    StrictInt,
    StrictStr,
    field_validator,
)
from pydantic_core import PydanticCustomError

from missionplan.scenario.config import MissionConfig, VehicleConfig
from missionplan.scenario.params import METHODS, PlannerParams

__all__ = [
    "ID_PATTERN",
    "Finite",
    "LocalXY",
    "GeoPoint",
    "OriginEntry",
    "AreaEntry",
    "VehicleEntry",
    "UAVEntry",
    "TargetEntry",
    "ThreatEntry",
    "PlannerEntry",
    "MissionEntry",
    "ScenarioDocument",
    "document_model",
]

#: Allowed characters of every id (UAV, target, threat).
ID_PATTERN = r"^[A-Za-z0-9_-]+$"

Finite = Annotated[float, Strict(), AllowInfNan(False)]
Positive = Annotated[Finite, Field(gt=0)]
NonNegative = Annotated[Finite, Field(ge=0)]
Latitude = Annotated[Finite, Field(ge=-90.0, le=90.0)]
Longitude = Annotated[Finite, Field(ge=-180.0, le=180.0)]
Id = Annotated[StrictStr, Field(pattern=ID_PATTERN)]
#: A local point: ``[x, y]`` metres east and north of the origin.
LocalXY = tuple[Finite, Finite]

P = TypeVar("P")

_VEHICLE = {f.name: f.default for f in dataclasses.fields(VehicleConfig)}
_PLANNER = {f.name: f.default for f in dataclasses.fields(PlannerParams)}


class _Entry(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class GeoPoint(_Entry):
    """A WGS 84 position in degrees."""

    lat: Latitude
    lon: Longitude


class OriginEntry(_Entry):
    """``origin:`` the tangent point of the local frame; ``alt`` = ground AMSL there (m)."""

    lat: Latitude
    lon: Longitude
    alt: Finite = 0.0


class AreaEntry(_Entry, Generic[P]):
    """``area:`` the planning rectangle by its south-west ``min`` and north-east ``max``."""

    min: P
    max: P


class VehicleEntry(_Entry):
    """``vehicle:`` flight settings shared by every UAV (defaults of :class:`VehicleConfig`)."""

    firmware: Literal["ardupilot", "px4"] = _VEHICLE["firmware"]
    type: Literal["copter", "plane", "rover", "vtol"] = _VEHICLE["type"]
    altitude: Positive = _VEHICLE["altitude"]
    speed: Positive = _VEHICLE["speed"]
    acceptance_radius: NonNegative = _VEHICLE["acceptance_radius"]


class UAVEntry(_Entry, Generic[P]):
    """One of ``uavs:``; flight settings left out (or ``null``) come from ``vehicle:``."""

    id: Id
    start: P
    firmware: Literal["ardupilot", "px4"] | None = None
    type: Literal["copter", "plane", "rover", "vtol"] | None = None
    altitude: Positive | None = None
    speed: Positive | None = None
    acceptance_radius: NonNegative | None = None
    sysid: Annotated[StrictInt, Field(ge=1, le=255)] | None = None


class TargetEntry(_Entry, Generic[P]):
    """One of ``targets:``; ``loiter`` is seconds on station (the paper's task time, §1.1)."""

    id: Id
    position: P
    loiter: NonNegative = 0.0


class ThreatEntry(_Entry, Generic[P]):
    """One of ``threats:``; ``weight`` scales its eq. (2) term, ``radius`` is a keep-out (m)."""

    id: Id
    position: P
    weight: NonNegative = 1.0
    radius: NonNegative = 0.0


_Count = Annotated[StrictInt, Field(ge=1)]
_Threshold = Positive | None


class PlannerEntry(_Entry):
    """``planner:`` every :class:`PlannerParams` field by the same name, plus ``seed``.

    The defaults are read from :class:`PlannerParams` itself, so they cannot drift.
    """

    method: Literal[METHODS] = _PLANNER["method"]  # type: ignore[valid-type]
    refine: StrictBool = _PLANNER["refine"]
    m: _Count = _PLANNER["m"]
    k: _Count = _PLANNER["k"]
    phi: _Count = _PLANNER["phi"]
    theta_r: _Threshold = _PLANNER["theta_r"]
    theta_d: _Threshold = _PLANNER["theta_d"]
    theta_t: _Threshold = _PLANNER["theta_t"]
    theta_p: _Threshold = _PLANNER["theta_p"]
    theta_xi: NonNegative = _PLANNER["theta_xi"]
    theta_e: _Threshold = _PLANNER["theta_e"]
    max_iterations: Annotated[StrictInt, Field(ge=0)] = _PLANNER["max_iterations"]
    rejection_window: _Count = _PLANNER["rejection_window"]
    rejection_rate: Annotated[Finite, Field(gt=0.0, le=1.0)] = _PLANNER["rejection_rate"]
    max_relaxations: _Count = _PLANNER["max_relaxations"]
    return_home: StrictBool = _PLANNER["return_home"]
    polish: StrictBool = _PLANNER["polish"]
    direct_legs: StrictBool = _PLANNER["direct_legs"]
    seed: Annotated[StrictInt, Field(ge=0)] = 0

    def params(self) -> PlannerParams:
        """The :class:`PlannerParams` these settings describe (``seed`` excluded)."""
        return PlannerParams(**self.model_dump(exclude={"seed"}))


class MissionEntry(_Entry):
    """``mission:`` how each UAV's mission ends."""

    end: Literal["loiter", "land", "rtl"] = dataclasses.fields(MissionConfig)[0].default


class ScenarioDocument(_Entry, Generic[P]):
    """A whole version-1 scenario file in one frame (``P`` is that frame's point type)."""

    version: StrictInt
    name: Annotated[StrictStr, Field(min_length=1)] | None = None
    frame: Literal["local", "geodetic"] = "local"
    origin: OriginEntry | None = None
    area: AreaEntry[P] | None = None
    vehicle: VehicleEntry = VehicleEntry()
    uavs: Annotated[list[UAVEntry[P]], Field(min_length=1)]
    targets: Annotated[list[TargetEntry[P]], Field(min_length=1)]
    threats: list[ThreatEntry[P]] = []
    planner: PlannerEntry = PlannerEntry()
    mission: MissionEntry = MissionEntry()

    @field_validator("version")
    @classmethod
    def _version_1(cls, v: int) -> int:
        if v != 1:
            raise PydanticCustomError(
                "unsupported_version", "version {version} is not supported", {"version": v}
            )
        return v

    @field_validator("uavs", "targets", "threats", mode="before")
    @classmethod
    def _empty_list(cls, v: Any) -> Any:
        return [] if v is None else v


def document_model(frame: str) -> type[ScenarioDocument[Any]]:
    """The document model for ``frame`` (``"local"`` or ``"geodetic"``)."""
    return ScenarioDocument[GeoPoint] if frame == "geodetic" else ScenarioDocument[LocalXY]
