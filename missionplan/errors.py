"""Domain errors of missionplan, in one place.

The core raises these; it never imports click. The CLI (``missionplan.cli``) turns each
into a one-line message and an exit code: :class:`ScenarioError` exits 2 (bad input),
:class:`PlanningError` exits 1 (valid scenario that cannot be planned), :class:`LinkError`
exits 1 (a vehicle refused or failed an upload).
"""

from __future__ import annotations

__all__ = [
    "MissionplanError",
    "ScenarioError",
    "PlanningError",
    "ExportError",
    "LinkError",
    "LocalProtocolError",
    "RemoteProtocolError",
    "ThresholdRelaxedWarning",
]


class MissionplanError(Exception):
    """Base class of every error missionplan raises on purpose."""

    exit_code: int = 1


class ScenarioError(MissionplanError):
    """The scenario (file or object) is malformed.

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
    """

    exit_code = 2

    def __init__(
        self,
        problem: str,
        *,
        file: str | None = None,
        entry: str | None = None,
        fix: str | None = None,
    ) -> None:
        self.problem = problem
        self.file = file
        self.entry = entry
        self.fix = fix
        super().__init__(self.one_line())

    def one_line(self) -> str:
        """``file: entry: problem; fix`` with the missing parts left out."""
        parts = [p for p in (self.file, self.entry) if p]
        head = ": ".join([*parts, self.problem])
        return f"{head}; {self.fix}" if self.fix else head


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
