"""Fixtures for the scenario tests: a valid base document and a writer for variants."""

from __future__ import annotations

import copy
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
import yaml

BASE: dict[str, Any] = {
    "version": 1,
    "name": "base",
    "frame": "local",
    "origin": {"lat": 47.3977, "lon": 8.5456, "alt": 488},
    "area": {"min": [0, 0], "max": [10000, 10000]},
    "vehicle": {"firmware": "ardupilot", "type": "copter", "altitude": 60, "speed": 12},
    "uavs": [
        {"id": "alpha", "start": [1200, 300], "altitude": 80, "speed": 15},
        {"id": "bravo", "start": [8000, 500]},
    ],
    "targets": [
        {"id": "t1", "position": [5200, 8100], "loiter": 10},
        {"id": "t2", "position": [2000, 6000]},
        {"id": "t3", "position": [7000, 3000]},
    ],
    "threats": [
        {"id": "sam1", "position": [5000, 5000], "radius": 800, "weight": 2.0},
        {"id": "sam2", "position": [3000, 2000]},
    ],
    "planner": {"method": "two-stage", "seed": 3},
    "mission": {"end": "loiter"},
}

GEO_BASE: dict[str, Any] = {
    "version": 1,
    "frame": "geodetic",
    "vehicle": {"firmware": "px4"},
    "uavs": [
        {"id": "u1", "start": {"lat": 36.80, "lon": -121.90}},
        {"id": "u2", "start": {"lat": 36.82, "lon": -121.85}},
    ],
    "targets": [
        {"id": "t1", "position": {"lat": 36.85, "lon": -121.88}},
        {"id": "t2", "position": {"lat": 36.78, "lon": -121.80}},
    ],
    "threats": [{"id": "d1", "position": {"lat": 36.83, "lon": -121.95}, "radius": 300}],
}


@pytest.fixture
def base() -> dict[str, Any]:
    """A deep copy of the valid local base document, free to mutate."""
    return copy.deepcopy(BASE)


@pytest.fixture
def geo_base() -> dict[str, Any]:
    """A deep copy of the valid geodetic base document, free to mutate."""
    return copy.deepcopy(GEO_BASE)


@pytest.fixture
def write(tmp_path: Path) -> Callable[[Any], Path]:
    """Write a document (dict → YAML, str → verbatim) to a fresh file and return its path."""
    counter = iter(range(10**6))

    def _write(doc: Any, name: str | None = None) -> Path:
        path = tmp_path / (name or f"scenario{next(counter)}.yaml")
        text = doc if isinstance(doc, str) else yaml.safe_dump(doc, sort_keys=False)
        path.write_text(text, encoding="utf-8")
        return path

    return _write
