"""Every chapter at once: one folder, one ``index.html``, one ``report.md``.

Each chapter runs into ``DIR/<chapter>/``; a fingerprint of the package's
source and presets is stored beside it, so a re-run with the same inputs
reuses finished chapters (``force`` runs them again).  The index puts every
comparison table (relative differences coloured by tolerance), figure,
animation and table link on one page, with the modelling decisions and the
software versions.
"""

from __future__ import annotations

import hashlib
import html
import importlib.metadata
import platform
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from golfswing.errors import GolfswingError
from golfswing.io import atomic_write_text
from golfswing.reproduction import CHAPTERS
from golfswing.reproduction.report import (
    CHAPTER_FILE,
    EXPECTED_OUTSIDE,
    FINDING_ONLY,
    NO_TOLERANCE,
    OUTSIDE,
    UNEXPECTEDLY_WITHIN,
    WITHIN,
    ChapterReport,
    Comparison,
    agreement_summary,
    chapter_name,
    format_value,
    section_heading,
)

FINGERPRINT_FILE = ".fingerprint"
ANIMATION_FILE = "animation.gif"

DECISIONS = [
    "Swing plane inclined by phi; X along the target line, Y up the plane, shoulder at the origin; "
    "gravity g sin(phi) along -Y with g = 9.81 m/s^2.",
    "theta1/alpha: arm angle from +X counter-clockwise; theta2/beta: club angle relative to the arm; "
    "shaft vertical at theta1 + theta2 = 270 deg.",
    "v_h is the X component of the head velocity; the ball position is the head's X at impact.",
    "Phase 1 holds the wrist locked with the holding torque computed at every instant; natural release "
    "is where it crosses zero from positive to negative.",
    "Release, torque switches and impact are roots of event functions on the integrator's dense solution; "
    "the integrator restarts at every switch and torque breakpoint.",
    "K4 uses a head mass of 0.205 kg for the Lampsa driver (Table 2-1 has none; Table 2-2 implies it).",
    "Chapter 3's measured torques are not printed: subjects A and B are identified from the fitted rows of "
    "Table 3-2 (docs/subjects.md) and their other numbers are predictions; the subject-like driver golfer's "
    "findings (orderings, sizes) are compared, not its exact numbers.",
    "Chapter 5's virtual golfers use J1h = m a1^2 / 3 (uniform arm) and impact at head X = 0.",
]


@dataclass
class FullReport:
    """What :func:`reproduce_all` produced."""

    out_dir: Path
    chapters: dict[str, ChapterReport]
    reused: list[str]
    animations: dict[str, str]
    seconds: dict[str, float]
    index_html: Path
    report_md: Path
    failures: dict[str, str] = field(default_factory=dict)

    @property
    def outside_tolerance(self) -> list[tuple[str, Comparison]]:
        return [(k, c) for k, r in self.chapters.items() for c in r.comparisons if c.within_tolerance is False]

    @property
    def disagreements(self) -> list[tuple[str, Comparison]]:
        """Rows that disagree with their chapter's data file (outside unexpectedly, or inside where not expected)."""
        return [(k, c) for k, r in self.chapters.items() for c in r.disagreements()]

    def summary(self) -> str:
        """One line: chapters, comparisons, how many fall outside tolerance and whether as documented."""
        comparisons = [c for r in self.chapters.values() for c in r.comparisons]
        return f"{len(self.chapters)} chapters, {agreement_summary(comparisons)}"


def source_fingerprint() -> str:
    """Hash of the package's code and presets: same hash, same results."""
    root = Path(__file__).resolve().parents[1]
    digest = hashlib.sha256()
    for path in sorted(root.rglob("*")):
        if path.suffix in {".py", ".toml"} and "__pycache__" not in path.parts:
            digest.update(str(path.relative_to(root)).encode())
            digest.update(path.read_bytes())
    return digest.hexdigest()


def software_versions() -> dict[str, str]:
    """Versions of Python and of the libraries results depend on."""
    versions = {"python": platform.python_version(), "platform": platform.platform()}
    for name in ("golfswing", "numpy", "scipy", "sympy", "numba", "pandas", "matplotlib", "control", "click"):
        try:
            versions[name] = importlib.metadata.version(name)
        except importlib.metadata.PackageNotFoundError:
            versions[name] = "not installed"
    return versions


def _chapter_animation(chapter: str, path: Path) -> bool:
    """Animate the chapter's representative swing; False where the chapter has none."""
    from golfswing import simulate
    from golfswing.params.presets import preset_names
    from golfswing.visualisation.animation import animate_swing

    presets = set(preset_names())
    if chapter == "ch2":
        result = simulate(preset="lampsa-driver")
    elif chapter == "ch3" and "driver" in presets:
        from golfswing.reproduction.ch3 import PRESET, wrist_action

        result = simulate(preset=PRESET, wrist=wrist_action("positive"))
    elif chapter == "ch4" and "ch4-golfer" in presets:
        from golfswing.params.presets import load_preset
        from golfswing.simulation.normalized import simulate_normalized

        result = simulate_normalized(load_preset("ch4-golfer"))  # type: ignore[arg-type]
    elif chapter == "ch5" and "golfer-h1" in presets:
        result = simulate(preset="golfer-h1", criterion="stance-center")
    else:
        return False
    animate_swing(result, path, frames=48, fps=12)
    return True


def _run_and_stamp(chapter: str, module: str, folder: Path, animations: bool, fingerprint: str) -> float:
    """Run one chapter into ``folder``, animate it, stamp it; the seconds it took (also a worker's task)."""
    start = time.perf_counter()
    stamp = folder / FINGERPRINT_FILE
    if stamp.exists():  # a chapter without its stamp is redone by the next run, whatever else is there
        stamp.unlink()
    report: ChapterReport = importlib.import_module(module).run(folder, progress=False)
    report.write(folder)
    if animations:
        _chapter_animation(chapter, folder / ANIMATION_FILE)
    else:  # an animation left by an earlier run may show other code's swing: link none
        (folder / ANIMATION_FILE).unlink(missing_ok=True)
    atomic_write_text(stamp, fingerprint)
    return time.perf_counter() - start


def _run_in_workers(
    to_run: Sequence[str],
    out: Path,
    workers: int,
    animations: bool,
    fingerprint: str,
    done: Callable[[str, float], None],
) -> None:
    """Run ``to_run`` in ``workers`` fresh processes, calling ``done`` as each chapter finishes.

    Chapters are independent (each writes only its own folder), so the order they finish in changes nothing.
    The workers are spawned, not forked: each imports what its chapter needs, and coverage measurement of
    subprocesses (``patch = subprocess``) sees them.
    """
    import multiprocessing
    from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
    from concurrent.futures.process import BrokenProcessPool

    from golfswing.parallel import deferred_interrupt, ignore_interrupt, stop_pool

    with deferred_interrupt() as interrupted:
        spawn = multiprocessing.get_context("spawn")
        pool = ProcessPoolExecutor(max_workers=workers, mp_context=spawn, initializer=ignore_interrupt)
        try:
            pending = {pool.submit(_run_and_stamp, c, CHAPTERS[c], out / c, animations, fingerprint): c for c in to_run}
            while pending:
                finished, _ = wait(pending, timeout=0.1, return_when=FIRST_COMPLETED)
                if interrupted():
                    raise KeyboardInterrupt
                for future in finished:
                    chapter = pending.pop(future)
                    try:
                        elapsed = future.result()
                    except BrokenProcessPool:
                        raise GolfswingError(
                            f"chapter {chapter}: its worker process died (out of memory, or killed); "
                            "a rerun redoes the chapters that did not finish"
                        ) from None
                    done(chapter, elapsed)
        except BaseException:
            stop_pool(pool)  # Ctrl-C or a failed chapter: the other chapters stop now
            raise
        pool.shutdown(wait=True)  # workers exit normally (a coverage measurement of them is saved)


def reproduce_all(
    out_dir: str | Path,
    chapters: Sequence[str] | None = None,
    force: bool = False,
    progress: bool = False,
    animations: bool = True,
    log: Callable[[str], None] | None = None,
    jobs: int | None = None,
) -> FullReport:
    """Run (or reuse) every chapter's study and write ``index.html`` and ``report.md`` into ``out_dir``.

    ``jobs`` chapters run at once, each in its own process (default: one per available core; 1 runs them
    one after the other in this process).  The results do not depend on it.
    """
    from golfswing.parallel import available_cores

    out = Path(out_dir)
    wanted = list(CHAPTERS) if chapters is None else list(chapters)
    unknown = [c for c in wanted if c not in CHAPTERS]
    if unknown:
        raise GolfswingError(f"chapter {unknown[0]!r}: unknown (expected: {', '.join(CHAPTERS)})")
    if jobs is not None and (isinstance(jobs, bool) or not isinstance(jobs, int) or jobs < 1):
        raise GolfswingError(f"jobs {jobs!r}: must be a whole number >= 1")
    fingerprint = source_fingerprint()
    reports: dict[str, ChapterReport] = {}
    reused: list[str] = []
    gifs: dict[str, str] = {}
    seconds: dict[str, float] = {}
    from tqdm import tqdm

    bar = tqdm(total=len(wanted), desc="reproduce", unit="chapter", disable=not progress)

    def finished(chapter: str, elapsed: float) -> None:
        reports[chapter] = ChapterReport.load(out / chapter)
        seconds[chapter] = elapsed
        bar.set_postfix_str(chapter)
        bar.update()
        if log is not None:
            log(f"{chapter}: {reports[chapter].title} ({'reused' if chapter in reused else f'{elapsed:.1f} s'})")

    for chapter in wanted:
        stamp = out / chapter / FINGERPRINT_FILE
        if (
            not force
            and stamp.is_file()
            and stamp.read_text() == fingerprint
            and (out / chapter / CHAPTER_FILE).is_file()
        ):
            reused.append(chapter)
    to_run = [c for c in wanted if c not in reused]
    workers = min(available_cores() if jobs is None else jobs, len(to_run))
    for chapter in wanted if workers <= 1 else reused:  # one at a time: in the report's order
        if chapter in reused:
            finished(chapter, 0.0)
        else:
            finished(chapter, _run_and_stamp(chapter, CHAPTERS[chapter], out / chapter, animations, fingerprint))
    if workers > 1:
        _run_in_workers(to_run, out, workers, animations, fingerprint, finished)
    bar.close()
    reports = {chapter: reports[chapter] for chapter in wanted}  # the report keeps the chapters' order
    for chapter in wanted:
        if (out / chapter / ANIMATION_FILE).is_file():
            gifs[chapter] = f"{chapter}/{ANIMATION_FILE}"
    versions = software_versions()
    index = atomic_write_text(out / "index.html", render_index(reports, gifs, versions, reused))
    report_md = atomic_write_text(out / "report.md", render_markdown(reports, gifs, versions))
    return FullReport(out, reports, reused, gifs, {c: seconds[c] for c in wanted}, index, report_md)


def _cell(value: object) -> str:
    return html.escape(format_value(value))


#: the row class of each status in index.html (its colour in STYLE)
ROW_CLASSES = {
    WITHIN: "ok",
    OUTSIDE: "bad",
    EXPECTED_OUTSIDE: "expected",
    UNEXPECTEDLY_WITHIN: "bad",
    FINDING_ONLY: "na",
    NO_TOLERANCE: "bad",
}


def _comparison_rows(report: ChapterReport) -> str:
    rows = []
    for c in report.comparisons:
        verdict = f"{c.role}: {c.status}" if c.role else c.status
        rows.append(
            f'<tr class="{ROW_CLASSES[c.status]}"><td>{_cell(c.quantity)}</td><td>{_cell(c.dissertation)}</td>'
            f"<td>{_cell(c.ours)}</td><td>{_cell(c.unit)}</td><td>{c.relative_difference_text}</td>"
            f"<td>{c.tolerance_text}</td><td>{html.escape(verdict)}</td><td>{_cell(c.note_text)}</td></tr>"
        )
    return "\n".join(rows)


LEGEND = (
    "Green: within tolerance; amber: outside, as the chapter's data file expects (the note says why); red: "
    "outside unexpectedly, or within where the data file expects it outside; grey: a finding only (a number "
    "shown for orientation, with the reason it has no tolerance)."
)

STYLE = """
body{font-family:system-ui,sans-serif;max-width:1200px;margin:2em auto;padding:0 1em;color:#222}
table{border-collapse:collapse;margin:1em 0;font-size:0.9em}
td,th{border:1px solid #ccc;padding:3px 8px;text-align:left;vertical-align:top}
th{background:#f0f0f0}
tr.ok td:nth-child(5),tr.ok td:nth-child(7){background:#d9f2d9}
tr.bad td:nth-child(5),tr.bad td:nth-child(7){background:#f8d0d0}
tr.expected td:nth-child(5),tr.expected td:nth-child(7){background:#fbe3b8}
tr.na td:nth-child(5),tr.na td:nth-child(7){background:#f4f4f4}
figure{display:inline-block;margin:0.5em;max-width:48%;vertical-align:top}
figure img{max-width:100%;border:1px solid #ddd}
figcaption{font-size:0.85em;color:#555}
.summary{background:#f7f7fb;border:1px solid #dde;padding:0.5em 1em}
"""


def render_index(
    reports: dict[str, ChapterReport], gifs: dict[str, str], versions: dict[str, str], reused: Sequence[str]
) -> str:
    """The whole report as one HTML page (figures beside it in the chapter folders)."""
    comparisons = [c for r in reports.values() for c in r.comparisons]
    parts = [
        "<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'>",
        "<title>golfswing: reproduction of the dissertation</title>",
        f"<style>{STYLE}</style></head><body>",
        "<h1>golfswing: the dissertation reproduced</h1>",
        f"<p class='summary'>{len(reports)} chapters, {html.escape(agreement_summary(comparisons))}. "
        f"{LEGEND}</p>",
        "<ul>" + "".join(f"<li><a href='#{k}'>{html.escape(section_heading(k, r.title))}</a></li>"
                         for k, r in reports.items())
        + "<li><a href='#decisions'>Modelling decisions</a></li><li><a href='#versions'>Software</a></li></ul>",
    ]  # fmt: skip
    for key, report in reports.items():
        parts.append(f"<section id='{key}'><h2>{html.escape(section_heading(key, report.title))}</h2>")
        if key in reused:
            parts.append("<p><em>Reused from a previous run with the same inputs.</em></p>")
        parts.append(f"<p><a href='{key}/report.md'>{key}/report.md</a></p>")
        if report.comparisons:
            parts.append(
                "<table class='comparison'><tr><th>quantity</th><th>dissertation</th><th>ours</th><th>unit</th>"
                "<th>rel. diff</th><th>tolerance</th><th>verdict</th><th>note</th></tr>"
                + _comparison_rows(report)
                + "</table>"
            )
        if key in gifs:
            parts.append(f"<figure><img src='{gifs[key]}' alt='{key} swing animation'>"
                         f"<figcaption>{report.name}: animated swing</figcaption></figure>")  # fmt: skip
        for fig in report.figures:
            parts.append(f"<figure><img src='{key}/{html.escape(fig.filename)}' alt='{html.escape(fig.caption)}'>"
                         f"<figcaption>{html.escape(fig.caption)}</figcaption></figure>")  # fmt: skip
        for name, table in report.tables.items():
            parts.append(f"<h3>{html.escape(name)}</h3><p><a href='{key}/{name}.csv'>CSV</a> · "
                         f"<a href='{key}/{name}.parquet'>Parquet</a> ({len(table)} rows)</p>")  # fmt: skip
            parts.append(table.head(25).to_html(index=False, classes="data", float_format=lambda v: f"{v:.6g}"))
        if report.decisions:
            parts.append("<h3>Decisions</h3><ul>" + "".join(f"<li>{html.escape(d)}</li>" for d in report.decisions)
                         + "</ul>")  # fmt: skip
        if report.notes:
            parts.append("<h3>Notes</h3><ul>" + "".join(f"<li>{html.escape(n)}</li>" for n in report.notes) + "</ul>")
        parts.append("</section>")
    parts.append("<section id='decisions'><h2>Modelling decisions</h2><ul>")
    parts += [f"<li>{html.escape(d)}</li>" for d in DECISIONS]
    parts.append("</ul></section><section id='versions'><h2>Software</h2><table>")
    parts += [f"<tr><th>{html.escape(k)}</th><td>{html.escape(v)}</td></tr>" for k, v in versions.items()]
    parts.append("</table></section></body></html>")
    return "\n".join(parts)


def render_markdown(reports: dict[str, ChapterReport], gifs: dict[str, str], versions: dict[str, str]) -> str:
    """All chapters' report.md in one file, links pointing into the chapter folders."""
    comparisons = [c for r in reports.values() for c in r.comparisons]
    lines = [
        "# golfswing: the dissertation reproduced",
        "",
        f"{len(reports)} chapters, {agreement_summary(comparisons)}.",
    ]
    lines += ["", LEGEND, ""]
    for key, report in reports.items():
        text = report.markdown()
        text = text.replace("](", f"]({key}/").replace(f"]({key}/http", "](http")
        text = "#" + text  # the chapter's title one level under this file's
        lines += [text, ""]
        if key in gifs:
            lines += [f"![{chapter_name(key)} swing animation]({gifs[key]})", ""]
    lines += ["# Modelling decisions", ""] + [f"- {d}" for d in DECISIONS] + ["", "# Software", ""]
    lines += [f"- {k}: {v}" for k, v in versions.items()]
    return "\n".join(lines) + "\n"
