"""Shared fixtures: small hand-built and random feasible paths graphs."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pytest

from missionplan.graph.euclidean import euclidean_fpg
from missionplan.graph.fpg import FeasiblePathsGraph, Thresholds


@pytest.fixture
def fpg_from_cost() -> Callable[..., FeasiblePathsGraph]:
    """Build an FPG from a cost matrix (``inf`` = no edge).

    ``fpg_from_cost(n_uavs, cost, xy=None, theta_e=1.0)``: nodes at ``xy`` (default on
    the x axis at 0, 1, 2, ..), every threshold 1.0 but θ_e.
    """

    def build(
        n_uavs: int, cost: np.ndarray, xy: np.ndarray | None = None, theta_e: float = 1.0
    ) -> FeasiblePathsGraph:
        cost = np.asarray(cost, dtype=float)
        n = len(cost)
        if xy is None:
            xy = np.column_stack([np.arange(n, dtype=float), np.zeros(n)])
        return FeasiblePathsGraph(
            n_uavs=n_uavs,
            n_targets=n - n_uavs,
            node_xy=np.asarray(xy, dtype=float),
            edge_cost=cost,
            edge_risk=np.zeros_like(cost),
            edge_paths={},
            thresholds=Thresholds(1.0, 1.0, 1.0, 1.0, theta_e),
        )

    return build


@pytest.fixture(scope="session")
def random_fpg() -> Callable[..., FeasiblePathsGraph]:
    """``random_fpg(seed, n_uavs, n_targets, side=40.0)``: a complete Euclidean FPG.

    UAV starts, then targets, uniform in a ``side`` x ``side`` square from
    ``default_rng(seed)``. Session-scoped so hypothesis tests may use it.
    """

    def build(seed: int, n_uavs: int, n_targets: int, side: float = 40.0) -> FeasiblePathsGraph:
        rng = np.random.default_rng(seed)
        return euclidean_fpg(
            rng.uniform(0, side, (n_uavs, 2)), rng.uniform(0, side, (n_targets, 2))
        )

    return build
