"""The best swing a golfer can make: the wrist (and shoulder) torque history as an optimal-control problem.

The problem keeps Chapter 2's physics and states it as data for the
golf-agnostic transcription of :mod:`golfswing.simulation.collocation`:

- **phases**: the wrist held locked from the start (theta2'' = 0, the holding
  torque follows from eq 2-3), then free; the release time is free, and the
  free phase may be split further into arcs of fixed wrist torque (the
  switching structure, see below);
- **equations**: the model's generated CasADi expressions
  (``golfswing.models.generated.<model>_casadi``: ``accelerations``,
  ``head_velocity``, ``head_acceleration``, ``head_position``, ``club_angle``)
  bound to the model's parameter vector ``model.p``; nothing is retyped;
- **bounds**: while locked, the holding torque may not fall below -T (the
  golfer holds the cock with at most T, as in PW; a positive holding torque
  is the wrist's stopper resisting further cocking); once free, the wrist
  torque is in [-T, T] and the wrist may not re-cock past its initial angle
  (the stopper, a path constraint theta2 >= theta2(0)); the shoulder torque is
  the preset's profile, or a control in [-S, S] with an optional bound on its
  power G1 theta1' <= P;
- **impact** at the free final time: the maximum criterion (d v_h/dt = 0,
  eq 2-5), the vertical one (theta1 + theta2 = 270 deg, eq 2-9), optionally
  at a prescribed ball position (head X at impact, eq 2-8), or the stance
  centre of Chapter 5 (the head passes X = 0 below the shoulder; see
  :func:`stance_center_constraints`);
- **objectives**: v_h at impact (maximized), the wrist effort (integral of
  the golfer's wrist torque squared) for a target v_h; the ball's carry, through a smooth surrogate of the
  impact and flight (:mod:`golfswing.analysis.optimal_carry`).

Every NW, PW, AW and PAW swing of Chapter 2, stopped at its impact, satisfies
these constraints, so the optimum is at least the best grid swing.

The answer is trusted in steps (:func:`solve_optimal_swing`): several starts
(NW and the best PW, AW and PAW grid swings) on a first mesh; the switching
structure of the best (intervals at +T, at -T, or in between) becomes a
multi-phase problem whose switch times are variables; that problem's mesh is
refined until the objective changes by less than ``mesh_tolerance``; the
torque history is re-simulated through :func:`golfswing.simulate` and must
agree (:mod:`golfswing.analysis.optimal_result`).
"""

from __future__ import annotations

import itertools
import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Any, Literal

import numpy as np
from numpy.typing import NDArray

from golfswing.actuation.profiles import TorqueProfile
from golfswing.analysis.optimal_progress import ProgressCallback, Stage, iteration_reporter, report
from golfswing.errors import OptimizationError, ParameterError
from golfswing.models.base import ARM, WRIST, SwingModel
from golfswing.simulation import collocation as co

if TYPE_CHECKING:
    from golfswing.params.base import ParameterSet
    from golfswing.simulation.result import SwingResult

Array = NDArray[np.float64]
Objective = Literal["head-speed", "min-wrist-effort", "carry"]
#: Internal objectives: the smallest / largest ball position at impact (for the message of an unreachable one).
RANGE_OBJECTIVES: tuple[str, ...] = ("ball-position-range", "ball-position-range-max")
OBJECTIVES: tuple[str, ...] = ("head-speed", "min-wrist-effort", "carry")
CRITERIA: tuple[str, ...] = ("maximum", "vertical", "stance-center")

#: A control within this fraction of T of a bound counts as on the bound when the structure is read.
BANG_TOLERANCE = 2e-3
#: The ordinary path checks the lock's limit with this relative slack: the optimum holds exactly -T at its release.
HOLDING_SLACK = 1e-6


@dataclass(frozen=True)
class OptimalSwingProblem:
    """The golf problem as data (units in the names).

    ``shoulder`` is the preset's shoulder torque profile; with
    ``shoulder_torque_max_Nm`` set the shoulder torque becomes a control in
    [-S, S] instead (and ``shoulder_power_max_W`` bounds G1 theta1').
    ``objective`` ``min-wrist-effort`` needs ``target_head_speed_m_s``; ``carry`` needs ``carry``, the
    surrogate's terms (:class:`golfswing.analysis.optimal_carry.CarryTerms`: the carry as a Mayer term of the
    impact state and the box it holds in).
    """

    params: ParameterSet
    model: SwingModel
    shoulder: TorqueProfile
    wrist_torque_max_Nm: float
    criterion: str = "maximum"
    objective: str = "head-speed"
    target_head_speed_m_s: float | None = None
    ball_position_m: float | None = None
    shoulder_torque_max_Nm: float | None = None
    shoulder_power_max_W: float | None = None
    carry: Any = None

    def __post_init__(self) -> None:
        T = self.wrist_torque_max_Nm
        if not (isinstance(T, (int, float)) and math.isfinite(T) and T > 0):
            raise ParameterError(f"wrist_torque_max_Nm: must be a positive number of N m, got {T!r}")
        if self.criterion not in CRITERIA:
            raise ParameterError(f"criterion {self.criterion!r}: expected one of {', '.join(CRITERIA)}")
        if self.objective not in (*OBJECTIVES, *RANGE_OBJECTIVES):
            raise ParameterError(f"objective {self.objective!r}: expected one of {', '.join(OBJECTIVES)}")
        if self.objective == "min-wrist-effort":
            v = self.target_head_speed_m_s
            if v is None:
                raise ParameterError("objective min-wrist-effort: needs target_head_speed_m_s")
            if not (math.isfinite(v) and v > 0):
                raise ParameterError(f"target_head_speed_m_s: must be a positive speed in m/s, got {v!r}")
        elif self.target_head_speed_m_s is not None:
            raise ParameterError("target_head_speed_m_s: only used by objective min-wrist-effort")
        if (self.objective == "carry") != (self.carry is not None):
            raise ValueError("objective 'carry' and the carry surrogate's terms go together")
        if self.ball_position_m is not None and not math.isfinite(self.ball_position_m):
            raise ParameterError(f"ball_position_m: must be a finite distance in m, got {self.ball_position_m!r}")
        if self.ball_position_m is not None and self.criterion == "stance-center":
            raise ParameterError(
                "ball_position_m: the stance-center criterion already puts the ball at X = 0; give one or the other"
            )
        S, P = self.shoulder_torque_max_Nm, self.shoulder_power_max_W
        if S is not None and not (math.isfinite(S) and S > 0):
            raise ParameterError(f"shoulder_torque_max_Nm: must be a positive number of N m, got {S!r}")
        if P is not None:
            if S is None:
                raise ParameterError("shoulder_power_max_W: needs shoulder_torque_max_Nm (the shoulder as a control)")
            if not (math.isfinite(P) and P > 0):
                raise ParameterError(f"shoulder_power_max_W: must be a positive power in W, got {P!r}")

    @property
    def shoulder_is_control(self) -> bool:
        return self.shoulder_torque_max_Nm is not None

    @property
    def stopper_angle_rad(self) -> float:
        """The wrist may not cock past its initial angle (rad)."""
        return float(self.model.initial_state()[0][WRIST])

    @property
    def lock_ends_after_natural_release(self) -> bool:
        """Whether the lock must end at or after the natural release (:func:`release_not_before_natural`): by the
        stance-center criterion, whose optimum otherwise released at once (a model's problem may ask it more)."""
        return self.criterion == "stance-center"

    def transcribed(self, structure: Sequence[Arc], degree: int = 3) -> co.Problem:
        """This problem with a given arc structure as a collocation problem (a model's problem may add to it)."""
        return transcribe(self, structure, degree)

    def solver_options(self, on_iteration: Callable[[int, float], None] | None = None) -> co.SolverOptions:
        """IPOPT's settings for this problem's solves (``on_iteration`` hears of each iteration)."""
        return _ipopt(on_iteration=on_iteration)


# -- the structure of a solution: which arcs, in which order ------------------------------------------------------


@dataclass(frozen=True)
class Arc:
    """A phase of the transcription: the wrist ``locked``, or free with torque ``level`` x T (None: any in [-T, T])."""

    wrist: Literal["locked", "free"]
    level: float | None = None
    intervals: int = 20
    ends_at_time_s: float | None = None  # a shoulder-profile breakpoint pins this arc's end
    holder: Literal["stopper", "golfer"] | None = None  # who supplies a locked arc's holding torque (None: either)
    shoulder_level: float | None = None  # the shoulder as a control: fixed at this x S (None: any in its bounds)

    @property
    def label(self) -> str:
        shoulder = "" if self.shoulder_level is None else f", shoulder {self.shoulder_level:+g}S"
        if self.wrist == "locked":
            return ("locked" if self.holder is None else f"locked ({self.holder})") + shoulder
        return ("free" if self.level is None else f"free {self.level:+g}T") + shoulder


def default_structure(locked_intervals: int = 16, free_intervals: int = 48) -> tuple[Arc, ...]:
    """Locked, then free with the wrist torque a control on every interval."""
    return (Arc("locked", intervals=locked_intervals), Arc("free", intervals=free_intervals))


# -- symbolic model ------------------------------------------------------------------------------------------


class SymbolicSwing:
    """The model's generated CasADi expressions bound to its parameters, as CasADi functions of (x, u, t).

    x = [q, q'], u = [G2, G1] (the wrist torque, and the shoulder torque when it
    is a control), t the time from the start of the downswing (the preset's
    shoulder profile depends on it).  Each function is built once from SX
    symbols and called by the transcription at every collocation point.
    """

    def __init__(self, problem: OptimalSwingProblem) -> None:
        import casadi

        from golfswing.models.generated import load_casadi

        self.problem = problem
        model = problem.model
        eq = load_casadi(model.equations.NAME)
        n = self.n = model.n_dof
        p = casadi.DM(model.p)
        drive = casadi.DM(model.drive)
        table = None if problem.shoulder_is_control else profile_table(problem.shoulder)
        x, u, t = casadi.SX.sym("x", 2 * n), casadi.SX.sym("u", 2), casadi.SX.sym("t")
        q, qd = x[:n], x[n:]
        shoulder = u[1] if table is None else piecewise_linear_expression(*table, t)
        functions: dict[str, Any] = {}
        for locked in (True, False):
            tau = casadi.vertcat(shoulder, 0 if locked else u[0])
            ddq, hold = eq.accelerations(q, qd, p, casadi.mtimes(drive, tau), (WRIST,) if locked else ())
            tag = "locked" if locked else "free"
            functions[f"dynamics_{tag}"] = casadi.Function(f"dynamics_{tag}", [x, u, t], [casadi.vertcat(qd, ddq)])
            if locked:
                functions["holding_torque"] = casadi.Function("holding_torque", [x, u, t], [hold[WRIST]])
            else:
                ax = eq.head_acceleration(q, qd, ddq, p)[0]
                functions["head_acceleration_x"] = casadi.Function("head_acceleration_x", [x, u, t], [ax])
        functions["shoulder_torque"] = casadi.Function("shoulder_torque", [x, u, t], [shoulder])
        velocity = eq.head_velocity(q, qd, p)
        functions["head_velocity"] = casadi.Function("head_velocity", [x], [velocity])
        functions["head_speed"] = casadi.Function("head_speed", [x], [velocity[0]])
        position = eq.head_position(q, p)
        functions["head_x"] = casadi.Function("head_x", [x], [position[0]])
        # the head's angle about the shoulder, pi/2 at the stance centre (X = 0 below it), rising as the head
        # swings down and through; its branch cut (+-pi) lies ahead of the shoulder at its height
        functions["head_polar_angle"] = casadi.Function(
            "head_polar_angle", [x], [casadi.atan2(-position[1], -position[0])]
        )
        functions["club_angle"] = casadi.Function("club_angle", [x], [eq.club_angle(q, p)])
        self.functions = functions

    def dynamics(self, locked: bool) -> co.Dynamics:
        return self.functions["dynamics_locked" if locked else "dynamics_free"]  # type: ignore[no-any-return]

    def holding_torque(self, x: Any, u: Any, t: Any) -> Any:
        return self.functions["holding_torque"](x, u, t)

    def shoulder_torque(self, x: Any, u: Any, t: Any) -> Any:
        return self.functions["shoulder_torque"](x, u, t)

    def head_acceleration_x(self, x: Any, u: Any, t: Any) -> Any:
        return self.functions["head_acceleration_x"](x, u, t)

    def head_velocity(self, x: Any) -> Any:
        return self.functions["head_velocity"](x)

    def head_speed(self, x: Any) -> Any:
        return self.functions["head_speed"](x)

    def head_x(self, x: Any) -> Any:
        return self.functions["head_x"](x)

    def head_polar_angle(self, x: Any) -> Any:
        return self.functions["head_polar_angle"](x)

    def club_angle(self, x: Any) -> Any:
        return self.functions["club_angle"](x)


def profile_table(profile: TorqueProfile) -> tuple[list[float], list[float]]:
    """(times, values) of a piecewise-linear shoulder profile (constant, ramp, trapezoid, table).

    The profile is sampled at 0 and its breakpoints; the midpoints are checked,
    so a profile that is not piecewise linear between its breakpoints is refused.
    """
    times = sorted({0.0, *(float(b) for b in profile.breakpoints if b > 0)})
    if len(times) == 1:
        times.append(1.0)
    values = [float(profile(t)) for t in times]
    probes = [*(0.5 * (a + b) for a, b in itertools.pairwise(times)), times[-1] + 1.0]
    for t in probes:
        expected = float(np.interp(t, times, values))
        if abs(float(profile(t)) - expected) > 1e-9 * max(1.0, abs(expected)):
            raise ParameterError(
                f"shoulder torque {profile.describe()}: the optimizer needs a piecewise-linear profile "
                "(constant, ramp, trapezoid or a table), or --shoulder-torque-max to make it a control"
            )
    return times, values


def piecewise_linear_expression(times: Sequence[float], values: Sequence[float], t: Any) -> Any:
    """The piecewise-linear interpolant of (times, values) at t as a CasADi expression, constant outside."""
    import casadi

    out = values[0]
    for (a, va), (b, vb) in zip(zip(times, values), zip(times[1:], values[1:])):
        if vb != va:
            out = out + (vb - va) / (b - a) * (casadi.fmin(casadi.fmax(t, a), b) - a)
    return out


# -- transcription -----------------------------------------------------------------------------------------------


def transcribe(problem: OptimalSwingProblem, structure: Sequence[Arc], degree: int = 3) -> co.Problem:
    """The golf problem with a given arc structure as a collocation problem (controls u = [G2, G1])."""
    import casadi

    sym = SymbolicSwing(problem)
    n = sym.n
    T = problem.wrist_torque_max_Nm
    S = problem.shoulder_torque_max_Nm
    effort = problem.objective == "min-wrist-effort"
    stopper = problem.stopper_angle_rad
    shoulder_lo, shoulder_hi = (-S, S) if S is not None else (0.0, 0.0)
    phases = []
    for k, arc in enumerate(structure):
        locked = arc.wrist == "locked"
        path: list[co.PathConstraint] = []
        if locked:
            # the lock's holding torque: a positive one is the stopper's, a negative one (>= -T) the golfer's
            wrist_lo = wrist_hi = 0.0
            low, high = {"stopper": (0.0, math.inf), "golfer": (-T, 0.0), None: (-T, math.inf)}[arc.holder]
            path.append(co.PathConstraint("holding_torque", sym.holding_torque, low, high))
        elif arc.level is None:
            wrist_lo, wrist_hi = -T, T
        else:
            wrist_lo = wrist_hi = float(arc.level) * T
        if problem.shoulder_power_max_W is not None:
            P = problem.shoulder_power_max_W
            path.append(
                co.PathConstraint(
                    "shoulder_power", lambda x, u, t: sym.shoulder_torque(x, u, t) * x[n + ARM], -math.inf, P
                )
            )
        pinned = problem.ball_position_m is not None or problem.objective in (*RANGE_OBJECTIVES, "carry")
        if not locked and problem.criterion == "maximum" and pinned:
            # the ordinary path's impact is the first maximum of v_h after the release: with the impact pinned to a
            # ball position the optimum could otherwise pass an earlier maximum on its way there
            path.append(co.PathConstraint("head_speed_rising", sym.head_acceleration_x, 0.0, math.inf))
        if not locked and problem.criterion == "stance-center":
            path.append(stance_center_path(sym))
        state_lo = [-math.inf] * (2 * n)
        # with the shoulder a control the lock may end early (a dip of G1 brings the holding torque to -T), so the
        # stopper must hold on every free arc; with the preset's profile a -T arc after the lock cannot reach it
        releases_at_limit = _releases_at_limit(structure, k) and not problem.shoulder_is_control
        if not locked and not releases_at_limit:
            state_lo[WRIST] = stopper  # the stopper: no re-cocking past the initial angle
        if not locked and problem.criterion == "stance-center":
            state_lo[n + ARM] = ARM_RATE_MIN_RAD_S  # the ordinary path ends a swing whose arm stalls
        running: Callable[[Any, Any, Any], Any] | None = None
        if effort:
            if not locked:
                running = lambda x, u, t: u[0] ** 2  # noqa: E731
            elif arc.holder == "golfer":
                running = lambda x, u, t: sym.holding_torque(x, u, t) ** 2  # noqa: E731
            elif arc.holder is None:
                running = lambda x, u, t: casadi.fmin(sym.holding_torque(x, u, t), 0.0) ** 2  # noqa: E731
        # a smooth optimum (least effort) converges much faster with linear controls; bang arcs are constant
        # the golfer does not brake the arm before the release (else the optimum waits at the top, ill-posed)
        shoulder_bounds = (max(shoulder_lo, 0.0) if locked else shoulder_lo, shoulder_hi)
        if S is not None and arc.shoulder_level is not None:
            shoulder_bounds = (arc.shoulder_level * S, arc.shoulder_level * S)
        # (the shoulder as a control too: its power-limited arcs are smooth)
        order = 1 if (effort and not locked and arc.level is None) or problem.shoulder_is_control else 0
        phases.append(
            co.Phase(
                name=f"{k}:{arc.label}",
                n_states=2 * n,
                n_controls=2,
                dynamics=sym.dynamics(locked),
                control_lower=[wrist_lo, shoulder_bounds[0]],
                control_upper=[wrist_hi, shoulder_bounds[1]],
                duration_bounds=(1e-3 if k == 0 else 0.0, 2.0),
                intervals=arc.intervals,
                state_lower=state_lo,
                path=path,
                running_cost=running,
                control_order=order,
            )
        )
    boundary: list[co.BoundaryConstraint] = []
    for k, arc in enumerate(structure):
        if _releases_at_limit(structure, k) and not problem.shoulder_is_control:
            # a -T arc straight after the lock starts where the holding torque reaches -T (the stopper bound and
            # the lock's bound would otherwise meet at the release, a degenerate corner for IPOPT)
            boundary.append(
                co.BoundaryConstraint(
                    "release_at_limit",
                    lambda e, k=k: sym.holding_torque(e.x_end[k - 1], e.u_end[k - 1], e.t_end[k - 1]),
                    -T,
                    -T,
                )
            )
        last_lock = arc.wrist == "locked" and k + 1 < len(structure) and structure[k + 1].wrist == "free"
        if last_lock and problem.lock_ends_after_natural_release:
            boundary.append(release_not_before_natural(sym, k))
        if arc.ends_at_time_s is not None:
            b = arc.ends_at_time_s
            boundary.append(co.BoundaryConstraint(f"breakpoint_{k}", lambda e, k=k: e.t_end[k], b, b))
    if structure[-1].wrist == "locked":
        raise ParameterError("the last arc must have the wrist free: impact is looked for once the wrist is free")
    if problem.criterion == "maximum":
        boundary.append(
            co.BoundaryConstraint(
                "impact",
                lambda e: sym.head_acceleration_x(e.x_end[-1], e.u_end[-1], e.t_end[-1]) / 1000.0,
                0.0,
                0.0,
            )
        )
    elif problem.criterion == "stance-center":
        boundary += stance_center_constraints(sym)
    else:
        boundary.append(
            co.BoundaryConstraint("impact", lambda e: sym.club_angle(e.x_end[-1]) - 1.5 * math.pi, 0.0, 0.0)
        )
    if problem.ball_position_m is not None:
        X = problem.ball_position_m
        boundary.append(co.BoundaryConstraint("ball_position", lambda e: sym.head_x(e.x_end[-1]), X, X))
    if effort:
        V = float(problem.target_head_speed_m_s)  # type: ignore[arg-type]
        boundary.append(co.BoundaryConstraint("target_head_speed", lambda e: sym.head_speed(e.x_end[-1]), V, math.inf))
        mayer = None
    elif problem.objective == "carry":
        mayer = lambda e: -problem.carry.carry(sym, e.x_end[-1])  # noqa: E731
        boundary += problem.carry.boundary(sym)
    elif problem.objective == "ball-position-range":
        mayer = lambda e: sym.head_x(e.x_end[-1])  # noqa: E731
    elif problem.objective == "ball-position-range-max":
        mayer = lambda e: -sym.head_x(e.x_end[-1])  # noqa: E731
    else:
        mayer = lambda e: -sym.head_speed(e.x_end[-1])  # noqa: E731
    q0, qd0 = problem.model.initial_state()
    return co.Problem(
        phases=phases,
        initial_state=[*q0, *qd0],
        mayer=mayer,
        boundary=boundary,
        degree=degree,
    )


#: The arm keeps at least this rate once the wrist is free (rad/s): the ordinary path stops a swing whose arm
#: stalls (TorqueTooWeak).  Measured: the robot-club optimum at T = 15 N m by the stance-center criterion braked
#: the arm with the wrist's reaction after the shoulder trapezoid ended, and its re-simulation stalled at 250.6 deg.
#: This bound and :func:`release_not_before_natural` hold for the stance-center criterion only on the rigid model,
#: where they were found needed (the flexible problem asks the second more: its ``lock_ends_after_natural_release``):
#: with both on every problem, the lampsa-driver problem with the ball at 0.4 m (where neither is
#: active) ended on its 64-interval mesh at IPOPT's Feasible_Point_Found instead of 50.22837 m/s.
ARM_RATE_MIN_RAD_S = 0.1
#: The release comes this share of T past the natural release at least (N m per N m), so that the ordinary path
#: meets the natural release first (the two events at one instant would race).
NATURAL_RELEASE_SLACK = 1e-4


def release_not_before_natural(sym: SymbolicSwing, k: int) -> co.BoundaryConstraint:
    """The lock of arc k ends with the golfer holding (holding torque <= 0): no release before the natural one.

    The ordinary path (:class:`golfswing.actuation.schedule.ScheduledWrist`) refuses a release angle before the
    natural release point (the wrist would have to be pushed open off its stopper, "casting"), so an optimum
    there could not be verified; every NW, PW, AW and PAW swing releases at or after it.  Measured: without this
    bound the robot-club optimum at T = 15 N m by the stance-center criterion released at t = 1 ms and spun the
    club 247 deg about the wrist with the arm at 120-127 deg (32.8 m/s), a swing the ordinary path cannot run.
    """
    problem = sym.problem
    limit = -NATURAL_RELEASE_SLACK * problem.wrist_torque_max_Nm
    return co.BoundaryConstraint(
        f"release_not_before_natural_{k}",
        lambda e: sym.holding_torque(e.x_end[k], e.u_end[k], e.t_end[k]),
        -math.inf,
        limit,
    )


#: The head's polar angle about the shoulder (:meth:`SymbolicSwing.head_polar_angle`) at the stance centre (rad).
STANCE_CENTER_ANGLE = 0.5 * math.pi


def stance_center_path(sym: SymbolicSwing) -> co.PathConstraint:
    """On a free arc the head has not yet reached the stance centre: its polar angle stays <= pi/2.

    The ordinary path's impact by the stance-center criterion is the first time after the release that the
    head's X rises through 0 (:data:`golfswing.analysis.criteria.CRITERIA`, direction +1, armed once the wrist
    is free).  The head swings about the shoulder with its polar angle (pi/2 at X = 0 below the shoulder, -pi/2
    at X = 0 above it) rising from the top of the swing; a swing whose angle passed pi/2 before the final time
    has met that X = 0 crossing earlier, which this constraint rules out.  Every grid swing released with the
    head above or behind the stance centre keeps it (measured on lampsa-driver and robot-club: the angle rises
    monotonically from -151 deg and -124 deg to 90 deg).  The falling crossing of X = 0 above the shoulder
    (at -pi/2, where the lampsa-driver swing is just after its release) is no impact and is allowed.
    """
    return co.PathConstraint(
        "head_before_stance_center", lambda x, u, t: sym.head_polar_angle(x), -math.inf, STANCE_CENTER_ANGLE
    )


def stance_center_constraints(sym: SymbolicSwing) -> list[co.BoundaryConstraint]:
    """Impact at the stance centre: the head at X = 0 below the shoulder, moving towards +X (the event's
    direction); with :func:`stance_center_path` on the free arcs it is the first such crossing."""
    return [
        co.BoundaryConstraint("impact", lambda e: sym.head_x(e.x_end[-1]), 0.0, 0.0),
        co.BoundaryConstraint(
            "impact_below_shoulder", lambda e: sym.head_polar_angle(e.x_end[-1]), 0.0, STANCE_CENTER_ANGLE
        ),
        co.BoundaryConstraint("impact_towards_target", lambda e: sym.head_speed(e.x_end[-1]), 0.0, math.inf),
    ]


def _releases_at_limit(structure: Sequence[Arc], k: int) -> bool:
    """Arc k is a -T bang arc that follows the lock directly."""
    return (
        k > 0
        and structure[k].wrist == "free"
        and structure[k].level is not None
        and structure[k].level < 0
        and structure[k - 1].wrist == "locked"
    )


# -- initial guesses -------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Trajectory:
    """Samples of a swing in absolute time: states [q, q'], wrist and shoulder torque (N m)."""

    times: Array
    states: Array
    wrist_torque: Array
    shoulder_torque: Array

    def at(self, t: float) -> tuple[Array, float, float]:
        state = np.array([np.interp(t, self.times, column) for column in self.states.T])
        return (
            state,
            float(np.interp(t, self.times, self.wrist_torque)),
            float(np.interp(t, self.times, self.shoulder_torque)),
        )

    @classmethod
    def of_swing(cls, swing: SwingResult, dt: float = 5e-4) -> Trajectory:
        from golfswing.simulation.result import history_coordinate_columns

        h = swing.sample(dt)
        names = history_coordinate_columns(swing.model)
        states = np.column_stack([h[value] for value, _, _ in names] + [h[rate] for _, rate, _ in names])
        # the history's wrist torque is the holding torque while locked: the golfer supplies its negative part
        wrist = np.where(h["wrist_locked"] > 0.5, np.minimum(h["wrist_torque_Nm"], 0.0), h["wrist_torque_Nm"])
        return cls(h["time_s"], states, wrist, h["shoulder_torque_Nm"])

    @classmethod
    def of_solution(cls, solution: co.OCPSolution, per_interval: int = 4) -> Trajectory:
        times, states, wrist, shoulder = [], [], [], []
        for phase in solution.phases:
            for i in range(len(phase.controls)):
                a, b = phase.node_times[i], phase.node_times[i + 1]
                for s in np.linspace(0.0, 1.0, per_interval, endpoint=False):
                    t = a + s * (b - a)
                    times.append(t)
                    states.append(phase.state_at(t))
                    wrist.append(phase.controls[i, 0])
                    shoulder.append(phase.controls[i, 1])
        last = solution.phases[-1]
        times.append(last.t1)
        states.append(last.node_states[-1])
        wrist.append(last.controls[-1, 0])
        shoulder.append(last.controls[-1, 1])
        order = np.argsort(times, kind="stable")
        return cls(
            np.asarray(times)[order], np.asarray(states)[order], np.asarray(wrist)[order], np.asarray(shoulder)[order]
        )


def guess_for(structure: Sequence[Arc], trajectory: Trajectory, arc_ends: Sequence[float]) -> co.Guess:
    """A guess for the arcs ending at the absolute times ``arc_ends``, read off a trajectory."""
    starts = [0.0, *arc_ends[:-1]]
    durations = [max(b - a, 1e-4) for a, b in zip(starts, arc_ends)]

    def state(k: int) -> Callable[[float], Array]:
        return lambda s: trajectory.at(starts[k] + s * durations[k])[0]

    def control(k: int) -> Callable[[float], list[float]]:
        def u(s: float) -> list[float]:
            _, wrist, shoulder = trajectory.at(starts[k] + s * durations[k])
            return [wrist, shoulder]

        return u

    return co.Guess(durations, [state(k) for k in range(len(structure))], [control(k) for k in range(len(structure))])


# -- the switching structure -------------------------------------------------------------------------------------------


def read_structure(
    problem: OptimalSwingProblem, solution: co.OCPSolution, free_intervals: int, min_intervals: int = 4
) -> tuple[tuple[Arc, ...], list[float]]:
    """The arcs of a solution on the default structure, and their end times (s).

    Free-phase intervals with the wrist torque within ``BANG_TOLERANCE`` of +T or
    -T are bang arcs; runs of two or more intervals in between are arcs where the
    torque stays a control; a single interval between two arcs is where they
    switch, at the instant that gives the interval's mean torque.
    Time breakpoints of the shoulder profile split the arc they fall in.
    """
    T = problem.wrist_torque_max_Nm
    locked = [p for p in solution.phases if ":locked" in p.name]
    free = [p for p in solution.phases if ":locked" not in p.name]
    if len(locked) != 1 or len(free) != 1:
        raise ValueError("read_structure reads a solution of the default structure (locked, free)")
    phase = free[0]
    if problem.shoulder_is_control:
        return _read_two_channels(problem, locked[0], phase, free_intervals, min_intervals)
    level = phase.controls[:, 0] / T
    classes = np.where(level > 1 - BANG_TOLERANCE, 1, np.where(level < -1 + BANG_TOLERANCE, -1, 0))
    runs: list[list[int]] = []  # [class, first, last]
    for i, c in enumerate(classes):
        if runs and runs[-1][0] == c:
            runs[-1][2] = i
        else:
            runs.append([int(c), i, i])
    # a single interior interval at either end, or between two arcs of one level, belongs to its neighbour
    for k, run in enumerate(runs):
        if run[0] == 0 and run[1] == run[2] and len(runs) > 1:
            before = runs[k - 1][0] if k > 0 else None
            after = runs[k + 1][0] if k < len(runs) - 1 else None
            if before is None or after is None or before == after:
                run[0] = int(after if before is None else before)
    merged: list[list[int]] = []
    for run in runs:
        if merged and merged[-1][0] == run[0]:
            merged[-1][2] = run[2]
        else:
            merged.append(list(run))
    runs = merged
    # a single interior interval between arcs of opposite levels is where they switch
    arcs: list[tuple[int, float, float]] = []  # class, start time, end time
    times = phase.node_times
    k = 0
    while k < len(runs):
        c, first, last = runs[k]
        if c == 0 and first == last and 0 < k < len(runs) - 1:
            before, after = runs[k - 1][0], runs[k + 1][0]
            if before != after and before != 0 and after != 0:
                v = level[first]
                share = min(max((v - after) / (before - after), 0.0), 1.0)
                switch = times[first] + share * (times[first + 1] - times[first])
                arcs[-1] = (arcs[-1][0], arcs[-1][1], switch)
                runs[k + 1][1] = first + 1
                arcs.append((after, switch, times[runs[k + 1][2] + 1]))
                k += 2
                continue
        start = times[first] if not arcs else arcs[-1][2]
        end = times[last + 1]
        if arcs and arcs[-1][0] == c:
            arcs[-1] = (c, arcs[-1][1], end)
        else:
            arcs.append((c, start, end))
        k += 1
    free_duration = phase.t1 - phase.t0
    n_locked = max(min_intervals, free_intervals // 3)
    structure: list[Arc] = [Arc("locked", intervals=n_locked)]
    ends = [locked[0].t1]
    if problem.objective == "min-wrist-effort":
        # the golfer's effort starts where the holding torque turns negative (the natural release point): two arcs
        crossing = _holding_zero(problem, locked[0])
        if crossing is not None:
            share = (crossing - locked[0].t0) / max(locked[0].duration, 1e-12)
            structure = [
                Arc("locked", intervals=max(2, round(n_locked * share)), holder="stopper"),
                Arc("locked", intervals=max(2, round(n_locked * (1 - share))), holder="golfer"),
            ]
            ends = [crossing, locked[0].t1]
    for c, start, end in arcs:
        n = max(min_intervals, round(free_intervals * (end - start) / free_duration))
        structure.append(Arc("free", None if c == 0 else float(c), n))
        ends.append(end)
    return _split_at_breakpoints(problem, structure, ends)


def _bang_classes(values: Array, bound: float) -> Array:
    """+1 / -1 where a control is within BANG_TOLERANCE of +bound / -bound, 0 in between."""
    level = values / bound
    return np.where(level > 1 - BANG_TOLERANCE, 1, np.where(level < -1 + BANG_TOLERANCE, -1, 0))


def _read_two_channels(
    problem: OptimalSwingProblem,
    locked: co.PhaseSolution,
    phase: co.PhaseSolution,
    free_intervals: int,
    min_intervals: int,
) -> tuple[tuple[Arc, ...], list[float]]:
    """The structure when the shoulder torque is a control too: runs of (wrist class, shoulder class).

    A run of one interval between two others is where they switch (joined to the run before it, the switch at
    its end node); the structured solve moves the switch times.  A last run of one interval is an arc of its own
    (the arm braked just before impact: a check of the arm whips the club).  The lock's shoulder torque stays a
    control.
    """
    wrist = _bang_classes(phase.controls[:, 0], problem.wrist_torque_max_Nm)
    shoulder = _bang_classes(phase.controls[:, 1], float(problem.shoulder_torque_max_Nm))
    runs: list[list[Any]] = []  # [(wrist, shoulder), first, last]
    for i, pair in enumerate(zip(wrist.tolist(), shoulder.tolist())):
        if runs and runs[-1][0] == pair:
            runs[-1][2] = i
        else:
            runs.append([pair, i, i])
    joined: list[list[Any]] = []
    for k, run in enumerate(runs):
        interior = run[1] == run[2] and k < len(runs) - 1
        if joined and (interior or joined[-1][0] == run[0]):
            joined[-1][2] = run[2]
        else:
            joined.append(run)
    if len(joined) > 1 and joined[0][1] == joined[0][2]:
        joined[1][1] = joined[0][1]
        joined.pop(0)
    n_locked = max(min_intervals, free_intervals // 3)
    # a lock with the shoulder at one bound throughout keeps it there (else the shoulder stays a control)
    lock_classes = set(_bang_classes(locked.controls[:, 1], float(problem.shoulder_torque_max_Nm)).tolist())
    lock_level = float(lock_classes.pop()) if len(lock_classes) == 1 and 0 not in lock_classes else None
    structure = [Arc("locked", intervals=n_locked, shoulder_level=lock_level)]
    ends = [locked.t1]
    times = phase.node_times
    for (w, sh), first, last in joined:
        n = max(min_intervals, round(free_intervals * (last + 1 - first) / len(wrist)))
        structure.append(Arc("free", None if w == 0 else float(w), n, shoulder_level=None if sh == 0 else float(sh)))
        ends.append(float(times[last + 1]))
    return tuple(structure), ends


def _holding_zero(problem: OptimalSwingProblem, phase: co.PhaseSolution) -> float | None:
    """Where the holding torque of a locked phase first falls through zero (s), by linear interpolation."""
    model, n = problem.model, problem.model.n_dof
    torques = [
        model.accelerations(x[:n], x[n : 2 * n], _shoulder_at(problem, phase, t), 0.0, True)[1]
        for t, x in zip(phase.node_times, phase.node_states)
    ]
    for k in range(1, len(torques)):
        if torques[k - 1] > 0.0 >= torques[k]:
            share = torques[k - 1] / (torques[k - 1] - torques[k])
            return float(phase.node_times[k - 1] + share * (phase.node_times[k] - phase.node_times[k - 1]))
    return None


def _shoulder_at(problem: OptimalSwingProblem, phase: co.PhaseSolution, t: float) -> float:
    """G1 at time t of a solution's phase (N m): its control, or the preset's profile."""
    return float(phase.control_at(t)[1]) if problem.shoulder_is_control else float(problem.shoulder(t))


def _split_at_breakpoints(
    problem: OptimalSwingProblem, structure: list[Arc], ends: list[float]
) -> tuple[tuple[Arc, ...], list[float]]:
    """Split arcs at the shoulder profile's time breakpoints (kinks), so that each arc is smooth."""
    if problem.shoulder_is_control:
        return tuple(structure), ends
    kinks = sorted(b for b in problem.shoulder.breakpoints if 0 < b < ends[-1])
    out: list[Arc] = []
    out_ends: list[float] = []
    start = 0.0
    for arc, end in zip(structure, ends):
        inside = [b for b in kinks if start + 1e-6 < b < end - 1e-6]
        pieces = [start, *inside, end]
        for a, b in itertools.pairwise(pieces):
            n = max(4, round(arc.intervals * (b - a) / max(end - start, 1e-12)))
            out.append(replace(arc, intervals=n, ends_at_time_s=b if b in inside else None))
            out_ends.append(b)
        start = end
    return tuple(out), out_ends


def refined(structure: Sequence[Arc], factor: float) -> tuple[Arc, ...]:
    return tuple(replace(arc, intervals=max(2, round(arc.intervals * factor))) for arc in structure)


def describe_structure(structure: Sequence[Arc]) -> str:
    return " -> ".join(arc.label for arc in structure)


# -- the solve -------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class StartRecord:
    """One start of the first solve."""

    name: str
    status: str
    objective: float | None
    iterations: int
    time_s: float


@dataclass(frozen=True)
class MeshRecord:
    """One mesh of the refinement: its intervals and the objective there."""

    intervals: int
    objective: float
    relative_change: float | None
    status: str
    time_s: float


@dataclass(frozen=True)
class OptimalSolve:
    """What the optimizer found, before verification."""

    problem: OptimalSwingProblem
    solution: co.OCPSolution
    structure: tuple[Arc, ...]
    first: co.OCPSolution
    starts: tuple[StartRecord, ...]
    meshes: tuple[MeshRecord, ...]
    solver_time_s: float
    structured: bool
    notes: tuple[str, ...] = field(default_factory=tuple)


def _ipopt(tol: float = 1e-9, on_iteration: Callable[[int, float], None] | None = None) -> co.SolverOptions:
    return co.SolverOptions(tol=tol, max_iter=3000, on_iteration=on_iteration)


class _Reporter:
    """The progress callback of one solve_optimal_swing run: the stage it is in, and IPOPT's iterations."""

    def __init__(self, progress: ProgressCallback | None) -> None:
        self.progress = progress
        self.where: tuple[Stage, str, float] = ("start", "", 0.0)

    def stage(self, stage: Stage, message: str, share: float = 0.0) -> None:
        self.where = (stage, message, share)
        report(self.progress, stage, message, share)

    def on_iteration(self, iteration: int, objective: float) -> None:
        hook = iteration_reporter(self.progress, *self.where)
        if hook is not None:
            hook(iteration, objective)

    @property
    def hook(self) -> Callable[[int, float], None] | None:
        return None if self.progress is None else self.on_iteration


class NoStartConverged(OptimizationError):
    """IPOPT converged from none of the starts on the first mesh (callers may add why the problem is infeasible)."""


def first_solves(
    problem: OptimalSwingProblem,
    starts: dict[str, SwingResult],
    free_intervals: int,
    reporter: _Reporter,
    structure: tuple[Arc, ...] | None = None,
    arc_ends: Callable[[SwingResult], list[float]] | None = None,
) -> tuple[tuple[Arc, ...], co.OCPSolution, list[StartRecord], float]:
    """Every start on the first mesh of ``structure`` (default: the default structure), each guess's arcs ending
    at ``arc_ends(swing)`` (default: the release and the impact): (that structure, the best solution, the
    records, the solver time in s).  Raises :class:`~golfswing.errors.OptimizationError` when no start
    converges."""
    if not starts:
        raise ValueError("solve_optimal_swing needs at least one start")
    solver_time = 0.0
    base = structure or default_structure(max(8, free_intervals // 3), free_intervals)
    first_problem = co.Transcription(problem.transcribed(base), problem.solver_options(on_iteration=reporter.hook))
    records: list[StartRecord] = []
    best: co.OCPSolution | None = None
    first_total = sum(arc.intervals for arc in base)
    for k, (name, swing) in enumerate(starts.items()):
        reporter.stage(
            "start", f"first mesh ({first_total} intervals), start {k + 1}/{len(starts)}: {name}", k / len(starts)
        )
        if arc_ends is None:
            release = swing.release.time_s if swing.release is not None else swing.impact.time_s / 2
            ends = [release, swing.impact.time_s]
        else:
            ends = arc_ends(swing)
        guess = guess_for(base, Trajectory.of_swing(swing), ends)
        started = time.perf_counter()
        solution = first_problem.solve(guess)
        elapsed = time.perf_counter() - started
        solver_time += elapsed
        records.append(
            StartRecord(
                name, solution.status, solution.objective if solution.success else None, solution.iterations, elapsed
            )
        )
        if solution.success and (best is None or solution.objective < best.objective):
            best = solution
    if best is None:
        statuses = ", ".join(f"{r.name}: {r.status}" for r in records)
        raise NoStartConverged(f"IPOPT converged from none of the starts ({statuses})")
    return base, best, records, solver_time


def solve_optimal_swing(
    problem: OptimalSwingProblem,
    starts: dict[str, SwingResult],
    *,
    free_intervals: int = 48,
    mesh_tolerance: float = 1e-5,
    max_refinements: int = 5,
    progress: ProgressCallback | None = None,
) -> OptimalSolve:
    """Solve from every start on the default structure, then fix the best one's switching structure and refine.

    ``progress`` hears of every start, mesh and IPOPT iteration (:mod:`golfswing.analysis.optimal_progress`).
    Raises :class:`~golfswing.errors.OptimizationError` when no start converges.
    """
    reporter = _Reporter(progress)
    base, best, records, solver_time = first_solves(problem, starts, free_intervals, reporter)
    notes: list[str] = []
    # smooth arcs converge fast (Radau, order 2d - 1): the structured problem starts from half the first mesh
    structure, ends = read_structure(problem, best, max(8, free_intervals // 2))
    trajectory = Trajectory.of_solution(best)
    guess = guess_for(structure, trajectory, ends)
    meshes: list[MeshRecord] = []
    current = structure
    solution = None
    structured = True
    previous: float | None = None
    level = 0
    while True:
        total = sum(arc.intervals for arc in current)
        reporter.stage(
            "mesh",
            f"{'structured' if structured else 'unstructured'} problem, mesh {len(meshes) + 1} ({total} intervals)",
            len(meshes) / (max_refinements + 1),
        )
        started = time.perf_counter()
        attempt = co.solve(problem.transcribed(current), guess, problem.solver_options(on_iteration=reporter.hook))
        elapsed = time.perf_counter() - started
        solver_time += elapsed
        if not attempt.success:
            if solution is None and structured:
                # the structure read off the first mesh does not solve: refine the unstructured problem instead
                notes.append(
                    f"the switching structure {describe_structure(structure)} did not solve ({attempt.status})"
                )
                structured, current, previous = False, base, None
                guess = co.guess_from_solution(best)
                meshes.clear()
                continue
            raise OptimizationError(
                f"IPOPT did not converge on the refined mesh of {total} intervals ({attempt.status})"
            )
        empty = [k for k, ph in enumerate(attempt.phases) if k > 0 and ph.duration < 1e-7] if structured else []
        if empty and len(empty) < len(current) - 1:
            # an arc the optimizer shrank to nothing is no part of the structure: drop it and start the meshes again
            notes.append(f"arcs {', '.join(current[k].label for k in empty)} shrank to nothing and were dropped")
            keep = [k for k in range(len(current)) if k not in empty]
            ends = [attempt.phases[k].t1 for k in keep]
            current = tuple(current[k] for k in keep)
            guess = guess_for(current, Trajectory.of_solution(attempt), ends)
            solution, previous = None, None
            meshes.clear()
            continue
        change = None if previous is None else abs(attempt.objective - previous) / max(abs(attempt.objective), 1e-12)
        meshes.append(MeshRecord(total, attempt.objective, change, attempt.status, elapsed))
        solution = attempt
        guess = co.guess_from_solution(solution)
        if change is not None and change < mesh_tolerance:
            break
        if level >= max_refinements:
            raise OptimizationError(
                f"the objective did not settle to {mesh_tolerance:g} relative in {max_refinements} mesh refinements "
                f"(last change {change:.2e})"
            )
        level += 1
        previous = attempt.objective
        current = refined(current, 2.0)
    return OptimalSolve(
        problem, solution, tuple(current), best, tuple(records), tuple(meshes), solver_time, structured, tuple(notes)
    )


# -- verification on the ordinary path -------------------------------------------------------------------------------

#: The re-simulated head speed must agree with the optimizer's to this relative difference.
VERIFY_TOLERANCE = 1e-4


def _profile(phases: Sequence[co.PhaseSolution], column: int, origin: float, source: str) -> TorqueProfile:
    """A control over consecutive phases as a torque of time since ``origin``, equal constant neighbours joined."""
    from golfswing.actuation.schedule import PiecewiseTorque

    times: list[float] = []
    start: list[float] = []
    end: list[float] = []
    for phase in phases:
        ends = phase.controls if phase.controls_end is None else phase.controls_end
        for i in range(len(phase.controls)):
            a, b = phase.node_times[i] - origin, phase.node_times[i + 1] - origin
            if b <= a:
                continue  # an arc shrunk to nothing
            u0, u1 = float(phase.controls[i, column]), float(ends[i, column])
            if start and u0 == u1 == start[-1] == end[-1]:
                times[-1] = b  # the same constant: one interval (a bang arc becomes one)
                continue
            if not times:
                times.append(a)
            start.append(u0)
            end.append(u1)
            times.append(b)
    linear = any(a != b for a, b in zip(start, end))
    return PiecewiseTorque(tuple(times), tuple(start), tuple(end) if linear else None, source=source)


@dataclass(frozen=True)
class Schedule:
    """The optimal torque history as the ordinary path runs it."""

    release_time_s: float
    release_deg: float
    wrist: Any  # ScheduledWrist
    shoulder: TorqueProfile


def schedule_of(problem: OptimalSwingProblem, solution: co.OCPSolution) -> Schedule:
    """The wrist action (lock to the release angle, then the torque of time since release) and shoulder profile."""
    from golfswing.actuation.schedule import ScheduledWrist

    locked = [p for p in solution.phases if ":locked" in p.name]
    free = [p for p in solution.phases if ":locked" not in p.name]
    release_t = locked[-1].t1
    release_deg = math.degrees(float(locked[-1].node_states[-1, ARM]))
    wrist = ScheduledWrist(
        release_deg,
        _profile(free, 0, release_t, "optimal wrist torque"),
        problem.wrist_torque_max_Nm * (1.0 + HOLDING_SLACK),
    )
    if problem.shoulder_is_control:
        shoulder: TorqueProfile = _profile(solution.phases, 1, 0.0, "optimal shoulder torque")
    else:
        shoulder = problem.shoulder
    return Schedule(release_t, release_deg, wrist, shoulder)


@dataclass(frozen=True)
class Verification:
    """The optimum re-simulated by :func:`golfswing.simulate` and the constraints checked on that swing."""

    swing: SwingResult
    optimizer_head_speed_m_s: float
    relative_difference: float
    violations: dict[str, float]
    tolerance: float = VERIFY_TOLERANCE

    @property
    def agrees(self) -> bool:
        return abs(self.relative_difference) <= self.tolerance

    def require_agreement(self, what: str = "") -> None:
        """Raise :class:`~golfswing.errors.OptimizationError` (prefixed by ``what``) unless the head speeds agree."""
        if not self.agrees:
            raise OptimizationError(
                f"{what}re-simulation disagrees with the optimizer: v_h {self.swing.head_speed:.6f} m/s on the "
                f"ordinary path against {self.optimizer_head_speed_m_s:.6f} m/s (relative "
                f"{self.relative_difference:.1e}, tolerance {self.tolerance:g}); not reported as an optimum"
            )

    def to_dict(self) -> dict[str, Any]:
        imp = self.swing.impact
        return {
            "resimulated_head_speed_m_s": imp.head_speed_m_s,
            "optimizer_head_speed_m_s": self.optimizer_head_speed_m_s,
            "relative_difference": self.relative_difference,
            "tolerance": self.tolerance,
            "agrees": self.agrees,
            "resimulated_impact_time_s": imp.time_s,
            "resimulated_ball_position_m": imp.ball_position_m,
            "criterion_residual": imp.criterion_residual,
            "path": "golfswing.simulate (phase machine, DOP853, events on the dense solution)",
            "constraint_violations": self.violations,
        }


def verify(problem: OptimalSwingProblem, solution: co.OCPSolution, schedule: Schedule) -> Verification:
    """Run the schedule through the ordinary path and measure how far its swing leaves each bound."""
    from golfswing.api import simulate
    from golfswing.errors import SwingError

    try:
        swing = simulate(problem.params, wrist=schedule.wrist, shoulder=schedule.shoulder, criterion=problem.criterion)
    except SwingError as exc:
        raise OptimizationError(
            f"the optimal torque history does not re-simulate on the ordinary path: {exc}"
        ) from None
    n = problem.model.n_dof
    x_final = solution.phases[-1].node_states[-1]
    v_opt = float(problem.model.head_velocity(x_final[:n], x_final[n : 2 * n])[0])
    history = swing.sample(2e-4)
    locked = history["wrist_locked"] > 0.5
    T = problem.wrist_torque_max_Nm
    G2 = history["wrist_torque_Nm"]
    violations = {
        "holding_torque_below_minus_T_Nm": float(max(0.0, -T - G2[locked].min())) if locked.any() else 0.0,
        "wrist_torque_beyond_T_Nm": float(max(0.0, np.abs(G2[~locked]).max() - T)) if (~locked).any() else 0.0,
        "wrist_past_stopper_rad": float(max(0.0, problem.stopper_angle_rad - history["wrist_angle_rad"][~locked].min()))
        if (~locked).any()
        else 0.0,
    }
    if problem.shoulder_is_control:
        G1 = history["shoulder_torque_Nm"]
        violations["shoulder_torque_beyond_max_Nm"] = float(max(0.0, np.abs(G1).max() - problem.shoulder_torque_max_Nm))
        if problem.shoulder_power_max_W is not None:
            power = G1 * history["arm_rate_rad_s"]
            violations["shoulder_power_beyond_max_W"] = float(max(0.0, power.max() - problem.shoulder_power_max_W))
    if problem.ball_position_m is not None:
        violations["ball_position_m"] = abs(swing.ball_position - problem.ball_position_m)
    if problem.target_head_speed_m_s is not None:
        violations["head_speed_below_target_m_s"] = float(max(0.0, problem.target_head_speed_m_s - swing.head_speed))
    return Verification(swing, v_opt, swing.head_speed / v_opt - 1.0, violations)
