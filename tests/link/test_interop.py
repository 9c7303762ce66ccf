"""Interop over real UDP on 127.0.0.1: MAVProxy and pymavlink's mavwp against the mock."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
import time

import pytest

from missionplan.link.files import render_download_wpl
from missionplan.link.fixtures import make_mission, write_outdir
from missionplan.link.uploader import read_outdir
from missionplan.link.verify import compare_items
from missionplan.missions.items import MissionItem

MAVPROXY = shutil.which("mavproxy.py")


def wait_for(cond, timeout):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if cond():
            return True
        time.sleep(0.05)
    return False


@pytest.fixture
def built(tmp_path):
    """A one-UAV ArduPilot OUTDIR and its mission as a .waypoints file."""
    mission = make_mission(6, "ardupilot")
    out = write_outdir(tmp_path / "out", [("alpha", 1, "ardupilot", mission, (), ())])
    (mf,) = read_outdir(out)
    wpl = tmp_path / "alpha.waypoints"
    wpl.write_text(render_download_wpl(mf.mission, firmware="ardupilot", mission_type=0))
    return mf, wpl


@pytest.mark.skipif(MAVPROXY is None, reason="mavproxy.py not on PATH")
def test_mavproxy_uploads_waypoints_into_mock(mock_fleet, built, tmp_path):
    """Headless MAVProxy `wp load` into the mock; saved items match <id>.mission.json."""
    mf, wpl = built
    fleet = mock_fleet(1, firmware="ardupilot", save_dir=tmp_path / "save")
    veh = fleet.vehicle(1)
    proc = subprocess.Popen(
        [
            sys.executable,
            MAVPROXY,
            f"--master={fleet.links[0]}",
            "--no-state",
            "--default-modules=wp",
            "--mavversion=2.0",
        ],
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        cwd=tmp_path,
        text=True,
    )
    try:
        # fact sheet §7: the command must wait until MAVProxy has seen the heartbeat
        assert wait_for(lambda: veh.stats["messages"] > 0, 20), "MAVProxy never reached the mock"
        time.sleep(1.5)
        proc.stdin.write(f"wp load {wpl}\n")
        proc.stdin.flush()
        assert wait_for(lambda: veh.uploads_accepted >= 1, 20), "no upload accepted"
        proc.stdin.write("exit\n")
        proc.stdin.flush()
    finally:
        try:
            proc.wait(timeout=5)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
    doc = json.loads((tmp_path / "save" / "sysid-1-mission.json").read_text())
    saved = [MissionItem.from_json(d) for d in doc["items"]]
    assert compare_items(mf.mission, saved, "ardupilot") == []


def test_mavwp_reads_our_waypoints_file(built):
    """pymavlink's MAVWPLoader loads our WPL with the same items (±1 degE7)."""
    from pymavlink import mavwp

    mf, wpl = built
    loader = mavwp.MAVWPLoader()
    assert loader.load(str(wpl)) == len(mf.mission)
    for it in mf.mission[1:]:
        w = loader.wp(it.seq)
        assert (w.command, w.frame) == (it.command, it.frame)
        assert abs(round(w.x * 1e7) - it.x) <= 1 and abs(round(w.y * 1e7) - it.y) <= 1
        assert abs(w.z - it.z) < 1e-4
