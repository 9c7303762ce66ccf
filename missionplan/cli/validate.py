"""``missionplan validate SCENARIO``: check a scenario file and print a one-line summary.

Exit 0 with ``<name>: <frame> frame, N UAVs, N targets, N threats, area W x H km`` on
stdout; exit 2 with one ``Error: file:line:col: entry: problem; fix`` line on stderr
(raised as :class:`~missionplan.errors.ScenarioError`, printed by the group). Loader
warnings (e.g. ``end: rtl`` without ``return_home``) are shown as one ``Warning: ...``
line each on stderr and do not change the exit code.

Decision: the path is not checked by click (``exists=True`` would print click's
multi-line usage error); the loader reports a missing file or a directory in one line.
"""

from __future__ import annotations

import warnings

import click

from missionplan.scenario.config import ScenarioFile
from missionplan.scenario.load import load_scenario

__all__ = ["register", "validate", "summary_line"]


def _count(n: int, word: str) -> str:
    return f"{n} {word}{'' if n == 1 else 's'}"


def summary_line(sf: ScenarioFile) -> str:
    """``valley: local frame, 8 UAVs, 24 targets, 40 threats, area 40.0 x 40.0 km``."""
    sc = sf.scenario
    area = sc.area
    assert area is not None  # Scenario always fills in a default area
    unit = "km" if min(area.width, area.height) >= 1000 else "m"
    dims = (
        f"{area.width / 1000:.1f} x {area.height / 1000:.1f} km"
        if unit == "km"
        else f"{area.width:.0f} x {area.height:.0f} m"
    )
    return (
        f"{sf.name}: {sf.frame} frame, {_count(len(sc.uavs), 'UAV')}, "
        f"{_count(len(sc.targets), 'target')}, {_count(len(sc.threats), 'threat')}, "
        f"area {dims}"
    )


@click.command("validate")
@click.argument("scenario", type=click.Path(dir_okay=True, path_type=str))
def validate(scenario: str) -> None:
    """Check SCENARIO (a version-1 YAML file) and print a one-line summary.

    \b
    Examples:
      missionplan validate examples/valley.yaml
      missionplan validate examples/coast.yaml
    """
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        sf = load_scenario(scenario)
    for w in caught:
        click.echo(f"Warning: {w.message}", err=True)
    click.echo(summary_line(sf))


def register(cli: click.Group) -> None:
    """Add ``validate`` to the ``missionplan`` group."""
    cli.add_command(validate)
