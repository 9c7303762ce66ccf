"""Fixtures of the exporter tests: the hand-made scenario file and plan."""

from __future__ import annotations

from collections.abc import Callable

import pytest
from export_fixtures import make_file, make_plan

from missionplan.missions.plan import Plan
from missionplan.scenario.config import ScenarioFile


@pytest.fixture
def scenario_file() -> ScenarioFile:
    """The default hand-made scenario file."""
    return make_file()


@pytest.fixture
def plan() -> Plan:
    """The default hand-made plan."""
    return make_plan()


@pytest.fixture
def file_factory() -> Callable[..., ScenarioFile]:
    """Build variants of the scenario file."""
    return make_file
