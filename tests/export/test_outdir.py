"""The output folder appears whole or not at all, and foreign folders are not clobbered."""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from missionplan.errors import ExportError
from missionplan.export import outdir
from missionplan.export.outdir import MARKER, check_output_dir, marker_text, write_output_dir


def _leftovers(parent: Path) -> list[str]:
    return sorted(p.name for p in parent.iterdir() if p.name.startswith("."))


def test_writes_files_and_marker(tmp_path: Path) -> None:
    """A fresh folder gets every file byte for byte plus the missionplan marker."""
    out = tmp_path / "a" / "out"
    write_output_dir(out, {"x.txt": "héllo\n", "y.bin": b"\x00\x01"})
    assert (out / "x.txt").read_bytes() == "héllo\n".encode()
    assert (out / "y.bin").read_bytes() == b"\x00\x01"
    marker = json.loads((out / MARKER).read_text())
    assert marker["files"] == ["x.txt", "y.bin"] and marker["format"] == "missionplan.outdir"
    assert _leftovers(out.parent) == []


def test_rebuild_replaces_a_missionplan_folder(tmp_path: Path) -> None:
    """Writing again into our own folder replaces it: stale files disappear."""
    out = tmp_path / "out"
    write_output_dir(out, {"old.txt": "1"})
    write_output_dir(out, {"new.txt": "2"})
    assert sorted(p.name for p in out.iterdir()) == [MARKER, "new.txt"]
    assert _leftovers(tmp_path) == []


def test_refuses_a_foreign_non_empty_folder(tmp_path: Path) -> None:
    """A non-empty folder without the marker is refused and left untouched."""
    out = tmp_path / "out"
    out.mkdir()
    (out / "thesis.tex").write_text("precious")
    with pytest.raises(ExportError, match="--force"):
        write_output_dir(out, {"a": "b"})
    assert [p.name for p in out.iterdir()] == ["thesis.tex"]
    assert _leftovers(tmp_path) == []


def test_force_replaces_a_foreign_folder(tmp_path: Path) -> None:
    """With force the foreign folder is replaced as a whole."""
    out = tmp_path / "out"
    out.mkdir()
    (out / "thesis.tex").write_text("precious")
    write_output_dir(out, {"a": "b"}, force=True)
    assert sorted(p.name for p in out.iterdir()) == [MARKER, "a"]


def test_empty_folder_is_accepted_and_a_file_is_refused(tmp_path: Path) -> None:
    """An empty folder is reused; a file at --out is refused even with force."""
    (tmp_path / "empty").mkdir()
    write_output_dir(tmp_path / "empty", {"a": "b"})
    (tmp_path / "f").write_text("x")
    with pytest.raises(ExportError, match="is a file"):
        write_output_dir(tmp_path / "f", {"a": "b"}, force=True)


def test_failure_mid_write_leaves_nothing(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """If writing the second file fails, no output folder and no temp folder remain."""
    real = outdir._write_file
    calls = []

    def flaky(path: Path, data: str | bytes) -> None:
        calls.append(path.name)
        if len(calls) == 2:
            raise OSError(28, "No space left on device")
        real(path, data)

    monkeypatch.setattr(outdir, "_write_file", flaky)
    out = tmp_path / "out"
    with pytest.raises(ExportError, match="No space left"):
        write_output_dir(out, {"a": "1", "b": "2", "c": "3"})
    assert not out.exists()
    assert list(tmp_path.iterdir()) == []


def test_failure_keeps_the_previous_build(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """A failed rebuild leaves the previous folder exactly as it was."""
    out = tmp_path / "out"
    write_output_dir(out, {"a": "old"})

    def broken(path: Path, data: str | bytes) -> None:
        raise RuntimeError("renderer bug")

    monkeypatch.setattr(outdir, "_write_file", broken)
    with pytest.raises(RuntimeError):
        write_output_dir(out, {"a": "new"})
    assert (out / "a").read_text() == "old"
    assert _leftovers(tmp_path) == []


def test_failed_final_rename_restores_the_old_folder(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """If the rename into place fails, the old folder is put back and temps are removed."""
    out = tmp_path / "out"
    write_output_dir(out, {"a": "old"})
    real = outdir.os.replace

    def replace(src: str, dst: str) -> None:
        if Path(src).name.startswith(".out.tmp-"):
            raise OSError(13, "Permission denied")
        real(src, dst)

    monkeypatch.setattr(outdir.os, "replace", replace)
    with pytest.raises(ExportError, match="Permission denied"):
        write_output_dir(out, {"a": "new"})
    assert (out / "a").read_text() == "old"
    assert _leftovers(tmp_path) == []


@pytest.mark.parametrize("name", ["", "../x", "a/b", MARKER])
def test_refuses_bad_file_names(tmp_path: Path, name: str) -> None:
    """File names must be plain names inside the folder."""
    with pytest.raises(ExportError):
        write_output_dir(tmp_path / "out", {name: "x"})


def test_marker_is_deterministic_and_sorted() -> None:
    """The marker lists the names sorted, whatever order the files came in."""
    assert marker_text(["b", "a", "c"]) == marker_text(["c", "b", "a"])
    assert json.loads(marker_text(["b", "a"]))["files"] == ["a", "b"]


def test_user_files_in_a_marked_folder_are_refused(tmp_path: Path) -> None:
    """A marked folder holding files missionplan did not write is refused, naming them."""
    out = tmp_path / "o2"
    write_output_dir(out, {"a.plan": "1", "summary.json": "{}"})
    (out / "my.yaml").write_text("scenario")
    (out / "README.txt").write_text("x")
    with pytest.raises(ExportError, match=r"README\.txt, my\.yaml.*--force") as info:
        write_output_dir(out, {"a.plan": "2"})
    assert "\n" not in str(info.value)
    assert (out / "my.yaml").read_text() == "scenario" and (out / "a.plan").read_text() == "1"
    write_output_dir(out, {"a.plan": "2"}, force=True)
    assert sorted(p.name for p in out.iterdir()) == [MARKER, "a.plan"]


def test_a_sub_folder_in_a_marked_folder_is_refused(tmp_path: Path) -> None:
    """missionplan writes plain files only, so a sub-folder (even with a listed name) is foreign."""
    out = tmp_path / "out"
    write_output_dir(out, {"a": "1"})
    (out / "a").unlink()
    (out / "a").mkdir()
    with pytest.raises(ExportError, match="holds a,"):
        write_output_dir(out, {"a": "2"})


def test_many_extra_files_are_summarised(tmp_path: Path) -> None:
    """More than five foreign names: the first five and a count, still one line."""
    out = tmp_path / "out"
    write_output_dir(out, {"a": "1"})
    for k in range(8):
        (out / f"u{k}.txt").write_text("x")
    with pytest.raises(ExportError, match=r"u4\.txt and 3 more"):
        check_output_dir(out, force=False)


def test_legacy_marker_vouches_for_build_outputs_only(tmp_path: Path) -> None:
    """An old one-line marker covers build's file names, not a scenario dropped beside them."""
    out = tmp_path / "out"
    out.mkdir()
    (out / MARKER).write_text("missionplan 0.1.0\n")
    for name in ("u1.plan", "u1.waypoints", "u1.mission.json", "summary.json", "plan.geojson"):
        (out / name).write_text("x")
    check_output_dir(out, force=False)
    (out / "my.yaml").write_text("x")
    with pytest.raises(ExportError, match="my.yaml"):
        check_output_dir(out, force=False)


def test_garbage_marker_counts_as_no_marker(tmp_path: Path) -> None:
    """A marker file that is not ours does not make a folder replaceable."""
    out = tmp_path / "out"
    out.mkdir()
    (out / MARKER).write_text('{"files": ["thesis.tex"]}')
    (out / "thesis.tex").write_text("precious")
    with pytest.raises(ExportError, match="did not make"):
        check_output_dir(out, force=False)


@pytest.mark.parametrize("where", [".", "..", "../.."])
def test_current_directory_and_its_ancestors_are_refused_even_with_force(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, where: str
) -> None:
    """--out . (or an ancestor of the cwd) is never replaced: it holds the scenario and more."""
    proj = tmp_path / "a" / "proj"
    proj.mkdir(parents=True)
    (proj / "base.yaml").write_text("scenario")
    monkeypatch.chdir(proj)
    with pytest.raises(ExportError, match="current directory"):
        write_output_dir(Path(where), {"x": "1"}, force=True)
    assert (proj / "base.yaml").read_text() == "scenario"
    assert sorted(p.name for p in proj.iterdir()) == ["base.yaml"]


def test_root_and_home_are_refused_even_with_force(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The filesystem root and the home folder are never output folders."""
    monkeypatch.chdir(tmp_path)
    with pytest.raises(ExportError, match="root"):
        check_output_dir(Path("/"), force=True)
    home = tmp_path / "home"
    home.mkdir()
    monkeypatch.setenv("HOME", str(home))
    with pytest.raises(ExportError, match="home folder"):
        check_output_dir(home, force=True)


def test_folder_holding_the_scenario_is_refused_even_with_force(tmp_path: Path) -> None:
    """A marked folder that holds the protected scenario (at any depth) is never replaced."""
    out = tmp_path / "o2"
    write_output_dir(out, {"a.plan": "1"})
    (out / "sub").mkdir()
    scenario = out / "sub" / "my.yaml"
    scenario.write_text("scenario")
    for force in (False, True):
        with pytest.raises(ExportError, match="my.yaml.*even with --force"):
            write_output_dir(out, {"a.plan": "2"}, force=force, protect=[scenario])
    assert scenario.read_text() == "scenario"
    write_output_dir(tmp_path / "elsewhere", {"a": "1"}, protect=[scenario])


def test_symlinked_scenario_inside_out_is_protected(tmp_path: Path) -> None:
    """A symlink to the scenario inside --out is protected too (it would be deleted)."""
    real = tmp_path / "s.yaml"
    real.write_text("scenario")
    out = tmp_path / "out"
    out.mkdir()
    os.symlink(real, out / "link.yaml")
    with pytest.raises(ExportError, match="link.yaml"):
        check_output_dir(out, force=True, protect=[out / "link.yaml"])


@given(
    ours=st.sets(st.from_regex(r"[a-z]{1,6}\.plan", fullmatch=True), min_size=1, max_size=4),
    extra=st.sets(st.from_regex(r"[a-z]{1,6}\.txt", fullmatch=True), max_size=3),
)
def test_marked_folder_accepted_exactly_when_nothing_extra(
    tmp_path_factory: pytest.TempPathFactory, ours: set[str], extra: set[str]
) -> None:
    """Rebuilding is allowed if and only if every entry is one the marker lists."""
    out = tmp_path_factory.mktemp("prop") / "out"
    write_output_dir(out, dict.fromkeys(ours, "x"))
    for name in extra:
        (out / name).write_text("user")
    if extra:
        with pytest.raises(ExportError, match=sorted(extra)[0].replace(".", r"\.")):
            check_output_dir(out, force=False)
    else:
        check_output_dir(out, force=False)
