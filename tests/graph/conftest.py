"""Shared scenarios of the graph-stage tests."""

from __future__ import annotations

import pytest

from missionplan.bench.instances import random_instance
from missionplan.graph.build import build_fpg
from missionplan.graph.fpg import FeasiblePathsGraph
from missionplan.scenario.model import Scenario
from missionplan.scenario.params import PlannerParams


@pytest.fixture(scope="module")
def paper() -> Scenario:
    """A paper-style instance: 40 km square, 40 threats, 8 UAVs, 24 targets."""
    return random_instance(1, n_targets=24)


@pytest.fixture(scope="module")
def paper_fpg(paper: Scenario) -> FeasiblePathsGraph:
    """The FPG of ``paper`` with default parameters, built once per module."""
    return build_fpg(paper, PlannerParams())
