"""The mock / upload / download commands, against in-process mock vehicles on 127.0.0.1."""

from __future__ import annotations

import json

from click.testing import CliRunner

from missionplan.cli.main import cli
from missionplan.link.fixtures import make_fence, make_mission, write_outdir


def run(*args):
    return CliRunner().invoke(cli, list(args))


def outdir(tmp_path, fws=("ardupilot", "px4")):
    rows = [
        (f"u{k}", k + 1, fw, make_mission(4, fw), make_fence(), ()) for k, fw in enumerate(fws)
    ]
    return write_outdir(tmp_path / "out", rows)


def test_upload_prints_table_and_verifies(mock_fleet, tmp_path):
    """upload with --link per UAV exits 0 and prints one verified row per UAV."""
    out = outdir(tmp_path)
    fleet = mock_fleet(2, firmware=["ardupilot", "px4"])
    r = run("upload", str(out), "--link", f"u0={fleet.links[0]}", "--link", f"u1={fleet.links[1]}")
    assert r.exit_code == 0, r.output
    lines = r.output.splitlines()
    assert lines[0].split() == ["UAV", "link", "items", "time", "verified"]
    assert [ln.split()[0] for ln in lines[1:]] == ["u0", "u1"]
    assert all(ln.split()[-1] == "yes" for ln in lines[1:])
    assert len(fleet.vehicle(2).fence) == 4


def test_upload_failure_names_each_uav(mock_fleet, tmp_path):
    """A UAV without a vehicle makes upload exit 1 with its id and reason."""
    out = outdir(tmp_path)
    fleet = mock_fleet(1)
    r = run(
        "upload",
        str(out),
        "--link",
        f"u0={fleet.links[0]}",
        "--link",
        "u1=udpout:127.0.0.1:9",
        "--timeout",
        "0.5",
        "--quiet",
    )
    assert r.exit_code == 1
    assert "u1: no heartbeat" in r.output and "u0:" not in r.output


def test_upload_bad_link_option_and_unknown_uav(tmp_path):
    """Malformed --link is a usage error; a --link for an unknown UAV is bad input (2)."""
    out = outdir(tmp_path)
    assert run("upload", str(out), "--link", "nonsense").exit_code == 2
    r = run("upload", str(out), "--link", "zz=udpout:127.0.0.1:9")
    assert r.exit_code == 2 and "zz" in r.output


def test_download_json_and_waypoints(mock_fleet, tmp_path):
    """download writes a mission.json-like file and a WPL 110 file (tabs, 12 fields, no nan)."""
    fleet = mock_fleet(1, firmware="ardupilot")
    out = outdir(tmp_path, ("ardupilot",))
    assert run("upload", str(out), "--link", f"u0={fleet.links[0]}", "-q").exit_code == 0
    j, w = tmp_path / "m.json", tmp_path / "m.waypoints"
    assert (
        run("download", "--link", fleet.links[0], "--sysid", "1", "--out", str(j)).exit_code == 0
    )
    doc = json.loads(j.read_text())
    assert doc["format"] == "missionplan.mission" and len(doc["mission"]) == len(
        fleet.vehicle(1).mission
    )
    r = run("download", "--link", fleet.links[0], "--sysid", "1", "--out", str(w))
    assert r.exit_code == 0
    text = w.read_text()
    lines = text.split("\n")
    assert lines[0] == "QGC WPL 110" and "\r" not in text and "nan" not in text
    assert all(len(ln.split("\t")) == 12 for ln in lines[1:-1])
    p = tmp_path / "f.plan"
    assert (
        run(
            "download",
            "--link",
            fleet.links[0],
            "--sysid",
            "1",
            "--type",
            "fence",
            "--out",
            str(p),
        ).exit_code
        == 0
    )
    plan = json.loads(p.read_text())
    assert (
        plan["geoFence"]["version"] == 2 and len(plan["geoFence"]["polygons"][0]["polygon"]) == 4
    )


def test_mock_command_runs_for_duration_and_saves(tmp_path):
    """mock --port 0 --duration runs, reports its ports and stops by itself."""
    r = run(
        "mock",
        "--vehicles",
        "2",
        "--port",
        "0",
        "--duration",
        "0.3",
        "--firmware",
        "px4",
        "--log",
        str(tmp_path / "log.jsonl"),
    )
    assert r.exit_code == 0, r.output
    assert "2 px4 vehicle(s)" in r.output
    events = [json.loads(x)["event"] for x in (tmp_path / "log.jsonl").read_text().splitlines()]
    assert events.count("start") == 2 and events.count("stop") == 2


def test_mock_rejects_bad_signing_key():
    """A signing key that is not 32 bytes is a usage error."""
    r = run("mock", "--port", "0", "--duration", "0", "--signing-key", "abcd")
    assert r.exit_code == 2 and "32 bytes" in r.output


def test_mock_stops_cleanly_on_sigterm(tmp_path):
    """`missionplan mock` as a process exits 0 on SIGTERM and logs its stop."""
    import signal
    import subprocess
    import sys

    log = tmp_path / "log.jsonl"
    proc = subprocess.Popen(
        [sys.executable, "-m", "missionplan", "mock", "--port", "0", "--log", str(log)],
        stderr=subprocess.PIPE,
        text=True,
    )
    assert "vehicle(s)" in proc.stderr.readline()
    proc.send_signal(signal.SIGTERM)
    assert proc.wait(timeout=10) == 0
    assert json.loads(log.read_text().splitlines()[-1])["event"] == "stop"


def test_live_progress_draws_one_line_per_uav(capsys):
    """On a terminal the progress shows one line per UAV and redraws in place."""
    from missionplan.cli.link import _Live

    live = _Live(["alpha", "bravo"], enabled=True)
    live.update("alpha", "upload mission", 3, 10)
    live._last = 0.0
    live.update("bravo", "download fence", 1, 4)
    err = capsys.readouterr().err
    assert "alpha  upload mission 3/10" in err and "bravo  download fence 1/4" in err
    assert "\x1b[2A" in err  # cursor moved up over the two lines before redrawing
    quiet = _Live(["alpha"], enabled=False)
    quiet.update("alpha", "upload", 1, 2)
    assert capsys.readouterr().err == ""


def test_malformed_conn_is_a_usage_error_listing_the_forms(tmp_path):
    """--link a=bogus:xx (upload) and --link bogus:xx (download) exit 2 naming the CONN forms."""
    out = outdir(tmp_path)
    r = run("upload", str(out), "--link", "u0=bogus:xx")
    assert r.exit_code == 2 and "int()" not in r.output and "invalid literal" not in r.output
    for form in ("udpout:HOST:PORT", "udpin:HOST:PORT", "tcp:HOST:PORT", "serial device"):
        assert form in r.output
    r = run("download", "--link", "udpout:h:xx", "--sysid", "1", "--out", str(tmp_path / "m.json"))
    assert r.exit_code == 2 and "port 'xx'" in r.output


def test_mock_reports_rejected_unsigned_packets_at_exit():
    """A signed mock prints how many unsigned packets it rejected when it stops."""
    import socket
    import threading

    from missionplan.link.codec import Codec, mavlink2
    from missionplan.link.udp import UdpSocket

    probe = UdpSocket()
    port = probe.port
    probe.close()
    hb = Codec(255, 190).encode(mavlink2.MAVLink_heartbeat_message(6, 8, 0, 0, 0, 3))
    stop = threading.Event()

    def spam() -> None:
        s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        while not stop.wait(0.05):
            s.sendto(hb, ("127.0.0.1", port))
        s.close()

    t = threading.Thread(target=spam)
    t.start()
    try:
        r = run("mock", "--port", str(port), "--duration", "0.6", "--signing-key", "ab" * 32)
    finally:
        stop.set()
        t.join()
    assert r.exit_code == 0, r.output
    last = r.output.strip().splitlines()[-1]
    assert "rejected as unsigned or wrongly signed (sysid 1:" in last and "--signing-key" in last
    assert int(last.split("; ")[-1].split()[0]) > 0


def test_px4_plan_download_has_home_fence_and_mission(mock_fleet, tmp_path):
    """A .plan from a PX4 vehicle has its HOME_POSITION as home and the fence it holds."""
    home = (363500000, -1218500000, 12.5)
    fleet = mock_fleet(1, firmware="px4", homes=[home])
    out = outdir(tmp_path, ("px4",))
    assert run("upload", str(out), "--link", f"u0={fleet.links[0]}", "-q").exit_code == 0
    p = tmp_path / "m.plan"
    r = run("download", "--link", fleet.links[0], "--sysid", "1", "--out", str(p))
    assert r.exit_code == 0, r.output
    assert "6 mission, 4 fence, 0 rally item(s)" in r.output  # takeoff, 4 wp, RTL
    plan = json.loads(p.read_text())
    assert plan["mission"]["plannedHomePosition"] == [36.35, -121.85, 12.5]
    assert len(plan["mission"]["items"]) == len(fleet.vehicle(1).mission)
    (poly,) = plan["geoFence"]["polygons"]
    assert len(poly["polygon"]) == 4 and poly["inclusion"] is True
    w = tmp_path / "m.waypoints"
    assert (
        run("download", "--link", fleet.links[0], "--sysid", "1", "--out", str(w)).exit_code == 0
    )
    line0 = w.read_text().split("\n")[1].split("\t")
    assert line0[8:11] == ["36.35000000", "-121.85000000", "12.500000"]


def test_download_refuses_a_bad_extension_before_connecting(tmp_path):
    """An unknown extension is refused at once (exit 2), without waiting for a heartbeat."""
    r = run("download", "--link", "udpout:127.0.0.1:9", "--sysid", "1", "--out", "x.kml")
    assert r.exit_code == 2 and "unknown output extension" in r.output
