"""Tests of missionplan.scenario.load: good files load, bad files give one-line errors."""

from __future__ import annotations

import dataclasses
import math
import warnings
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml
from pyproj import Geod

from missionplan.errors import ScenarioError, ThreatOutsideAreaWarning
from missionplan.scenario.config import Origin, VehicleConfig
from missionplan.scenario.load import RTLIgnoresThreatsWarning, load_scenario
from missionplan.scenario.params import PlannerParams

Writer = Callable[..., Path]
Doc = dict[str, Any]


def _set(path: tuple[Any, ...], value: Any) -> Callable[[Doc, Doc], Doc]:
    """Set ``path`` to ``value`` in the local base document."""

    def mutate(d: Doc, _geo: Doc) -> Doc:
        node = d
        for p in path[:-1]:
            node = node[p]
        node[path[-1]] = value
        return d

    return mutate


def _drop(path: tuple[Any, ...]) -> Callable[[Doc, Doc], Doc]:
    """Delete ``path`` from the local base document."""

    def mutate(d: Doc, _geo: Doc) -> Doc:
        node = d
        for p in path[:-1]:
            node = node[p]
        del node[path[-1]]
        return d

    return mutate


def _text(text: str) -> Callable[[Doc, Doc], str]:
    """Ignore the bases: write ``text`` verbatim."""
    return lambda _d, _g: text


def _geo(mutate: Callable[[Doc, Doc], Doc]) -> Callable[[Doc, Doc], Doc]:
    """Apply ``mutate`` to the geodetic base instead of the local one."""
    return lambda _d, g: mutate(g, g)


_MINIMAL = (
    "version: 1\norigin: {lat: 47, lon: 8}\nuavs: [{id: a, start: [0, 0]}]\n"
    "targets: [{id: t, position: [10, 10]}]\n"
)

BAD_CASES = [
    pytest.param(
        _text("version: 1\nuavs: [\n  {id: a, start: [0, 0]\ntargets: []\n"),
        ["YAML syntax error", ".yaml:4:"],
        None,
        id="yaml-syntax",
    ),
    pytest.param(
        _text("version: 1\nuavs:\n\t- {id: a}\n"),
        ["YAML syntax error", ".yaml:3:1"],
        None,
        id="yaml-tab",
    ),
    pytest.param(
        _text("version: 1\nname: \x07x\n"),
        ["contains the control character U+0007, which YAML does not allow", ".yaml:2:7:"],
        None,
        id="yaml-control-character",
    ),
    pytest.param(
        _text("version: 1\nuavs: []\nname: ab\x00\n"),
        ["contains a NUL byte", ".yaml:3:9:", "delete it"],
        None,
        id="yaml-nul-byte",
    ),
    pytest.param(
        _text("version: 1\nname: !!python/object/apply:os.system [ls]\n"),
        ["YAML error: could not determine a constructor", "remove the '!' tag"],
        None,
        id="yaml-python-tag",
    ),
    pytest.param(
        _text(_MINIMAL + "vehicle: {altitude: 1e6}\n"),
        ["YAML reads 1e6 as text, not a number", "write 1000000 or 1.0e+6", ".yaml:5:"],
        "vehicle.altitude",
        id="exponent-unquoted",
    ),
    pytest.param(
        _text(_MINIMAL + "planner: {theta_r: 1e-9}\n"),
        ["YAML reads 1e-9 as text", "write 1.0e-9"],
        "planner.theta_r",
        id="exponent-unquoted-small",
    ),
    pytest.param(
        _text(_MINIMAL + "vehicle: {altitude: '1e6'}\n"),
        ["got string '1e6'", "without quotes, as 1000000 or 1.0e+6"],
        "vehicle.altitude",
        id="exponent-quoted",
    ),
    pytest.param(
        _set(("targets", 0, "position"), [2000]),
        ["position needs two numbers [x, y] (got 1)", "write it as [x, y]"],
        "targets[0] (id t1).position",
        id="position-1-number",
    ),
    pytest.param(
        _set(("area", "min"), [0]),
        ["min needs two numbers [x, y] (got 1)"],
        "area.min",
        id="area-corner-1-number",
    ),
    pytest.param(
        _set(("area",), {"min": [0, 0]}),
        ["area needs both corners", "(got only min)", "add max: <north-east corner>"],
        "area",
        id="area-without-max",
    ),
    pytest.param(
        _geo(_set(("targets", 0, "position"), {"lat": 36.8})),
        ["position needs both lat and lon (got only lat)", "{lat: 47.39, lon: 8.54}"],
        "targets[0] (id t1).position",
        id="geo-point-without-lon",
    ),
    pytest.param(
        _set(("origin",), {"lon": 8.5}),
        ["origin needs both lat and lon (got only lon)", "write origin: {lat:"],
        "origin",
        id="origin-without-lat",
    ),
    pytest.param(
        _set(("uav",), []),
        ["unknown top-level key 'uav'", "did you mean 'uavs'"],
        "uav",
        id="unknown-top-key",
    ),
    pytest.param(
        _set(("uavs", 0, "spead"), 3),
        ["unknown key 'spead'", "did you mean 'speed'"],
        "uavs[0] (id alpha).spead",
        id="unknown-uav-key",
    ),
    pytest.param(
        _set(("planner", "thta_r"), 1e-9),
        ["did you mean 'theta_r'"],
        "planner.thta_r",
        id="unknown-planner-key",
    ),
    pytest.param(
        _set(("uavs", 1, "speed"), "fast"),
        ["expected a number, got string 'fast'; write a number"],
        "uavs[1] (id bravo).speed",
        id="speed-string",
    ),
    pytest.param(
        _set(("uavs", 1, "speed"), "12"),
        ["expected a number", "without quotes"],
        "uavs[1] (id bravo).speed",
        id="speed-quoted-number",
    ),
    pytest.param(
        _set(("vehicle", "altitude"), True),
        ["expected a number, got boolean True"],
        "vehicle.altitude",
        id="altitude-bool",
    ),
    pytest.param(
        _set(("uavs", 0, "sysid"), 1.5),
        ["expected a whole number"],
        "uavs[0] (id alpha).sysid",
        id="sysid-float",
    ),
    pytest.param(
        _set(("targets", 2, "position"), "here"),
        ["expected [x, y]"],
        "targets[2] (id t3).position",
        id="position-string",
    ),
    pytest.param(
        _set(("targets", 2, "position"), [1, 2, 3]),
        ["position needs two numbers [x, y] (got 3)"],
        "targets[2] (id t3).position",
        id="position-3-numbers",
    ),
    pytest.param(
        _set(("targets", 1, "position"), {"lat": 1, "lon": 2}),
        ["expected [x, y] (frame is local)", "frame: geodetic"],
        "targets[1] (id t2).position",
        id="geo-point-in-local",
    ),
    pytest.param(
        _geo(_set(("targets", 1, "position"), [1, 2])),
        ["expected {lat, lon} (frame is geodetic)"],
        "targets[1] (id t2).position",
        id="local-point-in-geo",
    ),
    pytest.param(
        _set(("targets", 0, "position"), [float("nan"), 5]),
        ["not a finite number (got nan)"],
        "targets[0] (id t1).position[0]",
        id="nan",
    ),
    pytest.param(
        _set(("threats", 0, "radius"), float("inf")),
        ["not a finite number (got inf)"],
        "threats[0] (id sam1).radius",
        id="inf",
    ),
    pytest.param(
        _text(
            "version: 1\norigin: {lat: 1, lon: 2}\nuavs: [{id: a, start: [0, .NaN]}]\n"
            "targets: [{id: t, position: [1, 1]}]\n"
        ),
        ["not a finite number", ".yaml:3:"],
        "uavs[0] (id a).start[1]",
        id="yaml-nan",
    ),
    pytest.param(
        _geo(_set(("targets", 0, "position", "lat"), 123.0)),
        ["latitude 123.0 is out of range", "between -90 and 90"],
        "targets[0] (id t1).position.lat",
        id="lat-range",
    ),
    pytest.param(
        _geo(_set(("uavs", 1, "start", "lon"), -190)),
        ["longitude -190", "out of range", "between -180 and 180"],
        "uavs[1] (id u2).start.lon",
        id="lon-range",
    ),
    pytest.param(_set(("origin", "lat"), 95), ["latitude 95"], "origin.lat", id="origin-lat"),
    pytest.param(
        _set(("targets", 2, "id"), "t1"),
        ["duplicate target id 't1'", "targets[0] (id t1)"],
        "targets[2] (id t1).id",
        id="duplicate-target-id",
    ),
    pytest.param(
        _set(("uavs", 1, "id"), "alpha"),
        ["duplicate UAV id 'alpha'"],
        "uavs[1] (id alpha).id",
        id="duplicate-uav-id",
    ),
    pytest.param(
        _set(("threats", 1, "id"), "sam1"),
        ["duplicate threat id 'sam1'"],
        "threats[1] (id sam1).id",
        id="duplicate-threat-id",
    ),
    pytest.param(
        _set(("targets", 0, "id"), "t 1"),
        ["may only use letters, digits", "'t_1'"],
        "targets[0] (id t 1).id",
        id="id-characters",
    ),
    pytest.param(
        _set(("targets", 0, "id"), 7),
        ["expected a string, got integer 7", 'id: "7"'],
        "targets[0].id",
        id="id-integer",
    ),
    pytest.param(_set(("uavs",), []), ["the scenario has no UAVs"], "uavs", id="no-uavs"),
    pytest.param(_set(("uavs",), None), ["the scenario has no UAVs"], "uavs", id="uavs-null"),
    pytest.param(_drop(("uavs",)), ["missing required key 'uavs'"], "uavs", id="uavs-missing"),
    pytest.param(
        _set(("targets",), []), ["the scenario has no targets"], "targets", id="no-targets"
    ),
    pytest.param(
        _drop(("targets", 1, "position")),
        ["missing required key 'position'"],
        "targets[1] (id t2).position",
        id="position-missing",
    ),
    pytest.param(
        _set(("uavs", 0, "start"), [5000, 4500]),
        [
            "UAV alpha is inside the keep-out circle of threat sam1",
            "threats[0] (id sam1)",
            "500 m from its centre, radius 800 m",
        ],
        "uavs[0] (id alpha).start",
        id="uav-in-keep-out",
    ),
    pytest.param(
        _set(("targets", 1, "position"), [5100, 5100]),
        ["target t2 is inside the keep-out circle of threat sam1", "reduce threat sam1"],
        "targets[1] (id t2).position",
        id="target-in-keep-out",
    ),
    pytest.param(
        _drop(("origin",)),
        ["a local frame needs an origin", "add origin:"],
        "origin",
        id="local-without-origin",
    ),
    pytest.param(
        _set(("targets", 2, "position"), [10500, 3000]),
        ["target t3 lies 500 m outside the area"],
        "targets[2] (id t3).position",
        id="target-outside-area",
    ),
    pytest.param(
        _set(("uavs", 0, "start"), [-30, -40]),
        ["UAV alpha lies 50 m outside"],
        "uavs[0] (id alpha).start",
        id="uav-outside-area",
    ),
    pytest.param(
        _set(("area", "max"), [0, 10000]),
        ["area max must be north-east of min"],
        "area.max",
        id="area-inverted",
    ),
    pytest.param(
        _geo(_set(("area",), {"min": {"lat": 37, "lon": -122}, "max": {"lat": 36, "lon": -121}})),
        ["area max must be north-east of min"],
        "area.max",
        id="geo-area-inverted",
    ),
    pytest.param(
        _drop(("version",)),
        ["missing required key 'version'", "version: 1"],
        "version",
        id="version-missing",
    ),
    pytest.param(_set(("version",), 2), ["version 2 is not supported"], "version", id="version-2"),
    pytest.param(
        _set(("version",), "1"), ["version must be the number 1"], "version", id="version-string"
    ),
    pytest.param(
        _set(("version",), True), ["version must be the number 1"], "version", id="version-bool"
    ),
    pytest.param(
        _set(("frame",), "geodetik"), ["did you mean 'geodetic'"], "frame", id="frame-typo"
    ),
    pytest.param(
        _set(("planner", "method"), "twostage"),
        ["did you mean 'two-stage'"],
        "planner.method",
        id="method-typo",
    ),
    pytest.param(_set(("planner", "m"), 0), ["must be >= 1, got 0"], "planner.m", id="planner-m"),
    pytest.param(
        _set(("planner", "rejection_rate"), 1.5),
        ["must be <= 1.0"],
        "planner.rejection_rate",
        id="planner-rate",
    ),
    pytest.param(_set(("planner", "seed"), -1), ["must be >= 0"], "planner.seed", id="seed"),
    pytest.param(
        _set(("uavs", 1, "sysid"), 1),
        ["sysid 1 is already used by uavs[0] (id alpha)"],
        "uavs[1] (id bravo).sysid",
        id="sysid-duplicate",
    ),
    pytest.param(
        _set(("uavs", 0, "sysid"), 2),
        ["sysid 2 (the default", "already used by uavs[0] (id alpha)"],
        "uavs[1] (id bravo)",
        id="sysid-default-collides",
    ),
    pytest.param(
        _set(("uavs", 0, "sysid"), 256),
        ["must be <= 255"],
        "uavs[0] (id alpha).sysid",
        id="sysid-range",
    ),
    pytest.param(
        _set(("mission", "end"), "home"),
        ["use one of loiter, land, rtl"],
        "mission.end",
        id="mission-end",
    ),
    pytest.param(
        _set(("vehicle", "firmware"), "arducopter"),
        ["did you mean 'ardupilot'"],
        "vehicle.firmware",
        id="firmware-typo",
    ),
    pytest.param(
        _set(("uavs", 0, "speed"), 0), ["must be > 0"], "uavs[0] (id alpha).speed", id="speed-zero"
    ),
    pytest.param(_set(("name",), ""), ["must not be empty"], "name", id="name-empty"),
    pytest.param(
        _geo(_set(("targets", 0, "position"), {"lat": 42.0, "lon": -121.9})),
        ["km from the origin", "within 500 km"],
        "targets[0] (id t1).position",
        id="too-far-from-origin",
    ),
    pytest.param(
        _set((7,), "x"),
        ["key 7 is not a name (YAML read it as integer)"],
        None,
        id="integer-key",
    ),
    pytest.param(
        _set(("origin",), [47, 8]),
        ["expected a mapping, got list [47, 8]", "write origin: {lat:"],
        "origin",
        id="origin-list",
    ),
    pytest.param(
        _set(("uavs", 1), 7),
        ["expected a mapping, got integer 7", "{id: u1, start:"],
        "uavs[1]",
        id="uav-not-mapping",
    ),
    pytest.param(_text(""), ["the file is empty"], None, id="empty-file"),
    pytest.param(_text("# just a comment\n\n"), ["no YAML data"], None, id="comments-only"),
    pytest.param(_text("- version: 1\n"), ["top level must be a mapping"], None, id="top-list"),
    pytest.param(
        _text("version: 1\n---\nversion: 1\n"),
        ["YAML syntax error", "single document", "one scenario per file"],
        None,
        id="two-documents",
    ),
    pytest.param(
        _text("version: 1\nname: a\nname: b\n"),
        ["key 'name' appears twice", "first on line 2", ".yaml:3:1"],
        None,
        id="duplicate-yaml-key",
    ),
]


@pytest.mark.parametrize(("mutate", "needles", "entry"), BAD_CASES)
def test_bad_input_is_one_line_scenario_error(
    base: Doc,
    geo_base: Doc,
    write: Writer,
    mutate: Callable[[Doc, Doc], Any],
    needles: list[str],
    entry: str | None,
) -> None:
    """Each bad input raises ScenarioError: one line, naming the file, the entry and the fix."""
    path = write(mutate(base, geo_base))
    with pytest.raises(ScenarioError) as info:
        load_scenario(path)
    msg = str(info.value)
    assert "\n" not in msg
    assert msg.startswith(str(path))
    for needle in needles:
        assert needle in msg, msg
    assert info.value.entry == entry
    assert info.value.exit_code == 2


@pytest.mark.parametrize(
    "mutate",
    [
        _set(("targets", 0, "position"), []),
        _set(("area",), {}),
        _geo(_set(("targets", 0, "position"), {})),
    ],
    ids=["local-empty", "area-empty", "geo-empty"],
)
def test_incomplete_point_is_one_problem(
    base: Doc, geo_base: Doc, write: Writer, mutate: Callable[[Doc, Doc], Any]
) -> None:
    """An incomplete point or area is one problem in the user's terms, not missing keys."""
    with pytest.raises(ScenarioError) as info:
        load_scenario(write(mutate(base, geo_base)))
    msg = str(info.value)
    assert "needs" in msg and "(got " in msg, msg
    assert "missing required key" not in msg and "more problem" not in msg, msg


def test_not_utf8_is_refused(write: Writer) -> None:
    """A file that is not UTF-8 text is a one-line error naming its line."""
    path = write("x")
    path.write_bytes(b"version: 1\nname: caf\xe9\n")
    with pytest.raises(ScenarioError, match=r"\.yaml:2: is not UTF-8 text"):
        load_scenario(path)


def test_missing_file_is_refused(tmp_path: Path) -> None:
    """A path that does not exist is a one-line 'file not found' error."""
    with pytest.raises(ScenarioError, match="nope.yaml: file not found"):
        load_scenario(tmp_path / "nope.yaml")


def test_directory_is_refused(tmp_path: Path) -> None:
    """A directory is refused with a one-line error."""
    with pytest.raises(ScenarioError, match="is a directory"):
        load_scenario(tmp_path)


def test_unreadable_file_is_refused(
    base: Doc, write: Writer, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A file the process may not read is a one-line 'permission denied' error."""
    from missionplan.scenario import source

    def deny(*_args: Any, **_kw: Any) -> Any:
        raise PermissionError(13, "Permission denied")

    path = write(base)
    monkeypatch.setattr(source, "open", deny, raising=False)
    with pytest.raises(ScenarioError, match=r"\.yaml: cannot be read \(permission denied\)"):
        load_scenario(path)


def test_unknown_key_error_points_at_its_line(write: Writer) -> None:
    """The error for an unknown key carries the key's line and column."""
    text = (
        "version: 1\norigin: {lat: 47, lon: 8}\nuavs:\n  - id: a\n    start: [0, 0]\n"
        "    altitud: 50\ntargets:\n  - {id: t, position: [10, 10]}\n"
    )
    with pytest.raises(ScenarioError) as info:
        load_scenario(write(text))
    assert (info.value.line, info.value.column) == (6, 5)  # type: ignore[attr-defined]
    assert "did you mean 'altitude'" in str(info.value)


def test_several_problems_report_the_first_in_the_file(base: Doc, write: Writer) -> None:
    """With several problems, the one nearest the top is reported and the rest counted."""
    base["threats"][1]["weight"] = -1
    base["uavs"][0]["speed"] = "x"
    with pytest.raises(ScenarioError) as info:
        load_scenario(write(base))
    assert info.value.entry == "uavs[0] (id alpha).speed"
    assert "(and 1 more problem)" in str(info.value)


def test_valid_file_loads_with_defaults(base: Doc, write: Writer) -> None:
    """The base file loads: ids, positions, area, vehicle defaults and sysids as written."""
    sf = load_scenario(write(base, "base.yaml"))
    sc = sf.scenario
    assert [u.id for u in sc.uavs] == ["alpha", "bravo"]
    assert sc.uavs[0].start == (1200.0, 300.0)
    assert [t.service_time for t in sc.targets] == [10.0, 0.0, 0.0]
    assert sc.threats[0].radius == 800.0 and sc.threats[0].weight == 2.0
    assert sc.threats[1].radius == 0.0 and sc.threats[1].weight == 1.0
    assert (sc.area.min_x, sc.area.max_y) == (0.0, 10000.0)  # type: ignore[union-attr]
    assert sf.origin == Origin(47.3977, 8.5456, 488.0)
    assert sf.local_frame.origin == sf.origin
    assert sf.vehicles["alpha"] == VehicleConfig(altitude=80.0, speed=15.0, sysid=1)
    assert sf.vehicles["bravo"] == VehicleConfig(altitude=60.0, speed=12.0, sysid=2)
    assert list(sf.vehicles) == ["alpha", "bravo"]
    assert sf.seed == 3 and sf.params == PlannerParams()
    assert sf.mission.end == "loiter" and sf.frame == "local" and sf.name == "base"


def test_minimal_file_uses_every_default(write: Writer) -> None:
    """A file with only version, origin, a UAV and a target gets the documented defaults."""
    sf = load_scenario(
        write(
            "version: 1\norigin: {lat: 47, lon: 8}\nuavs: [{id: a, start: [0, 0]}]\n"
            "targets: [{id: t, position: [500, 500]}]\nthreats:\n",
            "tiny.yaml",
        )
    )
    assert sf.name == "tiny" and sf.frame == "local" and sf.seed == 0
    assert sf.origin.alt == 0.0 and sf.scenario.threats == ()
    assert sf.vehicles["a"] == VehicleConfig()
    assert sf.mission.end == "loiter" and sf.params == PlannerParams()
    assert sf.scenario.area is not None and sf.scenario.area.contains((500.0, 500.0))


def test_every_planner_parameter_is_settable(base: Doc, write: Writer) -> None:
    """Every PlannerParams field can be set under planner: and arrives unchanged."""
    wanted = PlannerParams(
        method="pe", refine=False, m=4, k=2, phi=2, theta_r=1e-9, theta_d=9000.0,
        theta_t=7000.0, theta_p=20000.0, theta_xi=1.5, theta_e=300.0, max_iterations=50,
        rejection_window=20, rejection_rate=0.5, max_relaxations=3, return_home=True,
    )  # fmt: skip
    base["planner"] = {**dataclasses.asdict(wanted), "seed": 11}
    sf = load_scenario(write(base))
    assert sf.params == wanted and sf.seed == 11


def test_per_uav_settings_override_vehicle_defaults(base: Doc, write: Writer) -> None:
    """A UAV's own firmware/type/acceptance_radius/sysid beat the vehicle: block."""
    base["uavs"][1].update(firmware="px4", type="plane", acceptance_radius=0, sysid=42)
    sf = load_scenario(write(base))
    assert sf.vehicles["bravo"] == VehicleConfig(
        firmware="px4", type="plane", altitude=60.0, speed=12.0, acceptance_radius=0.0, sysid=42
    )
    assert sf.vehicles["alpha"].firmware == "ardupilot"


def test_point_on_keep_out_boundary_is_allowed(base: Doc, write: Writer) -> None:
    """A target exactly on a keep-out circle (not inside) loads."""
    base["targets"][1]["position"] = [5800, 5000]
    assert load_scenario(write(base)).scenario.targets[1].position == (5800.0, 5000.0)


def test_threat_outside_area_loads_with_a_warning(base: Doc, write: Writer) -> None:
    """A threat outside the area is kept, with one warning line naming the entry."""
    base["threats"][1]["position"] = [-2000, 12000]
    with pytest.warns(ThreatOutsideAreaWarning) as record:
        sf = load_scenario(write(base))
    assert sf.scenario.threats[1].position == (-2000.0, 12000.0)
    assert len(record) == 1
    msg = str(record[0].message)
    assert "\n" not in msg
    assert (
        ".yaml:" in msg and "threats[1] (id sam2).position: threat sam2 lies 2828 m outside" in msg
    )
    assert "still counts in the risk" in msg


def test_several_threats_outside_area_are_one_warning(base: Doc, write: Writer) -> None:
    """Several threats outside the area give one line: the first named, the rest counted."""
    base["threats"] += [{"id": f"far{i}", "position": [20000 + i, 5000]} for i in range(7)]
    with pytest.warns(ThreatOutsideAreaWarning) as record:
        load_scenario(write(base))
    assert len(record) == 1
    msg = str(record[0].message)
    assert "threats[2] (id far0).position" in msg and "(6 more threats outside: far1," in msg
    assert "far5, ..." in msg and "far6" not in msg


def test_threats_inside_area_or_without_area_do_not_warn(base: Doc, write: Writer) -> None:
    """Threats inside the area, or anywhere when no area is given, load silently."""
    plain = write(base)
    base["threats"][1]["position"] = [-2000, 12000]
    del base["area"]
    no_area = write(base)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        load_scenario(plain)
        load_scenario(no_area)


def test_rtl_warning_class_lives_in_errors() -> None:
    """RTLIgnoresThreatsWarning is the errors module's class, still importable from load."""
    from missionplan import errors

    assert RTLIgnoresThreatsWarning is errors.RTLIgnoresThreatsWarning
    assert issubclass(RTLIgnoresThreatsWarning, UserWarning)


def test_rtl_without_return_home_warns(base: Doc, write: Writer) -> None:
    """end: rtl without return_home loads but warns that RTL ignores threats."""
    base["mission"] = {"end": "rtl"}
    with pytest.warns(RTLIgnoresThreatsWarning, match="ignores threats"):
        sf = load_scenario(write(base))
    assert sf.mission.end == "rtl"


def test_rtl_with_return_home_does_not_warn(base: Doc, write: Writer) -> None:
    """end: rtl with return_home: true loads silently."""
    base["mission"] = {"end": "rtl"}
    base["planner"]["return_home"] = True
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        load_scenario(write(base))


def test_loading_is_deterministic(base: Doc, write: Writer) -> None:
    """The same file loads to equal scenarios, parameters and vehicles every time."""
    path = write(base)
    a, b = load_scenario(path), load_scenario(path)
    assert a.scenario == b.scenario and a.params == b.params and a.vehicles == b.vehicles


def test_geodetic_positions_match_geodesic_distances(geo_base: Doc, write: Writer) -> None:
    """Local distances between every pair of geodetic points equal pyproj.Geod's to 0.1 %."""
    sf = load_scenario(write(geo_base))
    sc = sf.scenario
    pts = [*(u.start for u in sc.uavs), *(t.position for t in sc.targets),
           *(d.position for d in sc.threats)]  # fmt: skip
    raw = [*(u["start"] for u in geo_base["uavs"]), *(t["position"] for t in geo_base["targets"]),
           *(d["position"] for d in geo_base["threats"])]  # fmt: skip
    geod = Geod(ellps="WGS84")
    for i in range(len(pts)):
        for j in range(i + 1, len(pts)):
            _, _, true = geod.inv(raw[i]["lon"], raw[i]["lat"], raw[j]["lon"], raw[j]["lat"])
            assert math.dist(pts[i], pts[j]) == pytest.approx(true, rel=1e-3)


def test_geodetic_origin_defaults_to_first_uav(geo_base: Doc, write: Writer) -> None:
    """Without origin:, a geodetic file is centred on the first UAV, which lands at (0, 0)."""
    sf = load_scenario(write(geo_base))
    assert sf.origin == Origin(36.80, -121.90, 0.0)
    assert np.allclose(sf.scenario.uavs[0].start, (0.0, 0.0), atol=1e-6)
    x, y = sf.scenario.targets[0].position  # north-east of the first UAV
    assert x > 0 and y > 0


def test_geodetic_positions_round_trip_through_the_frame(geo_base: Doc, write: Writer) -> None:
    """Converting a loaded local position back with local_frame gives the lat/lon written."""
    geo_base["origin"] = {"lat": 36.81, "lon": -121.87, "alt": 12.5}
    sf = load_scenario(write(geo_base))
    lat, lon = sf.local_frame.to_geodetic(*sf.scenario.targets[1].position)
    assert (lat, lon) == pytest.approx((36.78, -121.80), abs=1e-9)
    assert sf.origin.alt == 12.5


def test_geodetic_area_is_the_local_bounding_box(geo_base: Doc, write: Writer) -> None:
    """A lat/lon area becomes the local box holding its corners and its curved edges."""
    geo_base["area"] = {"min": {"lat": 36.70, "lon": -122.0}, "max": {"lat": 36.90, "lon": -121.7}}
    sf = load_scenario(write(geo_base))
    area = sf.scenario.area
    assert area is not None
    lat = np.array([36.70, 36.70, 36.90, 36.90, 36.90])
    lon = np.array([-122.0, -121.7, -122.0, -121.7, -121.85])
    x, y = sf.local_frame.to_local(lat, lon)
    assert np.all(x >= area.min_x - 1e-6) and np.all(x <= area.max_x + 1e-6)
    assert np.all(y >= area.min_y - 1e-6) and np.all(y <= area.max_y + 1e-6)
    assert area.max_y == pytest.approx(float(y.max()), abs=1e-6)  # the top edge's midpoint


def test_geodetic_target_outside_area_is_refused(geo_base: Doc, write: Writer) -> None:
    """A geodetic target outside the geodetic area is refused, naming the target."""
    geo_base["area"] = {"min": {"lat": 36.70, "lon": -122.0}, "max": {"lat": 36.84, "lon": -121.7}}
    with pytest.raises(ScenarioError, match=r"targets\[0\] \(id t1\)\.position: target t1 lies"):
        load_scenario(write(geo_base))


def test_scenario_file_yaml_round_trips_through_safe_dump(base: Doc, write: Writer) -> None:
    """A file written by yaml.safe_dump from the same data loads to the same scenario."""
    text = yaml.safe_dump(base, default_flow_style=True)
    assert load_scenario(write(text)).scenario == load_scenario(write(base)).scenario
