"""``golfswing reproduce``: one chapter, the whole report, reuse, --force, --no-animations, --quiet.

The chapters themselves run in full elsewhere (test_reproduction_*, the chapter tests); here a stand-in
plays chapter ch4 (one real swing and one comparison, a fraction of a second) and a stand-in records the
animations asked for, so the command's own logic is what is tested and it stays fast.
"""

from __future__ import annotations

import sys
import types
from pathlib import Path

import pandas as pd
import pytest

from golfswing import simulate
from golfswing.reproduction import CHAPTERS, ChapterReport, Comparison
from golfswing.reproduction.dissertation import load_chapter_data
from golfswing.reproduction.full import ANIMATION_FILE, FINGERPRINT_FILE
from golfswing.reproduction.report import CHAPTER_FILE, format_value

NW_HEAD_SPEED = float(load_chapter_data("ch2").dissertation("NW_head_speed_m_s"))  # m/s, section 2.3


class StandIn:
    """Chapter ch4 played by one NW swing; records every run and every animation made."""

    def __init__(self) -> None:
        self.runs: list[Path] = []
        self.animations: list[Path] = []
        self.head_speed = simulate(preset="lampsa-driver").head_speed

    def run(self, out_dir: Path, progress: bool = False) -> ChapterReport:
        self.runs.append(Path(out_dir))
        swing = simulate(preset="lampsa-driver")
        row = Comparison("NW v_h, maximum criterion", NW_HEAD_SPEED, swing.head_speed, "m/s", tolerance=5e-4)
        return ChapterReport("ch4", "stand-in chapter", comparisons=[row], tables={"impact": pd.DataFrame([
            swing.to_dict()["impact"]])})  # fmt: skip

    def animate(self, chapter: str, path: Path) -> bool:
        self.animations.append(path)
        path.write_bytes(b"GIF89a")  # what the index links is all that matters here
        return True


@pytest.fixture()
def chapter(monkeypatch) -> StandIn:
    stand_in = StandIn()
    module = types.ModuleType("golfswing_test_stand_in_chapter")
    module.run = stand_in.run  # type: ignore[attr-defined]
    monkeypatch.setitem(sys.modules, module.__name__, module)
    for key in list(CHAPTERS):
        monkeypatch.delitem(CHAPTERS, key)
    monkeypatch.setitem(CHAPTERS, "ch4", module.__name__)
    monkeypatch.setattr("golfswing.reproduction.full._chapter_animation", stand_in.animate)
    return stand_in


def lines(text: str) -> list[str]:
    return text.strip().splitlines()


@pytest.mark.cli("reproduce CHAPTER", "reproduce --out")
def test_one_chapter_is_written_into_out_and_summarised(invoke, chapter, tmp_path):
    out = tmp_path / "ch4-only"
    done = invoke("reproduce", "ch4", "--out", out)
    assert done.code == 0, done.stderr
    assert chapter.runs == [out] and chapter.animations == []  # one chapter: its report only
    [line] = lines(done.stdout)
    assert line.startswith(f"ch4: wrote {out / 'report.md'} (1 comparisons, 0 outside tolerance")
    assert line.endswith(", 0 figures)")
    text = (out / "report.md").read_text()
    assert f"| {format_value(NW_HEAD_SPEED)} | {format_value(chapter.head_speed)} | m/s |" in text
    assert ChapterReport.load(out).comparisons[0].ours == chapter.head_speed
    assert (out / "impact.csv").is_file() and (out / CHAPTER_FILE).is_file()
    unknown = invoke("reproduce", "ch9", "--out", tmp_path / "nowhere")
    assert unknown.code == 2 and "ch9" in unknown.stderr and "ch4" in unknown.stderr
    assert len(lines(unknown.stderr)) == 1 and not (tmp_path / "nowhere").exists()


@pytest.mark.cli("reproduce", "reproduce --force", "reproduce --no-animations", "reproduce --quiet")
def test_the_whole_report_reuses_forces_and_leaves_out_animations(invoke, chapter, tmp_path):
    folder = tmp_path / "ch4"
    summary = f"wrote {tmp_path / 'index.html'} and {tmp_path / 'report.md'}: 1 chapters, 1 comparisons, 0 outside"

    first = invoke("reproduce", "--out", tmp_path)
    assert first.code == 0, first.stderr
    assert chapter.runs == [folder] and chapter.animations == [folder / ANIMATION_FILE]
    log, last = lines(first.stdout)
    assert log.startswith("ch4: stand-in chapter (") and log.endswith(" s)") and last.startswith(summary)
    page = (tmp_path / "index.html").read_text()
    assert f"ch4/{ANIMATION_FILE}" in page and format_value(chapter.head_speed) in page

    # same code, same presets: the finished chapter is read back, not run, and its animation kept
    again = invoke("reproduce", "--out", tmp_path)
    assert chapter.runs == [folder] and len(chapter.animations) == 1
    assert lines(again.stdout)[0] == "ch4: stand-in chapter (reused)" and lines(again.stdout)[1].startswith(summary)
    page = (tmp_path / "index.html").read_text()
    assert "Reused from a previous run" in page and f"ch4/{ANIMATION_FILE}" in page

    # --force runs it again; --no-animations makes none and links none (an earlier one would be stale)
    forced = invoke("reproduce", "--out", tmp_path, "--force", "--no-animations")
    assert forced.code == 0, forced.stderr
    assert chapter.runs == [folder, folder] and len(chapter.animations) == 1
    assert lines(forced.stdout)[0].endswith(" s)")
    page = (tmp_path / "index.html").read_text()
    assert ANIMATION_FILE not in page and "Reused" not in page
    assert not (folder / ANIMATION_FILE).exists()

    # other code (a changed fingerprint) runs the chapter again without --force; --quiet prints the summary only
    (folder / FINGERPRINT_FILE).write_text("other code")
    quiet = invoke("reproduce", "--out", tmp_path, "--quiet")
    assert chapter.runs == [folder] * 3 and len(chapter.animations) == 2
    [line] = lines(quiet.stdout)
    assert line.startswith(summary) and quiet.stderr == ""


@pytest.fixture()
def importable_chapters(monkeypatch) -> None:
    """Chapters ch4, shot and bad played by a module a spawned worker can import (tests/stand_in_chapters.py)."""
    for key in list(CHAPTERS):
        monkeypatch.delitem(CHAPTERS, key)
    for key in ("ch4", "shot", "bad"):
        monkeypatch.setitem(CHAPTERS, key, "stand_in_chapters")


@pytest.mark.cli("reproduce --jobs")
def test_chapters_in_worker_processes_give_the_report_of_one_process(invoke, importable_chapters, tmp_path):
    import os

    from golfswing.reproduction.full import reproduce_all

    del CHAPTERS["bad"]  # the fixture restores it
    serial = reproduce_all(tmp_path / "serial", chapters=["ch4", "shot"], animations=False, jobs=1)
    done = invoke("reproduce", "--out", tmp_path / "parallel", "--jobs", "2", "--no-animations")
    assert done.code == 0, done.stderr
    parallel = ChapterReport.load(tmp_path / "parallel" / "ch4"), ChapterReport.load(tmp_path / "parallel" / "shot")
    for one, other in zip(serial.chapters.values(), parallel, strict=True):
        assert [(c.quantity, c.ours) for c in one.comparisons] == [(c.quantity, c.ours) for c in other.comparisons]
    pids = {int(pd.read_csv(tmp_path / "parallel" / c / "process.csv")["pid"][0]) for c in ("ch4", "shot")}
    assert os.getpid() not in pids and len(pids) == 2  # each chapter in its own worker, none here
    assert {int(r.tables["process"]["pid"][0]) for r in serial.chapters.values()} == {os.getpid()}
    page = (tmp_path / "parallel" / "index.html").read_text()
    assert page.index("ch4") < page.index("shot")  # the report keeps the chapters' order, not the finishing one
    assert invoke("reproduce", "--out", tmp_path / "x", "--jobs", "0").code == 2


def test_a_failing_chapter_in_a_worker_stops_the_run_with_its_message(importable_chapters, tmp_path):
    from golfswing.errors import GolfswingError
    from golfswing.reproduction.full import FINGERPRINT_FILE, reproduce_all

    with pytest.raises(GolfswingError, match="stand-in chapter bad: fails on purpose"):
        reproduce_all(tmp_path, chapters=["ch4", "bad"], animations=False, jobs=2)
    assert not (tmp_path / "index.html").exists() and not (tmp_path / "bad" / FINGERPRINT_FILE).exists()
