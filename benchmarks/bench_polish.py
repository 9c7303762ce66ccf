"""Speed and gain of the polish local search (:mod:`missionplan.refine.polish`, not in the paper).

For each size (UAVs, targets) and seed: UAV starts and targets uniform in a 40 km square
(no threats, straight-line FPG), Two-Stage assignment, the paper's refinement (seed's
generator), then polish. Prints per size the median / max polish wall time, the mean
longest route before and after, and the moves applied, and notes the machine.

Goals from the brief: < 50 ms at 48 targets / 8 UAVs, < 2 s at 300 / 20, < 5 s at
1000 / 50. Run: ``python benchmarks/bench_polish.py [--seeds 5] [--home]``.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from missionplan.assign import assign, route_lengths
from missionplan.bench.outputs import machine_note
from missionplan.graph.euclidean import euclidean_fpg
from missionplan.refine import refine
from missionplan.refine.polish import polish
from missionplan.scenario.params import PlannerParams

SIZES: tuple[tuple[int, int], ...] = ((8, 48), (20, 300), (50, 1000))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--home", action="store_true", help="plan closed tours (return_home)")
    args = ap.parse_args()
    params = PlannerParams(return_home=args.home)
    print(f"# polish benchmark, machine: {machine_note()}; return_home={args.home}")
    head = (
        f"{'uavs':>5} {'targets':>7} {'seeds':>5} {'median s':>9} {'max s':>7} "
        f"{'max λ before km':>15} {'after km':>9} {'gain %':>7} {'moves':>6}"
    )
    print(head)
    print("-" * len(head))
    for n_uavs, n_targets in SIZES:
        times, before, after, moves = [], [], [], []
        for seed in range(args.seeds):
            rng = np.random.default_rng(seed)
            fpg = euclidean_fpg(
                rng.uniform(0, 40_000, (n_uavs, 2)), rng.uniform(0, 40_000, (n_targets, 2))
            )
            routes, _ = refine(fpg, assign(fpg, params), params, np.random.default_rng(seed))
            t0 = time.perf_counter()
            out, stats = polish(fpg, routes, params)
            times.append(time.perf_counter() - t0)
            before.append(route_lengths(fpg, routes, args.home).max() / 1000)
            after.append(route_lengths(fpg, out, args.home).max() / 1000)
            moves.append(sum(stats[k] for k in ("two_opt", "or_opt", "relocate", "swap")))
        gain = 100 * (1 - np.mean(after) / np.mean(before))
        print(
            f"{n_uavs:>5} {n_targets:>7} {args.seeds:>5} {np.median(times):>9.3f} "
            f"{max(times):>7.3f} {np.mean(before):>15.2f} {np.mean(after):>9.2f} "
            f"{gain:>7.1f} {np.mean(moves):>6.0f}",
            flush=True,
        )


if __name__ == "__main__":
    main()
