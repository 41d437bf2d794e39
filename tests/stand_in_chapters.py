"""Stand-in chapters that a spawned worker process can import (tests/test_cli_reproduce.py, ``--jobs``)."""

from __future__ import annotations

import os
from pathlib import Path

import pandas as pd

from golfswing import simulate
from golfswing.errors import GolfswingError
from golfswing.reproduction import ChapterReport, Comparison


def run(out_dir: Path, progress: bool = False) -> ChapterReport:
    """One real NW swing as the chapter's only comparison, the process that ran it as its table; "bad" fails."""
    if Path(out_dir).name == "bad":
        raise GolfswingError("stand-in chapter bad: fails on purpose")
    swing = simulate(preset="lampsa-driver")
    row = Comparison("NW v_h, maximum criterion", 47.0741, swing.head_speed, "m/s", tolerance=5e-4)
    return ChapterReport(Path(out_dir).name, "stand-in chapter", comparisons=[row],
                         tables={"process": pd.DataFrame({"pid": [os.getpid()]})})  # fmt: skip
