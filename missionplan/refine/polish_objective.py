"""The acceptance rule of the polish local search: a strictly lower (max λ_i, Σ λ_i).

Not in the paper. The paper's objective is the longest path max_i λ_i (§1.1); its
refinement accepts "more equal" pairs. Polish compares whole plans lexicographically:
first the longest route, then the total length (so a move on routes that are not the
longest is taken when it shortens the fleet's total flying without touching the max).

Gap filled, tolerance: a move is improving when it lowers the max by more than
``REL_TOL × max``, or keeps the max *not above* its current value (no tolerance upwards,
so polish can never lengthen the longest route, not even by rounding) and lowers the sum
by more than ``REL_TOL × sum``. Every accepted move lowers the objective by a finite
amount, so the search terminates; NaN or ``inf`` candidates (a move through a missing
FPG leg) compare false and are never accepted.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

__all__ = ["REL_TOL", "improves", "others_max", "best_candidate", "best_masked"]

REL_TOL = 1e-9
"""Relative improvement a move must make on max λ (or, at equal max, on Σ λ)."""


def improves(
    m_old: float, s_old: float, m_new: np.ndarray | float, s_new: np.ndarray | float
) -> np.ndarray:
    """Elementwise: does (``m_new``, ``s_new``) strictly beat (``m_old``, ``s_old``)?

    See the module docstring for the rule; NaN candidates give ``False``.
    """
    with np.errstate(invalid="ignore"):
        lower_max = np.asarray(m_new) < m_old - REL_TOL * m_old
        lower_sum = (np.asarray(m_new) <= m_old) & (np.asarray(s_new) < s_old - REL_TOL * s_old)
    return lower_max | lower_sum


def others_max(lengths: np.ndarray, a: int) -> np.ndarray:
    """``out[b]`` = max λ over the routes other than ``a`` and ``b`` (−inf if none).

    What the longest route is after a move that changes only routes ``a`` and ``b``;
    computed for every ``b`` at once from the two largest lengths without ``a``.
    ``out[a]`` is the max over routes other than ``a``.
    """
    m = len(lengths)
    rest = np.asarray(lengths, dtype=float).copy()
    rest[a] = -np.inf
    if m < 2:
        return np.full(m, -np.inf)
    top = np.argsort(-rest, kind="stable")[:2]
    out = np.full(m, rest[top[0]])
    out[top[0]] = rest[top[1]]
    out[a] = rest[top[0]]
    return out


def best_candidate(mask: np.ndarray, m_new: np.ndarray, s_new: np.ndarray) -> int | None:
    """Flat index of the improving candidate with the lowest (max, sum), or ``None``.

    Ties go to the lowest flat index (``argmin``), which keeps polish deterministic.
    """
    if not mask.any():
        return None
    mm = np.where(mask, m_new, np.inf).ravel()
    lowest = mm.min()
    ss = np.where(mm == lowest, np.asarray(np.broadcast_to(s_new, mask.shape)).ravel(), np.inf)
    return int(np.argmin(ss))


def best_masked(
    maybe: np.ndarray,
    evaluate: Callable[[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]],
    m_old: float,
    s_old: float,
) -> int | None:
    """Best improving candidate among those ``maybe`` admits, as a flat index.

    ``maybe`` is a cheap 2-D necessary test computed on every candidate (a superset of
    the improving ones: e.g. "the receiving route stays at most the current max");
    ``evaluate(rows, cols)`` returns the exact (max λ, Σ λ) of just the survivors, on
    which :func:`improves` and :func:`best_candidate` decide. Same answer as evaluating
    everything, for a fraction of the array work.
    """
    idx = np.flatnonzero(maybe)
    if idx.size == 0:
        return None
    rows, cols = np.unravel_index(idx, maybe.shape)
    m_new, s_new = evaluate(rows, cols)
    k = best_candidate(improves(m_old, s_old, m_new, s_new), m_new, s_new)
    return None if k is None else int(idx[k])
