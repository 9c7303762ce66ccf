"""Tests of drawing a build folder: its frame, axes reference, durations and note."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from plot_fixtures import hand_plan

from missionplan.errors import ScenarioError
from missionplan.missions.plan import Plan
from missionplan.plotting.from_outdir import (
    CENTRE_REFERENCE,
    ORIGIN_REFERENCE,
    is_outdir,
    plan_from_outdir,
)
from missionplan.scenario.config import Origin
from missionplan.scenario.geodesy import LocalFrame

ORIGIN = Origin(47.3977, 8.5456, 488.0)


def _lonlat(frame: LocalFrame, xy: np.ndarray) -> list[list[float]]:
    lat, lon = frame.to_geodetic(xy[:, 0], xy[:, 1])
    return [[round(float(a), 7), round(float(b), 7)] for a, b in zip(lon, lat, strict=True)]


def _point(frame: LocalFrame, xy: tuple[float, float]) -> dict[str, Any]:
    return {"type": "Point", "coordinates": _lonlat(frame, np.array([xy]))[0]}


def write_folder(folder: Path, plan: Plan, **summary_extra: Any) -> Path:
    """A build folder for ``plan`` in the documented plan.geojson/summary.json layout."""
    frame = LocalFrame(ORIGIN)
    sc = plan.scenario
    feats: list[dict[str, Any]] = []
    for d in sc.threats:
        props = {"kind": "threat", "id": d.id, "weight": d.weight, "radius": d.radius}
        feats.append(
            {"type": "Feature", "geometry": _point(frame, d.position), "properties": props}
        )
    for t in sc.targets:
        props = {"kind": "target", "id": t.id, "service_time": t.service_time}
        feats.append(
            {"type": "Feature", "geometry": _point(frame, t.position), "properties": props}
        )
    for u in sc.uavs:
        geom = _point(frame, u.start)
        feats.append(
            {"type": "Feature", "geometry": geom, "properties": {"kind": "start", "id": u.id}}
        )
    for r in plan.routes:
        line = np.asarray(r.polyline, float)
        geom = (
            {"type": "LineString", "coordinates": _lonlat(frame, line)}
            if len(line) > 1
            else _point(frame, tuple(line[0]))
        )
        props = {"kind": "route", "id": r.uav_id, "targets": list(r.target_ids)}
        feats.append({"type": "Feature", "geometry": geom, "properties": props})
    summary = {
        "scenario": sc.name,
        "method": "two-stage",
        "refine": True,
        "seed": 4,
        "uavs": [
            {"id": r.uav_id, "targets": list(r.target_ids), "duration_s": 1000.0 * (i + 1)}
            for i, r in enumerate(plan.routes)
        ],
        **summary_extra,
    }
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "plan.geojson").write_text(
        json.dumps({"type": "FeatureCollection", "features": feats})
    )
    (folder / "summary.json").write_text(json.dumps(summary))
    return folder


def test_without_origin_axes_count_from_the_plan_centre(tmp_path: Path) -> None:
    """No recorded origin: reference is the plan centre and shapes keep their distances."""
    plan = hand_plan()
    drawn = plan_from_outdir(write_folder(tmp_path / "out", plan))
    assert drawn.reference == CENTRE_REFERENCE
    got = np.array([t.position for t in drawn.plan.scenario.targets])
    want = plan.scenario.target_xy
    # Another tangent point turns north by the meridian convergence (~0.05° here): metres.
    assert np.allclose(got - got[0], want - want[0], atol=10.0)
    assert not np.allclose(got, want, atol=100.0)  # shifted: not the scenario's coordinates


def test_with_origin_coordinates_are_the_scenarios_own(tmp_path: Path) -> None:
    """A recorded origin and area give back the scenario's local metres and area."""
    plan = hand_plan()
    origin = {"lat": ORIGIN.lat, "lon": ORIGIN.lon, "alt": ORIGIN.alt}
    area = {"min": [0.0, 0.0], "max": [10_000.0, 10_000.0]}
    drawn = plan_from_outdir(write_folder(tmp_path / "out", plan, origin=origin, area=area))
    assert drawn.reference == ORIGIN_REFERENCE
    got = np.array([t.position for t in drawn.plan.scenario.targets])
    assert np.allclose(got, plan.scenario.target_xy, atol=0.05)
    assert drawn.plan.scenario.area == plan.scenario.area
    for a, b in zip(drawn.plan.routes, plan.routes, strict=True):
        assert a.target_ids == b.target_ids
        assert a.length == pytest.approx(b.geometric_length(), abs=0.1)


def test_malformed_origin_falls_back_to_the_plan_centre(tmp_path: Path) -> None:
    """An origin without a longitude is ignored rather than drawn wrongly."""
    drawn = plan_from_outdir(write_folder(tmp_path / "out", hand_plan(), origin={"lat": 47.0}))
    assert drawn.reference == CENTRE_REFERENCE


def test_durations_come_from_the_summary_idle_uavs_included(tmp_path: Path) -> None:
    """Each UAV's duration is summary.json's duration_s, also for a UAV with no targets."""
    plan = hand_plan(routes=[[0, 1, 2], []])
    drawn = plan_from_outdir(write_folder(tmp_path / "out", plan))
    assert dict(drawn.durations) == {"u1": 1000.0, "u2": 2000.0}


def test_note_names_only_the_missing_layers_asked_for(tmp_path: Path) -> None:
    """The note mentions the waypoint graph and REG when asked for, nothing otherwise."""
    drawn = plan_from_outdir(write_folder(tmp_path / "out", hand_plan()))
    both = drawn.note(["risk", "graph", "reg", "routes"])
    assert both is not None and "waypoint graph and REG are not stored" in both
    assert "REG" not in (drawn.note(["graph"]) or "x REG")
    assert drawn.note(["threats", "routes"]) is None


def test_missing_geojson_is_a_scenario_error(tmp_path: Path) -> None:
    """A folder with summary.json but no plan.geojson is refused with a clear error."""
    folder = write_folder(tmp_path / "out", hand_plan())
    (folder / "plan.geojson").unlink()
    assert is_outdir(folder)
    with pytest.raises(ScenarioError, match="missing"):
        plan_from_outdir(folder)
