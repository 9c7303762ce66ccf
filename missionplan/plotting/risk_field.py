"""The eq. (2) threat density on a grid, Σ_j w_j / d_j⁴, for shading plots.

Pure numpy, no matplotlib: :func:`risk_field` is also what the tests check against a
hand-computed value. The paper's edge risk (§1.2 step 3, eq. (2)) samples this same density
at three points of an edge and multiplies by its length; drawing the density itself shows
where those samples come out high.
"""

from __future__ import annotations

import numpy as np

__all__ = ["risk_field"]

# Points per block so one block's (points × threats) distance matrix stays near 4 M floats.
_BLOCK_ELEMENTS = 4_000_000


def risk_field(
    threat_xy: np.ndarray,
    weight: np.ndarray,
    xs: np.ndarray,
    ys: np.ndarray,
    min_distance: float,
) -> np.ndarray:
    """Σ_j w_j / max(d_j, min_distance)⁴ at every grid point (paper eq. (2) integrand).

    Parameters
    ----------
    threat_xy:
        (N_D, 2) threat positions, metres.
    weight:
        (N_D,) per-threat weights w_j (1 for the paper's "equally lethal" threats).
    xs, ys:
        1-D grid coordinates; the result is indexed ``[iy, ix]`` like ``imshow`` expects.
    min_distance:
        Distances are clipped from below to this, so a grid point on a threat is finite.

    Returns
    -------
    numpy.ndarray
        (len(ys), len(xs)) density in m⁻⁴; all zeros when there are no threats.
    """
    threat_xy = np.asarray(threat_xy, dtype=float).reshape(-1, 2)
    weight = np.asarray(weight, dtype=float).reshape(-1)
    gx, gy = np.meshgrid(np.asarray(xs, float), np.asarray(ys, float))
    pts = np.column_stack([gx.ravel(), gy.ravel()])
    out = np.zeros(len(pts))
    if len(threat_xy) == 0:
        return out.reshape(gx.shape)
    block = max(1, _BLOCK_ELEMENTS // len(threat_xy))
    floor2 = float(min_distance) ** 2
    for lo in range(0, len(pts), block):
        p = pts[lo : lo + block]
        d2 = ((p[:, None, :] - threat_xy[None, :, :]) ** 2).sum(axis=2)
        d2 = np.maximum(d2, floor2)
        out[lo : lo + block] = (weight[None, :] / (d2 * d2)).sum(axis=1)
    return out.reshape(gx.shape)
