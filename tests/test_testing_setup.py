"""The test set-up itself: CI runs the README's test command, with the coverage floor docs/testing.md states."""

from __future__ import annotations

import re
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _pytest_arguments(text: str) -> list[list[str]]:
    """The arguments after ``python -m pytest`` in each line of ``text`` that runs it."""
    return [match.group(1).split() for match in re.finditer(r"python -m pytest([^\n`]*)", text)]


def test_ci_runs_the_readme_test_command_with_the_coverage_floor():
    readme = _pytest_arguments((ROOT / "README.md").read_text())
    ci = _pytest_arguments((ROOT / ".ci" / "run").read_text())
    assert len(ci) == 1, ci
    assert ci[0] in readme, f"CI runs pytest {' '.join(ci[0])}; the README says {readme}"
    assert {"--cov", "--cov-append", "--cov-fail-under=90"} <= set(ci[0])
    assert {"-n", "--dist", "loadfile"} <= set(ci[0])  # a worker per core, each test file in one worker


def test_coverage_measures_the_package_without_its_generated_code():
    config = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["coverage"]
    assert config["run"]["source"] == ["golfswing"]
    assert "*/golfswing/models/generated/*" in config["run"]["omit"]
    generated = ROOT / "src" / "golfswing" / "models" / "generated"
    assert sorted(p.name for p in generated.glob("*_eom.py")), "the generated modules moved"
    # the numba kernels are excluded by their decorator: every jitted function outside generated/ is one
    kernel = re.compile(config["report"]["exclude_also"][0], re.MULTILINE)
    for path in (ROOT / "src" / "golfswing").rglob("*.py"):
        if "generated" in path.parts:
            continue
        text = path.read_text()
        decorated = len(re.findall(r"^@(?:numba\.)?njit\b", text, re.MULTILINE))
        assert len(kernel.findall(text)) == decorated, path


def test_the_hypothesis_profiles_are_registered_and_ci_is_the_default():
    from hypothesis import settings

    ci, thorough = settings.get_profile("ci"), settings.get_profile("thorough")
    assert ci.derandomize and ci.database is None and ci.deadline is None
    assert not thorough.derandomize and thorough.max_examples >= 1000
