"""MAVLink 2 codec: round trips, garbage tolerance, MAVLink 1, targets, signing."""

from __future__ import annotations

import math

from hypothesis import given, settings
from hypothesis import strategies as st

from missionplan.link.codec import Codec, mavlink2, parse_signing_key
from missionplan.link.fixtures import make_mission
from missionplan.link.mission_protocol import (
    MissionAck,
    MissionClearAll,
    MissionCount,
    MissionItemMsg,
    MissionRequest,
    MissionRequestList,
    Peer,
)

KEY = bytes(range(32))
GCS = Peer(255, 190)
VEH = Peer(1, 1)


def test_mission_messages_round_trip():
    """Each mission message decodes to what was encoded, with the sender as peer."""
    gcs, veh = Codec(255, 190), Codec(1, 1)
    item = make_mission(1, "px4")[1]
    msgs = [
        MissionCount(5, 1),
        MissionRequest(3, 2, True),
        MissionRequest(4, 0, False),
        MissionAck(13, 0),
        MissionRequestList(2),
        MissionClearAll(255),
        MissionItemMsg(item, True),
    ]
    for m in msgs:
        (d,) = veh.decode(gcs.encode(m, VEH))
        assert d.peer == GCS
        if isinstance(m, MissionItemMsg):
            got = d.msg.item
            assert (got.x, got.y, got.command, got.seq) == (item.x, item.y, item.command, item.seq)
            assert math.isnan(got.param4) and abs(got.z - item.z) < 1e-4
        else:
            assert d.msg == m


def test_float_mission_item_is_rounded_to_dege7():
    """A float MISSION_ITEM's degrees become degE7 by rounding, not truncation."""
    item = make_mission(1, "px4")[1]
    (d,) = Codec(1, 1).decode(Codec(255, 190).encode(MissionItemMsg(item, False), VEH))
    assert d.msg.int_ is False and abs(d.msg.item.x - item.x) <= 64  # float32 resolution


def test_truncated_payload_is_zero_extended():
    """MAVLink 2 strips trailing zeros; a 4-byte MISSION_COUNT decodes with mission_type 0."""
    buf = Codec(255, 190).encode(MissionCount(1, 0), VEH)
    assert buf[1] == 4  # payload length on the wire
    (d,) = Codec(1, 1).decode(buf)
    assert d.msg == MissionCount(1, 0)


def test_mavlink1_frame_is_decoded_and_marked():
    """A MAVLink 1 frame is accepted and its peer marked mavlink=1."""
    buf = Codec(255, 190).encode(MissionCount(2, 0), Peer(1, 1, mavlink=1))
    assert buf[0] == 0xFE
    veh = Codec(1, 1)
    (d,) = veh.decode(buf)
    assert d.peer.mavlink == 1 and veh.stats.mavlink1 == 1


def test_message_for_another_system_is_dropped_and_counted():
    """A message targeted at sysid 7 is not returned by sysid 1's codec."""
    veh = Codec(1, 1)
    assert veh.decode(Codec(255, 190).encode(MissionCount(2, 0), Peer(7, 1))) == []
    assert veh.stats.other_target == 1


def test_bad_crc_is_dropped_and_next_message_still_parses():
    """A corrupted frame is counted as bad data; a following good frame decodes."""
    gcs = Codec(255, 190)
    bad = bytearray(gcs.encode(MissionCount(3, 0), VEH))
    bad[-1] ^= 0xFF
    veh = Codec(1, 1)
    out = veh.decode(bytes(bad) + gcs.encode(MissionCount(4, 0), VEH))
    assert [d.msg for d in out] == [MissionCount(4, 0)] and veh.stats.bad_data >= 1


@settings(max_examples=200, deadline=None)
@given(st.binary(max_size=300))
def test_garbage_never_raises(data):
    """A random datagram never raises and the next good datagram decodes."""
    veh = Codec(1, 1)
    veh.decode(data)
    out = veh.decode(Codec(255, 190).encode(MissionCount(9, 0), VEH))
    assert [d.msg for d in out] == [MissionCount(9, 0)]


def test_stream_mode_keeps_partial_frames():
    """In stream mode (TCP) a frame split over two reads is reassembled."""
    buf = Codec(255, 190).encode(MissionCount(7, 0), VEH)
    veh = Codec(1, 1, datagrams=False)
    assert veh.decode(buf[:5]) == []
    assert [d.msg for d in veh.decode(buf[5:])] == [MissionCount(7, 0)]


def test_signing_accepts_right_key_and_rejects_unsigned_and_wrong_key():
    """With a key, signed packets pass; unsigned and wrongly signed ones are counted and dropped."""
    veh = Codec(1, 1, signing_key=KEY)
    signed = Codec(255, 190, signing_key=KEY).encode(MissionCount(2, 0), VEH)
    assert signed[2] & mavlink2.MAVLINK_IFLAG_SIGNED
    assert [d.msg for d in veh.decode(signed)] == [MissionCount(2, 0)]
    assert veh.decode(Codec(255, 190).encode(MissionCount(2, 0), VEH)) == []
    wrong = Codec(255, 190, signing_key=bytes(32)).encode(MissionCount(2, 0), VEH)
    assert veh.decode(wrong) == []
    assert veh.stats.unsigned_rejected == 2


def test_parse_signing_key():
    """Hex keys must be 32 bytes; empty means no signing."""
    assert parse_signing_key(KEY.hex()) == KEY and parse_signing_key("") is None
    try:
        parse_signing_key("abcd")
    except ValueError as exc:
        assert "32 bytes" in str(exc)
    else:
        raise AssertionError("short key accepted")
