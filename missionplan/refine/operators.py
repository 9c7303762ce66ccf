"""The four exchange operators of the paper's Fig. 1.1 (refinement, §1.3).

The figure is lost; the operators are defined here from the text. Notation: P_i =
s_i a_1 .. a_n and P_j = s_j b_1 .. b_m, a potential point of exchange (PPE) (a_p, b_q)
with positions p ∈ 0..n, q ∈ 0..m, where position 0 is the UAV start (a_0 = s_i). A
start is a vertex too but never moves: where an operator would carry the PPE vertex
itself (op2, op4), a start contributes an *empty* vertex, so what the other path hands
over is inserted right after the start. Every path keeps its own start and (with
``return_home``) flies home to it. The example for each operator uses P_i = s_i a1 a2 a3,
P_j = s_j b1 b2 b3 and the PPE (a2, b2).

* **op1** "the subpaths starting at v_i and v_j are exchanged": the parts *after* the PPE
  vertices swap, the vertices stay (a 2-opt* tail exchange; new legs a_p→b_{q+1} and
  b_q→a_{p+1}). Example: s_i a1 a2 b3 | s_j b1 b2 a3. Applies unless both tails are empty.
* **op2** "the subpaths including the segments terminating at v_i and v_j": the PPE
  vertices travel with their tails, and the legs into them are exchanged (new legs
  a_{p-1}→b_q and b_{q-1}→a_p). Example: s_i a1 b2 b3 | s_j b1 a2 a3. At (a_2, s_j):
  s_i a1 b1 b2 b3 | s_j a2 a3. Needs p ≥ 1 or q ≥ 1. As sequences op2 at (p, q) equals
  op1 at (p-1, q-1); it is a distinct move because it is triggered where a_p and b_q,
  not their predecessors, are close.
* **op3** "the segments starting at v_i and v_j are exchanged": the legs leaving the PPE
  vertices swap their far ends, i.e. the successors a_{p+1} and b_{q+1} trade places.
  Example: s_i a1 a2 b3 | s_j b1 b2 a3 (here equal to op1 since the successors are last;
  with P_i = s_i a1 a2 a3 a4, it gives s_i a1 a2 b3 a4). A missing successor (v is the
  last vertex) counts as an empty one, so op3 then *moves* the other successor across.
  Applies if at least one successor exists.
* **op4** "the segments ending at v_i and v_j are exchanged": the legs arriving at the
  PPE vertices swap their far ends, which is the same as swapping the PPE vertices
  themselves. Example: s_i a1 b2 a3 | s_j b1 a2 b3. At (a_2, s_j) it moves a2 alone:
  s_i a1 a3 | s_j a2 b1 b2 b3. Needs p ≥ 1 or q ≥ 1.

op1 and op2 move whole subpaths (the search's main drivers), op3 and op4 one vertex each
(they remove "kinks" where two paths cross twice). Each operator is a pair of splices
(:mod:`missionplan.refine.paths`) so it is priced in O(1).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

__all__ = [
    "Splice",
    "ExchangeOperator",
    "OPERATORS",
    "SubpathsAfter",
    "SubpathsFrom",
    "SwapSuccessors",
    "SwapVertices",
]

Splice = tuple[int, int, int, int]
"""``(lo, hi, s, e)``: new path = own nodes ``[:lo]`` + other's ``[s:e]`` + own ``[hi:]``."""


class ExchangeOperator(Protocol):
    """An exchange of parts of two paths at a PPE (a_p, b_q)."""

    name: str

    def applies(self, p: int, n: int, q: int, m: int) -> bool:
        """Whether the operator is defined (and not a no-op) at positions p of n, q of m."""
        ...

    def splices(self, p: int, n: int, q: int, m: int) -> tuple[Splice, Splice]:
        """The splice making P_i' (block from P_j) and the one making P_j' (from P_i)."""
        ...


@dataclass(frozen=True)
class SubpathsAfter:
    """op1: swap the subpaths after the PPE vertices (see module docstring)."""

    name: str = "op1"

    def applies(self, p: int, n: int, q: int, m: int) -> bool:
        return p < n or q < m

    def splices(self, p: int, n: int, q: int, m: int) -> tuple[Splice, Splice]:
        return (p + 1, n + 1, q + 1, m + 1), (q + 1, m + 1, p + 1, n + 1)


@dataclass(frozen=True)
class SubpathsFrom:
    """op2: swap the subpaths from the PPE vertices on, with their incoming legs."""

    name: str = "op2"

    def applies(self, p: int, n: int, q: int, m: int) -> bool:
        return p >= 1 or q >= 1

    def splices(self, p: int, n: int, q: int, m: int) -> tuple[Splice, Splice]:
        lo_i, lo_j = max(p, 1), max(q, 1)  # a start stays: its subpath begins after it
        return (lo_i, n + 1, lo_j, m + 1), (lo_j, m + 1, lo_i, n + 1)


@dataclass(frozen=True)
class SwapSuccessors:
    """op3: swap the far ends of the legs leaving the PPE vertices (their successors)."""

    name: str = "op3"

    def applies(self, p: int, n: int, q: int, m: int) -> bool:
        return p < n or q < m

    def splices(self, p: int, n: int, q: int, m: int) -> tuple[Splice, Splice]:
        hi_i, hi_j = min(p + 2, n + 1), min(q + 2, m + 1)
        return (p + 1, hi_i, q + 1, hi_j), (q + 1, hi_j, p + 1, hi_i)


@dataclass(frozen=True)
class SwapVertices:
    """op4: swap the far ends of the legs arriving at the PPE vertices (the vertices)."""

    name: str = "op4"

    def applies(self, p: int, n: int, q: int, m: int) -> bool:
        return p >= 1 or q >= 1

    def splices(self, p: int, n: int, q: int, m: int) -> tuple[Splice, Splice]:
        lo_i, hi_i = (p, p + 1) if p else (1, 1)  # a start is an empty slot after it
        lo_j, hi_j = (q, q + 1) if q else (1, 1)
        return (lo_i, hi_i, lo_j, hi_j), (lo_j, hi_j, lo_i, hi_i)


OPERATORS: tuple[ExchangeOperator, ...] = (
    SubpathsAfter(),
    SubpathsFrom(),
    SwapSuccessors(),
    SwapVertices(),
)
"""The registry; refinement draws one of the operators that apply, uniformly."""
