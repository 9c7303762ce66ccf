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

from missionplan.refine.polish_objective import best_pair_move, others_max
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
    best: Move | None = None
    for c in range(1, RELOCATE_MAX_CHAIN + 1):
        cand = _relocate(d, paths, lengths, a, row, om, c)
        if cand is not None and beats(cand, best):
            best = cand
    cand = _swap(d, paths, lengths, a, row, om)
    if cand is not None and beats(cand, best):
        best = cand
    return best


def _relocate(
    d: np.ndarray,
    paths: list[np.ndarray],
    lengths: np.ndarray,
    a: int,
    row: _Row,
    om: np.ndarray,
    c: int,
) -> Move | None:
    """Chains ``P_a[i .. i+c-1]`` into every leg of the other routes, either orientation."""
    p = paths[a]
    k = len(p) - 2
    if k < c:
        return None
    i = np.arange(1, k - c + 2)
    inner = np.zeros(len(i))
    for s in range(c - 1):
        inner += d[p[i + s], p[i + s + 1]]
    x = row.x
    to = row.route[:-1]
    with np.errstate(invalid="ignore"):
        gain = d[p[i - 1], p[i]] + inner + d[p[i + c - 1], p[i + c]] - d[p[i - 1], p[i + c]]
        ins = x[1 : k - c + 2, :-1] + x[c : k + 1, 1:]
        if c > 1:
            np.minimum(ins, x[c : k + 1, :-1] + x[1 : k - c + 2, 1:], out=ins)
        ins += np.where(row.leg, -row.base, np.nan)[None, :]
        ins += inner[:, None]
        new_a = (lengths[a] - gain)[:, None]
        new_b = ins + lengths[to][None, :]
        delta = ins - gain[:, None]
    m_old, s_old = float(lengths.max()), float(lengths.sum())
    flat = best_pair_move(new_a, new_b, om[to][None, :], delta, m_old, s_old)
    if flat is None:
        return None
    r, col = (int(v) for v in np.unravel_index(flat, ins.shape))
    start, b, j = r + 1, int(row.route[col]), int(row.pos[col])
    pb = paths[b]
    chain = oriented(d, p[start : start + c], int(pb[j]), int(pb[j + 1]))
    return Move(
        "relocate",
        max(float(new_a[r, 0]), float(new_b[r, col]), float(om[b])),
        s_old + float(delta[r, col]),
        {
            a: np.concatenate((p[:start], p[start + c :])),
            b: np.concatenate((pb[: j + 1], chain, pb[j + 1 :])),
        },
    )


def _swap(
    d: np.ndarray,
    paths: list[np.ndarray],
    lengths: np.ndarray,
    a: int,
    row: _Row,
    om: np.ndarray,
) -> Move | None:
    """Target ``P_a[i]`` and a target of another route take each other's place."""
    p = paths[a]
    k = len(p) - 2
    if len(row.nodes) < 3:
        return None
    x = row.x
    target = row.leg[:-1] & row.leg[1:]  # columns 1 .. N-2 that are targets
    old_a = d[p[:-2], p[1:-1]] + d[p[1:-1], p[2:]]
    old_b = row.base[:-1] + row.base[1:]
    to = row.route[1:-1]
    with np.errstate(invalid="ignore"):
        da = x[:k, 1:-1] + x[2 : k + 2, 1:-1]
        da -= old_a[:, None]
        db = x[1 : k + 1, :-2] + x[1 : k + 1, 2:]
        db += np.where(target, -old_b, np.nan)[None, :]
        new_a = lengths[a] + da
        new_b = db + lengths[to][None, :]
        delta = da + db
    m_old, s_old = float(lengths.max()), float(lengths.sum())
    flat = best_pair_move(new_a, new_b, om[to][None, :], delta, m_old, s_old)
    if flat is None:
        return None
    r, col = (int(v) for v in np.unravel_index(flat, delta.shape))
    b, j = int(row.route[col + 1]), int(row.pos[col + 1])
    new_pa, new_pb = p.copy(), paths[b].copy()
    new_pa[r + 1], new_pb[j] = paths[b][j], p[r + 1]
    m_new = max(float(new_a[r, col]), float(new_b[r, col]), float(om[b]))
    return Move("swap", m_new, s_old + float(delta[r, col]), {a: new_pa, b: new_pb})
