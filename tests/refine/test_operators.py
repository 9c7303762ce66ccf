"""Tests of the four exchange operators on the documented hand examples."""

from __future__ import annotations

import pytest

from missionplan.refine.operators import OPERATORS


def apply(name: str, pi: list[str], pj: list[str], p: int, q: int) -> tuple[list, list]:
    """Apply operator ``name`` to label lists (start first) at PPE positions (p, q)."""
    op = next(o for o in OPERATORS if o.name == name)
    n, m = len(pi) - 1, len(pj) - 1
    assert op.applies(p, n, q, m)
    (lo, hi, s, e), (lo2, hi2, s2, e2) = op.splices(p, n, q, m)
    return pi[:lo] + pj[s:e] + pi[hi:], pj[:lo2] + pi[s2:e2] + pj[hi2:]


PI = ["si", "a1", "a2", "a3"]
PJ = ["sj", "b1", "b2", "b3"]


def test_registry_has_four_named_operators() -> None:
    """OPERATORS holds op1..op4 in order."""
    assert [o.name for o in OPERATORS] == ["op1", "op2", "op3", "op4"]


@pytest.mark.parametrize(
    ("name", "new_i", "new_j"),
    [
        ("op1", ["si", "a1", "a2", "b3"], ["sj", "b1", "b2", "a3"]),
        ("op2", ["si", "a1", "b2", "b3"], ["sj", "b1", "a2", "a3"]),
        ("op3", ["si", "a1", "a2", "b3"], ["sj", "b1", "b2", "a3"]),
        ("op4", ["si", "a1", "b2", "a3"], ["sj", "b1", "a2", "b3"]),
    ],
)
def test_documented_example_at_a2_b2(name: str, new_i: list, new_j: list) -> None:
    """Each operator at PPE (a2, b2) gives exactly the routes in its docstring."""
    assert apply(name, PI, PJ, 2, 2) == (new_i, new_j)


def test_op3_swaps_only_successors_in_longer_paths() -> None:
    """op3 swaps a_{p+1} and b_{q+1} and keeps everything after them."""
    pi = ["si", "a1", "a2", "a3", "a4"]
    pj = ["sj", "b1", "b2", "b3", "b4"]
    assert apply("op3", pi, pj, 2, 2) == (
        ["si", "a1", "a2", "b3", "a4"],
        ["sj", "b1", "b2", "a3", "b4"],
    )


def test_op1_differs_from_op3_in_longer_paths() -> None:
    """op1 swaps whole tails where op3 swaps single successors."""
    pi = ["si", "a1", "a2", "a3", "a4"]
    pj = ["sj", "b1", "b2", "b3", "b4"]
    assert apply("op1", pi, pj, 2, 2) == (
        ["si", "a1", "a2", "b3", "b4"],
        ["sj", "b1", "b2", "a3", "a4"],
    )


def test_op3_with_missing_successor_moves_the_other() -> None:
    """At the last vertex of P_i, op3 moves b_{q+1} to the end of P_i."""
    assert apply("op3", PI, PJ, 3, 1) == (
        ["si", "a1", "a2", "a3", "b2"],
        ["sj", "b1", "b3"],
    )


def test_start_vertex_stays_in_place() -> None:
    """At a UAV start (p = 0) op1 hands over the whole path but the start stays first."""
    assert apply("op1", PI, PJ, 0, 1) == (["si", "b2", "b3"], ["sj", "b1", "a1", "a2", "a3"])


def test_op2_at_a_start_inserts_the_subpath_after_it() -> None:
    """op2 at (a2, s_j) gives a2's subpath to U_j right after s_j, and P_j's to U_i."""
    assert apply("op2", PI, PJ, 2, 0) == (["si", "a1", "b1", "b2", "b3"], ["sj", "a2", "a3"])


def test_op4_at_a_start_moves_the_vertex_alone() -> None:
    """op4 at (a2, s_j) moves a2 to just after s_j; nothing comes back."""
    assert apply("op4", PI, PJ, 2, 0) == (["si", "a1", "a3"], ["sj", "a2", "b1", "b2", "b3"])
    assert apply("op4", PI, PJ, 0, 2) == (["si", "b2", "a1", "a2", "a3"], ["sj", "b1", "b3"])


def test_two_starts_only_op1_and_op3_apply() -> None:
    """At a PPE of two starts, vertex-carrying op2 and op4 do not apply."""
    ok = [o.name for o in OPERATORS if o.applies(0, 3, 0, 3)]
    assert ok == ["op1", "op3"]


def test_no_op_cases_do_not_apply() -> None:
    """op1 and op3 do not apply where both PPE vertices are last (nothing to swap)."""
    for name in ("op1", "op3"):
        op = next(o for o in OPERATORS if o.name == name)
        assert not op.applies(3, 3, 3, 3)
        assert op.applies(2, 3, 3, 3)
