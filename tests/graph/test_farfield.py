"""Tests of missionplan.graph.farfield (certified fast sums of the eq. (2) kernel)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import missionplan.graph.farfield as ff
from missionplan.graph.farfield import kernel_sums, kernel_sums_exact


@pytest.fixture
def tiny_leaves(monkeypatch: pytest.MonkeyPatch) -> dict[str, int]:
    """Leaves of a few items and no cost-based P2P, so small inputs use deep trees and M2L."""
    monkeypatch.setattr(ff, "SOURCE_LEAF", 2)
    monkeypatch.setattr(ff, "TARGET_LEAF", 4)
    monkeypatch.setattr(ff, "DIRECT_MAX", 1)
    counts = {"accepted": 0, "uncertified": 0}
    traverse, certified = ff._traverse, ff._certified_round

    def spy_traverse(*args):
        out = traverse(*args)
        counts["accepted"] += len(out[0])
        return out

    def spy_round(*args):
        vals, ok = certified(*args)
        counts["uncertified"] += int((~ok).sum())
        return vals, ok

    monkeypatch.setattr(ff, "_traverse", spy_traverse)
    monkeypatch.setattr(ff, "_certified_round", spy_round)
    return counts


def _layout(rng: np.random.Generator, n: int, clustered: bool) -> np.ndarray:
    if not clustered:
        return rng.uniform(0.0, 10_000.0, (n, 2))
    centres = rng.uniform(0.0, 10_000.0, (3, 2))
    return centres[rng.integers(0, 3, n)] + rng.normal(0.0, 150.0, (n, 2))


def _points(rng: np.random.Generator, t: np.ndarray, m: int) -> np.ndarray:
    """Points close to threats (metres away), spread over the area, and far outside it."""
    near = t[rng.integers(0, len(t), m // 3)] + rng.normal(0.0, 5.0, (m // 3, 2))
    spread = rng.uniform(-1_000.0, 11_000.0, (m // 3, 2))
    far = rng.uniform(-60_000.0, 70_000.0, (m - 2 * (m // 3), 2))
    return np.vstack([near, spread, far])


@settings(max_examples=15, deadline=None)
@given(
    st.integers(0, 2**32 - 1),
    st.integers(20, 300),
    st.booleans(),
    st.sampled_from([2, 5, 8]),
)
def test_relative_error_within_tolerance(seed, n, clustered, order) -> None:
    """On uniform and clustered threats with weights in (0, 5], every point is within 1e-6."""
    rng = np.random.default_rng(seed)
    t = _layout(rng, n, clustered)
    w = rng.uniform(0.0, 5.0, n) + 1e-3
    x = _points(rng, t, 300)
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(ff, "SOURCE_LEAF", 2)
        mp.setattr(ff, "TARGET_LEAF", 4)
        mp.setattr(ff, "DIRECT_MAX", 1)
        fast = kernel_sums(x, t, w, 1e-6, order=order)
    exact = kernel_sums_exact(x, t, w)
    assert np.all(np.abs(fast - exact) <= 1e-6 * exact)


def test_far_field_is_actually_used(tiny_leaves) -> None:
    """The accuracy test above is not vacuous: multipole pairs are accepted and still exact."""
    rng = np.random.default_rng(3)
    t = _layout(rng, 400, clustered=True)
    w = rng.uniform(0.1, 5.0, 400)
    x = _points(rng, t, 600)
    fast = kernel_sums(x, t, w)
    exact = kernel_sums_exact(x, t, w)
    assert tiny_leaves["accepted"] > 100
    np.testing.assert_allclose(fast, exact, rtol=1e-6, atol=0.0)
    assert not np.array_equal(fast, exact)  # the far field was approximated somewhere


def test_certificate_repairs_a_reckless_acceptance(tiny_leaves, monkeypatch) -> None:
    """With pairs accepted far beyond their budget, the a-posteriori check still holds 1e-6."""
    monkeypatch.setattr(ff, "ACCEPT_FRACTION", 1e9)
    monkeypatch.setattr(ff, "ROUNDS", 1)
    rng = np.random.default_rng(5)
    t = _layout(rng, 300, clustered=False)
    w = rng.uniform(0.1, 5.0, 300)
    x = _points(rng, t, 400)
    fast = kernel_sums(x, t, w, order=2)
    exact = kernel_sums_exact(x, t, w)
    assert tiny_leaves["uncertified"] > 0
    assert np.all(np.abs(fast - exact) <= 1e-6 * exact)


@settings(max_examples=60, deadline=None)
@given(
    st.floats(0.0, 1.0),
    st.floats(0.0, 1.0),
    st.floats(0.0, 2 * np.pi),
    st.floats(0.0, 2 * np.pi),
    st.floats(0.0, 2 * np.pi),
    st.floats(1.05, 20.0),
    st.sampled_from([1, 3, 8]),
)
def test_error_bound_covers_the_truncated_kernel(fu, fv, au, av, ad, sep, p) -> None:
    """One source, one point: |kernel - truncated kernel| never exceeds the stated bound."""
    rho, r = 1.0, 0.7
    dist = sep * (rho + r)
    u = fu * rho * np.exp(1j * au)
    v = fv * r * np.exp(1j * av)
    big_d = dist * np.exp(1j * ad)
    g = ff._m2l_matrix(p)
    k = np.arange(p + 1)[:, None]
    a = np.arange(p + 1)[None, :]
    f_trunc = np.sum(g * u**k * v**a * big_d ** (-(k + a + 2.0)))
    exact = 1.0 / abs(big_d + v - u) ** 4
    bound = ff._error_per_weight(np.array([rho]), np.array([r]), np.array([dist]), p)[0]
    assert abs(exact - abs(f_trunc) ** 2) <= bound * (1 + 1e-9) + 1e-15 * exact


def test_points_on_threats_are_infinite_and_others_finite() -> None:
    """A point exactly on a threat has an infinite sum; its neighbours stay finite."""
    t = np.random.default_rng(1).uniform(0, 100, (50, 2))
    x = np.vstack([t[:3], t[:3] + 0.5])
    s = kernel_sums(x, t, np.ones(50))
    assert np.all(np.isinf(s[:3]))
    np.testing.assert_allclose(s[3:], kernel_sums_exact(x[3:], t, np.ones(50)), rtol=1e-6)


def test_duplicate_threats_and_degenerate_boxes(tiny_leaves) -> None:
    """Hundreds of coincident threats (tree stops at its depth) sum like one heavy threat."""
    t = np.vstack([np.full((300, 2), 5.0), [[40.0, 5.0]]])
    x = np.array([[5.0, 6.0], [100.0, -40.0], [40.0, 7.0], [5.0, 5.0 + 1e-6]])
    s = kernel_sums(x, t, np.ones(301))
    np.testing.assert_allclose(s, kernel_sums_exact(x, t, np.ones(301)), rtol=1e-6)
    one = kernel_sums(np.array([[7.0, 7.0]]), np.array([[7.0, 7.0 + 3.0]]), np.ones(1))
    assert one[0] == pytest.approx(3.0**-4, rel=1e-12)


def test_same_inputs_give_identical_output(tiny_leaves) -> None:
    """Deterministic: two runs agree bit for bit."""
    rng = np.random.default_rng(9)
    t, w = rng.uniform(0, 1000, (200, 2)), rng.uniform(0.5, 2, 200)
    x = rng.uniform(0, 1000, (500, 2))
    np.testing.assert_array_equal(kernel_sums(x, t, w), kernel_sums(x, t, w))


def test_empty_inputs() -> None:
    """No points gives an empty result; no threats gives zeros."""
    assert kernel_sums(np.zeros((0, 2)), np.ones((3, 2)), np.ones(3)).shape == (0,)
    assert kernel_sums(np.ones((2, 2)), np.zeros((0, 2)), np.zeros(0)).tolist() == [0.0, 0.0]


def test_near_threats_keep_the_precision_of_the_metres(tiny_leaves) -> None:
    """Points 10 µm from threats in a 40 km frame are summed from metres, not the unit box."""
    rng = np.random.default_rng(4)
    t = rng.uniform(0.0, 40_000.0, (200, 2))
    x = t[:50] + np.array([1e-5, 0.0])
    s = kernel_sums(x, t, np.ones(200))
    exact = kernel_sums_exact(x, t, np.ones(200))
    assert np.all(np.abs(s - exact) <= 1e-9 * exact)
