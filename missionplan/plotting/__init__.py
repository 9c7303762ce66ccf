"""Figures of plans and benchmarks; the only subpackage that imports matplotlib (Agg).

One public function per module, each taking ``ax=None`` (a new figure when omitted).
"""

from __future__ import annotations

from missionplan.plotting import _style as _style  # selects the Agg backend first
from missionplan.plotting.plot_plan import LAYERS as LAYERS
from missionplan.plotting.plot_plan import plot_plan as plot_plan
from missionplan.plotting.plot_risk import plot_risk as plot_risk
from missionplan.plotting.plot_routes import plot_routes as plot_routes
from missionplan.plotting.plot_threats import plot_threats as plot_threats
from missionplan.plotting.plot_waypoint_graph import plot_waypoint_graph as plot_waypoint_graph
from missionplan.plotting.risk_field import risk_field as risk_field
from missionplan.plotting.write_plan_png import render_plan_png as render_plan_png
from missionplan.plotting.write_plan_png import write_plan_png as write_plan_png

__all__ = [
    "LAYERS",
    "plot_plan",
    "plot_risk",
    "plot_routes",
    "plot_threats",
    "plot_waypoint_graph",
    "risk_field",
    "render_plan_png",
    "write_plan_png",
]
