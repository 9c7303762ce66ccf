"""MAVLink 2 bytes ⇄ messages, tolerant of garbage, with optional MAVLink 2 signing.

Wraps pymavlink's generated ``ardupilotmega`` v2 dialect ``MAVLink`` object, which parses and
packs without owning a socket (style-models §4). Mission messages become the plain
dataclasses of :mod:`missionplan.link.mission_protocol`; every other message (HEARTBEAT,
COMMAND_LONG, AUTOPILOT_VERSION, …) is returned as the pymavlink object.

Tolerated and counted in :class:`CodecStats`, never raised: random bytes and bad CRCs
(pymavlink's ``robust_parsing``), truncated MAVLink 2 payloads (zero-extended by pymavlink,
fact sheet §3.1), MAVLink 1 frames (decoded; :attr:`Peer.mavlink` = 1 and replies go out as
MAVLink 1), messages addressed to another system/component, and, when a signing key is set,
unsigned or wrongly signed packets (fact sheet §6). Accepted signed messages are counted
too (``signed``), so a GCS without a key can tell the user that the vehicle signs. Float MISSION_ITEM x/y (degrees) are
rounded to degE7 for global frames (gotcha 8: round, don't truncate).
"""

from __future__ import annotations

import math
import os
import time
from dataclasses import dataclass
from typing import Any

os.environ["MAVLINK20"] = "1"  # pymavlink reads this at import time (gotcha 14)

from pymavlink.dialects.v20 import ardupilotmega as mavlink2  # noqa: E402

from missionplan.link.mission_protocol import (  # noqa: E402
    MissionAck,
    MissionClearAll,
    MissionCount,
    MissionCurrent,
    MissionItemMsg,
    MissionRequest,
    MissionRequestList,
    MissionSetCurrent,
    Peer,
)
from missionplan.missions.items import MissionItem  # noqa: E402

__all__ = ["mavlink2", "Codec", "CodecStats", "Decoded", "parse_signing_key", "signing_timestamp"]

_SIGNING_EPOCH = 1420070400  # 2015-01-01 UTC, MAVLink 2 signing timestamp origin
_GLOBAL_FRAMES = frozenset({0, 3, 5, 6, 10, 11})


def parse_signing_key(hex_key: str | None) -> bytes | None:
    """``--signing-key HEX`` → 32 bytes; ``None``/empty → no signing. Raises ValueError."""
    if not hex_key:
        return None
    key = bytes.fromhex(hex_key.strip())
    if len(key) != 32:
        raise ValueError(f"signing key must be 32 bytes (64 hex digits), got {len(key)}")
    return key


def signing_timestamp(wall_time: float) -> int:
    """MAVLink 2 signing timestamp (10 µs units since 2015-01-01) for a wall-clock time."""
    return int((wall_time - _SIGNING_EPOCH) * 100_000)


@dataclass
class CodecStats:
    """Counters of what the decoder dropped (for logs and tests)."""

    messages: int = 0
    bad_data: int = 0
    other_target: int = 0
    mavlink1: int = 0
    unsigned_rejected: int = 0
    signed: int = 0  # accepted messages that carried a signature (checked only with a key)


@dataclass(frozen=True, slots=True)
class Decoded:
    """One received message: protocol dataclass (or pymavlink object) and its sender."""

    msg: Any
    peer: Peer
    raw: Any


class Codec:
    """A MAVLink 2 endpoint identity (sysid/compid) with a streaming parser.

    Parameters
    ----------
    sysid, compid:
        Our source ids; messages with another non-zero target are dropped.
    datagrams:
        True for UDP: each :meth:`decode` call is one datagram, and a partial frame left at
        its end is discarded (counted as bad data) instead of swallowing the next datagram's
        frames. False for byte streams (TCP, serial).
    signing_key:
        32-byte MAVLink 2 signing key: outgoing packets are signed and incoming unsigned
        or badly signed packets are dropped and counted.
    initial_timestamp:
        Signing timestamp start; default from the wall clock (the one I/O-ish read here, as
        receivers reject streams more than a minute behind).
    """

    def __init__(
        self,
        sysid: int,
        compid: int,
        *,
        signing_key: bytes | None = None,
        initial_timestamp: int | None = None,
        datagrams: bool = True,
    ) -> None:
        self.sysid = sysid
        self.datagrams = datagrams
        self.compid = compid
        self.mav = mavlink2.MAVLink(None, srcSystem=sysid, srcComponent=compid)
        self.mav.robust_parsing = True
        self.stats = CodecStats()
        if signing_key is not None:
            if len(signing_key) != 32:
                raise ValueError("signing key must be 32 bytes")
            s = self.mav.signing
            s.secret_key = signing_key
            s.sign_outgoing = True
            s.link_id = 0
            s.timestamp = (
                initial_timestamp
                if initial_timestamp is not None
                else signing_timestamp(time.time())
            )
            s.allow_unsigned_callback = lambda _mav, _msgid: False

    # ------------------------------------------------------------------ decode
    def decode(self, data: bytes) -> list[Decoded]:
        """Parse a datagram (or stream chunk); returns the messages meant for us."""
        try:
            msgs = self.mav.parse_buffer(data) or []
            if self.datagrams and self.mav.buf_len() > 0:
                self.stats.bad_data += 1
                self._reset_parser()
        except Exception:  # pymavlink raises odd things on hostile input; drop the buffer
            self.stats.bad_data += 1
            self._reset_parser()
            return []
        out: list[Decoded] = []
        for m in msgs:
            mtype = m.get_type()
            if mtype == "BAD_DATA":
                if "signature" in str(getattr(m, "reason", "")):
                    self.stats.unsigned_rejected += 1
                else:
                    self.stats.bad_data += 1
                continue
            if mtype.startswith("UNKNOWN"):
                continue
            ts = getattr(m, "target_system", 0)
            tc = getattr(m, "target_component", 0)
            if (ts not in (0, self.sysid)) or (tc not in (0, self.compid)):
                self.stats.other_target += 1
                continue
            v1 = bool(getattr(m, "_msgbuf", b"") and m._msgbuf[0] == mavlink2.PROTOCOL_MARKER_V1)
            if v1:
                self.stats.mavlink1 += 1
            elif _is_signed(m):
                self.stats.signed += 1
            self.stats.messages += 1
            peer = Peer(m.get_srcSystem(), m.get_srcComponent(), 1 if v1 else 2)
            out.append(Decoded(_to_protocol(m), peer, m))
        return out

    def _reset_parser(self) -> None:
        self.mav.buf = bytearray()
        self.mav.buf_index = 0
        self.mav.expected_length = mavlink2.HEADER_LEN_V1 + 2

    # ------------------------------------------------------------------ encode
    def encode(self, msg: Any, peer: Peer | None = None) -> bytes:
        """Pack a protocol dataclass addressed to ``peer`` (or a pymavlink message)."""
        mav_msg = msg if isinstance(msg, mavlink2.MAVLink_message) else _to_mavlink(msg, peer)
        v1 = peer is not None and peer.mavlink == 1
        if v1 and self.mav.signing.sign_outgoing:
            v1 = False  # signing is MAVLink 2 only
        buf = mav_msg.pack(self.mav, force_mavlink1=v1)
        self.mav.seq = (self.mav.seq + 1) % 256
        self.mav.total_packets_sent += 1
        self.mav.total_bytes_sent += len(buf)
        return bytes(buf)


def _is_signed(m: Any) -> bool:
    """True for a MAVLink 2 frame whose incompat_flags carry MAVLINK_IFLAG_SIGNED."""
    buf = getattr(m, "_msgbuf", b"") or b""
    return (
        len(buf) > 2
        and buf[0] == mavlink2.PROTOCOL_MARKER_V2
        and bool(buf[2] & mavlink2.MAVLINK_IFLAG_SIGNED)
    )


def _item_from_int(m: Any, int_: bool) -> MissionItem:
    frame = int(m.frame)
    if int_:
        x, y = int(m.x), int(m.y)
    elif frame in _GLOBAL_FRAMES:
        x, y = _e7(m.x), _e7(m.y)
    else:
        x, y = _int_or0(m.x), _int_or0(m.y)
    return MissionItem(
        seq=int(m.seq),
        frame=frame,
        command=int(m.command),
        current=int(m.current),
        autocontinue=int(m.autocontinue),
        param1=float(m.param1),
        param2=float(m.param2),
        param3=float(m.param3),
        param4=float(m.param4),
        x=x,
        y=y,
        z=float(m.z),
        mission_type=int(m.mission_type),
    )


def _e7(v: float) -> int:
    return round(v * 1e7) if math.isfinite(v) else 0


def _int_or0(v: float) -> int:
    return round(v) if math.isfinite(v) else 0


def _to_protocol(m: Any) -> Any:
    t = m.get_type()
    if t == "MISSION_COUNT":
        return MissionCount(int(m.count), int(m.mission_type))
    if t == "MISSION_REQUEST_INT":
        return MissionRequest(int(m.seq), int(m.mission_type), True)
    if t == "MISSION_REQUEST":
        return MissionRequest(int(m.seq), int(m.mission_type), False)
    if t == "MISSION_ITEM_INT":
        return MissionItemMsg(_item_from_int(m, True), True)
    if t == "MISSION_ITEM":
        return MissionItemMsg(_item_from_int(m, False), False)
    if t == "MISSION_ACK":
        return MissionAck(int(m.type), int(m.mission_type))
    if t == "MISSION_REQUEST_LIST":
        return MissionRequestList(int(m.mission_type))
    if t == "MISSION_CLEAR_ALL":
        return MissionClearAll(int(m.mission_type))
    if t == "MISSION_SET_CURRENT":
        return MissionSetCurrent(int(m.seq))
    if t == "MISSION_CURRENT":
        return MissionCurrent(int(m.seq), int(m.total), int(m.mission_state))
    return m


def _to_mavlink(msg: Any, peer: Peer | None) -> Any:
    ts, tc = (peer.sysid, peer.compid) if peer is not None else (0, 0)
    if isinstance(msg, MissionCount):
        return mavlink2.MAVLink_mission_count_message(ts, tc, msg.count, msg.mission_type)
    if isinstance(msg, MissionRequest):
        cls = (
            mavlink2.MAVLink_mission_request_int_message
            if msg.int_
            else mavlink2.MAVLink_mission_request_message
        )
        return cls(ts, tc, msg.seq, msg.mission_type)
    if isinstance(msg, MissionItemMsg):
        it = msg.item
        common = (ts, tc, it.seq, it.frame, it.command, it.current, it.autocontinue)
        params = (it.param1, it.param2, it.param3, it.param4)
        if msg.int_:
            return mavlink2.MAVLink_mission_item_int_message(
                *common, *params, it.x, it.y, it.z, it.mission_type
            )
        scale = 1e-7 if it.frame in _GLOBAL_FRAMES else 1.0
        return mavlink2.MAVLink_mission_item_message(
            *common, *params, it.x * scale, it.y * scale, it.z, it.mission_type
        )
    if isinstance(msg, MissionAck):
        return mavlink2.MAVLink_mission_ack_message(ts, tc, msg.result, msg.mission_type)
    if isinstance(msg, MissionRequestList):
        return mavlink2.MAVLink_mission_request_list_message(ts, tc, msg.mission_type)
    if isinstance(msg, MissionClearAll):
        return mavlink2.MAVLink_mission_clear_all_message(ts, tc, msg.mission_type)
    if isinstance(msg, MissionSetCurrent):
        return mavlink2.MAVLink_mission_set_current_message(ts, tc, msg.seq)
    if isinstance(msg, MissionCurrent):
        return mavlink2.MAVLink_mission_current_message(msg.seq, msg.total, msg.mission_state, 0)
    raise TypeError(f"cannot encode {type(msg).__name__}")
