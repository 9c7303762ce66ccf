"""The spatially constrained partial path exchange (paper §1.3, "Refinement").

Iterate until a stopping criterion is met:

* **I** find two candidate paths P_i, P_j with a PPE: with probability
  :data:`P_LONGEST` the PPE is drawn uniformly among those touching a longest path
  (lowest index on ties), else uniformly among all PPEs; if the longest path has none,
  among all. Why: only an exchange involving the longest path can lower the maximum,
  while exchanges elsewhere rebalance the other pairs and open new options for later.
* **II** apply one of the exchange operators (:data:`~missionplan.refine.operators.OPERATORS`)
  picked uniformly at random among those that apply at that PPE.
* **III** keep the new pair only if it is *more equal*: with old lengths (λ_i, λ_j) and
  new (λ_i', λ_j'), accept iff max(λ') < max(λ)·(1 − 1e-9), or max(λ') ≤ max(λ) and
  λ_i' + λ_j' < (λ_i + λ_j)·(1 − 1e-9). So no accepted exchange increases either the
  pair's or the overall maximal path, and accepting cannot cycle. An exchange with an
  infeasible (``inf``) leg is rejected.

Stops after ``params.max_iterations`` attempts, when over the last
``params.rejection_window`` attempts the rejected fraction reaches
``params.rejection_rate``, or when no PPE joins two different paths. An attempt where
no operator applies (two empty paths meeting at their starts) counts as rejected.

θ_e is ``params.theta_e`` when given, else ``fpg.thresholds.theta_e``. All randomness
comes from the one generator passed in, so the same inputs and seed give the same result.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from missionplan.graph.fpg import FeasiblePathsGraph
from missionplan.refine.operators import OPERATORS, ExchangeOperator
from missionplan.refine.paths import Path, make_path, splice_length, splice_nodes
from missionplan.refine.ppe import close_pairs
from missionplan.refine.stopping import RejectionWindow
from missionplan.scenario.params import PlannerParams

__all__ = ["refine", "more_equal", "P_LONGEST", "REL_TOL"]

P_LONGEST = 0.5
"""Probability that step I draws its PPE among those touching a longest path."""

REL_TOL = 1e-9
"""Relative improvement an exchange must make to count as "more equal"."""


def more_equal(old: tuple[float, float], new: tuple[float, float]) -> bool:
    """Step III's acceptance test (see the module docstring)."""
    old_max, new_max = max(old), max(new)
    if not np.isfinite(new_max):
        return False
    if new_max < old_max * (1.0 - REL_TOL):
        return True
    return new_max <= old_max and sum(new) < sum(old) * (1.0 - REL_TOL)


def _stats_template(operators: Sequence[ExchangeOperator]) -> dict[str, int]:
    stats = {
        "iterations": 0,
        "accepted": 0,
        "rejected": 0,
        "rejected_infeasible": 0,
        "rejected_no_operator": 0,
        "ppe_pairs": 0,
        "stopped_by_window": 0,
        "stopped_by_cap": 0,
        "stopped_no_ppe": 0,
    }
    for op in operators:
        stats[f"{op.name}_tried"] = 0
        stats[f"{op.name}_accepted"] = 0
    return stats


def refine(
    fpg: FeasiblePathsGraph,
    routes: Sequence[Sequence[int]],
    params: PlannerParams,
    rng: np.random.Generator,
) -> tuple[tuple[tuple[int, ...], ...], dict[str, int]]:
    """Improve ``routes`` by sub-path exchanges.

    Parameters
    ----------
    fpg:
        Feasible paths graph (leg costs, node positions, θ_e).
    routes:
        One sequence of target indices per UAV, e.g. from :func:`missionplan.assign.assign`.
    params:
        ``max_iterations``, ``rejection_window``, ``rejection_rate``, ``return_home`` and
        ``theta_e`` (override) are used.
    rng:
        The only source of randomness.

    Returns
    -------
    routes, stats
        The refined routes (same targets, each exactly as often as before) and counters:
        ``iterations``, ``accepted``, ``rejected`` (of which ``rejected_infeasible`` and
        ``rejected_no_operator``), ``ppe_pairs`` (close node pairs found), one of
        ``stopped_by_window``/``stopped_by_cap``/``stopped_no_ppe`` set to 1, and
        ``<op>_tried``/``<op>_accepted`` per operator.
    """
    if len(routes) != fpg.n_uavs:
        raise ValueError(f"need one route per UAV ({fpg.n_uavs}), got {len(routes)}")
    leg = fpg.leg_cost
    home = params.return_home
    paths: list[Path] = [
        make_path(leg, np.concatenate(([i], fpg.n_uavs + np.asarray(r, dtype=np.intp))), home)
        for i, r in enumerate(routes)
    ]
    owner = np.full(fpg.n_nodes, -1, dtype=np.intp)
    pos = np.zeros(fpg.n_nodes, dtype=np.intp)

    def index(i: int) -> None:
        owner[paths[i].nodes] = i
        pos[paths[i].nodes] = np.arange(len(paths[i].nodes))

    for i in range(fpg.n_uavs):
        index(i)

    theta_e = params.theta_e if params.theta_e is not None else fpg.thresholds.theta_e
    pairs = close_pairs(fpg.node_xy, theta_e)
    pairs = pairs[(owner[pairs[:, 0]] >= 0) & (owner[pairs[:, 1]] >= 0)]
    stats = _stats_template(OPERATORS)
    stats["ppe_pairs"] = len(pairs)
    window = RejectionWindow(params.rejection_window, params.rejection_rate)

    dirty = True
    valid = longest_valid = np.empty(0, dtype=np.intp)
    for _ in range(params.max_iterations):
        if dirty:
            own_a, own_b = owner[pairs[:, 0]], owner[pairs[:, 1]]
            valid = np.flatnonzero(own_a != own_b)
            longest = int(np.argmax([p.length for p in paths]))
            longest_valid = valid[(own_a[valid] == longest) | (own_b[valid] == longest)]
            dirty = False
        if valid.size == 0:
            stats["stopped_no_ppe"] = 1
            break
        stats["iterations"] += 1
        # I: candidate paths through a PPE.
        pool = longest_valid if longest_valid.size and rng.random() < P_LONGEST else valid
        a, b = pairs[pool[rng.integers(pool.size)]]
        i, j = int(owner[a]), int(owner[b])
        p, q = int(pos[a]), int(pos[b])
        pi, pj = paths[i], paths[j]
        # II: a random applicable operator.
        ops = [op for op in OPERATORS if op.applies(p, pi.n, q, pj.n)]
        if not ops:
            stats["rejected"] += 1
            stats["rejected_no_operator"] += 1
            window.push(True)
            if window.should_stop():
                stats["stopped_by_window"] = 1
                break
            continue
        op = ops[int(rng.integers(len(ops)))]
        stats[f"{op.name}_tried"] += 1
        si, sj = op.splices(p, pi.n, q, pj.n)
        new = (
            splice_length(leg, home, pi, si[0], si[1], pj, si[2], si[3]),
            splice_length(leg, home, pj, sj[0], sj[1], pi, sj[2], sj[3]),
        )
        # III: keep only a more equal pair.
        if more_equal((pi.length, pj.length), new):
            paths[i] = make_path(leg, splice_nodes(pi, *si[:2], pj, *si[2:]), home)
            paths[j] = make_path(leg, splice_nodes(pj, *sj[:2], pi, *sj[2:]), home)
            index(i)
            index(j)
            dirty = True
            stats["accepted"] += 1
            stats[f"{op.name}_accepted"] += 1
            window.push(False)
        else:
            stats["rejected"] += 1
            if not np.isfinite(max(new)):
                stats["rejected_infeasible"] += 1
            window.push(True)
        if window.should_stop():
            stats["stopped_by_window"] = 1
            break
    else:
        stats["stopped_by_cap"] = 1
    out = tuple(tuple(int(t) for t in path.nodes[1:] - fpg.n_uavs) for path in paths)
    return out, stats
