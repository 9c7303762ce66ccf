"""Planner speed: per-stage wall clock of :func:`missionplan.plan` and graph-stage scaling.

Three tables, each noting the machine (``platform``, ``os.cpu_count()``):

1. Paper scale (§2: 40 km square, 40 threats, 8 UAVs, 48 targets), several seeds:
   graph, paths, assignment, refinement and total (``plan()`` wall clock). Goal < 0.5 s.
2. Large: 1,000 threats, 300 targets, 20 UAVs. Goal < 10 s.
3. Graph-stage scaling at 250 … 4,000 threats (48 targets, 8 UAVs): the Voronoi WG
   (step 1), eq. (2) risk (step 3) and the whole "graph" and "paths" stages of
   ``build_fpg``. ``WG/nlogn`` is WG time / (n log n) normalised to the first row (flat
   when it grows like n log n). Eq. (2) sums every threat on every edge, so risk is
   Θ(E · N_D) = Θ(n²) by definition; ``risk/(E·n)`` (normalised) is flat when it grows
   exactly so.

Every figure is the best of ``--repeat`` warm runs (imports and first-call costs are
excluded by one untimed warm-up run). If assignment / refinement are not importable,
tables 1-2 time ``build_fpg`` alone and say so.

Run: ``python benchmarks/bench_planner.py [--repeat 3] [--seeds 5] [--quick]``.
"""

from __future__ import annotations

import argparse
import math
import os
import platform
import time
from collections.abc import Callable

from missionplan.bench.instances import random_instance
from missionplan.graph.build import build_fpg
from missionplan.graph.risk import edge_risk
from missionplan.graph.voronoi import build_waypoint_graph
from missionplan.scenario.model import Scenario
from missionplan.scenario.params import PlannerParams

STAGES = ("graph", "paths", "assignment", "refinement")


def _machine() -> str:
    return (
        f"machine: {platform.platform()} | {platform.processor() or platform.machine()} | "
        f"cpu_count={os.cpu_count()} | Python {platform.python_version()}"
    )


def _planner() -> tuple[Callable[[Scenario], dict[str, float]], bool]:
    """A function returning stage timings + total, and whether it is the full pipeline."""
    try:
        from missionplan import plan

        def run(sc: Scenario) -> dict[str, float]:
            t0 = time.perf_counter()
            p = plan(sc, PlannerParams(), seed=0)
            total = time.perf_counter() - t0
            return {**{k: float(v) for k, v in p.timings.items()}, "total": total}

        run(random_instance(0, n_targets=8))  # warm-up: imports, first calls
        return run, True
    except ImportError:

        def run_fpg(sc: Scenario) -> dict[str, float]:
            t0 = time.perf_counter()
            f = build_fpg(sc, PlannerParams())
            total = time.perf_counter() - t0
            return {**{k: float(v) for k, v in f.timings.items()}, "total": total}

        run_fpg(random_instance(0, n_targets=8))
        return run_fpg, False


def _timed(fn: Callable[[], object]) -> float:
    t0 = time.perf_counter()
    fn()
    return time.perf_counter() - t0


def _best(run: Callable[[Scenario], dict[str, float]], sc: Scenario, repeat: int):
    runs = [run(sc) for _ in range(repeat)]
    return min(runs, key=lambda r: r["total"])


def _row(label: str, t: dict[str, float]) -> str:
    cells = [f"{1000 * t[s]:12.1f}" if s in t else f"{'-':>12}" for s in (*STAGES, "total")]
    return f"{label:<28}" + "".join(cells)


def _header() -> str:
    return f"{'instance (ms)':<28}" + "".join(f"{s:>12}" for s in (*STAGES, "total"))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--quick", action="store_true", help="fewer sizes, for a smoke run")
    args = ap.parse_args()

    print(_machine())
    run, full = _planner()
    if not full:
        print("NOTE: missionplan.assign / refine not importable: build_fpg timed alone")

    print("\n1. paper scale: 40 threats, 48 targets, 8 UAVs, 40 km square (goal < 500 ms)")
    print(_header())
    for seed in range(args.seeds):
        sc = random_instance(seed, n_targets=48)
        print(_row(f"paper seed {seed}", _best(run, sc, args.repeat)))

    print("\n2. large: 1,000 threats, 300 targets, 20 UAVs (goal < 10 s)")
    print(_header())
    sc = random_instance(0, n_targets=300, n_threats=1000, n_uavs=20)
    print(_row("1000 thr / 300 tgt / 20 uav", _best(run, sc, args.repeat)))

    print("\n3. graph stage scaling (48 targets, 8 UAVs, 40 km square; ms)")
    print(
        f"{'threats':>8}{'AWG edges':>11}{'WG':>9}{'risk':>9}{'graph':>9}{'paths':>9}"
        f"{'WG/nlogn':>10}{'risk/(E·n)':>12}"
    )
    sizes = (250, 500, 1000) if args.quick else (250, 500, 1000, 2000, 4000)
    base: tuple[float, float] | None = None
    for n in sizes:
        sc = random_instance(0, n_targets=48, n_threats=n)
        fs = [build_fpg(sc, PlannerParams()) for _ in range(args.repeat)]
        g = min(f.timings["graph"] for f in fs)
        p = min(f.timings["paths"] for f in fs)
        awg = fs[0].waypoint_graph
        assert awg is not None
        e = len(awg.edges)
        a, b = awg.xy[awg.edges[:, 0]], awg.xy[awg.edges[:, 1]]
        wg_t = min(_timed(lambda sc=sc: build_waypoint_graph(sc)) for _ in range(args.repeat))
        risk_t = min(
            _timed(lambda a=a, b=b, sc=sc: edge_risk(a, b, sc.threat_xy, sc.threat_weight))
            for _ in range(args.repeat)
        )
        norm = (wg_t / (n * math.log(n)), risk_t / (e * n))
        base = base or norm
        print(
            f"{n:>8}{e:>11}{1000 * wg_t:>9.1f}{1000 * risk_t:>9.1f}{1000 * g:>9.1f}"
            f"{1000 * p:>9.1f}{norm[0] / base[0]:>10.2f}{norm[1] / base[1]:>12.2f}"
        )


if __name__ == "__main__":
    main()
