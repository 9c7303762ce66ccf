"""Fixtures of the plotting tests."""

from __future__ import annotations

import pytest
from plot_fixtures import hand_plan

from missionplan.missions.plan import Plan


@pytest.fixture
def plan_small() -> Plan:
    """The default hand-made plan."""
    return hand_plan()
