"""Interop over real UDP on 127.0.0.1: MAVProxy and pymavlink's mavwp against the mock.

The files are the real ``missionplan build`` output of ``examples/coast.yaml`` (ArduPilot).
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest
from click.testing import CliRunner

from missionplan.cli.main import cli
from missionplan.link.uploader import read_outdir
from missionplan.link.verify import compare_items
from missionplan.missions.items import MissionItem

MAVPROXY = shutil.which("mavproxy.py")
EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "coast.yaml"


def wait_for(cond, timeout):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if cond():
            return True
        time.sleep(0.05)
    return False


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """examples/coast.yaml built for ArduPilot; the UAV with the longest mission and its WPL."""
    out = tmp_path_factory.mktemp("interop") / "out"
    r = CliRunner().invoke(
        cli, ["build", str(EXAMPLE), "--out", str(out), "--firmware", "ardupilot", "-q"]
    )
    assert r.exit_code == 0, r.output
    mf = max(read_outdir(out), key=lambda f: len(f.mission))
    assert mf.firmware == "ardupilot" and len(mf.mission) > 5
    return mf, out / f"{mf.uav}.waypoints"


@pytest.mark.skipif(MAVPROXY is None, reason="mavproxy.py not on PATH")
def test_mavproxy_uploads_waypoints_into_mock(mock_fleet, built, tmp_path):
    """Headless MAVProxy `wp load`s a built <id>.waypoints; the mock's saved items match
    <id>.mission.json (±1 degE7 and verify's other tolerances; seq 0 is the vehicle's home)."""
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
    assert len(saved) == len(mf.mission)
    assert compare_items(mf.mission, saved, "ardupilot") == []
    assert [it.command for it in saved[1:]] == [it.command for it in mf.mission[1:]]


def test_mavwp_reads_our_waypoints_file(built):
    """pymavlink's MAVWPLoader loads a built WPL with the mission.json's items (±1 degE7)."""
    from pymavlink import mavwp

    mf, wpl = built
    loader = mavwp.MAVWPLoader()
    assert loader.load(str(wpl)) == len(mf.mission)
    for it in mf.mission[1:]:
        w = loader.wp(it.seq)
        assert (w.command, w.frame) == (it.command, it.frame)
        assert abs(round(w.x * 1e7) - it.x) <= 1 and abs(round(w.y * 1e7) - it.y) <= 1
        assert abs(w.z - it.z) < 1e-4
