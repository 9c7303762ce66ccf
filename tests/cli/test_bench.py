"""``missionplan bench paper|scale``: files, columns, failures and bad options."""

from __future__ import annotations

import csv
from pathlib import Path

import matplotlib.image as mpimg
from click.testing import CliRunner

import missionplan.bench.paper as paper
from missionplan.bench.outputs import PAPER_FILES
from missionplan.bench.runs import RUN_COLUMNS
from missionplan.cli.main import cli


def _run(*args: str):
    return CliRunner().invoke(cli, list(args))


def test_two_seed_paper_bench_writes_all_files(tmp_path: Path) -> None:
    """A 2-seed run completes and writes runs.csv (right columns), table.md and 3 PNGs."""
    out = tmp_path / "pb"
    r = _run(
        "bench", "paper", "--seeds", "2", "--targets", "8,16", "--jobs", "1", "--out", str(out)
    )
    assert r.exit_code == 0, r.output
    assert sorted(p.name for p in out.iterdir()) == sorted(PAPER_FILES)
    with (out / "runs.csv").open() as fh:
        rows = list(csv.DictReader(fh))
    assert tuple(rows[0]) == RUN_COLUMNS and len(rows) == 2 * 2 * 7
    assert {r["status"] for r in rows} == {"ok"}
    assert sum(r["method"] == "two-stage+polish" for r in rows) == 2 * 2
    table = (out / "table.md").read_text()
    assert "Fig. 1.2" in table and "| 16 |" in table and "CPUs" in table
    for name in PAPER_FILES[2:]:
        assert (out / name).read_bytes()[:4] == b"\x89PNG"
        assert mpimg.imread(out / name).ndim == 3
    assert "28 runs (0 failed)" in r.output


def test_paper_only_leaves_out_the_polished_run(tmp_path: Path) -> None:
    """--paper-only gives exactly the paper's six runs per instance."""
    out = tmp_path / "pb"
    r = _run(
        "bench",
        "paper",
        "--seeds",
        "1",
        "--targets",
        "8",
        "--jobs",
        "1",
        "--paper-only",
        "--out",
        str(out),
    )
    assert r.exit_code == 0, r.output
    rows = list(csv.DictReader((out / "runs.csv").open()))
    assert sorted({x["method"] for x in rows}) == ["pe", "te", "two-stage"] and len(rows) == 6


def test_failures_show_in_csv_and_table(tmp_path: Path, monkeypatch) -> None:
    """A run that raises is an error row with its message and listed in table.md."""

    def broken(fpg, params):
        raise RuntimeError("assignment exploded")

    monkeypatch.setattr(paper, "_assign", broken)
    out = tmp_path / "pb"
    r = _run("bench", "paper", "--seeds", "1", "--targets", "8", "--jobs", "1", "--out", str(out))
    assert r.exit_code == 0
    rows = list(csv.DictReader((out / "runs.csv").open()))
    assert {x["status"] for x in rows} == {"error"}
    assert "assignment exploded" in rows[0]["error"]
    assert "### Failed runs (7 of 7)" in (out / "table.md").read_text()
    assert "7 failed" in r.output


def test_bad_target_list_exits_2(tmp_path: Path) -> None:
    """A malformed --targets is a usage error naming the option."""
    r = _run("bench", "paper", "--targets", "8,x", "--out", str(tmp_path / "o"))
    assert r.exit_code == 2 and "--targets" in r.output


def test_scale_bench_writes_table_and_plot(tmp_path: Path) -> None:
    """A tiny scale sweep writes scale.md with slopes, scale.csv and scale.png."""
    out = tmp_path / "sb"
    r = _run(
        "bench",
        "scale",
        "--threats",
        "6,12",
        "--targets",
        "3,6",
        "--uavs",
        "2,3",
        "--out",
        str(out),
    )
    assert r.exit_code == 0, r.output
    md = (out / "scale.md").read_text()
    assert md.count("| slope |") == 3 and "export" in md
    assert mpimg.imread(out / "scale.png").ndim == 3
