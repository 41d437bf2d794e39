"""``python -m golfswing`` runs the CLI."""

from golfswing.cli.main import main

main()
