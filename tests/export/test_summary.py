"""``summary.json``: per-UAV numbers, overall numbers, and no run-dependent values."""

from __future__ import annotations

import json

import numpy as np
import pytest
from export_fixtures import make_file, make_plan
from pyproj import Geod

from missionplan.export.qgc_plan import plan_document
from missionplan.export.summary import render_summary, summary_document, uav_duration
from missionplan.missions.mission import build_missions

_GEOD = Geod(ellps="WGS84")


def _doc() -> tuple[dict, tuple]:  # type: ignore[type-arg]
    plan, sf = make_plan(), make_file()
    ms = build_missions(plan, sf)
    return summary_document(plan, sf, ms), ms


def test_per_uav_entries() -> None:
    """uavs are in scenario order with ids, sysids, targets, items and durations."""
    doc, ms = _doc()
    assert [u["id"] for u in doc["uavs"]] == ["u1", "u2", "u3"]
    assert [u["sysid"] for u in doc["uavs"]] == [1, 2, 3]
    assert [u["targets"] for u in doc["uavs"]] == [["t1", "t2"], ["t3"], []]
    assert [u["items"] for u in doc["uavs"]] == [len(ms[0].steps) + 1, len(ms[1].steps), 0]
    assert [u["fence_items"] for u in doc["uavs"]] == [1, 1, 1]
    u1, u2, u3 = doc["uavs"]
    assert u1["duration_s"] == pytest.approx(u1["length_m"] / 12.0 + 10.0, abs=1e-3)
    assert u2["duration_s"] == pytest.approx(u2["length_m"] / 18.5 + 30.0, abs=1e-3)
    assert u3["length_m"] == 0.0 and u3["duration_s"] == 0.0
    assert doc["max_length_m"] == max(u["length_m"] for u in doc["uavs"])
    assert doc["mean_length_m"] == pytest.approx(np.mean([u["length_m"] for u in doc["uavs"]]))


def test_run_facts_and_no_timings() -> None:
    """Tool, method, seed, thresholds and refinement are recorded; stage timings are not."""
    doc, _ = _doc()
    assert doc["tool"] == "missionplan" and doc["scenario"] == "unit"
    assert (doc["method"], doc["refine"], doc["seed"]) == ("two-stage", True, 7)
    assert doc["firmware"] == "mixed" and doc["mission_end"] == "loiter"
    assert doc["thresholds"]["relaxations"] == 1 and doc["thresholds"]["theta_p"] == 6000.0
    assert doc["refinement"] == {"accepted": 3, "rejected": 9}
    assert "timings" not in json.dumps(doc)


def test_flown_length_matches_the_plan_coordinates_geodesically() -> None:
    """length_m equals the geodesic length of the .plan's takeoff+waypoint positions ±0.5 %."""
    doc, ms = _doc()
    for u, m in zip(doc["uavs"], ms, strict=True):
        items = plan_document(m)["mission"]["items"]
        pts = np.array([it["params"][4:6] for it in items if it["command"] in (22, 16, 19)])
        if len(pts) < 2:
            assert u["length_m"] == 0.0
            continue
        geo = _GEOD.line_length(pts[:, 1], pts[:, 0])
        assert u["length_m"] == pytest.approx(geo, rel=5e-3)
        assert u["length_m"] > 0


def test_render_is_plain_json_with_trailing_newline() -> None:
    """The file is valid JSON (no NaN tokens) ending with one newline."""
    doc, _ = _doc()
    text = render_summary(doc)
    assert text.endswith("}\n") and json.loads(text) == doc


def test_duration_formula() -> None:
    """Duration is travel time at constant speed plus the loiter times."""
    assert uav_duration(1200.0, 12.0, [10.0, 5.0]) == pytest.approx(115.0)


def test_origin_and_area_are_recorded_for_readers_of_the_folder() -> None:
    """summary.json carries the frame's origin and the planning area in local metres."""
    doc, _ = _doc()
    sf, plan = make_file(), make_plan()
    assert doc["origin"] == {"lat": sf.origin.lat, "lon": sf.origin.lon, "alt": sf.origin.alt}
    a = plan.scenario.area
    assert doc["area"] == {
        "min": [round(a.min_x, 3), round(a.min_y, 3)],
        "max": [round(a.max_x, 3), round(a.max_y, 3)],
    }
    assert doc["polish"] is bool(plan.params.refine and plan.params.polish)
