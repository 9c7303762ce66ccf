"""A checker of every QGC/MAVSDK/Mission Planner ``.plan`` rule of the fact sheet §1."""

from __future__ import annotations

import json
import re
from typing import Any

ALT_KEYS = {"Altitude", "AltitudeMode", "AMSLAltAboveTerrain"}
NO_ALT_COMMANDS = {178, 20}


def _is_num(v: Any) -> bool:
    return isinstance(v, int | float) and not isinstance(v, bool)


def check_plan_rules(text: str) -> dict[str, Any]:
    """Assert every rule of fact sheet §1.1-§1.6 and Gotchas 1-5 on a ``.plan`` text."""
    assert text.endswith("}\n") and not text.endswith("\n\n")
    assert not re.search(r"\b(NaN|Infinity)\b", text), "NaN/Infinity tokens are invalid JSON"
    doc = json.loads(text)
    # Written like QGC: sorted keys, 4-space indentation.
    assert text == json.dumps(doc, indent=4, sort_keys=True) + "\n"
    assert doc["fileType"] == "Plan"
    assert type(doc["version"]) is int and doc["version"] == 1
    assert isinstance(doc["groundStation"], str)
    for key in ("mission", "geoFence", "rallyPoints"):
        assert isinstance(doc[key], dict) and doc[key], key
    m = doc["mission"]
    assert type(m["version"]) is int and m["version"] == 2
    assert type(m["firmwareType"]) is int and m["firmwareType"] in (3, 12)
    assert type(m["vehicleType"]) is int and m["vehicleType"] in (1, 2, 10, 20)
    for key in ("cruiseSpeed", "hoverSpeed"):  # C# int in Mission Planner
        assert type(m[key]) is int and m[key] > 0
    assert m["globalPlanAltitudeMode"] == 1
    home = m["plannedHomePosition"]
    assert isinstance(home, list) and len(home) == 3 and all(_is_num(v) for v in home)
    assert isinstance(m["items"], list)
    for k, it in enumerate(m["items"], start=1):
        assert it["type"] == "SimpleItem"
        assert type(it["command"]) is int and type(it["frame"]) is int
        assert it["autoContinue"] is True or it["autoContinue"] is False
        assert it["doJumpId"] == k
        assert isinstance(it["params"], list) and len(it["params"]) == 7
        assert all(v is None or _is_num(v) for v in it["params"])
        assert it["frame"] not in (5, 6, 11), "no _INT frames in a .plan"
        present = ALT_KEYS & it.keys()
        assert present in (set(), ALT_KEYS), "altitude keys come together or not at all"
        if it["command"] in NO_ALT_COMMANDS:
            assert not present and it["frame"] == 2
        else:
            assert present == ALT_KEYS and it["frame"] == 3 and it["AltitudeMode"] == 1
            assert _is_num(it["Altitude"]) and it["AMSLAltAboveTerrain"] is None
            assert it["Altitude"] == it["params"][6]
            assert all(_is_num(v) for v in it["params"][4:7])
    g = doc["geoFence"]
    assert type(g["version"]) is int and g["version"] == 2
    assert isinstance(g["polygons"], list) and isinstance(g["circles"], list)
    for c in g["circles"]:
        assert type(c["version"]) is int and c["version"] == 1
        assert c["inclusion"] is False
        center = c["circle"]["center"]
        assert len(center) == 2 and all(_is_num(v) for v in center)
        assert _is_num(c["circle"]["radius"]) and c["circle"]["radius"] > 0
    r = doc["rallyPoints"]
    assert type(r["version"]) is int and r["version"] == 2
    assert all(len(p) == 3 and all(_is_num(v) for v in p) for p in r["points"])
    return doc
