"""Log-log slopes of timings: how fast each stage's cost grows with problem size."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

__all__ = ["loglog_slope", "nlogn_slope", "FASTER_MARGIN"]

# A stage "grows faster than n log n" when its fitted slope exceeds the n log n slope over
# the same range by more than this; timings of a few ms are noisy, so a margin avoids
# flagging jitter.
FASTER_MARGIN = 0.25


def loglog_slope(n: Sequence[float], t: Sequence[float]) -> float:
    """Least-squares slope b of log t = a + b log n over points with n, t > 0.

    NaN when fewer than two distinct sizes have a positive time. ``b ≈ 1`` is linear,
    ``b ≈ 2`` quadratic.
    """
    x = np.asarray(n, dtype=float)
    y = np.asarray(t, dtype=float)
    ok = (x > 0) & (y > 0) & np.isfinite(y)
    if len(np.unique(x[ok])) < 2:
        return math.nan
    b, _a = np.polyfit(np.log(x[ok]), np.log(y[ok]), 1)
    return float(b)


def nlogn_slope(n: Sequence[float]) -> float:
    """The log-log slope that n log n itself has over the sizes ``n`` (a bit above 1)."""
    x = np.asarray([v for v in n if v > 1], dtype=float)
    return loglog_slope(x, x * np.log(x))
