"""``missionplan bench paper|scale``: the paper's §2 experiment and a stage-timing sweep."""

from __future__ import annotations

import os
import sys
import time
from pathlib import Path

import click

from missionplan.cli.progress import progress_enabled

__all__ = ["register", "bench"]


def _int_list(value: str, name: str) -> list[int]:
    try:
        out = [int(v) for v in value.split(",") if v.strip()]
    except ValueError:
        raise click.BadParameter(
            f"expected comma-separated integers, got {value!r}", param_hint=name
        ) from None
    if not out or any(v < 1 for v in out):
        raise click.BadParameter("values must be positive integers", param_hint=name)
    return out


@click.group()
def bench() -> None:
    """Benchmarks: the paper's experiment (paper) and per-stage timings (scale)."""


@bench.command("paper")
@click.option(
    "--seeds",
    type=click.IntRange(min=1),
    default=20,
    show_default=True,
    help="Independent instances per target count (seeds 0 .. N-1).",
)
@click.option(
    "--targets",
    "targets_text",
    default="8,16,24,32,40,48",
    show_default=True,
    help="Comma-separated target counts.",
)
@click.option(
    "--distances",
    type=click.Choice(["euclidean", "threat"]),
    default="euclidean",
    show_default=True,
    help="euclidean: complete straight-line FPG, as the paper's figures; "
    "threat: the Voronoi/REG FPG of §1.2.",
)
@click.option(
    "--jobs",
    type=click.IntRange(min=1),
    default=None,
    help="Worker processes [default: all cores].",
)
@click.option(
    "--out",
    "outdir",
    type=click.Path(file_okay=False, path_type=Path),
    default=Path("paperbench"),
    show_default=True,
    help="Output folder.",
)
@click.option(
    "--paper-only",
    is_flag=True,
    help="Only the paper's six runs (no Two-Stage + ref. + polish row).",
)
@click.option("--quiet", "-q", is_flag=True, help="No progress bar.")
def paper_cmd(
    seeds: int,
    targets_text: str,
    distances: str,
    jobs: int | None,
    outdir: Path,
    paper_only: bool,
    quiet: bool,
) -> None:
    """Reproduce §2: TE, PE and Two-Stage, each with and without refinement, plus
    Two-Stage + ref. + polish (not in the paper; --paper-only leaves it out).

    Writes runs.csv (one row per run, failures included with their error), table.md
    (means ± std) and the three figures fig_1_2 / fig_1_3 / fig_1_4 into OUT.

    \b
    Example:
      missionplan bench paper --seeds 20 --jobs 2 --out /tmp/paperbench
    """
    from missionplan.bench.outputs import write_paper_outputs
    from missionplan.bench.paper import run_paper_bench

    targets = _int_list(targets_text, "--targets")
    jobs = jobs or os.cpu_count() or 1
    n = seeds * len(targets)
    t0 = time.perf_counter()
    show = progress_enabled(quiet)
    with click.progressbar(length=n, label="instances", file=sys.stderr, hidden=not show) as bar:
        records = run_paper_bench(
            range(seeds),
            targets,
            distances,  # type: ignore[arg-type]
            jobs=jobs,
            on_done=lambda _t: bar.update(1),
            polish=not paper_only,
        )
    wall = time.perf_counter() - t0
    failed = sum(not r.ok for r in records)
    header = (
        f"# Paper bench (§2)\n\n{seeds} seeds × targets {targets_text}; 8 UAVs, 40 threats, "
        f"40 km square; distances: {distances}; {jobs} job(s); wall time {wall:.1f} s on "
        f"{_machine()}.\n\n{len(records)} runs, {failed} failed."
    )
    paths = write_paper_outputs(records, outdir, header=header)
    click.echo(f"{len(records)} runs ({failed} failed) in {wall:.1f} s -> {outdir}")
    for p in paths:
        click.echo(f"  {p}")


@bench.command("scale")
@click.option(
    "--threats",
    "threats_text",
    default=None,
    help="Threat counts to sweep [default 40,160,640,1280; --big: up to 5000].",
)
@click.option(
    "--targets",
    "targets_text",
    default=None,
    help="Target counts to sweep [default 16,64,256; --big: up to 1000].",
)
@click.option(
    "--uavs",
    "uavs_text",
    default=None,
    help="UAV counts to sweep [default 2,8,32; --big: up to 50].",
)
@click.option(
    "--big", is_flag=True, help="The large grid: 40..5000 threats, 16..1000 targets, 2..50 UAVs."
)
@click.option(
    "--base",
    "base_text",
    default="160,64,8",
    show_default=True,
    help="threats,targets,uavs at which the two unswept sizes sit.",
)
@click.option(
    "--repeat",
    type=click.IntRange(min=1),
    default=1,
    show_default=True,
    help="Plan each point this many times; keep each stage's fastest time.",
)
@click.option(
    "--out",
    "outdir",
    type=click.Path(file_okay=False, path_type=Path),
    default=Path("scalebench"),
    show_default=True,
    help="Output folder.",
)
@click.option("--quiet", "-q", is_flag=True, help="No progress bar.")
def scale_cmd(
    threats_text: str | None,
    targets_text: str | None,
    uavs_text: str | None,
    big: bool,
    base_text: str,
    repeat: int,
    outdir: Path,
    quiet: bool,
) -> None:
    """Time each stage (graph, paths, assignment, refinement, export) as sizes grow.

    Three sweeps (threats, targets, UAVs; the other two at --base, by default 160
    threats, 64 targets, 8 UAVs). Writes scale.md (ms per stage, fitted log-log slope per stage, slopes steeper
    than n log n in bold), scale.csv and scale.png (log-log) into OUT. Runs in one process
    so the timings are not disturbed by sibling workers.
    """
    from missionplan.bench.scale import DEFAULT_GRID, Sweep, run_scale_bench, write_scale_outputs

    big_grid = {
        "threats": (40, 200, 1000, 5000),
        "targets": (16, 64, 256, 1000),
        "uavs": (2, 8, 25, 50),
    }
    given = {"threats": threats_text, "targets": targets_text, "uavs": uavs_text}
    grid = []
    for sweep in DEFAULT_GRID:
        text = given[sweep.vary]
        if text is not None:
            values = tuple(_int_list(text, f"--{sweep.vary}"))
        else:
            values = big_grid[sweep.vary] if big else sweep.values
        grid.append(Sweep(sweep.vary, values))
    base_values = _int_list(base_text, "--base")
    if len(base_values) != 3:
        raise click.BadParameter("give three numbers: threats,targets,uavs", param_hint="--base")
    base = dict(zip(("threats", "targets", "uavs"), base_values, strict=True))
    n = sum(len(s.values) for s in grid)
    show = progress_enabled(quiet)
    t0 = time.perf_counter()
    with click.progressbar(length=n, label="points", file=sys.stderr, hidden=not show) as bar:
        points = run_scale_bench(grid, base=base, repeat=repeat, on_done=lambda _p: bar.update(1))
    wall = time.perf_counter() - t0
    try:
        import missionplan.export.bundle  # noqa: F401

        export_note = "export: rendering and writing every exporter file."
    except ImportError:
        export_note = "export: skipped (missionplan.export is not available)."
    header = (
        f"# Stage timings\n\nTwo-Stage + refinement, default thresholds, random "
        f"instances in a 40 km square; {repeat} repeat(s), fastest kept; wall time "
        f"{wall:.1f} s on {_machine()}. {export_note}"
    )
    paths = write_scale_outputs(points, str(outdir), header=header)
    failed = sum(p.status != "ok" for p in points)
    click.echo(f"{len(points)} points ({failed} failed) in {wall:.1f} s -> {outdir}")
    for p in paths:
        click.echo(f"  {p}")


def _machine() -> str:
    from missionplan.bench.outputs import machine_note

    return machine_note()


def register(cli: click.Group) -> None:
    """Attach ``bench`` to the ``missionplan`` group."""
    cli.add_command(bench)
