"""Tests of missionplan.graph.diagnose (PlanningError messages and the thin-FPG warning)."""

from __future__ import annotations

import numpy as np
import pytest

from missionplan.errors import PlanningError, ThresholdRelaxedWarning
from missionplan.graph.build import build_fpg
from missionplan.scenario.model import Threat
from missionplan.scenario.params import PlannerParams

from .scenarios import ring, small_scenario


def test_walled_in_target_raises_naming_it_and_the_threats() -> None:
    """A target enclosed by keep-out circles is a PlanningError naming it and the wall."""
    wall = ring((500.0, 800.0), 150.0, 16, 45.0, "w")
    with pytest.raises(
        PlanningError,
        match=r"target t1: cut off from every UAV by keep-out circles of threats w\d",
    ):
        build_fpg(small_scenario((*wall, Threat("d", (300.0, 300.0)))), PlannerParams())


def test_target_inside_keepout_raises_naming_both() -> None:
    """A target inside a keep-out circle is reported with the threat's id."""
    with pytest.raises(PlanningError, match="target t2 .* threat big"):
        build_fpg(small_scenario((Threat("big", (890.0, 880.0), radius=50.0),)), PlannerParams())


def test_uav_inside_keepout_raises_naming_both() -> None:
    """A UAV start inside a keep-out circle is reported with the threat's id."""
    with pytest.raises(PlanningError, match="UAV u1 starts inside .* threat z"):
        build_fpg(small_scenario((Threat("z", (10.0, 10.0), radius=50.0),)), PlannerParams())


def test_fixed_low_theta_r_unreachable_target_names_risk() -> None:
    """With a fixed, tiny θ_r the error says the risk threshold is fixed."""
    sc = small_scenario((Threat("d1", (500.0, 400.0)), Threat("d2", (200.0, 300.0))))
    with pytest.raises(PlanningError, match=r"risk above θ_r = 1e-20 \(fixed\)"):
        build_fpg(sc, PlannerParams(theta_r=1e-20))


def test_thin_target_warns_and_keeps_theta_r() -> None:
    """Targets short of φ only because θ_d/θ_t are fixed warn, and θ_r is not raised."""
    sc = small_scenario((Threat("d", (500.0, 400.0)),))
    base = build_fpg(sc, PlannerParams(theta_d=1000.0, theta_t=10.0, phi=1))
    with pytest.warns(ThresholdRelaxedWarning, match="fewer than φ = 3 FPG edges.*t1"):
        f = build_fpg(sc, PlannerParams(theta_d=1000.0, theta_t=10.0))
    assert f.thresholds.theta_r == base.thresholds.theta_r
    assert np.isfinite(f.leg_cost[:2, 2:]).any(axis=0).all()
