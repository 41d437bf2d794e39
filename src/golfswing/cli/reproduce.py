"""``golfswing reproduce [CHAPTER] --out DIR``: one chapter, or the whole dissertation.

Exit codes: 0 when every comparison agrees with its chapter's data file (within
tolerance, or outside where the file expects it and says why); 1 when one does
not (outside tolerance but not on the expected list, or within tolerance while
on it, so the list stays true), after writing the report and naming each such
row on stderr; 2 for bad input, as every command.
"""

from __future__ import annotations

import sys
from pathlib import Path

import click

from golfswing.cli.options import output_folder_option
from golfswing.reproduction import CHAPTERS, Comparison, run_chapter

#: exit code of a run whose comparisons disagree with the documented expectations
EXIT_DISAGREES = 1


@click.command()
@click.argument("chapter", required=False)
@output_folder_option("--out", "out_dir", required=True, help="Output folder (made if missing).")
@click.option(
    "--force",
    is_flag=True,
    help="Run every chapter again even if its inputs are unchanged (one CHAPTER always runs afresh).",
)
@click.option(
    "--no-animations",
    is_flag=True,
    help="Skip the per-chapter swing animations of the whole report (one CHAPTER writes none).",
)
@click.option(
    "--jobs",
    type=click.IntRange(min=1),
    default=None,
    help="Chapters run at once, each in its own process (default: one per core; 1: one after the other here).",
)
@click.option("--quiet", is_flag=True, help="No progress display.")
def reproduce(
    chapter: str | None, out_dir: Path, force: bool, no_animations: bool, jobs: int | None, quiet: bool
) -> None:
    """Reproduce CHAPTER into --out, or with no CHAPTER every chapter with index.html and report.md.

    Exits 1 (after writing the report) when a comparison disagrees with its
    chapter's data file: outside tolerance but not on the expected list, or
    within tolerance although on it.
    """
    from golfswing.reproduction.report import agreement_summary

    progress = not quiet and sys.stderr.isatty()
    if chapter is not None:
        report = run_chapter(chapter, out_dir, progress=progress)
        click.echo(
            f"{chapter}: wrote {out_dir / 'report.md'} ({agreement_summary(report.comparisons)}, "
            f"{len(report.figures)} figures)"
        )
        _exit_on_disagreement([(chapter, c) for c in report.disagreements()])
        return
    from golfswing.reproduction.full import reproduce_all

    full = reproduce_all(
        out_dir,
        force=force,
        progress=progress,
        animations=not no_animations,
        log=None if quiet else click.echo,
        jobs=jobs,
    )
    click.echo(f"wrote {full.index_html} and {full.report_md}: {full.summary()}")
    _exit_on_disagreement(full.disagreements)


def _exit_on_disagreement(rows: list[tuple[str, Comparison]]) -> None:
    """Name each disagreeing row on stderr and exit 1; nothing where there is none."""
    from golfswing.reproduction.report import format_value

    if not rows:
        return
    for chapter, c in rows:
        click.echo(
            f"golfswing: {chapter}: {c.quantity!r} is {c.status} (ours {format_value(c.ours)}, dissertation "
            f"{format_value(c.dissertation)})",
            err=True,
        )
    click.echo(
        f"golfswing: {len(rows)} comparison(s) disagree with the documented expectations "
        "(src/golfswing/reproduction/data/*.toml; see docs/report.md)",
        err=True,
    )
    raise SystemExit(EXIT_DISAGREES)


def register(group: click.Group) -> None:
    reproduce.help = (reproduce.help or "") + f"\n\n    Chapters: {', '.join(CHAPTERS) or 'none yet'}."
    group.add_command(reproduce)
