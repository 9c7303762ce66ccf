"""Mock autopilots on UDP: N vehicles, one :class:`MissionServer` each, one select loop.

Vehicle ``i`` (1-based) has sysid ``i``, compid 1 and listens on ``host:base_port+i-1``
(``base_port=0``: free ports). It answers whoever sends to it (like ``udpin``), so a GCS on
``udpout:127.0.0.1:PORT`` works; it sends HEARTBEAT at 1 Hz (MAV_AUTOPILOT_ARDUPILOTMEGA 3
or PX4 12) and MISSION_CURRENT at 1 Hz to every peer it has heard, answers
MAV_CMD_REQUEST_MESSAGE(HOME_POSITION) with its home, and MAV_CMD_REQUEST_MESSAGE
(AUTOPILOT_VERSION) and MAV_CMD_REQUEST_AUTOPILOT_CAPABILITIES with capabilities MISSION_INT | MISSION_FENCE | MISSION_RALLY | MAVLINK2 plus COMMAND_ACK (fact
sheet gotcha 13), and maps MAV_CMD_DO_SET_MISSION_CURRENT / MISSION_SET_CURRENT to the
server. Faults (:mod:`missionplan.link.faults`) are seeded and applied per direction.

``--save DIR``: after each accepted upload, ``DIR/sysid-<i>-<mission|fence|rally>.json`` is
written atomically (temp file + ``os.replace``) as ``{"format": "missionplan.saved",
"version": 1, "sysid", "firmware", "mission_type", "items": [MissionItem.to_json()...]}``
holding the items as a download would return them (decision: the vehicle's view, so
ArduPilot's seq 0 is its home).

With ``signing_key``, packets that are unsigned or signed with another key are dropped and
counted (``stats["unsigned_rejected"]``); the first from each sender is logged as a
``signing_rejected`` event and the ``stop`` event carries the count.

Decision: the mock's server uses a 0.25 s re-request interval and 20 retries (≈ 5 s, PX4's
protocol timeout) rather than the spec's 5, so a 20 %-loss link does not cancel uploads.
"""

from __future__ import annotations

import json
import os
import threading
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any, TextIO

import numpy as np

from missionplan.link.codec import Codec, mavlink2
from missionplan.link.faults import NO_FAULTS, FaultConfig, FaultInjector
from missionplan.link.mission_protocol import (
    CurrentChanged,
    MissionCleared,
    MissionServer,
    MissionSetCurrent,
    MissionStored,
    Peer,
    Timeouts,
    UploadAborted,
)
from missionplan.link.udp import Address, UdpSocket, wait_readable
from missionplan.missions.items import FENCE, MISSION, RALLY, MissionItem

__all__ = ["MockVehicle", "MockFleet", "AUTOPILOT_IDS", "CAPABILITIES", "MOCK_TIMEOUTS"]

AUTOPILOT_IDS: dict[str, int] = {"ardupilot": 3, "px4": 12}
CAPABILITIES = (
    mavlink2.MAV_PROTOCOL_CAPABILITY_MISSION_INT
    | mavlink2.MAV_PROTOCOL_CAPABILITY_MISSION_FENCE
    | mavlink2.MAV_PROTOCOL_CAPABILITY_MISSION_RALLY
    | mavlink2.MAV_PROTOCOL_CAPABILITY_MAVLINK2
)
MOCK_TIMEOUTS = Timeouts(ack=1.5, item=0.25, retries=20)
_TYPE_NAMES = {MISSION: "mission", FENCE: "fence", RALLY: "rally"}
_DEFAULT_HOME = (473977420, 85455940, 488.0)
_CMD_REQUEST_MESSAGE = 512
_CMD_REQUEST_CAPABILITIES = 520
_MSG_HOME_POSITION = 242
_CMD_SET_MISSION_CURRENT = 224


class MockVehicle:
    """One simulated autopilot; driven by :class:`MockFleet`'s loop (not thread-safe)."""

    def __init__(
        self,
        sysid: int,
        sock: UdpSocket,
        *,
        firmware: str = "ardupilot",
        rng: np.random.Generator,
        faults_in: FaultConfig = NO_FAULTS,
        faults_out: FaultConfig = NO_FAULTS,
        max_items: int = 65535,
        timeouts: Timeouts = MOCK_TIMEOUTS,
        home: tuple[int, int, float] = _DEFAULT_HOME,
        signing_key: bytes | None = None,
        save_dir: Path | None = None,
        log: TextIO | None = None,
        log_lock: threading.Lock | None = None,
    ) -> None:
        self.sysid = sysid
        self.compid = 1
        self.sock = sock
        self.firmware = firmware
        self.codec = Codec(sysid, 1, signing_key=signing_key)
        self.server = MissionServer(firmware, home=home, max_items=max_items, timeouts=timeouts)
        rin, rout = rng.spawn(2)
        self._in: FaultInjector[tuple[bytes, Address]] = FaultInjector(faults_in, rin)
        self._out: FaultInjector[tuple[bytes, Address]] = FaultInjector(faults_out, rout)
        self._addrs: dict[Address, float] = {}
        self._peer_addr: dict[tuple[int, int], Address] = {}
        self._unsigned_from: set[Address] = set()
        self._next_beat = 0.0
        self.save_dir = save_dir
        self._log = log
        self._log_lock = log_lock or threading.Lock()
        self.uploads_accepted = 0
        self.uploads_aborted: list[int] = []
        self.datagrams_in = 0

    # ---------------------------------------------------------------- state (any thread)
    @property
    def port(self) -> int:
        return self.sock.port

    @property
    def mission(self) -> tuple[MissionItem, ...]:
        """Mission items as a download returns them."""
        return self.server.items(MISSION)

    @property
    def fence(self) -> tuple[MissionItem, ...]:
        return self.server.items(FENCE)

    @property
    def rally(self) -> tuple[MissionItem, ...]:
        return self.server.items(RALLY)

    @property
    def stats(self) -> dict[str, int]:
        """Codec and fault counters (dropped garbage, rejected unsigned, injected faults)."""
        s = self.codec.stats
        return {
            "messages": s.messages,
            "bad_data": s.bad_data,
            "other_target": s.other_target,
            "mavlink1": s.mavlink1,
            "unsigned_rejected": s.unsigned_rejected,
            "datagrams_in": self.datagrams_in,
            "dropped": self._in.dropped + self._out.dropped,
            "duplicated": self._in.duplicated + self._out.duplicated,
            "reordered": self._in.reordered + self._out.reordered,
            "uploads_accepted": self.uploads_accepted,
        }

    # ---------------------------------------------------------------- driving
    def on_datagram(self, data: bytes, addr: Address, now: float) -> None:
        """A datagram arrived from ``addr`` (passes through the inbound fault injector)."""
        self.datagrams_in += 1
        self._in.push((data, addr), now)

    def deadline(self) -> float:
        """Next time :meth:`step` has work (never later than the next heartbeat)."""
        ds = [self._next_beat, self._in.deadline(), self._out.deadline(), self.server.deadline()]
        return min(d for d in ds if d is not None)

    def step(self, now: float) -> None:
        """Process due inbound datagrams, timers and heartbeats; release due outbound."""
        for data, addr in self._in.pop_due(now):
            rejected = self.codec.stats.unsigned_rejected
            decoded = self.codec.decode(data)
            if self.codec.stats.unsigned_rejected > rejected and addr not in self._unsigned_from:
                # Once per sender: a GCS without (or with another) key looks like a dead link.
                self._unsigned_from.add(addr)
                self._event(
                    now,
                    "signing_rejected",
                    address=f"{addr[0]}:{addr[1]}",
                    hint="unsigned or signed with another key; check --signing-key",
                )
            if decoded and addr not in self._addrs:
                # Only a sender of valid (and, with signing, signed) MAVLink becomes a peer.
                self._event(now, "peer", address=f"{addr[0]}:{addr[1]}")
                self._next_beat = now  # greet a new GCS at once
            if decoded:
                self._addrs[addr] = now
            for d in decoded:
                self._peer_addr[(d.peer.sysid, d.peer.compid)] = addr
                self._dispatch(d.msg, d.peer, addr, now)
        self.server.on_timer(now)
        self._flush(now)
        if now >= self._next_beat:
            self._next_beat = now + 1.0
            hb = mavlink2.MAVLink_heartbeat_message(
                mavlink2.MAV_TYPE_QUADROTOR, AUTOPILOT_IDS[self.firmware], 0, 0, 4, 3
            )
            cur = self.server.mission_current()
            for addr in list(self._addrs):
                self._send_raw(hb, None, addr, now)
                self._send_raw(self.codec_current(cur), None, addr, now)
        for data, addr in self._out.pop_due(now):
            self.sock.sendto(data, addr)

    def codec_current(self, cur: Any) -> Any:
        return mavlink2.MAVLink_mission_current_message(cur.seq, cur.total, cur.mission_state, 0)

    def _send_raw(self, msg: Any, peer: Peer | None, addr: Address, now: float) -> None:
        self._out.push((self.codec.encode(msg, peer), addr), now)

    def _dispatch(self, msg: Any, peer: Peer, addr: Address, now: float) -> None:
        if isinstance(msg, mavlink2.MAVLink_message):
            if msg.get_type() == "COMMAND_LONG":
                self._on_command(msg, peer, addr, now)
            return
        self.server.receive(msg, peer, now)

    def _on_command(self, m: Any, peer: Peer, addr: Address, now: float) -> None:
        cmd = int(m.command)
        result = mavlink2.MAV_RESULT_ACCEPTED
        if cmd == _CMD_REQUEST_MESSAGE and int(m.param1) == _MSG_HOME_POSITION:
            lat, lon, alt = self.server.home
            hp = mavlink2.MAVLink_home_position_message(
                lat, lon, int(round(alt * 1000)), 0.0, 0.0, 0.0, [1.0, 0.0, 0.0, 0.0], 0, 0, 0
            )
            self._send_raw(hp, peer, addr, now)
        elif (
            cmd == _CMD_REQUEST_MESSAGE and int(m.param1) == 148
        ) or cmd == _CMD_REQUEST_CAPABILITIES:
            av = mavlink2.MAVLink_autopilot_version_message(
                CAPABILITIES, 0, 0, 0, 0, [0] * 8, [0] * 8, [0] * 8, 0, 0, self.sysid
            )
            self._send_raw(av, peer, addr, now)
        elif cmd == _CMD_SET_MISSION_CURRENT:
            self.server.receive(MissionSetCurrent(int(m.param1)), peer, now)
        else:
            result = mavlink2.MAV_RESULT_UNSUPPORTED
        ack = mavlink2.MAVLink_command_ack_message(cmd, result, 0, 0, peer.sysid, peer.compid)
        self._send_raw(ack, peer, addr, now)

    def _flush(self, now: float) -> None:
        for o in self.server.pop_outgoing():
            addr = self._peer_addr.get((o.peer.sysid, o.peer.compid))
            if addr is not None:
                self._send_raw(o.msg, o.peer, addr, now)
        for ev in self.server.pop_events():
            if isinstance(ev, MissionStored):
                self.uploads_accepted += 1
                self._save(ev)
                self._event(
                    now,
                    "stored",
                    type=_TYPE_NAMES[ev.mission_type],
                    count=len(ev.items),
                    gcs=[ev.peer.sysid, ev.peer.compid],
                )
            elif isinstance(ev, UploadAborted):
                self.uploads_aborted.append(ev.result)
                self._event(
                    now, "upload_aborted", type=_TYPE_NAMES.get(ev.mission_type), result=ev.result
                )
            elif isinstance(ev, MissionCleared):
                self._event(now, "cleared", type=_TYPE_NAMES.get(ev.mission_type))
            elif isinstance(ev, CurrentChanged):
                self._event(now, "current", seq=ev.seq)

    def _save(self, ev: MissionStored) -> None:
        if self.save_dir is None:
            return
        name = _TYPE_NAMES[ev.mission_type]
        doc = {
            "format": "missionplan.saved",
            "version": 1,
            "sysid": self.sysid,
            "firmware": self.firmware,
            "mission_type": name,
            "items": [it.to_json() for it in ev.items],
        }
        path = self.save_dir / f"sysid-{self.sysid}-{name}.json"
        tmp = path.with_suffix(f".json.tmp{os.getpid()}")
        tmp.write_text(json.dumps(doc, indent=1, allow_nan=False) + "\n")
        os.replace(tmp, path)

    def _event(self, now: float, event: str, **fields: Any) -> None:
        if self._log is None:
            return
        rec = {"t": round(time.time(), 6), "sysid": self.sysid, "event": event, **fields}
        with self._log_lock:
            self._log.write(json.dumps(rec) + "\n")
            self._log.flush()


class MockFleet:
    """N mock vehicles in one background thread; a context manager.

    Parameters
    ----------
    n:
        Number of vehicles (sysids 1..n).
    base_port:
        Vehicle i listens on ``base_port + i - 1``; 0 picks free ports.
    firmware:
        ``"ardupilot"`` / ``"px4"``, or one per vehicle.
    faults_in, faults_out:
        Fault injection towards / from the vehicles (seeded by ``seed``).
    Examples
    --------
    >>> with MockFleet(2, firmware="px4") as fleet:   # doctest: +SKIP
    ...     fleet.links          # ['udpout:127.0.0.1:40123', 'udpout:127.0.0.1:40124']
    ...     fleet.vehicle(1).mission
    """

    def __init__(
        self,
        n: int = 1,
        *,
        base_port: int = 0,
        host: str = "127.0.0.1",
        firmware: str | Sequence[str] = "ardupilot",
        faults_in: FaultConfig = NO_FAULTS,
        faults_out: FaultConfig = NO_FAULTS,
        seed: int = 0,
        max_items: int = 65535,
        timeouts: Timeouts = MOCK_TIMEOUTS,
        save_dir: str | os.PathLike[str] | None = None,
        signing_key: bytes | None = None,
        log_path: str | os.PathLike[str] | None = None,
        homes: Sequence[tuple[int, int, float]] | None = None,
    ) -> None:
        if n < 1:
            raise ValueError("need at least one vehicle")
        fws = [firmware] * n if isinstance(firmware, str) else list(firmware)
        if len(fws) != n or any(f not in AUTOPILOT_IDS for f in fws):
            raise ValueError(f"firmware must be ardupilot/px4 (one or {n}), got {firmware!r}")
        self.host = host
        self.signing = signing_key is not None
        self._log: TextIO | None = open(log_path, "a") if log_path else None  # noqa: SIM115
        save = Path(save_dir) if save_dir else None
        if save is not None:
            save.mkdir(parents=True, exist_ok=True)
        rngs = np.random.default_rng(seed).spawn(n)
        lock = threading.Lock()
        self._vehicles: list[MockVehicle] = []
        try:
            for i in range(1, n + 1):
                sock = UdpSocket(host, base_port + i - 1 if base_port else 0)
                home = (
                    homes[i - 1]
                    if homes
                    else (_DEFAULT_HOME[0], _DEFAULT_HOME[1] + 1000 * (i - 1), _DEFAULT_HOME[2])
                )
                self._vehicles.append(
                    MockVehicle(
                        i,
                        sock,
                        firmware=fws[i - 1],
                        rng=rngs[i - 1],
                        faults_in=faults_in,
                        faults_out=faults_out,
                        max_items=max_items,
                        timeouts=timeouts,
                        home=home,
                        signing_key=signing_key,
                        save_dir=save,
                        log=self._log,
                        log_lock=lock,
                    )
                )
        except OSError:
            self.close()
            raise
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self.error: BaseException | None = None

    @property
    def ports(self) -> list[int]:
        return [v.port for v in self._vehicles]

    @property
    def links(self) -> list[str]:
        """pymavlink connection strings a GCS uses to reach each vehicle."""
        return [f"udpout:{self.host}:{p}" for p in self.ports]

    @property
    def vehicles(self) -> list[MockVehicle]:
        return list(self._vehicles)

    def vehicle(self, sysid: int) -> MockVehicle:
        """Vehicle by sysid (1-based)."""
        return self._vehicles[sysid - 1]

    def start(self) -> MockFleet:
        """Run the loop in a daemon thread."""
        if self._thread is None:
            self._thread = threading.Thread(
                target=self._run_safely, name="mock-fleet", daemon=True
            )
            self._thread.start()
        return self

    def _run_safely(self) -> None:
        try:
            self.run()
        except BaseException as exc:  # surfaced to tests via .error
            self.error = exc

    def run(self, duration: float | None = None) -> None:
        """The select loop, in the calling thread, until :meth:`stop` or ``duration`` s."""
        t0 = time.monotonic()
        socks = [v.sock for v in self._vehicles]
        by_sock = {id(v.sock): v for v in self._vehicles}
        for v in self._vehicles:
            v._event(t0, "start", port=v.port, firmware=v.firmware)
        deadlines = {id(v): 0.0 for v in self._vehicles}
        while not self._stop.is_set():
            now = time.monotonic()
            if duration is not None and now - t0 >= duration:
                break
            wake = min(deadlines.values())
            timeout = min(max(wake - now, 0.0), 0.1)
            if duration is not None:
                timeout = min(timeout, max(t0 + duration - now, 0.0))
            busy: set[int] = set()
            for s in wait_readable(socks, timeout):
                now = time.monotonic()
                veh = by_sock[id(s)]
                for data, addr in s.recv_all():
                    veh.on_datagram(data, addr, now)
                busy.add(id(veh))
            now = time.monotonic()
            # Step only vehicles with new datagrams or an expired deadline (cheap at scale).
            for v in self._vehicles:
                if id(v) in busy or deadlines[id(v)] <= now:
                    v.step(now)
                    deadlines[id(v)] = v.deadline()
        for v in self._vehicles:
            v._event(time.monotonic(), "stop", **v.stats)

    def request_stop(self) -> None:
        """Ask :meth:`run` to return soon; safe from signal handlers and other threads."""
        self._stop.set()

    def stop(self) -> None:
        """Stop the loop (thread joined) and close sockets and log."""
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout=5)
            self._thread = None
        self.close()

    def close(self) -> None:
        for v in self._vehicles:
            v.sock.close()
        if self._log is not None:
            self._log.close()
            self._log = None

    def __enter__(self) -> MockFleet:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.stop()
