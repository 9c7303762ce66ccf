"""Within-route polish moves: 2-opt and or-opt, each scored in one numpy pass (not in the paper).

Both work on the route's own cost sub-matrix ``Q = D[P][:, P]`` (``Q[i, j]`` is the leg
cost between the route's i-th and j-th nodes), so every candidate's change of λ is a
sum of shifted slices of ``Q``, no Python loop over positions. Representation and
symmetry: :mod:`missionplan.refine.polish_paths`.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from missionplan.refine.polish_objective import best_candidate, improves, others_max
from missionplan.refine.polish_paths import Move, beats, oriented

__all__ = ["best_two_opt", "best_or_opt", "best_within", "OR_OPT_MAX_CHAIN"]

OR_OPT_MAX_CHAIN = 3
"""Longest chain of targets or-opt moves (the brief: 1-3)."""


@dataclass(frozen=True)
class _Route:
    """One route's node array, cost sub-matrix and the objective around it."""

    p: np.ndarray
    q: np.ndarray  # Q[i, j] = D[P[i], P[j]]
    legs: np.ndarray  # legs[t] = Q[t, t+1], t = 0..k
    length: float
    rest: float  # max λ of the other routes (−inf if none)
    m_old: float
    s_old: float

    @property
    def k(self) -> int:
        return len(self.p) - 2

    def pick(self, delta: np.ndarray) -> int | None:
        """Flat index of the best improving change ``delta`` of this route's λ."""
        m_new = np.maximum(self.length + delta, self.rest)
        s_new = self.s_old + delta
        return best_candidate(improves(self.m_old, self.s_old, m_new, s_new), m_new, s_new)

    def move(self, kind: str, r: int, delta: float, new: np.ndarray) -> Move:
        m_new = max(self.length + delta, self.rest)
        return Move(kind, float(m_new), self.s_old + delta, {r: new})


def _route(d: np.ndarray, paths: list[np.ndarray], lengths: np.ndarray, r: int) -> _Route:
    p = paths[r]
    q = d[p][:, p]
    rest = float(others_max(lengths, r)[r]) if len(lengths) > 1 else -np.inf
    return _Route(
        p,
        q,
        np.diagonal(q, 1),
        float(lengths[r]),
        rest,
        float(lengths.max()),
        float(lengths.sum()),
    )


def best_within(
    d: np.ndarray, paths: list[np.ndarray], lengths: np.ndarray, r: int
) -> Move | None:
    """The better (lower (max λ, Σ λ)) of route ``r``'s best 2-opt and best or-opt move."""
    if len(paths[r]) < 4:
        return None
    with np.errstate(invalid="ignore"):
        ctx = _route(d, paths, lengths, r)
        best = _two_opt(ctx, r)
        cand = _or_opt(d, ctx, r)
    return cand if cand is not None and beats(cand, best) else best


def best_two_opt(
    d: np.ndarray, paths: list[np.ndarray], lengths: np.ndarray, r: int
) -> Move | None:
    """Best improving segment reversal ``P[i..j]`` (1 ≤ i < j ≤ k) inside route ``r``.

    Replaces legs (P[i-1], P[i]) and (P[j], P[j+1]) with (P[i-1], P[j]) and
    (P[i], P[j+1]); all (i, j) are scored as one k × k array.
    """
    if len(paths[r]) < 4:
        return None
    with np.errstate(invalid="ignore"):
        return _two_opt(_route(d, paths, lengths, r), r)


def best_or_opt(
    d: np.ndarray, paths: list[np.ndarray], lengths: np.ndarray, r: int
) -> Move | None:
    """Best improving move of a chain of 1..3 targets elsewhere in route ``r``.

    For chain start i, length c and leg j (between P[j] and P[j+1], not touching the
    chain) the change is ``ins(j) − gain(i)``: gain = Q[i-1,i] + Q[i+c-1,i+c] − Q[i-1,i+c]
    (the chain's old neighbours rejoined), ins = Q[i,j] + Q[i+c-1,j+1] − Q[j,j+1], or
    the reversed chain's, whichever is lower. All chain lengths are stacked into one
    array (ties: shorter chain, then earlier position).
    """
    if len(paths[r]) < 4:
        return None
    with np.errstate(invalid="ignore"):
        return _or_opt(d, _route(d, paths, lengths, r), r)


@lru_cache(maxsize=256)
def _not_after(k: int) -> np.ndarray:
    """(k, k) mask of the pairs (i, j) with j ≤ i: not a segment."""
    mask = ~np.triu(np.ones((k, k), dtype=bool), 1)
    mask.flags.writeable = False
    return mask


@lru_cache(maxsize=1024)
def _touching(k: int, c: int) -> np.ndarray:
    """Mask of (chain start i, leg j) pairs where leg j touches the chain: no move."""
    i = np.arange(1, k - c + 2)[:, None]
    j = np.arange(k + 1)[None, :]
    mask = (j > i - 2) & (j < i + c)
    mask.flags.writeable = False
    return mask


def _two_opt(ctx: _Route, r: int) -> Move | None:
    q, legs, k, p = ctx.q, ctx.legs, ctx.k, ctx.p
    delta = q[:k, 1 : k + 1] + q[1 : k + 1, 2 : k + 2] - legs[:k, None] - legs[None, 1 : k + 1]
    delta[_not_after(k)] = np.nan  # only i < j
    flat = ctx.pick(delta)
    if flat is None:
        return None
    i, j = (int(v) + 1 for v in np.unravel_index(flat, delta.shape))
    new = np.concatenate((p[:i], p[i : j + 1][::-1], p[j + 1 :]))
    return ctx.move("two_opt", r, float(delta.flat[flat]), new)


def _or_opt(d: np.ndarray, ctx: _Route, r: int) -> Move | None:
    q, legs, k, p = ctx.q, ctx.legs, ctx.k, ctx.p
    blocks: list[np.ndarray] = []
    for c in range(1, min(OR_OPT_MAX_CHAIN, k - 1) + 1):
        i = np.arange(1, k - c + 2)
        gain = q[i - 1, i] + q[i + c - 1, i + c] - q[i - 1, i + c]
        ins = q[1 : k - c + 2, : k + 1] + q[c : k + 1, 1:]
        if c > 1:
            np.minimum(ins, q[c : k + 1, : k + 1] + q[1 : k - c + 2, 1:], out=ins)
        delta = ins - legs[None, :] - gain[:, None]
        delta[_touching(k, c)] = np.nan
        blocks.append(delta)
    delta = np.concatenate(blocks)
    flat = ctx.pick(delta)
    if flat is None:
        return None
    row, jj = (int(v) for v in np.unravel_index(flat, delta.shape))
    c = 1
    while row >= len(blocks[c - 1]):
        row -= len(blocks[c - 1])
        c += 1
    start = row + 1
    chain = oriented(d, p[start : start + c], int(p[jj]), int(p[jj + 1]))
    rest = np.concatenate((p[:start], p[start + c :]))
    at = jj + 1 if jj <= start - 2 else jj - c + 1
    new = np.concatenate((rest[:at], chain, rest[at:]))
    return ctx.move("or_opt", r, float(delta.flat[flat]), new)
