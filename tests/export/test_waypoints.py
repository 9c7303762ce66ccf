"""``.waypoints`` files: WPL 110 format rules, and pymavlink reads back the exact items."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
from export_fixtures import make_file, make_plan
from pymavlink import mavwp

from missionplan.export.mission_json import render_mission_json
from missionplan.export.waypoints import render_waypoints
from missionplan.missions.mission import build_missions


@pytest.mark.parametrize("firmware", ["ardupilot", "px4"])
@pytest.mark.parametrize("end", ["loiter", "land", "rtl"])
def test_format_rules(firmware: str, end: str) -> None:
    """Header, tabs, 12 fields, LF only, no blank/comment lines, no nan, 8-decimal lat/lon."""
    for m in build_missions(make_plan(), make_file(end=end), firmware):  # type: ignore[arg-type]
        text = render_waypoints(m)
        assert "\r" not in text and text.endswith("\n") and not text.endswith("\n\n")
        lines = text.split("\n")[:-1]
        assert lines[0] == "QGC WPL 110"
        for seq, line in enumerate(lines[1:]):
            fields = line.split("\t")
            assert len(fields) == 12 and line.strip() == line and not line.startswith("#")
            assert "nan" not in line.lower()
            assert int(fields[0]) == seq
            assert int(fields[1]) == (1 if seq == 0 else 0)
            assert len(fields[8].split(".")[1]) == 8 and len(fields[9].split(".")[1]) == 8
        home = lines[1].split("\t")
        assert (home[2], home[3], home[11]) == ("0", "16", "1")
        assert float(home[8]) == m.home[0] and float(home[10]) == m.home[2]


@pytest.mark.parametrize("firmware", ["ardupilot", "px4"])
def test_pymavlink_reads_back_the_mission_json_items(firmware: str, tmp_path: Path) -> None:
    """MAVWPLoader loads each file; item by item it equals <id>.mission.json (NaN → 0)."""
    for m in build_missions(make_plan(), make_file(), firmware):  # type: ignore[arg-type]
        path = tmp_path / f"{m.uav_id}.waypoints"
        path.write_text(render_waypoints(m))
        doc = json.loads(render_mission_json(m))
        wp = mavwp.MAVWPLoader()
        n = wp.load(str(path))
        expected = doc["mission"]
        if firmware == "ardupilot" and expected:
            expected = expected[1:]  # the file's line 0 is home, compared below
        assert n == 1 + len(expected)
        home = wp.wp(0)
        assert (home.command, home.frame, home.current) == (16, 0, 1)
        assert round(home.x * 1e7) == round(doc["home"]["lat"] * 1e7)
        assert round(home.y * 1e7) == round(doc["home"]["lon"] * 1e7)
        assert home.z == pytest.approx(doc["home"]["alt"])
        for k, exp in enumerate(expected, start=1):
            got = wp.wp(k)
            assert got.seq == k
            assert (got.frame, got.command, got.autocontinue) == (
                exp["frame"],
                exp["command"],
                exp["autocontinue"],
            )
            for name in ("param1", "param2", "param3", "param4", "z"):
                want = 0.0 if exp[name] is None else exp[name]
                assert getattr(got, name) == pytest.approx(want, abs=1e-6), name
            assert round(got.x * 1e7) == exp["x"] and round(got.y * 1e7) == exp["y"]
            assert not math.isnan(got.param4)


def test_idle_uav_file_holds_only_home() -> None:
    """A UAV with no mission gets the header and the home line only."""
    m = build_missions(make_plan(), make_file())[2]
    assert render_waypoints(m).count("\n") == 2
