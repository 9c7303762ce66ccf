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
import math
import types
import typing
from collections.abc import Mapping, Sequence
from typing import Any

import yaml
from pydantic import BaseModel, ValidationError
from pydantic_core import ErrorDetails

from missionplan.errors import ScenarioError
from missionplan.scenario.source import YamlDocument

__all__ = ["entry_path", "entry_error", "scenario_error", "describe_value"]

_POINT_HINT = {
    "local": "write it as [x, y] (metres east, north of the origin), or set frame: geodetic",
    "geodetic": "write it as {lat: 47.39, lon: 8.54}, or set frame: local",
}
_POINT_KEYS = ("start", "position", "min", "max")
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


def _value_at(data: Any, loc: Sequence[str | int]) -> Any:
    """The Python value at ``loc`` of the file's data (``None`` where it has none)."""
    node = data
    for part in loc:
        if isinstance(part, int) and isinstance(node, list) and 0 <= part < len(node):
            node = node[part]
        elif isinstance(part, str) and isinstance(node, Mapping):
            node = node.get(part)
        else:
            return None
    return node


def _is_point(loc: Sequence[str | int]) -> bool:
    """Whether ``loc`` is a point entry: a UAV start, a target/threat position, an area corner."""
    if not loc or loc[-1] not in _POINT_KEYS:
        return False
    return loc[0] == "area" if loc[-1] in ("min", "max") else len(loc) == 3


def _merge_incomplete(errors: list[ErrorDetails], data: Any) -> list[ErrorDetails]:
    """Fold "missing" errors inside one point (or the area) into one error on that point.

    Pydantic reports ``position: [2000]`` as "missing item 1" of the tuple, ``{lat: 1}`` as
    "missing key lon" and an area without ``max:`` as a missing key; the user wrote one
    incomplete point, so it becomes one error (type ``point_length``, ``geo_incomplete``
    or ``area_incomplete``) located at the point, reported once.
    """
    out: list[ErrorDetails] = []
    seen: set[tuple[str, tuple[str | int, ...]]] = set()
    for e in errors:
        loc, parent = tuple(e["loc"]), tuple(e["loc"][:-1])
        kind = None
        if e["type"] == "missing" and loc:
            if isinstance(loc[-1], int) and _is_point(parent):
                kind = "point_length"
            elif loc[-1] in ("lat", "lon") and (_is_point(parent) or parent == ("origin",)):
                kind = "geo_incomplete"
            elif parent == ("area",) and loc[-1] in ("min", "max"):
                kind = "area_incomplete"
        if kind is None:
            out.append(e)
            continue
        if (kind, parent) in seen:
            continue
        seen.add((kind, parent))
        merged: dict[str, Any] = {
            "type": kind,
            "loc": parent,
            "msg": e["msg"],
            "input": _value_at(data, parent),
        }
        out.append(merged)  # type: ignore[arg-type]
    return out


def _number_hint(text: str) -> str | None:
    """How to write ``text`` so that YAML 1.1 (PyYAML) reads a number, or ``None``.

    YAML 1.1 reads a float only with a '.' and, for an exponent, a sign: ``1e6`` and
    ``1.0e6`` are strings, ``1.0e+6`` and ``1000000`` are numbers.
    """
    if text.strip().lower().lstrip("+-") in ("nan", "inf", "infinity"):
        return None
    try:
        v = float(text)
    except ValueError:
        return None
    if not math.isfinite(v):
        return None
    mant, exp = f"{v:.15e}".split("e")
    mant = mant.rstrip("0")
    sci = f"{mant}0" if mant.endswith(".") else mant
    sci = f"{sci}e{int(exp):+d}"
    if v.is_integer() and abs(v) < 1e16:
        return f"{int(v)} or {sci}"
    plain = repr(v)
    return sci if "e" in plain else f"{plain} or {sci}"


def _plain_scalar(doc: YamlDocument | None, loc: Sequence[str | int]) -> bool:
    """Whether the entry at ``loc`` was written as a plain (unquoted) YAML scalar."""
    node = doc.node(loc) if doc is not None else None
    return isinstance(node, yaml.ScalarNode) and node.style is None


def _message(
    err: ErrorDetails, model: type[BaseModel], frame: str, doc: YamlDocument | None = None
) -> tuple[str, str | None]:
    """(problem, fix) for one pydantic error (or one merged by :func:`_merge_incomplete`)."""
    kind = err["type"]
    loc = err["loc"]
    value = err.get("input")
    ctx = err.get("ctx") or {}
    last = loc[-1] if loc else None

    if kind == "point_length":
        n = len(value) if isinstance(value, list | tuple) else 0
        return f"{str(last)} needs two numbers [x, y] (got {n})", _POINT_HINT["local"]
    if kind == "geo_incomplete":
        have = [k for k in ("lat", "lon") if isinstance(value, Mapping) and k in value]
        got = f"got only {have[0]}" if have else "got neither"
        what = "origin" if loc == ("origin",) else str(last)
        fix = f"write {_MAPPING_EXAMPLE['OriginEntry']}" if what == "origin" else None
        return f"{what} needs both lat and lon ({got})", fix or _POINT_HINT["geodetic"]
    if kind == "area_incomplete":
        have = [k for k in ("min", "max") if isinstance(value, Mapping) and k in value]
        got = f"got only {have[0]}" if have else "got neither"
        missing = [k for k in ("min", "max") if k not in have]
        corner = {"min": "min: <south-west corner>", "max": "max: <north-east corner>"}
        return (
            f"area needs both corners, min (south-west) and max (north-east) ({got})",
            "add " + " and ".join(corner[k] for k in missing),
        )
    if kind in ("float_type", "int_type") and isinstance(value, str) and _plain_scalar(doc, loc):
        hint = _number_hint(value)
        if hint is not None and (kind == "float_type" or " or " in hint):
            shown = hint if kind == "float_type" else hint.split(" or ")[0]
            return f"YAML reads {value} as text, not a number", f"write {shown}"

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
        word = str(last)
        return (
            f"{word} needs two numbers [x, y] (got {ctx.get('actual_length')})",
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
        elif kind == "float_type" and isinstance(value, str) and _plain_scalar(doc, loc):
            fix = "write a number"
        elif kind == "float_type" and isinstance(value, str):
            hint = _number_hint(value) if "e" in value.lower() else None
            fix = "write the number without quotes" + (f", as {hint}" if hint else "")
        return f"expected {want}, got {describe_value(value)}", fix
    return err["msg"], None


def scenario_error(
    exc: ValidationError, doc: YamlDocument, model: type[BaseModel], frame: str
) -> ScenarioError:
    """The one-line error for the most relevant of ``exc``'s problems (see module notes)."""
    errors = _merge_incomplete(list(exc.errors()), doc.data)

    def rank(e: ErrorDetails) -> tuple[int, int, int]:
        line, col = _mark(e, doc) or (10**9, 0)
        return (0 if e["loc"][:1] == ("version",) else 1, line, col)

    errors.sort(key=rank)
    first = errors[0]
    problem, fix = _message(first, model, frame, doc)
    if len(errors) > 1:
        n = len(errors) - 1
        problem += f" (and {n} more problem{'s' if n > 1 else ''})"
    loc = first["loc"][:-1] if first["type"] == "invalid_key" else first["loc"]
    return entry_error(doc, loc, problem, fix, _mark(first, doc))


def entry_error(
    doc: YamlDocument,
    loc: Sequence[str | int],
    problem: str,
    fix: str | None,
    mark: tuple[int, int] | None,
) -> ScenarioError:
    """The one-line error for the entry at ``loc`` of ``doc``, at ``mark`` (line, column).

    Shared by the schema errors here and the cross-entry checks
    (:func:`missionplan.scenario.checks.located_error`); ``mark`` is passed in because a
    schema error on a key points at the key, not at its value.
    """
    return ScenarioError(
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
