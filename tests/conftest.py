"""Shared fixtures: the reference parameters and a CLI runner that mimics the shell."""

from __future__ import annotations

import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest

from golfswing import load_preset
from golfswing.models import RigidDoublePendulum
from golfswing.params import RigidParams


@pytest.fixture(scope="session")
def lampsa() -> RigidParams:
    params = load_preset("lampsa-driver")
    assert isinstance(params, RigidParams)
    return params


@pytest.fixture(scope="session")
def rigid_model(lampsa: RigidParams) -> RigidDoublePendulum:
    return RigidDoublePendulum(lampsa)


@dataclass(frozen=True)
class Completed:
    code: int
    stdout: str
    stderr: str


def run_cli(*args: str, cwd: Path | None = None) -> Completed:
    """Run ``golfswing ARGS`` in a fresh interpreter, as a user's shell would."""
    proc = subprocess.run(
        [sys.executable, "-m", "golfswing", *args], capture_output=True, text=True, cwd=cwd, timeout=600
    )
    return Completed(proc.returncode, proc.stdout, proc.stderr)


@pytest.fixture()
def cli():
    return run_cli
