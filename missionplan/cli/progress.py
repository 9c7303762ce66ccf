"""Progress lines on a terminal; silent under ``--quiet`` or when stderr is not a TTY."""

from __future__ import annotations

import sys
from typing import TextIO

import click

__all__ = ["StageProgress", "progress_enabled"]


def progress_enabled(quiet: bool, stream: TextIO | None = None) -> bool:
    """True when progress should be shown: not quiet and the stream is a terminal."""
    stream = stream or sys.stderr
    return not quiet and hasattr(stream, "isatty") and stream.isatty()


class StageProgress:
    """Implements :class:`missionplan.planner.PlanCallbacks`: one line per stage on stderr."""

    def __init__(self, enabled: bool) -> None:
        self.enabled = enabled

    def on_stage_start(self, stage: str) -> None:
        if self.enabled:
            click.echo(f"  {stage:<12} ...", err=True, nl=False)

    def on_stage_end(self, stage: str, seconds: float) -> None:
        if self.enabled:
            click.echo(f"\r  {stage:<12} {seconds * 1000:8.1f} ms", err=True)

    def line(self, text: str) -> None:
        if self.enabled:
            click.echo(text, err=True)
