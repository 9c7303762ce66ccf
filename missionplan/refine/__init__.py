"""Refinement by spatially constrained partial path exchange (paper §1.3, "Refinement").

:func:`refine` is the entry point the planner calls. Operators live in
:mod:`missionplan.refine.operators` (registry ``OPERATORS``), potential points of
exchange in :mod:`missionplan.refine.ppe`, the acceptance rule and loop in
:mod:`missionplan.refine.exchange`.
"""

from __future__ import annotations

from missionplan.refine.exchange import more_equal, refine
from missionplan.refine.operators import OPERATORS, ExchangeOperator

__all__ = ["refine", "more_equal", "OPERATORS", "ExchangeOperator"]
