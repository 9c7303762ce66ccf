"""The ``missionplan`` command group: thin, every command in its own module.

Domain errors (:mod:`missionplan.errors`) become one line on stderr, ``Error: ...``, and
their exit code (2 bad input, 1 cannot plan / link failed); never a traceback.
"""

from __future__ import annotations

import importlib
import sys
from typing import Any

import click

from missionplan import __version__
from missionplan.errors import MissionplanError

__all__ = ["cli", "main"]

# Each module defines click commands and registers them with ``register(cli)``.
_COMMAND_MODULES: tuple[str, ...] = ("validate", "plot", "bench", "build", "link")


class _Group(click.Group):
    """A group that turns :class:`MissionplanError` into a one-line click error."""

    def invoke(self, ctx: click.Context) -> Any:
        try:
            return super().invoke(ctx)
        except MissionplanError as exc:
            err = click.ClickException(str(exc))
            err.exit_code = exc.exit_code
            raise err from None


@click.group(cls=_Group, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(__version__, "--version", prog_name="missionplan")
def cli() -> None:
    """Plan threat-avoiding multi-UAV missions and put them on autopilots."""


for _name in _COMMAND_MODULES:
    importlib.import_module(f"missionplan.cli.{_name}").register(cli)


def main(argv: list[str] | None = None) -> None:
    """Console-script entry point."""
    cli.main(args=argv if argv is not None else sys.argv[1:], prog_name="missionplan")
