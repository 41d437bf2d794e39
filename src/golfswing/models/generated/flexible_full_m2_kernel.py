"""Flexible-shaft swing, 2 modes, full kinetic energy, the compiled engine's entry points: GENERATED, DO NOT EDIT.

Written by golfswing.models.derivation.codegen for flexible_full_m2_eom;
regenerate with `python -m golfswing.models.derivation`.  The bodies are the generic
ones of golfswing.simulation.flexible_binding; ``args`` is described there.
"""

# ruff: noqa
from numba import njit

from golfswing.models.generated import flexible_full_m2_eom as _eq
from golfswing.simulation import flexible_binding as _binding
from golfswing.simulation.engine import dop853 as _engine

NAME = 'flexible_full_m2'
N_DOF = 4
# [Q, dQ, W_shoulder, W_wrist, E_dissipated]
STATE_SIZE = 11
# False: the actuators are the shoulder and wrist channels (u = tau); True: u = drive @ tau, the
# drive (N_ACTUATORS x 2, row-major) appended to the parameter vector p
DRIVEN = False


@njit(cache=True, nogil=True, inline="always")
def channel_rates(dQ, p):
    """The rates the shoulder and wrist torques work at: the arm's and the wrist's."""
    return dQ[0], dQ[1]


@njit(cache=True, nogil=True)
def rhs(args, t, y, out):
    """The engine's right-hand side: d/dt of the state into out."""
    _binding._rhs(_eq.kernel_solve, _eq.dissipation_power, channel_rates, 4, (0.0, 0.0, 0.0, 0.0), args, t, (y[0], y[1], y[2], y[3]), (y[4], y[5], y[6], y[7]), out)


@njit(cache=True, nogil=True)
def event(args, kind, t, y, K, row):
    """The engine's event function of kind ``kind`` at (t, y); K[row] holds the rates there if row >= 0."""
    ddq = (K[row, 4], K[row, 5], K[row, 6], K[row, 7]) if row >= 0 else (0.0, 0.0, 0.0, 0.0)
    return _binding._event(
        _eq.kernel_solve, _eq.head_acceleration, _eq.head_position, _eq.club_angle, (0.0, 0.0, 0.0, 0.0),
        args, kind, t, (y[0], y[1], y[2], y[3]), (y[4], y[5], y[6], y[7]), ddq, row >= 0,
    )


@njit(cache=True, nogil=True)
def run(args, t0, y0, h0, t_max, breaks, events, levels, cross_t, cross_y, cross_h, tol, max_steps):
    """One run of the engine (golfswing.simulation.engine.dop853.integrate) on this model."""
    return _engine.integrate(
        rhs, event, args, 11, t0, y0, h0, t_max, breaks, events, levels, cross_t, cross_y,
        cross_h, tol, max_steps,
    )
