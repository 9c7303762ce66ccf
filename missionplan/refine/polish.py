"""Min-max local search after the paper's refinement (placeholder: returns routes unchanged)."""

from __future__ import annotations

from collections.abc import Sequence

from missionplan.graph.fpg import FeasiblePathsGraph
from missionplan.scenario.params import PlannerParams

__all__ = ["polish"]


def polish(
    fpg: FeasiblePathsGraph, routes: Sequence[Sequence[int]], params: PlannerParams
) -> tuple[tuple[tuple[int, ...], ...], dict[str, int]]:
    """Return ``routes`` unchanged (the local search lands in a later commit)."""
    return tuple(tuple(r) for r in routes), {}
