"""scipy's Runge-Kutta solvers driven without scipy.integrate's __init__ give solve_ivp's results to the bit."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from golfswing.simulation import integrate, scipy_rk
from golfswing.simulation.integrate import Event, Tolerances, integrate_segment


def pendulum(t, y):
    return np.array([y[1], -9.81 * np.sin(y[0]) + 0.3 * np.cos(3.0 * t)])


def angle_zero(t, y):
    return y[0]


def rate_zero(t, y):
    return y[1]


def terminal(function, direction):
    function.terminal, function.direction = True, direction
    return function


@pytest.mark.parametrize("method", scipy_rk.METHODS)
@pytest.mark.parametrize(
    "events, t_end, status",
    [((), 2.0, 0), ((terminal(angle_zero, -1), terminal(rate_zero, 0)), 5.0, 1), ((terminal(angle_zero, 1),), 0.3, 0)],
    ids=["no events", "two events", "none before the end"],
)
def test_bit_identical_to_solve_ivp(method, events, t_end, status):
    y0 = np.array([1.0, 0.0])
    ours = scipy_rk.solve(method, pendulum, (0.0, t_end), y0, events, 1e-8, 1e-8, np.inf)
    ref = solve_ivp(
        pendulum, (0.0, t_end), y0, method=method, rtol=1e-8, atol=1e-8, events=events or None, dense_output=True
    )
    assert ours.status == ref.status == status and ours.nfev == ref.nfev
    assert ours.t == ref.t[-1] and np.array_equal(ours.y, ref.y[:, -1])
    grid = np.linspace(0.0, ours.t, 101)
    assert np.array_equal(ours.sol(grid), ref.sol(grid))
    for mine, theirs in zip(ours.t_events, ref.t_events or []):
        assert np.array_equal(np.asarray(mine), theirs)


def test_integrate_segment_is_the_same_with_and_without_the_private_loader(monkeypatch):
    events = [Event("angle_zero", angle_zero, -1), Event("rate_zero", rate_zero, 0)]
    y0 = np.array([1.0, 0.0])
    ours = integrate_segment(pendulum, 0.0, y0, 5.0, events, Tolerances())
    monkeypatch.setattr(integrate.scipy_rk, "load", lambda: None)  # as if scipy's files had moved
    ref = integrate_segment(pendulum, 0.0, y0, 5.0, events, Tolerances())
    assert (ours.event, ours.t1, ours.n_rhs) == (ref.event, ref.t1, ref.n_rhs) == ("rate_zero", ref.t1, ref.n_rhs)
    assert np.array_equal(ours.y1, ref.y1)
    assert np.array_equal(ours(np.linspace(0, ours.t1, 50)), ref(np.linspace(0, ref.t1, 50)))
