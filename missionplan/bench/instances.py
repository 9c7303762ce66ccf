"""Random instances of the paper's experiment (§2), generated from the seed alone.

A square of ``size`` metres (the paper's 40 × 40 taken as 40 km), ``n_threats`` threats,
``n_uavs`` UAVs at random starts and ``n_targets`` targets, all uniform. The stream of
random numbers depends only on ``(seed, n_targets)``, so anyone can rerun an instance.
"""

from __future__ import annotations

import numpy as np

from missionplan.scenario.model import UAV, Area, Scenario, Target, Threat

__all__ = ["paper_instance", "random_instance"]


def random_instance(
    seed: int,
    *,
    n_targets: int,
    n_threats: int = 40,
    n_uavs: int = 8,
    size: float = 40_000.0,
    name: str | None = None,
) -> Scenario:
    """A uniform random scenario in ``[0, size]²`` (no keep-out radii, unit weights)."""
    rng = np.random.default_rng([seed, n_targets, n_threats, n_uavs])
    threats = rng.uniform(0.0, size, (n_threats, 2))
    uavs = rng.uniform(0.0, size, (n_uavs, 2))
    targets = rng.uniform(0.0, size, (n_targets, 2))
    return Scenario(
        uavs=tuple(UAV(f"u{i + 1}", (float(x), float(y))) for i, (x, y) in enumerate(uavs)),
        targets=tuple(
            Target(f"t{i + 1}", (float(x), float(y))) for i, (x, y) in enumerate(targets)
        ),
        threats=tuple(
            Threat(f"d{i + 1}", (float(x), float(y))) for i, (x, y) in enumerate(threats)
        ),
        area=Area(0.0, 0.0, size, size),
        name=name or f"random-s{seed}-t{n_targets}",
    )


def paper_instance(seed: int, n_targets: int) -> Scenario:
    """§2's setting: 40 km square, 40 threats, 8 UAVs, ``n_targets`` targets."""
    return random_instance(seed, n_targets=n_targets, name=f"paper-s{seed}-t{n_targets}")
