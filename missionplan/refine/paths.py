"""Paths under refinement, with prefix sums so a candidate exchange costs O(1) to price.

A path P_i is held as its FPG node array ``[s_i, a_1, .., a_n]`` (position 0 is the UAV
start, position k the k-th target) and ``cum[k]``, the length flown from s_i to a_k.
Every exchange operator (:mod:`missionplan.refine.operators`) is a pair of *splices*: P_i'
keeps P_i's positions ``< lo`` and ``>= hi`` and puts the contiguous block ``s .. e-1`` of
the other (old) path in between. :func:`splice_length` prices a splice from the prefix
sums in constant time, whatever the block's size; :func:`splice_nodes` builds it only for
an accepted exchange. Lengths follow :mod:`missionplan.assign.cost` (way home included
when ``return_home``, to the path's own start).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["Path", "make_path", "splice_length", "splice_nodes"]


@dataclass(frozen=True, eq=False)
class Path:
    """One UAV's path: ``nodes`` (start first), prefix lengths ``cum`` and λ_i ``length``."""

    nodes: np.ndarray
    cum: np.ndarray
    length: float

    @property
    def n(self) -> int:
        """Number of targets on the path."""
        return len(self.nodes) - 1


def make_path(leg: np.ndarray, nodes: np.ndarray, return_home: bool) -> Path:
    """Path over ``nodes`` (start first) with its prefix sums and λ_i."""
    nodes = np.asarray(nodes, dtype=np.intp)
    cum = np.concatenate(([0.0], np.cumsum(leg[nodes[:-1], nodes[1:]])))
    length = float(cum[-1])
    if return_home and len(nodes) > 1:
        length += float(leg[nodes[-1], nodes[0]])
    return Path(nodes=nodes, cum=cum, length=length)


def splice_length(
    leg: np.ndarray, return_home: bool, a: Path, lo: int, hi: int, b: Path, s: int, e: int
) -> float:
    """λ of ``a.nodes[:lo] + b.nodes[s:e] + a.nodes[hi:]`` in O(1).

    Requires ``1 <= lo <= hi <= len(a.nodes)`` (the start stays) and
    ``1 <= s <= e <= len(b.nodes)``. ``inf`` if a new leg is infeasible.
    """
    end = len(a.nodes)
    total = float(a.cum[lo - 1])
    last = a.nodes[lo - 1]
    if e > s:
        total += leg[last, b.nodes[s]] + (b.cum[e - 1] - b.cum[s])
        last = b.nodes[e - 1]
    if hi < end:
        total += leg[last, a.nodes[hi]] + (a.cum[end - 1] - a.cum[hi])
        last = a.nodes[end - 1]
    if return_home and (lo > 1 or e > s or hi < end):
        total += leg[last, a.nodes[0]]
    return float(total)


def splice_nodes(a: Path, lo: int, hi: int, b: Path, s: int, e: int) -> np.ndarray:
    """The node array ``a.nodes[:lo] + b.nodes[s:e] + a.nodes[hi:]``."""
    return np.concatenate((a.nodes[:lo], b.nodes[s:e], a.nodes[hi:]))
