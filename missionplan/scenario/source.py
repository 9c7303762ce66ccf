"""Reading a scenario file's text and YAML, keeping the node marks for error messages.

I/O edge of :mod:`missionplan.scenario`: everything here turns an unreadable file or bad
YAML into a one-line :class:`~missionplan.errors.ScenarioError`. The YAML is parsed once,
into a composed node tree (which knows each entry's line and column) and the plain Python
data built from it, so later errors can point at ``line:column`` of the offending entry.

Decisions: files must be UTF-8 (a BOM is accepted); a file holding more than one YAML
document is refused; a mapping with the same key twice is refused (PyYAML would silently
keep the last one, hiding a typo such as two ``speed:`` lines).
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import yaml

from missionplan.errors import ScenarioError

__all__ = ["YamlDocument", "read_yaml", "LocatedScenarioError"]


class LocatedScenarioError(ScenarioError):
    """A :class:`ScenarioError` that also knows the line and column (1-based) in the file.

    Its one line reads ``file:line:column: entry: problem; fix``, the form editors and
    terminals turn into a link to the spot.
    """

    def __init__(
        self,
        problem: str,
        *,
        file: str | None = None,
        entry: str | None = None,
        fix: str | None = None,
        line: int | None = None,
        column: int | None = None,
    ) -> None:
        self.line = line
        self.column = column
        super().__init__(problem, file=file, entry=entry, fix=fix)

    def one_line(self) -> str:
        """``file:line:column: entry: problem; fix`` with the missing parts left out."""
        where = self.file
        if where and self.line is not None:
            where = f"{where}:{self.line}" + (f":{self.column}" if self.column else "")
        parts = [p for p in (where, self.entry) if p]
        head = ": ".join([*parts, self.problem])
        return f"{head}; {self.fix}" if self.fix else head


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
    loader = yaml.SafeLoader(text)
    try:
        root = loader.get_single_node()
        if root is None:
            raise ScenarioError(
                "the file holds no YAML data (only comments or blank lines)",
                file=name,
                fix="start it with 'version: 1' and list uavs:, targets: and threats:",
            )
        _reject_duplicate_keys(name, root)
        data = loader.construct_document(root)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        problem = " ".join(str(p) for p in (exc.context, exc.problem) if p)
        raise LocatedScenarioError(
            f"YAML syntax error: {problem}",
            file=name,
            line=mark.line + 1 if mark else None,
            column=mark.column + 1 if mark else None,
            fix=(
                "keep one scenario per file (remove the '---' line)"
                if "single document" in problem
                else "check the indentation, colons and quotes at that spot"
            ),
        ) from None
    except yaml.YAMLError as exc:
        raise ScenarioError(
            f"YAML error: {' '.join(str(exc).split())}",
            file=name,
            fix="check the file is a YAML scenario",
        ) from None
    finally:
        loader.dispose()
    return YamlDocument(path=name, data=data, root=root)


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
        raise LocatedScenarioError(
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
                        raise LocatedScenarioError(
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
