"""Refinement's stopping criterion: "a sufficient frequency of rejection" (paper §1.3).

Refinement stops once the last ``window`` attempts hold at least ``rate × window``
rejections (the window must be full first), or at the iteration cap, which the loop
itself enforces.
"""

from __future__ import annotations

import numpy as np

__all__ = ["RejectionWindow"]


class RejectionWindow:
    """Sliding record of the last ``window`` attempts (True = rejected)."""

    def __init__(self, window: int, rate: float) -> None:
        if window < 1:
            raise ValueError("window must be >= 1")
        if not 0.0 < rate <= 1.0:
            raise ValueError("rate must be in (0, 1]")
        self._ring = np.zeros(window, dtype=bool)
        self._count = 0
        self._rejected = 0
        self._needed = rate * window

    def push(self, rejected: bool) -> None:
        """Record one attempt."""
        k = self._count % len(self._ring)
        self._rejected += int(rejected) - int(self._ring[k])
        self._ring[k] = rejected
        self._count += 1

    def should_stop(self) -> bool:
        """True once the window is full and its rejected fraction reaches the rate."""
        return self._count >= len(self._ring) and self._rejected >= self._needed - 1e-9
