"""Reading a scenario file's text and YAML, keeping the node marks for error messages.

I/O edge of :mod:`missionplan.scenario`: everything here turns an unreadable file or bad
YAML into a one-line :class:`~missionplan.errors.ScenarioError`. The YAML is parsed once,
into a composed node tree (which knows each entry's line and column) and the plain Python
data built from it, so later errors can point at ``line:column`` of the offending entry.

Every failure is a :class:`~missionplan.errors.ScenarioError` with ``line``/``column``
where known (printed ``file:line:column: ...``): PyYAML's reader error for a character
YAML refuses (a control character, a NUL byte), scanner/parser/composer/constructor
errors, and even a ``RecursionError`` from absurdly deep nesting. Nothing else escapes
(a hypothesis test feeds random bytes to the loader).

Decisions: files must be UTF-8 (a BOM is accepted); a file holding more than one YAML
document is refused; a mapping with the same key twice is refused (PyYAML would silently
keep the last one, hiding a typo such as two ``speed:`` lines); tags (``!!python/...``)
are refused by the safe loader and reported as such, not as a syntax error.
"""

from __future__ import annotations

import os
import unicodedata
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import yaml

from missionplan.errors import ScenarioError

__all__ = ["YamlDocument", "read_yaml"]


@dataclass(frozen=True, eq=False)
class YamlDocument:
    """One parsed YAML document: its data and the node tree it was built from."""

    path: str
    data: Any
    root: yaml.Node

    def mark(self, loc: Sequence[str | int]) -> tuple[int, int] | None:
        """1-based (line, column) of the entry at ``loc`` (keys and list indices).

        Walks as deep as the file goes: for a missing key it returns the mapping that
        should hold it; ``None`` only when even the top level has no mark.
        """
        node: yaml.Node = self.root
        for part in loc:
            child = _child(node, part)
            if child is None:
                break
            node = child
        m = node.start_mark
        return (m.line + 1, m.column + 1) if m is not None else None

    def node(self, loc: Sequence[str | int]) -> yaml.Node | None:
        """The node of the entry at ``loc`` exactly, or ``None`` if the file has no such entry.

        Lets messages depend on how a value was written (e.g. a quoted or a plain scalar).
        """
        node: yaml.Node | None = self.root
        for part in loc:
            if node is None:
                return None
            node = _child(node, part)
        return node

    def key_mark(self, loc: Sequence[str | int]) -> tuple[int, int] | None:
        """Like :meth:`mark`, but for a mapping entry point at its key (e.g. an unknown key)."""
        if loc and isinstance(loc[-1], str):
            parent = self.root
            for part in loc[:-1]:
                child = _child(parent, part)
                if child is None:
                    return self.mark(loc)
                parent = child
            if isinstance(parent, yaml.MappingNode):
                for k, _v in parent.value:
                    if isinstance(k, yaml.ScalarNode) and k.value == loc[-1]:
                        return (k.start_mark.line + 1, k.start_mark.column + 1)
        return self.mark(loc)


def _child(node: yaml.Node, part: str | int) -> yaml.Node | None:
    if isinstance(node, yaml.MappingNode) and isinstance(part, str):
        for k, v in node.value:
            if isinstance(k, yaml.ScalarNode) and k.value == part:
                return v
    if (
        isinstance(node, yaml.SequenceNode)
        and isinstance(part, int)
        and 0 <= part < len(node.value)
    ):
        return node.value[part]
    return None


def read_yaml(path: str | os.PathLike[str]) -> YamlDocument:
    """Read and parse one YAML scenario file.

    Raises
    ------
    missionplan.errors.ScenarioError
        File missing, a directory, unreadable, not UTF-8, empty, a YAML syntax error (with
        line and column), several documents, or a duplicate key.
    """
    name = os.fspath(path)
    text = _read_text(name)
    if not text.strip():
        raise ScenarioError(
            "the file is empty",
            file=name,
            fix="start it with 'version: 1' and list uavs:, targets: and threats:",
        )
    loader: yaml.SafeLoader | None = None
    try:
        # Inside the try: the reader checks every character up front, and a control
        # character raises its ReaderError from the constructor.
        loader = yaml.SafeLoader(text)
        root = loader.get_single_node()
        if root is None:
            raise ScenarioError(
                "the file holds no YAML data (only comments or blank lines)",
                file=name,
                fix="start it with 'version: 1' and list uavs:, targets: and threats:",
            )
        _reject_duplicate_keys(name, root)
        data = loader.construct_document(root)
    except yaml.reader.ReaderError as exc:
        raise _reader_error(name, text, exc) from None
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        problem = " ".join(str(p) for p in (exc.context, exc.problem) if p)
        raise ScenarioError(
            f"{_syntax_kind(exc)}: {' '.join(problem.split())}",
            file=name,
            line=mark.line + 1 if mark else None,
            column=mark.column + 1 if mark else None,
            fix=_syntax_fix(exc, problem),
        ) from None
    except yaml.YAMLError as exc:
        raise ScenarioError(
            f"YAML error: {' '.join(str(exc).split())}",
            file=name,
            fix="check the file is a YAML scenario",
        ) from None
    except RecursionError:
        raise ScenarioError(
            "the YAML is nested too deeply to read",
            file=name,
            fix="flatten the file: a scenario needs only a few levels of nesting",
        ) from None
    finally:
        if loader is not None:
            loader.dispose()
    return YamlDocument(path=name, data=data, root=root)


def _syntax_kind(exc: yaml.MarkedYAMLError) -> str:
    """``YAML syntax error`` for the scanner and parser, ``YAML error`` for the constructor."""
    return (
        "YAML error"
        if isinstance(exc, yaml.constructor.ConstructorError)
        else ("YAML syntax error")
    )


def _syntax_fix(exc: yaml.MarkedYAMLError, problem: str) -> str:
    """What to do about a marked YAML error, by its kind."""
    if "single document" in problem:
        return "keep one scenario per file (remove the '---' line)"
    if isinstance(exc, yaml.constructor.ConstructorError):
        if "tag" in problem:
            return "remove the '!' tag: a scenario file holds plain YAML data"
        return "write keys as plain names, e.g. speed:"
    return "check the indentation, colons and quotes at that spot"


def _reader_error(name: str, text: str, exc: yaml.reader.ReaderError) -> ScenarioError:
    """The one-line error for a character YAML refuses (a control character, a NUL byte).

    PyYAML reports a position in the text; we turn it into a 1-based line and column.
    """
    pos = max(0, min(int(exc.position), len(text)))
    line = text.count("\n", 0, pos) + 1
    column = pos - (text.rfind("\n", 0, pos) + 1) + 1
    code = exc.character if isinstance(exc.character, int) else ord(text[pos : pos + 1] or "?")
    if code == 0:
        what = "a NUL byte (U+0000)"
    elif unicodedata.category(chr(code)) == "Cc":
        what = f"the control character U+{code:04X}"
    else:
        what = f"the character U+{code:04X}"
    escape = f"\\x{code:02x}" if code <= 0xFF else f"\\u{code:04x}"
    return ScenarioError(
        f"contains {what}, which YAML does not allow",
        file=name,
        line=line,
        column=column,
        fix="delete it (often a stray byte from a binary file or a copy-paste), or write it "
        f'as the escape "{escape}" inside double quotes',
    )


def _read_text(name: str) -> str:
    if os.path.isdir(name):
        raise ScenarioError(
            "is a directory, not a scenario file", file=name, fix="pass a .yaml scenario file"
        )
    try:
        with open(name, "rb") as fh:
            raw = fh.read()
    except FileNotFoundError:
        raise ScenarioError(
            "file not found", file=name, fix="check the path and the working directory"
        ) from None
    except PermissionError:
        raise ScenarioError(
            "cannot be read (permission denied)", file=name, fix="check the file's permissions"
        ) from None
    except OSError as exc:
        raise ScenarioError(
            f"cannot be read ({exc.strerror or exc})", file=name, fix="check the path"
        ) from None
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = raw[: exc.start].count(b"\n") + 1
        raise ScenarioError(
            "is not UTF-8 text",
            file=name,
            line=line,
            fix="save the file as UTF-8 (it may be binary or in another encoding)",
        ) from None


def _reject_duplicate_keys(name: str, node: yaml.Node) -> None:
    stack = [node]
    visited: set[int] = set()
    while stack:
        n = stack.pop()
        if id(n) in visited:  # an alias reuses a node; a recursive one would loop
            continue
        visited.add(id(n))
        if isinstance(n, yaml.MappingNode):
            seen: dict[str, yaml.Node] = {}
            for k, v in n.value:
                if isinstance(k, yaml.ScalarNode):
                    if k.value in seen:
                        first = seen[k.value].start_mark.line + 1
                        raise ScenarioError(
                            f"key '{k.value}' appears twice in the same mapping "
                            f"(first on line {first})",
                            file=name,
                            line=k.start_mark.line + 1,
                            column=k.start_mark.column + 1,
                            fix="keep only one of them",
                        )
                    seen[k.value] = k
                stack.append(v)
        elif isinstance(n, yaml.SequenceNode):
            stack.extend(n.value)
