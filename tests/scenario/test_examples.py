"""The bundled examples (examples/*.yaml) load and are what their headers promise."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from pyproj import Geod

from missionplan.scenario.load import load_scenario

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


@pytest.mark.parametrize("name", sorted(p.name for p in EXAMPLES.glob("*.yaml")))
def test_every_example_loads(name: str) -> None:
    """Every examples/*.yaml file loads without error or warning."""
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        sf = load_scenario(EXAMPLES / name)
    assert sf.name == Path(name).stem


def test_valley_is_paper_scale() -> None:
    """valley: local, 40 km square, 40 threats (some with 500-1500 m keep-outs), 8 UAVs, 24 targets."""
    sf = load_scenario(EXAMPLES / "valley.yaml")
    sc = sf.scenario
    assert sf.frame == "local"
    assert (len(sc.uavs), len(sc.targets), len(sc.threats)) == (8, 24, 40)
    assert (sc.area.width, sc.area.height) == (40_000.0, 40_000.0)  # type: ignore[union-attr]
    r = sc.threat_radius[sc.threat_radius > 0]
    assert 0 < r.size < 40 and r.min() >= 500 and r.max() <= 1500
    assert len(set(sc.threat_weight)) > 1
    vs = list(sf.vehicles.values())
    assert {v.firmware for v in vs} == {"ardupilot"} and {v.type for v in vs} == {"copter"}
    assert all(60 <= v.altitude <= 120 and 12 <= v.speed <= 20 for v in vs)
    assert sorted(v.sysid for v in vs) == list(range(1, 9))


def test_valley_points_keep_clear_of_threats() -> None:
    """In valley every UAV and target is at least 500 m outside every keep-out circle."""
    sc = load_scenario(EXAMPLES / "valley.yaml").scenario
    pts = np.vstack([sc.uav_xy, sc.target_xy])
    d = np.hypot(*(pts[:, None, :] - sc.threat_xy[None, :, :]).transpose(2, 0, 1))
    assert np.all(d - sc.threat_radius[None, :] >= 500.0)


def test_coast_is_small_geodetic_px4() -> None:
    """coast: geodetic, PX4, 3 UAVs, 6 targets, 5 threats, local points match geodesics."""
    sf = load_scenario(EXAMPLES / "coast.yaml")
    sc = sf.scenario
    assert sf.frame == "geodetic"
    assert (len(sc.uavs), len(sc.targets), len(sc.threats)) == (3, 6, 5)
    assert {v.firmware for v in sf.vehicles.values()} == {"px4"}
    lat, lon = sf.local_frame.to_geodetic(*sc.uavs[1].start)
    la2, lo2 = sf.local_frame.to_geodetic(*sc.targets[3].position)
    _, _, true = Geod(ellps="WGS84").inv(lon, lat, lo2, la2)
    plane = float(np.hypot(*np.subtract(sc.targets[3].position, sc.uavs[1].start)))
    assert plane == pytest.approx(true, rel=1e-3)


@pytest.mark.parametrize("name", ["valley.yaml", "coast.yaml"])
def test_example_plans_every_target_once(name: str) -> None:
    """Each example plans: every target is assigned to exactly one UAV."""
    from missionplan.planner import plan

    sf = load_scenario(EXAMPLES / name)
    result = plan(sf.scenario, sf.params, sf.seed)
    assigned = sorted(t for r in result.routes for t in r.target_ids)
    assert assigned == sorted(t.id for t in sf.scenario.targets)
