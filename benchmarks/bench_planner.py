"""Planner speed: per-stage wall clock of :func:`missionplan.plan` and graph-stage scaling.

Three tables, each noting the machine (``platform``, ``os.cpu_count()``):

1. Paper scale (§2: 40 km square, 40 threats, 8 UAVs, 48 targets), several seeds:
   graph, paths, assignment, refinement and total (``plan()`` wall clock). Goal < 0.5 s.
2. Large: 1,000 threats, 300 targets, 20 UAVs. Goal < 10 s.
3. Graph-stage scaling at 250 … 8,000 threats (48 targets, 8 UAVs): the Voronoi WG
   (step 1), eq. (2) risk (step 3) by the exact all-pairs path ("before") and by the
   default path (certified far field from ``FARFIELD_MIN_THREATS`` threats on, "after"),
   and the whole "graph" stage of ``build_fpg`` both ways, plus "paths". ``risk/nlogn`` is
   the default risk time / (n log n) normalised to the first row (flat when it grows like
   n log n); the last rows are the fitted exponents α of ``t ∝ n^α``.

Every figure is the best of ``--repeat`` warm runs (imports and first-call costs are
excluded by one untimed warm-up run). If assignment / refinement are not importable,
tables 1-2 time ``build_fpg`` alone and say so.

Run: ``python benchmarks/bench_planner.py [--repeat 3] [--seeds 5] [--quick] [--scaling-only]``.
"""

from __future__ import annotations

import argparse
import contextlib
import math
import os
import platform
import time
from collections.abc import Callable

import numpy as np

import missionplan.graph.risk as risk_mod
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
    ap.add_argument("--scaling-only", action="store_true", help="table 3 only")
    args = ap.parse_args()

    print(_machine())
    if args.scaling_only:
        _scaling_table(args.repeat, args.quick)
        return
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

    _scaling_table(args.repeat, args.quick)


def _exact_risk() -> contextlib.AbstractContextManager[None]:
    """Force the exact all-pairs eq. (2) path (the "before" columns of table 3)."""

    @contextlib.contextmanager
    def ctx():
        old = risk_mod.FARFIELD_MIN_THREATS
        risk_mod.FARFIELD_MIN_THREATS = 10**12
        try:
            yield
        finally:
            risk_mod.FARFIELD_MIN_THREATS = old

    return ctx()


def _slope(n: list[int], t: list[float]) -> float:
    """Least-squares exponent α of ``t ∝ n^α`` (log-log fit)."""
    return float(np.polyfit(np.log(n), np.log(t), 1)[0])


def _scaling_table(repeat: int, quick: bool) -> None:
    """Table 3: graph-stage scaling, eq. (2) risk exact (before) vs default (after).

    ``risk exact`` / ``graph exact`` force the all-pairs path, ``risk`` / ``graph`` use the
    default (certified far field from ``FARFIELD_MIN_THREATS`` on). ``risk/nlogn`` is
    risk / (n log n) normalised to the first row (flat when it grows like n log n). The
    last rows give the fitted exponent α of ``t ∝ n^α`` over all sizes and over the sizes
    at or above the crossover, each followed by the α of n log n over the same sizes.
    """
    print(
        "\n3. graph stage scaling (48 targets, 8 UAVs, 40 km square; ms; "
        f"risk crossover at {risk_mod.FARFIELD_MIN_THREATS} threats)"
    )
    cols = ("WG", "risk exact", "risk", "graph exact", "graph", "paths")
    print(
        f"{'threats':>8}{'AWG edges':>11}"
        + "".join(f"{c:>13}" for c in cols)
        + f"{'risk/nlogn':>12}"
    )
    sizes = (250, 500, 1000) if quick else (250, 500, 1000, 2000, 4000, 8000)
    rows: dict[str, list[float]] = {c: [] for c in cols}
    base: float | None = None
    for n in sizes:
        sc = random_instance(0, n_targets=48, n_threats=n)
        fs = [build_fpg(sc, PlannerParams()) for _ in range(repeat)]
        with _exact_risk():
            fe = [build_fpg(sc, PlannerParams()) for _ in range(repeat)]
        awg = fs[0].waypoint_graph
        assert awg is not None
        e = len(awg.edges)
        a, b = awg.xy[awg.edges[:, 0]], awg.xy[awg.edges[:, 1]]

        def risk(a=a, b=b, sc=sc) -> None:
            edge_risk(a, b, sc.threat_xy, sc.threat_weight)

        with _exact_risk():
            risk_exact = min(_timed(risk) for _ in range(repeat))
        vals = {
            "WG": min(_timed(lambda sc=sc: build_waypoint_graph(sc)) for _ in range(repeat)),
            "risk exact": risk_exact,
            "risk": min(_timed(risk) for _ in range(repeat)),
            "graph exact": min(f.timings["graph"] for f in fe),
            "graph": min(f.timings["graph"] for f in fs),
            "paths": min(f.timings["paths"] for f in fs),
        }
        for c in cols:
            rows[c].append(vals[c])
        norm = vals["risk"] / (n * math.log(n))
        base = base or norm
        print(
            f"{n:>8}{e:>11}"
            + "".join(f"{1000 * vals[c]:>13.1f}" for c in cols)
            + f"{norm / base:>12.2f}"
        )
    big = [i for i, n in enumerate(sizes) if n >= risk_mod.FARFIELD_MIN_THREATS]
    for label, idx in (("α (all sizes)", list(range(len(sizes)))), ("α (≥ crossover)", big)):
        if len(idx) < 2:
            continue
        ns = [sizes[i] for i in idx]
        fits = "".join(f"{_slope(ns, [rows[c][i] for i in idx]):>13.2f}" for c in cols)
        ref = _slope(ns, [n * math.log(n) for n in ns])
        print(f"{label:>19}" + fits + f"   (n log n: α = {ref:.2f}, n²: 2)")


if __name__ == "__main__":
    main()
