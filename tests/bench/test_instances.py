"""Tests of the paper bench's instance generator (§2)."""

from __future__ import annotations

import numpy as np

from missionplan.bench.instances import paper_instance, random_instance


def _arrays(sc):
    return sc.uav_xy, sc.target_xy, sc.threat_xy


def test_same_seed_gives_the_same_scenario() -> None:
    """Generating (seed, targets) twice gives identical positions."""
    a, b = paper_instance(7, 24), paper_instance(7, 24)
    for x, y in zip(_arrays(a), _arrays(b), strict=True):
        assert np.array_equal(x, y)


def test_different_seeds_differ() -> None:
    """Two seeds give different UAV, target and threat positions."""
    a, b = paper_instance(0, 24), paper_instance(1, 24)
    for x, y in zip(_arrays(a), _arrays(b), strict=True):
        assert not np.array_equal(x, y)


def test_paper_setting() -> None:
    """8 UAVs, 40 threats and the requested targets, all inside the 40 km square."""
    sc = paper_instance(3, 16)
    assert (len(sc.uavs), len(sc.targets), len(sc.threats)) == (8, 16, 40)
    pts = np.vstack(_arrays(sc))
    assert (pts >= 0).all() and (pts <= 40_000).all()


def test_sizes_are_honoured() -> None:
    """random_instance makes exactly the counts it is asked for."""
    sc = random_instance(0, n_targets=5, n_threats=3, n_uavs=2, size=1000.0)
    assert (len(sc.uavs), len(sc.targets), len(sc.threats)) == (2, 5, 3)
