"""Benchmark: N vehicles × M items uploaded and verified concurrently over loopback UDP.

Prints a table (machine noted): wall time per scenario, items/s (upload + verify download,
all vehicles), and the protocol floor: the mission protocol is stop-and-wait, one round trip
per item, so one vehicle can move at most ``1 / RTT`` items/s, measured here as the median
REQUEST_LIST → COUNT round trip to a mock vehicle. Goal: 8 × 500 clean in under 2 s.

    python benchmarks/bench_link.py [--vehicles 8] [--items 500] [--loss 0.2]
"""

from __future__ import annotations

import argparse
import os
import platform
import signal
import socket
import statistics
import subprocess
import sys
import tempfile
import time
from typing import Any

from missionplan.link.codec import Codec
from missionplan.link.faults import FaultConfig
from missionplan.link.fixtures import make_fence, make_mission, write_outdir
from missionplan.link.mission_protocol import MissionCount, MissionRequestList, Peer, Timeouts
from missionplan.link.mock_vehicle import MockFleet
from missionplan.link.uploader import read_outdir, upload_fleet


def measure_rtt(fleet: Any, n: int = 300) -> float:
    """Median seconds for REQUEST_LIST → COUNT with one mock vehicle."""
    port = fleet.ports[0]
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind(("127.0.0.1", 0))
    s.settimeout(1.0)
    codec = Codec(255, 190)
    req = codec.encode(MissionRequestList(0), Peer(1, 1))
    times = []
    for _ in range(n):
        t0 = time.perf_counter()
        s.sendto(req, ("127.0.0.1", port))
        while True:
            data, _ = s.recvfrom(65535)
            if any(isinstance(d.msg, MissionCount) for d in codec.decode(data)):
                break
        times.append(time.perf_counter() - t0)
    s.close()
    return statistics.median(times)


class _ProcessFleet:
    """``missionplan mock`` in a subprocess (vehicles on another core than the GCS)."""

    def __init__(self, n: int, loss: float, seed: int, retry_ms: float) -> None:
        cmd = [
            sys.executable,
            "-m",
            "missionplan",
            "mock",
            "--vehicles",
            str(n),
            "--port",
            "0",
            "--loss",
            str(loss),
            "--seed",
            str(seed),
            "--retry-ms",
            str(retry_ms),
        ]
        self.proc = subprocess.Popen(cmd, stderr=subprocess.PIPE, text=True)
        line = self.proc.stderr.readline()
        self.ports = [int(p) for p in line.split("ports ")[1].replace(",", " ").split()]
        self.links = [f"udpout:127.0.0.1:{p}" for p in self.ports]

    def __enter__(self) -> _ProcessFleet:
        return self

    def __exit__(self, *exc: object) -> None:
        self.proc.send_signal(signal.SIGINT)
        self.proc.wait(timeout=10)


def run(
    vehicles: int, items: int, loss: float, seed: int, process: bool, retry: float = 0.005
) -> tuple[float, int, bool, float]:
    """One scenario; returns wall s, items moved (up + down), all verified, median RTT s."""
    faults = FaultConfig(loss=loss)
    with tempfile.TemporaryDirectory() as tmp:
        rows = [
            (f"uav{k}", k + 1, "ardupilot", make_mission(items - 2, "ardupilot"), make_fence(), ())
            for k in range(vehicles)
        ]
        files = read_outdir(write_outdir(tmp, rows))
        vt = Timeouts(ack=0.5, item=retry, retries=20)
        fleet: Any = (
            _ProcessFleet(vehicles, loss, seed, retry * 1000)
            if process
            else MockFleet(vehicles, faults_in=faults, faults_out=faults, seed=seed, timeouts=vt)
        )
        with fleet:
            rtt = measure_rtt(fleet, 100) if loss == 0 else float("nan")
            links = {f.uav: fleet.links[k] for k, f in enumerate(files)}
            gt = Timeouts(ack=0.1, item=retry, retries=50)
            t0 = time.perf_counter()
            res = upload_fleet(files, links, timeouts=gt, backoff=0.05)
            wall = time.perf_counter() - t0
        moved = sum(2 * r.items for r in res)  # uploaded + downloaded back
        ok = all(r.ok and r.verified for r in res)
    return wall, moved, ok, rtt


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--vehicles", type=int, default=8)
    ap.add_argument("--items", type=int, default=500)
    ap.add_argument("--loss", type=float, default=0.2)
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args()
    print(
        f"machine: {platform.node()} {platform.machine()} {platform.processor() or ''} "
        f"{os.cpu_count()} cpus, {platform.system()} {platform.release()}, Python {sys.version.split()[0]}"
    )
    print(
        f"{a.vehicles} vehicles x {a.items} mission items (+4 fence), ArduPilot mock, loopback UDP"
    )
    print()
    print(
        f"{'scenario':<18} {'wall s':>8} {'items/s':>9} {'per vehicle':>12} {'floor/veh':>10} {'verified':>9}"
    )
    clean = run(a.vehicles, a.items, 0.0, a.seed, False)
    rtt = clean[3]
    floor = 1.0 / rtt
    scenarios = [
        ("clean", clean),
        (f"{a.loss:.0%} loss", run(a.vehicles, a.items, a.loss, a.seed, False)),
        ("clean, proc", run(a.vehicles, a.items, 0.0, a.seed, True)),
        (f"{a.loss:.0%} loss, proc", run(a.vehicles, a.items, a.loss, a.seed, True)),
    ]
    for name, (wall, moved, ok, _) in scenarios:
        ips = moved / wall
        print(
            f"{name:<18} {wall:8.2f} {ips:9.0f} {ips / a.vehicles:12.0f} {floor:10.0f} {'yes' if ok else 'NO':>9}"
        )
    print()
    print(
        f"floor: one round trip per item, median RTT {rtt * 1e3:.3f} ms → {floor:.0f} items/s per vehicle"
    )
    print(
        "loss: both directions; vehicle re-request and GCS item timeout 5 ms, GCS ack timeout 0.1 s"
    )
    print("proc: vehicles in a `missionplan mock` subprocess; otherwise in-process MockFleet")
    print(f"load average at end: {os.getloadavg()[0]:.2f} (the machine may be shared)")


if __name__ == "__main__":
    main()
