"""The output folder appears whole or not at all, and foreign folders are not clobbered."""

from __future__ import annotations

from pathlib import Path

import pytest

from missionplan.errors import ExportError
from missionplan.export import outdir
from missionplan.export.outdir import MARKER, write_output_dir


def _leftovers(parent: Path) -> list[str]:
    return sorted(p.name for p in parent.iterdir() if p.name.startswith("."))


def test_writes_files_and_marker(tmp_path: Path) -> None:
    """A fresh folder gets every file byte for byte plus the missionplan marker."""
    out = tmp_path / "a" / "out"
    write_output_dir(out, {"x.txt": "héllo\n", "y.bin": b"\x00\x01"})
    assert (out / "x.txt").read_bytes() == "héllo\n".encode()
    assert (out / "y.bin").read_bytes() == b"\x00\x01"
    assert (out / MARKER).read_text().startswith("missionplan ")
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
