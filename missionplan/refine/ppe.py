"""Potential points of exchange (PPE), paper §1.3 "Refinement".

[v_1, v_2] is a PPE when v_1 ∈ P_i, v_2 ∈ P_j, i ≠ j and ‖v_1 − v_2‖ < θ_e. Vertices are
the FPG nodes (UAV starts and targets) at ``fpg.node_xy``. Which path a node lies on
changes during refinement but its position does not, so the close node pairs are found
once with a k-d tree; each iteration only filters them by current path membership.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

__all__ = ["close_pairs"]


def close_pairs(node_xy: np.ndarray, theta_e: float) -> np.ndarray:
    """(M, 2) node pairs ``a < b`` with distance strictly below ``theta_e``, sorted."""
    xy = np.asarray(node_xy, dtype=float).reshape(-1, 2)
    if len(xy) < 2:
        return np.empty((0, 2), dtype=np.intp)
    pairs = cKDTree(xy).query_pairs(r=theta_e, output_type="ndarray").astype(np.intp)
    if len(pairs) == 0:
        return np.empty((0, 2), dtype=np.intp)
    d = np.hypot(*(xy[pairs[:, 0]] - xy[pairs[:, 1]]).T)
    pairs = np.sort(pairs[d < theta_e], axis=1)
    return pairs[np.lexsort((pairs[:, 1], pairs[:, 0]))]
