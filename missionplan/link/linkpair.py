"""Wire a GCS machine to a vehicle machine in memory, with a fake clock and seeded faults.

The ``LinkPair`` of style-models §4 ("Protocol tests without sockets"): messages cross as
the protocol dataclasses themselves, through one :class:`FaultInjector` per direction, so
drops, duplicates, reordering and timeouts are deterministic. Time jumps straight to the
next deadline, so a run of seconds of protocol time takes milliseconds.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from missionplan.link.faults import FaultConfig, FaultInjector
from missionplan.link.mission_protocol import MissionServer, Outgoing, Peer

__all__ = ["LinkPair", "GCS_PEER", "VEHICLE_PEER", "LATENCY"]

GCS_PEER = Peer(255, 190)
VEHICLE_PEER = Peer(1, 1)
LATENCY = 0.001


class LinkPair:
    """``gcs`` ⇄ ``server`` with ``up`` (GCS→vehicle) and ``down`` faults.

    ``drop`` (optional) is called as ``drop(direction, msg)`` and drops the message when it
    returns True: for targeted faults ("lose exactly the final ACK").
    """

    def __init__(
        self,
        gcs: Any,
        server: MissionServer,
        *,
        up: FaultConfig | None = None,
        down: FaultConfig | None = None,
        seed: int = 0,
        drop: Callable[[str, Any], bool] | None = None,
        gcs_peer: Peer = GCS_PEER,
    ) -> None:
        self.gcs = gcs
        self.server = server
        self.gcs_peer = gcs_peer
        r1, r2 = np.random.default_rng(seed).spawn(2)
        self._up: FaultInjector[Any] = FaultInjector(up or FaultConfig(delay=LATENCY), r1)
        self._down: FaultInjector[Any] = FaultInjector(down or FaultConfig(delay=LATENCY), r2)
        self._drop = drop
        self.now = 0.0
        self.trace: list[tuple[float, str, Any]] = []
        self.gcs_events: list[Any] = []
        self.server_events: list[Any] = []

    def _move(self) -> None:
        for o in self.gcs.pop_outgoing():
            self._push("up", self._up, o)
        for o in self.server.pop_outgoing():
            self._push("down", self._down, o)
        self.gcs_events += self.gcs.pop_events()
        self.server_events += self.server.pop_events()

    def _push(self, direction: str, inj: FaultInjector[Any], o: Outgoing) -> None:
        self.trace.append((self.now, direction, o.msg))
        if self._drop is not None and self._drop(direction, o.msg):
            return
        inj.push(o, self.now)

    def step(self) -> bool:
        """Advance to the next deadline and deliver; False when nothing is pending."""
        self._move()
        ds = [
            d
            for d in (
                self.gcs.deadline(),
                self.server.deadline(),
                self._up.deadline(),
                self._down.deadline(),
            )
            if d is not None
        ]
        if not ds:
            return False
        self.now = max(self.now, min(ds))
        for o in self._up.pop_due(self.now):
            self.server.receive(o.msg, self.gcs_peer, self.now)
        for o in self._down.pop_due(self.now):
            self.gcs.receive(o.msg, VEHICLE_PEER, self.now)
        self.gcs.on_timer(self.now)
        self.server.on_timer(self.now)
        self._move()
        return True

    def run(self, until: tuple[type, ...], max_time: float = 600.0) -> Any:
        """Step until the GCS emits an event of a type in ``until``; returns it (or None)."""
        while self.now <= max_time and self._first(until) is None and self.step():
            pass
        return self._first(until)

    def _first(self, types: tuple[type, ...]) -> Any:
        """The first GCS event so far of a type in ``types``, or None."""
        return next((ev for ev in self.gcs_events if isinstance(ev, types)), None)

    def settle(self, max_time: float = 600.0) -> None:
        """Step until no timer or message is pending (both sides quiet)."""
        while self.now <= max_time and self.step():
            pass
