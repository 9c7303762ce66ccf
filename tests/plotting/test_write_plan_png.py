"""Tests of the plan map PNG: valid, deterministic, and sensitive to the plan."""

from __future__ import annotations

from pathlib import Path

import matplotlib.image as mpimg
import pytest
from plot_fixtures import hand_plan

from missionplan.plotting.write_plan_png import write_plan_png

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def test_writes_a_decodable_png(tmp_path: Path) -> None:
    """The file starts with the PNG signature and decodes to an RGB(A) image."""
    out = write_plan_png(hand_plan(), tmp_path / "sub" / "plan.png", dpi=50)
    assert out.read_bytes()[:8] == PNG_SIGNATURE
    img = mpimg.imread(out)
    assert img.ndim == 3 and img.shape[2] in (3, 4) and img.shape[0] > 100


def test_same_plan_gives_identical_bytes(tmp_path: Path) -> None:
    """Rendering one plan twice writes byte-identical files (no dates in the PNG)."""
    a = write_plan_png(hand_plan(), tmp_path / "a.png", dpi=50).read_bytes()
    b = write_plan_png(hand_plan(), tmp_path / "b.png", dpi=50).read_bytes()
    assert a == b


@pytest.mark.parametrize(
    "other",
    [
        lambda: hand_plan(routes=[[0], [1, 2]]),
        lambda: hand_plan(shift=900.0),
        lambda: hand_plan(with_graph=False),
    ],
    ids=["reassigned", "moved-target", "no-graph"],
)
def test_different_plan_gives_different_image(tmp_path: Path, other) -> None:
    """Changing the assignment, a target or the graph changes the pixels."""
    a = mpimg.imread(write_plan_png(hand_plan(), tmp_path / "a.png", dpi=50))
    b = mpimg.imread(write_plan_png(other(), tmp_path / "b.png", dpi=50))
    assert a.shape != b.shape or (a != b).any()


def test_layers_change_the_image(tmp_path: Path) -> None:
    """Drawing only the routes differs from drawing every layer."""
    a = mpimg.imread(write_plan_png(hand_plan(), tmp_path / "a.png", dpi=50))
    b = mpimg.imread(write_plan_png(hand_plan(), tmp_path / "b.png", dpi=50, layers=["routes"]))
    assert a.shape != b.shape or (a != b).any()


def test_no_temporary_file_is_left_behind(tmp_path: Path) -> None:
    """Only the PNG itself remains in the folder after writing."""
    write_plan_png(hand_plan(), tmp_path / "plan.png", dpi=40)
    assert [p.name for p in tmp_path.iterdir()] == ["plan.png"]
