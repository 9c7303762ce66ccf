"""``missionplan build``: scenario file → plan → mission files in one atomic output folder.

Thin: parse options, call :func:`missionplan.scenario.load.load_scenario`, the planner
(:func:`missionplan.plan`), :func:`missionplan.missions.mission.build_missions` and the
exporters, then write through :func:`missionplan.export.outdir.write_output_dir`.

Decisions:

- Flags override the file: ``--method``/``--no-refine`` replace ``planner:`` values,
  ``--seed`` the file's seed, ``--firmware`` every vehicle's firmware.
- ``--max-items`` defaults to :data:`DEFAULT_MAX_ITEMS` = 700, counted as uploaded (with
  ArduPilot's home item): ArduPilot stores 700+ items on boards with the usual 15 kB+
  mission storage and PX4 holds more, so 700 is safe on both while catching runaway plans.
- ``--json`` prints the summary (plus ``"timings"``, seconds per stage) on stdout and
  suppresses the table; stage timings are never written to a file (determinism).
- The per-UAV table goes to stdout unless ``--quiet`` or ``--json``; stage progress goes to
  stderr on a terminal only.
- Warnings from loading and planning (e.g. RTL ignoring threats, a relaxed threshold, an
  idle UAV) are printed as one ``Warning: <file>: ...`` line each on stderr, even with
  ``--quiet``: they are about flight safety or plan quality, not progress.
- Errors from planning and rendering (:class:`~missionplan.errors.MissionplanError`
  raised after the file loaded) are re-raised with the scenario file named
  (``valley.yaml: targets[1] (id t2): ...; fix``); errors about ``--out`` are not, they
  name the folder.
"""

from __future__ import annotations

import dataclasses
import json
import time
import warnings
from pathlib import Path
from typing import TYPE_CHECKING, Any

import click

from missionplan.cli.progress import StageProgress, progress_enabled
from missionplan.errors import MissionplanError
from missionplan.scenario.params import METHODS

if TYPE_CHECKING:
    from missionplan.missions.plan import Plan
    from missionplan.planner import PlanCallbacks
    from missionplan.scenario.config import ScenarioFile

__all__ = ["build", "register", "run_build", "DEFAULT_MAX_ITEMS"]

DEFAULT_MAX_ITEMS = 700


def _load(path: str) -> ScenarioFile:
    from missionplan.scenario.load import load_scenario

    return load_scenario(path)


def _plan(sf: ScenarioFile, seed: int, callbacks: PlanCallbacks) -> Plan:
    from missionplan.planner import plan

    return plan(sf.scenario, sf.params, seed, callbacks)


def run_build(
    scenario_path: str,
    out: Path,
    *,
    method: str | None = None,
    refine: bool | None = None,
    seed: int | None = None,
    firmware: str | None = None,
    force: bool = False,
    max_items: int = DEFAULT_MAX_ITEMS,
    plot: bool = False,
    progress: StageProgress | None = None,
) -> tuple[dict[str, Any], dict[str, float]]:
    """Do the whole build; return the summary document and the stage timings (s)."""
    from missionplan.export.bundle import check_item_limit, render_bundle
    from missionplan.export.outdir import check_output_dir, write_output_dir
    from missionplan.export.summary import summary_document
    from missionplan.missions.mission import build_missions

    progress = progress or StageProgress(False)
    sf = _load(scenario_path)
    protect = [Path(scenario_path)]  # never delete the scenario file itself
    check_output_dir(out, force, protect=protect)  # fail before planning, not after
    changes: dict[str, Any] = {}
    if method is not None:
        changes["method"] = method
    if refine is not None:
        changes["refine"] = refine
    if changes:
        sf = dataclasses.replace(sf, params=dataclasses.replace(sf.params, **changes))
    run_seed = sf.seed if seed is None else seed
    try:
        result = _plan(sf, run_seed, progress)
        timings = {k: float(v) for k, v in result.timings.items()}

        progress.on_stage_start("export")
        t0 = time.perf_counter()
        missions = build_missions(result, sf, firmware)  # type: ignore[arg-type]
        check_item_limit(missions, max_items)
        files: dict[str, str | bytes] = dict(render_bundle(result, sf, missions))
        if plot:
            from missionplan.plotting import render_plan_png

            files["plan.png"] = render_plan_png(result, sf)
    except MissionplanError as exc:
        # The core names the entry and the fix but not the file: add it (decision: only
        # for planning and rendering; --out errors are about the folder, not the file).
        if exc.file is None:
            raise exc.with_file(scenario_path) from exc.__cause__
        raise
    write_output_dir(out, files, force=force, protect=protect)
    timings["export"] = time.perf_counter() - t0
    progress.on_stage_end("export", timings["export"])
    return summary_document(result, sf, missions), timings


def _unique(caught: list[warnings.WarningMessage], scenario_path: str) -> list[str]:
    """Warning texts, each once, in the order first raised, each naming the scenario file.

    Loader warnings already start with the file (and line); warnings from planning (an
    idle UAV, a relaxed threshold) name only the entry, so the file is put in front, the
    same way :func:`run_build` adds it to errors.
    """
    texts = (str(w.message) for w in caught)
    return list(
        dict.fromkeys(t if t.startswith(scenario_path) else f"{scenario_path}: {t}" for t in texts)
    )


def _table(doc: dict[str, Any]) -> str:
    rows = [("UAV", "targets", "length km", "duration")]
    for u in doc["uavs"]:
        secs = int(round(u["duration_s"]))
        rows.append(
            (
                u["id"],
                str(len(u["targets"])),
                f"{u['length_m'] / 1000:.2f}",
                f"{secs // 3600}:{secs % 3600 // 60:02d}:{secs % 60:02d}",
            )
        )
    widths = [max(len(r[i]) for r in rows) for i in range(4)]
    lines = [
        "  ".join(
            c.ljust(w) if i == 0 else c.rjust(w)
            for i, (c, w) in enumerate(zip(r, widths, strict=True))
        )
        for r in rows
    ]
    return "\n".join(lines)


@click.command("build")
@click.argument("scenario", type=click.Path(dir_okay=False))
@click.option(
    "--out",
    "out",
    required=True,
    type=click.Path(file_okay=False, path_type=Path),
    help="Output folder (created or replaced as a whole).",
)
@click.option("--method", type=click.Choice(METHODS), help="Assignment method (file's planner:).")
@click.option("--no-refine", is_flag=True, help="Skip the sub-path exchange refinement.")
@click.option("--seed", type=click.IntRange(min=0), help="Random seed (file's planner: seed).")
@click.option("--firmware", type=click.Choice(["ardupilot", "px4"]), help="Firmware of every UAV.")
@click.option("--force", is_flag=True, help="Replace a non-empty folder missionplan did not make.")
@click.option("--plot", is_flag=True, help="Also write plan.png, a map of the plan.")
@click.option("--quiet", "-q", is_flag=True, help="No progress and no table.")
@click.option("--json", "as_json", is_flag=True, help="Print the summary as JSON on stdout.")
@click.option(
    "--max-items",
    type=click.IntRange(min=1),
    default=DEFAULT_MAX_ITEMS,
    show_default=True,
    help="Refuse a mission with more items than this (as uploaded).",
)
def build(
    scenario: str,
    out: Path,
    method: str | None,
    no_refine: bool,
    seed: int | None,
    firmware: str | None,
    force: bool,
    plot: bool,
    quiet: bool,
    as_json: bool,
    max_items: int,
) -> None:
    """Plan SCENARIO and write QGC .plan, .waypoints, .mission.json, summary.json and
    plan.geojson (and plan.png with --plot) into --out.

    \b
    Examples:
      missionplan build scenario.yaml --out missions/
      missionplan build scenario.yaml --out m --method pe --firmware px4 --json
      missionplan build scenario.yaml --out m --plot
    """
    progress = StageProgress(progress_enabled(quiet))
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            doc, timings = run_build(
                scenario,
                out,
                method=method,
                refine=False if no_refine else None,
                seed=seed,
                firmware=firmware,
                force=force,
                max_items=max_items,
                plot=plot,
                progress=progress,
            )
        finally:
            for w in _unique(caught, scenario):
                click.echo(f"Warning: {w}", err=True)
    if as_json:
        shown = {**doc, "timings": {k: round(v, 6) for k, v in timings.items()}}
        click.echo(json.dumps(shown, indent=2, allow_nan=False))
    elif not quiet:
        click.echo(_table(doc))
        click.echo(f"wrote {len(doc['uavs'])} missions to {out}")


def register(cli: click.Group) -> None:
    """Attach ``build`` to the ``missionplan`` group."""
    cli.add_command(build)
