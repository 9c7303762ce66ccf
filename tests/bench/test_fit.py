"""Tests of the log-log slope fit of the scale bench."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from missionplan.bench.fit import loglog_slope, nlogn_slope


@settings(max_examples=30, deadline=None)
@given(power=st.floats(0.2, 3.0), c=st.floats(1e-4, 1e2))
def test_recovers_the_exponent_of_a_power_law(power: float, c: float) -> None:
    """For t = c n^p the fitted slope is p."""
    n = np.array([10.0, 40.0, 160.0, 640.0])
    assert math.isclose(loglog_slope(n, c * n**power), power, rel_tol=1e-9, abs_tol=1e-9)


def test_nlogn_is_a_little_steeper_than_linear() -> None:
    """n log n has a log-log slope between 1 and 1.5 over 10..1000."""
    assert 1.0 < nlogn_slope([10, 100, 1000]) < 1.5


def test_too_few_points_give_nan() -> None:
    """One size, or no positive time, gives NaN instead of a made-up slope."""
    assert math.isnan(loglog_slope([10, 10], [1.0, 2.0]))
    assert math.isnan(loglog_slope([10, 20], [0.0, math.nan]))
