"""The sans-I/O mission protocol, driven in memory through LinkPair (no sockets)."""

from __future__ import annotations

import math
from dataclasses import replace

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from missionplan.errors import LocalProtocolError, RemoteProtocolError
from missionplan.link.faults import FaultConfig
from missionplan.link.fixtures import make_fence, make_mission
from missionplan.link.item_rules import Result
from missionplan.link.linkpair import GCS_PEER, VEHICLE_PEER, LinkPair
from missionplan.link.mission_protocol import (
    MESSAGE_TYPES,
    TRANSITIONS,
    DownloadComplete,
    DownloaderState,
    DownloadFailed,
    MissionAck,
    MissionClearAll,
    MissionCount,
    MissionDownloader,
    MissionItemMsg,
    MissionRequest,
    MissionRequestList,
    MissionServer,
    MissionSetCurrent,
    MissionStored,
    MissionUploader,
    Peer,
    ServerState,
    Timeouts,
    UploadAborted,
    UploadComplete,
    UploaderState,
    UploadFailed,
)
from missionplan.link.verify import compare_items
from missionplan.missions.items import FENCE, MISSION

FAST = Timeouts(ack=0.3, item=0.05, retries=5)
PATIENT = Timeouts(ack=0.3, item=0.05, retries=20)
MACHINES = {"server": ServerState, "uploader": UploaderState, "downloader": DownloaderState}
END = (UploadComplete, UploadFailed)
DEND = (DownloadComplete, DownloadFailed)


def upload(server, items, **kw):
    pair = LinkPair(MissionUploader(VEHICLE_PEER, kw.pop("timeouts", FAST)), server, **kw)
    pair.gcs.start_upload(items, 0.0)
    return pair.run(END), pair


def download(server, mission_type=MISSION, **kw):
    pair = LinkPair(MissionDownloader(VEHICLE_PEER, kw.pop("timeouts", FAST)), server, **kw)
    pair.gcs.start_download(mission_type, 0.0)
    return pair.run(DEND), pair


def test_transition_tables_are_complete():
    """Every (state, message type) pair of every machine has a handler that exists."""
    classes = {
        "server": MissionServer,
        "uploader": MissionUploader,
        "downloader": MissionDownloader,
    }
    for name, states in MACHINES.items():
        table = TRANSITIONS[name]
        assert set(table) == {(s, t) for s in states for t in MESSAGE_TYPES}
        for handler in table.values():
            assert callable(getattr(classes[name], handler))


@pytest.mark.parametrize("firmware", ["ardupilot", "px4"])
def test_upload_then_download_round_trip(firmware):
    """An upload is stored and a download returns it within the verifier's tolerances."""
    items = make_mission(6, firmware)
    server = MissionServer(firmware, home=(473977420, 85455940, 490.0))
    ev, _ = upload(server, items)
    assert ev == UploadComplete(MISSION, len(items))
    got, _ = download(server)
    assert isinstance(got, DownloadComplete)
    assert compare_items(items, got.items, firmware) == []


def test_ardupilot_download_returns_current_home_at_seq0():
    """ArduPilot's seq 0 on download is the vehicle's home, not the uploaded placeholder."""
    server = MissionServer("ardupilot", home=(10, 20, 30.0))
    upload(server, make_mission(2, "ardupilot"))
    got, _ = download(server)
    assert (got.items[0].x, got.items[0].y, got.items[0].z) == (10, 20, 30.0)
    assert got.items[0].command == 16


def test_ardupilot_requests_with_float_request_and_px4_with_int():
    """ArduPilot asks with MISSION_REQUEST (§3.8), PX4 with MISSION_REQUEST_INT."""
    for fw, int_ in (("ardupilot", False), ("px4", True)):
        _, pair = upload(MissionServer(fw), make_mission(2, fw))
        reqs = [m for _, d, m in pair.trace if d == "down" and isinstance(m, MissionRequest)]
        assert reqs and all(r.int_ is int_ for r in reqs)


@pytest.mark.parametrize("seed", range(4))
@pytest.mark.parametrize(
    "faults",
    [
        FaultConfig(loss=0.2, delay=0.001),
        FaultConfig(duplicate=0.2, delay=0.001),
        FaultConfig(reorder=0.2, delay=0.001),
        FaultConfig(loss=0.2, duplicate=0.2, reorder=0.2, delay=0.001),
    ],
)
@pytest.mark.parametrize("firmware", ["ardupilot", "px4"])
def test_faulty_link_ends_verified_or_fails_loudly(firmware, faults, seed):
    """Under seeded loss/dup/reorder both ways, the vehicle ends with exactly the items."""
    items = make_mission(30, firmware)
    server = MissionServer(firmware, timeouts=PATIENT)
    ev, _ = upload(server, items, up=faults, down=faults, seed=seed, timeouts=PATIENT)
    assert isinstance(ev, END)
    if isinstance(ev, UploadFailed):  # loud, and the old (empty) mission is intact
        assert len(server.items(MISSION)) <= 1
        pytest.fail(f"upload failed loudly: {ev.reason}")
    got, _ = download(server, up=faults, down=faults, seed=seed + 100, timeouts=PATIENT)
    assert isinstance(got, DownloadComplete)
    assert compare_items(items, got.items, firmware) == []


def test_no_space_over_max_items_keeps_old_mission():
    """A count above max_items is answered NO_SPACE and the stored mission survives."""
    server = MissionServer("px4", max_items=10)
    old = make_mission(3, "px4")
    upload(server, old)
    ev, _ = upload(server, make_mission(20, "px4"))
    assert isinstance(ev, UploadFailed) and ev.result == Result.NO_SPACE
    assert isinstance(ev.error, RemoteProtocolError)
    assert [i.x for i in server.items()] == [i.x for i in old]


@pytest.mark.parametrize(
    ("firmware", "change", "result"),
    [
        ("ardupilot", {"frame": 1}, Result.UNSUPPORTED_FRAME),
        ("px4", {"frame": 10}, Result.UNSUPPORTED_FRAME),
        ("ardupilot", {"command": 999}, Result.UNSUPPORTED),
        ("px4", {"command": 999}, Result.UNSUPPORTED),
        ("ardupilot", {"command": 0}, Result.INVALID),
        ("ardupilot", {"param1": math.nan}, Result.INVALID_PARAM1),
        ("ardupilot", {"param3": math.nan}, Result.INVALID_PARAM3),
        ("px4", {"param2": math.inf}, Result.INVALID_PARAM2),
        ("ardupilot", {"x": 950_000_000}, Result.INVALID_PARAM5_X),
        ("ardupilot", {"z": math.nan}, Result.INVALID_PARAM7),
    ],
)
def test_bad_item_is_refused_with_its_code_and_old_mission_survives(firmware, change, result):
    """A bad waypoint gets the firmware's MAV_MISSION_RESULT; the old mission stays."""
    server = MissionServer(firmware)
    old = make_mission(2, firmware)
    upload(server, old)
    before = server.items()
    items = list(make_mission(4, firmware))
    k = 2  # a NAV_WAYPOINT on both layouts
    items[k] = replace(items[k], **change)
    ev, pair = upload(server, items)
    assert isinstance(ev, UploadFailed) and ev.result == result
    assert server.items() == before
    assert any(isinstance(e, UploadAborted) and e.result == result for e in pair.server_events)


def test_px4_accepts_nan_param1_but_ardupilot_does_not():
    """NaN in a WP16 param1 is fine on PX4 and INVALID_PARAM1 on ArduPilot (§4.3)."""
    for fw, ok in (("px4", True), ("ardupilot", False)):
        items = list(make_mission(2, fw))
        items[2] = replace(items[2], param1=math.nan)
        ev, _ = upload(MissionServer(fw), items)
        assert isinstance(ev, UploadComplete) is ok


def test_fence_over_mavlink1_is_unsupported():
    """A fence MISSION_COUNT from a MAVLink 1 peer gets UNSUPPORTED (§3.2)."""
    server = MissionServer("ardupilot")
    server.receive(MissionCount(4, FENCE), Peer(255, 190, mavlink=1), 0.0)
    out = server.pop_outgoing()
    assert [o.msg for o in out] == [MissionAck(Result.UNSUPPORTED, FENCE)]
    assert server.state is ServerState.IDLE


def test_ardupilot_wrong_seq_gets_invalid_sequence_and_keeps_waiting():
    """ArduPilot answers an unexpected seq with INVALID_SEQUENCE and stays receiving."""
    server = MissionServer("ardupilot")
    items = make_mission(2, "ardupilot")
    server.receive(MissionCount(len(items), MISSION), GCS_PEER, 0.0)
    server.pop_outgoing()
    server.receive(MissionItemMsg(items[2]), GCS_PEER, 0.01)
    assert [o.msg for o in server.pop_outgoing()] == [MissionAck(Result.INVALID_SEQUENCE, MISSION)]
    assert server.state is ServerState.RECEIVING


def test_px4_wrong_seq_is_ignored_silently():
    """PX4 drops an out-of-order item without answering."""
    server = MissionServer("px4")
    items = make_mission(2, "px4")
    server.receive(MissionCount(len(items), MISSION), GCS_PEER, 0.0)
    server.pop_outgoing()
    server.receive(MissionItemMsg(items[1]), GCS_PEER, 0.01)
    assert server.pop_outgoing() == []


def test_uploader_treats_invalid_sequence_as_non_fatal():
    """An INVALID_SEQUENCE ack does not end the GCS upload (gotcha 17)."""
    up = MissionUploader(VEHICLE_PEER, FAST)
    up.start_upload(make_mission(2, "ardupilot"), 0.0)
    up.receive(MissionRequest(0, MISSION, False), VEHICLE_PEER, 0.01)
    up.receive(MissionAck(Result.INVALID_SEQUENCE, MISSION), VEHICLE_PEER, 0.02)
    assert up.state is UploaderState.SENDING and up.pop_events() == []


def test_second_uploader_is_denied_and_first_completes():
    """A COUNT from another GCS during an upload is DENIED; the first upload finishes."""
    server = MissionServer("ardupilot")
    items = make_mission(3, "ardupilot")
    other = Peer(254, 190)
    server.receive(MissionCount(len(items), MISSION), GCS_PEER, 0.0)
    server.receive(MissionCount(2, MISSION), other, 0.001)
    out = server.pop_outgoing()
    assert out[-1].msg == MissionAck(Result.DENIED, MISSION) and out[-1].peer == other
    for it in items:
        server.receive(MissionItemMsg(it), GCS_PEER, 0.002)
    assert any(isinstance(e, MissionStored) for e in server.pop_events())
    assert len(server.items()) == len(items)


def test_silent_gcs_gets_operation_cancelled_and_old_mission_survives():
    """The vehicle re-requests, then cancels with OPERATION_CANCELLED, keeping the old list."""
    server = MissionServer("px4", timeouts=FAST)
    old = make_mission(1, "px4")
    upload(server, old)
    server.receive(MissionCount(5, MISSION), GCS_PEER, 10.0)
    t = 10.0
    while server.deadline() is not None:
        t = server.deadline()
        server.on_timer(t)
    msgs = [o.msg for o in server.pop_outgoing()]
    assert sum(isinstance(m, MissionRequest) for m in msgs) == 1 + FAST.retries
    assert msgs[-1] == MissionAck(Result.OPERATION_CANCELLED, MISSION)
    assert len(server.items()) == len(old) and server.state is ServerState.IDLE


def test_uploader_times_out_against_silent_vehicle():
    """With no vehicle answering, the uploader resends COUNT then fails with a reason."""
    up = MissionUploader(VEHICLE_PEER, FAST)
    up.start_upload(make_mission(1, "px4"), 0.0)
    while up.deadline() is not None:
        up.on_timer(up.deadline())
    msgs = [o.msg for o in up.pop_outgoing()]
    assert sum(isinstance(m, MissionCount) for m in msgs) == 1 + FAST.retries
    (ev,) = up.pop_events()
    assert isinstance(ev, UploadFailed) and "no request for item 0" in ev.reason
    assert up.state is UploaderState.FAILED


def test_lost_final_ack_is_recovered_by_resending_last_item():
    """Losing exactly the first final ACCEPTED costs one timeout, not a re-upload."""
    lost = []

    def drop(direction, msg):
        if direction == "down" and msg == MissionAck(Result.ACCEPTED, MISSION) and not lost:
            lost.append(msg)
            return True
        return False

    items = make_mission(3, "px4")
    ev, pair = upload(MissionServer("px4"), items, drop=drop)
    assert lost and ev == UploadComplete(MISSION, len(items))
    counts = [m for _, d, m in pair.trace if d == "up" and isinstance(m, MissionCount)]
    assert len(counts) == 1


def test_stale_accepted_before_last_item_is_ignored():
    """An ACCEPTED arriving before the last item was sent does not complete the upload."""
    up = MissionUploader(VEHICLE_PEER, FAST)
    up.start_upload(make_mission(3, "px4"), 0.0)
    up.receive(MissionRequest(0), VEHICLE_PEER, 0.01)
    up.receive(MissionAck(Result.ACCEPTED, MISSION), VEHICLE_PEER, 0.02)
    assert up.state is UploaderState.SENDING and up.pop_events() == []


def test_request_outside_range_fails_upload():
    """A request for a seq beyond the list fails the upload and cancels it."""
    up = MissionUploader(VEHICLE_PEER, FAST)
    up.start_upload(make_mission(1, "px4"), 0.0)
    up.receive(MissionRequest(99), VEHICLE_PEER, 0.01)
    (ev,) = up.pop_events()
    assert isinstance(ev, UploadFailed) and "outside" in ev.reason
    assert up.pop_outgoing()[-1].msg.result == Result.OPERATION_CANCELLED


def test_local_protocol_errors():
    """Misuse (reuse, bad seqs, mixed types) raises LocalProtocolError."""
    up = MissionUploader(VEHICLE_PEER)
    up.start_upload(make_mission(1, "px4"), 0.0)
    with pytest.raises(LocalProtocolError):
        up.start_upload(make_mission(1, "px4"), 0.0)
    with pytest.raises(LocalProtocolError):
        MissionUploader(VEHICLE_PEER).start_upload(make_mission(2, "px4")[1:], 0.0)
    with pytest.raises(LocalProtocolError):
        MissionUploader(VEHICLE_PEER).start_upload(
            (*make_mission(1, "px4"), replace(make_fence()[0], seq=3)), 0.0
        )
    with pytest.raises(LocalProtocolError):
        MissionServer("inav")


def test_count_zero_clears_and_clear_all_keeps_ardupilot_home():
    """Uploading zero items clears; CLEAR_ALL(255) leaves ArduPilot with only home."""
    server = MissionServer("ardupilot")
    upload(server, make_mission(3, "ardupilot"))
    upload(server, make_fence(), timeouts=FAST)
    server.receive(MissionClearAll(255), GCS_PEER, 1.0)
    assert server.pop_outgoing()[-1].msg == MissionAck(Result.ACCEPTED, 255)
    assert len(server.items(MISSION)) == 1 and server.items(FENCE) == ()
    px = MissionServer("px4")
    upload(px, make_mission(3, "px4"))
    ev, _ = upload(px, ())
    assert ev == UploadComplete(MISSION, 0) and px.items() == ()


def test_download_of_empty_fence_and_denied_during_upload():
    """An empty list downloads as zero items; REQUEST_LIST during an upload is DENIED."""
    server = MissionServer("px4")
    got, _ = download(server, FENCE)
    assert got == DownloadComplete(FENCE, ())
    server.receive(MissionCount(3, MISSION), Peer(254, 190), 0.0)
    ev, _ = download(server, MISSION)
    assert isinstance(ev, DownloadFailed) and ev.result == Result.DENIED


def test_set_current_and_item_while_idle():
    """SET_CURRENT moves the current item (AP: 0 means 1); an item while idle gets ERROR."""
    server = MissionServer("ardupilot")
    upload(server, make_mission(3, "ardupilot"))
    server.pop_outgoing()
    server.receive(MissionSetCurrent(0), GCS_PEER, 1.0)
    assert server.current_seq == 1
    server.receive(MissionSetCurrent(3), GCS_PEER, 1.0)
    assert (
        server.current_seq == 3
        and server.mission_current().total == len(make_mission(3, "ardupilot")) - 1
    )
    server.pop_outgoing()
    server.receive(MissionItemMsg(make_mission(3, "ardupilot")[1]), GCS_PEER, 2.0)
    assert server.pop_outgoing()[0].msg == MissionAck(Result.ERROR, MISSION)


def test_downloader_ignores_out_of_order_items_and_times_out():
    """Unrequested items are ignored; a vehicle that stops answering fails the download."""
    d = MissionDownloader(VEHICLE_PEER, FAST)
    d.start_download(MISSION, 0.0)
    d.receive(MissionCount(2, MISSION), VEHICLE_PEER, 0.01)
    d.receive(MissionItemMsg(make_mission(1, "px4")[1]), VEHICLE_PEER, 0.02)
    assert d.progress == (0, 2)
    while d.deadline() is not None:
        d.on_timer(d.deadline())
    (ev,) = d.pop_events()
    assert isinstance(ev, DownloadFailed) and "item 0" in ev.reason


def test_gcs_ignores_other_systems_and_mission_types():
    """Messages from another sysid or for another mission type do not move the uploader."""
    up = MissionUploader(VEHICLE_PEER, FAST)
    up.start_upload(make_mission(1, "px4"), 0.0)
    up.receive(MissionRequest(0), Peer(7, 1), 0.01)
    up.receive(MissionRequest(0, FENCE), VEHICLE_PEER, 0.01)
    up.receive(MissionRequestList(), VEHICLE_PEER, 0.01)
    assert up.state is UploaderState.COUNTING


def test_local_error_moves_machine_to_failed():
    """A misuse leaves the machine FAILED, so even a correct later start refuses."""
    up = MissionUploader(VEHICLE_PEER)
    with pytest.raises(LocalProtocolError):
        up.start_upload(make_mission(2, "px4")[1:], 0.0)
    assert up.state is UploaderState.FAILED
    with pytest.raises(LocalProtocolError):
        up.start_upload(make_mission(2, "px4"), 0.0)


def test_uploader_download_abandons_its_own_spurious_upload():
    """A REQUEST_LIST from the uploading GCS itself cancels that upload instead of DENIED."""
    server = MissionServer("ardupilot")
    server.receive(MissionCount(3, MISSION), GCS_PEER, 0.0)
    server.pop_outgoing()
    server.receive(MissionRequestList(MISSION), GCS_PEER, 0.01)
    assert [type(o.msg) for o in server.pop_outgoing()] == [MissionCount]
    assert any(isinstance(e, UploadAborted) for e in server.pop_events())


def test_state_diagram_names_every_state():
    """The dot rendering of each table mentions every state that handles something."""
    from missionplan.link.mission_protocol import to_dot

    dot = to_dot("server")
    assert dot.startswith("digraph server") and all(s.value in dot for s in ServerState)


@settings(max_examples=40, deadline=None)
@given(
    loss=st.floats(0, 0.4),
    dup=st.floats(0, 0.4),
    reorder=st.floats(0, 0.4),
    seed=st.integers(0, 2**32 - 1),
    n=st.integers(0, 25),
    firmware=st.sampled_from(["ardupilot", "px4"]),
)
def test_never_silently_wrong(loss, dup, reorder, seed, n, firmware):
    """For any fault mix, a completed upload means the vehicle holds exactly the items."""
    faults = FaultConfig(loss=loss, duplicate=dup, reorder=reorder, delay=0.001)
    items = make_mission(n, firmware)
    server = MissionServer(firmware, timeouts=PATIENT)
    old = server.items()
    ev, _ = upload(server, items, up=faults, down=faults, seed=seed, timeouts=PATIENT)
    if isinstance(ev, UploadComplete):
        assert compare_items(items, server.items(), firmware) == []
    else:
        assert isinstance(ev, UploadFailed) and server.items() == old
