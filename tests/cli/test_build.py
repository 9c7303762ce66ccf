"""``missionplan build``: files, flags, exit codes, atomic output and byte-identical reruns."""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

import pytest
from click.testing import CliRunner

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "export"))
from export_fixtures import make_file, make_plan  # noqa: E402

from missionplan.cli import build as build_mod  # noqa: E402
from missionplan.cli.main import cli  # noqa: E402
from missionplan.errors import PlanningError, ScenarioError  # noqa: E402


@pytest.fixture
def calls(monkeypatch: pytest.MonkeyPatch) -> list[dict[str, Any]]:
    """Replace loading and planning by the hand-made scenario/plan; record the plan calls."""
    seen: list[dict[str, Any]] = []

    def load(path: str):  # type: ignore[no-untyped-def]
        if path.endswith("bad.yaml"):
            raise ScenarioError("uavs[0].start: field required", file=path)
        return make_file()

    def plan(sf, seed, callbacks):  # type: ignore[no-untyped-def]
        seen.append({"params": sf.params, "seed": seed})
        if path_flag["unplannable"]:
            raise PlanningError(
                "cannot be reached from any UAV", entry="targets[2] (id t3)", fix="move it"
            )
        callbacks.on_stage_start("graph")
        callbacks.on_stage_end("graph", 0.01)
        return make_plan()

    path_flag = {"unplannable": False}
    monkeypatch.setattr(build_mod, "_load", load)
    monkeypatch.setattr(build_mod, "_plan", plan)
    seen.append(path_flag)  # type: ignore[arg-type]
    return seen


def _run(*args: str) -> Any:
    return CliRunner().invoke(cli, list(args))


def test_build_writes_every_file_and_a_table(calls: list, tmp_path: Path) -> None:  # type: ignore[type-arg]
    """Exit 0, all per-UAV files, summary and geojson, and one table row per UAV."""
    out = tmp_path / "out"
    r = _run("build", "s.yaml", "--out", str(out))
    assert r.exit_code == 0, r.output
    names = sorted(p.name for p in out.iterdir())
    assert "u1.plan" in names and "u3.mission.json" in names and "plan.geojson" in names
    assert "summary.json" in names and ".missionplan" in names
    rows = [ln for ln in r.stdout.splitlines() if ln.startswith("u")]
    assert [ln.split()[0] for ln in rows] == ["u1", "u2", "u3"]
    assert rows[0].split()[1:3] == ["2", "2.19"]


def test_plot_flag_adds_a_png_inside_the_folder(calls: list, tmp_path: Path) -> None:  # type: ignore[type-arg]
    """--plot writes plan.png (a real PNG) into the output folder; without it there is none."""
    with_plot, without = tmp_path / "p", tmp_path / "n"
    assert _run("build", "s.yaml", "--out", str(with_plot), "--plot", "-q").exit_code == 0
    assert _run("build", "s.yaml", "--out", str(without), "-q").exit_code == 0
    assert (with_plot / "plan.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert not (without / "plan.png").exists()


def test_same_seed_gives_byte_identical_folders(calls: list, tmp_path: Path) -> None:  # type: ignore[type-arg]
    """Two builds of the same scenario and seed produce the same bytes in every file."""
    a, b = tmp_path / "a", tmp_path / "b"
    assert _run("build", "s.yaml", "--out", str(a), "-q").exit_code == 0
    assert _run("build", "s.yaml", "--out", str(b), "-q").exit_code == 0
    fa = {p.name: p.read_bytes() for p in a.iterdir()}
    fb = {p.name: p.read_bytes() for p in b.iterdir()}
    assert fa.keys() == fb.keys() and fa == fb


def test_flags_override_the_file(calls: list, tmp_path: Path) -> None:  # type: ignore[type-arg]
    """--method, --no-refine, --seed and --firmware reach the planner and the files."""
    out = tmp_path / "out"
    r = _run(
        "build",
        "s.yaml",
        "--out",
        str(out),
        "--method",
        "pe",
        "--no-refine",
        "--seed",
        "42",
        "--firmware",
        "px4",
        "-q",
    )
    assert r.exit_code == 0, r.output
    p = calls[1]
    assert p["seed"] == 42 and p["params"].method == "pe" and p["params"].refine is False
    doc = json.loads((out / "u1.mission.json").read_text())
    assert doc["firmware"] == "px4" and doc["mission"][0]["command"] == 22
    assert json.loads((out / "summary.json").read_text())["firmware"] == "px4"


def test_json_prints_the_summary_with_timings(calls: list, tmp_path: Path) -> None:  # type: ignore[type-arg]
    """--json prints the summary plus stage timings on stdout; the file has no timings."""
    out = tmp_path / "out"
    r = _run("build", "s.yaml", "--out", str(out), "--json")
    assert r.exit_code == 0, r.output
    shown = json.loads(r.stdout)
    assert set(shown["timings"]) >= {"export"}
    on_disk = json.loads((out / "summary.json").read_text())
    assert {k: v for k, v in shown.items() if k != "timings"} == on_disk


def test_max_items_is_an_error_naming_the_uav(calls: list, tmp_path: Path) -> None:  # type: ignore[type-arg]
    """A mission over --max-items exits 2 with the UAV and count, and writes nothing."""
    out = tmp_path / "out"
    r = _run("build", "s.yaml", "--out", str(out), "--max-items", "5")
    assert r.exit_code == 2
    assert r.stderr == (
        "Error: s.yaml: uavs[0] (id u1): mission has 8 items (as uploaded), more than "
        "--max-items 5; raise --max-items if the autopilot holds more, or add UAVs to share "
        "its targets\n"
    )
    assert "Traceback" not in r.output
    assert not out.exists()


def test_exit_codes_for_bad_input_and_unplannable(calls: list, tmp_path: Path) -> None:  # type: ignore[type-arg]
    """A bad scenario exits 2, an unplannable one exits 1, each with one Error line."""
    r = _run("build", "bad.yaml", "--out", str(tmp_path / "o"))
    assert r.exit_code == 2 and r.stderr.strip().startswith("Error: bad.yaml")
    assert len(r.stderr.strip().splitlines()) == 1
    calls[0]["unplannable"] = True
    r = _run("build", "s.yaml", "--out", str(tmp_path / "o"))
    assert r.exit_code == 1
    assert (
        r.stderr == "Error: s.yaml: targets[2] (id t3): cannot be reached from any UAV; move it\n"
    )
    assert not (tmp_path / "o").exists()


def test_foreign_folder_needs_force(calls: list, tmp_path: Path) -> None:  # type: ignore[type-arg]
    """A non-empty folder missionplan did not make is refused (exit 2) unless --force."""
    out = tmp_path / "out"
    out.mkdir()
    (out / "notes.txt").write_text("mine")
    r = _run("build", "s.yaml", "--out", str(out))
    assert r.exit_code == 2 and "--force" in r.stderr
    assert len(calls) == 1, "refused before planning"
    assert (out / "notes.txt").exists()
    r = _run("build", "s.yaml", "--out", str(out), "--force", "-q")
    assert r.exit_code == 0 and not (out / "notes.txt").exists()
    r = _run("build", "s.yaml", "--out", str(out), "-q")
    assert r.exit_code == 0, "our own folder is rebuilt without --force"


def test_quiet_prints_nothing(calls: list, tmp_path: Path) -> None:  # type: ignore[type-arg]
    """--quiet leaves stdout and stderr empty on success."""
    r = _run("build", "s.yaml", "--out", str(tmp_path / "o"), "--quiet")
    assert r.exit_code == 0 and r.stdout == "" and r.stderr == ""


REAL_SCENARIO = """\
version: 1
name: e2e
frame: local
origin: {lat: 47.3977, lon: 8.5456, alt: 488}
area: {min: [0, 0], max: [10000, 10000]}
vehicle: {firmware: ardupilot, type: copter, altitude: 60, speed: 12}
uavs:
  - {id: alpha, start: [1200, 300], altitude: 80, speed: 15}
  - {id: bravo, start: [8000, 500], type: plane, firmware: px4}
targets:
  - {id: t1, position: [5200, 8100], loiter: 10}
  - {id: t2, position: [2000, 6000]}
  - {id: t3, position: [7000, 3000]}
threats:
  - {id: sam1, position: [5000, 5000], radius: 800, weight: 2.0}
  - {id: sam2, position: [3000, 2000]}
planner: {method: two-stage, seed: 3}
mission: {end: loiter}
"""


def test_end_to_end_with_the_real_loader_and_planner(tmp_path: Path) -> None:
    """A real YAML file builds twice byte-identically; every .plan passes the rule checker."""
    pytest.importorskip("missionplan.graph.build")
    from plan_rules import check_plan_rules
    from pymavlink import mavwp

    src = tmp_path / "s.yaml"
    src.write_text(REAL_SCENARIO)
    a, b = tmp_path / "a", tmp_path / "b"
    ra = _run("build", str(src), "--out", str(a), "-q")
    assert ra.exit_code == 0, ra.output
    assert _run("build", str(src), "--out", str(b), "-q").exit_code == 0
    files = {p.name: p.read_bytes() for p in a.iterdir()}
    assert files == {p.name: p.read_bytes() for p in b.iterdir()}
    summary = json.loads(files["summary.json"])
    assert [u["id"] for u in summary["uavs"]] == ["alpha", "bravo"]
    assert sorted(t for u in summary["uavs"] for t in u["targets"]) == ["t1", "t2", "t3"]
    for u in summary["uavs"]:
        check_plan_rules(files[f"{u['id']}.plan"].decode())
        doc = json.loads(files[f"{u['id']}.mission.json"])
        assert len(doc["mission"]) == u["items"] and doc["sysid"] == u["sysid"]
        wp = mavwp.MAVWPLoader()
        n = wp.load(str(a / f"{u['id']}.waypoints"))
        assert n == u["items"] + (1 if u["firmware"] == "px4" else 0)


def test_warnings_are_one_line_each_even_when_quiet(
    calls: list,  # type: ignore[type-arg]
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """A warning raised while loading is printed once as 'Warning: ...' on stderr."""
    import warnings

    def load(path: str):  # type: ignore[no-untyped-def]
        warnings.warn("RTL flies straight home through threats", UserWarning, stacklevel=1)
        warnings.warn("RTL flies straight home through threats", UserWarning, stacklevel=1)
        return make_file()

    monkeypatch.setattr(build_mod, "_load", load)
    r = _run("build", "s.yaml", "--out", str(tmp_path / "o"), "-q")
    assert r.exit_code == 0
    assert r.stderr == "Warning: s.yaml: RTL flies straight home through threats\n"


def _ring(cx: float, cy: float, tag: str) -> str:
    """16 overlapping keep-out circles (radius 250 m) on a 600 m ring: a wall."""
    import math

    return "".join(
        f"  - {{id: {tag}{i}, position: [{cx + 600 * math.cos(i * math.pi / 8):.1f}, "
        f"{cy + 600 * math.sin(i * math.pi / 8):.1f}], radius: 250}}\n"
        for i in range(16)
    )


_WALLED = """version: 1
origin: {{lat: 47.3977, lon: 8.5456, alt: 488}}
area: {{min: [0, 0], max: [10000, 10000]}}
uavs:
  - {{id: alpha, start: [1000, 1000]}}
  - {{id: bravo, start: [{ux}, {uy}]}}
targets:
  - {{id: t1, position: [2000, 1500]}}
  - {{id: t2, position: [{tx}, {ty}]}}
threats:
{ring}"""


def test_walled_in_target_error_names_file_entry_and_fix(tmp_path: Path) -> None:
    """A real target walled in by keep-outs: one Error line naming file, entry, threats, fix."""
    src = tmp_path / "valley.yaml"
    src.write_text(_WALLED.format(ux=9000, uy=1000, tx=6000, ty=6000, ring=_ring(6000, 6000, "w")))
    r = _run("build", str(src), "--out", str(tmp_path / "o"), "-q")
    assert r.exit_code == 1, r.output
    (line,) = r.stderr.strip().splitlines()
    assert line.startswith(
        f"Error: {src}: targets[1] (id t2): cannot be reached from any UAV: cut off by the "
        "keep-out circles of threats w"
    )
    assert line.endswith("; reduce those radii, or move the target")
    assert not (tmp_path / "o").exists()


def test_walled_in_uav_warns_with_the_file_and_still_builds(tmp_path: Path) -> None:
    """A real UAV walled in by keep-outs builds with one Warning line naming it and why."""
    src = tmp_path / "valley.yaml"
    src.write_text(_WALLED.format(ux=6000, uy=6000, tx=3000, ty=2000, ring=_ring(6000, 6000, "w")))
    r = _run("build", str(src), "--out", str(tmp_path / "o"), "-q")
    assert r.exit_code == 0, r.output
    idle = [ln for ln in r.stderr.splitlines() if "reaches no target" in ln]
    assert len(idle) == 1
    assert idle[0].startswith(f"Warning: {src}: uavs[1] (id bravo): reaches no target, so its ")
    assert "keep-out circles of threats w" in idle[0] and "move its start" in idle[0]
    summary = json.loads((tmp_path / "o" / "summary.json").read_text())
    assert [len(u["targets"]) for u in summary["uavs"]] == [2, 0]


def test_folder_holding_the_scenario_is_never_replaced(tmp_path: Path) -> None:
    """--out naming the scenario's own folder is refused even with --force; the file survives."""
    scen = tmp_path / "proj" / "s.yaml"
    scen.parent.mkdir()
    scen.write_text((Path(__file__).parents[2] / "examples" / "coast.yaml").read_text())
    r = _run("build", str(scen), "--out", str(scen.parent), "--force")
    assert r.exit_code == 2
    assert scen.exists()
    assert "Traceback" not in r.output and len(r.stderr.strip().splitlines()) == 1
