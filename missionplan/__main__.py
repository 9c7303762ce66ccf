"""``python -m missionplan`` runs the CLI."""

from missionplan.cli.main import main

main()
