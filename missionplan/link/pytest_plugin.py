"""pytest plugin (entry point ``pytest11`` named ``missionplan``): mock vehicles as fixtures.

``mock_fleet`` is a factory: ``fleet = mock_fleet(n=2, firmware="px4", **MockFleet kwargs)``
starts ``n`` mock autopilots in-process on free loopback ports and returns the running
:class:`~missionplan.link.mock_vehicle.MockFleet` (``.links`` connection strings, ``.ports``,
``.vehicle(sysid).mission`` / ``.fence`` / ``.rally``, ``.stats``). Every fleet started in a
test is stopped at teardown. Indirect parametrization also works:
``@pytest.mark.parametrize("mock_fleet", [{"n": 2, "firmware": "px4"}], indirect=True)``
then makes the fixture the fleet itself.

This module loads in every pytest run of every project that installs missionplan, so it
imports nothing heavy at import time (pymavlink is imported when a fleet is created).
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from typing import Any

import pytest

__all__ = ["mock_fleet"]


@pytest.fixture
def mock_fleet(request: pytest.FixtureRequest) -> Iterator[Any]:
    """Factory starting mock vehicles (``MockFleet`` keyword arguments); stopped at teardown."""
    from missionplan.link.mock_vehicle import MockFleet

    fleets: list[MockFleet] = []

    def start(n: int = 1, **kwargs: Any) -> MockFleet:
        fleet = MockFleet(n, **kwargs).start()
        fleets.append(fleet)
        return fleet

    param = getattr(request, "param", None)
    try:
        if isinstance(param, dict):
            yield start(**param)
        else:
            factory: Callable[..., MockFleet] = start
            yield factory
    finally:
        for f in fleets:
            f.stop()
        errors = [f.error for f in fleets if f.error is not None]
        if errors:
            raise errors[0]
