"""Turning pydantic validation errors into one-line :class:`ScenarioError` messages.

Pydantic reports a location tuple such as ``("uavs", 0, "speed")`` and a terse message.
A user needs the entry as they wrote it (``uavs[0] (id alpha).speed``), the line in the
file, what is wrong in their terms and what to do; :func:`scenario_error` builds that.

Decisions: when a file has several problems the one nearest the top of the file is
reported (a ``version`` problem always first, since a file of another version may be
wrong throughout), with a count of the others; unknown keys and misspelt choices get a
difflib "did you mean".
"""

from __future__ import annotations

import difflib
import types
import typing
from collections.abc import Mapping, Sequence
from typing import Any

from pydantic import BaseModel, ValidationError
from pydantic_core import ErrorDetails

from missionplan.scenario.source import LocatedScenarioError, YamlDocument

__all__ = ["entry_path", "scenario_error", "describe_value"]

_POINT_HINT = {
    "local": "write it as [x, y] (metres east, north of the origin), or set frame: geodetic",
    "geodetic": "write it as {lat: 47.39, lon: 8.54}, or set frame: local",
}
_MISSING_FIX = {
    "version": "add 'version: 1' as the first line",
    "uavs": "list at least one UAV under uavs:, e.g. - {id: u1, start: [0, 0]}",
    "targets": "list at least one target under targets:, e.g. - {id: t1, position: [500, 800]}",
    "id": "give the entry an id, e.g. id: t1",
    "lat": "add lat: (degrees north, -90 to 90)",
    "lon": "add lon: (degrees east, -180 to 180)",
    "min": "give both corners, min: (south-west) and max: (north-east)",
    "max": "give both corners, min: (south-west) and max: (north-east)",
}
_MAPPING_EXAMPLE = {
    "OriginEntry": "origin: {lat: 47.3977, lon: 8.5456, alt: 488}",
    "AreaEntry": "area: {min: <south-west corner>, max: <north-east corner>}",
    "VehicleEntry": "vehicle: {firmware: ardupilot, type: copter, altitude: 60, speed: 12}",
    "UAVEntry": "each UAV as {id: u1, start: <point>, ...}",
    "TargetEntry": "each target as {id: t1, position: <point>, ...}",
    "ThreatEntry": "each threat as {id: d1, position: <point>, radius: .., weight: ..}",
    "PlannerEntry": "planner: {method: two-stage, seed: 0, ...}",
    "MissionEntry": "mission: {end: loiter}",
}
_TYPE_WORDS = {
    "float_type": "a number",
    "int_type": "a whole number",
    "bool_type": "true or false",
    "string_type": "a string",
    "list_type": "a list",
    "dict_type": "a mapping",
    "model_type": "a mapping",
    "model_attributes_type": "a mapping",
    "tuple_type": "a list",
}


def describe_value(value: Any, limit: int = 40) -> str:
    """A short, YAML-ish description of a value, e.g. ``string 'abc'`` or ``list [1, 2, 3]``."""
    kind = {
        bool: "boolean",
        int: "integer",
        float: "number",
        str: "string",
        list: "list",
        dict: "mapping",
        type(None): "null",
    }.get(type(value), type(value).__name__)
    if value is None:
        return "null"
    text = repr(value)
    if len(text) > limit:
        text = text[: limit - 3] + "..."
    return f"{kind} {text}"


def entry_path(loc: Sequence[str | int], data: Any) -> str:
    """Render a location as written in the file: ``targets[3] (id t4).position[0]``.

    List items that are mappings with a string ``id`` are named by it, so the user can
    find the entry without counting.
    """
    out = ""
    node = data
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
            item = node[part] if isinstance(node, list) and 0 <= part < len(node) else None
            if isinstance(item, Mapping) and isinstance(item.get("id"), str):
                out += f" (id {item['id']})"
            node = item
        else:
            out += f".{part}" if out else str(part)
            node = node.get(part) if isinstance(node, Mapping) else None
    return out


def _model_at(model: type[BaseModel], loc: Sequence[str | int]) -> type[BaseModel] | None:
    """The pydantic model class that validates the mapping at ``loc`` (None if not one)."""
    current: Any = model
    for part in loc:
        if isinstance(part, int):
            current = _unwrap(current, want_item=True)
        else:
            if not (isinstance(current, type) and issubclass(current, BaseModel)):
                return None
            field = current.model_fields.get(part)
            if field is None:
                return None
            current = field.annotation
        current = _unwrap(current, want_item=False)
    return current if isinstance(current, type) and issubclass(current, BaseModel) else None


def _unwrap(tp: Any, *, want_item: bool) -> Any:
    """Strip Annotated / Optional, and for a list take its item type."""
    for _ in range(8):
        origin = typing.get_origin(tp)
        if origin is typing.Annotated:
            tp = typing.get_args(tp)[0]
        elif origin in (typing.Union, types.UnionType):
            args = [a for a in typing.get_args(tp) if a is not type(None)]
            tp = args[0] if len(args) == 1 else tp
            if len(args) != 1:
                return tp
        elif want_item and origin in (list, tuple):
            tp = typing.get_args(tp)[0]
            want_item = False
        else:
            return tp
    return tp


def _did_you_mean(word: str, choices: Sequence[str]) -> str | None:
    close = difflib.get_close_matches(word, list(choices), n=1, cutoff=0.6)
    return close[0] if close else None


def _message(err: ErrorDetails, model: type[BaseModel], frame: str) -> tuple[str, str | None]:
    """(problem, fix) for one pydantic error."""
    kind = err["type"]
    loc = err["loc"]
    value = err.get("input")
    ctx = err.get("ctx") or {}
    last = loc[-1] if loc else None

    if kind == "extra_forbidden":
        parent = _model_at(model, loc[:-1])
        allowed = sorted(parent.model_fields) if parent else []
        where = "top-level key" if len(loc) == 1 else "key"
        guess = _did_you_mean(str(last), allowed)
        listing = f"allowed keys: {', '.join(allowed)}" if allowed else "remove it"
        fix = f"did you mean '{guess}'? ({listing})" if guess else listing
        return f"unknown {where} '{last}'", fix
    if kind == "invalid_key":
        return (
            f"key {value!r} is not a name (YAML read it as {describe_value(value).split()[0]})",
            "write keys as names, e.g. speed:",
        )
    if kind == "missing":
        fix = _MISSING_FIX.get(str(last))
        if last in ("start", "position"):
            fix = "add it: " + _POINT_HINT[frame]
        return f"missing required key '{last}'", fix or f"add {last}:"
    if kind == "unsupported_version":
        return f"version {value} is not supported", "this missionplan reads 'version: 1' files"
    if last == "version" and kind.endswith("_type"):
        return f"version must be the number 1, got {describe_value(value)}", "write version: 1"
    if kind == "finite_number":
        return f"is not a finite number (got {value})", "give a finite number (no .nan or .inf)"
    if last in ("lat", "lon") and kind in ("greater_than_equal", "less_than_equal"):
        word, bound = ("latitude", 90) if last == "lat" else ("longitude", 180)
        return (
            f"{word} {value} is out of range",
            f"use a {word} between -{bound} and {bound} degrees",
        )
    bounds = {
        "greater_than": (">", "gt"),
        "greater_than_equal": (">=", "ge"),
        "less_than": ("<", "lt"),
        "less_than_equal": ("<=", "le"),
    }
    if kind in bounds:
        op, key = bounds[kind]
        return f"must be {op} {ctx.get(key)}, got {value}", f"use a value {op} {ctx.get(key)}"
    if kind == "literal_error":
        choices = [
            c.strip().strip("'")
            for c in str(ctx.get("expected", "")).replace(" or ", ", ").split(",")
        ]
        guess = _did_you_mean(str(value), choices) if isinstance(value, str) else None
        listing = "use one of " + ", ".join(choices)
        return (
            f"{describe_value(value)} is not a valid choice",
            f"did you mean '{guess}'? ({listing})" if guess else listing,
        )
    if kind == "string_pattern_mismatch":
        return (
            f"id {value!r} may only use letters, digits, '_' and '-'",
            "rename it, e.g. "
            + repr("".join(c if c.isalnum() or c in "_-" else "_" for c in str(value)) or "t1"),
        )
    if kind == "too_short" and last in ("uavs", "targets"):
        what = "UAVs" if last == "uavs" else "targets"
        return f"the scenario has no {what}", _MISSING_FIX[str(last)]
    if kind in ("too_short", "too_long") and ctx.get("field_type") == "Tuple":
        return (
            f"expected 2 numbers [x, y], got {ctx.get('actual_length')}",
            _POINT_HINT["local"],
        )
    if kind == "string_too_short":
        return "must not be empty", "give it a name, or leave the key out"
    if kind in _TYPE_WORDS:
        want = _TYPE_WORDS[kind]
        cls = str(ctx.get("class_name", ""))
        if kind in ("model_type", "model_attributes_type") and cls == "GeoPoint":
            return (
                f"expected {{lat, lon}} (frame is geodetic), got {describe_value(value)}",
                _POINT_HINT["geodetic"],
            )
        if kind in ("model_type", "model_attributes_type"):
            example = next((v for k, v in _MAPPING_EXAMPLE.items() if cls.startswith(k)), None)
            if example:
                return f"expected a mapping, got {describe_value(value)}", f"write {example}"
        if kind in ("tuple_type", "list_type") and last in ("start", "position", "min", "max"):
            return (
                f"expected [x, y] (frame is local), got {describe_value(value)}",
                _POINT_HINT["local"],
            )
        fix = f"write {want}"
        if kind == "string_type" and last == "id" and value is not None:
            fix = f'write it in quotes, e.g. id: "{value}"'
        elif kind == "float_type" and isinstance(value, str):
            fix = "write the number without quotes"
        return f"expected {want}, got {describe_value(value)}", fix
    return err["msg"], None


def scenario_error(
    exc: ValidationError, doc: YamlDocument, model: type[BaseModel], frame: str
) -> LocatedScenarioError:
    """The one-line error for the most relevant of ``exc``'s problems (see module notes)."""
    errors = list(exc.errors())

    def rank(e: ErrorDetails) -> tuple[int, int, int]:
        line, col = _mark(e, doc) or (10**9, 0)
        return (0 if e["loc"][:1] == ("version",) else 1, line, col)

    errors.sort(key=rank)
    first = errors[0]
    problem, fix = _message(first, model, frame)
    if len(errors) > 1:
        n = len(errors) - 1
        problem += f" (and {n} more problem{'s' if n > 1 else ''})"
    mark = _mark(first, doc)
    loc = first["loc"][:-1] if first["type"] == "invalid_key" else first["loc"]
    return LocatedScenarioError(
        problem,
        file=doc.path,
        entry=entry_path(loc, doc.data) or None,
        fix=fix,
        line=mark[0] if mark else None,
        column=mark[1] if mark else None,
    )


def _mark(err: ErrorDetails, doc: YamlDocument) -> tuple[int, int] | None:
    loc = [p for p in err["loc"] if isinstance(p, str | int)]
    if err["type"] == "extra_forbidden":
        return doc.key_mark(loc)
    if err["type"] == "invalid_key" and loc:
        return doc.key_mark([*loc[:-1], str(loc[-1])])
    return doc.mark(loc)
