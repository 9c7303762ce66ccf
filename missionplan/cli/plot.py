"""``missionplan plot SCENARIO|OUTDIR``: draw a plan as a PNG map.

Given a scenario file it loads and plans it (same seed → same picture); given a
``missionplan build`` output folder (it has ``summary.json``) it draws what was written
there, without replanning (see :mod:`missionplan.plotting.from_outdir`): durations are
the folder's ``summary.json`` ones, the axes count from the scenario origin when the folder
records it (else from the plan centre, and say so), and a note under the title says that
the waypoint graph and REG layers are not in a build folder.
"""

from __future__ import annotations

from pathlib import Path

import click

from missionplan.cli.progress import StageProgress, progress_enabled

__all__ = ["register", "plot"]


def _layers(value: str) -> list[str]:
    from missionplan.plotting.plot_plan import LAYERS

    chosen = [v.strip() for v in value.split(",") if v.strip()]
    bad = [v for v in chosen if v not in LAYERS]
    if bad or not chosen:
        raise click.BadParameter(
            f"unknown layer(s) {', '.join(bad) or '(none given)'}; choose from "
            f"{', '.join(LAYERS)}",
            param_hint="--layers",
        )
    return chosen


@click.command("plot")
@click.argument("source", type=click.Path(exists=True, path_type=Path))
@click.option(
    "--out",
    "-o",
    "out",
    type=click.Path(dir_okay=False, path_type=Path),
    default=None,
    help="PNG to write [default: OUTDIR/plan.png, or SCENARIO with .png].",
)
@click.option(
    "--layers",
    default="risk,graph,reg,threats,routes,numbers",
    show_default=True,
    help="Comma-separated layers to draw.",
)
@click.option("--dpi", type=click.IntRange(30, 600), default=150, show_default=True)
@click.option("--quiet", "-q", is_flag=True, help="No progress lines.")
def plot(source: Path, out: Path | None, layers: str, dpi: int, quiet: bool) -> None:
    """Draw the plan of SCENARIO (planned now) or of a build OUTDIR as a PNG.

    Threats with keep-out circles over a light eq. (2) risk shading, the Voronoi waypoint
    graph and its reduced graph, and every UAV's route in its own colour with its targets
    numbered in visiting order; the legend gives each UAV's length and duration.

    \b
    Examples:
      missionplan plot examples/valley.yaml --out plan.png
      missionplan plot missions/ --layers threats,routes
    """
    from missionplan.plotting.from_outdir import is_outdir, plan_from_outdir
    from missionplan.plotting.write_plan_png import write_plan_png

    chosen = _layers(layers)
    if is_outdir(source):
        drawn = plan_from_outdir(source)
        the_plan = drawn.plan
        target = out or source / "plan.png"
        path = write_plan_png(
            the_plan,
            target,
            dpi=dpi,
            layers=chosen,
            durations=drawn.durations,
            reference=drawn.reference,
            note=drawn.note(chosen),
        )
    elif source.is_dir():
        raise click.BadParameter(
            f"{source} is a folder without summary.json; give a scenario file or a "
            "missionplan build output folder",
            param_hint="SOURCE",
        )
    else:
        from missionplan.planner import plan as make_plan
        from missionplan.scenario.load import load_scenario

        sf = load_scenario(str(source))
        progress = StageProgress(progress_enabled(quiet))
        the_plan = make_plan(sf.scenario, sf.params, sf.seed, callbacks=progress)
        target = out or source.with_suffix(".png")
        path = write_plan_png(the_plan, target, scenario_file=sf, dpi=dpi, layers=chosen)
    click.echo(f"wrote {path} (max path {the_plan.max_length / 1000:.2f} km)")


def register(cli: click.Group) -> None:
    """Attach ``plot`` to the ``missionplan`` group."""
    cli.add_command(plot)
