"""Tests of missionplan.graph.diagnose: PlanningError entries and fixes, thin and idle warnings."""

from __future__ import annotations

import dataclasses
import re
import warnings

import numpy as np
import pytest

from missionplan.errors import PlanningError, ThresholdRelaxedWarning, UAVIdleWarning
from missionplan.graph.build import build_fpg
from missionplan.planner import plan
from missionplan.scenario.model import UAV, Area, Scenario, Target, Threat
from missionplan.scenario.params import PlannerParams

from .scenarios import ring, small_scenario


def test_walled_in_target_raises_naming_it_and_the_threats() -> None:
    """A target enclosed by keep-out circles is a PlanningError naming its entry, the wall and a fix."""
    wall = ring((500.0, 800.0), 150.0, 16, 45.0, "w")
    with pytest.raises(PlanningError) as info:
        build_fpg(small_scenario((*wall, Threat("d", (300.0, 300.0)))), PlannerParams())
    err = info.value
    assert err.entry == "targets[0] (id t1)"
    assert err.problem.startswith(
        "cannot be reached from any UAV: cut off by the keep-out circles of threats w0, w1"
    )
    assert err.fix == "reduce those radii, or move the target"
    assert str(err).startswith("targets[0] (id t1): cannot be reached from any UAV: ")
    assert "\n" not in str(err)


def test_target_inside_keepout_raises_naming_both() -> None:
    """A target inside a keep-out circle is reported by entry, with the threat and a fix."""
    with pytest.raises(PlanningError) as info:
        build_fpg(small_scenario((Threat("big", (890.0, 880.0), radius=50.0),)), PlannerParams())
    assert info.value.entry == "targets[1] (id t2)"
    assert "lies inside the keep-out circle of threat big (threats[0])" in info.value.problem
    assert "reduce threat big's radius" in (info.value.fix or "")


def test_uav_inside_keepout_raises_naming_both() -> None:
    """A UAV start inside a keep-out circle is reported by entry, with the threat's id."""
    with pytest.raises(PlanningError) as info:
        build_fpg(small_scenario((Threat("z", (10.0, 10.0), radius=50.0),)), PlannerParams())
    assert info.value.entry == "uavs[0] (id u1)"
    assert "starts inside the keep-out circle of threat z" in info.value.problem
    assert (info.value.fix or "").startswith("move the start at least 35.9 m further out")


def test_fixed_low_theta_r_unreachable_target_names_risk_and_fix() -> None:
    """With a fixed, tiny θ_r the error says the risk threshold is fixed and how far to raise it."""
    sc = small_scenario((Threat("d1", (500.0, 400.0)), Threat("d2", (200.0, 300.0))))
    with pytest.raises(PlanningError) as info:
        build_fpg(sc, PlannerParams(theta_r=1e-20))
    err = info.value
    assert err.entry is not None and err.entry.startswith("targets[")
    assert "risk above θ_r = 1e-20 (fixed)" in err.problem
    assert "more target(s) cannot be reached either" in err.problem
    assert re.search(r"raise planner\.theta_r to at least \d", err.fix or ""), err.fix


def test_walled_in_uav_warns_naming_it_and_the_threats() -> None:
    """A UAV walled in by keep-out circles gets an idle warning (not silence, not an error)."""
    base = small_scenario((Threat("d", (300.0, 300.0)),))
    sc = dataclasses.replace(
        base,
        uavs=(*base.uavs, UAV("u3", (500.0, 350.0))),
        threats=(*base.threats, *ring((500.0, 350.0), 120.0, 16, 40.0, "w")),
    )
    with pytest.warns(UAVIdleWarning) as record:
        f = build_fpg(sc, PlannerParams())
    msgs = [str(w.message) for w in record if issubclass(w.category, UAVIdleWarning)]
    assert len(msgs) == 1
    assert msgs[0].startswith("uavs[2] (id u3): reaches no target, so its mission will be empty: ")
    assert "keep-out circles of threats w" in msgs[0] and "move its start" in msgs[0]
    assert not np.isfinite(f.leg_cost[2, 3:]).any()


def test_uav_beyond_fixed_theta_d_warns_without_threats() -> None:
    """Without threats, a UAV farther than a fixed θ_d from every target warns, naming θ_d."""
    base = small_scenario(())
    sc = dataclasses.replace(base, uavs=(UAV("near", (500.0, 700.0)), UAV("far", (0.0, 0.0))))
    with pytest.warns(
        UAVIdleWarning, match=r"uavs\[1\] \(id far\).*608 m away, beyond θ_d = 300 m"
    ):
        build_fpg(sc, PlannerParams(theta_d=300.0, phi=1))


def test_fewer_targets_than_uavs_does_not_warn() -> None:
    """A UAV left without a target because targets are few is normal: no idle warning."""
    sc = Scenario(
        uavs=tuple(UAV(f"u{i}", (100.0 * i, 0.0)) for i in range(4)),
        targets=(Target("t1", (150.0, 600.0)),),
        threats=(Threat("d", (300.0, 300.0)),),
        area=Area(-100.0, -100.0, 1100.0, 1100.0),
    )
    with warnings.catch_warnings():
        warnings.simplefilter("error", UAVIdleWarning)
        result = plan(sc, PlannerParams(), 0)
    assert sum(1 for r in result.routes if r.target_ids) == 1


def test_thin_target_warns_and_keeps_theta_r() -> None:
    """Targets short of φ only because θ_d/θ_t are fixed warn, and θ_r is not raised."""
    sc = small_scenario((Threat("d", (500.0, 400.0)),))
    base = build_fpg(sc, PlannerParams(theta_d=1000.0, theta_t=10.0, phi=1))
    with pytest.warns(ThresholdRelaxedWarning, match="fewer than φ = 3 FPG edges.*t1"):
        f = build_fpg(sc, PlannerParams(theta_d=1000.0, theta_t=10.0))
    assert f.thresholds.theta_r == base.thresholds.theta_r
    assert np.isfinite(f.leg_cost[:2, 2:]).any(axis=0).all()
