"""Fixtures for the refinement tests."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pytest

from missionplan.graph.fpg import FeasiblePathsGraph, Thresholds


@pytest.fixture
def fpg_from_cost() -> Callable[..., FeasiblePathsGraph]:
    """Build an FPG from a cost matrix (``inf`` = no edge) and node positions."""

    def build(n_uavs: int, cost: np.ndarray, xy: np.ndarray, theta_e: float) -> FeasiblePathsGraph:
        cost = np.asarray(cost, dtype=float)
        return FeasiblePathsGraph(
            n_uavs=n_uavs,
            n_targets=len(cost) - n_uavs,
            node_xy=np.asarray(xy, dtype=float),
            edge_cost=cost,
            edge_risk=np.zeros_like(cost),
            edge_paths={},
            thresholds=Thresholds(1.0, 1.0, 1.0, 1.0, theta_e),
        )

    return build
