"""Write an output folder atomically: it appears whole, or not at all.

Every file is written into a temporary sibling folder of ``out`` (same file system, so the
final step is a rename), together with a :data:`MARKER` file naming the missionplan
version. Then the folder is renamed into place. If ``out`` already exists it is first
renamed aside and removed only after the new folder is in place; any failure removes the
temporary folder and puts the old one back.

Rules for an existing ``out``:

- a folder holding :data:`MARKER` (made by missionplan) is replaced;
- an empty folder is replaced;
- a non-empty folder without the marker is refused with :class:`ExportError` (exit 2)
  unless ``force``: it may hold someone's work;
- a file (not a folder) is always refused: ``--force`` replaces folders, never files.

The parent of ``out`` is created when missing.
"""

from __future__ import annotations

import os
import shutil
import tempfile
from collections.abc import Mapping
from pathlib import Path

from missionplan.errors import ExportError

__all__ = ["write_output_dir", "check_output_dir", "MARKER"]

MARKER = ".missionplan"


def _marker_text() -> str:
    from missionplan import __version__

    return f"missionplan {__version__}\n"


def check_output_dir(out: Path, force: bool) -> None:
    """Raise :class:`ExportError` if writing to ``out`` would destroy foreign data."""
    if not out.exists():
        return
    if not out.is_dir():
        raise ExportError(f"--out {out} is a file, not a folder; choose another --out")
    if (out / MARKER).is_file() or force:
        return
    if any(out.iterdir()):
        raise ExportError(
            f"--out {out} is a non-empty folder missionplan did not make; "
            "use --force to replace it, or choose another --out"
        )


def _write_file(path: Path, data: str | bytes) -> None:
    raw = data.encode("utf-8") if isinstance(data, str) else data
    with open(path, "wb") as fh:  # binary: LF stays LF on every platform
        fh.write(raw)


def write_output_dir(
    out: Path | str, files: Mapping[str, str | bytes], force: bool = False
) -> Path:
    """Write ``files`` (name → text or bytes) as the folder ``out``, atomically.

    Parameters
    ----------
    out:
        The folder to create or replace.
    files:
        Flat file names (no separators) and their contents; text is written as UTF-8.
    force:
        Replace a non-empty folder that has no missionplan marker.

    Raises
    ------
    ExportError
        When ``out`` must not be replaced, a name is not a plain file name, or writing fails.
    """
    out = Path(out).absolute()
    for name in files:
        if not name or name in (".", "..", MARKER) or "/" in name or os.sep in name:
            raise ExportError(f"cannot write an output file named {name!r}")
    check_output_dir(out, force)
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.tmp-", dir=out.parent))
    except OSError as exc:
        raise ExportError(f"cannot create a folder beside {out}: {exc.strerror}") from exc
    old: Path | None = None
    try:
        for name in sorted(files):
            _write_file(tmp / name, files[name])
        _write_file(tmp / MARKER, _marker_text())
        os.chmod(tmp, 0o777 & ~_umask())
        if out.exists():
            old = Path(tempfile.mkdtemp(prefix=f".{out.name}.old-", dir=out.parent))
            os.replace(out, old / "d")
        try:
            os.replace(tmp, out)
        except BaseException:
            if old is not None:
                os.replace(old / "d", out)
            raise
    except OSError as exc:
        raise ExportError(f"cannot write {out}: {exc.strerror or exc}") from exc
    finally:
        if tmp.exists():
            shutil.rmtree(tmp, ignore_errors=True)
        if old is not None:
            shutil.rmtree(old, ignore_errors=True)
    return out


def _umask() -> int:
    """The process umask (mkdtemp makes 0700 folders; the output should look like mkdir's)."""
    mask = os.umask(0)
    os.umask(mask)
    return mask
