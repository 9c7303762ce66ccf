"""Seeded datagram fault injection."""

from __future__ import annotations

import numpy as np
import pytest

from missionplan.link.faults import FaultConfig, FaultInjector


def run(cfg, seed=1, n=200):
    inj = FaultInjector(cfg, np.random.default_rng(seed))
    for i in range(n):
        inj.push(i, i * 0.001)
    return inj, inj.pop_due(10.0)


def test_no_faults_passes_everything_in_order():
    """Without faults every datagram is released at once, in order."""
    inj = FaultInjector(FaultConfig(), np.random.default_rng(0))
    inj.push("a", 0.0)
    inj.push("b", 0.0)
    assert inj.pop_due(0.0) == ["a", "b"] and inj.deadline() is None


def test_same_seed_same_faults_and_rates_roughly_right():
    """A seed fixes the faults; 20 % loss drops roughly a fifth."""
    cfg = FaultConfig(loss=0.2, duplicate=0.2, reorder=0.2, delay=0.002)
    a, out_a = run(cfg)
    b, out_b = run(cfg)
    assert out_a == out_b
    assert 20 <= a.dropped <= 60 and a.duplicated > 10 and a.reordered > 10
    assert out_a != sorted(out_a)  # reordered
    assert len(out_a) == 200 - a.dropped + a.duplicated


def test_delay_holds_datagrams_until_due():
    """A delayed datagram is not released before its time; deadline says when."""
    inj = FaultInjector(FaultConfig(delay=0.05), np.random.default_rng(0))
    inj.push("x", 1.0)
    assert inj.pop_due(1.01) == [] and inj.deadline() == pytest.approx(1.05)
    assert inj.pop_due(1.05) == ["x"]


def test_bad_probability_rejected():
    """Probabilities outside [0, 1] are refused."""
    with pytest.raises(ValueError):
        FaultConfig(loss=1.5)
