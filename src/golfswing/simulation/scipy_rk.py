"""scipy's explicit Runge-Kutta solvers (DOP853, RK45, RK23) without ``import scipy.integrate``.

``scipy.integrate``'s package ``__init__`` imports everything the package offers: quadrature (which loads
scipy.special), the boundary-value solver (scipy.optimize, scipy.sparse.linalg, scipy.linalg) and more;
on this machine that is ~0.4 s of CPU, most of a default ``golfswing simulate``.  The solvers the swing
uses need little of it: the explicit Runge-Kutta classes live in ``scipy/integrate/_ivp/rk.py`` with
only numpy and scipy.sparse below them, and ``solve_ivp`` locates events with scipy.optimize's Brent
root finder, a C extension of its own.

:func:`load` imports those files of the *installed* scipy under a private package name (scipy's own
code, run as it is; nothing is copied or changed), and :func:`solve` drives the solver step by step
the way ``solve_ivp(..., dense_output=True)`` does for terminal events (scipy 1.17's
``scipy/integrate/_ivp/ivp.py``): the same steps, the same event roots (Brent on the step's dense
output, ``xtol = rtol = 4 eps``), the same ``OdeSolution``.  The results are bit-identical to
``solve_ivp``'s (``tests/test_scipy_rk.py`` compares them).  If the installed scipy lays its files out
differently, :func:`load` returns None and the caller uses ``solve_ivp``.
"""

from __future__ import annotations

import importlib
import importlib.machinery
import importlib.util
import sys
import types
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

#: The methods :func:`solve` runs; the implicit ones (Radau, BDF, LSODA) go through solve_ivp.
METHODS = ("DOP853", "RK45", "RK23")
PACKAGE = "golfswing.simulation._scipy_ivp"
EPS = np.finfo(float).eps
BRENT_MAX_ITERATIONS = 100  # brentq's default

_loaded: types.SimpleNamespace | None = None
_failed = False


def load() -> types.SimpleNamespace | None:
    """scipy's Runge-Kutta module and Brent root finder, or None if this scipy's layout is not the expected one."""
    global _loaded, _failed
    if _loaded is not None or _failed:
        return _loaded
    try:
        _loaded = _load()
    except (ImportError, AttributeError, OSError):
        _failed = True
        for name in [m for m in sys.modules if m == PACKAGE or m.startswith(PACKAGE + ".")]:
            del sys.modules[name]
    return _loaded


def _load() -> types.SimpleNamespace:
    import scipy  # its own __init__ imports no subpackage

    root = Path(scipy.__file__).parent
    package = types.ModuleType(PACKAGE)
    package.__path__ = [str(root / "integrate" / "_ivp")]
    package.__package__ = PACKAGE
    sys.modules[PACKAGE] = package
    rk = importlib.import_module(PACKAGE + ".rk")
    common = sys.modules[PACKAGE + ".common"]
    zeros = _extension("_zeros", root / "optimize")
    return types.SimpleNamespace(
        methods={name: getattr(rk, name) for name in METHODS},
        OdeSolution=common.OdeSolution,
        brentq=zeros._brentq,
    )


def _extension(name: str, folder: Path) -> types.ModuleType:
    """The compiled module ``folder/name*.so`` loaded under the private package (its init is named by ``name``)."""
    for suffix in importlib.machinery.EXTENSION_SUFFIXES:
        path = folder / (name + suffix)
        if path.exists():
            full = f"{PACKAGE}.{name}"
            spec = importlib.util.spec_from_file_location(full, path)
            if spec is None or spec.loader is None:
                break
            module = importlib.util.module_from_spec(spec)
            sys.modules[full] = module
            spec.loader.exec_module(module)
            return module
    raise ImportError(f"no compiled {name} in {folder}")


@dataclass
class Solution:
    """What :func:`solve` found: the fields of solve_ivp's result that the swing reads."""

    status: int  # 0: reached the end, 1: a terminal event, -1: the solver failed
    message: str
    t: float  # where it stopped
    y: np.ndarray
    sol: Callable[[Any], np.ndarray]  # scipy's OdeSolution over the whole run
    t_events: list[list[float]]
    y_events: list[list[np.ndarray]]
    nfev: int


def solve(
    method: str,
    fun: Callable[[float, np.ndarray], np.ndarray],
    t_span: tuple[float, float],
    y0: np.ndarray,
    events: Sequence[Callable[[float, np.ndarray], float]],
    rtol: float,
    atol: float,
    max_step: float,
) -> Solution:
    """Integrate with scipy's ``method`` until ``t_span[1]`` or the first of the terminal ``events``.

    Each event function carries ``direction`` (+1, -1, 0) as solve_ivp's do; every event is terminal.
    Call only after :func:`load` returned the module.
    """
    scipy_rk = load()
    if scipy_rk is None:
        raise RuntimeError("scipy's Runge-Kutta module is not loadable; use solve_ivp")
    t0, t_end = map(float, t_span)
    solver = scipy_rk.methods[method](fun, t0, y0, t_end, rtol=rtol, atol=atol, max_step=max_step)
    directions = np.array([getattr(event, "direction", 0) for event in events], dtype=float)
    g = [event(t0, y0) for event in events]
    t_events: list[list[float]] = [[] for _ in events]
    y_events: list[list[np.ndarray]] = [[] for _ in events]
    times, interpolants = [t0], []
    status: int | None = None
    message = ""
    t, y = t0, y0
    while status is None:
        message = solver.step() or ""
        if solver.status == "failed":
            status = -1
            break
        if solver.status == "finished":
            status = 0
        t_old, t, y = solver.t_old, solver.t, solver.y
        sol = solver.dense_output()
        interpolants.append(sol)
        if events:
            g_new = [event(t, y) for event in events]
            active = _crossed(g, g_new, directions)
            if active.size:
                roots = np.asarray([_root(scipy_rk.brentq, events[i], sol, t_old, t) for i in active])
                first = np.argsort(roots) if t > t_old else np.argsort(-roots)
                index, root = active[first][0], roots[first][0]  # every event is terminal: the first one ends it
                t_events[index].append(root)
                y_events[index].append(sol(root))
                status, t, y = 1, root, sol(root)
            g = g_new
        if len(times) > 1 and times[-1] == t:
            interpolants.pop()  # an event on the step's start: no new segment
        else:
            times.append(t)
    solution = scipy_rk.OdeSolution(times, interpolants, alt_segment=False)
    return Solution(status, message, float(t), np.asarray(y), solution, t_events, y_events, int(solver.nfev))


def _crossed(g: list[float], g_new: list[float], directions: np.ndarray) -> np.ndarray:
    """Indices of the events whose function crossed zero in their direction over the step."""
    before, after = np.asarray(g), np.asarray(g_new)
    up = (before <= 0) & (after >= 0)
    down = (before >= 0) & (after <= 0)
    return np.nonzero(up & (directions > 0) | down & (directions < 0) | (up | down) & (directions == 0))[0]


def _root(brentq: Callable[..., float], event: Callable, sol: Callable, t_old: float, t: float) -> float:
    """The event's root on the step's dense output, as solve_ivp finds it (Brent, xtol = rtol = 4 eps)."""

    def on_solution(time: float) -> float:
        value = event(time, sol(time))
        if np.isnan(value):
            raise ValueError(f"the event function is NaN at t={time}; the root finder cannot continue")
        return value

    return brentq(on_solution, t_old, t, 4 * EPS, 4 * EPS, BRENT_MAX_ITERATIONS, (), False, True)
