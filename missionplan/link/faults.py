"""Seeded fault injection for datagrams: loss, duplication, reordering, delay.

Pure (no clock, no sockets): :meth:`FaultInjector.push` takes a datagram and ``now``;
:meth:`FaultInjector.pop_due` returns the datagrams whose release time has come;
:meth:`FaultInjector.deadline` is the next release time. One injector per direction; each
draws from its own ``numpy.random.Generator`` so runs are reproducible from one seed.

Decisions: a duplicated datagram is released twice at the same time; a reordered datagram is
held ``reorder_hold`` seconds (default 5 ms, or twice ``delay`` if larger) so that later ones
overtake it; ``delay`` applies to every datagram. Loss is drawn first: a lost datagram is
neither duplicated nor delayed.
"""

from __future__ import annotations

import heapq
from dataclasses import dataclass
from typing import Generic, TypeVar

import numpy as np

__all__ = ["FaultConfig", "FaultInjector", "NO_FAULTS"]

T = TypeVar("T")


@dataclass(frozen=True, slots=True)
class FaultConfig:
    """Probabilities (0..1) and fixed delay (s) applied to one direction of a link."""

    loss: float = 0.0
    duplicate: float = 0.0
    reorder: float = 0.0
    delay: float = 0.0
    reorder_hold: float = 0.005

    def __post_init__(self) -> None:
        for name in ("loss", "duplicate", "reorder"):
            v = getattr(self, name)
            if not 0.0 <= v <= 1.0:
                raise ValueError(f"{name} must be in [0, 1], got {v}")
        if self.delay < 0 or self.reorder_hold < 0:
            raise ValueError("delay and reorder_hold must be >= 0")

    @property
    def active(self) -> bool:
        """True when any fault or delay is configured."""
        return bool(self.loss or self.duplicate or self.reorder or self.delay)


NO_FAULTS = FaultConfig()


class FaultInjector(Generic[T]):
    """Queue of datagrams (any payload type) with seeded faults applied on entry."""

    def __init__(self, config: FaultConfig, rng: np.random.Generator) -> None:
        self.config = config
        self.rng = rng
        self._heap: list[tuple[float, int, T]] = []
        self._n = 0
        self.dropped = 0
        self.duplicated = 0
        self.reordered = 0

    def push(self, datagram: T, now: float) -> None:
        """Enqueue ``datagram`` sent at ``now`` (it may be dropped or duplicated)."""
        c = self.config
        if not c.active:
            self._put(now, datagram)
            return
        u = self.rng.random(3)
        if u[0] < c.loss:
            self.dropped += 1
            return
        t = now + c.delay
        if u[2] < c.reorder:
            self.reordered += 1
            t += max(c.reorder_hold, 2 * c.delay)
        self._put(t, datagram)
        if u[1] < c.duplicate:
            self.duplicated += 1
            self._put(t, datagram)

    def _put(self, t: float, datagram: T) -> None:
        heapq.heappush(self._heap, (t, self._n, datagram))
        self._n += 1

    def pop_due(self, now: float) -> list[T]:
        """Datagrams released at or before ``now``, in release order."""
        out: list[T] = []
        while self._heap and self._heap[0][0] <= now:
            out.append(heapq.heappop(self._heap)[2])
        return out

    def deadline(self) -> float | None:
        """Release time of the next held datagram, or ``None``."""
        return self._heap[0][0] if self._heap else None
