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
    python tools/mutation.py run sample --sample 200 --seed 1  # a stratified random sample of the modules not run
    python tools/mutation.py run controller --sample 60 --seed 1  # a sample of one module's mutants
    python tools/mutation.py report sample             # the sample's estimate per folder and overall, 95 % interval
    python tools/mutation.py verify sample KEY TEST... # a new test against one survivor; its verdict is kept

A sample (``--sample N``) estimates the score where running every mutant takes too long: random mutant selection
is a standard way to cut the cost of mutation analysis (Wong & Mathur, "Reducing the cost of mutation testing: an
empirical study", J. Systems and Software 31(3):185-196, 1995), and Zhang, Hou, Hu, Xie & Mei ("Is operator-based
mutant selection superior to random mutant selection?", ICSE 2010, pp. 435-444) found it no worse than selecting
mutants by operator. The strata are the modules: each gets a share of N proportional to its mutant count, at least
``--min-per-module``, its mutants shuffled by a generator seeded with the seed and the module's name, and the
first of them taken, so a larger N with the same seed extends the sample rather than drawing a new one.
"""

from __future__ import annotations

import argparse
import fnmatch
import json
import math
import os
import random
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

# the sample: every module of [tool.mutmut]'s scope that no entry above covers, against the suite's fast tests
# that run in the test's own process (the CLI's subprocess tests, browsers, Dask and the report reach no mutant)
SAMPLE = "sample"
SAMPLE_TESTS_LEFT_OUT = (
    "tests/test_cli_coverage.py",
    "tests/test_docstrings.py",
    "tests/test_examples.py",
    "tests/test_explorer_browser.py",
    "tests/test_explorer_state.py",
    "tests/test_fuzz.py",
    "tests/test_interrupt.py",
    "tests/test_mutation_sample.py",
    "tests/test_report_browser.py",
    "tests/test_report_full.py",
    "tests/test_reproduction_full_run.py",
    "tests/test_startup.py",
    "tests/test_study_engines.py",
    "tests/test_testing_setup.py",
)

# tests that cannot pass on mutmut's copy of the source: the manifest test hashes the derivation's source files,
# which mutmut rewrites (with the mutants in them) even when no mutant is active
DESELECTED = {
    SAMPLE: ("--deselect", "tests/test_codegen.py::test_manifest_matches_the_sources_and_the_committed_files"),
}

# slow tests an entry runs all the same, because they are the only tests that reach some of its functions: the
# code generator's text (its 905 mutants) is compared verbatim only by the regeneration test, and the optimizer's
# shoulder-torque and triple-model paths only by two slow solves. mutmut runs a mutant's tests fastest first and
# stops at the first failure, so a slow test runs only for the mutants the fast ones leave alive.
SLOW_INCLUDED = {
    SAMPLE: (
        "tests/test_codegen.py::test_regenerating_gives_the_committed_text",
        "tests/test_optimal.py::test_the_shoulder_as_a_control_does_at_least_as_well_as_the_presets_constant_torque",
        "tests/test_triple_model.py::test_the_optimizer_solves_it_through_its_casadi_form",
    ),
}


def _slow_left_out(work: Path, tests: list[str], included: tuple[str, ...]) -> list[str]:
    """``--deselect`` arguments for the selection's slow tests but ``included`` (``-m "not slow"`` if none is)."""
    if not included:
        return ["-m", "not slow"]
    command = [sys.executable, "-m", "pytest", "--collect-only", "-q", "-p", "no:cacheprovider", "-m", "slow", *tests]
    listed = subprocess.run(command, cwd=work, capture_output=True, text=True, check=False).stdout.splitlines()
    slow = [line.strip() for line in listed if "::" in line]
    missing = sorted(set(included) - set(slow))
    if missing:
        sys.exit(f"not slow tests of the selection: {', '.join(missing)}")
    return [argument for test in slow if test not in included for argument in ("--deselect", test)]


def _scope() -> list[str]:
    """The source files ``[tool.mutmut]`` mutates (its ``only_mutate`` minus ``do_not_mutate``), sorted."""
    config = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["tool"]["mutmut"]
    files = sorted(path.relative_to(ROOT).as_posix() for path in (ROOT / "src").rglob("*.py"))
    return [
        path
        for path in files
        if any(fnmatch.fnmatch(path, pattern) for pattern in config["only_mutate"])
        and not any(fnmatch.fnmatch(path, pattern) for pattern in config.get("do_not_mutate", []))
    ]


def _sample_entry() -> tuple[tuple[str, ...], list[str]]:
    covered = {module for name, (modules, _) in MODULES.items() if name != SAMPLE for module in modules}
    tests = sorted(
        path.relative_to(ROOT).as_posix()
        for path in (ROOT / "tests").glob("test_*.py")
        if path.relative_to(ROOT).as_posix() not in SAMPLE_TESTS_LEFT_OUT
    )
    return tuple(module for module in _scope() if module not in covered), tests


MODULES[SAMPLE] = _sample_entry()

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
    slow = _slow_left_out(work, tests, SLOW_INCLUDED.get(name, ()))
    arguments = ["-p", "no:cacheprovider", *slow, *DESELECTED.get(name, ())]
    text = re.sub(r"(?m)^pytest_add_cli_args = .*$", f"pytest_add_cli_args = {json.dumps(arguments)}", text)
    text = re.sub(
        r"(?m)^pytest_add_cli_args_test_selection = .*$",
        f"pytest_add_cli_args_test_selection = {json.dumps(tests)}\n"
        # the two runs of the whole selection (which tests reach which function; the clean run) in two processes
        'pytest_add_cli_args_stats_run = ["-n", "2", "--dist", "loadfile"]\n'
        'pytest_add_cli_args_clean_run = ["-n", "2", "--dist", "loadfile"]',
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


_GENERATE = (
    "import os, mutmut.__main__ as m; m.config(); os.makedirs(m.get_mutants_dir(), exist_ok=True); "
    "m.copy_src_dir(); m.copy_also_copy_files(); m.setup_source_paths(); m.create_mutants(2)"
)


def _mutants_by_module(name: str) -> dict[str, list[str]]:
    """module file -> its mutants' names, generating the mutants in the scratch copy if need be (no test runs)."""
    work = RUNS / name
    modules = MODULES[name][0]
    if not all((work / "mutants" / (module + ".meta")).exists() for module in modules):
        subprocess.run([sys.executable, "-c", _GENERATE], cwd=work, check=True, capture_output=True)
    by_module = {}
    for module in modules:
        meta = json.loads((work / "mutants" / (module + ".meta")).read_text(encoding="utf-8"))
        by_module[module] = sorted(meta["exit_code_by_key"])
    return by_module


def draw_sample(by_module: dict[str, list[str]], size: int, seed: int, minimum: int) -> dict[str, list[str]]:
    """A stratified random sample: per module (stratum) a share of ``size`` proportional to its mutant count, at
    least ``minimum`` (or all it has). Each module's mutants are shuffled by a generator seeded with ``seed`` and
    the module's name and the first taken, so the sample of a larger ``size`` contains that of a smaller one."""
    total = sum(len(keys) for keys in by_module.values())
    sample = {}
    for module, keys in by_module.items():
        share = min(len(keys), max(minimum, round(size * len(keys) / total))) if total else 0
        shuffled = sorted(keys)
        random.Random(f"{seed}:{module}").shuffle(shuffled)
        sample[module] = shuffled[:share]
    return sample


# mutmut with its clean run (the selected tests on the unmutated code, before the mutants) skipped: the stats
# run, which precedes it, has run the same tests on the same code and stops if one fails
_WITHOUT_CLEAN_RUN = (
    "import sys; from mutmut.workers import isolation as i; "
    "[setattr(c, 'run_clean_tests', lambda s, tests: 0) for c in (i.ForkRunner, i.SpawnRunner, i.ForkServerRunner)]; "
    "from mutmut.__main__ import cli; sys.argv[0] = 'mutmut'; cli()"
)


def run(
    name: str,
    survivors: bool,
    children: int,
    exclude: list[str],
    sample: int = 0,
    seed: int = 0,
    minimum: int = 2,
    clean_run: bool = True,
) -> None:
    work = _scratch(name, exclude)
    names: list[str] = []
    statuses = _statuses(name)  # keep the verdicts so far
    if sample:
        drawn = draw_sample(_mutants_by_module(name), sample, seed, minimum)
        record = {"seed": seed, "size": sample, "minimum": minimum, "modules": drawn}
        (work / "sample.json").write_text(json.dumps(record, indent=1), encoding="utf-8")
        names = [key for keys in drawn.values() for key in keys if statuses.get(key, "not checked") == "not checked"]
        print(f"{name}: sample of {sum(map(len, drawn.values()))} mutants, {len(names)} not run yet")
        if not names:
            report([name])
            return
    if survivors:
        before = work / "results-before.json"
        if not before.exists():  # the verdicts with the tests as they were: the score "before"
            shutil.copy(work / "results.json", before)
        names = [key for key, status in _statuses(name).items() if status in ("survived", "no tests")]
        if not names:
            print(f"{name}: no survivors to rerun")
            return
    mutmut = ["-c", _WITHOUT_CLEAN_RUN] if not clean_run else ["-m", "mutmut"]
    command = ["nice", "-n", "15", sys.executable, *mutmut, "run", "--max-children", str(children), *names]
    subprocess.run(command, cwd=work, check=False, env={**os.environ, "PYTHONDONTWRITEBYTECODE": "1"})
    report([name])


def verify(name: str, key: str, tests: list[str]) -> None:
    """Run ``tests`` (node ids) with mutant ``key`` active, as mutmut runs a mutant, and keep the verdict.

    Much cheaper than mutmut's rerun of the survivors, which first collects again which tests of every changed
    test file reach which function: the new test that should kill a survivor runs against it alone. The
    verdicts before the first ``verify`` stay in ``results-before.json`` (the score "before")."""
    work = RUNS / name
    statuses = _statuses(name)
    if key not in statuses:
        sys.exit(f"{key}: not a mutant of mutation-runs/{name}")
    before = work / "results-before.json"
    if not before.exists():
        shutil.copy(work / "results.json", before)
    shutil.copytree(ROOT / "tests", work / "mutants" / "tests", ignore=_IGNORED, dirs_exist_ok=True)
    env = {**os.environ, "MUTANT_UNDER_TEST": key, "PYTHONPATH": str(work / "mutants" / "src")}
    command = ["nice", "-n", "15", sys.executable, "-m", "pytest", "-x", "-q", "-p", "no:cacheprovider", *tests]
    code = subprocess.run(command, cwd=work / "mutants", env=env, capture_output=True, check=False).returncode
    if code not in (0, 1):
        sys.exit(f"{key}: pytest exited {code} (not a test verdict)")
    statuses[key] = "killed" if code == 1 else "survived"
    (work / "results.json").write_text(json.dumps(statuses, indent=0, ensure_ascii=False), encoding="utf-8")
    for module in MODULES[name][0]:  # mutmut's own record too, which _statuses reads first
        meta = work / "mutants" / (module + ".meta")
        data = json.loads(meta.read_text(encoding="utf-8")) if meta.exists() else {}
        if key in data.get("exit_code_by_key", {}):
            data["exit_code_by_key"][key] = code
            meta.write_text(json.dumps(data), encoding="utf-8")
    print(f"{statuses[key]}: {key}")


def wilson(killed: float, n: float, z: float = 1.96) -> tuple[float, float]:
    """Wilson's score interval for a binomial proportion (Wilson, JASA 22:209-212, 1927), at 95 % for z = 1.96;
    unlike the normal approximation it stays inside [0, 1] and has a width when every mutant is killed."""
    if n <= 0:
        return 0.0, 1.0
    p = killed / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return max(0.0, centre - half), min(1.0, centre + half)


def stratified_estimate(strata: list[tuple[int, list[tuple[bool, bool]]]]) -> tuple[float, float, float, int]:
    """The score of a stratified sample: ``strata`` is, per module, its mutant count and, per mutant run,
    ``(killed, equivalent)``. Returns the estimate, a 95 % interval and the non-equivalent mutants run.

    The estimate is the combined ratio estimate (estimated killed over estimated non-equivalent mutants, each
    stratum's counts scaled by its mutants / its sample), its variance by linearization with the finite-population
    correction (Cochran, *Sampling Techniques*, 3rd ed., 1977, ch. 6); the interval is Wilson's with the
    effective sample size p (1 - p) / variance, or the non-equivalent count when no stratum varies."""
    killed_total = nonequivalent_total = 0.0
    counted = 0
    for total, verdicts in strata:
        if verdicts:
            scale = total / len(verdicts)
            killed_total += scale * sum(killed for killed, _ in verdicts)
            nonequivalent_total += scale * sum(not equivalent for _, equivalent in verdicts)
            counted += sum(not equivalent for _, equivalent in verdicts)
    if not nonequivalent_total:
        return math.nan, 0.0, 1.0, 0
    estimate = killed_total / nonequivalent_total
    variance = 0.0
    for total, verdicts in strata:
        n = len(verdicts)
        if n > 1:
            residuals = [float(killed) - estimate * (not equivalent) for killed, equivalent in verdicts]
            mean = sum(residuals) / n
            spread = sum((r - mean) ** 2 for r in residuals) / (n - 1)
            variance += total * total * (1 - n / total) * spread / n
    variance /= nonequivalent_total**2
    effective = estimate * (1 - estimate) / variance if variance > 0 else counted
    low, high = wilson(estimate * effective, effective)
    return estimate, low, high, counted


def _folder(module: str) -> str:
    parts = module.split("/")
    return "robot/controller.py" if parts[2] == "robot" else parts[2] + "/"


def sample_report(name: str, statuses: dict[str, str], equivalent: dict[str, str]) -> None:
    """Per module of the sample: mutants, run, killed, equivalent; per folder and overall: the estimate."""
    record = json.loads((RUNS / name / "sample.json").read_text(encoding="utf-8"))
    totals = {module: len(keys) for module, keys in _mutants_by_module(name).items()}
    before_file = RUNS / name / "results-before.json"
    before = json.loads(before_file.read_text(encoding="utf-8")) if before_file.exists() else None
    print(f"  sample (seed {record['seed']}, size {record['size']}, at least {record['minimum']} per module):")
    print(f"  {'module':<44}{'mutants':>8}{'run':>5}{'killed':>7}{'equiv.':>7}")

    def verdicts(keys: list[str], source: dict[str, str]) -> list[tuple[bool, bool]]:
        ran = [key for key in keys if source.get(key, "not checked") not in ("not checked", "skipped")]
        return [(source[key] in ("killed", "timeout"), key in equivalent) for key in ran]

    folders: dict[str, dict[str, list]] = {}
    for module, keys in record["modules"].items():
        after = verdicts(keys, statuses)
        row = folders.setdefault(_folder(module), {"after": [], "before": []})
        row["after"].append((totals[module], after))
        row["before"].append((totals[module], verdicts(keys, before) if before is not None else after))
        killed = sum(k for k, _ in after)
        print(
            f"  {module.removeprefix('src/golfswing/'):<44}{totals[module]:>8}{len(after):>5}{killed:>7}"
            f"{sum(e for _, e in after):>7}"
        )
    print(f"  {'folder':<22}{'mutants':>8}{'counted':>8}   estimated score, 95 % interval")
    rows = [*folders.items(), ("all", {k: [s for f in folders.values() for s in f[k]] for k in ("after", "before")})]
    for folder, strata in rows:
        text = []
        for when in ("before", "after") if before is not None else ("after",):
            estimate, low, high, counted = stratified_estimate(strata[when])
            text.append(f"{when} {100 * estimate:.1f} % [{100 * low:.1f}, {100 * high:.1f}]")
        mutants = sum(total for total, _ in strata["after"])
        print(f"  {folder:<22}{mutants:>8}{counted:>8}   {'; '.join(text)}")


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
        if (RUNS / name / "sample.json").exists():
            sample_report(name, statuses, equivalent)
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
    run_parser.add_argument("--sample", type=int, default=0, metavar="N", help="run a stratified random sample")
    run_parser.add_argument("--seed", type=int, default=0, help="the sample's seed (default 0)")
    run_parser.add_argument("--min-per-module", type=int, default=2, help="the sample's least per module (default 2)")
    run_parser.add_argument(
        "--no-clean-run", action="store_true", help="skip mutmut's clean run (the stats run has just run the tests)"
    )
    verify_parser = sub.add_parser("verify", help="run tests against one mutant and keep the verdict")
    verify_parser.add_argument("name", choices=list(MODULES))
    verify_parser.add_argument("key", help="the mutant's name")
    verify_parser.add_argument("tests", nargs="+", help="test node ids")
    report_parser = sub.add_parser("report")
    report_parser.add_argument("names", nargs="*", help="modules (default: all)")
    args = parser.parse_args()
    if args.command == "list":
        for name, (modules, tests) in MODULES.items():
            print(f"{name:<12}{' '.join(modules)}\n{'':<12}{' '.join(tests)}")
    elif args.command == "run":
        run(
            args.name,
            args.survivors,
            args.children,
            args.exclude,
            args.sample,
            args.seed,
            args.min_per_module,
            not args.no_clean_run,
        )
    elif args.command == "verify":
        verify(args.name, args.key, args.tests)
    else:
        report(args.names)


if __name__ == "__main__":
    main()
