"""Cross-entry checks of a scenario file, run after the schema (in the local frame).

The schema (:mod:`missionplan.scenario.schema`) checks each entry alone; these check
entries against each other: unique ids and sysids, points inside a keep-out circle
(paper §1.1's threats given a hard radius, which the REG must avoid, so a UAV or target
inside one could never be reached or left), points outside the planning area, and points
too far from the origin for the tangent-plane frame. Each raises a one-line
:class:`~missionplan.errors.ScenarioError` naming the entry (and, for keep-outs, the
threat) with its line in the file. Arrays in, vectorized with numpy; no Python loop over
point × threat pairs.

Decisions: a point exactly on a keep-out circle is allowed (only strictly inside is
refused); threats may lie outside the area (a threat just beyond the planning rectangle
still shapes the risk inside it), with a :class:`~missionplan.errors.ThreatOutsideAreaWarning`
so the user knows; UAV starts and targets must be inside.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from missionplan.errors import ScenarioError
from missionplan.scenario.diagnostics import entry_error, entry_path
from missionplan.scenario.model import Area
from missionplan.scenario.source import YamlDocument

__all__ = [
    "Loc",
    "located_error",
    "check_unique_ids",
    "check_sysids",
    "check_range",
    "check_keep_out",
    "check_in_area",
    "threats_outside_message",
]

Loc = tuple[str | int, ...]


def located_error(doc: YamlDocument, loc: Loc, problem: str, fix: str) -> ScenarioError:
    """A one-line error for the entry at ``loc`` of ``doc``, with its line and column."""
    return entry_error(doc, loc, problem, fix, doc.mark(loc))


def check_unique_ids(doc: YamlDocument, key: str, ids: Sequence[str], word: str) -> None:
    """Refuse a second entry of list ``key`` with an id already used (ids unique per kind)."""
    first: dict[str, int] = {}
    for i, ident in enumerate(ids):
        if ident in first:
            j = first[ident]
            raise located_error(
                doc,
                (key, i, "id"),
                f"duplicate {word} id '{ident}' (already used by {entry_path((key, j), doc.data)})",
                f"give every {word} its own id",
            )
        first[ident] = i


def check_sysids(doc: YamlDocument, sysids: Sequence[int], explicit: Sequence[bool]) -> None:
    """Refuse MAVLink system ids outside 1..255 or used twice (defaults: 1-based position)."""
    seen: dict[int, int] = {}
    for i, (sid, given) in enumerate(zip(sysids, explicit, strict=True)):
        how = "" if given else " (the default: the UAV's position in the list)"
        if not 1 <= sid <= 255:
            raise located_error(
                doc, ("uavs", i), f"sysid {sid}{how} is out of range", "set sysid: 1 to 255"
            )
        if sid in seen:
            loc: Loc = ("uavs", i, "sysid") if given else ("uavs", i)
            raise located_error(
                doc,
                loc,
                f"sysid {sid}{how} is already used by {entry_path(('uavs', seen[sid]), doc.data)}",
                "give every UAV a distinct sysid between 1 and 255",
            )
        seen[sid] = i


def check_range(
    doc: YamlDocument, locs: Sequence[Loc], xy: NDArray[np.float64], limit: float
) -> None:
    """Refuse points more than ``limit`` metres from the origin (tangent plane too inaccurate)."""
    if not len(locs):
        return
    r = np.hypot(xy[:, 0], xy[:, 1])
    bad = np.flatnonzero(r > limit)
    if bad.size:
        i = int(bad[0])
        raise located_error(
            doc,
            locs[i],
            f"is {r[i] / 1000:.0f} km from the origin; the local frame is accurate (0.1 %) "
            f"only within {limit / 1000:.0f} km",
            "move origin: nearer the mission, or split it into several scenarios",
        )


def check_keep_out(
    doc: YamlDocument,
    locs: Sequence[Loc],
    labels: Sequence[str],
    xy: NDArray[np.float64],
    threat_xy: NDArray[np.float64],
    threat_radius: NDArray[np.float64],
    threat_ids: Sequence[str],
) -> None:
    """Refuse a UAV start or target strictly inside a threat's keep-out circle.

    ``labels`` name each point for the message (``"target t4"``); the first offending
    point in file order is reported, with the threat, the distance and the radius.
    """
    if not len(locs) or not len(threat_ids):
        return
    d = np.hypot(xy[:, None, 0] - threat_xy[None, :, 0], xy[:, None, 1] - threat_xy[None, :, 1])
    inside = d < threat_radius[None, :]
    if not inside.any():
        return
    i, j = (int(v) for v in np.argwhere(inside)[0])
    others = int(inside.any(axis=1).sum()) - 1
    more = f" ({others} more point{'s' if others != 1 else ''} inside keep-outs)" if others else ""
    raise located_error(
        doc,
        locs[i],
        f"{labels[i]} is inside the keep-out circle of threat {threat_ids[j]} "
        f"({entry_path(('threats', j), doc.data)}): {d[i, j]:.0f} m from its centre, "
        f"radius {threat_radius[j]:.0f} m{more}",
        f"move {labels[i]} at least {threat_radius[j] - d[i, j]:.0f} m further out, "
        f"or reduce threat {threat_ids[j]}'s radius",
    )


def _outside(xy: NDArray[np.float64], area: Area) -> NDArray[np.float64]:
    """Distance (m) of each point outside ``area``, 0 inside or on the boundary."""
    lo = np.array([area.min_x, area.min_y])
    hi = np.array([area.max_x, area.max_y])
    gap = np.maximum(lo - xy, 0.0) + np.maximum(xy - hi, 0.0)  # per axis, 0 inside
    return np.hypot(gap[:, 0], gap[:, 1])


def _area_text(area: Area) -> str:
    return f"x {area.min_x:.0f}..{area.max_x:.0f}, y {area.min_y:.0f}..{area.max_y:.0f} m"


def threats_outside_message(
    doc: YamlDocument,
    locs: Sequence[Loc],
    threat_ids: Sequence[str],
    threat_xy: NDArray[np.float64],
    area: Area,
) -> str | None:
    """One warning line for threats whose centre lies outside ``area`` (``None`` if none).

    Not an error (decision): a SAM site just across the border still threatens paths
    inside, so the threat is kept and counts in the eq. (2) risk as usual; the warning
    only makes sure the user meant it. The first such threat in file order is named with
    its line; the others are counted and their ids listed (up to five).
    """
    if not len(threat_ids):
        return None
    out = _outside(threat_xy, area)
    bad = np.flatnonzero(out > 0)
    if not bad.size:
        return None
    i = int(bad[0])
    rest = [threat_ids[int(j)] for j in bad[1:]]
    more = ""
    if rest:
        listed = ", ".join(rest[:5]) + (", ..." if len(rest) > 5 else "")
        more = f" ({len(rest)} more threat{'s' if len(rest) > 1 else ''} outside: {listed})"
    return located_error(
        doc,
        locs[i],
        f"threat {threat_ids[i]} lies {out[i]:.0f} m outside the area ({_area_text(area)})" + more,
        "it is kept and still counts in the risk of every path inside the area "
        "(remove it or enlarge area: if that is not meant)",
    ).one_line()


def check_in_area(
    doc: YamlDocument,
    locs: Sequence[Loc],
    labels: Sequence[str],
    xy: NDArray[np.float64],
    area: Area,
) -> None:
    """Refuse a UAV start or target outside the planning ``area`` (boundary included)."""
    if not len(locs):
        return
    out = _outside(xy, area)
    bad = np.flatnonzero(out > 0)
    if bad.size:
        i = int(bad[0])
        raise located_error(
            doc,
            locs[i],
            f"{labels[i]} lies {out[i]:.0f} m outside the area ({_area_text(area)})",
            "move it inside, enlarge area:, or leave area: out to fit every point",
        )
