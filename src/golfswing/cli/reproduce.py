"""``golfswing reproduce [CHAPTER] --out DIR``: one chapter, or the whole dissertation."""

from __future__ import annotations

import sys
from pathlib import Path

import click

from golfswing.reproduction import CHAPTERS, run_chapter


@click.command()
@click.argument("chapter", required=False)
@click.option("--out", "out_dir", type=click.Path(path_type=Path), required=True, help="Output folder.")
@click.option("--force", is_flag=True, help="Run every chapter again even if its inputs are unchanged.")
@click.option("--no-animations", is_flag=True, help="Skip the per-chapter swing animations.")
@click.option("--quiet", is_flag=True, help="No progress display.")
def reproduce(chapter: str | None, out_dir: Path, force: bool, no_animations: bool, quiet: bool) -> None:
    """Reproduce CHAPTER into --out, or with no CHAPTER every chapter with index.html and report.md."""
    progress = not quiet and sys.stderr.isatty()
    if chapter is not None:
        report = run_chapter(chapter, out_dir, progress=progress)
        bad = [c for c in report.comparisons if c.within_tolerance is False]
        click.echo(
            f"{chapter}: wrote {out_dir / 'report.md'} ({len(report.comparisons)} comparisons, "
            f"{len(bad)} outside tolerance, {len(report.figures)} figures)"
        )
        return
    from golfswing.reproduction.full import reproduce_all

    full = reproduce_all(
        out_dir, force=force, progress=progress, animations=not no_animations, log=None if quiet else click.echo
    )
    total = sum(len(r.comparisons) for r in full.chapters.values())
    click.echo(
        f"wrote {full.index_html} and {full.report_md}: {len(full.chapters)} chapters, {total} comparisons, "
        f"{len(full.outside_tolerance)} outside tolerance"
    )


def register(group: click.Group) -> None:
    reproduce.help = (reproduce.help or "") + f"  Chapters: {', '.join(CHAPTERS) or 'none yet'}."
    group.add_command(reproduce)
