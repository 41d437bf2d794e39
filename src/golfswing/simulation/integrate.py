"""Integration of a smooth ODE segment up to the first of several events.

Nothing here knows about golf: a right-hand side, a start, an end time and
event functions go in; a dense solution and the event that ended it come out.
Events are located by scipy as roots of the event function on the
integrator's continuous (dense-output) solution, and the segment stops there
so the caller can restart with new equations at the discontinuity.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from golfswing.errors import ParameterError
from golfswing.simulation import scipy_rk
from golfswing.validation import check_fields, ranged, strict_init

Vector = NDArray[np.float64]
RightHandSide = Callable[[float, Vector], Vector]


@dataclass(frozen=True)
class Event:
    """Stop where ``function(t, y)`` crosses zero in ``direction`` (+1, -1, or 0 for either)."""

    name: str
    function: Callable[[float, Vector], float]
    direction: int = 0


#: Who integrates a swing's plan: scipy's solve_ivp (reference), or the compiled engine (compiled; flexible models).
BACKENDS = ("reference", "compiled")
#: The scipy integrators a swing may be solved with.
METHODS = ("DOP853", "RK45", "RK23", "Radau", "BDF", "LSODA")


@strict_init
@dataclass(frozen=True)
class Tolerances:
    """Integrator settings.  The defaults give head speeds converged to ~1e-9 relative.

    Parameters
    ----------
    rtol, atol
        Relative and absolute tolerance of the integrator (1e-14..1e-2).
    method
        A scipy ``solve_ivp`` method (:data:`METHODS`).
    max_step
        The longest step (s; inf = no limit, else 1e-9..1e3).
    """

    rtol: float = ranged(1e-14, 1e-2, unit="", default=1e-10)
    atol: float = ranged(1e-16, 1e-2, unit="", default=1e-10)
    method: str = "DOP853"
    max_step: float = ranged(1e-9, 1e3, unit="s", default=math.inf)

    def __post_init__(self) -> None:
        check_fields(self, "tolerances")
        if self.method not in METHODS:
            raise ParameterError(f"tolerances method: {self.method!r} is not one of {', '.join(METHODS)}")
        if not self.max_step > 0:
            raise ParameterError(f"tolerances max_step: must be positive, got {self.max_step!r} s")

    def tightened(self, factor: float) -> Tolerances:
        """The same settings with both tolerances divided by ``factor``."""
        return Tolerances(self.rtol / factor, self.atol / factor, self.method, self.max_step)


@dataclass(frozen=True)
class Segment:
    """One smooth stretch of a solution, from ``t0`` to ``t1``."""

    t0: float
    t1: float
    y0: Vector
    y1: Vector
    dense: Callable[[float | Vector], Vector]
    event: str | None
    n_rhs: int

    def __call__(self, t: float | Vector) -> Vector:
        return self.dense(t)


class IntegrationFailed(RuntimeError):
    """The integrator could not proceed (step size underflow and the like)."""


def integrate_segment(
    rhs: RightHandSide,
    t0: float,
    y0: Vector,
    t_end: float,
    events: Sequence[Event],
    tolerances: Tolerances = Tolerances(),
) -> Segment:
    """Integrate from ``t0`` until ``t_end`` or the first event, whichever comes first.

    When several events fall on the same instant the first in ``events`` wins.
    """
    y0 = np.asarray(y0, dtype=float)
    wrapped = [_as_scipy_event(event, t0, y0) for event in events]
    if tolerances.method in scipy_rk.METHODS and scipy_rk.load() is not None:
        # scipy's own solver and root finder, without the ~0.4 s import of all of scipy.integrate
        run = scipy_rk.solve(
            tolerances.method, rhs, (t0, t_end), y0, wrapped, tolerances.rtol, tolerances.atol, tolerances.max_step
        )
        status, message, t1, y1, dense = run.status, run.message, run.t, run.y.copy(), run.sol
        t_events, y_events, n_rhs = run.t_events, run.y_events, run.nfev
    else:
        from scipy.integrate import solve_ivp  # on first use, so the CLI starts without scipy

        solution = solve_ivp(
            rhs,
            (t0, t_end),
            np.asarray(y0, dtype=float),
            method=tolerances.method,
            rtol=tolerances.rtol,
            atol=tolerances.atol,
            max_step=tolerances.max_step,
            events=wrapped or None,
            dense_output=True,
        )
        status, message, dense, n_rhs = solution.status, solution.message, solution.sol, int(solution.nfev)
        t1, y1 = float(solution.t[-1]), solution.y[:, -1].copy()
        t_events, y_events = solution.t_events or [], solution.y_events or []
    if status == -1:
        raise IntegrationFailed(message)
    fired: str | None = None
    if status == 1:
        for event, times, states in zip(events, t_events, y_events):
            if len(times) and times[-1] == t1:
                fired = event.name
                y1 = np.array(states[-1], dtype=float)
                break
    return Segment(t0, t1, np.asarray(y0, dtype=float), y1, dense, fired, n_rhs)


def _as_scipy_event(event: Event, t0: float, y0: Vector) -> Callable[[float, Vector], float]:
    # An event that is exactly zero at the start (a rate starting from rest, an
    # angle we just switched at) would be "found" at t0 itself.  Seen from t0 it
    # is on the side it has to cross from, so report that side's sign there.
    at_start = event.function(t0, y0)
    if at_start == 0.0 and event.direction != 0:
        before = -event.direction * np.finfo(float).tiny

        def function(t: float, y: Vector) -> float:
            return before if t == t0 else event.function(t, y)

    else:

        def function(t: float, y: Vector) -> float:
            return event.function(t, y)

    function.terminal = True  # type: ignore[attr-defined]
    function.direction = event.direction  # type: ignore[attr-defined]
    return function
