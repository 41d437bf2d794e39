"""Targeted mutation runs with mutmut, one module against the tests that exercise it (docs/testing.md).

mutmut reads its scope and its test selection from ``[tool.mutmut]`` in ``pyproject.toml``; the whole scope
against the whole suite takes hours on two shared cores. This script copies the checkout into
``mutation-runs/NAME/`` (git-ignored), narrows the copy's ``only_mutate`` to one module and its test selection to
that module's tests (without the slow ones), and runs ``mutmut run`` there under ``nice``. A second run of the
same module keeps the results of the first: it copies the tests again, reruns the survivors (mutmut notices new
or changed tests) and reports. The equivalent mutants, each with the reason no input tells it from the original,
are listed in ``tests/data/mutation_equivalent.toml``; the score is killed / (run - equivalent).

Usage (from the repository root, with the ``mutation`` extra installed)::

    python tools/mutation.py list                      # the modules and their test selections
    python tools/mutation.py run controller            # run (or continue) one module's mutants
    python tools/mutation.py run profiles --exclude tests/test_profiles.py  # the score before a new test file
    python tools/mutation.py run controller --survivors  # rerun the survivors only (after new tests)
    python tools/mutation.py report [NAME ...]         # per module: total, run, killed, survived, equivalent, score
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
RUNS = ROOT / "mutation-runs"
EQUIVALENT_FILE = ROOT / "tests" / "data" / "mutation_equivalent.toml"

# module to mutate -> the tests that exercise it (fast: a module's mutants run in minutes)
MODULES: dict[str, tuple[tuple[str, ...], list[str]]] = {
    "controller": (
        ("src/golfswing/robot/controller.py",),
        ["tests/test_robot_controller.py", "tests/test_robot_faults.py", "tests/test_robot_controller_strength.py"],
    ),
    "profiles": (
        ("src/golfswing/actuation/profiles.py",),
        ["tests/test_profiles.py", "tests/test_python_api.py", "tests/test_phase_plan.py"],
    ),
    "schema": (
        ("src/golfswing/params/schema.py",),
        ["tests/test_params_schema.py", "tests/test_presets.py"],
    ),
    "models": (
        ("src/golfswing/models/base.py", "src/golfswing/models/rigid.py"),
        [
            "tests/test_models_base.py",
            "tests/test_rigid_invariants.py",
            "tests/test_model_contract.py::test_stopper_impulse_conserves_momentum_and_dissipates[rigid]",
            "tests/test_model_contract.py::test_stopper_impulse_conserves_momentum_and_dissipates[triple]",
        ],
    ),
    "criteria": (
        ("src/golfswing/analysis/criteria.py", "src/golfswing/analysis/energy.py"),
        ["tests/test_criteria_energy.py", "tests/test_rigid_reference.py"],
    ),
}

_IGNORED = shutil.ignore_patterns(".venv", ".git", "mutants", "mutation-runs", "__pycache__", "*.pyc", ".hypothesis")


def _scratch(name: str, exclude: list[str]) -> Path:
    """The module's copy of the checkout, with ``[tool.mutmut]`` narrowed; tests and docs copied afresh."""
    modules, tests = MODULES[name]
    tests = [test for test in tests if (ROOT / test.split("::")[0]).exists() and test not in exclude]
    work = RUNS / name
    if not work.exists():
        shutil.copytree(ROOT, work, ignore=_IGNORED)
    else:  # the tests may have grown since the last run; the source must not have changed (delete the run then)
        for folder in ("tests", "docs", "examples"):
            shutil.copytree(ROOT / folder, work / folder, ignore=_IGNORED, dirs_exist_ok=True)
        for module in modules:
            if (ROOT / module).read_bytes() != (work / module).read_bytes():
                sys.exit(f"{module} changed since mutation-runs/{name} was made: delete that folder and run again")
    text = (ROOT / "pyproject.toml").read_text(encoding="utf-8")
    text = re.sub(r"(?ms)^only_mutate = \[.*?^\]", f"only_mutate = {json.dumps(list(modules))}", text)
    text = re.sub(
        r"(?m)^pytest_add_cli_args = .*$", 'pytest_add_cli_args = ["-p", "no:cacheprovider", "-m", "not slow"]', text
    )
    text = re.sub(
        r"(?m)^pytest_add_cli_args_test_selection = .*$",
        f"pytest_add_cli_args_test_selection = {json.dumps(tests)}",
        text,
    )
    (work / "pyproject.toml").write_text(text, encoding="utf-8")
    return work


def _statuses(name: str) -> dict[str, str]:
    """mutant name -> its latest verdict (killed, survived, no tests, timeout, not checked, ...) in this folder.

    mutmut forgets the verdicts of the mutants whose tests changed when it reruns only the survivors; the
    verdicts are therefore also kept in ``results.json``, and a mutant not checked in the last run keeps its
    last verdict there.
    """
    from mutmut.stats import status_by_exit_code

    record = RUNS / name / "results.json"
    statuses: dict[str, str] = json.loads(record.read_text(encoding="utf-8")) if record.exists() else {}
    for module in MODULES[name][0]:
        meta = RUNS / name / "mutants" / (module + ".meta")
        if meta.exists():
            for key, code in json.loads(meta.read_text(encoding="utf-8"))["exit_code_by_key"].items():
                status = status_by_exit_code[code]
                if status != "not checked" or key not in statuses:
                    statuses[key] = status
    if (RUNS / name).exists():
        record.write_text(json.dumps(statuses, indent=0, ensure_ascii=False), encoding="utf-8")
    return statuses


def _equivalent(name: str) -> dict[str, str]:
    data = tomllib.loads(EQUIVALENT_FILE.read_text(encoding="utf-8")) if EQUIVALENT_FILE.exists() else {}
    return {key: why for key, why in data.get(name, {}).items()}


def run(name: str, survivors: bool, children: int, exclude: list[str]) -> None:
    work = _scratch(name, exclude)
    names: list[str] = []
    _statuses(name)  # keep the verdicts so far
    if survivors:
        names = [key for key, status in _statuses(name).items() if status in ("survived", "no tests")]
        if not names:
            print(f"{name}: no survivors to rerun")
            return
    command = ["nice", "-n", "15", sys.executable, "-m", "mutmut", "run", "--max-children", str(children), *names]
    subprocess.run(command, cwd=work, check=False, env={**os.environ, "PYTHONDONTWRITEBYTECODE": "1"})
    report([name])


def report(names: list[str]) -> None:
    print(f"{'module':<12}{'total':>7}{'run':>6}{'killed':>8}{'survived':>10}{'equiv.':>8}{'score':>9}")
    killed_all = nonequivalent_all = 0
    for name in names or list(MODULES):
        if name not in MODULES:
            sys.exit(f"unknown module {name!r}; known: {', '.join(MODULES)}")
        statuses = _statuses(name)
        equivalent = _equivalent(name)
        unknown = sorted(set(equivalent) - set(statuses))
        if unknown and statuses:
            print(f"  {name}: listed as equivalent but not a mutant of this run: {', '.join(unknown)}")
        ran = {key: status for key, status in statuses.items() if status not in ("not checked", "skipped")}
        killed = sum(status in ("killed", "timeout") for status in ran.values())
        # a mutant no selected test reaches is not killed: it counts as a survivor
        survived = [key for key, status in ran.items() if status in ("survived", "no tests")]
        equiv = [key for key in ran if key in equivalent]
        nonequivalent = len(ran) - len(equiv)
        score = f"{100 * killed / nonequivalent:.1f} %" if nonequivalent else "-"
        print(f"{name:<12}{len(statuses):>7}{len(ran):>6}{killed:>8}{len(survived):>10}{len(equiv):>8}{score:>9}")
        by_function: dict[str, list[str]] = {}
        for key in survived:
            if key not in equivalent:
                function, _, number = key.rpartition("__mutmut_")
                by_function.setdefault(function, []).append(number)
        for function, numbers in by_function.items():
            print(f"    survived, not equivalent: {function} {', '.join(numbers)}")
        for key in sorted(set(equivalent) & {k for k, s in ran.items() if s in ("killed", "timeout")}):
            print(f"    listed as equivalent but {ran[key]}: {key}")
        odd = sorted({status for status in ran.values()} - {"killed", "timeout", "survived", "no tests"})
        for status in odd:
            print(f"    {status}: {sum(s == status for s in ran.values())}")
        killed_all += killed
        nonequivalent_all += nonequivalent
    if nonequivalent_all:
        print(f"{'all':<12}{'':>7}{'':>6}{killed_all:>8}{'':>10}{'':>8}{100 * killed_all / nonequivalent_all:>7.1f} %")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    sub.add_parser("list")
    run_parser = sub.add_parser("run")
    run_parser.add_argument("name", choices=list(MODULES))
    run_parser.add_argument("--survivors", action="store_true", help="rerun the survivors only")
    run_parser.add_argument("--children", type=int, default=2, help="parallel mutants (default 2)")
    run_parser.add_argument(
        "--exclude", action="append", default=[], metavar="TEST", help="leave a test file out (the score before it)"
    )
    report_parser = sub.add_parser("report")
    report_parser.add_argument("names", nargs="*", help="modules (default: all)")
    args = parser.parse_args()
    if args.command == "list":
        for name, (modules, tests) in MODULES.items():
            print(f"{name:<12}{' '.join(modules)}\n{'':<12}{' '.join(tests)}")
    elif args.command == "run":
        run(args.name, args.survivors, args.children, args.exclude)
    else:
        report(args.names)


if __name__ == "__main__":
    main()
