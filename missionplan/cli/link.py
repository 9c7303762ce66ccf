"""``missionplan mock``, ``upload`` and ``download``: the MAVLink link commands.

Thin wrappers over :mod:`missionplan.link`. Decisions:

- ``mock --port 0`` picks free ports and prints them; the startup line goes to stderr, and
  so does a summary at exit: uploads accepted and, with ``--signing-key`` (or when any
  happened), the packets rejected as unsigned or wrongly signed, per sysid.
- ``--link`` values are checked before any connection opens
  (:func:`missionplan.link.conn.parse_conn`): a malformed CONN is a usage error (exit 2)
  listing the valid forms, not pymavlink's ``int()`` text.
- ``upload --only`` takes comma-separated ids (repeatable); ``--timeout`` is the heartbeat
  wait per UAV; ``--retries`` the protocol retries (spec default 5), whole transfers are
  retried 3 times with backoff on transient refusals.
- The live progress shows one line per UAV on a terminal (stderr), nothing when piped or
  ``--quiet``; the final table always goes to stdout (unless ``--quiet``), then failures
  exit 1 with one ``Error:`` line naming every failed UAV and why.
"""

from __future__ import annotations

import signal
import sys
import threading
import time
from typing import Any

import click

from missionplan.cli.progress import progress_enabled
from missionplan.errors import ScenarioError

__all__ = ["register", "mock", "upload", "download"]

_TYPES = {"mission": 0, "fence": 1, "rally": 2}

_SIGNING_KEY = click.option("--signing-key", help="MAVLink 2 signing key, 64 hex digits.")
"""``--signing-key``, the same option on mock, upload and download (see :func:`_key`)."""


def _key(hex_key: str | None) -> bytes | None:
    from missionplan.link.codec import parse_signing_key

    try:
        return parse_signing_key(hex_key)
    except ValueError as exc:
        raise click.BadParameter(str(exc), param_hint="--signing-key") from None


@click.command()
@click.option("--vehicles", "-n", default=1, show_default=True, type=click.IntRange(1, 250))
@click.option(
    "--port",
    default=14551,
    show_default=True,
    type=click.IntRange(0, 65535),
    help="Vehicle i listens on PORT+i-1 (0: free ports).",
)
@click.option("--host", default="127.0.0.1", show_default=True)
@click.option(
    "--firmware", type=click.Choice(["ardupilot", "px4"]), default="ardupilot", show_default=True
)
@click.option(
    "--loss", default=0.0, type=click.FloatRange(0, 1), help="Datagram loss, each direction."
)
@click.option(
    "--duplicate", default=0.0, type=click.FloatRange(0, 1), help="Duplication, each direction."
)
@click.option(
    "--reorder", default=0.0, type=click.FloatRange(0, 1), help="Reordering, each direction."
)
@click.option(
    "--delay", default=0.0, type=click.FloatRange(0), help="Added latency (ms), each direction."
)
@click.option("--seed", default=0, show_default=True, type=int)
@click.option("--max-items", default=65535, show_default=True, type=click.IntRange(1, 65535))
@click.option(
    "--save", "save_dir", type=click.Path(file_okay=False), help="Write accepted lists here."
)
@_SIGNING_KEY
@click.option(
    "--duration",
    type=click.FloatRange(0),
    help="Stop after S seconds (default: run until signalled).",
)
@click.option("--log", "log_path", type=click.Path(dir_okay=False), help="JSON-lines event log.")
@click.option(
    "--retry-ms",
    default=250.0,
    show_default=True,
    type=click.FloatRange(1),
    help="Vehicle re-request interval during uploads (20 retries, then cancel).",
)
def mock(
    vehicles: int,
    port: int,
    host: str,
    firmware: str,
    loss: float,
    duplicate: float,
    reorder: float,
    delay: float,
    seed: int,
    max_items: int,
    save_dir: str | None,
    signing_key: str | None,
    duration: float | None,
    log_path: str | None,
    retry_ms: float,
) -> None:
    """Run mock autopilots that accept mission uploads over UDP (until Ctrl-C/SIGTERM)."""
    from missionplan.link.faults import FaultConfig
    from missionplan.link.mission_protocol import Timeouts
    from missionplan.link.mock_vehicle import MockFleet

    faults = FaultConfig(loss=loss, duplicate=duplicate, reorder=reorder, delay=delay / 1000.0)
    try:
        fleet = MockFleet(
            vehicles,
            base_port=port,
            host=host,
            firmware=firmware,
            faults_in=faults,
            faults_out=faults,
            seed=seed,
            max_items=max_items,
            save_dir=save_dir,
            signing_key=_key(signing_key),
            log_path=log_path,
            timeouts=Timeouts(ack=1.5, item=retry_ms / 1000.0, retries=20),
        )
    except OSError as exc:
        raise click.ClickException(f"cannot bind {host}:{port}: {exc.strerror or exc}") from None

    def _term(_sig: int, _frame: Any) -> None:
        fleet.request_stop()

    # Installed before the ready line, so a supervisor may SIGTERM as soon as it reads it.
    old = (
        signal.signal(signal.SIGTERM, _term)
        if threading.current_thread() is threading.main_thread()
        else None
    )
    ports = ", ".join(str(p) for p in fleet.ports)
    click.echo(
        f"mock: {vehicles} {firmware} vehicle(s), sysid 1..{vehicles}, on {host} ports {ports}",
        err=True,
    )
    try:
        fleet.run(duration)
    except KeyboardInterrupt:
        pass
    finally:
        if old is not None:
            signal.signal(signal.SIGTERM, old)
        fleet.close()
        click.echo(_stop_line(fleet), err=True)


def _stop_line(fleet: Any) -> str:
    """The mock's exit summary: accepted uploads and packets rejected for their signature."""
    stats = [v.stats for v in fleet.vehicles]
    accepted = sum(s["uploads_accepted"] for s in stats)
    line = f"mock: stopped; {accepted} upload(s) accepted"
    rejected = {
        v.sysid: s["unsigned_rejected"] for v, s in zip(fleet.vehicles, stats, strict=True)
    }
    total = sum(rejected.values())
    if fleet.signing or total:
        per = ", ".join(f"sysid {k}: {n}" for k, n in rejected.items() if n)
        line += f"; {total} packet(s) rejected as unsigned or wrongly signed"
        line += f" ({per}): check the GCS's --signing-key" if total else ""
    return line


class _Live:
    """One progress line per UAV, redrawn in place at up to 10 Hz (terminal only)."""

    def __init__(self, uavs: list[str], enabled: bool) -> None:
        self.enabled = enabled
        self.lines = {u: "waiting" for u in uavs}
        self._lock = threading.Lock()
        self._drawn = False
        self._last = 0.0

    def update(self, uav: str, stage: str, done: int, total: int) -> None:
        if not self.enabled:
            return
        with self._lock:
            self.lines[uav] = f"{stage} {done}/{total}" if total else stage
            now = time.monotonic()
            if now - self._last >= 0.1:
                self._last = now
                self._draw()

    def _draw(self) -> None:
        out = sys.stderr
        if self._drawn:
            out.write(f"\x1b[{len(self.lines)}A")
        w = max(len(u) for u in self.lines)
        for u, text in self.lines.items():
            out.write(f"\r\x1b[2K  {u:<{w}}  {text}\n")
        out.flush()
        self._drawn = True

    def done(self, results: list[Any]) -> None:
        if not self.enabled:
            return
        with self._lock:
            for r in results:
                self.lines[r.uav] = "done" if r.ok else "FAILED"
            self._draw()


def _conn(value: str, hint: str = "--link") -> str:
    """A checked CONN string, or a usage error (exit 2) listing the valid forms."""
    from missionplan.link.conn import parse_conn

    try:
        return parse_conn(value).text
    except ValueError as exc:
        raise click.BadParameter(str(exc), param_hint=hint) from None


def _parse_links(values: tuple[str, ...]) -> dict[str, str]:
    out = {}
    for v in values:
        uav, sep, conn = v.partition("=")
        if not sep or not uav or not conn:
            raise click.BadParameter(f"{v!r} is not UAV=CONN", param_hint="--link")
        out[uav] = _conn(conn)
    return out


@click.command()
@click.argument("outdir", type=click.Path(exists=True, file_okay=False))
@click.option(
    "--link",
    "links",
    multiple=True,
    metavar="UAV=CONN",
    help="Connection for a UAV: udpout:HOST:PORT, udpin:HOST:PORT, tcp:HOST:PORT or a "
    "serial device[,BAUD], e.g. alpha=udpout:127.0.0.1:14551.",
)
@click.option(
    "--base-port",
    default=14551,
    show_default=True,
    type=click.IntRange(1, 65535),
    help="UAVs without --link use udpout:127.0.0.1:BASE+k in summary order.",
)
@click.option("--only", multiple=True, help="Upload only these UAV ids (comma-separated).")
@click.option("--no-verify", is_flag=True, help="Skip downloading back and comparing.")
@click.option(
    "--timeout",
    default=10.0,
    show_default=True,
    type=click.FloatRange(0.1),
    help="Seconds to wait for each UAV's heartbeat.",
)
@click.option(
    "--retries",
    default=5,
    show_default=True,
    type=click.IntRange(0, 100),
    help="Protocol retries per step (spec default 5).",
)
@_SIGNING_KEY
@click.option("--quiet", "-q", is_flag=True, help="No progress and no table.")
def upload(
    outdir: str,
    links: tuple[str, ...],
    base_port: int,
    only: tuple[str, ...],
    no_verify: bool,
    timeout: float,
    retries: int,
    signing_key: str | None,
    quiet: bool,
) -> None:
    """Upload every UAV's mission, fence and rally from a build OUTDIR, then verify."""
    from missionplan.link.mission_protocol import Timeouts
    from missionplan.link.uploader import (
        default_links,
        raise_for_failures,
        read_outdir,
        upload_fleet,
    )

    files = read_outdir(outdir)
    given = _parse_links(links)
    conns = default_links(files, base_port) | given
    unknown = sorted(set(given) - {f.uav for f in files})
    if unknown:
        raise ScenarioError(
            f"--link for unknown UAV(s) {', '.join(unknown)}", fix="use ids from summary.json"
        )
    chosen = [i.strip() for o in only for i in o.split(",") if i.strip()] or None
    shown = [f.uav for f in files if chosen is None or f.uav in chosen]
    live = _Live(shown, progress_enabled(quiet))
    results = upload_fleet(
        files,
        conns,
        only=chosen,
        verify=not no_verify,
        heartbeat_timeout=timeout,
        timeouts=Timeouts(retries=retries),
        signing_key=_key(signing_key),
        progress=live.update,
    )
    live.done(results)
    if not quiet:
        rows = [("UAV", "link", "items", "time", "verified")]
        for r in results:
            ver = "-" if r.verified is None else ("yes" if r.verified else "NO")
            rows.append((r.uav, r.link, str(r.items), f"{r.seconds:.2f} s", ver))
        widths = [max(len(row[i]) for row in rows) for i in range(5)]
        for row in rows:
            click.echo("  ".join(c.ljust(w) for c, w in zip(row, widths, strict=True)).rstrip())
    raise_for_failures(results)


@click.command()
@click.option(
    "--link",
    "conn",
    required=True,
    metavar="CONN",
    help="udpout:HOST:PORT, udpin:HOST:PORT, tcp:HOST:PORT or a serial device[,BAUD].",
)
@click.option("--sysid", required=True, type=click.IntRange(1, 255))
@click.option(
    "--type", "mtype", type=click.Choice(list(_TYPES)), default="mission", show_default=True
)
@click.option(
    "--out",
    "out_path",
    required=True,
    type=click.Path(dir_okay=False),
    help=".json (mission.json layout), .waypoints (WPL 110) or .plan.",
)
@click.option("--timeout", default=10.0, show_default=True, type=click.FloatRange(0.1))
@click.option("--retries", default=5, show_default=True, type=click.IntRange(0, 100))
@_SIGNING_KEY
def download(
    conn: str,
    sysid: int,
    mtype: str,
    out_path: str,
    timeout: float,
    retries: int,
    signing_key: str | None,
) -> None:
    """Download a vehicle's mission, fence or rally list to a file.

    A .plan holds all three lists (as QGroundControl's does): mission, fence and rally are
    downloaded; --type names the one that must succeed.
    """
    from missionplan.link.files import download_format, write_download
    from missionplan.link.gcs import GcsLink, TransferError
    from missionplan.link.mission_protocol import Timeouts

    want = _TYPES[mtype]
    conn = _conn(conn)
    fmt = download_format(out_path, want)  # before connecting: a typo costs nothing
    types = list(_TYPES.values()) if fmt == "plan" else [want]
    lists: dict[int, Any] = {}
    with GcsLink(
        conn, sysid, signing_key=_key(signing_key), timeouts=Timeouts(retries=retries)
    ) as link:
        fw = link.wait_heartbeat(timeout)
        for name, mt in _TYPES.items():
            if mt not in types:
                continue
            try:
                lists[mt] = link.download(mt)
            except TransferError as exc:
                if mt == want:
                    raise
                click.echo(f"Warning: {name} not downloaded ({exc}); written empty", err=True)
                lists[mt] = ()
        # ArduPilot's mission seq 0 is its home; others are asked for HOME_POSITION.
        home = link.request_home() if fw != "ardupilot" else None
        vehicle_type = link.mav_type if link.mav_type is not None else 2
    write_download(
        out_path,
        lists,
        sysid=sysid,
        firmware=fw,
        mission_type=want,
        home=home,
        vehicle_type=vehicle_type,
    )
    counts = ", ".join(f"{len(lists[mt])} {n}" for n, mt in _TYPES.items() if mt in lists)
    click.echo(f"{counts} item(s) from sysid {sysid} ({fw}) → {out_path}", err=True)


def register(cli: click.Group) -> None:
    """Add ``mock``, ``upload`` and ``download`` to the ``missionplan`` group."""
    cli.add_command(mock)
    cli.add_command(upload)
    cli.add_command(download)
