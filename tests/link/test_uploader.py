"""Fleet upload + verify over real UDP on 127.0.0.1 against the mock vehicles."""

from __future__ import annotations

import json

import numpy as np
import pytest

from missionplan.errors import LinkError, ScenarioError
from missionplan.link.faults import FaultConfig
from missionplan.link.fixtures import make_fence, make_mission, make_rally, write_outdir
from missionplan.link.mission_protocol import Timeouts
from missionplan.link.uploader import raise_for_failures, read_outdir, upload_fleet
from missionplan.link.verify import compare_items

FAST = Timeouts(ack=0.2, item=0.03, retries=15)
VEHICLE_TIMEOUTS = Timeouts(ack=0.5, item=0.03, retries=40)
KW = {"timeouts": FAST, "heartbeat_timeout": 5.0, "backoff": 0.05}


def outdir(tmp_path, specs):
    rows = []
    for k, (fw, n, rally) in enumerate(specs):
        rows.append(
            (
                f"uav{k}",
                k + 1,
                fw,
                make_mission(n, fw),
                make_fence(),
                make_rally() if rally else (),
            )
        )
    return read_outdir(write_outdir(tmp_path / "out", rows))


def test_ardupilot_and_px4_missions_and_fences_upload_and_verify(mock_fleet, tmp_path):
    """Both layouts (AP home at seq 0, PX4 none) upload mission+fence(+rally) and verify."""
    files = outdir(tmp_path, [("ardupilot", 8, False), ("px4", 8, True)])
    fleet = mock_fleet(2, firmware=["ardupilot", "px4"])
    res = upload_fleet(files, dict(zip(["uav0", "uav1"], fleet.links, strict=True)), **KW)
    assert [r.ok for r in res] == [True, True] and all(r.verified for r in res)
    assert res[1].counts == {"mission": len(files[1].mission), "fence": 4, "rally": 1}
    for f, sysid in ((files[0], 1), (files[1], 2)):
        v = fleet.vehicle(sysid)
        assert compare_items(f.mission, v.mission, v.firmware) == []
        assert compare_items(f.fence, v.fence, v.firmware) == []
    assert fleet.vehicle(1).mission[0].z == 488.0  # AP seq 0 = vehicle home


def test_layout_converted_when_heartbeat_disagrees(mock_fleet, tmp_path):
    """An ArduPilot build sent to a PX4 vehicle loses its home item and still verifies."""
    files = outdir(tmp_path, [("ardupilot", 5, False)])
    fleet = mock_fleet(1, firmware="px4")
    (r,) = upload_fleet(files, {"uav0": fleet.links[0]}, **KW)
    assert r.ok and r.converted and r.firmware == "px4"
    assert len(fleet.vehicle(1).mission) == len(files[0].mission) - 1
    assert fleet.vehicle(1).mission[0].command == 22


@pytest.mark.parametrize("seed", [1, 2])
@pytest.mark.parametrize(
    "faults",
    [
        FaultConfig(loss=0.2),
        FaultConfig(duplicate=0.2),
        FaultConfig(reorder=0.2, reorder_hold=0.004),
        FaultConfig(loss=0.2, duplicate=0.2, reorder=0.2, reorder_hold=0.004),
    ],
    ids=["loss", "duplicate", "reorder", "all"],
)
def test_faulty_links_end_verified_with_zero_mismatches(mock_fleet, tmp_path, faults, seed):
    """20 % faults in both directions: every UAV ends verified, or the run fails loudly."""
    files = outdir(tmp_path, [("ardupilot", 15, False), ("px4", 15, False)])
    fleet = mock_fleet(
        2,
        firmware=["ardupilot", "px4"],
        faults_in=faults,
        faults_out=faults,
        seed=seed,
        timeouts=VEHICLE_TIMEOUTS,
    )
    res = upload_fleet(files, dict(zip(["uav0", "uav1"], fleet.links, strict=True)), **KW)
    raise_for_failures(res)  # loud: names each failing UAV
    assert all(r.verified for r in res)
    for f, sysid in ((files[0], 1), (files[1], 2)):
        assert compare_items(f.mission, fleet.vehicle(sysid).mission, f.firmware) == []


def test_refusal_is_final_and_names_the_uav(mock_fleet, tmp_path):
    """NO_SPACE is not retried; the failure names the UAV and the MAV_MISSION_RESULT."""
    files = outdir(tmp_path, [("ardupilot", 20, False)])
    fleet = mock_fleet(1, max_items=10)
    (r,) = upload_fleet(files, {"uav0": fleet.links[0]}, **KW)
    assert not r.ok and "NO_SPACE" in r.error and r.attempts == 1 and r.verified is False
    with pytest.raises(LinkError, match="uav0: .*NO_SPACE"):
        raise_for_failures([r])


def test_missing_vehicle_fails_with_no_heartbeat(tmp_path):
    """A UAV whose link has no vehicle fails with a no-heartbeat reason."""
    files = outdir(tmp_path, [("px4", 2, False)])
    (r,) = upload_fleet(files, {"uav0": "udpout:127.0.0.1:9"}, **{**KW, "heartbeat_timeout": 0.5})
    assert not r.ok and "no heartbeat" in r.error


def test_no_verify_and_only(mock_fleet, tmp_path):
    """--no-verify leaves verified None; --only uploads just the chosen UAVs."""
    files = outdir(tmp_path, [("px4", 2, False), ("px4", 2, False)])
    fleet = mock_fleet(2, firmware="px4")
    links = dict(zip(["uav0", "uav1"], fleet.links, strict=True))
    res = upload_fleet(files, links, only=["uav1"], verify=False, **KW)
    assert [(r.uav, r.verified, r.ok) for r in res] == [("uav1", None, True)]
    assert fleet.vehicle(1).mission == () and fleet.vehicle(2).mission
    with pytest.raises(ScenarioError, match="unknown UAV"):
        upload_fleet(files, links, only=["nope"], **KW)


def test_read_outdir_errors(tmp_path):
    """A missing summary or a wrong format is a one-line ScenarioError naming the file."""
    with pytest.raises(ScenarioError, match="summary.json"):
        read_outdir(tmp_path)
    files = outdir(tmp_path, [("px4", 1, False)])
    doc = json.loads(files[0].path.read_text())
    doc["format"] = "other"
    files[0].path.write_text(json.dumps(doc))
    with pytest.raises(ScenarioError, match="uav0.mission.json"):
        read_outdir(tmp_path / "out")


@pytest.mark.parametrize(
    ("change", "code"),
    [
        ({"frame": 1}, "UNSUPPORTED_FRAME"),
        ({"command": 999}, "UNSUPPORTED"),
        ({"param1": float("nan")}, "INVALID_PARAM1"),
    ],
)
def test_bad_item_codes_over_udp_are_final(mock_fleet, tmp_path, change, code):
    """A bad item is refused with its MAV_MISSION_RESULT, not retried, and the mission
    uploaded before it is still on the vehicle and comes back on download."""
    from dataclasses import replace

    from missionplan.link.gcs import GcsLink

    good = read_outdir(
        write_outdir(tmp_path / "g", [("a", 1, "ardupilot", make_mission(4, "ardupilot"), (), ())])
    )
    fleet = mock_fleet(1)
    (r,) = upload_fleet(good, {"a": fleet.links[0]}, **KW)
    assert r.ok and r.verified
    mission = list(make_mission(3, "ardupilot", rng=np.random.default_rng(7)))
    mission[2] = replace(mission[2], **change)
    files = read_outdir(write_outdir(tmp_path / "o", [("a", 1, "ardupilot", mission, (), ())]))
    (r,) = upload_fleet(files, {"a": fleet.links[0]}, **KW)
    assert not r.ok and code in r.error and r.attempts == 1
    assert compare_items(good[0].mission, fleet.vehicle(1).mission, "ardupilot") == []
    with GcsLink(fleet.links[0], 1, timeouts=FAST) as link:
        link.wait_heartbeat(5.0)
        downloaded = link.download(0)
    assert len(downloaded) == len(good[0].mission) != len(mission)
    assert compare_items(good[0].mission, downloaded, "ardupilot") == []


def test_denied_by_busy_vehicle_is_retried_with_backoff(mock_fleet, tmp_path):
    """While another GCS holds an upload, we get DENIED and succeed on a later attempt."""
    import socket

    from missionplan.link.codec import Codec
    from missionplan.link.mission_protocol import MissionCount, Peer

    fleet = mock_fleet(1, timeouts=Timeouts(item=0.05, retries=6))  # foreign upload dies in 0.35 s
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind(("127.0.0.1", 0))
    s.sendto(Codec(254, 190).encode(MissionCount(5, 0), Peer(1, 1)), ("127.0.0.1", fleet.ports[0]))
    s.close()
    files = outdir(tmp_path, [("ardupilot", 3, False)])
    (r,) = upload_fleet(files, {"uav0": fleet.links[0]}, **{**KW, "backoff": 0.2})
    assert r.ok and r.verified and r.attempts >= 5  # 4 transfers + at least one retry
    assert 15 in fleet.vehicle(1).uploads_aborted  # the foreign upload was cancelled


@pytest.mark.parametrize("firmware", ["ardupilot", "px4"])
@pytest.mark.parametrize("built", ["ardupilot", "px4"])
def test_uav_without_targets_clears_and_verifies(mock_fleet, tmp_path, firmware, built):
    """An empty mission uploads as count 0, clears the old one and verifies on both firmwares."""
    fleet = mock_fleet(1, firmware=firmware)
    link = {"uav0": fleet.links[0]}
    first = outdir(tmp_path / "first", [(firmware, 3, False)])
    (r,) = upload_fleet(first, link, **KW)
    assert r.ok and len(fleet.vehicle(1).mission) == len(first[0].mission)
    rows = [("uav0", 1, built, (), make_fence(), ())]
    files = read_outdir(write_outdir(tmp_path / "empty", rows))
    (r,) = upload_fleet(files, link, **KW)
    assert r.ok and r.verified, r.error
    assert r.counts["mission"] == 0
    held = fleet.vehicle(1).mission
    if firmware == "ardupilot":
        assert len(held) == 1 and held[0].seq == 0 and held[0].z == 488.0  # home only
    else:
        assert held == ()


def test_eight_uavs_four_targets_all_verify(mock_fleet, tmp_path):
    """The reviewer's case: 8 ArduPilot UAVs, half of them idle, all end verified."""
    specs = [("ardupilot", 2 if k < 4 else 0, False) for k in range(8)]
    rows = [
        (f"u{k}", k + 1, fw, make_mission(n, fw) if n else (), (), ())
        for k, (fw, n, _) in enumerate(specs)
    ]
    files = read_outdir(write_outdir(tmp_path / "out", rows))
    fleet = mock_fleet(8)
    res = upload_fleet(files, dict(zip([f.uav for f in files], fleet.links, strict=True)), **KW)
    assert [(r.uav, r.verified) for r in res] == [(f"u{k}", True) for k in range(8)]
