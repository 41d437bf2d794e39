"""Start-up stays light: the CLI's help and ``import golfswing`` load no heavy library (issue 14, item 5).

Timings are measured by benchmarks/bench_startup.py, not here; these tests check what gets imported,
which is what the timings follow from.
"""

from __future__ import annotations

import json
import pkgutil
import subprocess
import sys

import click
import pytest

import golfswing
import golfswing.cli
from golfswing.cli.main import cli

HEAVY = ("scipy.optimize", "pandas", "numba", "matplotlib", "sympy", "casadi")


def modules_after(code: str) -> set[str]:
    """The modules a fresh interpreter has loaded after running ``code``."""
    probe = f"{code}\nimport json, sys\nprint(json.dumps(sorted(sys.modules)))"
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True, timeout=120)
    return set(json.loads(out.stdout.strip().splitlines()[-1]))


def heavy_in(modules: set[str]) -> list[str]:
    return sorted(m for m in modules if any(m == h or m.startswith(h + ".") for h in HEAVY))


CLI_HELP = """
from golfswing.cli.main import main
try:
    main(["--help"])
except SystemExit as exc:
    assert exc.code == 0, exc.code
"""


@pytest.mark.parametrize(
    "code", [CLI_HELP, "import golfswing", "import golfswing.cli.main"], ids=["golfswing --help", "import", "cli"]
)
def test_start_up_imports_no_heavy_library(code):
    loaded = modules_after(code)
    assert heavy_in(loaded) == []
    # nor scipy at all: the CLI's help needs none of it, and scipy.integrate alone pulls in scipy.optimize
    assert not any(m == "scipy" or m.startswith("scipy.") for m in loaded)


def test_one_command_loads_only_its_own_module():
    loaded = modules_after(
        "from golfswing.cli.main import main\n"
        "try:\n    main(['presets'])\nexcept SystemExit as exc:\n    assert exc.code == 0, exc.code"
    )
    commands = {m for m in loaded if m.startswith("golfswing.cli.") and m != "golfswing.cli.main"}
    assert commands == {"golfswing.cli.presets"}
    assert heavy_in(loaded) == []


@pytest.mark.cli("simulate")
def test_one_rigid_swing_from_the_shell_loads_neither_numba_nor_pandas():
    # the reference path runs the generated equations as plain Python (golfswing.models.generated.load)
    loaded = modules_after(
        "from golfswing.cli.main import main\n"
        "try:\n    main(['simulate', '--json'])\nexcept SystemExit as exc:\n    assert exc.code == 0, exc.code"
    )
    assert "golfswing.simulation.swing" in loaded
    assert [m for m in heavy_in(loaded) if m.split(".")[0] in ("numba", "pandas", "sympy", "casadi")] == []
    # scipy's DOP853 without scipy.integrate's __init__ (simulation/scipy_rk.py), and no robot modules
    assert "golfswing.simulation._scipy_ivp.rk" in loaded
    unneeded = ("scipy.integrate", "scipy.optimize", "scipy.special", "scipy.linalg", "golfswing.robot")
    assert sorted(m for m in loaded if any(m == u or m.startswith(u + ".") for u in unneeded)) == []


def test_the_probe_sees_a_heavy_import():
    # the check above could pass by never seeing anything; a swing's plot does load matplotlib
    assert "matplotlib" in heavy_in(modules_after("import golfswing.visualisation.style"))


def test_help_lists_every_command_with_its_own_first_line():
    modules = {m.name for m in pkgutil.iter_modules(golfswing.cli.__path__)}
    registering = {name for name in modules if "def register(" in _source(name)}
    table = cli.lazy_commands
    assert {module for module, _ in table.values()} == registering
    for name, (_module, summary) in table.items():
        command = cli.get_command(click.Context(cli), name)
        assert command is not None, name
        assert click.Command(name, help=summary).get_short_help_str(300) == command.get_short_help_str(300), name


def _source(module: str) -> str:
    from pathlib import Path

    return (Path(golfswing.cli.__path__[0]) / f"{module}.py").read_text()


def test_lazy_exports_resolve():
    for name in golfswing.__all__:
        assert getattr(golfswing, name) is not None, name
    assert set(golfswing.__all__) <= set(dir(golfswing))
    with pytest.raises(AttributeError, match="no_such_name"):
        golfswing.no_such_name  # noqa: B018


def test_building_a_model_runs_its_generated_code_without_numba_or_sympy():
    build = (
        "from golfswing.models import build_model\n"
        "from golfswing.params import load_preset\n"
        "build_model(load_preset('lampsa-driver')).mass_matrix([2.0, -1.0])"
    )
    loaded = modules_after(build)
    assert "golfswing.models.generated" in loaded and "numba" not in loaded
    assert not any(m == h or m.startswith(h + ".") for m in loaded for h in ("sympy", "casadi"))
    # inside compiled_equations the same model calls the committed numba module
    compiled = modules_after(
        "from golfswing.models.generated import compiled_equations\nwith compiled_equations():\n"
        + "".join(f"    {line}\n" for line in build.splitlines())
    )
    assert "numba" in compiled and "golfswing.models.generated.rigid_eom" in compiled


@pytest.mark.parametrize("full", [False, True])
def test_building_a_flexible_model_loads_its_committed_module_without_sympy(full):
    """Either kinetic energy's committed module is found by name alone; the derivation (sympy) stays unloaded."""
    loaded = modules_after(
        "from golfswing.models.flexible import FlexibleSwingModel\n"
        "from golfswing.params import load_preset\n"
        f"p = load_preset('driver').with_changes(shaft={{'full_kinetic_energy': {full}}})\n"
        "FlexibleSwingModel(p).mass_matrix([2.0, -1.0, 0.01, 0.0])"
    )
    stem = "flexible_full_m2" if full else "flexible_m2"
    assert f"golfswing.models.generated.{stem}_eom" in loaded
    assert not any(m == "sympy" or m.startswith("sympy.") for m in loaded)
