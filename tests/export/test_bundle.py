"""All output files rendered together: deterministic bytes, safe names, the item limit."""

from __future__ import annotations

import dataclasses

import pytest
from export_fixtures import make_file, make_plan, make_scenario

from missionplan.errors import ExportError
from missionplan.export.bundle import check_item_limit, render_bundle
from missionplan.missions.mission import build_missions
from missionplan.scenario.model import UAV


def test_file_set_and_determinism() -> None:
    """Three files per UAV plus summary and geojson; two renders are byte-identical."""
    a = render_bundle(make_plan(), make_file(), build_missions(make_plan(), make_file()))
    b = render_bundle(make_plan(), make_file(), build_missions(make_plan(), make_file()))
    assert sorted(a) == sorted(
        [f"u{i}.{ext}" for i in (1, 2, 3) for ext in ("plan", "waypoints", "mission.json")]
        + ["summary.json", "plan.geojson"]
    )
    assert a == b


def test_item_limit_names_the_uav_and_count() -> None:
    """A mission over the limit is refused with the UAV id and its item count."""
    ms = build_missions(make_plan(), make_file())
    n = len(ms[0].steps) + 1
    check_item_limit(ms, n)
    with pytest.raises(ExportError) as info:
        check_item_limit(ms, n - 1)
    assert info.value.entry == "uavs[0] (id u1)"
    assert str(info.value) == (
        f"uavs[0] (id u1): mission has {n} items (as uploaded), more than --max-items {n - 1}; "
        "raise --max-items if the autopilot holds more, or add UAVs to share its targets"
    )


@pytest.mark.parametrize("bad", ["../evil", "a b", ".hidden"])
def test_unsafe_uav_ids_are_refused(bad: str) -> None:
    """A UAV id that is not a plain file name is refused, naming the UAV."""
    sc = make_scenario()
    sc = dataclasses.replace(sc, uavs=(UAV(bad, (0.0, 0.0)), *sc.uavs[1:]))
    plan, sf = make_plan(sc), make_file(sc)
    with pytest.raises(
        ExportError, match=r"^uavs\[0\] \(id .*\): id .* cannot be used as a file name"
    ):
        render_bundle(plan, sf, build_missions(plan, sf))


def test_ids_differing_only_in_case_are_refused() -> None:
    """u1 and U1 would collide on case-insensitive file systems."""
    sc = make_scenario()
    sc = dataclasses.replace(sc, uavs=(*sc.uavs[:2], UAV("U1", (-1000.0, 500.0))))
    plan, sf = make_plan(sc), make_file(sc)
    with pytest.raises(
        ExportError, match=r"^uavs\[2\] \(id U1\): .*differs only in case from uavs\[0\]"
    ):
        render_bundle(plan, sf, build_missions(plan, sf))
