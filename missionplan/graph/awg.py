"""Steps 1-3 of the paper (§1.2) put together: the AWG with per-edge length, risk, keep-out.

The AWG does not depend on any threshold, so it is built once per planning run; steps 4-6
and the threshold iteration only re-mask it (:mod:`missionplan.graph.reduce`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from missionplan.graph.augment import DIRECT_FACTOR, anchor_edges, direct_edges
from missionplan.graph.geometry import Box
from missionplan.graph.risk import edge_risk, keepout_pairs
from missionplan.graph.voronoi import build_waypoint_graph
from missionplan.scenario.model import Scenario

__all__ = ["AugmentedGraph", "build_awg"]


@dataclass(frozen=True, eq=False)
class AugmentedGraph:
    """G_W: nodes ``xy`` (waypoints, then UAV starts, then targets) and edge attributes.

    Attributes
    ----------
    xy:
        (V, 2) node positions; anchors are at their exact scenario coordinates.
    edges:
        (E, 2) node pairs, WG edges first, then anchor edges (anchor node first), then,
        with ``direct_legs``, the anchor↔anchor direct legs (lower node first).
    length, risk:
        (E,) l_pq and r_pq (eq. 2).
    blockers:
        (P, 2) (edge, threat) pairs where the edge enters the threat's keep-out circle.
    blocked:
        (E,) True for edges in ``blockers``.
    n_waypoints:
        W: the anchors start at node ``W``.
    box:
        The padded box of step 1.
    n_direct:
        The last ``n_direct`` edges are the opt-in direct legs (0 without
        ``direct_legs``); ``edges[:len(edges) - n_direct]`` is the paper's AWG.
    """

    xy: np.ndarray
    edges: np.ndarray
    length: np.ndarray
    risk: np.ndarray
    blockers: np.ndarray
    blocked: np.ndarray
    n_waypoints: int
    box: Box
    n_direct: int = 0


def build_awg(scenario: Scenario, m: int, direct_legs: bool = False) -> AugmentedGraph:
    """Steps 1 (WG), 2 (AWG: anchors join ``m`` nearest admissible waypoints) and 3 (risk).

    With ``direct_legs`` (not in the paper) step 2 also adds the straight anchor↔anchor
    edges of :func:`missionplan.graph.augment.direct_edges` (``DIRECT_FACTOR · m`` per
    anchor). They are appended after the paper's edges and get their eq. (2) risk and
    keep-out test here like every other edge, so step 4's θ_r bounds them too. Off, the
    graph is exactly the paper's.

    The scenario must have at least one threat (without threats there is no graph).
    """
    wg = build_waypoint_graph(scenario)
    if wg is None:
        raise ValueError("build_awg needs at least one threat")
    anchors = np.vstack([scenario.uav_xy, scenario.target_xy.reshape(-1, 2)])
    t_xy, t_r = scenario.threat_xy, scenario.threat_radius
    n_wp = len(wg.xy)
    ae = anchor_edges(wg.xy, anchors, m, t_xy, t_r)
    xy = np.vstack([wg.xy, anchors])
    parts = [wg.edges, np.column_stack([ae[:, 0] + n_wp, ae[:, 1]])]
    if direct_legs:
        k_direct = DIRECT_FACTOR * m
        parts.append(direct_edges(anchors, len(scenario.uavs), k_direct, t_xy, t_r) + n_wp)
    n_direct = len(parts[2]) if direct_legs else 0
    edges = np.vstack(parts).astype(np.intp)
    a, b = xy[edges[:, 0]], xy[edges[:, 1]]
    length = np.hypot(*(b - a).T)
    risk = edge_risk(a, b, t_xy, scenario.threat_weight)
    blockers = keepout_pairs(a, b, t_xy, t_r)
    blocked = np.zeros(len(edges), dtype=bool)
    blocked[blockers[:, 0]] = True
    return AugmentedGraph(
        xy=xy,
        edges=edges,
        length=length,
        risk=risk,
        blockers=blockers,
        blocked=blocked,
        n_waypoints=n_wp,
        box=wg.box,
        n_direct=n_direct,
    )
