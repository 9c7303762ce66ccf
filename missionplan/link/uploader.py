"""Upload a build's missions to every UAV concurrently, then verify by downloading back.

Input is a build OUTDIR: ``summary.json`` (``"uavs": [{"id", "sysid", "firmware"}, ...]``
in order) and per UAV ``<id>.mission.json`` (format ``missionplan.mission`` version 1:
``home``, ``mission``, ``fence``, ``rally`` item lists already laid out for the firmware).

Per UAV (one thread and one ``mavutil`` connection each): wait for the heartbeat and read
the firmware from it; convert the layout if it disagrees with the build (decision: convert,
ArduPilot ⇄ PX4 via :func:`~missionplan.link.layout.convert_layout`, and report it — a
vehicle of another autopilot type keeps the built layout); upload mission, then fence
(always: an empty fence clears the vehicle's old one), then rally if any; verify each by
download (:mod:`missionplan.link.verify`). Refusals that can be transient at boot (DENIED,
ERROR, OPERATION_CANCELLED, timeouts) are retried ``attempts`` times with doubling backoff;
NO_SPACE, UNSUPPORTED*, INVALID* are final.
"""

from __future__ import annotations

import json
import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from functools import partial
from pathlib import Path
from typing import Any

from missionplan.errors import LinkError, ScenarioError
from missionplan.link.gcs import GcsLink, TransferError
from missionplan.link.item_rules import Result
from missionplan.link.layout import convert_layout
from missionplan.link.mission_protocol import Timeouts
from missionplan.link.verify import compare_items, format_mismatches
from missionplan.missions.items import FENCE, MISSION, RALLY, MissionItem

__all__ = [
    "MissionFile",
    "UploadResult",
    "read_outdir",
    "default_links",
    "upload_one",
    "upload_fleet",
    "raise_for_failures",
    "RETRYABLE_RESULTS",
]

RETRYABLE_RESULTS = frozenset(
    {None, int(Result.DENIED), int(Result.ERROR), int(Result.OPERATION_CANCELLED)}
)
_TYPE_NAMES = {MISSION: "mission", FENCE: "fence", RALLY: "rally"}
# (uav id, stage, done, total)
FleetProgressFn = Callable[[str, str, int, int], None]


@dataclass(frozen=True)
class MissionFile:
    """One ``<id>.mission.json``."""

    uav: str
    sysid: int
    firmware: str
    home: tuple[int, int, float]
    mission: tuple[MissionItem, ...]
    fence: tuple[MissionItem, ...]
    rally: tuple[MissionItem, ...]
    path: Path

    def items(self, mission_type: int) -> tuple[MissionItem, ...]:
        return {MISSION: self.mission, FENCE: self.fence, RALLY: self.rally}[mission_type]


@dataclass
class UploadResult:
    """What happened for one UAV (a row of the CLI's final table)."""

    uav: str
    link: str
    sysid: int
    items: int = 0
    seconds: float = 0.0
    verified: bool | None = None
    firmware: str | None = None
    converted: bool = False
    attempts: int = 0
    error: str | None = None
    counts: dict[str, int] = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        return self.error is None


def _load_json(path: Path) -> Any:
    try:
        return json.loads(path.read_text())
    except FileNotFoundError:
        raise ScenarioError(
            "file not found", file=str(path), fix="run `missionplan build … --out DIR` first"
        ) from None
    except json.JSONDecodeError as exc:
        raise ScenarioError(f"invalid JSON: {exc}", file=str(path)) from None


def _items(
    doc: dict[str, Any], key: str, mission_type: int, path: Path
) -> tuple[MissionItem, ...]:
    try:
        items = tuple(MissionItem.from_json(d) for d in doc.get(key) or [])
    except (KeyError, TypeError, ValueError) as exc:
        raise ScenarioError(f"bad item: {exc}", file=str(path), entry=key) from None
    for i, it in enumerate(items):
        if it.seq != i or it.mission_type != mission_type:
            raise ScenarioError(
                f"item {i} has seq {it.seq} / mission_type {it.mission_type}",
                file=str(path),
                entry=f"{key}[{i}]",
                fix=f"seq must be 0..n-1 and mission_type {mission_type}",
            )
    return items


def read_outdir(outdir: str | Path) -> list[MissionFile]:
    """Read ``summary.json`` and every ``<id>.mission.json``, in summary order."""
    out = Path(outdir)
    summary = _load_json(out / "summary.json")
    uavs = summary.get("uavs") if isinstance(summary, dict) else None
    if not isinstance(uavs, list):
        raise ScenarioError('missing "uavs" list', file=str(out / "summary.json"))
    files = []
    for u in uavs:
        path = out / f"{u['id']}.mission.json"
        doc = _load_json(path)
        if doc.get("format") != "missionplan.mission" or doc.get("version") != 1:
            raise ScenarioError("not a missionplan.mission version 1 file", file=str(path))
        h = doc.get("home") or {}
        lat, lon, alt = (float(h.get(k, 0.0)) for k in ("lat", "lon", "alt"))
        files.append(
            MissionFile(
                uav=str(doc.get("uav", u["id"])),
                sysid=int(doc.get("sysid", u.get("sysid", 1))),
                firmware=str(doc.get("firmware", u.get("firmware", "ardupilot"))),
                home=(round(lat * 1e7), round(lon * 1e7), alt),
                mission=_items(doc, "mission", MISSION, path),
                fence=_items(doc, "fence", FENCE, path),
                rally=_items(doc, "rally", RALLY, path),
                path=path,
            )
        )
    return files


def default_links(
    files: Sequence[MissionFile], base_port: int = 14551, host: str = "127.0.0.1"
) -> dict[str, str]:
    """UAV k (summary order, from 0) on ``udpout:host:base_port+k``: the mock's defaults."""
    return {f.uav: f"udpout:{host}:{base_port + k}" for k, f in enumerate(files)}


def _with_retries(fn: Callable[[], Any], attempts: int, backoff: float, counter: list[int]) -> Any:
    delay = backoff
    for k in range(attempts):
        counter[0] += 1
        try:
            return fn()
        except TransferError as exc:
            if exc.result not in RETRYABLE_RESULTS or k == attempts - 1:
                raise
        time.sleep(delay)
        delay *= 2
    raise AssertionError("unreachable")  # pragma: no cover


def upload_one(
    mf: MissionFile,
    conn: str,
    *,
    verify: bool = True,
    heartbeat_timeout: float = 10.0,
    timeouts: Timeouts | None = None,
    attempts: int = 3,
    backoff: float = 0.5,
    signing_key: bytes | None = None,
    progress: FleetProgressFn | None = None,
) -> UploadResult:
    """Upload (and verify) one UAV; never raises for link problems: see ``.error``."""
    res = UploadResult(mf.uav, conn, mf.sysid)
    t0 = time.monotonic()
    counter = [0]

    def prog(name: str) -> Callable[[str, int, int], None] | None:
        if progress is None:
            return None
        return lambda stage, done, total: progress(mf.uav, f"{stage} {name}", done, total)

    try:
        with GcsLink(conn, mf.sysid, signing_key=signing_key, timeouts=timeouts) as link:
            if progress:
                progress(mf.uav, "waiting for heartbeat", 0, 0)
            fw = link.wait_heartbeat(heartbeat_timeout)
            res.firmware = fw
            target = fw if fw in ("ardupilot", "px4") else mf.firmware
            lists = {
                MISSION: convert_layout(mf.mission, mf.firmware, target, mf.home),
                FENCE: mf.fence,
            }
            if mf.rally:
                lists[RALLY] = mf.rally
            res.converted = target != mf.firmware
            for mt, items in lists.items():
                name = _TYPE_NAMES[mt]
                _with_retries(
                    partial(link.upload, items, mt, prog(name)), attempts, backoff, counter
                )
                res.items += len(items)
                res.counts[name] = len(items)
            if verify:
                for mt, items in lists.items():
                    name = _TYPE_NAMES[mt]
                    got = _with_retries(
                        partial(link.download, mt, prog(name)), attempts, backoff, counter
                    )
                    bad = compare_items(items, got, target)
                    if bad:
                        raise LinkError(f"verify failed: {format_mismatches(bad)}")
                res.verified = True
    except LinkError as exc:
        res.error = str(exc)
        if verify and res.verified is None:
            res.verified = False
    finally:
        res.seconds = time.monotonic() - t0
        res.attempts = counter[0]
    return res


def upload_fleet(
    files: Sequence[MissionFile],
    links: dict[str, str],
    *,
    only: Sequence[str] | None = None,
    **kwargs: Any,
) -> list[UploadResult]:
    """Upload every UAV in ``files`` (or ``only`` these ids) concurrently, one thread each.

    ``links`` maps UAV id → connection string; results come back in ``files`` order.
    Keyword arguments go to :func:`upload_one`.
    """
    chosen = [f for f in files if only is None or f.uav in only]
    if only is not None:
        unknown = sorted(set(only) - {f.uav for f in files})
        if unknown:
            raise ScenarioError(
                f"unknown UAV id(s) {', '.join(unknown)}", fix="use ids from summary.json"
            )
    missing = [f.uav for f in chosen if f.uav not in links]
    if missing:
        raise ScenarioError(f"no link for UAV(s) {', '.join(missing)}", fix="add --link UAV=CONN")
    results: list[UploadResult | None] = [None] * len(chosen)

    def work(k: int, mf: MissionFile) -> None:
        results[k] = upload_one(mf, links[mf.uav], **kwargs)

    threads = [
        threading.Thread(target=work, args=(k, f), name=f"upload-{f.uav}")
        for k, f in enumerate(chosen)
    ]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return [r for r in results if r is not None]


def raise_for_failures(results: Sequence[UploadResult]) -> None:
    """Raise one :class:`LinkError` naming every UAV that failed and why."""
    bad = [r for r in results if not r.ok]
    if bad:
        raise LinkError("; ".join(f"{r.uav}: {r.error}" for r in bad))
