"""Mock vehicles over real UDP on 127.0.0.1: heartbeat, capabilities, garbage, signing, save."""

from __future__ import annotations

import json
import socket
import time

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from missionplan.errors import LinkError
from missionplan.link.codec import Codec, mavlink2
from missionplan.link.fixtures import make_fence, make_mission
from missionplan.link.gcs import GcsLink, TransferError
from missionplan.link.item_rules import Result
from missionplan.link.mission_protocol import MissionCount, MissionRequestList, Peer, Timeouts
from missionplan.missions.items import FENCE, MISSION

FAST = Timeouts(ack=0.3, item=0.03, retries=10)
KEY = bytes(range(1, 33))


def raw_link(port):
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind(("127.0.0.1", 0))
    s.settimeout(0.5)
    return s


def exchange(sock, port, codec, msg, want, tries=10):
    """Send ``msg`` until a decoded message of type ``want`` comes back."""
    for _ in range(tries):
        sock.sendto(codec.encode(msg, Peer(1, 1)), ("127.0.0.1", port))
        end = time.monotonic() + 0.3
        while time.monotonic() < end:
            try:
                data, _ = sock.recvfrom(65535)
            except TimeoutError:
                break
            for d in codec.decode(data):
                if isinstance(d.msg, want):
                    return d
    raise AssertionError(f"no {want} answer")


def test_heartbeat_identifies_firmware_and_reaches_gcs(mock_fleet):
    """Each vehicle heartbeats with its autopilot id (3 ArduPilot, 12 PX4) and sysid."""
    fleet = mock_fleet(2, firmware=["ardupilot", "px4"])
    for sysid, fw in ((1, "ardupilot"), (2, "px4")):
        with GcsLink(fleet.links[sysid - 1], sysid) as link:
            assert link.wait_heartbeat(5) == fw
            assert link.vehicle == Peer(sysid, 1)


def test_autopilot_version_capabilities_and_command_ack(mock_fleet):
    """REQUEST_MESSAGE(AUTOPILOT_VERSION) gets the mission capability bits and a COMMAND_ACK."""
    fleet = mock_fleet(1)
    sock, codec = raw_link(fleet.ports[0]), Codec(255, 190)
    req = mavlink2.MAVLink_command_long_message(1, 1, 512, 0, 148, 0, 0, 0, 0, 0, 0)
    d = exchange(sock, fleet.ports[0], codec, req, mavlink2.MAVLink_autopilot_version_message)
    caps = d.msg.capabilities
    for bit in (4, 8192, 16384, 32768):
        assert caps & bit
    ack = exchange(sock, fleet.ports[0], codec, req, mavlink2.MAVLink_command_ack_message)
    assert ack.msg.command == 512 and ack.msg.result == 0
    sock.close()


def test_garbage_datagrams_leave_mock_serving(mock_fleet):
    """After random datagrams (hypothesis) the vehicle still answers REQUEST_LIST with COUNT."""
    fleet = mock_fleet(1)
    port = fleet.ports[0]
    sock, codec = raw_link(port), Codec(255, 190)

    @settings(max_examples=60, deadline=None)
    @given(garbage=st.lists(st.binary(min_size=1, max_size=280), min_size=1, max_size=5))
    def check(garbage):
        for g in garbage:
            sock.sendto(g, ("127.0.0.1", port))
        d = exchange(sock, port, codec, MissionRequestList(MISSION), MissionCount)
        assert d.msg.mission_type == MISSION

    check()
    sock.close()
    assert fleet.error is None and fleet.vehicle(1).stats["bad_data"] > 0


def test_signing_right_key_accepted_missing_key_refused(mock_fleet):
    """A signed fleet takes an upload from a GCS with the key and ignores one without."""
    fleet = mock_fleet(1, signing_key=KEY, timeouts=Timeouts(item=0.03, retries=10))
    items = make_mission(3, "ardupilot")
    with GcsLink(fleet.links[0], 1, signing_key=KEY, timeouts=FAST) as link:
        link.wait_heartbeat(5)
        assert link.upload(items, MISSION) == len(items)
    with GcsLink(fleet.links[0], 1) as link, pytest.raises(LinkError, match="no heartbeat"):
        # unsigned packets are dropped, so the vehicle never learns this GCS's address
        link.wait_heartbeat(1.2)
    assert fleet.vehicle(1).stats["unsigned_rejected"] > 0
    assert len(fleet.vehicle(1).mission) == len(items)


def test_save_dir_and_event_log(mock_fleet, tmp_path):
    """Accepted uploads are saved as sysid-<i>-<type>.json and logged as JSON lines."""
    fleet = mock_fleet(
        1, firmware="px4", save_dir=tmp_path / "save", log_path=tmp_path / "log.jsonl"
    )
    items, fence = make_mission(4, "px4"), make_fence()
    with GcsLink(fleet.links[0], 1, timeouts=FAST) as link:
        link.wait_heartbeat(5)
        link.upload(items, MISSION)
        link.upload(fence, FENCE)
    doc = json.loads((tmp_path / "save" / "sysid-1-mission.json").read_text())
    assert doc["mission_type"] == "mission" and len(doc["items"]) == len(items)
    assert doc["items"][1]["x"] == items[1].x and doc["items"][1]["param4"] is None
    assert (tmp_path / "save" / "sysid-1-fence.json").exists()
    assert not list((tmp_path / "save").glob("*.tmp*"))
    fleet.stop()
    events = [json.loads(line) for line in (tmp_path / "log.jsonl").read_text().splitlines()]
    stored = [e for e in events if e["event"] == "stored"]
    assert [e["type"] for e in stored] == ["mission", "fence"]


def test_max_items_gives_no_space(mock_fleet):
    """A mission longer than --max-items is refused with NO_SPACE over UDP."""
    fleet = mock_fleet(1, max_items=5)
    with GcsLink(fleet.links[0], 1, timeouts=FAST) as link:
        link.wait_heartbeat(5)
        with pytest.raises(TransferError) as exc:
            link.upload(make_mission(10, "ardupilot"), MISSION)
    assert exc.value.result == Result.NO_SPACE


@pytest.mark.parametrize("mock_fleet", [{"n": 1, "firmware": "px4"}], indirect=True)
def test_indirect_parametrization_gives_the_fleet(mock_fleet):
    """With indirect parametrization the fixture is the running fleet itself."""
    assert mock_fleet.vehicle(1).firmware == "px4" and len(mock_fleet.links) == 1


def test_gcs_udpin_picks_the_autopilot_heartbeat():
    """Over udpin, a camera heartbeat (autopilot INVALID) is skipped for the autopilot's."""
    from missionplan.link.udp import UdpSocket

    probe = UdpSocket()
    port = probe.port
    probe.close()
    with GcsLink(f"udpin:127.0.0.1:{port}", 1) as link:
        cam, fc = Codec(1, 100), Codec(1, 1)
        s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        s.sendto(
            cam.encode(mavlink2.MAVLink_heartbeat_message(30, 8, 0, 0, 4, 3)), ("127.0.0.1", port)
        )
        s.sendto(
            fc.encode(mavlink2.MAVLink_heartbeat_message(2, 12, 0, 0, 4, 3)), ("127.0.0.1", port)
        )
        assert link.wait_heartbeat(3) == "px4"
        assert link.vehicle == Peer(1, 1)
        s.close()


def test_signing_mismatch_says_check_the_signing_key(mock_fleet, tmp_path):
    """Wrong or missing key: the no-heartbeat error points at --signing-key; the mock logs it."""
    log = tmp_path / "log.jsonl"
    fleet = mock_fleet(1, signing_key=KEY, log_path=log)
    other = bytes(range(2, 34))
    wrong = pytest.raises(LinkError, match=r"no heartbeat.*is the --signing-key right")
    with GcsLink(fleet.links[0], 1, signing_key=other) as link, wrong:
        link.wait_heartbeat(1.2)
    missing = pytest.raises(LinkError, match=r"nothing was received.*--signing-key")
    with GcsLink(fleet.links[0], 1) as link, missing:
        link.wait_heartbeat(1.2)
    rejected = fleet.vehicle(1).stats["unsigned_rejected"]
    assert rejected >= 2
    fleet.stop()
    events = [json.loads(line) for line in log.read_text().splitlines()]
    assert len([e for e in events if e["event"] == "signing_rejected"]) == 2  # one per GCS
    assert events[-1]["event"] == "stop" and events[-1]["unsigned_rejected"] == rejected


def _udpin_gcs_port():
    from missionplan.link.udp import UdpSocket

    probe = UdpSocket()
    port = probe.port
    probe.close()
    return port


@pytest.mark.parametrize(
    ("gcs_key", "vehicle_key", "sysid", "hint"),
    [
        (KEY, None, 1, "1 packet(s) were rejected as unsigned"),
        (KEY, bytes(range(2, 34)), 1, "rejected as unsigned or signed with another key"),
        (None, None, 2, "heard sysid 2 instead"),
    ],
)
def test_rejected_traffic_is_named_in_the_heartbeat_error(gcs_key, vehicle_key, sysid, hint):
    """Heartbeats the GCS rejected (signing) or from another sysid are named in the error."""
    port = _udpin_gcs_port()
    with GcsLink(f"udpin:127.0.0.1:{port}", 1, signing_key=gcs_key) as link:
        veh = Codec(sysid, 1, signing_key=vehicle_key)
        s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        s.sendto(
            veh.encode(mavlink2.MAVLink_heartbeat_message(2, 3, 0, 0, 4, 3)), ("127.0.0.1", port)
        )
        s.close()
        with pytest.raises(LinkError, match="no heartbeat") as info:
            link.wait_heartbeat(0.6)
    assert hint in str(info.value)


def test_codec_counts_signed_messages_it_cannot_check():
    """Without a key, signed messages are accepted but counted, so the GCS can hint at signing."""
    signed = Codec(1, 1, signing_key=KEY).encode(
        mavlink2.MAVLink_heartbeat_message(2, 3, 0, 0, 4, 3)
    )
    plain = Codec(1, 1).encode(mavlink2.MAVLink_heartbeat_message(2, 3, 0, 0, 4, 3))
    rx = Codec(255, 190)
    assert len(rx.decode(signed)) == 1 and len(rx.decode(plain)) == 1
    assert rx.stats.signed == 1 and rx.stats.messages == 2


@pytest.mark.parametrize("firmware", ["ardupilot", "px4"])
def test_request_home_returns_the_mock_home(mock_fleet, firmware):
    """MAV_CMD_REQUEST_MESSAGE(242) is answered with HOME_POSITION carrying the mock's home."""
    home = (363500000, -1218500000, 12.5)
    fleet = mock_fleet(1, firmware=firmware, homes=[home])
    with GcsLink(fleet.links[0], 1, timeouts=FAST) as link:
        link.wait_heartbeat(5)
        assert link.request_home() == home


def test_request_home_is_none_when_the_vehicle_stays_silent():
    """A vehicle that never answers the request gives None after the timeout, no error."""
    port = _udpin_gcs_port()
    with GcsLink(f"udpin:127.0.0.1:{port}", 1) as link:
        s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        hb = Codec(1, 1).encode(mavlink2.MAVLink_heartbeat_message(2, 12, 0, 0, 4, 3))
        s.sendto(hb, ("127.0.0.1", port))
        assert link.wait_heartbeat(3) == "px4"
        assert link.request_home(timeout=0.3) is None
        s.close()
