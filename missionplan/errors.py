"""Domain errors and warnings of missionplan, in one place.

The core raises these; it never imports click. The CLI (``missionplan.cli``) turns each
into a one-line message and an exit code: :class:`ScenarioError` exits 2 (bad input),
:class:`PlanningError` exits 1 (valid scenario that cannot be planned), :class:`LinkError`
exits 1 (a vehicle refused or failed an upload).

Every error carries the same optional parts, so that every message can read
``file:line:column: entry: problem; fix`` (the form editors and terminals turn into a link
to the spot): ``problem`` (what is wrong), ``file``, ``line``/``column`` (1-based, where
known), ``entry`` (where in the scenario, e.g. ``targets[1] (id t2)``) and ``fix`` (what
to do). The core fills ``entry`` and ``fix``; the CLI adds the file with
:meth:`MissionplanError.with_file` for errors raised after the file was loaded.

Warnings are :class:`UserWarning` subclasses, one per kind, so callers can filter them;
``missionplan build`` and ``missionplan validate`` print each as one ``Warning: ...`` line.
"""

from __future__ import annotations

import copy

__all__ = [
    "MissionplanError",
    "ScenarioError",
    "PlanningError",
    "ExportError",
    "LinkError",
    "LocalProtocolError",
    "RemoteProtocolError",
    "ThresholdRelaxedWarning",
    "RTLIgnoresThreatsWarning",
    "UAVIdleWarning",
    "ThreatOutsideAreaWarning",
]


class MissionplanError(Exception):
    """Base class of every error missionplan raises on purpose.

    Parameters
    ----------
    problem:
        What is wrong, e.g. ``"latitude 123.0 is out of range"``.
    file:
        The file it came from, if any.
    entry:
        Where in the file, e.g. ``"targets[3] (id t4).position"``.
    fix:
        What the user should do, e.g. ``"use a latitude between -90 and 90"``.
    line, column:
        1-based position in ``file``, when known (printed only together with ``file``).

    ``str(err)`` is :meth:`one_line`. A plain ``MissionplanError("message")`` is just its
    problem, so existing one-argument raises keep their text.
    """

    exit_code: int = 1

    def __init__(
        self,
        problem: str = "",
        *,
        file: str | None = None,
        entry: str | None = None,
        fix: str | None = None,
        line: int | None = None,
        column: int | None = None,
    ) -> None:
        self.problem = problem
        self.file = file
        self.entry = entry
        self.fix = fix
        self.line = line
        self.column = column
        super().__init__(self.one_line())

    def one_line(self) -> str:
        """``file:line:column: entry: problem; fix`` with the missing parts left out."""
        where = self.file
        if where and self.line is not None:
            where = f"{where}:{self.line}" + (f":{self.column}" if self.column else "")
        parts = [p for p in (where, self.entry) if p]
        head = ": ".join([*parts, self.problem]) if self.problem else ": ".join(parts)
        return f"{head}; {self.fix}" if self.fix else head

    def __str__(self) -> str:
        return self.one_line()

    def with_file(self, path: str) -> MissionplanError:
        """A copy of this error that names ``path`` as its file (same class and fields).

        Used by the CLI for errors the core raised without knowing the file. The copy is
        made without calling ``__init__`` (subclasses may take other arguments), keeps
        every attribute (e.g. a ``TransferError``'s ``result``) and its ``args`` is the
        new one line.
        """
        new = copy.copy(self)
        new.file = path
        new.args = (new.one_line(),)
        return new

    def __copy__(self) -> MissionplanError:
        new = type(self).__new__(type(self))
        new.__dict__.update(self.__dict__)
        new.args = self.args
        new.__cause__, new.__context__ = self.__cause__, self.__context__
        new.__suppress_context__ = self.__suppress_context__
        return new


class ScenarioError(MissionplanError):
    """The scenario (file or object) is malformed; see :class:`MissionplanError` for fields.

    With ``line`` (and ``column``) it prints as ``file:line:column: entry: problem; fix``.
    """

    exit_code = 2


class PlanningError(MissionplanError):
    """The scenario is valid but cannot be planned (e.g. a target no UAV can reach)."""

    exit_code = 1


class ExportError(MissionplanError):
    """A plan cannot be written in the requested format (e.g. more items than allowed)."""

    exit_code = 2


class LinkError(MissionplanError):
    """A MAVLink link failed: no heartbeat, a refused upload, a verification mismatch."""

    exit_code = 1


class LocalProtocolError(LinkError):
    """Our own caller misused a mission-protocol state machine (h11's naming)."""


class RemoteProtocolError(LinkError):
    """The peer broke the MAVLink mission protocol or answered with an error ack."""


class ThresholdRelaxedWarning(UserWarning):
    """A planning threshold was relaxed from its start value to make the FPG dense enough."""


class RTLIgnoresThreatsWarning(UserWarning):
    """``end: rtl`` without ``return_home``: the autopilot's straight RTL leg ignores threats."""


class UAVIdleWarning(UserWarning):
    """A UAV can reach no target on the feasible paths graph, so its mission stays empty.

    Raised by the graph stage (walled in by keep-out circles, cut off by θ_r, or no target
    within the distance thresholds). A UAV that merely got no target because there are
    fewer targets than UAVs does not warn: that is normal.
    """


class ThreatOutsideAreaWarning(UserWarning):
    """A threat lies outside ``area:``; it is kept and still counts in the eq. (2) risk."""
