"""Tests of missionplan.graph.risk (step 3: eq. (2) and the keep-out test)."""

from __future__ import annotations

import tracemalloc

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

import missionplan.graph.farfield as ff
import missionplan.graph.risk as risk_mod
from missionplan.graph.risk import edge_risk, keepout_pairs


def _slow_risk(a: np.ndarray, b: np.ndarray, t: np.ndarray, w: np.ndarray) -> np.ndarray:
    out = []
    for p, q in zip(a, b, strict=True):
        length = np.hypot(*(q - p))
        total = 0.0
        for tj, wj in zip(t, w, strict=True):
            for f in (1 / 6, 1 / 2, 5 / 6):
                x = p + f * (q - p)
                total += wj / np.hypot(*(x - tj)) ** 4
        out.append(length * total)
    return np.array(out)


def _slow_blocked(a, b, t, r) -> tuple[set[tuple[int, int]], set[tuple[int, int]]]:
    """Brute-force hits, and the pairs too close to tangent to call (|d - r| < 1e-9)."""
    hits, unsure = set(), set()
    for i, (p, q) in enumerate(zip(a, b, strict=True)):
        for j, (c, rad) in enumerate(zip(t, r, strict=True)):
            d = q - p
            dd = float(d @ d)
            s = 0.0 if dd == 0 else min(1.0, max(0.0, float((c - p) @ d) / dd))
            dist = float(np.hypot(*(p + s * d - c)))
            if rad > 0 and abs(dist - rad) < 1e-9:
                unsure.add((i, j))
            elif rad > 0 and dist < rad:
                hits.add((i, j))
    return hits, unsure


def test_eq2_by_hand() -> None:
    """A 6 m edge next to one threat: r = 6 · (1/d1⁴ + 1/d2⁴ + 1/d3⁴) with d by Pythagoras."""
    a, b = np.array([[0.0, 0.0]]), np.array([[6.0, 0.0]])
    t = np.array([[3.0, 4.0]])
    # Sample points x = 1, 3, 5: distances √(4+16), 4, √(4+16).
    expected = 6.0 * (1 / 20.0**2 + 1 / 4.0**4 + 1 / 20.0**2)
    assert edge_risk(a, b, t)[0] == pytest.approx(expected, rel=1e-12)


def test_eq2_weights_scale_and_duplicates_add() -> None:
    """A weight-2 threat counts like two coincident unit threats."""
    a, b = np.array([[0.0, 0.0]]), np.array([[10.0, 3.0]])
    one = edge_risk(a, b, np.array([[4.0, 7.0]]), np.array([2.0]))
    two = edge_risk(a, b, np.array([[4.0, 7.0], [4.0, 7.0]]))
    assert one[0] == pytest.approx(two[0], rel=1e-12)
    assert one[0] > 0


def test_zero_length_and_no_threat_edges_have_zero_risk() -> None:
    """Zero-length edges and threat-free scenarios carry no risk."""
    a = np.array([[1.0, 1.0], [0.0, 0.0]])
    b = np.array([[1.0, 1.0], [5.0, 0.0]])
    assert edge_risk(a, b, np.array([[1.0, 1.0]]))[0] == 0.0
    assert edge_risk(a, b, np.zeros((0, 2))).tolist() == [0.0, 0.0]


pts = arrays(float, (7, 2), elements=st.floats(0, 1000, allow_nan=False))


@settings(max_examples=40, deadline=None)
@given(pts, pts, arrays(float, (5, 2), elements=st.floats(0, 1000)), st.integers(1, 40))
def test_eq2_matches_slow_loop(a, b, t, chunk) -> None:
    """The chunked vectorized eq. (2) equals a plain triple loop, whatever the chunk size."""
    t = t + 0.5  # keep sample points off the threats (finite risks)
    w = np.linspace(0.5, 2.0, len(t))
    old = risk_mod.CHUNK_ELEMENTS
    risk_mod.CHUNK_ELEMENTS = 3 * len(t) * chunk
    try:
        fast = edge_risk(a, b, t, w)
    finally:
        risk_mod.CHUNK_ELEMENTS = old
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        slow = _slow_risk(a, b, t, w)
    finite = np.isfinite(slow)
    np.testing.assert_allclose(fast[finite], slow[finite], rtol=1e-9)


def test_keepout_blocks_crossing_edge_not_tangent_one() -> None:
    """An edge through a circle is blocked; one exactly tangent to it is not."""
    a = np.array([[-10.0, 0.0], [-10.0, 5.0], [-10.0, 5.1]])
    b = np.array([[10.0, 0.0], [10.0, 5.0], [10.0, 5.1]])
    pairs = keepout_pairs(a, b, np.array([[0.0, 0.0]]), np.array([5.0]))
    assert pairs.tolist() == [[0, 0]]


def test_zero_radius_never_blocks() -> None:
    """A threat without keep-out radius blocks nothing, even an edge through it."""
    pairs = keepout_pairs(
        np.array([[-1.0, 0.0]]), np.array([[1.0, 0.0]]), np.zeros((1, 2)), np.zeros(1)
    )
    assert len(pairs) == 0


@settings(max_examples=40, deadline=None)
@given(
    arrays(float, (12, 2), elements=st.floats(0, 100)),
    arrays(float, (12, 2), elements=st.floats(0, 100)),
    arrays(float, (6, 2), elements=st.floats(0, 100)),
    arrays(float, (6,), elements=st.floats(0, 30)),
)
def test_keepout_matches_brute_force(a, b, t, r) -> None:
    """The tree-prefiltered keep-out test finds exactly the brute-force (edge, threat) hits."""
    got = {tuple(p) for p in keepout_pairs(a, b, t, r).tolist()}
    hits, unsure = _slow_blocked(a, b, t, r)
    assert got - unsure == hits


def _exact_risk(a: np.ndarray, b: np.ndarray, t: np.ndarray, w: np.ndarray) -> np.ndarray:
    """eq. (2) by the exact all-pairs path, whatever the threat count."""
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(risk_mod, "FARFIELD_MIN_THREATS", 10**9)
        return edge_risk(a, b, t, w)


def _edges(rng: np.random.Generator, t: np.ndarray, e: int) -> tuple[np.ndarray, np.ndarray]:
    """Short edges grazing threats, long edges across the area, and edges far outside it."""
    k = e // 3
    a_near = t[rng.integers(0, len(t), k)] + rng.normal(0.0, 20.0, (k, 2))
    a_mid = rng.uniform(0.0, 10_000.0, (k, 2))
    a_far = rng.uniform(30_000.0, 50_000.0, (e - 2 * k, 2))
    a = np.vstack([a_near, a_mid, a_far])
    b = a + rng.normal(0.0, 400.0, a.shape)
    return a, b


@settings(max_examples=12, deadline=None)
@given(st.integers(0, 2**32 - 1), st.booleans())
def test_fast_path_within_1e6_of_exact(seed, clustered) -> None:
    """Above the crossover, every edge's risk is within 1e-6 (relative) of the exact eq. (2)."""
    rng = np.random.default_rng(seed)
    n = 400
    if clustered:
        c = rng.uniform(0.0, 10_000.0, (4, 2))
        t = c[rng.integers(0, 4, n)] + rng.normal(0.0, 200.0, (n, 2))
    else:
        t = rng.uniform(0.0, 10_000.0, (n, 2))
    w = rng.choice([0.0, 0.5, 1.0, 2.5, 5.0], n) * rng.uniform(0.9, 1.0, n)
    a, b = _edges(rng, t, 450)
    exact = _exact_risk(a, b, t, w)
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(risk_mod, "FARFIELD_MIN_THREATS", 1)
        mp.setattr(ff, "SOURCE_LEAF", 4)
        mp.setattr(ff, "TARGET_LEAF", 8)
        mp.setattr(ff, "DIRECT_MAX", 8)
        fast = edge_risk(a, b, t, w)
    assert np.all(np.abs(fast - exact) <= 1e-6 * exact)


def test_crossover_picks_the_path(monkeypatch) -> None:
    """Below FARFIELD_MIN_THREATS the exact path runs, from it on the fast one."""
    calls: list[int] = []

    def spy(points, t, w, rtol):
        calls.append(len(t))
        return ff.kernel_sums(points, t, w, rtol)

    monkeypatch.setattr(risk_mod, "kernel_sums", spy)
    monkeypatch.setattr(risk_mod, "FARFIELD_MIN_THREATS", 10)
    a, b = np.array([[0.0, 0.0]]), np.array([[6.0, 0.0]])
    t = np.column_stack([np.arange(10.0), np.full(10, 4.0)])
    w = np.ones(10)
    w[0] = 0.0  # zero weights do not count towards the crossover
    exact = edge_risk(a, b, t, w)
    assert calls == []
    fast = edge_risk(a, b, np.vstack([t, [[50.0, 50.0]]]), np.append(w, 1.0))
    assert calls == [10]
    assert fast[0] > exact[0]


def test_fast_path_zero_length_and_on_threat_edges(monkeypatch) -> None:
    """The fast path keeps the exact path's conventions: 0 for points, inf on a threat."""
    monkeypatch.setattr(risk_mod, "FARFIELD_MIN_THREATS", 1)
    t = np.random.default_rng(2).uniform(0, 100, (30, 2))
    a = np.array([[3.0, 3.0], t[0] - [1.0, 0.0], [0.0, 0.0]])
    b = np.array([[3.0, 3.0], t[0] + [5.0, 0.0], [1.0, 1.0]])  # 1/6 of edge 1 is on t[0]
    r = edge_risk(a, b, t)
    assert r[0] == 0.0
    assert np.isinf(r[1])
    assert r[2] == pytest.approx(_exact_risk(a, b, t, np.ones(30))[2], rel=1e-6)


def test_memory_bounded_at_5000_threats_by_15000_edges() -> None:
    """The paper-scale worst case stays far below the 1.8 GB an all-pairs array would take."""
    rng = np.random.default_rng(0)
    t, w = rng.uniform(0, 40_000, (5000, 2)), rng.uniform(0, 5, 5000)
    a = rng.uniform(0, 40_000, (15_000, 2))
    b = a + rng.normal(0, 700, a.shape)
    tracemalloc.start()
    try:
        r = edge_risk(a, b, t, w)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert np.all(np.isfinite(r)) and np.all(r > 0)
    assert peak < 150e6
