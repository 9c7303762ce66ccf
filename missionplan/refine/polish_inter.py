"""Between-route polish moves: relocate and swap, scored in one numpy pass (not in the paper).

For a source route ``a`` the other routes' node arrays are laid side by side into one
row of ``N`` columns; ``X = D[P_a][:, row]`` holds the leg cost from each node of ``a`` to
each of those nodes. Column ``c → c+1`` is a leg where both columns belong to the same
route, and column ``c`` is a target where ``c-1, c, c+1`` do. Every relocate and swap
candidate is then a sum of shifted slices of ``X`` (insertion cost
``D[x,t] + D[t,y] − D[x,y]`` for all legs (x, y) at once), without Python loops over
positions or routes. Representation and symmetry: :mod:`missionplan.refine.polish_paths`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from missionplan.refine.polish_objective import REL_TOL, best_masked, others_max
from missionplan.refine.polish_paths import Move, beats, oriented

__all__ = ["best_between", "RELOCATE_MAX_CHAIN"]

RELOCATE_MAX_CHAIN = 2
"""Longest chain of targets relocate moves (the brief: 1-2)."""


@dataclass(frozen=True)
class _Row:
    """The other routes side by side, and their costs from route ``a``'s nodes."""

    nodes: np.ndarray  # (N,) FPG node of each column
    route: np.ndarray  # (N,) route of each column
    pos: np.ndarray  # (N,) position of the column in its route
    x: np.ndarray  # (L_a, N) D[P_a[r], nodes[c]]
    base: np.ndarray  # (N-1,) D[nodes[c], nodes[c+1]]
    leg: np.ndarray  # (N-1,) bool: columns c, c+1 in one route


def _row(d: np.ndarray, paths: list[np.ndarray], a: int, others: list[int]) -> _Row:
    sizes = np.array([len(paths[b]) for b in others])
    nodes = np.concatenate([paths[b] for b in others])
    route = np.repeat(np.asarray(others), sizes)
    pos = np.arange(len(nodes)) - np.repeat(np.cumsum(sizes) - sizes, sizes)
    return _Row(
        nodes=nodes,
        route=route,
        pos=pos,
        x=d[paths[a]][:, nodes],
        base=d[nodes[:-1], nodes[1:]],
        leg=route[:-1] == route[1:],
    )


def best_between(
    d: np.ndarray,
    paths: list[np.ndarray],
    lengths: np.ndarray,
    a: int,
    among: Sequence[int] | None = None,
) -> Move | None:
    """Best improving relocate or swap out of route ``a`` (into the routes ``among``).

    Parameters
    ----------
    d:
        Augmented leg-cost matrix.
    paths, lengths:
        Every route's node array and λ.
    a:
        Source route.
    among:
        Routes to pair ``a`` with; ``None``: all others.
    """
    others = [b for b in (range(len(paths)) if among is None else among) if b != a]
    if len(paths[a]) <= 2 or not others:
        return None
    row = _row(d, paths, a, others)
    om = others_max(lengths, a)
    with np.errstate(invalid="ignore"):
        best = _relocate(d, paths, lengths, a, row, om)
        cand = _swap(d, paths, lengths, a, row, om)
    return cand if cand is not None and beats(cand, best) else best


def _relocate(
    d: np.ndarray,
    paths: list[np.ndarray],
    lengths: np.ndarray,
    a: int,
    row: _Row,
    om: np.ndarray,
) -> Move | None:
    """Chains ``P_a[i .. i+c-1]`` (c ≤ 2) into every leg of the other routes, either way.

    The candidates of every chain length are stacked row-wise into one array, so one
    selection picks the best of all (ties: shorter chain, then earlier position).
    Necessary test before the exact objective: the receiving route stays at most the
    current max, and the total falls unless the untouched routes are all below the max.
    """
    p = paths[a]
    k = len(p) - 2
    x = row.x
    to = row.route[:-1]
    chains = range(1, min(RELOCATE_MAX_CHAIN, k) + 1)
    sizes = [k - c + 1 for c in chains]
    ins = np.empty((sum(sizes), len(to)))
    gain = np.empty(sum(sizes))
    off = 0
    for c, n in zip(chains, sizes, strict=True):
        i = np.arange(1, k - c + 2)
        inner = np.zeros(n)
        for s in range(c - 1):
            inner += d[p[i + s], p[i + s + 1]]
        gain[off : off + n] = (
            d[p[i - 1], p[i]] + inner + d[p[i + c - 1], p[i + c]] - d[p[i - 1], p[i + c]]
        )
        block = ins[off : off + n]
        np.add(x[1 : k - c + 2, :-1], x[c : k + 1, 1:], out=block)
        if c > 1:
            np.minimum(block, x[c : k + 1, :-1] + x[1 : k - c + 2, 1:], out=block)
            block += inner[:, None]
        off += n
    ins += np.where(row.leg, -row.base, np.nan)[None, :]
    m_old, s_old = float(lengths.max()), float(lengths.sum())
    len_to, om_to = lengths[to], om[to]
    maybe = ins <= (m_old - len_to + REL_TOL * m_old)[None, :]
    low = om_to < m_old
    if not low.all():
        maybe &= (ins < gain[:, None]) | low[None, :]

    def evaluate(rows: np.ndarray, cols: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        add, g = ins[rows, cols], gain[rows]
        m_new = np.maximum(np.maximum(lengths[a] - g, len_to[cols] + add), om_to[cols])
        return m_new, s_old + (add - g)

    flat = best_masked(maybe, evaluate, m_old, s_old)
    if flat is None:
        return None
    r, col = (int(v) for v in np.unravel_index(flat, ins.shape))
    c, start = _chain_at(sizes, r)
    b, j = int(row.route[col]), int(row.pos[col])
    pb = paths[b]
    chain = oriented(d, p[start : start + c], int(pb[j]), int(pb[j + 1]))
    m_new, s_new = evaluate(np.array([r]), np.array([col]))
    return Move(
        "relocate",
        float(m_new[0]),
        float(s_new[0]),
        {
            a: np.concatenate((p[:start], p[start + c :])),
            b: np.concatenate((pb[: j + 1], chain, pb[j + 1 :])),
        },
    )


def _chain_at(sizes: list[int], r: int) -> tuple[int, int]:
    """(chain length, start position in the route) of stacked candidate row ``r``."""
    for c, n in enumerate(sizes, start=1):
        if r < n:
            return c, r + 1
        r -= n
    raise IndexError(r)


def _swap(
    d: np.ndarray,
    paths: list[np.ndarray],
    lengths: np.ndarray,
    a: int,
    row: _Row,
    om: np.ndarray,
) -> Move | None:
    """Target ``P_a[i]`` and a target of another route take each other's place.

    Same necessary test as :func:`_relocate`, on both routes, before the exact objective.
    """
    p = paths[a]
    k = len(p) - 2
    if len(row.nodes) < 3:
        return None
    x = row.x
    target = row.leg[:-1] & row.leg[1:]  # columns 1 .. N-2 that are targets
    old_a = d[p[:-2], p[1:-1]] + d[p[1:-1], p[2:]]
    old_b = row.base[:-1] + row.base[1:]
    to = row.route[1:-1]
    da = x[:k, 1:-1] + x[2 : k + 2, 1:-1]
    da -= old_a[:, None]
    db = x[1 : k + 1, :-2] + x[1 : k + 1, 2:]
    db += np.where(target, -old_b, np.nan)[None, :]
    m_old, s_old = float(lengths.max()), float(lengths.sum())
    slack = REL_TOL * m_old
    len_to, om_to = lengths[to], om[to]
    maybe = db <= (m_old - len_to + slack)[None, :]
    maybe &= da <= m_old - lengths[a] + slack
    low = om_to < m_old
    if not low.all():
        maybe &= (da + db < 0) | low[None, :]

    def evaluate(rows: np.ndarray, cols: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        ea, eb = da[rows, cols], db[rows, cols]
        m_new = np.maximum(np.maximum(lengths[a] + ea, len_to[cols] + eb), om_to[cols])
        return m_new, s_old + (ea + eb)

    flat = best_masked(maybe, evaluate, m_old, s_old)
    if flat is None:
        return None
    r, col = (int(v) for v in np.unravel_index(flat, da.shape))
    b, j = int(row.route[col + 1]), int(row.pos[col + 1])
    new_pa, new_pb = p.copy(), paths[b].copy()
    new_pa[r + 1], new_pb[j] = paths[b][j], p[r + 1]
    m_new, s_new = evaluate(np.array([r]), np.array([col]))
    return Move("swap", float(m_new[0]), float(s_new[0]), {a: new_pa, b: new_pb})
