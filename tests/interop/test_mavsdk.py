"""Interop with MAVSDK 4.x (native binding, sync API) over real UDP on 127.0.0.1.

MAVSDK is an independent MAVLink implementation (C++), so these tests check our files and our
mock autopilot against a second reader/writer rather than against our own code:

1. MAVSDK's QGC ``.plan`` importer accepts every built ``<id>.plan`` and yields the items of
   ``<id>.mission.json`` (mission and fence);
2. its Mission Planner importer accepts every built ``<id>.waypoints`` with the same items;
3. MAVSDK as a GCS uploads the imported items into our mock (which then holds
   ``<id>.mission.json``), and downloads from our mock what ``missionplan upload`` put there.

Builds are real ``missionplan build`` runs of ``examples/valley.yaml`` and
``examples/coast.yaml`` for ``--firmware ardupilot`` and ``px4``.

Decisions (where the fact sheet, /work/shared/reference/mavlink-mission-formats.md, §1.9, §2
and gotcha 16, says MAVSDK's output depends on what is connected):

* MAVSDK is connected to a mock of the build's firmware before importing, because its QGC
  importer inserts a home item at seq 0 (frame 5 GLOBAL_INT, from ``plannedHomePosition``)
  only when the system reports ArduPilot; that home is compared with the mission.json home
  item (seq 0 of an ArduPilot layout), frame 5 taken as 0.
* The WPL importer treats line 0 (our home line) as an ordinary item, and on ArduPilot also
  prepends a copy of it as home. So the imported list minus its first item is compared: on
  ArduPilot that is the mission.json list itself; on PX4 (no home in the layout) it is the
  home line followed by the mission.json list shifted by one seq.
* Our WPL writes NaN as 0 (gotcha 10), so for ``.waypoints`` an expected NaN matches 0; for
  ``.plan`` (``null``) NaN must come back as NaN.
* ``current`` is not compared (MAVSDK sets it on its first item; our layout on seq 0); the
  imports are only required to mark exactly one item current, as MAVSDK's upload demands.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import pytest
from click.testing import CliRunner

mavsdk = pytest.importorskip("mavsdk")

from mavsdk.plugins.mission_raw import (  # noqa: E402
    MissionRaw,
    MissionRawError,
    MissionRawResult,
)

from missionplan.cli.main import cli  # noqa: E402
from missionplan.link.item_rules import INT_FRAME_TO_PLAIN  # noqa: E402
from missionplan.link.uploader import MissionFile, read_outdir  # noqa: E402
from missionplan.link.verify import compare_items, format_mismatches  # noqa: E402
from missionplan.missions.items import MissionItem  # noqa: E402

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
CASES = [(ex, fw) for ex in ("valley", "coast") for fw in ("ardupilot", "px4")]
AUTOPILOT = {"ardupilot": mavsdk.Autopilot.ARDUPILOT, "px4": mavsdk.Autopilot.PX4}
_PARAMS = ("param1", "param2", "param3", "param4")


# ------------------------------------------------------------------------------- helpers
def _quiet_log(level: Any, message: str, file: str | None, line: int) -> bool:
    """MAVSDK log callback: swallow DEBUG/INFO, keep warnings and errors (False = print)."""
    return level < mavsdk.LogLevel.WARN


@contextmanager
def mavsdk_gcs(link: str) -> Iterator[Any]:
    """A MAVSDK ground station on ``udpout`` to a mock's port; yields its System."""
    port = int(link.rsplit(":", 1)[1])
    m = mavsdk.Mavsdk(
        mavsdk.Configuration.create_with_component_type(mavsdk.ComponentType.GROUND_STATION)
    )
    try:
        m.add_any_connection(f"udpout://127.0.0.1:{port}")
        system = m.first_autopilot(5.0)
        assert system is not None, f"MAVSDK saw no autopilot on {link}"
        yield system
    finally:
        m.destroy()


def to_ours(it: Any) -> MissionItem:
    """A MAVSDK ``MissionItem`` as missionplan's :class:`MissionItem` (both are MISSION_ITEM_INT)."""
    return MissionItem(
        seq=it.seq,
        frame=it.frame,
        command=it.command,
        current=it.current,
        autocontinue=it.autocontinue,
        param1=it.param1,
        param2=it.param2,
        param3=it.param3,
        param4=it.param4,
        x=it.x,
        y=it.y,
        z=it.z,
        mission_type=it.mission_type,
    )


def _same_float(exp: float, act: float, nan_as_zero: bool) -> bool:
    if math.isnan(exp):
        return math.isnan(act) or (nan_as_zero and act == 0.0)
    if math.isnan(act):
        return False
    return abs(exp - act) <= 1e-6 * max(1.0, abs(exp))


def item_diffs(
    expected: Sequence[MissionItem],
    actual: Sequence[MissionItem],
    *,
    nan_as_zero: bool = False,
    seq_offset: int = 0,
) -> list[str]:
    """Differences of an import from mission.json items: seq (+offset), command, frame
    (``_INT`` frames as their plain twins), autocontinue, mission_type, params, x/y ±1 degE7, z."""
    if len(expected) != len(actual):
        return [f"count: expected {len(expected)}, got {len(actual)}"]
    out: list[str] = []
    for e, a in zip(expected, actual, strict=True):
        where = f"item {e.seq} ({e.command})"
        if a.seq != e.seq + seq_offset:
            out.append(f"{where} seq: {a.seq}")
        for name in ("command", "autocontinue", "mission_type"):
            if getattr(e, name) != getattr(a, name):
                out.append(f"{where} {name}: {getattr(e, name)} != {getattr(a, name)}")
        if INT_FRAME_TO_PLAIN.get(e.frame, e.frame) != INT_FRAME_TO_PLAIN.get(a.frame, a.frame):
            out.append(f"{where} frame: {e.frame} != {a.frame}")
        for name in (*_PARAMS, "z"):
            if not _same_float(getattr(e, name), getattr(a, name), nan_as_zero):
                out.append(f"{where} {name}: {getattr(e, name)} != {getattr(a, name)}")
        for name in ("x", "y"):
            if abs(getattr(e, name) - getattr(a, name)) > 1:
                out.append(f"{where} {name}: {getattr(e, name)} != {getattr(a, name)}")
    return out


def one_current(items: Sequence[Any]) -> bool:
    """Exactly one item flagged current (MAVSDK's upload rejects anything else)."""
    return sum(1 for it in items if it.current == 1) == 1


# ------------------------------------------------------------------------------ fixtures
@pytest.fixture(scope="module", autouse=True)
def _mavsdk_log() -> Iterator[None]:
    """Keep MAVSDK's debug chatter out of the test output for this module."""
    mavsdk.log_subscribe(_quiet_log)
    yield
    mavsdk.log_unsubscribe()


@pytest.fixture(scope="module")
def builds(tmp_path_factory: pytest.TempPathFactory) -> dict[tuple[str, str], Path]:
    """``missionplan build`` of both examples for both firmwares: (example, firmware) → OUTDIR."""
    root = tmp_path_factory.mktemp("mavsdk")
    out: dict[tuple[str, str], Path] = {}
    for ex, fw in CASES:
        d = root / f"{ex}-{fw}"
        r = CliRunner().invoke(
            cli, ["build", str(EXAMPLES / f"{ex}.yaml"), "--out", str(d), "--firmware", fw, "-q"]
        )
        assert r.exit_code == 0, r.output
        out[(ex, fw)] = d
    return out


def _files(builds: dict[tuple[str, str], Path], ex: str, fw: str) -> list[MissionFile]:
    files = read_outdir(builds[(ex, fw)])
    assert files and all(f.firmware == fw and len(f.mission) > 3 for f in files)
    return files


# --------------------------------------------------------------------------------- tests
@pytest.mark.parametrize(("ex", "fw"), CASES)
def test_qgc_plan_import_matches_mission_json(builds, mock_fleet, ex, fw):
    """MAVSDK's QGC importer accepts every built .plan and yields mission.json's mission and fence."""
    fleet = mock_fleet(1, firmware=fw)
    with mavsdk_gcs(fleet.links[0]) as system:
        assert system.autopilot_type() == AUTOPILOT[fw]
        raw = MissionRaw(system)
        for mf in _files(builds, ex, fw):
            data = raw.import_qgroundcontrol_mission(str(mf.path.with_name(f"{mf.uav}.plan")))
            mission = [to_ours(it) for it in data.mission_items]
            fence = [to_ours(it) for it in data.geofence_items]
            assert item_diffs(mf.mission, mission) == [], mf.uav
            assert item_diffs(mf.fence, fence) == [], mf.uav
            assert [to_ours(it) for it in data.rally_items] == [] == list(mf.rally)
            assert one_current(data.mission_items), mf.uav
            if fw == "ardupilot":  # MAVSDK's home from plannedHomePosition, frame GLOBAL_INT
                assert (mission[0].command, mission[0].frame) == (16, 5)


@pytest.mark.parametrize(("ex", "fw"), CASES)
def test_mission_planner_import_matches_mission_json(builds, mock_fleet, ex, fw):
    """MAVSDK's Mission Planner importer accepts every built .waypoints and yields mission.json's items."""
    fleet = mock_fleet(1, firmware=fw)
    with mavsdk_gcs(fleet.links[0]) as system:
        raw = MissionRaw(system)
        for mf in _files(builds, ex, fw):
            data = raw.import_mission_planner_mission(
                str(mf.path.with_name(f"{mf.uav}.waypoints"))
            )
            items = [to_ours(it) for it in data.mission_items]
            assert one_current(data.mission_items), mf.uav
            assert data.geofence_items == [] and data.rally_items == []
            if fw == "ardupilot":  # [0] MAVSDK's home copy, then line 0 (home) onwards
                assert item_diffs(mf.mission, items[1:], nan_as_zero=True, seq_offset=1) == []
                assert item_diffs(mf.mission[:1], items[:1], nan_as_zero=True) == []
            else:  # line 0 (home) as seq 0, then the mission from seq 1
                home, (lat, lon, alt) = items[0], mf.home
                assert (home.seq, home.command, home.frame) == (0, 16, 0), mf.uav
                assert abs(home.x - lat) <= 1 and abs(home.y - lon) <= 1, mf.uav
                assert home.z == pytest.approx(alt), mf.uav
                assert item_diffs(mf.mission, items[1:], nan_as_zero=True, seq_offset=1) == []


@pytest.mark.parametrize(("ex", "fw"), CASES)
def test_mavsdk_upload_of_imported_plan_lands_in_mock(builds, mock_fleet, ex, fw):
    """MAVSDK uploads each imported .plan (mission and fence) into our mock, which then holds mission.json."""
    fleet = mock_fleet(1, firmware=fw)
    veh = fleet.vehicle(1)
    with mavsdk_gcs(fleet.links[0]) as system:
        raw = MissionRaw(system)
        for mf in _files(builds, ex, fw):
            data = raw.import_qgroundcontrol_mission(str(mf.path.with_name(f"{mf.uav}.plan")))
            raw.upload_mission(data.mission_items)
            bad = compare_items(mf.mission, veh.mission, fw)
            assert bad == [], f"{mf.uav}: {format_mismatches(bad)}"
            raw.upload_geofence(data.geofence_items)
            bad = compare_items(mf.fence, veh.fence, fw)
            assert bad == [], f"{mf.uav}: {format_mismatches(bad)}"


@pytest.mark.parametrize(("ex", "fw"), CASES)
def test_mavsdk_download_returns_missionplan_upload(builds, mock_fleet, ex, fw):
    """After `missionplan upload` into a mock fleet, MAVSDK downloads each UAV's mission.json back."""
    files = _files(builds, ex, fw)
    fleet = mock_fleet(len(files), firmware=fw)
    by_sysid = {v.sysid: link for v, link in zip(fleet.vehicles, fleet.links, strict=True)}
    args = ["upload", str(builds[(ex, fw)]), "-q"]
    for mf in files:
        args += ["--link", f"{mf.uav}={by_sysid[mf.sysid]}"]
    r = CliRunner().invoke(cli, args)
    assert r.exit_code == 0, r.output
    for mf in files:
        with mavsdk_gcs(by_sysid[mf.sysid]) as system:
            assert system.get_system_id() == mf.sysid
            raw = MissionRaw(system)
            mission = [to_ours(it) for it in raw.download_mission()]
            bad = compare_items(mf.mission, mission, fw)
            assert bad == [], f"{mf.uav}: {format_mismatches(bad)}"
            fence = [to_ours(it) for it in raw.download_geofence()]
            bad = compare_items(mf.fence, fence, fw)
            assert bad == [], f"{mf.uav}: {format_mismatches(bad)}"


@pytest.mark.parametrize(
    ("suffix", "spoil", "result"),
    [
        (".plan", lambda t: t.replace('"version": 1\n}', '"version": 1.0\n}'), "QGC_PLAN"),
        (".waypoints", lambda t: t.replace("\n", "\r\n"), "MISSION_PLANNER_PLAN"),
    ],
    ids=["plan-float-version", "waypoints-crlf"],
)
def test_importers_are_strict_enough_to_mean_something(
    builds, mock_fleet, tmp_path, suffix, spoil, result
):
    """A built file spoiled the way the fact sheet says MAVSDK rejects (gotchas 2, 11) fails to import."""
    mf = _files(builds, "coast", "px4")[0]
    text = mf.path.with_name(mf.uav + suffix).read_text()
    spoiled = spoil(text)
    assert spoiled != text
    bad = tmp_path / f"bad{suffix}"
    bad.write_text(spoiled, newline="")
    fleet = mock_fleet(1, firmware="px4")
    with mavsdk_gcs(fleet.links[0]) as system:
        raw = MissionRaw(system)
        importer = {
            ".plan": raw.import_qgroundcontrol_mission,
            ".waypoints": raw.import_mission_planner_mission,
        }[suffix]
        with pytest.raises(MissionRawError) as exc:
            importer(str(bad))
    assert exc.value.result == MissionRawResult[f"FAILED_TO_PARSE_{result}"]
