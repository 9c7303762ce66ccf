"""Fixtures for the assignment tests."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pytest

from missionplan.graph.fpg import FeasiblePathsGraph, Thresholds


@pytest.fixture
def fpg_from_cost() -> Callable[[int, np.ndarray], FeasiblePathsGraph]:
    """Build an FPG from a symmetric cost matrix (``inf`` = no edge), nodes on a line."""

    def build(n_uavs: int, cost: np.ndarray) -> FeasiblePathsGraph:
        cost = np.asarray(cost, dtype=float)
        n = len(cost)
        return FeasiblePathsGraph(
            n_uavs=n_uavs,
            n_targets=n - n_uavs,
            node_xy=np.column_stack([np.arange(n, dtype=float), np.zeros(n)]),
            edge_cost=cost,
            edge_risk=np.zeros_like(cost),
            edge_paths={},
            thresholds=Thresholds(1.0, 1.0, 1.0, 1.0, 1.0),
        )

    return build
