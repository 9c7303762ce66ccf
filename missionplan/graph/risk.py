"""Step 3 of the paper (§1.2): edge risk by eq. (2), and the hard keep-out test.

Eq. (2) samples each edge at the fractions 1/6, 1/2 and 5/6 of its length from ``p``:

    r_pq = l_pq · Σ_j w_j (d_{1/6,pq,j}^-4 + d_{1/2,pq,j}^-4 + d_{5/6,pq,j}^-4)

``w_j`` is :attr:`Threat.weight` (the paper's equally lethal threats are ``w_j = 1``).

Two evaluation paths, chosen by the number of (weighted) threats:

* below ``FARFIELD_MIN_THREATS`` the sum is exact over all edges × all threats with numpy,
  in chunks of edges so the temporary arrays stay near ``CHUNK_ELEMENTS`` floats (half a
  megabyte: cache-sized chunks measured 4× faster than 16 MB ones). Distances are
  computed from coordinate differences, not from the ``|p|² + |t|² - 2p·t`` expansion, so
  nearby threats keep full precision.
* from ``FARFIELD_MIN_THREATS`` on, the three point sums of every edge come from
  :func:`missionplan.graph.farfield.kernel_sums`: a dual-tree fast multipole method (exact
  near field, certified multipole far field) that grows about ``(E + N_D) log(E + N_D)``
  instead of ``E · N_D``. Each point sum is certified to a relative error of at most
  ``RISK_RTOL`` = 1e-6; the edge risk is a positive sum of three of them times ``l_pq``, so
  its relative error is at most 1e-6 too. The REG threshold θ_r (step 4) is a quantile of
  these risks: a 1e-6 relative change can only move an edge across θ_r when its risk is
  within 1e-6 of θ_r, which no planning decision depends on.

The crossover (1,500 threats) was measured on the AWG edges of random 40 km instances
(``random_instance(0, n_targets=48, n_threats=n)``, wall clock, 2 shared cores): exact /
fast = 19 / 49 ms at 500 threats, 76 / 90 at 1,000, 170 / 150 at 1,500, 295 / 208 at
2,000, 0.94 / 0.48 s at 4,000 and 3.8 / 1.2 s at 8,000. Below the crossover the exact
(bit-reproducible against the formula) path is also the faster one. Both paths are
deterministic and need bounded memory (no temporary grows with E · N_D).

Keep-out (our extension): a threat with ``radius > 0`` forbids any edge whose segment comes
strictly closer than ``radius`` to it (exact segment-point distance); a tangent edge is
allowed. A cKDTree over the threats prefilters candidates, then the exact distance is
computed for the candidate (edge, threat) pairs in one vectorized pass.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from missionplan.graph.farfield import kernel_sums
from missionplan.graph.geometry import segment_point_distance

__all__ = [
    "SAMPLE_FRACTIONS",
    "CHUNK_ELEMENTS",
    "FARFIELD_MIN_THREATS",
    "RISK_RTOL",
    "edge_risk",
    "keepout_pairs",
]

SAMPLE_FRACTIONS: tuple[float, float, float] = (1.0 / 6.0, 0.5, 5.0 / 6.0)
CHUNK_ELEMENTS = 65_536
FARFIELD_MIN_THREATS = 1_500
RISK_RTOL = 1e-6


def edge_risk(
    a: np.ndarray,
    b: np.ndarray,
    threat_xy: np.ndarray,
    weight: np.ndarray | None = None,
) -> np.ndarray:
    """Risk r_pq of each edge ``a[i]→b[i]`` by eq. (2).

    Parameters
    ----------
    a, b:
        (E, 2) end points p and q of each edge (m).
    threat_xy:
        (N_D, 2) threat positions (m); duplicates count once each.
    weight:
        (N_D,) threat weights w_j; ``None`` means all 1 (the paper's setting).

    Returns
    -------
    numpy.ndarray
        (E,) risks in m⁻³; ``inf`` where a sample point sits exactly on a weighted threat;
        ``0`` for zero-length edges and when there are no (weighted) threats. Exact below
        ``FARFIELD_MIN_THREATS`` weighted threats, else within relative error ``RISK_RTOL``
        of the exact sum (module docstring).
    """
    a = np.asarray(a, dtype=float).reshape(-1, 2)
    b = np.asarray(b, dtype=float).reshape(-1, 2)
    t = np.asarray(threat_xy, dtype=float).reshape(-1, 2)
    w = np.ones(len(t)) if weight is None else np.asarray(weight, dtype=float)
    t, w = t[w > 0.0], w[w > 0.0]
    d = b - a
    length = np.hypot(d[:, 0], d[:, 1])
    if len(t) == 0 or len(a) == 0:
        return np.zeros(len(a))
    if len(t) >= FARFIELD_MIN_THREATS:
        f = np.asarray(SAMPLE_FRACTIONS)
        pts = (a[:, None, :] + f[None, :, None] * d[:, None, :]).reshape(-1, 2)
        out = kernel_sums(pts, t, w, RISK_RTOL).reshape(-1, 3).sum(axis=1)
    else:
        out = _exact_point_sums(a, d, t, w)
    with np.errstate(invalid="ignore"):
        r = length * out
    return np.where(length > 0.0, r, 0.0)


def _exact_point_sums(a: np.ndarray, d: np.ndarray, t: np.ndarray, w: np.ndarray) -> np.ndarray:
    """Σ over the three sample points of Σ_j w_j / d⁴, all edges × all threats, chunked."""
    out = np.zeros(len(a))
    f = np.asarray(SAMPLE_FRACTIONS)
    step = max(1, CHUNK_ELEMENTS // (3 * len(t)))
    tx, ty = t[:, 0], t[:, 1]
    for lo in range(0, len(a), step):
        hi = min(lo + step, len(a))
        pts = a[lo:hi, None, :] + f[None, :, None] * d[lo:hi, None, :]  # (c, 3, 2)
        px = pts[..., 0].reshape(-1, 1)
        py = pts[..., 1].reshape(-1, 1)
        d2 = (px - tx) ** 2 + (py - ty) ** 2  # (3c, N_D)
        with np.errstate(divide="ignore"):
            inv = 1.0 / (d2 * d2)
        out[lo:hi] = (inv @ w).reshape(-1, 3).sum(axis=1)
    return out


def keepout_pairs(
    a: np.ndarray,
    b: np.ndarray,
    threat_xy: np.ndarray,
    radius: np.ndarray,
) -> np.ndarray:
    """(edge, threat) index pairs where segment ``a[i]b[i]`` enters threat ``j``'s circle.

    "Enters" means the exact segment-point distance is ``< radius[j]``; threats with
    ``radius == 0`` never block. Rows are sorted by edge, then threat.

    Returns
    -------
    numpy.ndarray
        (P, 2) int array; ``np.unique(pairs[:, 0])`` are the blocked edges.
    """
    a = np.asarray(a, dtype=float).reshape(-1, 2)
    b = np.asarray(b, dtype=float).reshape(-1, 2)
    t = np.asarray(threat_xy, dtype=float).reshape(-1, 2)
    r = np.asarray(radius, dtype=float).reshape(-1)
    active = np.flatnonzero(r > 0.0)
    empty = np.zeros((0, 2), dtype=np.intp)
    if len(active) == 0 or len(a) == 0:
        return empty
    tree = cKDTree(t[active])
    mid = (a + b) / 2.0
    half = np.hypot(*(b - a).T) / 2.0
    # Any threat whose circle touches the segment lies within half-length + radius of the
    # midpoint; query with the largest radius, then test exactly.
    hits = tree.query_ball_point(mid, half + r[active].max())
    counts = np.fromiter((len(h) for h in hits), dtype=np.intp, count=len(hits))
    if counts.sum() == 0:
        return empty
    ei = np.repeat(np.arange(len(a), dtype=np.intp), counts)
    tj = active[np.concatenate([np.asarray(h, dtype=np.intp) for h in hits if h])]
    dist = segment_point_distance(a[ei], b[ei], t[tj])
    keep = dist < r[tj]
    pairs = np.column_stack([ei[keep], tj[keep]])
    if len(pairs):
        pairs = pairs[np.lexsort((pairs[:, 1], pairs[:, 0]))]
    return pairs
