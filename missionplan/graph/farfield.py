"""Fast, certified sums of the eq. (2) kernel: ``S(x) = Σ_j w_j |x - t_j|^-4`` at many points.

Eq. (2) of the paper (§1.2, step 3) needs ``S`` at three points of every AWG edge. Summing
every threat at every point is Θ(E · N_D); this module does it in about
``O((E + N_D) log(E + N_D))`` with a dual-tree fast multipole method (FMM) whose error is
certified *per point*, relative to the exact sum.

Method
------
Threats (sources) and evaluation points (targets) go into adaptive quadtrees (Morton
order; leaves of at most ``SOURCE_LEAF`` / ``TARGET_LEAF`` items; node centre = centre of
its items' bounding box, radius = largest item distance from it). In complex coordinates
the kernel is an analytic factor times its conjugate,
``|z - ζ|^-4 = (z - ζ)^-2 · conj(z - ζ)^-2``. For a target node T (centre ``c_t``, radius
``r``), a source node S (centre ``c_s``, radius ``ρ``), ``D = c_t - c_s``, a point
``x = c_t + v`` and a threat ``c_s + u``:

    (D + v - u)^-2 = Σ_{k ≤ p} Σ_{a ≤ p} g_ka u^k v^a D^-(k+a+2) + tail,
    g_ka = (k+1) (-1)^a C(k+a+1, a),

so S's field on T is the local expansion ``Σ_{a,b ≤ p} L_ab v^a conj(v)^b`` with
``L = |D|^-4 diag(D^-a) Gᵀ M' G diag(conj(D)^-b)``, ``M'_kl = D^-k M_kl conj(D)^-l`` and
``M_kl = Σ_{j∈S} w_j u_j^k conj(u_j)^l`` the (p+1)² moments of S. M2L is then two real
matrix products for a whole chunk of pairs (BLAS); L2L re-centres a polynomial exactly;
L2P evaluates it at the points of each target leaf. Pairs that are cheap
(``|T|·|S| ≤ DIRECT_MAX``) or leaf pairs that are not accepted are summed exactly (P2P,
from coordinate differences, in padded dense blocks per target leaf). A pair that is
neither is split at its larger node.

Error bound
-----------
With ``x_s = ρ/|D|``, ``x_t = r/|D|`` and ``x_s + x_t < 1``, the positive double series
``Σ_{k,a} |g_ka| x_s^k x_t^a = (1 - x_s - x_t)^-2`` majorises the analytic factor, so its
truncation error is at most ``δ = |D|^-2 ((1-x_s-x_t)^-2 - Σ_{k,a ≤ p} |g_ka| x_s^k x_t^a)``
and that of the kernel (``|f|² - |f̃|² ≤ 2Fδ``, ``F = |D|^-2 (1-x_s-x_t)^-2``) at most
``2 F δ`` per unit weight: the interaction's bound is ``B = W_S · 2Fδ``, ``W_S = Σ_{j∈S} w_j``
(``δ`` is computed by difference; ``1e-13 F`` is added to cover its rounding).

A pair is accepted when ``B ≤ κ · ε · S_min(T)``, with ``S_min(T)`` a lower bound of ``S``
on T's points (the exact sum over each point's ``KNN`` nearest threats; all terms are
positive), ``ε = rtol / 2`` (the other half covers floating-point rounding) and
``κ = ACCEPT_FRACTION``. Every threat reaches a point through exactly one accepted pair or
through P2P, so the point's error is at most the sum ``B(x)`` of the bounds of the
accepted pairs of its leaf and the leaf's ancestors. The result is then *certified* a
posteriori: a point is kept when ``B(x) ≤ ε (Ŝ(x) - B(x))`` (and ``Ŝ - B ≤ S``, so its
relative error is ≤ ε); the others are recomputed with ``κ / 8`` (up to ``ROUNDS``
rounds) and finally exactly. Hence every returned sum is within ``rtol`` of the exact one,
whatever the threat layout (clusters, weights, points far from every threat). An edge's
eq. (2) risk is a positive sum of three point sums, so it inherits the relative bound.
The REG threshold θ_r is a quantile of these risks: a 1e-6 relative error can only move
an edge across θ_r when its risk is within 1e-6 of θ_r, which is harmless.

Measured (one core, process time, the three eq. (2) points of every AWG edge of
``random_instance(0, n_targets=48, n_threats=n)``; exact all-pairs sum in brackets):
n = 500: 0.045 s (0.043), 1,000: 0.10 (0.15), 2,000: 0.21 (0.34), 4,000: 0.42 (0.97),
8,000: 0.91 (~4); largest relative error seen 2e-8. ``ORDER = 8``, the leaf sizes,
``KNN``, ``ACCEPT_FRACTION`` and ``DIRECT_MAX`` were tuned on these runs (each within
~15 % of the others nearby).

Points on a threat (``S = ∞``) get ``∞`` without entering the trees. Everything is
deterministic (no randomness; fixed summation order for fixed inputs) and memory is
bounded by chunking: at most about ``CHUNK_PAIRS`` items per temporary.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from math import comb

import numpy as np
from scipy.spatial import cKDTree

__all__ = [
    "ORDER",
    "SOURCE_LEAF",
    "TARGET_LEAF",
    "KNN",
    "ACCEPT_FRACTION",
    "DIRECT_MAX",
    "ROUNDS",
    "CHUNK_PAIRS",
    "M2L_CHUNK",
    "kernel_sums",
    "kernel_sums_exact",
]

ORDER = 8
SOURCE_LEAF = 32
TARGET_LEAF = 128
KNN = 2
ACCEPT_FRACTION = 0.25
DIRECT_MAX = 512
ROUNDS = 3
CHUNK_PAIRS = 1 << 18
M2L_CHUNK = 128  # pairs per M2L batch: keeps each BLAS call single-threaded (see _locals)
_DEPTH = 24  # Morton bits per axis: cells down to 2^-24 of the box, duplicates stop there


@dataclass(frozen=True, eq=False)
class _Tree:
    """An adaptive quadtree over ``xy[perm]``; node ``i`` holds sorted items ``start:stop``.

    ``xy`` are the sorted normalised coordinates (unit box) used by the expansions, ``raw``
    the same items in metres, used by the exact P2P sums so that near threats keep the
    precision of the caller's coordinates.

    ``level[i]`` increases with ``i`` (nodes are stored level by level), ``child`` is
    ``-1`` where a quadrant is empty, ``parent[0] == -1``.
    """

    perm: np.ndarray
    xy: np.ndarray
    start: np.ndarray
    stop: np.ndarray
    level: np.ndarray
    parent: np.ndarray
    child: np.ndarray
    center: np.ndarray
    radius: np.ndarray
    raw: np.ndarray

    @property
    def leaf(self) -> np.ndarray:
        return (self.child < 0).all(axis=1)


def _spread(v: np.ndarray) -> np.ndarray:
    """Interleave zeros between the low 32 bits of ``v`` (Morton helper)."""
    x = v.astype(np.uint64) & np.uint64(0xFFFFFFFF)
    for shift, mask in (
        (16, 0x0000FFFF0000FFFF),
        (8, 0x00FF00FF00FF00FF),
        (4, 0x0F0F0F0F0F0F0F0F),
        (2, 0x3333333333333333),
        (1, 0x5555555555555555),
    ):
        x = (x | (x << np.uint64(shift))) & np.uint64(mask)
    return x


def _segments(start: np.ndarray, stop: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Item indices of the ranges ``start:stop`` concatenated, and the range of each item."""
    counts = stop - start
    owner = np.repeat(np.arange(len(start)), counts)
    offs = np.cumsum(counts) - counts
    return np.arange(counts.sum()) - offs[owner] + start[owner], owner


def _segment_reduce(
    ufunc: np.ufunc, values: np.ndarray, start: np.ndarray, stop: np.ndarray
) -> np.ndarray:
    """``ufunc.reduce`` of each (non-empty) range, ``values`` laid out as ``_segments`` does."""
    counts = stop - start
    return ufunc.reduceat(values, np.cumsum(counts) - counts, axis=0)


def _build_tree(xy: np.ndarray, leaf_size: int, raw: np.ndarray) -> _Tree:
    """Split nodes with more than ``leaf_size`` items into quadrants (xy in [0, 1]²)."""
    cells = np.clip((xy * (1 << _DEPTH)).astype(np.int64), 0, (1 << _DEPTH) - 1)
    codes = _spread(cells[:, 0]) | (_spread(cells[:, 1]) << np.uint64(1))
    perm = np.argsort(codes, kind="stable")
    codes, pts = codes[perm], xy[perm]
    starts, stops, levels = [np.array([0])], [np.array([len(xy)])], [0]
    parents = [np.array([-1])]
    cur = np.array([0])  # global ids of the nodes at the current level
    n_nodes = 1
    child = [np.full((1, 4), -1)]
    for lev in range(_DEPTH):
        s, e = starts[-1], stops[-1]
        split = np.flatnonzero(e - s > leaf_size)
        if len(split) == 0:
            break
        key = codes >> np.uint64(2 * (_DEPTH - lev - 1))
        prefix = key[s[split]] & ~np.uint64(3)
        want = prefix[:, None] + np.arange(4, dtype=np.uint64)[None, :]
        lo = np.searchsorted(key, want, side="left")
        hi = np.searchsorted(key, want, side="right")
        nonempty = hi > lo
        ids = np.full(want.shape, -1)
        ids[nonempty] = n_nodes + np.arange(nonempty.sum())
        child[-1][split] = ids
        starts.append(lo[nonempty])
        stops.append(hi[nonempty])
        parents.append(np.repeat(cur[split], nonempty.sum(axis=1)))
        levels.append(lev + 1)
        cur = ids[nonempty]
        n_nodes += len(cur)
        child.append(np.full((len(cur), 4), -1))
    start, stop = np.concatenate(starts), np.concatenate(stops)
    level = np.concatenate([np.full(len(a), lv) for a, lv in zip(starts, levels, strict=True)])
    items, owner = _segments(start, stop)
    lo = _segment_reduce(np.minimum, pts[items], start, stop)
    hi = _segment_reduce(np.maximum, pts[items], start, stop)
    center = (lo + hi) / 2.0
    dist = np.hypot(*(pts[items] - center[owner]).T)
    radius = _segment_reduce(np.maximum, dist, start, stop)
    return _Tree(
        perm=perm,
        xy=pts,
        start=start,
        stop=stop,
        level=level,
        parent=np.concatenate(parents),
        child=np.vstack(child),
        center=center,
        radius=radius,
        raw=raw[perm],
    )


def _powers(z: np.ndarray, p: int) -> np.ndarray:
    """``z^k`` for ``k = 0 … p``, shape ``(len(z), p + 1)``."""
    out = np.empty((len(z), p + 1), dtype=complex)
    out[:, 0] = 1.0
    for k in range(1, p + 1):
        out[:, k] = out[:, k - 1] * z
    return out


def _chunks(n: int, size: int) -> list[slice]:
    """Consecutive slices of at most ``size`` covering ``range(n)``."""
    return [slice(lo, min(lo + size, n)) for lo in range(0, n, max(1, size))]


def _moments(tree: _Tree, w_sorted: np.ndarray, p: int) -> np.ndarray:
    """``M_kl = Σ_j w_j u_j^k conj(u_j)^l`` of every node about its centre, (N, p+1, p+1)."""
    k1 = p + 1
    out = np.zeros((len(tree.start), k1, k1), dtype=complex)
    items, owner = _segments(tree.start, tree.stop)  # owner is non-decreasing
    c = tree.center[:, 0] + 1j * tree.center[:, 1]
    z = tree.xy[:, 0] + 1j * tree.xy[:, 1]
    for sl in _chunks(len(items), max(1, CHUNK_PAIRS // (k1 * k1))):
        it, ow = items[sl], owner[sl]
        up = _powers(z[it] - c[ow], p)
        terms = (w_sorted[it][:, None, None] * up[:, :, None]) * np.conj(up)[:, None, :]
        first = np.flatnonzero(np.r_[True, ow[1:] != ow[:-1]])
        out[ow[first]] += np.add.reduceat(terms, first, axis=0)
    return out


@lru_cache(maxsize=8)
def _m2l_matrix(p: int) -> np.ndarray:
    """``G_ka = (k+1) (-1)^a C(k+a+1, a)`` for ``k, a ≤ p`` (see module docstring)."""
    k = np.arange(p + 1)[:, None]
    a = np.arange(p + 1)[None, :]
    binom = np.array([[comb(i + j + 1, j) for j in range(p + 1)] for i in range(p + 1)])
    g = (k + 1) * (-1.0) ** a * binom
    g.setflags(write=False)
    return g


def _shift_matrix(delta: np.ndarray, p: int) -> np.ndarray:
    """``B_ai = C(a, i) δ^(a-i)`` (a ≥ i), the exact re-centring of a degree-p polynomial."""
    binom = np.array([[comb(a, i) if a >= i else 0 for i in range(p + 1)] for a in range(p + 1)])
    dpow = _powers(delta, p)
    expo = np.subtract.outer(np.arange(p + 1), np.arange(p + 1)).clip(0)
    return binom[None, :, :] * dpow[:, expo]


def _error_per_weight(rho: np.ndarray, r: np.ndarray, dist: np.ndarray, p: int) -> np.ndarray:
    """Upper bound of one interaction's error per unit source weight (module docstring).

    With ``x_s = ρ/|D|``, ``x_t = r/|D|`` the analytic factor's majorant is
    ``F = |D|^-2 (1 - x_s - x_t)^-2 = |D|^-2 Σ_{k,a} c_ka x_s^k x_t^a``; its truncation error
    is ``δ = F - |D|^-2 Σ_{k,a ≤ p} c_ka x_s^k x_t^a`` and the kernel's is ``≤ 2 F δ``.
    ``δ`` is computed by difference, so ``1e-13 F`` is added to cover its rounding.
    """
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        xs, xt = rho / dist, r / dist
        conv = xs + xt < 1.0
        xs, xt = np.where(conv, xs, 0.0), np.where(conv, xt, 0.0)
        full = 1.0 / (1.0 - xs - xt) ** 2
        c = np.abs(_m2l_matrix(p))
        part = np.einsum("nk,ka,na->n", _real_powers(xs, p), c, _real_powers(xt, p))
        delta = np.maximum(full - part, 0.0) + 1e-13 * full
        bound = 2.0 * full * delta / dist**4
    return np.where(conv, bound, np.inf)


def _real_powers(x: np.ndarray, p: int) -> np.ndarray:
    """``x^k`` for ``k = 0 … p``, shape ``(len(x), p + 1)``, real."""
    return x[:, None] ** np.arange(p + 1)[None, :]


def _traverse(
    tt: _Tree, st: _Tree, allowed: np.ndarray, weight: np.ndarray, p: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Dual-tree walk: accepted (target, source) node pairs and exact (leaf, leaf) pairs.

    A pair goes to P2P when ``|T|·|S| ≤ DIRECT_MAX`` (cheaper than an M2L); else it is
    accepted when its error bound ``weight[s] · _error_per_weight(ρ_s, r_t, |D|)`` is at
    most ``allowed[t]``; else two leaves go to P2P and any other pair is split at its
    larger node (at the one that is not a leaf, if only one is). Returns accepted targets,
    sources and bounds, then the P2P pairs' targets and sources.
    """
    t_leaf, s_leaf = tt.leaf, st.leaf
    t_n, s_n = tt.stop - tt.start, st.stop - st.start
    t, s = np.array([0]), np.array([0])
    acc_t, acc_s, acc_e, near_t, near_s = [], [], [], [], []
    while len(t):
        d = tt.center[t] - st.center[s]
        dist = np.hypot(d[:, 0], d[:, 1])
        err = weight[s] * _error_per_weight(st.radius[s], tt.radius[t], dist, p)
        lt, ls = t_leaf[t], s_leaf[s]
        direct = (t_n[t] * s_n[s] <= DIRECT_MAX) | (lt & ls & ~(err <= allowed[t]))
        ok = ~direct & (err <= allowed[t])
        acc_t.append(t[ok])
        acc_s.append(s[ok])
        acc_e.append(err[ok])
        near_t.append(t[direct])
        near_s.append(s[direct])
        rest = ~ok & ~direct
        split_t = rest & ~lt & (ls | (tt.radius[t] >= st.radius[s]))
        split_s = rest & ~split_t
        ct = tt.child[t[split_t]].ravel()
        rs = np.repeat(s[split_t], 4)
        cs = st.child[s[split_s]].ravel()
        rt = np.repeat(t[split_s], 4)
        t = np.concatenate([ct[ct >= 0], rt[cs >= 0]])
        s = np.concatenate([rs[ct >= 0], cs[cs >= 0]])
    return tuple(np.concatenate(v) for v in (acc_t, acc_s, acc_e, near_t, near_s))  # type: ignore[return-value]


def _m2l(
    tt: _Tree, st: _Tree, moments_t: np.ndarray, t: np.ndarray, s: np.ndarray, p: int
) -> np.ndarray:
    """M2L of the pairs ``(t, s)``: local coefficients laid out (a, P, b).

    ``moments_t`` is the (k, N, l) transpose of the moments, so that the gather and both
    products with the real matrix G are plain contiguous BLAS calls: the first contracts
    ``k`` on the float view, the second ``l`` against ``G ⊗ I₂`` (real and imaginary
    parts side by side).
    """
    k1 = p + 1
    g = _m2l_matrix(p)
    d = tt.center[t] - st.center[s]
    dz = d[:, 0] + 1j * d[:, 1]
    e = _powers(1.0 / dz, p)
    ec = np.conj(e)
    mp = moments_t[:, s, :]  # (k, P, l)
    mp *= e.T[:, :, None]
    mp *= ec[None, :, :]
    y = (g.T @ mp.view(float).reshape(k1, -1)).reshape(-1, 2 * k1)  # (a·P, 2l)
    x = (y @ np.kron(g, np.eye(2))).view(complex).reshape(k1, len(t), k1)  # (a, P, b)
    x *= (e / np.abs(dz)[:, None] ** 4).T[:, :, None]
    x *= ec[None, :, :]
    return x


def _locals(
    tt: _Tree, st: _Tree, moments: np.ndarray, acc_t: np.ndarray, acc_s: np.ndarray, p: int
) -> np.ndarray:
    """Local expansions of every target node: M2L of the accepted pairs, then L2L down.

    M2L runs in batches of ``M2L_CHUNK`` pairs: small enough that OpenBLAS does not
    thread the products (on a shared 2-core machine threaded calls measured 2× slower),
    large enough that numpy's per-call overhead stays below 10 %.
    """
    k1 = p + 1
    local = np.zeros((len(tt.start), k1, k1), dtype=complex)
    moments_t = np.ascontiguousarray(moments.transpose(1, 0, 2))
    order = np.argsort(acc_t, kind="stable")
    acc_t, acc_s = acc_t[order], acc_s[order]
    for sl in _chunks(len(acc_t), M2L_CHUNK):
        t, s = acc_t[sl], acc_s[sl]
        contrib = _m2l(tt, st, moments_t, t, s, p)
        first = np.flatnonzero(np.r_[True, t[1:] != t[:-1]])
        local[t[first]] += np.add.reduceat(contrib, first, axis=1).transpose(1, 0, 2)
    for lev in range(1, int(tt.level.max(initial=0)) + 1):
        nodes = np.flatnonzero(tt.level == lev)
        par = tt.parent[nodes]
        d = tt.center[nodes] - tt.center[par]
        b = _shift_matrix(d[:, 0] + 1j * d[:, 1], p)
        local[nodes] += np.swapaxes(b, 1, 2) @ local[par] @ np.conj(b)
    return local


def _down_sums(tt: _Tree, node: np.ndarray, value: np.ndarray) -> np.ndarray:
    """Per node: the sum of ``value`` over the entries at the node and all its ancestors."""
    out = np.bincount(node, weights=value, minlength=len(tt.start))
    for lev in range(1, int(tt.level.max(initial=0)) + 1):
        nodes = np.flatnonzero(tt.level == lev)
        out[nodes] += out[tt.parent[nodes]]
    return out


def _leaf_items(tt: _Tree) -> tuple[np.ndarray, np.ndarray]:
    """Sorted item indices covered by the leaves, and the leaf (node id) of each."""
    leaves = np.flatnonzero(tt.leaf)
    items, owner = _segments(tt.start[leaves], tt.stop[leaves])
    return items, leaves[owner]


def _evaluate_locals(tt: _Tree, local: np.ndarray, p: int) -> np.ndarray:
    """L2P: each sorted point's value of its leaf's local expansion."""
    items, node = _leaf_items(tt)
    out = np.zeros(len(tt.xy))
    k1 = p + 1
    for sl in _chunks(len(items), max(1, CHUNK_PAIRS // (k1 * k1))):
        it, nd = items[sl], node[sl]
        v = tt.xy[it] - tt.center[nd]
        vp = _powers(v[:, 0] + 1j * v[:, 1], p)
        out[it] = np.einsum("na,nab,nb->n", vp, local[nd], np.conj(vp)).real
    return out


def _near(
    tt: _Tree, st: _Tree, w_sorted: np.ndarray, near_t: np.ndarray, near_s: np.ndarray
) -> np.ndarray:
    """P2P: exact sums (in m⁻⁴, from the raw coordinates) of the pairs summed directly.

    Those are the cheap pairs and the leaf pairs that were not accepted.

    The threats of each target leaf's exact pairs are gathered into one padded row (pad:
    weight 0 far away), leaves sorted by row length, and each chunk of leaves is one dense
    (leaves × points × threats) block: no per-pair index arithmetic.
    """
    out = np.zeros(len(tt.xy))
    if len(near_t) == 0:
        return out
    # A pair with an inner target node becomes one pair per leaf below it (rows ≤ leaf size).
    leaf_ids = np.flatnonzero(tt.leaf)
    leaf_ids = leaf_ids[np.argsort(tt.start[leaf_ids], kind="stable")]
    first_leaf = np.searchsorted(tt.start[leaf_ids], tt.start[near_t], side="left")
    last_leaf = np.searchsorted(tt.start[leaf_ids], tt.stop[near_t], side="left")
    pos, owner = _segments(first_leaf, last_leaf)
    near_t, near_s = leaf_ids[pos], near_s[owner]
    order = np.argsort(near_t, kind="stable")
    near_t, near_s = near_t[order], near_s[order]
    thr, _ = _segments(st.start[near_s], st.stop[near_s])
    leaves, first = np.unique(near_t, return_index=True)
    n_thr = np.add.reduceat(st.stop[near_s] - st.start[near_s], first)
    row = np.repeat(np.arange(len(leaves)), n_thr)
    col = np.arange(len(thr)) - np.repeat(np.cumsum(n_thr) - n_thr, n_thr)
    # Leaves grouped by point count (powers of two), then by row length, so that padded
    # blocks waste little; the flat (row, col, threat) entries in that order.
    n_pts = tt.stop[leaves] - tt.start[leaves]
    bucket = np.ceil(np.log2(n_pts)).astype(np.int64)
    by_len = np.lexsort((n_thr, bucket))
    rank = np.empty_like(by_len)
    rank[by_len] = np.arange(len(by_len))
    flat = np.argsort(rank[row], kind="stable")
    rrow, col, thr = rank[row][flat], col[flat], thr[flat]
    row_end = np.cumsum(n_thr[by_len])
    sx = np.vstack([st.raw, [[1e70, 1e70]]])
    sw = np.append(w_sorted, 0.0)
    b_sorted, m_sorted, p_sorted = bucket[by_len], n_thr[by_len], n_pts[by_len]
    lo = 0
    while lo < len(leaves):
        width = 1 << int(b_sorted[lo])
        hi = lo + 1
        while (
            hi < len(leaves)
            and b_sorted[hi] == b_sorted[lo]
            and (hi + 1 - lo) * width * m_sorted[hi] <= CHUNK_PAIRS
        ):
            hi += 1
        width = int(p_sorted[lo:hi].max())
        m = int(m_sorted[hi - 1])
        a, b = (row_end[lo - 1] if lo else 0), row_end[hi - 1]
        idx = np.full((hi - lo, m), len(st.xy))
        idx[rrow[a:b] - lo, col[a:b]] = thr[a:b]
        chunk = leaves[by_len[lo:hi]]
        pmask = np.arange(width)[None, :] < p_sorted[lo:hi, None]
        pidx = np.where(pmask, tt.start[chunk][:, None] + np.arange(width)[None, :], 0)
        d2 = tt.raw[pidx, 0][:, :, None] - sx[idx, 0][:, None, :]
        dy = tt.raw[pidx, 1][:, :, None] - sx[idx, 1][:, None, :]
        d2 *= d2
        dy *= dy
        d2 += dy
        d2 *= d2
        np.divide(1.0, d2, out=d2)
        val = np.matmul(d2, sw[idx][:, :, None])[:, :, 0]
        out += np.bincount(pidx[pmask], weights=val[pmask], minlength=len(out))
        lo = hi
    return out


def kernel_sums_exact(points: np.ndarray, threat_xy: np.ndarray, weight: np.ndarray) -> np.ndarray:
    """``Σ_j w_j |x_i - t_j|^-4`` for every point, all pairs (chunked; reference)."""
    x = np.asarray(points, dtype=float).reshape(-1, 2)
    t = np.asarray(threat_xy, dtype=float).reshape(-1, 2)
    w = np.asarray(weight, dtype=float).reshape(-1)
    out = np.zeros(len(x))
    if len(t) == 0:
        return out
    for sl in _chunks(len(x), max(1, CHUNK_PAIRS // len(t))):
        d2 = (x[sl, 0, None] - t[:, 0]) ** 2 + (x[sl, 1, None] - t[:, 1]) ** 2
        with np.errstate(divide="ignore"):
            out[sl] = (1.0 / (d2 * d2)) @ w
    return out


def kernel_sums(
    points: np.ndarray,
    threat_xy: np.ndarray,
    weight: np.ndarray,
    rtol: float = 1e-6,
    *,
    order: int = ORDER,
) -> np.ndarray:
    """``S(x_i) = Σ_j w_j |x_i - t_j|^-4`` with relative error ≤ ``rtol`` at every point.

    Parameters
    ----------
    points:
        (P, 2) evaluation points (m).
    threat_xy, weight:
        (N, 2) threat positions and (N,) weights ``w_j ≥ 0`` (zero weights are allowed;
        :func:`missionplan.graph.risk.edge_risk` drops them first, which is cheaper).
    rtol:
        Certified relative error per point (module docstring); the method spends half of
        it on truncation and keeps the rest for rounding.
    order:
        Expansion order ``p``; any ``p ≥ 1`` meets ``rtol``, ``ORDER`` is the fastest measured.

    Returns
    -------
    numpy.ndarray
        (P,) sums in m⁻⁴; ``inf`` at points on a threat.
    """
    x = np.asarray(points, dtype=float).reshape(-1, 2)
    t = np.asarray(threat_xy, dtype=float).reshape(-1, 2)
    w = np.asarray(weight, dtype=float).reshape(-1)
    out = np.zeros(len(x))
    if len(t) == 0 or len(x) == 0:
        return out
    # Lower bound of S at every point: its KNN nearest threats, summed exactly.
    dk, ik = cKDTree(t).query(x, k=min(KNN, len(t)))
    dk, ik = dk.reshape(len(x), -1), ik.reshape(len(x), -1)
    with np.errstate(divide="ignore"):
        s_low = (w[ik] / dk**4).sum(axis=1)
    on_threat = ~np.isfinite(s_low)
    out[on_threat] = np.inf
    live = np.flatnonzero(~on_threat)
    if len(live) == 0:
        return out
    xs = x[live]
    lo = np.minimum(xs.min(axis=0), t.min(axis=0))
    extent = float(np.max(np.maximum(xs.max(axis=0), t.max(axis=0)) - lo))
    scale = extent if extent > 0.0 else 1.0
    st = _build_tree((t - lo) / scale, SOURCE_LEAF, t)
    w_sorted = w[st.perm]
    s_items, s_owner = _segments(st.start, st.stop)
    node_w = np.bincount(s_owner, weights=w_sorted[s_items], minlength=len(st.start))
    moments = _moments(st, w_sorted, order)
    eps = 0.5 * rtol
    pending = np.arange(len(live))
    xn, s_low_n = (xs - lo) / scale, s_low[live] * scale**4
    res = np.empty(len(live))
    kappa = ACCEPT_FRACTION
    for _ in range(ROUNDS):
        vals, ok = _certified_round(
            (xn[pending], xs[pending], s_low_n[pending]),
            (st, w_sorted, moments, node_w),
            (kappa * eps, eps, scale**4),
            order,
        )
        res[pending[ok]] = vals[ok]
        pending = pending[~ok]
        if len(pending) == 0:
            break
        kappa /= 8.0
    if len(pending):
        res[pending] = kernel_sums_exact(xs[pending], t, w) * scale**4
    out[live] = res / scale**4
    return out


def _certified_round(
    targets: tuple[np.ndarray, np.ndarray, np.ndarray],
    sources: tuple[_Tree, np.ndarray, np.ndarray, np.ndarray],
    tolerances: tuple[float, float, float],
    p: int,
) -> tuple[np.ndarray, np.ndarray]:
    """One FMM pass over some points: their sums (normalised frame) and the certified mask.

    ``targets`` = (normalised points, the same in metres, lower bounds of S normalised);
    ``sources`` = (source tree, its sorted weights, moments, node weights);
    ``tolerances`` = (allowed bound per pair relative to S_min, ε, scale⁴).
    Pairs are accepted when their bound is at most ``allowed · S_min(T)``; a point is
    certified when the summed bounds ``B`` of its accepted pairs satisfy
    ``B ≤ ε · (Ŝ - B)`` (``Ŝ - B ≤ S``, so its relative error is at most ``ε``).
    """
    xn, raw, s_low = targets
    st, w_sorted, moments, node_w = sources
    allowed_rel, eps, scale4 = tolerances
    tt = _build_tree(xn, TARGET_LEAF, raw)
    items, _ = _segments(tt.start, tt.stop)
    s_min = _segment_reduce(np.minimum, s_low[tt.perm][items], tt.start, tt.stop)
    acc_t, acc_s, acc_e, near_t, near_s = _traverse(tt, st, allowed_rel * s_min, node_w, p)
    local = _locals(tt, st, moments, acc_t, acc_s, p)
    near = _near(tt, st, w_sorted, near_t, near_s) * scale4
    s_sorted = _evaluate_locals(tt, local, p) + near
    items, leaf = _leaf_items(tt)
    bound = np.zeros(len(tt.xy))
    bound[items] = _down_sums(tt, acc_t, acc_e)[leaf]
    ok = bound <= eps * (s_sorted - bound)
    vals, good = np.empty(len(xn)), np.empty(len(xn), dtype=bool)
    vals[tt.perm], good[tt.perm] = s_sorted, ok
    return vals, good
