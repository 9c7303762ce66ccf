"""Sans-I/O MAVLink mission protocol: vehicle side (server) and GCS side (upload, download).

Shaped like h11 / aioquic (style-models §4): no sockets, no clock, no sleep. Every input
carries ``now`` (seconds, any monotonic origin): ``start_*(…, now)``, ``receive(msg, peer,
now)``, ``on_timer(now)``. Outputs are drained with :meth:`_Machine.pop_outgoing` (messages to
send, already addressed to the peer's sysid/compid) and :meth:`_Machine.pop_events`
(``UploadComplete``, ``UploadFailed(reason)``, ``DownloadComplete(items)``, …);
:meth:`_Machine.deadline` is the next time ``on_timer`` must be called, or ``None``.

The protocol is the fact sheet's §3.3 (upload), §3.4 (download), §3.5 (clear), §3.7
(timeouts; spec defaults 1.5 s, item 0.25 s, 5 retries), §3.9 (duplicates/out-of-order,
imitated per firmware) and §3.10 (ArduPilot home at seq 0). Transitions are plain data:
``TRANSITIONS[machine][(state, message type)] -> handler name``, complete for every state
and message type (tested, and renderable as a state diagram).

Decisions:

* Messages are plain frozen dataclasses (not pymavlink objects): pure and comparable.
* The server holds one transfer at a time (ArduPilot holds one per mission type; an uploader
  sends mission, fence, rally one after another, so this changes nothing for it).
* Uploads are atomic on both firmwares: a failed or cancelled upload leaves the old list
  intact (real ArduPilot is not atomic; the brief asks for the old mission to survive).
* During an upload, a download request from *another* GCS is DENIED, but one from the
  uploading GCS itself cancels the upload (it has moved on: typically a delayed duplicate
  MISSION_COUNT had started a spurious upload).
* GCS machines: misuse raises :class:`LocalProtocolError` and moves the machine to FAILED,
  so every later ``start_*`` refuses; datagrams arriving after FAILED/DONE are ignored (UDP
  keeps delivering stragglers). Peer errors end in ``UploadFailed`` / ``DownloadFailed``
  carrying the reason and MAV_MISSION_RESULT (``UploadFailed.error`` is a
  :class:`RemoteProtocolError`).
* After an accepted upload, a repeat of the last item from the same GCS is acknowledged
  ACCEPTED again (PX4 §3.9), so a lost final ACK costs one GCS timeout, not a re-upload.
* The GCS uploader, on its timeout, resends MISSION_COUNT if no request came yet, else the
  last requested item; an ACCEPTED ack before the last item was sent is stale and ignored.
  INVALID_SEQUENCE acks are non-fatal (ArduPilot, gotcha 17). Retries count consecutive
  timeouts without progress.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from enum import Enum
from typing import Any

from missionplan.errors import LocalProtocolError, RemoteProtocolError
from missionplan.link.item_rules import Result, check_item, home_item, stored_item
from missionplan.missions.items import FENCE, MISSION, RALLY, MissionItem

__all__ = [
    "Peer",
    "Outgoing",
    "MissionCount",
    "MissionRequest",
    "MissionItemMsg",
    "MissionAck",
    "MissionRequestList",
    "MissionClearAll",
    "MissionSetCurrent",
    "MissionCurrent",
    "MESSAGE_TYPES",
    "UploadComplete",
    "UploadFailed",
    "DownloadComplete",
    "DownloadFailed",
    "MissionStored",
    "MissionCleared",
    "UploadAborted",
    "CurrentChanged",
    "Timeouts",
    "ServerState",
    "UploaderState",
    "DownloaderState",
    "MissionServer",
    "MissionUploader",
    "MissionDownloader",
    "TRANSITIONS",
    "MISSION_TYPE_ALL",
    "to_dot",
]

MISSION_TYPE_ALL = 255


# --------------------------------------------------------------------------- messages
@dataclass(frozen=True, slots=True)
class Peer:
    """The other end of a message: MAVLink sysid/compid and the wire version (1 or 2)."""

    sysid: int
    compid: int
    mavlink: int = 2


@dataclass(frozen=True, slots=True)
class MissionCount:
    """MISSION_COUNT."""

    count: int
    mission_type: int = MISSION


@dataclass(frozen=True, slots=True)
class MissionRequest:
    """MISSION_REQUEST_INT (``int_=True``) or the deprecated MISSION_REQUEST."""

    seq: int
    mission_type: int = MISSION
    int_: bool = True


@dataclass(frozen=True, slots=True)
class MissionItemMsg:
    """MISSION_ITEM_INT (``int_=True``) or float MISSION_ITEM carrying one item."""

    item: MissionItem
    int_: bool = True

    @property
    def mission_type(self) -> int:
        return self.item.mission_type


@dataclass(frozen=True, slots=True)
class MissionAck:
    """MISSION_ACK; ``result`` is a MAV_MISSION_RESULT."""

    result: int
    mission_type: int = MISSION


@dataclass(frozen=True, slots=True)
class MissionRequestList:
    """MISSION_REQUEST_LIST (start of a download)."""

    mission_type: int = MISSION


@dataclass(frozen=True, slots=True)
class MissionClearAll:
    """MISSION_CLEAR_ALL (255 = all types)."""

    mission_type: int = MISSION


@dataclass(frozen=True, slots=True)
class MissionSetCurrent:
    """MISSION_SET_CURRENT or MAV_CMD_DO_SET_MISSION_CURRENT (the driver maps both)."""

    seq: int


@dataclass(frozen=True, slots=True)
class MissionCurrent:
    """MISSION_CURRENT (seq, total, mission_state)."""

    seq: int
    total: int
    mission_state: int


MESSAGE_TYPES: tuple[type, ...] = (
    MissionCount,
    MissionRequest,
    MissionItemMsg,
    MissionAck,
    MissionRequestList,
    MissionClearAll,
    MissionSetCurrent,
    MissionCurrent,
)


@dataclass(frozen=True, slots=True)
class Outgoing:
    """A message to send and the peer it is addressed to (target sysid/compid)."""

    msg: Any
    peer: Peer


# --------------------------------------------------------------------------- events
@dataclass(frozen=True, slots=True)
class UploadComplete:
    mission_type: int
    count: int


@dataclass(frozen=True, slots=True)
class UploadFailed:
    mission_type: int
    reason: str
    result: int | None = None
    error: Exception | None = field(default=None, compare=False)


@dataclass(frozen=True, slots=True)
class DownloadComplete:
    mission_type: int
    items: tuple[MissionItem, ...]


@dataclass(frozen=True, slots=True)
class DownloadFailed:
    mission_type: int
    reason: str
    result: int | None = None


@dataclass(frozen=True, slots=True)
class MissionStored:
    """Vehicle side: an upload was accepted; ``items`` as the vehicle now returns them."""

    mission_type: int
    items: tuple[MissionItem, ...]
    peer: Peer


@dataclass(frozen=True, slots=True)
class MissionCleared:
    mission_type: int


@dataclass(frozen=True, slots=True)
class UploadAborted:
    """Vehicle side: an upload ended without storing (the old list is intact)."""

    mission_type: int
    result: int


@dataclass(frozen=True, slots=True)
class CurrentChanged:
    seq: int


@dataclass(frozen=True, slots=True)
class Timeouts:
    """Protocol timing (fact sheet §3.7; spec defaults).

    ``ack``: wait for COUNT / first REQUEST / final ACK before resending (s). ``item``: item
    re-request interval (s). ``retries``: consecutive timeouts without progress before
    giving up (OPERATION_CANCELLED).
    """

    ack: float = 1.5
    item: float = 0.25
    retries: int = 5

    def __post_init__(self) -> None:
        if not (self.ack > 0 and self.item > 0 and self.retries >= 0):
            raise LocalProtocolError(f"bad timeouts {self}")


# --------------------------------------------------------------------------- base
class _Machine:
    """Output queues and the table-driven dispatch shared by the three machines."""

    _name: str = ""

    def __init__(self, timeouts: Timeouts) -> None:
        self.timeouts = timeouts
        self._out: list[Outgoing] = []
        self._events: list[Any] = []
        self._deadline: float | None = None

    def pop_outgoing(self) -> list[Outgoing]:
        """Messages to send, oldest first; the queue is emptied."""
        out, self._out = self._out, []
        return out

    def pop_events(self) -> list[Any]:
        """Protocol events, oldest first; the queue is emptied."""
        ev, self._events = self._events, []
        return ev

    def deadline(self) -> float | None:
        """When :meth:`on_timer` must next be called, or ``None`` (no timer armed)."""
        return self._deadline

    def receive(self, msg: Any, peer: Peer, now: float) -> None:
        """Feed one decoded message from ``peer``; unknown message types are ignored."""
        if type(msg) not in MESSAGE_TYPES:
            return
        handler = TRANSITIONS[self._name][(self.state, type(msg))]  # type: ignore[attr-defined]
        getattr(self, handler)(msg, peer, now)

    def on_timer(self, now: float) -> None:
        """Act on an expired deadline; a call before the deadline does nothing."""
        if self._deadline is not None and now >= self._deadline:
            self._timer(now)

    def _timer(self, now: float) -> None:  # pragma: no cover - overridden
        raise NotImplementedError

    def _ignore(self, msg: Any, peer: Peer, now: float) -> None:
        """Handler for messages that are legal but mean nothing in this state."""


# --------------------------------------------------------------------------- vehicle
class ServerState(Enum):
    IDLE = "idle"
    RECEIVING = "receiving"
    SENDING = "sending"


@dataclass
class _Upload:
    peer: Peer
    mission_type: int
    count: int
    items: list[MissionItem]
    retries: int = 0


class MissionServer(_Machine):
    """The vehicle side: receives uploads, serves downloads, clears, sets current.

    Parameters
    ----------
    firmware:
        ``"ardupilot"`` (requests with MISSION_REQUEST, seq 0 is home, INVALID_SEQUENCE on a
        wrong seq, storage rounding) or ``"px4"`` (REQUEST_INT, no home, wrong seq ignored).
    home:
        ``(lat_e7, lon_e7, alt_m)``: the vehicle's home, returned as seq 0 by ArduPilot.
    max_items:
        Larger MISSION_COUNTs get NO_SPACE (for ArduPilot missions, home included).
    """

    _name = "server"

    def __init__(
        self,
        firmware: str = "ardupilot",
        *,
        home: tuple[int, int, float] = (0, 0, 0.0),
        max_items: int = 65535,
        timeouts: Timeouts | None = None,
    ) -> None:
        super().__init__(timeouts or Timeouts())
        if firmware not in ("ardupilot", "px4"):
            raise LocalProtocolError(f"unknown firmware {firmware!r}")
        self.firmware = firmware
        self.home = home
        self.max_items = max_items
        self.state = ServerState.IDLE
        self.current_seq = 0
        self._store: dict[int, tuple[MissionItem, ...]] = {MISSION: (), FENCE: (), RALLY: ()}
        self._up: _Upload | None = None
        self._last_done: tuple[Peer, int, int] | None = None

    # ---- state views
    def items(self, mission_type: int = MISSION) -> tuple[MissionItem, ...]:
        """The list as a download returns it (ArduPilot mission: seq 0 = current home)."""
        stored = self._store[mission_type]
        if mission_type == MISSION and self.firmware == "ardupilot":
            rest = stored[1:] if stored else ()
            return (home_item(*self.home), *rest)
        return stored

    def mission_current(self) -> MissionCurrent:
        """MISSION_CURRENT to stream: total excludes ArduPilot's home; state 1/2."""
        n = len(self.items(MISSION))
        total = n - 1 if self.firmware == "ardupilot" else n
        return MissionCurrent(self.current_seq, max(total, 0), 2 if total > 0 else 1)

    # ---- helpers
    def _ack(self, peer: Peer, result: int, mission_type: int) -> None:
        self._out.append(Outgoing(MissionAck(int(result), mission_type), peer))

    def _request(self, up: _Upload, seq: int) -> None:
        self._out.append(
            Outgoing(MissionRequest(seq, up.mission_type, self.firmware == "px4"), up.peer)
        )

    def _abort(self, result: int) -> None:
        assert self._up is not None
        self._events.append(UploadAborted(self._up.mission_type, int(result)))
        self._idle()

    def _idle(self) -> None:
        """End any transfer: IDLE, no upload in progress, no timer armed."""
        self._up = None
        self.state = ServerState.IDLE
        self._deadline = None

    # ---- handlers
    def _on_count(self, msg: MissionCount, peer: Peer, now: float) -> None:
        if self.state is ServerState.RECEIVING and self._up and self._up.peer != peer:
            self._ack(peer, Result.DENIED, msg.mission_type)
            return
        mt = msg.mission_type
        if mt not in (MISSION, FENCE, RALLY):
            self._ack(peer, Result.ERROR, mt)
            return
        if mt != MISSION and peer.mavlink < 2:
            self._ack(peer, Result.UNSUPPORTED, mt)  # "Need mavlink2 for item transfer"
            return
        if msg.count > self.max_items:
            self._ack(peer, Result.NO_SPACE, mt)
            return
        if self.state is ServerState.RECEIVING:
            self._up = None
        if msg.count == 0:
            self._clear(mt)
            self._idle()
            self._ack(peer, Result.ACCEPTED, mt)
            self._events.append(MissionStored(mt, self.items(mt), peer))
            return
        self._up = _Upload(peer, mt, msg.count, [])
        self.state = ServerState.RECEIVING
        self._request(self._up, 0)
        self._deadline = now + self.timeouts.item

    def _on_item(self, msg: MissionItemMsg, peer: Peer, now: float) -> None:
        up = self._up
        item = msg.item
        if self.state is not ServerState.RECEIVING or up is None:
            last = self._last_done
            if (
                last
                and last[0] == peer
                and last[1] == item.mission_type
                and item.seq == last[2] - 1
            ):
                self._ack(peer, Result.ACCEPTED, item.mission_type)
            else:
                self._ack(peer, Result.ERROR, item.mission_type)
            return
        if peer != up.peer:
            self._ack(peer, Result.DENIED, item.mission_type)
            return
        if item.mission_type != up.mission_type:
            return
        expected = len(up.items)
        if item.seq != expected:
            if self.firmware == "ardupilot":
                self._ack(peer, Result.INVALID_SEQUENCE, up.mission_type)
            return
        res = check_item(item, self.firmware, up.mission_type)
        if res != Result.ACCEPTED:
            self._ack(peer, res, up.mission_type)
            self._abort(res)
            return
        up.items.append(stored_item(item, self.firmware))
        up.retries = 0
        if len(up.items) < up.count:
            self._request(up, len(up.items))
            self._deadline = now + self.timeouts.item
            return
        self._store[up.mission_type] = tuple(up.items)
        self._last_done = (peer, up.mission_type, up.count)
        if up.mission_type == MISSION:
            self.current_seq = 1 if self.firmware == "ardupilot" else 0
        self._ack(peer, Result.ACCEPTED, up.mission_type)
        self._events.append(MissionStored(up.mission_type, self.items(up.mission_type), peer))
        self._idle()

    def _busy(self, peer: Peer, mission_type: int) -> bool:
        """During an upload: DENIED for other peers; the uploader itself abandons it.

        A GCS that starts a download has given up its upload (typically a delayed duplicate
        MISSION_COUNT started a spurious one), so the upload is cancelled, not the download.
        """
        if self.state is not ServerState.RECEIVING or self._up is None:
            return False
        if peer == self._up.peer:
            self._abort(Result.OPERATION_CANCELLED)
            return False
        self._ack(peer, Result.DENIED, mission_type)
        return True

    def _on_request_list(self, msg: MissionRequestList, peer: Peer, now: float) -> None:
        if self._busy(peer, msg.mission_type):
            return
        if msg.mission_type not in (MISSION, FENCE, RALLY) or (
            msg.mission_type != MISSION and peer.mavlink < 2
        ):
            self._ack(peer, Result.UNSUPPORTED, msg.mission_type)
            return
        n = len(self.items(msg.mission_type))
        self._out.append(Outgoing(MissionCount(n, msg.mission_type), peer))
        if n:
            self.state = ServerState.SENDING
            self._deadline = now + self.timeouts.ack
        else:
            self.state = ServerState.IDLE

    def _on_request(self, msg: MissionRequest, peer: Peer, now: float) -> None:
        if self._busy(peer, msg.mission_type):
            return
        items = self.items(msg.mission_type) if msg.mission_type in self._store else ()
        if not 0 <= msg.seq < len(items):
            self._ack(peer, Result.INVALID_SEQUENCE, msg.mission_type)
            return
        item = replace(items[msg.seq], current=int(msg.seq == self.current_seq))
        # ArduPilot answers the deprecated float request with float MISSION_ITEM (§3.8).
        int_ = msg.int_ or self.firmware == "px4"
        self._out.append(Outgoing(MissionItemMsg(item, int_), peer))
        if self.state is ServerState.SENDING:
            self._deadline = now + self.timeouts.ack

    def _on_ack(self, msg: MissionAck, peer: Peer, now: float) -> None:
        if self.state is ServerState.SENDING:
            self._idle()
        elif (
            self.state is ServerState.RECEIVING
            and self._up
            and peer == self._up.peer
            and msg.result == Result.OPERATION_CANCELLED
        ):
            self._abort(Result.OPERATION_CANCELLED)

    def _on_clear(self, msg: MissionClearAll, peer: Peer, now: float) -> None:
        if self.state is ServerState.RECEIVING:
            self._ack(peer, Result.ERROR, msg.mission_type)
            return
        types = (
            (MISSION, FENCE, RALLY)
            if msg.mission_type == MISSION_TYPE_ALL
            else (msg.mission_type,)
        )
        if not set(types) <= {MISSION, FENCE, RALLY}:
            self._ack(peer, Result.UNSUPPORTED, msg.mission_type)
            return
        for mt in types:
            self._clear(mt)
        self._idle()
        self._ack(peer, Result.ACCEPTED, msg.mission_type)

    def _clear(self, mission_type: int) -> None:
        self._store[mission_type] = ()
        self._last_done = None
        if mission_type == MISSION:
            self.current_seq = 0
        self._events.append(MissionCleared(mission_type))

    def _on_set_current(self, msg: MissionSetCurrent, peer: Peer, now: float) -> None:
        n = len(self.items(MISSION))
        if self.state is ServerState.RECEIVING or not 0 <= msg.seq < n:
            return  # failure is signalled by STATUSTEXT only (§3.11); the driver logs it
        seq = max(msg.seq, 1) if self.firmware == "ardupilot" else msg.seq
        if seq >= n:
            return
        self.current_seq = seq
        self._out.append(Outgoing(self.mission_current(), peer))
        self._events.append(CurrentChanged(seq))

    def _timer(self, now: float) -> None:
        if self.state is ServerState.SENDING:
            # Tolerate a missing final ACK after a download (MAVProxy never sends it).
            self._idle()
            return
        up = self._up
        if self.state is not ServerState.RECEIVING or up is None:
            self._deadline = None
            return
        if up.retries >= self.timeouts.retries:
            self._ack(up.peer, Result.OPERATION_CANCELLED, up.mission_type)
            self._abort(Result.OPERATION_CANCELLED)
            return
        up.retries += 1
        self._request(up, len(up.items))
        self._deadline = now + self.timeouts.item


# --------------------------------------------------------------------------- GCS side
class UploaderState(Enum):
    IDLE = "idle"
    COUNTING = "counting"
    SENDING = "sending"
    DONE = "done"
    FAILED = "failed"


class _GcsMachine(_Machine):
    """Common part of the GCS machines: one vehicle, one mission type, FAILED is final."""

    def __init__(self, vehicle: Peer, timeouts: Timeouts | None) -> None:
        super().__init__(timeouts or Timeouts())
        self.vehicle = vehicle
        self.mission_type = MISSION
        self._retries = 0

    def _send(self, msg: Any) -> None:
        self._out.append(Outgoing(msg, self.vehicle))

    def _check_can_start(self) -> None:
        if self.state.value != "idle":  # type: ignore[attr-defined]
            self._local_error(f"{type(self).__name__} already used (state {self.state.value})")  # type: ignore[attr-defined]

    def _local_error(self, message: str) -> None:
        """Misuse: the machine moves to FAILED (every later start refuses) and raises."""
        self.state = self._failed_state  # type: ignore[attr-defined]
        self._deadline = None
        raise LocalProtocolError(message)

    def _fail(self, reason: str, result: int | None, cancel: bool) -> None:
        if cancel:
            self._send(MissionAck(int(Result.OPERATION_CANCELLED), self.mission_type))
        self.state = self._failed_state  # type: ignore[attr-defined]
        self._deadline = None
        self._events.append(self._failed_event(reason, result))  # type: ignore[attr-defined]

    def _fail_on_ack(self, result: int) -> None:
        """A refusing MISSION_ACK ends the transfer; the reason names the result."""
        name = Result(result).name if result in Result._value2member_map_ else str(result)
        self._fail(f"vehicle answered MISSION_ACK {name}", result, False)

    def receive(self, msg: Any, peer: Peer, now: float) -> None:
        """As :meth:`_Machine.receive`, ignoring other systems and other mission types."""
        if peer.sysid != self.vehicle.sysid:
            return
        mt = getattr(msg, "mission_type", self.mission_type)
        if mt != self.mission_type:
            return
        super().receive(msg, peer, now)


class MissionUploader(_GcsMachine):
    """GCS side of an upload (§3.3) of one mission type to one vehicle."""

    _name = "uploader"
    _failed_state = UploaderState.FAILED

    def __init__(self, vehicle: Peer, timeouts: Timeouts | None = None) -> None:
        super().__init__(vehicle, timeouts)
        self.state = UploaderState.IDLE
        self._items: tuple[MissionItem, ...] = ()
        self._last_requested = -1
        self._sent_last = False
        self.requests_seen = 0

    @property
    def progress(self) -> tuple[int, int]:
        """(highest item requested so far + 1, item count)."""
        return self._last_requested + 1, len(self._items)

    def _failed_event(self, reason: str, result: int | None) -> UploadFailed:
        return UploadFailed(self.mission_type, reason, result, RemoteProtocolError(reason))

    def start_upload(self, items: tuple[MissionItem, ...] | list[MissionItem], now: float) -> None:
        """Send MISSION_COUNT for ``items`` (seq must be 0..n-1, one mission type)."""
        self._check_can_start()
        items = tuple(items)
        types = {it.mission_type for it in items}
        if len(types) > 1:
            self._local_error(f"mixed mission types {sorted(types)} in one upload")
        if any(it.seq != i for i, it in enumerate(items)):
            self._local_error("item seq must be 0..n-1 in order")
        self.mission_type = types.pop() if types else self.mission_type
        self._items = items
        self._send(MissionCount(len(items), self.mission_type))
        self.state = UploaderState.COUNTING
        self._deadline = now + self.timeouts.ack

    def start_upload_of_type(
        self, items: tuple[MissionItem, ...], mission_type: int, now: float
    ) -> None:
        """Like :meth:`start_upload`, for a possibly empty list of a given type (clears)."""
        self.mission_type = mission_type
        self.start_upload(items, now)

    def _on_request(self, msg: MissionRequest, peer: Peer, now: float) -> None:
        if not 0 <= msg.seq < len(self._items):
            self._fail(
                f"vehicle requested item {msg.seq} outside 0..{len(self._items) - 1}", None, True
            )
            return
        self.requests_seen += 1
        if msg.seq > self._last_requested:
            self._retries = 0
        self._last_requested = max(self._last_requested, msg.seq)
        self.state = UploaderState.SENDING
        self._send(MissionItemMsg(self._items[msg.seq], True))
        if msg.seq == len(self._items) - 1:
            self._sent_last = True
        self._deadline = now + self.timeouts.ack

    def _on_ack(self, msg: MissionAck, peer: Peer, now: float) -> None:
        res = msg.result
        if res == Result.INVALID_SEQUENCE:
            return  # non-fatal from ArduPilot (gotcha 17)
        if res == Result.ACCEPTED:
            if self._items and not self._sent_last:
                return  # stale ack of an earlier transfer
            self.state = UploaderState.DONE
            self._deadline = None
            self._events.append(UploadComplete(self.mission_type, len(self._items)))
            return
        self._fail_on_ack(res)

    def _timer(self, now: float) -> None:
        if self.state not in (UploaderState.COUNTING, UploaderState.SENDING):
            self._deadline = None
            return
        if self._retries >= self.timeouts.retries:
            what = (
                "no request for item 0"
                if self.state is UploaderState.COUNTING
                else ("no final ACK" if self._sent_last else "vehicle stopped requesting items")
            )
            self._fail(f"timeout: {what} after {self._retries} retries", None, True)
            return
        self._retries += 1
        if self.state is UploaderState.COUNTING:
            self._send(MissionCount(len(self._items), self.mission_type))
        else:
            self._send(MissionItemMsg(self._items[self._last_requested], True))
        self._deadline = now + self.timeouts.ack


class DownloaderState(Enum):
    IDLE = "idle"
    LISTING = "listing"
    RECEIVING = "receiving"
    DONE = "done"
    FAILED = "failed"


class MissionDownloader(_GcsMachine):
    """GCS side of a download (§3.4): REQUEST_LIST, COUNT, REQUEST_INT/ITEM_INT…, ACK."""

    _name = "downloader"
    _failed_state = DownloaderState.FAILED

    def __init__(self, vehicle: Peer, timeouts: Timeouts | None = None) -> None:
        super().__init__(vehicle, timeouts)
        self.state = DownloaderState.IDLE
        self._count = 0
        self._items: list[MissionItem] = []

    @property
    def progress(self) -> tuple[int, int]:
        """(items received, item count; 0 until MISSION_COUNT arrived)."""
        return len(self._items), self._count

    def _failed_event(self, reason: str, result: int | None) -> DownloadFailed:
        return DownloadFailed(self.mission_type, reason, result)

    def start_download(self, mission_type: int, now: float) -> None:
        """Send MISSION_REQUEST_LIST for ``mission_type``."""
        self._check_can_start()
        self.mission_type = mission_type
        self._send(MissionRequestList(mission_type))
        self.state = DownloaderState.LISTING
        self._deadline = now + self.timeouts.ack

    def _on_count(self, msg: MissionCount, peer: Peer, now: float) -> None:
        if self.state is not DownloaderState.LISTING:
            return  # duplicate COUNT
        self._count = msg.count
        self._retries = 0
        if msg.count == 0:
            self._finish()
            return
        self.state = DownloaderState.RECEIVING
        self._send(MissionRequest(0, self.mission_type, True))
        self._deadline = now + self.timeouts.item

    def _on_item(self, msg: MissionItemMsg, peer: Peer, now: float) -> None:
        if self.state is not DownloaderState.RECEIVING or msg.item.seq != len(self._items):
            return  # unrequested, duplicate or out of order: ignore (QGC does the same)
        self._items.append(msg.item)
        self._retries = 0
        if len(self._items) == self._count:
            self._finish()
            return
        self._send(MissionRequest(len(self._items), self.mission_type, True))
        self._deadline = now + self.timeouts.item

    def _on_ack(self, msg: MissionAck, peer: Peer, now: float) -> None:
        if msg.result in (Result.ACCEPTED, Result.INVALID_SEQUENCE):
            return
        self._fail_on_ack(msg.result)

    def _finish(self) -> None:
        self._send(MissionAck(int(Result.ACCEPTED), self.mission_type))
        self.state = DownloaderState.DONE
        self._deadline = None
        self._events.append(DownloadComplete(self.mission_type, tuple(self._items)))

    def _timer(self, now: float) -> None:
        if self.state not in (DownloaderState.LISTING, DownloaderState.RECEIVING):
            self._deadline = None
            return
        if self._retries >= self.timeouts.retries:
            what = (
                "no MISSION_COUNT"
                if self.state is DownloaderState.LISTING
                else (f"item {len(self._items)} never arrived")
            )
            self._fail(f"timeout: {what} after {self._retries} retries", None, True)
            return
        self._retries += 1
        if self.state is DownloaderState.LISTING:
            self._send(MissionRequestList(self.mission_type))
            self._deadline = now + self.timeouts.ack
        else:
            self._send(MissionRequest(len(self._items), self.mission_type, True))
            self._deadline = now + self.timeouts.item


# --------------------------------------------------------------------------- tables
def _table(states: type[Enum], handlers: dict[type, str], default: str = "_ignore") -> dict:
    return {(s, t): handlers.get(t, default) for s in states for t in MESSAGE_TYPES}


def _uploader_table() -> dict:
    t = _table(UploaderState, {})
    for s in (UploaderState.COUNTING, UploaderState.SENDING):
        t[(s, MissionRequest)] = "_on_request"
        t[(s, MissionAck)] = "_on_ack"
    return t


def _downloader_table() -> dict:
    t = _table(DownloaderState, {})
    for s in (DownloaderState.LISTING, DownloaderState.RECEIVING):
        t[(s, MissionCount)] = "_on_count"
        t[(s, MissionItemMsg)] = "_on_item"
        t[(s, MissionAck)] = "_on_ack"
    return t


def to_dot(machine: str) -> str:
    """Graphviz ``dot`` text of one machine's table (ignored messages left out), for docs."""
    lines = [f"digraph {machine} {{", "  rankdir=LR;"]
    for (state, mtype), handler in TRANSITIONS[machine].items():
        if handler != "_ignore":
            lines.append(
                f'  "{state.value}" -> "{state.value}" [label="{mtype.__name__} / {handler}"];'
            )
    lines.append("}")
    return "\n".join(lines) + "\n"


#: ``TRANSITIONS[machine][(state, message type)]`` → handler method name. Every
#: (state, type) pair is present; ``"_ignore"`` means the message is dropped in that state.
TRANSITIONS: dict[str, dict[tuple[Enum, type], str]] = {
    "server": _table(
        ServerState,
        {
            MissionCount: "_on_count",
            MissionItemMsg: "_on_item",
            MissionRequestList: "_on_request_list",
            MissionRequest: "_on_request",
            MissionAck: "_on_ack",
            MissionClearAll: "_on_clear",
            MissionSetCurrent: "_on_set_current",
        },
    ),
    "uploader": _uploader_table(),
    "downloader": _downloader_table(),
}
