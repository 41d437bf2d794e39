"""Where the examples write their files: the folder given as the first argument, else ./example-output."""

from __future__ import annotations

import sys
from pathlib import Path


def output_dir() -> Path:
    folder = Path(sys.argv[1]) if len(sys.argv) > 1 else Path("example-output")
    folder.mkdir(parents=True, exist_ok=True)
    return folder
