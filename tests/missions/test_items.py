"""Tests of the wire-item layout shared by export and link."""

from __future__ import annotations

import json
import math

from missionplan.missions.items import MissionItem


def test_nan_params_round_trip_through_json_as_null() -> None:
    """NaN params are written as JSON null and read back as NaN; everything else is exact."""
    item = MissionItem(3, 3, 16, 0, 1, 0.0, 5.0, 0.0, math.nan, 473977000, 85456000, 60.0)
    text = json.dumps(item.to_json(), allow_nan=False)
    assert '"param4": null' in text
    back = MissionItem.from_json(json.loads(text))
    assert math.isnan(back.param4)
    assert back.x == 473977000 and back.y == 85456000 and back.z == 60.0
    assert back.seq == 3 and back.command == 16 and back.mission_type == 0
