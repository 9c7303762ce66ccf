"""Tests of missionplan.scenario.schema: the file format stays in step with the contracts."""

from __future__ import annotations

import dataclasses

import pytest
from pydantic import ValidationError

from missionplan.scenario.config import MissionConfig, VehicleConfig
from missionplan.scenario.params import PlannerParams
from missionplan.scenario.schema import (
    MissionEntry,
    PlannerEntry,
    UAVEntry,
    VehicleEntry,
    document_model,
)


def test_planner_accepts_exactly_the_planner_params_fields_and_seed() -> None:
    """planner: has one key per PlannerParams field plus seed, nothing else."""
    assert set(PlannerEntry.model_fields) == {*PlannerParams.names(), "seed"}


def test_planner_defaults_are_planner_params_defaults() -> None:
    """An empty planner: block gives PlannerParams() and seed 0."""
    entry = PlannerEntry()
    assert entry.params() == PlannerParams() and entry.seed == 0


def test_vehicle_defaults_are_vehicle_config_defaults() -> None:
    """An empty vehicle: block carries VehicleConfig's defaults (all but sysid)."""
    defaults = dataclasses.asdict(VehicleConfig())
    del defaults["sysid"]
    assert VehicleEntry().model_dump() == defaults


def test_uav_overrides_cover_every_vehicle_setting() -> None:
    """Every VehicleConfig field can be set per UAV."""
    names = {f.name for f in dataclasses.fields(VehicleConfig)}
    assert names <= set(UAVEntry.model_fields)


def test_mission_default_is_mission_config_default() -> None:
    """mission: defaults to MissionConfig's end."""
    assert MissionEntry().end == MissionConfig().end


@pytest.mark.parametrize("value", [True, "3", 3.0])
def test_counts_are_strict_integers(value: object) -> None:
    """m must be a real integer: booleans, strings and floats are refused."""
    with pytest.raises(ValidationError):
        PlannerEntry(m=value)  # type: ignore[arg-type]


def test_thresholds_may_be_null() -> None:
    """A θ threshold given as null stays None (derived from the scenario)."""
    assert PlannerEntry(theta_r=None, theta_p=5000).params().theta_r is None


def test_frames_pick_their_point_type() -> None:
    """The geodetic model takes {lat, lon} points; the local one [x, y]."""
    common = {"version": 1, "targets": [{"id": "t", "position": None}]}
    geo = {**common, "uavs": [{"id": "a", "start": {"lat": 1.0, "lon": 2.0}}]}
    geo["targets"] = [{"id": "t", "position": {"lat": 1.5, "lon": 2.5}}]
    loc = {**common, "uavs": [{"id": "a", "start": [1, 2]}]}
    loc["targets"] = [{"id": "t", "position": [3, 4]}]
    assert document_model("geodetic").model_validate(geo).uavs[0].start.lat == 1.0
    assert document_model("local").model_validate(loc).targets[0].position == (3.0, 4.0)
    with pytest.raises(ValidationError):
        document_model("local").model_validate(geo)
