"""GCS-side driver: a pymavlink ``mavutil`` connection feeding the pure mission machines.

``mavutil.mavlink_connection(CONN, source_system=255, source_component=190)`` owns the
transport (``udpout:``, ``udpin:``, ``tcp:``, serial: what makes this work against SITL and
real links; the string is checked first by :func:`~missionplan.link.conn.parse_conn`, and a
serial ``DEVICE,BAUD`` is opened at that baud); bytes go through :class:`~missionplan.link.codec.Codec` (garbage tolerance,
signing) into :class:`MissionUploader` / :class:`MissionDownloader`, re-armed on their
``deadline()``, the way aioquic's ``transmit()`` does. The GCS sends its own HEARTBEAT at
1 Hz (MAV_TYPE_GCS) so ``udpin``-style vehicles, and the mock, learn its address.
"""

from __future__ import annotations

import contextlib
import select
import time
from collections.abc import Callable
from typing import Any

from pymavlink import mavutil  # MAVLINK20 set in missionplan.link

from missionplan.errors import LinkError
from missionplan.link.codec import Codec, Decoded, mavlink2
from missionplan.link.conn import parse_conn
from missionplan.link.mission_protocol import (
    DownloadComplete,
    DownloadFailed,
    MissionDownloader,
    MissionUploader,
    Peer,
    Timeouts,
    UploadComplete,
    UploadFailed,
)
from missionplan.missions.items import MissionItem

__all__ = ["GcsLink", "FIRMWARE_BY_AUTOPILOT", "ProgressFn", "TransferError"]

FIRMWARE_BY_AUTOPILOT: dict[int, str] = {3: "ardupilot", 12: "px4"}
_CMD_REQUEST_MESSAGE = 512
_MSG_HOME_POSITION = 242
_ACK_WAIT = frozenset({0, 5})  # ACCEPTED (HOME_POSITION follows), IN_PROGRESS
ProgressFn = Callable[[str, int, int], None]


class TransferError(LinkError):
    """An upload or download failed; ``result`` is the MAV_MISSION_RESULT if any."""

    def __init__(self, message: str, result: int | None = None) -> None:
        super().__init__(message)
        self.result = result


class GcsLink:
    """One connection to one vehicle (``sysid``), sysid 255 / compid 190 by default."""

    def __init__(
        self,
        conn: str,
        sysid: int,
        *,
        signing_key: bytes | None = None,
        timeouts: Timeouts | None = None,
        source_system: int = 255,
        source_component: int = 190,
    ) -> None:
        self.conn_str = conn
        self.sysid = sysid
        self.timeouts = timeouts or Timeouts()
        try:
            parsed = parse_conn(conn)
        except ValueError as exc:
            raise LinkError(str(exc)) from None
        extra = {} if parsed.baud is None else {"baud": parsed.baud}
        device = parsed.device if parsed.kind == "serial" else parsed.text
        try:
            self.conn = mavutil.mavlink_connection(
                device, source_system=source_system, source_component=source_component, **extra
            )
        except Exception as exc:
            raise LinkError(f"cannot open link {conn!r}: {exc}") from exc
        datagrams = type(self.conn).__name__ == "mavudp"
        self.codec = Codec(
            source_system, source_component, signing_key=signing_key, datagrams=datagrams
        )
        self.signing = signing_key is not None
        self.datagrams_in = 0
        self.heard_sysids: set[int] = set()
        self.vehicle: Peer | None = None
        self.firmware: str | None = None
        self.autopilot: int | None = None
        self.mav_type: int | None = None
        self._next_beat = 0.0

    # ------------------------------------------------------------------ I/O
    def _send(self, msg: Any, peer: Peer | None) -> None:
        self.conn.write(self.codec.encode(msg, peer))

    def _heartbeat(self, now: float) -> None:
        if now >= self._next_beat:
            self._next_beat = now + 1.0
            hb = mavlink2.MAVLink_heartbeat_message(
                mavlink2.MAV_TYPE_GCS, mavlink2.MAV_AUTOPILOT_INVALID, 0, 0, 0, 3
            )
            self._send(hb, None)

    def _pump(self, timeout: float) -> list[Decoded]:
        """Wait up to ``timeout`` s for data; return the decoded messages from our vehicle."""
        fd = getattr(self.conn, "fd", None)
        if fd is not None:
            with contextlib.suppress(OSError, ValueError):
                select.select([fd], [], [], max(0.0, timeout))
        else:  # pragma: no cover - connections without a selectable fd
            time.sleep(min(timeout, 0.01))
        out: list[Decoded] = []
        while True:
            try:
                data = self.conn.recv()
            except OSError:
                data = b""
            if not data:
                return out
            if isinstance(data, str):
                data = data.encode("latin-1")
            self.datagrams_in += 1
            decoded = self.codec.decode(bytes(data))
            self.heard_sysids.update(d.peer.sysid for d in decoded)
            out.extend(d for d in decoded if d.peer.sysid == self.sysid)

    def signing_hint(self) -> str:
        """Why nothing usable may have arrived, as ``"; ..."`` (or ``""``), for error texts.

        Signing problems look like a dead link (the receiver drops every packet silently),
        so the error says what the codec saw: packets rejected for their signature, a key
        given but nothing valid received, a vehicle that signs while we do not, or other
        sysids heard instead.
        """
        st = self.codec.stats
        if st.unsigned_rejected:
            return (
                f"; {st.unsigned_rejected} packet(s) were rejected as unsigned or signed "
                "with another key: is the --signing-key right?"
            )
        if self.signing and st.messages == 0:
            return (
                "; a signing key was given and no valid packet arrived: is the --signing-key "
                "right (and does the vehicle use signing)?"
            )
        if not self.signing and st.signed:
            return "; the vehicle signs its messages and may ignore ours: pass --signing-key"
        others = sorted(self.heard_sysids - {self.sysid})
        if others:
            return f"; heard sysid {', '.join(map(str, others))} instead: is the sysid right?"
        if self.datagrams_in == 0:
            return (
                "; nothing was received (is a vehicle on that link, and does it need "
                "--signing-key?)"
            )
        return ""

    # ------------------------------------------------------------------ API
    def wait_heartbeat(self, timeout: float = 10.0) -> str:
        """Wait for the vehicle's HEARTBEAT; returns its firmware (``"ardupilot"``/``"px4"``/``"generic"``)."""
        end = time.monotonic() + timeout
        while True:
            now = time.monotonic()
            if now >= end:
                raise LinkError(
                    f"no heartbeat from sysid {self.sysid} on {self.conn_str} within {timeout:g} s"
                    + self.signing_hint()
                )
            self._heartbeat(now)
            for d in self._pump(min(end - now, self._next_beat - now, 0.2)):
                m = d.raw
                # The flight controller: not a GCS, not a component without an autopilot
                # (cameras, companions share the sysid with MAV_AUTOPILOT_INVALID).
                if (
                    m.get_type() == "HEARTBEAT"
                    and int(m.type) != mavlink2.MAV_TYPE_GCS
                    and int(m.autopilot) != mavlink2.MAV_AUTOPILOT_INVALID
                ):
                    self.vehicle = Peer(d.peer.sysid, d.peer.compid, 2)
                    self.mav_type = int(m.type)
                    self.autopilot = int(m.autopilot)
                    self.firmware = FIRMWARE_BY_AUTOPILOT.get(self.autopilot, "generic")
                    return self.firmware

    def _run(self, machine: Any, done: type, progress: ProgressFn | None, stage: str) -> Any:
        """Drive ``machine`` until it emits its ``done`` event (a ``*Complete``); return it.

        A failure event (``UploadFailed`` / ``DownloadFailed``) is raised as
        :class:`TransferError`, with a signing hint when the vehicle went silent.
        """
        while True:
            now = time.monotonic()
            for o in machine.pop_outgoing():
                self._send(o.msg, o.peer)
            for ev in machine.pop_events():
                if isinstance(ev, UploadFailed | DownloadFailed):
                    raise TransferError(ev.reason + self._timeout_hint(ev.result), ev.result)
                if isinstance(ev, done):
                    return ev
            if progress is not None:
                progress(stage, *machine.progress)
            self._heartbeat(now)
            dl = machine.deadline()
            wait = min((dl - now) if dl is not None else 0.2, self._next_beat - now, 0.2)
            for d in self._pump(wait):
                machine.receive(d.msg, d.peer, time.monotonic())
            machine.on_timer(time.monotonic())

    def _need_vehicle(self) -> Peer:
        if self.vehicle is None:
            raise LinkError("call wait_heartbeat() first")
        return self.vehicle

    def upload(
        self,
        items: tuple[MissionItem, ...],
        mission_type: int,
        progress: ProgressFn | None = None,
    ) -> int:
        """Upload ``items`` (empty = clear) of ``mission_type``; returns the count.

        Raises :class:`TransferError` (with the MAV_MISSION_RESULT) on failure.
        """
        m = MissionUploader(self._need_vehicle(), self.timeouts)
        m.start_upload_of_type(tuple(items), mission_type, time.monotonic())
        return self._run(m, UploadComplete, progress, "upload").count

    def download(
        self, mission_type: int, progress: ProgressFn | None = None
    ) -> tuple[MissionItem, ...]:
        """Download the vehicle's list of ``mission_type``."""
        m = MissionDownloader(self._need_vehicle(), self.timeouts)
        m.start_download(mission_type, time.monotonic())
        return self._run(m, DownloadComplete, progress, "download").items

    def request_home(self, timeout: float = 1.5, tries: int = 3) -> tuple[int, int, float] | None:
        """Ask for HOME_POSITION (MAV_CMD_REQUEST_MESSAGE 512, param1 = 242).

        Returns ``(lat degE7, lon degE7, alt m AMSL)``, or ``None`` when the vehicle
        refuses the command or stays silent for ``timeout`` s (sent ``tries`` times, the
        confirmation field counting up as the command protocol asks).
        """
        v = self._need_vehicle()
        per_try = timeout / max(tries, 1)
        for attempt in range(max(tries, 1)):
            cmd = mavlink2.MAVLink_command_long_message(
                v.sysid, v.compid, _CMD_REQUEST_MESSAGE, attempt, _MSG_HOME_POSITION,
                0, 0, 0, 0, 0, 0,
            )  # fmt: skip
            self._send(cmd, None)
            end = time.monotonic() + per_try
            while (now := time.monotonic()) < end:
                self._heartbeat(now)
                for d in self._pump(min(end - now, 0.1)):
                    m = d.raw
                    t = m.get_type()
                    if t == "HOME_POSITION":
                        return (int(m.latitude), int(m.longitude), int(m.altitude) / 1000.0)
                    if (
                        t == "COMMAND_ACK"
                        and int(m.command) == _CMD_REQUEST_MESSAGE
                        and int(m.result) not in _ACK_WAIT
                    ):
                        return None
        return None

    def _timeout_hint(self, result: int | None) -> str:
        """A signing hint for timeouts (no MAV_MISSION_RESULT): the vehicle went silent."""
        if result is not None:
            return ""
        st = self.codec.stats
        if st.unsigned_rejected or (not self.signing and st.signed):
            return self.signing_hint()
        return ""

    def close(self) -> None:
        with contextlib.suppress(Exception):
            self.conn.close()

    def __enter__(self) -> GcsLink:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
