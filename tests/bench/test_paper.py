"""Tests of the paper bench runner: completeness, determinism, failures recorded."""

from __future__ import annotations

import math

import numpy as np
import pytest

import missionplan.bench.paper as paper
from missionplan.bench.paper import InstanceTask, route_lengths, run_instance, run_paper_bench
from missionplan.graph.euclidean import euclidean_fpg


def _key(r):
    return (r.seed, r.targets, r.method, r.refine, r.max_km, r.mean_km, r.status)


def test_two_seed_run_has_every_run_and_they_succeed() -> None:
    """2 seeds × 2 target counts × 3 methods × refine on/off = 24 ok rows."""
    rows = run_paper_bench([0, 1], [8, 16], jobs=1)
    assert len(rows) == 24 and all(r.ok for r in rows)
    assert {(r.method, r.refine) for r in rows} == {
        (m, f) for m in ("te", "pe", "two-stage") for f in (False, True)
    }
    for r in rows:
        assert r.max_km >= r.mean_km > 0
        assert math.isclose(r.max_minus_mean_km, r.max_km - r.mean_km)


def test_refinement_never_lengthens_the_longest_path() -> None:
    """Refinement accepts only more equal paths, so max λ does not grow (same start)."""
    rows = run_instance(InstanceTask(2, 16))
    by = {(r.method, r.refine): r.max_km for r in rows}
    for m in ("te", "pe", "two-stage"):
        assert by[(m, True)] <= by[(m, False)] + 1e-9


def test_results_are_deterministic_and_independent_of_jobs() -> None:
    """The same bench in one process and in two gives the same numbers."""
    a = run_paper_bench([0, 1], [8], jobs=1)
    b = run_paper_bench([0, 1], [8], jobs=2)
    assert [_key(r) for r in a] == [_key(r) for r in b]


def test_a_failing_assignment_is_recorded_not_raised(monkeypatch) -> None:
    """An exception in one method becomes two error rows; the others still run."""
    real = paper._assign

    def flaky(fpg, params):
        if params.method == "pe":
            raise RuntimeError("no luck")
        return real(fpg, params)

    monkeypatch.setattr(paper, "_assign", flaky)
    rows = run_paper_bench([0], [8], jobs=1)
    bad = [r for r in rows if not r.ok]
    assert {(r.method, r.refine) for r in bad} == {("pe", False), ("pe", True)}
    assert all(r.error == "assignment: RuntimeError: no luck" for r in bad)
    assert all(math.isnan(r.max_km) for r in bad)
    assert sum(r.ok for r in rows) == 4


def test_a_failing_graph_fails_the_whole_instance(monkeypatch) -> None:
    """If the FPG cannot be built, all six runs of the instance say so."""

    def broken(scenario, distances):
        raise ValueError("bad graph")

    monkeypatch.setattr(paper, "_build_fpg", broken)
    rows = run_instance(InstanceTask(0, 8))
    assert len(rows) == 6 and all(r.status == "error" for r in rows)
    assert rows[0].error == "graph: ValueError: bad graph"


def test_route_lengths_sum_leg_costs_and_check_coverage() -> None:
    """λ_i is the sum of straight legs; a missing target is refused."""
    fpg = euclidean_fpg(np.array([[0.0, 0.0]]), np.array([[3.0, 4.0], [3.0, 0.0]]))
    assert np.allclose(route_lengths(fpg, [[0, 1]]), [9.0])
    with pytest.raises(ValueError, match="exactly once"):
        route_lengths(fpg, [[0]])
