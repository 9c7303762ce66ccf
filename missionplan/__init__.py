"""missionplan: threat-avoiding multi-UAV target assignment and waypoint missions.

Implements Maddula, Minai & Polycarpou, "Multi-target assignment and path planning for
groups of UAVs": Voronoi waypoint graph, eq. (2) edge risk, feasible paths graph,
Target/Path Equalization and Two-Stage assignment, sub-path exchange refinement.
"""

from __future__ import annotations

from importlib.metadata import PackageNotFoundError, version

from missionplan.missions.plan import Plan as Plan
from missionplan.missions.plan import Route as Route
from missionplan.planner import plan as plan
from missionplan.scenario.model import UAV as UAV
from missionplan.scenario.model import Area as Area
from missionplan.scenario.model import Scenario as Scenario
from missionplan.scenario.model import Target as Target
from missionplan.scenario.model import Threat as Threat
from missionplan.scenario.params import PlannerParams as PlannerParams

try:
    __version__ = version("missionplan")
except PackageNotFoundError:  # running from a source tree that was not installed
    __version__ = "0.0.0+unknown"

__all__ = [
    "Plan",
    "Route",
    "plan",
    "UAV",
    "Area",
    "Scenario",
    "Target",
    "Threat",
    "PlannerParams",
    "__version__",
]
