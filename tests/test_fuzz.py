"""Fuzzing (issue 14): mutated parameter files of every shipped preset, and option combinations of every command.

Every case runs ``golfswing ARGS`` in this process through :func:`golfswing.cli.main.main` (as the shell
would see it: exit code, stdout, stderr) under a deadline, in its own temporary folder, and must

- exit 0 with a result on stdout, or exit 2 with exactly one line ``golfswing: error: ...`` on stderr and
  nothing on stdout (``reproduce`` may also exit 1: comparisons that disagree, after writing the report);
- never let an exception through (a traceback), never outlive the deadline (a hang);
- leave no half-written file (no ``.NAME.*`` temporary of :func:`golfswing.io.atomic_write`) behind.

A parameter file that :func:`golfswing.load_params` refuses must be refused with a one-line ParameterError
naming a key or section the mutation touched, and the CLI must print exactly that message.

Three commands are fuzzed up to the point where their long work would start, not through it: the report
(``reproduce``: a chapter's ``run``, or the worker processes of several chapters), the explorer (``explore``:
Panel's server) and a study (``study run``: its engines). There a stub stops the run and the case counts as
accepted (exit 0): every check of the options, the spec and the output folder has passed by then.

Profiles (tests/conftest.py, docs/testing.md): ``ci`` (default) runs a few cases per test with a fixed
seed; ``GOLFSWING_HYPOTHESIS_PROFILE=thorough`` runs ``THOROUGH_FACTOR`` times as many with fresh seeds
(about 11 000 cases in all).
"""

from __future__ import annotations

import copy
import faulthandler
import functools
import io
import json
import math
import os
import signal
import tempfile
import warnings
from collections import Counter
from collections.abc import Callable, Iterator
from contextlib import contextmanager, redirect_stderr, redirect_stdout
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import click
import pytest
import tomli_w
from hypothesis import event, given, note, settings
from hypothesis import strategies as st

from golfswing import load_params, load_preset
from golfswing.cli.main import cli, main
from golfswing.errors import ParameterError
from golfswing.params import preset_names
from golfswing.params.base import read_toml
from golfswing.params.presets import preset_path

PROFILE = os.environ.get("GOLFSWING_HYPOTHESIS_PROFILE", "ci")
#: how many times the ci profile's cases the thorough profile runs (override to split a long run)
THOROUGH_FACTOR = int(os.environ.get("GOLFSWING_FUZZ_FACTOR", "80"))
#: seconds one case may take before it counts as a hang (a default swing takes well under one)
DEADLINE_S = float(os.environ.get("GOLFSWING_FUZZ_DEADLINE_S", "40"))


#: examples per test under the ci profile
CASES_PER_COMMAND, CASES_PER_PRESET, TEXT_CASES_PER_PRESET = 5, 6, 2


def cases(n: int) -> int:
    """Examples per test: ``n`` under the ci profile, ``THOROUGH_FACTOR * n`` under thorough."""
    return n * THOROUGH_FACTOR if PROFILE == "thorough" else n


PRESETS = preset_names()
#: (command, exit code) -> cases run; written to the file GOLFSWING_FUZZ_LOG names (if set) after the module
TALLY: Counter[tuple[str, int]] = Counter()


@pytest.fixture(scope="module", autouse=True)
def tally() -> Iterator[None]:
    yield
    log = os.environ.get("GOLFSWING_FUZZ_LOG")
    if log:
        with open(log, "a") as handle:
            handle.write(json.dumps({f"{command} exit {code}": n for (command, code), n in sorted(TALLY.items())}))
            handle.write(f"\n{sum(TALLY.values())} cases\n")


# -- running one case ---------------------------------------------------------------------------------------------
class CaseTimeout(BaseException):
    """The case outlived its deadline (a BaseException, so no ``except Exception`` in the library hides it)."""


class ReachedWork(BaseException):
    """A stubbed long job was reached: every check before it passed."""


@dataclass
class Outcome:
    args: list[str]
    code: int
    stdout: str
    stderr: str
    warned: list[str] = field(default_factory=list)
    reached_work: bool = False  # a stubbed long job was reached (its output is not printed)


@contextmanager
def deadline(seconds: float) -> Iterator[None]:
    """Raise CaseTimeout in this (the main) thread after ``seconds``; a stuck compiled loop, which a signal
    cannot interrupt, is caught by faulthandler a little later, which dumps every thread and ends pytest."""

    def expire(signum: int, frame: Any) -> None:
        raise CaseTimeout(f"no answer within {seconds:g} s")

    previous = signal.signal(signal.SIGALRM, expire)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    faulthandler.dump_traceback_later(max(600.0, 3 * seconds), exit=True)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
        faulthandler.cancel_dump_traceback_later()


def run_case(args: list[str], folder: Path) -> Outcome:
    """``golfswing ARGS`` in this process, from ``folder``, under the deadline."""
    out, err = io.StringIO(), io.StringIO()
    code: int
    reached = False
    here = Path.cwd()
    os.chdir(folder)
    try:
        with (
            deadline(DEADLINE_S),
            redirect_stdout(out),
            redirect_stderr(err),
            warnings.catch_warnings(record=True) as caught,
        ):
            warnings.simplefilter("always")
            try:
                main(args)
                code = 0  # pragma: no cover - main always exits
            except SystemExit as stop:
                code = stop.code if isinstance(stop.code, int) else (0 if stop.code is None else 2)
            except ReachedWork:
                code, reached = 0, True
    except CaseTimeout as exc:
        pytest.fail(f"hang: golfswing {' '.join(args)}: {exc}")
    finally:
        os.chdir(here)
    return Outcome(args, code, out.getvalue(), err.getvalue(), [str(w.message) for w in caught], reached)


def check_outcome(outcome: Outcome, folder: Path, *, may_disagree: bool = False) -> None:
    """The contract every case keeps (module docstring)."""
    shown = f"golfswing {' '.join(outcome.args)}"
    note(f"{shown}\nexit {outcome.code}\nstdout: {outcome.stdout[:2000]}\nstderr: {outcome.stderr[:2000]}")
    event(f"exit {outcome.code}")
    TALLY[(outcome.args[0], outcome.code)] += 1
    allowed = {0, 1, 2} if may_disagree else {0, 2}
    assert outcome.code in allowed, f"{shown}: exit {outcome.code}"
    assert "Traceback" not in outcome.stderr, f"{shown}: traceback on stderr"
    if outcome.code == 2:
        lines = outcome.stderr.splitlines()
        assert len(lines) == 1 and lines[0].startswith("golfswing: error: "), f"{shown}: {outcome.stderr!r}"
        assert outcome.stdout == "", f"{shown}: exit 2 after printing {outcome.stdout[:200]!r}"
    leftovers = [p.name for p in folder.rglob(".*") if p.is_file()]
    assert not leftovers, f"{shown}: temporary files left behind: {leftovers}"


# -- a few real inputs, written once per case folder --------------------------------------------------------------
def write_inputs(folder: Path) -> None:
    """The files the option strategies point at (all inside the case's folder)."""
    (folder / "rigid.toml").write_text(preset_path("lampsa-driver").read_text())
    (folder / "flexible.toml").write_text(preset_path("robot-club").read_text())
    (folder / "normalized.toml").write_text(preset_path("ch4-golfer").read_text())
    (folder / "garbage.toml").write_text("model = [\n[[[")
    (folder / "bad-key.toml").write_text('model = "rigid"\n[arm]\nmass_kg = "heavy"\n')
    (folder / "torque.csv").write_text("time_s,torque_Nm\n0,100\n0.1,110\n0.4,110\n")
    (folder / "short.csv").write_text("time_s,torque_Nm\n0,100\n0.01,110\n")
    (folder / "nan.csv").write_text("time_s,torque_Nm\n0,nan\n1,110\n")
    (folder / "measured.csv").write_text("time_s,shoulder_torque_Nm,wrist_torque_Nm\n0,110,0\n0.5,110,0\n")
    (folder / "empty.csv").write_text("")
    (folder / "garbage.trc").write_text("PathFileType\t4\t(X/Y/Z)\nnot a trc file\n")
    (folder / "garbage.c3d").write_bytes(b"\x02\x50" + bytes(range(256)) * 3)
    (folder / "a-file").write_text("x")
    (folder / "folder").mkdir()
    (folder / "spec.toml").write_text('name = "x"\n[grid]\nbanana = [1, 2]\n')
    (folder / "plan.toml").write_text(valid_plan())
    (folder / "plan.json").write_text('{"phases": [')


@functools.cache
def valid_plan() -> str:
    """The phase plan ``simulate --print-plan`` writes for the reference swing (what ``--plan`` reads)."""
    out = io.StringIO()
    with redirect_stdout(out), pytest.raises(SystemExit):
        main(["simulate", "--preset", "lampsa-driver", "--print-plan"])
    return out.getvalue()


NASTY_FLOATS = ["nan", "inf", "-inf", "1e308", "-1e308", "1e-308", "5e-324", "0", "-0", "-1", "1e20", "abc", ""]
NASTY_INTS = ["0", "-1", "-99999", "99999999999999999999", "1.5", "x", ""]


def float_texts(*typical: float) -> st.SearchStrategy[str]:
    """A number as the shell passes it: typical values of the option, anything finite, or something nasty."""
    usual = st.sampled_from([repr(float(v)) for v in typical]) if typical else st.nothing()
    # usual values weigh three times, so that combinations of several options often run through
    return st.one_of(usual, usual, usual, st.sampled_from(NASTY_FLOATS), st.floats(-1e4, 1e4).map(repr))


def int_texts(*typical: int) -> st.SearchStrategy[str]:
    usual = st.sampled_from([str(v) for v in typical]) if typical else st.nothing()
    return st.one_of(usual, usual, usual, st.sampled_from(NASTY_INTS), st.integers(-5, 10**5).map(str))


TORQUE_SPECS = [
    "110",
    "75",
    "ramp:110:0.11",
    "trapezoid:10:0.148:0.05:0.346",
    "table:0=100,0.1=120,0.5=120",
    "ramp:",
    "ramp:nan:0.1",
    "ramp:1e308:0.1",
    "ramp:110:-1",
    "trapezoid:1:2",
    "table:",
    "table:0=1,0=2",
    "table:1=5,0=4",
    "-5",
    "0",
    "1e308",
    "banana",
    "",
]
FAULTS = [
    f"{kind}:{sensor}:{time}"
    for kind, sensor in [
        ("nan", "resolver"),
        ("stuck", "encoder"),
        ("stale", "six-axis"),
        ("spike", "one-axis"),
        ("out-of-range", "resolver"),
        ("glitch", "encoder"),
        ("saturation", "motor"),
        ("deadline", "controller"),
        ("glitch", "resolver"),
        ("melt", "motor"),
    ]
    for time in ("0.1", "0", "-1", "nan", "5")
] + ["stuck", "stuck:resolver", "::", "", "stuck:resolver:0.1:9"]
GOLFER_SPECS = [
    "ch4-golfer",
    "lampsa-driver",
    "normalized.toml",
    "rigid.toml",
    "garbage.toml",
    "missing.toml",
    "5,0.6,0.36,1.11",
    "5,0.6,0.36,1.11,100,0",
    "6,0.66,0.4,1.2,110,0",
    "5,0.6,0.36",
    "5,nan,0.36,1.11",
    "5,0.6,0.36,1.11,1e308,0",
    "-5,0.6,0.36,1.11",
    "a,b,c,d",
    "",
]
INPUT_PATHS = {
    "--params": [
        *("rigid.toml", "flexible.toml", "normalized.toml", "garbage.toml", "bad-key.toml", "missing.toml"),
        *("folder", "torque.csv"),
    ],
    "--shoulder-torque-csv": [
        *("torque.csv", "short.csv", "nan.csv", "empty.csv", "measured.csv", "missing.csv", "folder"),
    ],
    "--torques-csv": ["measured.csv", "torque.csv", "empty.csv", "nan.csv", "missing.csv", "folder"],
    "--from-capture": ["garbage.trc", "garbage.c3d", "missing.trc", "folder", "rigid.toml"],
    "--plan": ["plan.toml", "plan.json", "garbage.toml", "rigid.toml", "missing.toml", "folder", "empty.csv"],
    "FILE": ["garbage.trc", "garbage.c3d", "missing.trc", "missing.c3d", "folder", "rigid.toml"],
}
STRINGS: dict[str, list[str]] = {
    "--preset": [*PRESETS, "", "nope", "../etc", "LAMPSA-DRIVER"],
    "--shoulder-torque": TORQUE_SPECS,
    "--inject-fault": FAULTS,
    "--markers": ["qualisys-sports", "nope", "rigid.toml", "missing.toml", ""],
    "--from": GOLFER_SPECS,
    "--to": GOLFER_SPECS,
    "--scheduler": ["tcp://127.0.0.1:1", "nonsense", "", "tcp://"],
    "--host": ["127.0.0.1", "localhost", "::1", "0.0.0.0", "no-such-host.invalid", ""],
    "CHAPTER": ["ch2", "ch3", "ch4", "ch5", "shot", "ch9", "", "../ch2"],
    "SPEC": ["wrist-strategy", "shaft-fitting", "spec.toml", "missing.toml", "nope", "folder"],
    "NAME": ["wrist-strategy", "shaft-fitting", *PRESETS, "nope", ""],
}
TYPICAL_FLOATS: dict[str, tuple[float, ...]] = {
    "--wrist-torque": (15.0, 5.0, -8.0, 0.0),
    "--wrist-torque-slope": (93.7, 500.0, 0.0),
    "--release-deg": (172.0, 200.0, 90.0),
    "--onset-deg": (210.0, 180.0, 400.0),
    "--termination-deg": (250.0, 300.0),
    "--arm-mass-kg": (5.0, 7.3),
    "--arm-length-m": (0.6, 0.3),
    "--club-mass-kg": (0.36, 0.4),
    "--club-length-m": (1.11, 0.9),
    "--wrist-torque-ratio": (0.0, 0.1),
    "--rtol": (1e-6, 1e-8, 1e-10, 1e-15, 0.5),
    "--deflection-scale": (0.0, 10.0, 1000.0),
    "--loft-deg": (10.5, 45.0, 90.0),
    "--golfer-arm-mass": (5.0, 3.0, 2.0),
    "--golfer-arm-inertia": (0.15, 0.06),
    "--period-ms": (1.0, 4.0, 10.0, 0.001),
    "--head-drag-area": (0.0, 0.002),
    "--body-mass-kg": (80.0, 60.0),
    "--height-m": (1.8, 1.6),
    "--cutoff-hz": (6.0, 12.0),
    "--kinetics-cutoff-hz": (10.0,),
    "--max-gap-s": (0.02, 0.1),
    "--ball-speed-m-s": (70.0, 40.0),
    "--launch-deg": (12.0, 30.0),
    "--spin-rpm": (2500.0, 8000.0),
    "--launch-direction-deg": (0.0, 5.0),
    "--spin-axis-deg": (0.0, 10.0),
    "--wind-m-s": (0.0, 5.0),
    "--wind-direction-deg": (0.0, 90.0),
    "--altitude-m": (0.0, 1600.0),
    "--temperature-c": (15.0, 35.0),
    "--pressure-hpa": (1013.25, 850.0),
    "--humidity-pct": (0.0, 50.0),
}
TYPICAL_INTS: dict[str, tuple[int, ...]] = {
    "--frames": (2, 3, 5),  # larger (still valid) counts make a long animation, not a finding
    "--fps": (1, 15, 120),
    "--n-modes": (1, 2, 3, 6),
    "--seed": (0, 1, 7),
    "--port": (0, 5006, 65535, 70000),
    "--workers": (1, 2),
    "--sample": (1, 2, 4),
}
OUTPUT_CALLBACKS = {"_check_output_file", "_check_figure_file", "_check_output_folder"}
FIGURE_NAMES = ["out.png", "out.svg", "out.pdf", "out.gif", "out.txt", "out"]
FILE_NAMES = ["out.csv", "out.parquet", "out.gif", "out.mp4", "out.txt", "out.png"]


def output_paths(kind: str) -> st.SearchStrategy[str]:
    names = FILE_NAMES if kind != "_check_figure_file" else FIGURE_NAMES
    if kind == "_check_output_folder":
        names = ["report", "new/deeper/report"]
    return st.one_of(
        st.sampled_from(names),
        st.sampled_from(names).map(lambda n: f"new/deeper/{n}"),  # parents are made
        st.sampled_from(names).map(lambda n: f"a-file/{n}"),  # under a file: cannot be made
        st.sampled_from(["folder", "a-file", "", "/proc/golfswing-fuzz/x.png", "."]),
    )


def option_values(param: click.Parameter, key: str) -> st.SearchStrategy[str] | None:
    """Command-line text for one parameter (None for a flag: present or absent)."""
    kind = param.type
    callback = getattr(param.callback, "__name__", "")
    if isinstance(param, click.Option) and param.is_flag:
        return None
    if callback in OUTPUT_CALLBACKS:
        return output_paths(callback)
    if key in INPUT_PATHS:
        return st.sampled_from(INPUT_PATHS[key])
    if key in STRINGS:
        return st.sampled_from(STRINGS[key])
    if isinstance(kind, click.Choice):
        choices = [str(c) for c in kind.choices]
        return st.sampled_from([*choices, *(c.lower() for c in choices), "nope", ""])
    if isinstance(kind, (click.types.IntParamType, click.IntRange)):
        return int_texts(*TYPICAL_INTS.get(key, ()))
    if isinstance(kind, (click.types.FloatParamType, click.FloatRange)) or key in TYPICAL_FLOATS:
        return float_texts(*TYPICAL_FLOATS.get(key, ()))
    raise AssertionError(f"{key}: no strategy for a parameter of type {kind!r}; add one to tests/test_fuzz.py")


def leaf_commands(command: click.Command = cli, path: tuple[str, ...] = ()) -> dict[str, click.Command]:
    """Every command that runs (not a group), walked from click's tree as tests/test_cli_coverage.py does."""
    found: dict[str, click.Command] = {}
    if isinstance(command, click.Group):
        context = click.Context(command)
        for name in command.list_commands(context):
            sub = command.get_command(context, name)
            assert sub is not None
            found.update(leaf_commands(sub, (*path, name)))
    else:
        found[" ".join(path)] = command
    return found


COMMANDS = leaf_commands()


@st.composite
def command_lines(draw: st.DrawFn, path: str) -> list[str]:
    """A subset of the command's parameters in random order, each with a drawn value."""
    command = COMMANDS[path]
    args: list[str] = path.split()
    positional: list[str] = []
    options: list[list[str]] = []
    for param in command.params:
        if isinstance(param, click.Argument):
            values = option_values(param, (param.name or "").upper())
            assert values is not None
            if param.required or draw(st.booleans()):
                positional.append(draw(values))
            continue
        assert isinstance(param, click.Option)
        flag = max(param.opts, key=len)
        if flag == "--help" or not (param.required or draw(st.integers(0, 3)) == 0):
            continue
        values = option_values(param, flag)
        if values is None:
            options.append([flag])
            continue
        for _ in range(draw(st.integers(1, 2)) if param.multiple else 1):
            options.append([flag, draw(values)])
    order = draw(st.permutations(range(len(options)))) if options else []
    for k in order:
        args.extend(options[k])
    return args + positional


@contextmanager
def long_jobs_stubbed() -> Iterator[None]:
    """Stop ``reproduce``, ``explore`` and ``study run`` where their long work begins (module docstring)."""
    import importlib

    from golfswing.analysis.study import run as study_run
    from golfswing.reproduction import CHAPTERS, full
    from golfswing.visualisation.explorer import app

    def reached(*args: Any, **kwargs: Any) -> Any:
        raise ReachedWork

    chapter_modules = [importlib.import_module(module) for module in CHAPTERS.values()]
    patches: list[tuple[Any, str, Any]] = [(m, "run", reached) for m in chapter_modules]
    patches += [(full, "_run_in_workers", reached)]  # several chapters: worker processes, which see no stub
    patches += [(app.pn, "serve", reached), (app, "_warm_up", lambda: None)]
    patches += [(study_run, "_local_results", reached), (study_run, "_dask_client", reached)]
    saved = [(owner, name, getattr(owner, name)) for owner, name, _ in patches]
    for owner, name, value in patches:
        setattr(owner, name, value)
    try:
        yield
    finally:
        for owner, name, value in saved:
            setattr(owner, name, value)


@pytest.fixture(scope="module")
def stubs() -> Iterator[None]:
    with long_jobs_stubbed():
        yield


@pytest.fixture(scope="module", autouse=True)
def compiled() -> None:
    """Each model's numba kernels compiled (or loaded from numba's cache) before any case's clock starts."""
    from golfswing import ball_flight, emulate, shaft_modes, simulate, sweep
    from golfswing.analysis.carry import with_carry

    for name in ("lampsa-driver", "ch4-golfer", "robot-club", "driver", "triple-sharp"):
        simulate(preset=name)
    for n_modes in (1, 3):  # the flexible model has one compiled module per mode count
        shaft = {"n_modes": n_modes, "modal_damping_N_s_m": [0.3] * n_modes}
        simulate(load_preset("robot-club").with_changes(shaft=shaft))
    shaft_modes(load_preset("robot-club"), n_modes=3)
    emulate("H1")
    with_carry(sweep(preset="lampsa-driver", actions=["PW"], torques=[15.0]))  # the grid and batch-flight kernels
    ball_flight(70.0, 12.0, 2500.0)


@pytest.mark.parametrize("path", sorted(COMMANDS))
def test_every_command_takes_any_options_with_a_result_or_one_line(path, stubs):
    @settings(max_examples=cases(CASES_PER_COMMAND))
    @given(command_lines(path))
    def check(args: list[str]) -> None:
        with tempfile.TemporaryDirectory(prefix="golfswing-fuzz-") as tmp:
            folder = Path(tmp)
            write_inputs(folder)
            outcome = run_case(args, folder)
            check_outcome(outcome, folder, may_disagree=path == "reproduce")
            if outcome.code == 0 and "--json" in args and not outcome.reached_work:
                json.loads(outcome.stdout)

    check()


# -- parameter files ----------------------------------------------------------------------------------------------
Mapping_ = dict[str, Any]

NASTY_VALUES: list[Any] = [
    math.nan,
    math.inf,
    -math.inf,
    1e308,
    -1e308,
    1e-308,
    5e-324,
    0.0,
    -0.0,
    -1.0,
    1e20,
    1e-20,
    0,
    -1,
    2**63 - 1,
    -(2**63),
    True,
    False,
    "",
    "abc",
    "nan",
    "1e308",
    [],
    [1.0],
    [math.nan, 1.0],
    [[1.0]],
    {},
    {"x": 1.0},
]
SCALES = [10.0, 100.0, 1e3, 1e6, 0.1, 0.01, 1e-3, 1e-6, -1.0, 1.01, 0.99]


def leaves(data: Mapping_) -> list[tuple[str, ...]]:
    """Paths of every value: ``("model",)``, ``("arm", "mass_kg")``."""
    paths: list[tuple[str, ...]] = []
    for key, value in data.items():
        if isinstance(value, dict):
            paths += [(key, sub) for sub in value]
        else:
            paths.append((key,))
    return paths


def sections(data: Mapping_) -> list[str]:
    return [key for key, value in data.items() if isinstance(value, dict)]


def new_value(draw: st.DrawFn, old: Any) -> Any:
    """A wrong type, a non-finite, huge or tiny number, or the old number scaled (still plausible, or not)."""
    choices = [st.sampled_from(NASTY_VALUES), st.floats(allow_nan=True, allow_infinity=True), st.integers()]
    choices.append(st.text(max_size=12))
    if isinstance(old, (int, float)) and not isinstance(old, bool):
        # most mutations keep the type: the number scaled far (often implausible) or near (a different swing)
        choices += [st.sampled_from(SCALES).map(lambda s: old * s)] * 2
        choices += [st.floats(0.5, 2.0).map(lambda s: old * s)] * 4
    if isinstance(old, list):
        choices.append(st.lists(st.sampled_from([0.0, 0.5, 1e-3, -1.0, math.nan, 1e308]), max_size=8))
    return draw(st.one_of(choices))


IDENTIFIERS = st.from_regex(r"[a-z][a-z0-9_]{0,20}", fullmatch=True)


@st.composite
def mutated_presets(draw: st.DrawFn, name: str) -> tuple[Mapping_, set[str], list[str]]:
    """``(mapping, names touched, what was done)``: the preset with one to three mutations."""
    data = copy.deepcopy(read_toml(preset_path(name)))
    touched: set[str] = set()
    done: list[str] = []
    for _ in range(draw(st.integers(1, 3))):
        kind = draw(
            st.sampled_from(
                ["value"] * 6
                + ["delete-key", "delete-section", "unknown-key", "unknown-section", "move-key", "wrong-table"]
                + ["model", "key-to-table"]
            )
        )
        paths = leaves(data)
        tables = sections(data)
        if kind == "value" and paths:
            path = draw(st.sampled_from(paths))
            holder = data if len(path) == 1 else data[path[0]]
            holder[path[-1]] = new_value(draw, holder[path[-1]])
            touched.update(path)
        elif kind == "delete-key" and paths:
            path = draw(st.sampled_from(paths))
            del (data if len(path) == 1 else data[path[0]])[path[-1]]
            touched.update(path)
        elif kind == "delete-section" and tables:
            section = draw(st.sampled_from(tables))
            del data[section]
            touched.add(section)
        elif kind == "unknown-key" and tables:
            section, key = draw(st.sampled_from(tables)), draw(IDENTIFIERS)
            if key not in data[section]:
                data[section][key] = 1.0
                touched.update((section, key))
        elif kind == "unknown-section":
            section = draw(IDENTIFIERS)
            if section not in data:
                data[section] = {"mass_kg": 1.0}
                touched.add(section)
        elif kind == "move-key" and len(tables) > 1:
            source, target = draw(st.permutations(tables))[:2]
            if data[source]:
                key = draw(st.sampled_from(sorted(data[source])))
                data[target][key] = data[source].pop(key)
                touched.update((source, target, key))
        elif kind == "wrong-table" and tables:
            section = draw(st.sampled_from(tables))
            data[section] = draw(st.sampled_from([1.0, "arm", [1.0, 2.0], [dict(data[section])], [{}]]))
            touched.add(section)
        elif kind == "model":
            data["model"] = draw(st.sampled_from(["rigid", "flexible", "normalized", "triple", "", ["rigid"], 1]))
            touched.add("model")
        elif kind == "key-to-table" and paths:
            path = draw(st.sampled_from(paths))
            holder = data if len(path) == 1 else data[path[0]]
            holder[path[-1]] = {"value": holder[path[-1]]}
            touched.update(path)
        else:
            continue
        done.append(kind)
    return data, touched, done


def check_parameter_file(path: Path, touched: set[str] | None, folder: Path) -> None:
    """load_params refuses with one line naming what was touched, or the file simulates (or says why not).

    ``touched``: the keys and sections the mutation changed, one of which a refusal must name (None: an edit
    of the text as such, such as a truncation; a changed ``model`` makes any section the culprit).
    """
    try:
        params = load_params(path)
    except ParameterError as exc:
        message = str(exc)
        assert "\n" not in message, message
        if touched is not None and "model" not in touched:
            named = [name for name in touched if name in message.replace(str(path), "")]
            assert named or "not valid TOML" in message, f"{message!r} names none of {sorted(touched)}"
        outcome = run_case(["simulate", "--params", str(path), "--json"], folder)
        check_outcome(outcome, folder)
        assert outcome.code == 2 and outcome.stderr == f"golfswing: error: {message}\n", outcome.stderr
        return
    note(f"loaded: {params!r}"[:3000])
    command = ["simulate", "--params", str(path), "--json", "--rtol", "1e-6"]
    if params.model == "flexible":
        command = ["modes", "--params", str(path), "--json"] if touched and "shaft" in touched else command
    outcome = run_case(command, folder)
    check_outcome(outcome, folder)
    if outcome.code == 0:
        json.loads(outcome.stdout)


@pytest.mark.parametrize("name", PRESETS)
def test_mutated_presets_load_and_run_or_are_refused_naming_the_key(name):
    @settings(max_examples=cases(CASES_PER_PRESET))
    @given(mutated_presets(name))
    def check(mutation: tuple[Mapping_, set[str], list[str]]) -> None:
        data, touched, done = mutation
        note(f"mutations: {done}, touched: {sorted(touched)}")
        with tempfile.TemporaryDirectory(prefix="golfswing-fuzz-") as tmp:
            folder = Path(tmp)
            path = folder / "params.toml"
            path.write_text(tomli_w.dumps(data))
            check_parameter_file(path, touched, folder)

    check()


TextEdit = Callable[[str, st.DrawFn], tuple[str, set[str] | None]]
TEXT_EDITS: dict[str, TextEdit] = {}


def text_edit(function: TextEdit) -> TextEdit:
    TEXT_EDITS[function.__name__] = function
    return function


def _key_lines(text: str) -> list[int]:
    return [k for k, line in enumerate(text.splitlines()) if "=" in line and not line.lstrip().startswith("#")]


@text_edit
def duplicated_key(text: str, draw: st.DrawFn) -> tuple[str, set[str] | None]:
    lines = text.splitlines()
    k = draw(st.sampled_from(_key_lines(text)))
    key = lines[k].split("=")[0].strip()
    lines.insert(k + 1, f"{key} = {draw(st.sampled_from(['1.0', '-1', 'nan', '[]', chr(34) * 2]))}")
    return "\n".join(lines), {key}


@text_edit
def duplicated_section(text: str, draw: st.DrawFn) -> tuple[str, set[str] | None]:
    headers = [line for line in text.splitlines() if line.startswith("[")]
    header = draw(st.sampled_from(headers))
    return f"{text}\n{header}\nmass_kg = 1.0\n", {header.strip("[]")}


@text_edit
def truncated(text: str, draw: st.DrawFn) -> tuple[str, set[str] | None]:
    return text[: draw(st.integers(0, len(text)))], None


@text_edit
def garbage_line(text: str, draw: st.DrawFn) -> tuple[str, set[str] | None]:
    lines = text.splitlines()
    junk = draw(st.sampled_from(["= 1", "[", "[[arm]]", "key = ", "x = 1e999", "mass_kg = 0x", "\x00", "a.b = 1"]))
    lines.insert(draw(st.integers(0, len(lines))), junk)
    return "\n".join(lines), None


@text_edit
def replaced_number(text: str, draw: st.DrawFn) -> tuple[str, set[str] | None]:
    lines = text.splitlines()
    k = draw(st.sampled_from(_key_lines(text)))
    key = lines[k].split("=")[0].strip()
    literal = draw(st.sampled_from(["nan", "-inf", "+inf", "1e308", "1e-320", "0x10", "0o7", "1_000", "1979-05-27"]))
    lines[k] = f"{key} = {literal}"
    return "\n".join(lines), {key}


@pytest.mark.parametrize("name", PRESETS)
def test_edited_preset_text_is_read_or_refused_on_one_line(name):
    text = preset_path(name).read_text()

    @settings(max_examples=cases(TEXT_CASES_PER_PRESET))
    @given(st.sampled_from(sorted(TEXT_EDITS)), st.data())
    def check(edit: str, data: st.DataObject) -> None:
        edited, touched = TEXT_EDITS[edit](text, data.draw)
        note(f"{edit}: {touched}\n{edited}")
        with tempfile.TemporaryDirectory(prefix="golfswing-fuzz-") as tmp:
            folder = Path(tmp)
            path = folder / "params.toml"
            path.write_bytes(edited.encode("utf-8", "surrogatepass"))
            check_parameter_file(path, touched, folder)

    check()


def test_the_fuzzers_know_every_command_and_option():
    """A new command or option needs a strategy here (option_values raises otherwise)."""
    assert {"simulate", "sweep", "robot", "presets show", "study run", "reproduce", "explore"} <= set(COMMANDS)
    for command in COMMANDS.values():
        for param in command.params:
            key = max(param.opts, key=len) if isinstance(param, click.Option) else (param.name or "").upper()
            if key != "--help":
                option_values(param, key)
    # the mutators reach every kind of edit on every preset
    for name in PRESETS:
        data = read_toml(preset_path(name))
        assert sections(data) and ("model",) in leaves(data), name
    assert set(TEXT_EDITS) == {"duplicated_key", "duplicated_section", "truncated", "garbage_line", "replaced_number"}


def test_the_thorough_profile_plans_at_least_ten_thousand_cases():
    # commands without options (presets, study list) have a single case: Hypothesis stops there early
    few = [path for path, command in COMMANDS.items() if not command.params]
    planned = (len(COMMANDS) - len(few)) * CASES_PER_COMMAND + len(PRESETS) * (CASES_PER_PRESET + TEXT_CASES_PER_PRESET)
    assert 80 * planned >= 10_000, planned  # 80: THOROUGH_FACTOR's default
