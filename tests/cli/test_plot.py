"""``missionplan plot``: from a scenario file, from a build folder, and its errors."""

from __future__ import annotations

import importlib
import json
from pathlib import Path

import matplotlib.image as mpimg
import pytest
import yaml
from click.testing import CliRunner

from missionplan.cli.main import cli

# The package re-exports the function write_plan_png, which hides the module of that name.
wpp = importlib.import_module("missionplan.plotting.write_plan_png")

SCENARIO = {
    "version": 1,
    "name": "plot-test",
    "frame": "local",
    "origin": {"lat": 47.3977, "lon": 8.5456, "alt": 488},
    "area": {"min": [0, 0], "max": [10000, 10000]},
    "vehicle": {"firmware": "ardupilot", "type": "copter", "altitude": 60, "speed": 12},
    "uavs": [{"id": "alpha", "start": [1200, 300]}, {"id": "bravo", "start": [8000, 500]}],
    "targets": [
        {"id": "t1", "position": [5200, 8100]},
        {"id": "t2", "position": [2000, 6000]},
        {"id": "t3", "position": [7000, 3000]},
        {"id": "t4", "position": [8500, 8500]},
    ],
    "threats": [
        {"id": "sam1", "position": [5000, 5000], "radius": 800},
        {"id": "sam2", "position": [3000, 2000]},
        {"id": "sam3", "position": [7500, 6000]},
    ],
    "planner": {"method": "two-stage", "seed": 3},
}


def _run(*args: str):
    return CliRunner().invoke(cli, list(args))


@pytest.fixture
def scenario_path(tmp_path: Path) -> Path:
    """The small scenario above as a YAML file."""
    p = tmp_path / "s.yaml"
    p.write_text(yaml.safe_dump(SCENARIO, sort_keys=False), encoding="utf-8")
    return p


@pytest.fixture
def built(scenario_path: Path, tmp_path: Path):
    """The scenario planned and written as a build folder: ``(plan, folder)``."""
    from missionplan.export.bundle import render_bundle
    from missionplan.export.outdir import write_output_dir
    from missionplan.missions.mission import build_missions
    from missionplan.planner import plan
    from missionplan.scenario.load import load_scenario

    sf = load_scenario(str(scenario_path))
    p = plan(sf.scenario, sf.params, sf.seed)
    return p, write_output_dir(tmp_path / "out", render_bundle(p, sf, build_missions(p, sf)))


@pytest.fixture
def plot_spy(monkeypatch) -> dict[str, object]:
    """What ``plot_plan`` drew, filled in on each call: x label, axes texts, legend lines."""
    seen: dict[str, object] = {}
    real = wpp.plot_plan

    def spy(*a, **k):
        ax = real(*a, **k)
        seen["xlabel"] = ax.get_xlabel()
        seen["texts"] = [t.get_text() for t in ax.texts]
        leg = ax.get_legend()
        seen["legend"] = [t.get_text() for t in leg.get_texts()] if leg is not None else []
        return ax

    monkeypatch.setattr(wpp, "plot_plan", spy)
    return seen


def test_plot_scenario_writes_a_png(scenario_path: Path, tmp_path: Path) -> None:
    """Plotting a scenario plans it and writes a decodable PNG at --out."""
    out = tmp_path / "plan.png"
    r = _run("plot", str(scenario_path), "--out", str(out), "--dpi", "50")
    assert r.exit_code == 0, r.output
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and mpimg.imread(out).ndim == 3
    assert "max path" in r.output


def test_default_output_is_beside_the_scenario(scenario_path: Path) -> None:
    """Without --out the PNG is the scenario's path with .png."""
    r = _run("plot", str(scenario_path), "--dpi", "40")
    assert r.exit_code == 0, r.output
    assert scenario_path.with_suffix(".png").is_file()


def test_plot_build_folder_draws_without_replanning(built, monkeypatch) -> None:
    """A build output folder is drawn from its files; the planner is not called."""
    import missionplan.planner as planner

    p, folder = built

    monkeypatch.setattr(planner, "plan", lambda *a, **k: pytest.fail("replanned"))
    r = _run("plot", str(folder), "--dpi", "40")
    assert r.exit_code == 0, r.output
    assert mpimg.imread(folder / "plan.png").ndim == 3
    assert f"{p.max_length / 1000:.2f} km" in r.output


def test_build_folder_axes_and_note_tell_the_truth(built, plot_spy) -> None:
    """A build folder's map names its true axes reference, notes the absent graph layers
    and gives every UAV its summary.json duration."""
    from missionplan.plotting.plot_routes import hours_minutes

    _, folder = built
    seen = plot_spy
    r = _run("plot", str(folder), "--dpi", "40")
    assert r.exit_code == 0, r.output
    summary = json.loads((folder / "summary.json").read_text())
    reference = "origin" if "origin" in summary else "plan centre"
    assert seen["xlabel"] == f"east of {reference} (km)"
    assert any("waypoint graph and REG are not stored" in t for t in seen["texts"])
    for u in summary["uavs"]:
        line = next(t for t in seen["legend"] if t.split(" ")[0] == u["id"])
        assert f"· {hours_minutes(u['duration_s'])}" in line


def test_scenario_plot_has_origin_axes_and_no_note(
    scenario_path: Path, tmp_path: Path, plot_spy
) -> None:
    """Plotting a scenario counts the axes from its origin and adds no build-folder note."""
    seen = plot_spy
    r = _run("plot", str(scenario_path), "--out", str(tmp_path / "p.png"), "--dpi", "40")
    assert r.exit_code == 0, r.output
    assert seen["xlabel"] == "east of origin (km)"
    assert not any("build folder" in str(t) for t in seen["texts"])


def test_unknown_layer_exits_2(scenario_path: Path) -> None:
    """A misspelt --layers value is a usage error listing the layers."""
    r = _run("plot", str(scenario_path), "--layers", "routes,risks")
    assert r.exit_code == 2 and "risks" in r.output and "threats" in r.output


def test_folder_without_summary_exits_2(tmp_path: Path) -> None:
    """A plain folder is refused with a hint, not a traceback."""
    r = _run("plot", str(tmp_path))
    assert r.exit_code == 2 and "summary.json" in r.output
