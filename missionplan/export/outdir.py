"""Write an output folder atomically: it appears whole, or not at all.

Every file is written into a temporary sibling folder of ``out`` (same file system, so the
final step is a rename), together with a :data:`MARKER` file naming the missionplan
version and every file missionplan wrote there. Then the folder is renamed into place. If
``out`` already exists it is first renamed aside and removed only after the new folder is in
place; any failure removes the temporary folder and puts the old one back.

Rules for an existing ``out`` (replacing a folder deletes everything in it, so the rules
err on the side of refusing; every refusal is :class:`ExportError`, exit 2, one line):

- never, even with ``force``: ``out`` is a file; ``out`` is the current directory or one of
  its ancestors, the filesystem root or the home folder; ``out`` holds (at any depth) one
  of the ``protect`` paths, e.g. the scenario file being built. Paths are compared after
  resolving symlinks and ``..``;
- a folder holding :data:`MARKER` is replaced when everything in it is a file the marker
  lists (what the previous build wrote). Anything else in it (``my.yaml``, ``README.txt``,
  a sub-folder) is the user's and the folder is refused, naming those entries, unless
  ``force``;
- an empty folder is replaced;
- a non-empty folder without the marker is refused unless ``force``: it may hold
  someone's work.

Decisions: the marker is JSON with sorted keys and the file names sorted, so two builds of
the same inputs are byte-identical, marker included. A marker from an older missionplan
(one line, ``missionplan VERSION``, no file list) is trusted for the names missionplan
builds write (:data:`LEGACY_PATTERNS`) and nothing else. An unreadable marker counts as
no marker. At most :data:`_SHOWN` extra names are printed, then "and N more".

The parent of ``out`` is created when missing.
"""

from __future__ import annotations

import fnmatch
import json
import os
import shutil
import tempfile
from collections.abc import Mapping, Sequence
from pathlib import Path

from missionplan.errors import ExportError

__all__ = [
    "write_output_dir",
    "check_output_dir",
    "marker_text",
    "read_marker",
    "MARKER",
    "LEGACY_PATTERNS",
]

MARKER = ".missionplan"
#: Names an old-style marker (without a file list) vouches for: what ``build`` writes.
LEGACY_PATTERNS: tuple[str, ...] = (
    "*.plan",
    "*.waypoints",
    "*.mission.json",
    "summary.json",
    "plan.geojson",
    "plan.png",
)
_MARKER_FORMAT = "missionplan.outdir"
_SHOWN = 5


def marker_text(names: Sequence[str]) -> str:
    """The :data:`MARKER` file's text: format, missionplan version and the sorted names."""
    from missionplan import __version__

    doc = {
        "files": sorted(names),
        "format": _MARKER_FORMAT,
        "missionplan": __version__,
        "version": 1,
    }
    return json.dumps(doc, indent=1, sort_keys=True) + "\n"


def read_marker(out: Path) -> frozenset[str] | tuple[str, ...] | None:
    """What ``out``'s marker vouches for.

    Returns the set of listed file names, :data:`LEGACY_PATTERNS` for an old one-line
    marker, or ``None`` when there is no readable marker.
    """
    path = out / MARKER
    if not path.is_file():
        return None
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError):
        return None
    try:
        doc = json.loads(text)
    except json.JSONDecodeError:
        return LEGACY_PATTERNS if text.startswith("missionplan ") else None
    if not (isinstance(doc, dict) and doc.get("format") == _MARKER_FORMAT):
        return None
    files = doc.get("files")
    if not isinstance(files, list) or not all(isinstance(f, str) for f in files):
        return None
    return frozenset(files)


def _ours(entry: Path, vouched: frozenset[str] | tuple[str, ...]) -> bool:
    if entry.name == MARKER:
        return True
    if entry.is_symlink() or not entry.is_file():
        return False  # missionplan writes plain files only
    if isinstance(vouched, frozenset):
        return entry.name in vouched
    return any(fnmatch.fnmatchcase(entry.name, p) for p in vouched)


def _names(entries: Sequence[str]) -> str:
    head = ", ".join(entries[:_SHOWN])
    more = len(entries) - _SHOWN
    return head + (f" and {more} more" if more > 0 else "")


def _home() -> Path | None:
    try:
        return Path.home().resolve()
    except (RuntimeError, KeyError, OSError):
        return None


def _check_never(out: Path, protect: Sequence[Path]) -> None:
    """The refusals ``--force`` cannot override: replacing would delete what runs us."""
    real = out.resolve()
    cwd = Path.cwd().resolve()
    if real == Path(real.anchor):
        raise ExportError(f"--out {out} is the filesystem root; choose a folder of its own")
    if real == _home():
        raise ExportError(f"--out {out} is your home folder; choose a folder of its own")
    if real == cwd or real in cwd.parents:
        what = "the current directory" if real == cwd else "an ancestor of the current directory"
        raise ExportError(
            f"--out {out} is {what}, which would be deleted and replaced "
            "(even with --force); choose a new sub-folder such as --out missions"
        )
    for p in protect:
        here = Path(p).absolute()
        # Both where the path is (a symlink is deleted with its folder) and what it names.
        spots = (here.parent.resolve() / here.name, here.resolve())
        if any(rp == real or real in rp.parents for rp in spots):
            raise ExportError(
                f"--out {out} contains {p}, which would be deleted (even with --force); "
                "choose another --out"
            )


def check_output_dir(out: Path | str, force: bool, protect: Sequence[Path] = ()) -> None:
    """Raise :class:`ExportError` if writing to ``out`` would destroy data it should not.

    Parameters
    ----------
    out:
        The output folder.
    force:
        Replace a folder holding files missionplan did not write.
    protect:
        Paths that must survive (the scenario file): an ``out`` holding one is refused
        even with ``force``.
    """
    out = Path(out).absolute()
    if out.is_symlink() and not out.exists():
        raise ExportError(f"--out {out} is a broken symbolic link; choose another --out")
    if out.exists() and not out.is_dir():
        raise ExportError(f"--out {out} is a file, not a folder; choose another --out")
    _check_never(out, protect)
    if not out.exists() or force:
        return
    entries = sorted(out.iterdir())
    if not entries:
        return
    vouched = read_marker(out)
    if vouched is None:
        raise ExportError(
            f"--out {out} is a non-empty folder missionplan did not make; "
            "use --force to replace it, or choose another --out"
        )
    extra = [e.name for e in entries if not _ours(e, vouched)]
    if extra:
        raise ExportError(
            f"--out {out} holds {_names(extra)}, not written by missionplan; "
            "move it out, use --force to delete it, or choose another --out"
        )


def _write_file(path: Path, data: str | bytes) -> None:
    raw = data.encode("utf-8") if isinstance(data, str) else data
    with open(path, "wb") as fh:  # binary: LF stays LF on every platform
        fh.write(raw)


def write_output_dir(
    out: Path | str,
    files: Mapping[str, str | bytes],
    force: bool = False,
    protect: Sequence[Path] = (),
) -> Path:
    """Write ``files`` (name → text or bytes) as the folder ``out``, atomically.

    Parameters
    ----------
    out:
        The folder to create or replace.
    files:
        Flat file names (no separators) and their contents; text is written as UTF-8.
    force:
        Replace a folder holding files missionplan did not write (see the module rules).
    protect:
        Paths that must survive (pass the scenario file): an ``out`` holding one is
        refused even with ``force``.

    Raises
    ------
    ExportError
        When ``out`` must not be replaced, a name is not a plain file name, or writing fails.
    """
    out = Path(out).absolute()
    for name in files:
        if not name or name in (".", "..", MARKER) or "/" in name or os.sep in name:
            raise ExportError(f"cannot write an output file named {name!r}")
    check_output_dir(out, force, protect)
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.tmp-", dir=out.parent))
    except OSError as exc:
        raise ExportError(f"cannot create a folder beside {out}: {exc.strerror}") from exc
    old: Path | None = None
    try:
        for name in sorted(files):
            _write_file(tmp / name, files[name])
        _write_file(tmp / MARKER, marker_text(list(files)))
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
