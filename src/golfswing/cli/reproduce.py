"""``golfswing reproduce CHAPTER --out DIR``: a chapter's figures, tables and report.md."""

from __future__ import annotations

import sys
from pathlib import Path

import click

from golfswing.reproduction import CHAPTERS, run_chapter


@click.command()
@click.argument("chapter", required=True)
@click.option("--out", "out_dir", type=click.Path(path_type=Path), required=True, help="Output folder.")
@click.option("--quiet", is_flag=True, help="No progress display.")
def reproduce(chapter: str, out_dir: Path, quiet: bool) -> None:
    """Reproduce CHAPTER (one of the registered chapters) into --out."""
    progress = not quiet and sys.stderr.isatty()
    report = run_chapter(chapter, out_dir, progress=progress)
    bad = [c for c in report.comparisons if c.within_tolerance is False]
    click.echo(
        f"{chapter}: wrote {out_dir / 'report.md'} ({len(report.comparisons)} comparisons, "
        f"{len(bad)} outside tolerance, {len(report.figures)} figures)"
    )


def register(group: click.Group) -> None:
    reproduce.help = (reproduce.help or "") + f"  Chapters: {', '.join(CHAPTERS) or 'none yet'}."
    group.add_command(reproduce)
