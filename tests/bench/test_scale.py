"""Tests of the stage-timing sweep (tiny sizes: behaviour, not speed)."""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib.image as mpimg

import missionplan.bench.scale as scale
from missionplan.bench.scale import SCALE_STAGES, Sweep, run_scale_bench, write_scale_outputs

TINY = (Sweep("threats", (6, 12)), Sweep("targets", (3, 6)))
BASE = {"threats": 6, "targets": 3, "uavs": 2}


def test_every_point_has_every_stage_timed(tmp_path: Path) -> None:
    """Each point carries a non-negative time for graph, paths, assignment and refinement."""
    pts = run_scale_bench(TINY, base=BASE)
    assert [(p.vary, p.size) for p in pts] == [
        ("threats", 6),
        ("threats", 12),
        ("targets", 3),
        ("targets", 6),
    ]
    for p in pts:
        assert p.status == "ok", p.error
        for s in SCALE_STAGES[:4]:
            assert p.seconds[s] >= 0
    md, csv_path, png = write_scale_outputs(pts, str(tmp_path))
    text = Path(md).read_text()
    assert "### Varying threats" in text and "| slope |" in text
    assert Path(csv_path).read_text().splitlines()[0].startswith("vary,threats,targets,uavs")
    assert mpimg.imread(png).ndim == 3


def test_a_failing_point_is_recorded(monkeypatch) -> None:
    """A planner exception marks the point failed with its message; the sweep goes on."""
    import missionplan.planner as planner

    def boom(*a, **k):
        raise RuntimeError("too big")

    monkeypatch.setattr(planner, "plan", boom)
    pts = run_scale_bench((Sweep("uavs", (2, 3)),), base=BASE)
    assert [p.status for p in pts] == ["error", "error"]
    assert pts[0].error == "RuntimeError: too big"
    assert all(math.isnan(v) for v in pts[0].seconds.values())
    assert "error: RuntimeError: too big" in scale.scale_table(pts)


def test_quadratic_stage_is_flagged_faster_than_nlogn() -> None:
    """A stage whose time grows as n² gets a bold slope near 2 in both slope rows."""
    from missionplan.bench.scale import ScalePoint, scale_table

    pts = [
        ScalePoint(
            "uavs",
            10,
            10,
            n,
            {s: (1e-6 * n**2 if s == "assignment" else 1e-3) for s in SCALE_STAGES},
        )
        for n in (2, 4, 8, 16)
    ]
    text = scale_table(pts)
    assert text.count("**2.00** (> n log n)") == 2
    assert "| last step |" in text and "0.00" in text
