"""Within-route polish moves: 2-opt and or-opt, each scored in one numpy pass (not in the paper).

Both work on the route's own cost sub-matrix ``Q = D[P][:, P]`` (``Q[i, j]`` is the leg
cost between the route's i-th and j-th nodes), so every candidate's change of λ is a
sum of shifted slices of ``Q``, no Python loop over positions. Representation and
symmetry: :mod:`missionplan.refine.polish_paths`.
"""

from __future__ import annotations

import numpy as np

from missionplan.refine.polish_objective import best_candidate, improves, others_max
from missionplan.refine.polish_paths import Move, beats, oriented

__all__ = ["best_two_opt", "best_or_opt", "OR_OPT_MAX_CHAIN"]

OR_OPT_MAX_CHAIN = 3
"""Longest chain of targets or-opt moves (the brief: 1-3)."""


def _route_matrix(d: np.ndarray, p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    q = d[p][:, p]
    return q, np.diagonal(q, 1)  # legs[t] = Q[t, t+1], t = 0..k


def best_two_opt(
    d: np.ndarray, paths: list[np.ndarray], lengths: np.ndarray, r: int
) -> Move | None:
    """Best improving segment reversal ``P[i..j]`` (1 ≤ i < j ≤ k) inside route ``r``.

    Replaces legs (P[i-1], P[i]) and (P[j], P[j+1]) with (P[i-1], P[j]) and
    (P[i], P[j+1]); all (i, j) are scored as one k × k array.
    """
    p = paths[r]
    k = len(p) - 2
    if k < 2:
        return None
    q, legs = _route_matrix(d, p)
    with np.errstate(invalid="ignore"):
        delta = q[:k, 1 : k + 1] + q[1 : k + 1, 2 : k + 2] - legs[:k, None] - legs[None, 1 : k + 1]
    delta = np.where(np.triu(np.ones((k, k), dtype=bool), 1), delta, np.nan)
    flat = _pick(lengths, r, delta)
    if flat is None:
        return None
    i, j = (int(v) + 1 for v in np.unravel_index(flat, delta.shape))
    new = np.concatenate((p[:i], p[i : j + 1][::-1], p[j + 1 :]))
    return _move("two_opt", lengths, r, float(delta.flat[flat]), new)


def best_or_opt(
    d: np.ndarray, paths: list[np.ndarray], lengths: np.ndarray, r: int
) -> Move | None:
    """Best improving move of a chain of 1..3 targets elsewhere in route ``r``.

    For chain start i, length c and leg j (between P[j] and P[j+1], not touching the
    chain) the change is ``ins(j) − gain(i)``: gain = Q[i-1,i] + Q[i+c-1,i+c] − Q[i-1,i+c]
    (the chain's old neighbours rejoined), ins = Q[i,j] + Q[i+c-1,j+1] − Q[j,j+1], or
    the reversed chain's, whichever is lower.
    """
    p = paths[r]
    k = len(p) - 2
    if k < 2:
        return None
    q, legs = _route_matrix(d, p)
    j = np.arange(k + 1)
    best: Move | None = None
    for c in range(1, min(OR_OPT_MAX_CHAIN, k - 1) + 1):
        i = np.arange(1, k - c + 2)
        with np.errstate(invalid="ignore"):
            gain = q[i - 1, i] + q[i + c - 1, i + c] - q[i - 1, i + c]
            ins = q[1 : k - c + 2, : k + 1] + q[c : k + 1, 1:]
            if c > 1:
                ins = np.minimum(ins, q[c : k + 1, : k + 1] + q[1 : k - c + 2, 1:])
            delta = ins - legs[None, :] - gain[:, None]
        ok = (j[None, :] <= i[:, None] - 2) | (j[None, :] >= i[:, None] + c)
        delta = np.where(ok, delta, np.nan)
        flat = _pick(lengths, r, delta)
        if flat is None:
            continue
        row, jj = (int(v) for v in np.unravel_index(flat, delta.shape))
        start = row + 1
        chain = oriented(d, p[start : start + c], int(p[jj]), int(p[jj + 1]))
        rest = np.concatenate((p[:start], p[start + c :]))
        at = jj + 1 if jj <= start - 2 else jj - c + 1
        new = np.concatenate((rest[:at], chain, rest[at:]))
        cand = _move("or_opt", lengths, r, float(delta.flat[flat]), new)
        if beats(cand, best):
            best = cand
    return best


def _objective(lengths: np.ndarray, r: int, delta: np.ndarray) -> tuple[np.ndarray, ...]:
    """(max λ, Σ λ) after route ``r`` changes by ``delta`` (elementwise)."""
    rest = float(others_max(lengths, r)[r]) if len(lengths) > 1 else -np.inf
    with np.errstate(invalid="ignore"):
        return np.maximum(lengths[r] + delta, rest), float(lengths.sum()) + delta


def _pick(lengths: np.ndarray, r: int, delta: np.ndarray) -> int | None:
    m_new, s_new = _objective(lengths, r, delta)
    mask = improves(float(lengths.max()), float(lengths.sum()), m_new, s_new)
    return best_candidate(mask, m_new, s_new)


def _move(kind: str, lengths: np.ndarray, r: int, delta: float, new: np.ndarray) -> Move:
    m_new, s_new = _objective(lengths, r, np.asarray(delta))
    return Move(kind, float(m_new), float(s_new), {r: new})
