"""Min-max mTSP benchmark: the paper's heuristics against best-known solutions (BKS).

The "Set I" instances in ``/work/shared/benchmarks/minmax-mtsp/`` are missionplan's
problem without threats: all m UAVs start at depot node 1, tours are closed
(``return_home=True``) and the longest tour is minimized. Each instance is solved on a
straight-line FPG (:func:`missionplan.graph.euclidean.euclidean_fpg`, real distances) by
TE, PE and Two-Stage, each without and with refinement (same seed), and then the refined
plan polished (:mod:`missionplan.refine.polish`, min-max local search, NOT in the paper);
the longest tour of each is compared with the BKS (LKH-3, from the README there):
gap % = 100 (ours/BKS - 1).

Run: ``python benchmarks/bench_mtsp.py [--instances mtsp51 rand100] [--m 3 5 10]``.
Prints one table row per (instance, m, method) and notes the machine. Times are wall
clock of the assignment, of the refinement and of the polish alone (FPG construction
excluded).
"""

from __future__ import annotations

import argparse
import os
import platform
import time
from pathlib import Path

import numpy as np

from missionplan.assign import assign, route_lengths
from missionplan.graph.euclidean import euclidean_fpg
from missionplan.refine import refine
from missionplan.refine.polish import polish
from missionplan.scenario.params import PlannerParams

DATA = Path("/work/shared/benchmarks/minmax-mtsp")

# Best-known min-max values (README.md in DATA: LKH-3, real distances), by m = 3, 5, 10.
BKS: dict[str, dict[int, float]] = {
    "mtsp51": {3: 159.57, 5: 118.13, 10: 112.07},
    "mtsp100": {3: 8509.16, 5: 6765.73, 10: 6358.49},
    "rand100": {3: 3031.95, 5: 2409.63, 10: 2299.16},
    "mtsp150": {3: 13038.34, 5: 8449.87, 10: 5557.40},
    "gtsp150": {3: 2401.63, 5: 1741.13, 10: 1554.64},
    "kroa200": {3: 10691.03, 5: 7412.12, 10: 6223.22},
    "lin318": {3: 15663.53, 5: 11288.52, 10: 9731.17},
    "rat783": {3: 3064.01, 5: 1968.76, 10: 1317.36},
    "pcb1173": {3: 19556.70, 5: 12357.02, 10: 7525.07},
}


def read_tsplib(path: Path) -> np.ndarray:
    """(n, 2) coordinates from a TSPLIB NODE_COORD_SECTION, in node-id order."""
    rows: list[tuple[int, float, float]] = []
    in_coords = False
    for line in path.read_text().splitlines():
        line = line.strip()
        if line.startswith("NODE_COORD_SECTION"):
            in_coords = True
        elif line == "EOF":
            break
        elif in_coords and line:
            k, x, y = line.split()[:3]
            rows.append((int(k), float(x), float(y)))
    rows.sort()
    return np.array([(x, y) for _, x, y in rows], dtype=float)


def machine() -> str:
    cpu = platform.processor() or "unknown CPU"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return (
        f"{cpu}, {os.cpu_count()} logical cores (shared), {platform.system()} "
        f"{platform.release()}, Python {platform.python_version()}, numpy {np.__version__}"
    )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--instances", nargs="*", default=list(BKS))
    ap.add_argument("--m", nargs="*", type=int, default=[3, 5, 10])
    ap.add_argument("--seed", type=int, default=0)
    defaults = PlannerParams()
    ap.add_argument("--max-iterations", type=int, default=defaults.max_iterations)
    ap.add_argument("--rejection-window", type=int, default=defaults.rejection_window)
    ap.add_argument("--rejection-rate", type=float, default=defaults.rejection_rate)
    args = ap.parse_args()

    print(f"# min-max mTSP, machine: {machine()}")
    print(
        f"# refinement: seed {args.seed}, max_iterations {args.max_iterations}, "
        f"rejection window {args.rejection_window} at rate {args.rejection_rate}; "
        "'+ polish' = refined, then min-max local search (not in the paper)"
    )
    head = (
        f"{'instance':<9} {'n':>5} {'m':>3} {'method':<9} {'BKS':>10} {'max tour':>10} "
        f"{'gap%':>7} {'refined':>10} {'gap%':>7} {'+ polish':>10} {'gap%':>7} "
        f"{'t_asg s':>8} {'t_ref s':>8} {'t_pol s':>8} {'acc/it':>9}"
    )
    print(head)
    print("-" * len(head))
    gaps: dict[tuple[str, str], list[float]] = {}
    for name in args.instances:
        xy = read_tsplib(DATA / f"{name}.tsp")
        for m in args.m:
            fpg = euclidean_fpg(np.repeat(xy[:1], m, axis=0), xy[1:])
            bks = BKS[name][m]
            for method in ("te", "pe", "two-stage"):
                params = PlannerParams(
                    method=method,
                    return_home=True,
                    max_iterations=args.max_iterations,
                    rejection_window=args.rejection_window,
                    rejection_rate=args.rejection_rate,
                )
                t0 = time.perf_counter()
                routes = assign(fpg, params)
                t_asg = time.perf_counter() - t0
                before = float(route_lengths(fpg, routes, True).max())
                t0 = time.perf_counter()
                refined, stats = refine(fpg, routes, params, np.random.default_rng(args.seed))
                t_ref = time.perf_counter() - t0
                after = float(route_lengths(fpg, refined, True).max())
                t0 = time.perf_counter()
                polished, _ = polish(fpg, refined, params)
                t_pol = time.perf_counter() - t0
                final = float(route_lengths(fpg, polished, True).max())
                gaps.setdefault((method, ""), []).append(100 * (before / bks - 1))
                gaps.setdefault((method, " + refinement"), []).append(100 * (after / bks - 1))
                gaps.setdefault((method, " + ref. + polish"), []).append(100 * (final / bks - 1))
                print(
                    f"{name:<9} {len(xy):>5} {m:>3} {method:<9} {bks:>10.2f} {before:>10.2f} "
                    f"{100 * (before / bks - 1):>7.1f} {after:>10.2f} "
                    f"{100 * (after / bks - 1):>7.1f} {final:>10.2f} "
                    f"{100 * (final / bks - 1):>7.1f} {t_asg:>8.3f} {t_ref:>8.3f} {t_pol:>8.3f} "
                    f"{stats['accepted']:>4}/{stats['iterations']:<4}",
                    flush=True,
                )

    print("-" * len(head))
    for (method, stage), values in gaps.items():
        label = method + stage
        print(f"# mean gap {label:<26} {np.mean(values):6.1f} %  over {len(values)} runs")


if __name__ == "__main__":
    main()
