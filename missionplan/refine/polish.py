"""Min-max local search ("polish") after the paper's refinement. NOT in the paper.

The paper's methods (§1.3 TE / PE / Two-Stage and the sub-path exchange refinement) leave
each route in nearest-neighbour order and never move single targets between routes, so
plans stay well above the best known min-max values. Polish is a deterministic
descent on the lexicographic objective (max_i λ_i, Σ_i λ_i) (rule in
:mod:`missionplan.refine.polish_objective`) over four classic neighbourhoods
(:mod:`missionplan.refine.polish_intra`, :mod:`missionplan.refine.polish_inter`):

* within a route: 2-opt (segment reversal) and or-opt (a chain of 1-3 targets moved
  elsewhere in the route, either orientation);
* between routes: relocate (a chain of 1-2 targets into another route at its best leg,
  either orientation) and swap (one target each, in place).

Order (decided here; the brief leaves it open). First every route is taken to a
within-route local optimum: the better of its best 2-opt and best or-opt move, applied
and repeated. Then *passes*: the routes are visited longest first (ties by UAV index)
and, from each, the best improving relocate or swap (lowest resulting (max, Σ)) is
applied, both touched routes are re-optimized within, and this repeats until that route
offers no improving move. Visiting the longest route first puts the effort where the
objective is; the other routes are still visited because a move that shortens the total
without raising the max is an improvement too (and frees room for the next max-lowering
move). Passes repeat until one applies no move. A pass may skip pairs of routes that
cannot have gained a move since they were last looked at (``_Search.improve_from``);
the last pass is always exhaustive, so the result is a local optimum for all four
neighbourhoods and polishing it again changes nothing.

Cap: at most :data:`MAX_PASSES` passes. Every accepted move strictly lowers the
objective, so the search ends anyway; the cap is a safety bound, far above what real
instances need (53 passes at 1000 targets / 50 UAVs), and hitting it is reported as
``stats["capped"] = 1``. ``PlannerParams.max_iterations`` is the refinement's
cap and is deliberately not reused.

Safety: each chosen move's routes are re-summed exactly and the move is kept only if the
re-summed objective still improves, so rounding can never lengthen the longest route.
A leg of infinite cost (disconnected FPG nodes) makes a candidate NaN/``inf`` and it is
never accepted; a route that already contains such a leg is left with it. No randomness.

Speed: candidate scoring is numpy over all positions (and, between routes, over all other
routes at once); measured on the shared 2-core machine, see the bench scripts' tables:
about 35 ms at 48 targets / 8 UAVs, 0.25 s at 300 / 20 and 4.7 s at 1000 / 50.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from missionplan.graph.fpg import FeasiblePathsGraph
from missionplan.refine.polish_inter import best_between
from missionplan.refine.polish_intra import best_within
from missionplan.refine.polish_objective import improves
from missionplan.refine.polish_paths import Move, augmented_costs, path_length
from missionplan.scenario.params import PlannerParams

__all__ = ["polish", "MAX_PASSES", "STAT_KEYS"]

MAX_PASSES = 1000
"""Upper bound on passes (see the module docstring)."""

STAT_KEYS: tuple[str, ...] = ("passes", "two_opt", "or_opt", "relocate", "swap", "capped")
"""Keys of the stats dict: passes run, moves applied per kind, whether the cap was hit."""


class _Search:
    """Mutable state of one polish run: node arrays, their lengths and move counts."""

    def __init__(
        self, fpg: FeasiblePathsGraph, routes: Sequence[Sequence[int]], return_home: bool
    ) -> None:
        self.d = augmented_costs(np.asarray(fpg.leg_cost, dtype=float))
        virtual_end = fpg.n_nodes
        self.n_uavs = fpg.n_uavs
        self.paths = [
            np.array(
                [fpg.uav_node(i), *(fpg.target_node(int(t)) for t in r)]
                + [fpg.uav_node(i) if return_home else virtual_end],
                dtype=np.intp,
            )
            for i, r in enumerate(routes)
        ]
        self.lengths = np.array([path_length(self.d, p) for p in self.paths], dtype=float)
        self.stats = dict.fromkeys(STAT_KEYS, 0)
        # Change clock: ``changed[r]`` is the tick route r last changed, ``settled[a]``
        # the tick route a last offered no between-route move (−1: never).
        self.tick = 0
        self.changed = [0] * len(self.paths)
        self.settled = [-1] * len(self.paths)

    def apply(self, move: Move | None) -> bool:
        """Apply ``move`` if its exactly re-summed objective still improves."""
        if move is None:
            return False
        new_lengths = self.lengths.copy()
        for r, p in move.paths.items():
            new_lengths[r] = path_length(self.d, p)
        m_old, s_old = float(self.lengths.max()), float(self.lengths.sum())
        if not improves(m_old, s_old, float(new_lengths.max()), float(new_lengths.sum())):
            return False
        self.tick += 1
        for r, p in move.paths.items():
            self.paths[r] = p
            self.changed[r] = self.tick
        self.lengths = new_lengths
        self.stats[move.kind] += 1
        return True

    def optimize_route(self, r: int) -> int:
        """Take route ``r`` to a 2-opt / or-opt local optimum; return moves applied."""
        moves = 0
        while True:
            if not self.apply(best_within(self.d, self.paths, self.lengths, r)):
                return moves
            moves += 1

    def improve_from(self, a: int, prune: bool) -> int:
        """Apply relocate/swap moves out of route ``a`` until none improves.

        After each, both touched routes are re-optimized within; returns moves applied.

        With ``prune``, a route ``a`` that offered no move at its last visit, has not
        changed since and is not a longest route is paired only with the routes that
        changed since and the longest routes. Why that loses nothing: for a pair of
        unchanged routes neither of which is longest, max λ after the move is at least
        the current max, so only sum-lowering moves keeping both routes ≤ max qualify,
        and max λ never grows, so none appeared since. (Up to the sum tolerance, whose
        threshold shrinks with Σ λ: the exhaustive last pass in :func:`polish` closes
        that gap.)
        """
        moves = 0
        while True:
            among: list[int] | None = None
            since = self.settled[a]
            top = float(self.lengths.max())
            if prune and since >= 0 and self.changed[a] <= since and self.lengths[a] < top:
                among = [
                    b
                    for b in range(len(self.paths))
                    if self.changed[b] > since or self.lengths[b] == top
                ]
            applied = best_between(self.d, self.paths, self.lengths, a, among)
            if not self.apply(applied):
                self.settled[a] = self.tick
                return moves
            assert applied is not None
            moves += 1
            for r in sorted(applied.paths):
                moves += self.optimize_route(r)

    def targets(self) -> tuple[tuple[int, ...], ...]:
        off = self.n_uavs
        return tuple(tuple(int(n) - off for n in p[1:-1]) for p in self.paths)


def polish(
    fpg: FeasiblePathsGraph, routes: Sequence[Sequence[int]], params: PlannerParams
) -> tuple[tuple[tuple[int, ...], ...], dict[str, int]]:
    """Polish ``routes`` by min-max local search (not in the paper; see module docstring).

    Parameters
    ----------
    fpg:
        Feasible paths graph; legs cost ``fpg.leg_cost`` (symmetric, ``inf`` = no leg).
    routes:
        One sequence of target indices per UAV, every target exactly once.
    params:
        Only ``return_home`` is read: it puts the leg back to the start into λ_i, as in
        :func:`missionplan.assign.cost.route_length`.

    Returns
    -------
    routes, stats
        The polished routes (same targets, max λ never larger, (max λ, Σ λ) never larger)
        and counts keyed by :data:`STAT_KEYS`.
    """
    if len(routes) != fpg.n_uavs:
        raise ValueError(f"need one route per UAV ({fpg.n_uavs}), got {len(routes)}")
    search = _Search(fpg, routes, params.return_home)
    for r in range(fpg.n_uavs):
        search.optimize_route(r)
    prune = True
    for _ in range(MAX_PASSES):
        search.stats["passes"] += 1
        moved = 0
        if not prune:  # the exhaustive pass re-checks the within-route moves too
            moved += sum(search.optimize_route(r) for r in range(fpg.n_uavs))
        order = np.argsort(-search.lengths, kind="stable")
        for a in order:
            moved += search.improve_from(int(a), prune)
        if moved == 0:
            if not prune:
                break
            prune = False  # confirm the local optimum with one exhaustive pass
        else:
            prune = True
    else:
        search.stats["capped"] = 1
    return search.targets(), search.stats
