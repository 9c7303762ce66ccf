"""A user's CI test: build the valley example, upload it to mock autopilots, check them.

Run with ``pytest examples/ci``; the ``mock_fleet`` fixture comes with missionplan.
"""

from pathlib import Path

from click.testing import CliRunner

from missionplan.cli.main import cli
from missionplan.link.uploader import read_outdir
from missionplan.link.verify import compare_items

EXAMPLE = Path(__file__).resolve().parents[1] / "valley.yaml"


def test_valley_missions_reach_every_vehicle(mock_fleet, tmp_path):
    """Every UAV of the valley build holds exactly its mission and fence after upload."""
    out = tmp_path / "build"
    assert CliRunner().invoke(cli, ["build", str(EXAMPLE), "--out", str(out), "-q"]).exit_code == 0
    files = read_outdir(out)
    fleet = mock_fleet(len(files))
    links = [f"--link={f.uav}={fleet.links[f.sysid - 1]}" for f in files]
    assert CliRunner().invoke(cli, ["upload", str(out), *links, "-q"]).exit_code == 0
    for f in files:
        vehicle = fleet.vehicle(f.sysid)
        assert compare_items(f.mission, vehicle.mission, vehicle.firmware) == []
        assert compare_items(f.fence, vehicle.fence, vehicle.firmware) == []
