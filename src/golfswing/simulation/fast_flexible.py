"""Any model with generated equations on the compiled engine: a flexible swing (Chapter 3) in well under a millisecond.

The equations are the generated numba functions of the model's family
(``golfswing.models.generated.<name>_eom``, the code the reference path's
model calls: the flexible shaft of 1..3 modes, the rigid double pendulum, a
new family), solved for the accelerations with the held coordinates held (the
generated ``solve``), bound to the engine by the generated entry points of
``golfswing.models.generated.<name>_kernel`` (:func:`kernel_binding`); the
integrator is :mod:`golfswing.simulation.engine` (scipy's DOP853 numerics,
events as roots on the dense output).  The phase machine's shoulder and wrist
torques reach the actuators through the model's drive (u = drive @ (tau_s, tau_w)).

What happens during the swing is the phase plan's
(:mod:`golfswing.actuation.plan`): :class:`KernelMachine` is the one phase
machine (:class:`~golfswing.simulation.phases.PhaseMachine`, the reference
path's too) with this kernel as its backend.  Each stretch is one compiled
run that stops at the first of its watched events (arm and wrist angles,
times, the holding torque of the locked wrist, the stopper, the impact
criterion: eq 3-35 maximum of v_h, vertical shaft, or the head at X = 0);
the machine restarts it with the new held mask and wrist torque, as the
reference path restarts solve_ivp.  Time breakpoints of the torques end a
step exactly but do not restart the integrator.  The state is the reference
path's, [q, q', W_shoulder, W_wrist, E_dissipated].

Shoulder torques: constant, ramp, trapezoid and tables; the wrist torque a
step or a ramp (:class:`~golfswing.actuation.wrist.WristTorque`) or a
constant, ramp, trapezoid or held table.  Plans that hold other coordinates
than the wrist, arms that start by falling back, and models without a
committed kernel module (more than three shaft modes, the normalized model)
are for the reference path (:class:`KernelUnsupported`; :func:`kernel_supports`
says which wrist actions the studies may send).

:func:`run_compiled` is ``golfswing.simulate(..., backend="compiled")``:
the same :class:`~golfswing.simulation.result.SwingResult` as the reference
path, its histories from the engine's dense output on the reference path's
output grid (every 0.5 ms from each segment's start, and its end).
"""

from __future__ import annotations

import itertools
import math
import types
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from golfswing.actuation.plan import PhasePlan, PhaseSpec, Trigger, compile_plan
from golfswing.actuation.profiles import Constant, PiecewiseLinear, Ramp, TableEnded, TorqueProfile, Trapezoid
from golfswing.actuation.wrist import ActiveWrist, NaturalRelease, PassiveActiveWrist, PassiveWrist, WristTorque
from golfswing.analysis.criteria import Criterion, get_criterion
from golfswing.errors import ParameterError, SwingError, TorqueTooWeak
from golfswing.models.base import ARM, WRIST, SwingModel
from golfswing.models.generated import load_kernel
from golfswing.simulation.engine import EventTable, Outcome, Role, Start, check_outcome
from golfswing.simulation.flexible_binding import (
    CRITERION_KIND,
    EV_ARM,
    EV_ARM_RATE,
    EV_HOLD,
    EV_TIME,
    EV_WRIST,
    pack_args,
)
from golfswing.simulation.integrate import Segment, Tolerances
from golfswing.simulation.phases import TWO_PI, Channel, Held, PhaseMachine, TorqueLaw
from golfswing.simulation.result import Impact, Phase, SwingResult, impact_summary

if TYPE_CHECKING:
    from golfswing.analysis.energy import EnergySummary

MAX_MODES = 3  # the flexible models of committed generated modules
MAX_STEPS = 400_000  # trial steps per phase
MAX_PHASES = 1000  # guards against a chattering stopper
_ACTIONS = (NaturalRelease, PassiveWrist, ActiveWrist, PassiveActiveWrist)  # the wrist actions the kernel takes


# -- torque schedules ------------------------------------------------------------------------
def shoulder_schedule(profile: TorqueProfile) -> tuple[NDArray[np.float64], NDArray[np.float64], float]:
    """(times s, torques N m, last time the profile is defined s) of a shoulder profile the kernel takes."""
    if isinstance(profile, Constant):
        return np.array([0.0]), np.array([profile.torque_Nm]), math.inf
    if isinstance(profile, Ramp):
        return np.array([0.0, profile.rise_s]), np.array([0.0, profile.peak_Nm]), math.inf
    if isinstance(profile, Trapezoid):
        top = profile.rise_s + profile.hold_s
        times = [0.0, profile.rise_s, *([top] if profile.hold_s > 0 else []), profile.end_s]
        values = [0.0, profile.peak_Nm, *([profile.peak_Nm] if profile.hold_s > 0 else []), 0.0]
        return np.array(times), np.array(values), math.inf
    if isinstance(profile, PiecewiseLinear) and (profile.hold or profile.times_s[0] <= 0.0):
        end = math.inf if profile.hold else float(profile.times_s[-1])
        return np.array(profile.times_s, dtype=float), np.array(profile.torques_Nm, dtype=float), end
    raise ParameterError(f"the compiled kernel takes no shoulder torque {profile.describe()}")


def wrist_schedule(torque: WristTorque, on_s: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """(times s, torques N m) of a wrist torque switched on at ``on_s`` (a step or a ramp to its peak)."""
    rise = torque.rise_time_s
    if rise is None:
        return np.array([on_s]), np.array([torque.peak_Nm])
    return np.array([on_s, on_s + rise]), np.array([0.0, torque.peak_Nm])


def kernel_supports(model: object, wrist: object, shoulder: TorqueProfile) -> bool:
    """Whether :class:`FlexibleKernel` runs this swing (else use the reference path)."""
    try:
        kernel_parameters(model, kernel_binding(model))
    except KernelUnsupported:
        return False
    return kernel_supports_action(wrist, shoulder)


def kernel_supports_action(wrist: object, shoulder: TorqueProfile) -> bool:
    """Whether the kernel runs this wrist action and shoulder torque (the model aside)."""
    if not isinstance(wrist, _ACTIONS):
        return False
    try:
        shoulder_schedule(shoulder)
    except ParameterError:
        return False
    return True


class KernelUnsupported(NotImplementedError):
    """A swing the compiled kernel does not run (the reference path does): not an error of the swing."""


def kernel_binding(model: object) -> types.ModuleType:
    """The generated entry points (``rhs``, ``event``, ``run``) binding the engine to the model's equations.

    Raises
    ------
    KernelUnsupported
        For a model whose equations have no committed kernel module.
    """
    equations = getattr(model, "equations", None) if isinstance(model, SwingModel) else None
    name = getattr(equations, "NAME", None)
    if name is None:
        raise KernelUnsupported(f"the compiled engine runs models with generated equations, not {model!r}")
    try:
        return load_kernel(name)
    except ModuleNotFoundError:
        raise KernelUnsupported(
            f"the compiled engine has no binding of the {name} equations (no committed kernel module; "
            f"flexible models of 1..{MAX_MODES} modes have one)"
        ) from None


def kernel_parameters(model: SwingModel, binding: types.ModuleType) -> NDArray[np.float64]:
    """The parameter vector the binding's entry points read: the model's, and the drive where it is needed.

    The compiled right-hand side books a held wrist's holding power to the wrist's work, so the
    wrist must be driven by the wrist torque alone (as the reference path books it).
    """
    drive, gains = model.drive, model.actuation @ model.drive
    if not binding.DRIVEN:
        if not np.array_equal(drive, np.eye(2)):
            raise KernelUnsupported("the kernel drives the arm by the shoulder torque, the wrist by the wrist torque")
        return model.p
    if gains[WRIST, 0] != 0.0 or gains[WRIST, 1] == 0.0:
        raise KernelUnsupported("the kernel needs the wrist driven by the wrist torque and not by the shoulder torque")
    return np.ascontiguousarray(np.concatenate([model.p, drive.ravel()]))


# -- the swing's results ---------------------------------------------------------------------
@dataclass(frozen=True)
class KernelEvent:
    """A switch of the swing: its name (as :class:`~golfswing.simulation.result.SwingEvent`), time (s) and state."""

    name: str
    time_s: float
    state: NDArray[np.float64]


@dataclass(frozen=True)
class KernelSwing:
    """One swing to impact on the compiled kernel: the impact, the energy balance and the switches.

    ``model`` and ``impact_state`` are what :func:`golfswing.simulation.shot.simulate_shot` reads, so
    a kernel swing can be carried into the ball's flight.
    """

    model: SwingModel
    criterion: Criterion
    initial_state: NDArray[np.float64]
    impact_state: NDArray[np.float64]
    impact: Impact
    energy: EnergySummary
    events: tuple[KernelEvent, ...]

    @property
    def head_speed(self) -> float:
        """Horizontal head speed v_h at impact (m/s, eq 3-34)."""
        return self.impact.head_speed_m_s

    @property
    def ball_position(self) -> float:
        """Head X at impact (m, eq 3-36)."""
        return self.impact.ball_position_m

    def event(self, name: str) -> KernelEvent | None:
        return next((e for e in self.events if e.name == name), None)

    def to_dict(self) -> dict[str, object]:
        """The ``impact``, ``energy`` and model blocks (``shaft``, ``bodies``) of ``golfswing simulate --json``."""
        return {"impact": self.impact.to_dict(), "energy": self.energy.to_dict(), **self.extras}

    @property
    def extras(self) -> dict[str, dict[str, object]]:
        """The model's blocks (``shaft``, ``bodies``), as :attr:`SwingResult.extras`."""
        return self.model.impact_extras(self.impact_state, self.initial_state)


@dataclass(eq=False)
class StretchRun:
    """One stretch of the kernel run again, on first use, with the output grid's times as recorded events.

    The rerun takes the same steps to the same end (recording does not change
    the stepping), so a swing whose histories nobody reads costs nothing more.
    """

    kernel: FlexibleKernel
    t0: float
    y0: NDArray[np.float64]
    t1: float
    run: tuple[Any, ...]  # (held mask, wrist schedule, watched events) of the stretch
    grid: NDArray[np.float64]  # the recorded times, ascending, inside (t0, t1)
    samples: tuple[NDArray[np.float64], NDArray[np.float64]] | None = None

    def states(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """(times, states) of the grid, from the engine's dense output (each time located to 1e-14 s)."""
        if self.samples is None:
            held, schedule, watches = self.run
            _, t1, _, _, samples = self.kernel.phase(self.t0, self.y0, held, schedule, watches, record=self.grid)
            if t1 != self.t1 or samples is None:  # never: the same run to the same end
                raise SwingError(f"the kernel's stretch from t = {self.t0:.4f} s did not repeat itself")
            self.samples = samples
        return self.samples


@dataclass(eq=False)
class GridDense:
    """A segment's states (t0..t1 within one stretch) on the output grid; a quintic spline between its points."""

    stretch: StretchRun
    t0: float
    y0: NDArray[np.float64]
    t1: float
    y1: NDArray[np.float64]
    spline: Any = None

    def __call__(self, t: float | NDArray[np.float64]) -> NDArray[np.float64]:
        if self.spline is None:
            from scipy.interpolate import make_interp_spline

            times, states = self.stretch.states()
            inside = (times > self.t0) & (times < self.t1)
            times = np.concatenate([[self.t0], times[inside], [self.t1]])
            states = np.vstack([self.y0, states[inside], self.y1])
            self.spline = make_interp_spline(times, states, k=min(5, len(times) - 1))
        return np.asarray(self.spline(t)).T


@dataclass(frozen=True, eq=False)
class CompiledLaw:
    """A wrist torque law of time (N m) with its compiled form: (times s, torques N m) interpolated linearly."""

    law: Callable[[float], float]
    times: NDArray[np.float64]
    values: NDArray[np.float64]

    def __call__(self, t: float) -> float:
        return self.law(t)


# -- the compiled binding -----------------------------------------------------------------------
@dataclass
class FlexibleKernel:
    """The compiled engine bound to one model, shoulder torque, criterion and tolerance.

    Any model whose family has a generated kernel module (:func:`kernel_binding`: the flexible
    model of 1..3 modes, the rigid double pendulum, every family added with its Lagrangian).
    """

    model: SwingModel
    shoulder: TorqueProfile
    criterion: Criterion
    rtol: float = 1e-10
    atol: float = 1e-10
    t_max: float = 3.0
    max_steps: int = MAX_STEPS

    def __post_init__(self) -> None:
        binding = kernel_binding(self.model)
        self.p = kernel_parameters(self.model, binding)
        self.criterion = get_criterion(self.criterion)
        self.n = self.model.n_dof
        self.run = binding.run
        st, sv, defined = shoulder_schedule(self.shoulder)
        self.shoulder_times, self.shoulder_values = st, sv
        self.t_end = min(self.t_max, defined)
        self.breakpoints = np.array(sorted(set(self.shoulder.breakpoints)), dtype=float)
        self.held_free = (False,) * self.n
        self.held_wrist = tuple(bool(h) for h in self.model.held_mask([WRIST]))
        self.arm_limit = math.inf
        self._free_args: dict[tuple[bool, ...], tuple] = {}  # the args of stretches without a wrist torque

    # -- one phase ---------------------------------------------------------------------------
    def _args(self, held: tuple[bool, ...], wrist: tuple[NDArray, NDArray] | None) -> tuple:
        if wrist is not None:
            return pack_args(self.p, held, (self.shoulder_times, self.shoulder_values), wrist)
        if held not in self._free_args:  # the engine only reads args
            self._free_args[held] = pack_args(self.p, held, (self.shoulder_times, self.shoulder_values), None)
        return self._free_args[held]

    def torques(self, t: float, wrist: tuple[NDArray, NDArray] | None) -> tuple[float, float]:
        """Shoulder torque and the wrist schedule's torque at t (N m), as the compiled schedules give them."""
        tau_w = 0.0 if wrist is None else float(np.interp(t, *wrist))
        return float(np.interp(t, self.shoulder_times, self.shoulder_values)), tau_w

    def holding_torque(self, t: float, y: NDArray[np.float64], wrist: tuple[NDArray, NDArray] | None = None) -> float:
        """The torque the locked wrist or stopper supplies beyond the wrist schedule's (N m).

        Off the compiled path (a few calls per swing): the model's own compiled equations.
        """
        n = self.n
        tau_s, tau_w = self.torques(t, wrist)
        return float(self.model.accelerations(y[:n], y[n : 2 * n], tau_s, 0.0, True)[1]) - tau_w

    def phase(
        self,
        t0: float,
        y0: NDArray[np.float64],
        held: tuple[bool, ...],
        wrist: tuple[NDArray, NDArray] | None,
        switches: list[tuple[str, int, int, float]],
        h0: float = 0.0,
        record: NDArray[np.float64] | None = None,
    ) -> tuple[str | None, float, NDArray[np.float64], float, tuple[NDArray, NDArray] | None]:
        """Integrate from (t0, y0) until the first of ``switches`` (name, kind, direction, level) or the end.

        Every phase also stops where the arm stalls or passes a full turn.  The
        states at the times ``record`` (ascending, s) on the way are kept.
        Returns (name of the switch or None at the time limit, time, state,
        last step size, (recorded times, states) or None).
        """
        table = EventTable()
        names = []
        for name, kind, direction, level in [
            *switches,
            ("arm_stalled", EV_ARM_RATE, -1, 0.0),
            ("arm_limit", EV_ARM, +1, self.arm_limit),
        ]:
            table.add(kind, direction, Role.STOP, level, Start.CROSS)
            names.append(name)
        events, levels = table.arrays()
        grid = None
        if record is not None:  # one ladder of recorded times
            times = np.asarray(record, dtype=float)
            grid = slice(len(levels), len(levels) + len(times))
            row = [EV_TIME, +1, int(Role.RECORD), int(Start.CROSS), grid.start, grid.stop]
            events, levels = np.vstack([events, np.array([row], dtype=np.int64)]), np.concatenate([levels, times])
        cross_t, cross_h = np.empty(len(levels)), np.empty(len(levels))
        cross_y = np.empty((len(levels), len(y0)))
        breaks = self.breakpoints if wrist is None or len(wrist[0]) < 2 else np.append(self.breakpoints, wrist[0])
        status, t_end, last_h, stop = self.run(
            self._args(held, wrist), float(t0), y0, float(h0), self.t_end, breaks,
            events, levels, cross_t, cross_y, cross_h, (self.rtol, self.atol), self.max_steps,
        )  # fmt: skip
        outcome = check_outcome(status, f"the compiled kernel's swing at t = {t0:.4f} s")
        samples = None
        if grid is not None:
            times = cross_t[grid]
            kept = np.isfinite(times) & (times < t_end)
            samples = (times[kept], cross_y[grid][kept])
        if outcome is Outcome.STOPPED:
            return names[stop], float(t_end), cross_y[stop].copy(), float(last_h), samples
        if outcome is Outcome.TIME_UP and self.t_end < self.t_max and t_end >= self.t_end:
            profile = self.shoulder
            raise TableEnded(
                f"{getattr(profile, 'source', 'table')}: the torque table ends at {self.t_end:g} s but the swing "
                "needs more time before impact; extend the table, or hold its end values (--hold-table-ends, hold=True)"
            )
        return None, float(t_end), np.full(len(y0), np.nan), float(last_h), samples

    # -- the swing ---------------------------------------------------------------------------
    def machine(self, wrist: object = NaturalRelease(), history: bool = False) -> KernelMachine:
        """The phase machine that runs ``wrist`` (a wrist action or a plan) on this kernel."""
        if type(wrist) in _ACTIONS:  # their plans have no shoulder schedule: one (cached) compile
            plan = compile_plan(wrist, self.shoulder)
        else:
            plan = compile_plan(wrist)
            if plan.schedule("shoulder") is None:
                plan = compile_plan(wrist, self.shoulder)
        if plan.schedule("shoulder").torque != self.shoulder:  # type: ignore[union-attr]
            raise KernelUnsupported("the plan's shoulder torque is not the one this kernel is bound to")
        return KernelMachine(self.model, plan, self.criterion, self.t_max, kernel=self, history=history)

    def swing(self, wrist: object = NaturalRelease()) -> KernelSwing:
        """One swing with ``wrist`` (a wrist action or a phase plan) to impact.

        Raises the reference path's SwingError subclasses; KernelUnsupported for
        a plan the kernel cannot run.
        """
        machine = self.machine(wrist)
        y0, t, y = machine.execute()
        n, model = self.n, self.model
        tau_s, tau_w = self.torques(t, _compiled_schedule(machine.impact_wrist_torque))
        qdd, _ = model.accelerations(y[:n], y[n : 2 * n], tau_s, tau_w, WRIST in machine.impact_held)
        impact, energy = impact_summary(model, self.criterion, y0, t, y, qdd)
        return KernelSwing(model, self.criterion, y0, y, impact, energy, tuple(machine.kernel_events))


def _compiled_schedule(law: object) -> tuple[NDArray, NDArray] | None:
    return (law.times, law.values) if isinstance(law, CompiledLaw) else None


@dataclass
class KernelMachine(PhaseMachine):
    """The phase machine (:class:`~golfswing.simulation.phases.PhaseMachine`) with the compiled kernel as backend.

    Each stretch is one run of the engine that stops at the first of its
    watched events (angle, time and holding-torque triggers, the stopper,
    the impact criterion); the machine restarts it with the new held mask
    and wrist torque.  With ``history`` it also keeps every stretch as a
    :class:`~golfswing.simulation.result.Phase` for a SwingResult, its states
    on the reference path's output grid computed when first asked for (:class:`GridDense`).
    """

    kernel: FlexibleKernel | None = None
    history: bool = False
    kernel_events: list[KernelEvent] = field(default_factory=list)
    segments: list[Phase] = field(default_factory=list)
    runs: int = 0

    def __post_init__(self) -> None:
        super().__post_init__()
        for phase in self.plan.phases:
            if not self.held_sets[phase.name] <= {WRIST}:
                raise KernelUnsupported(f"phase {phase.name!r}: the kernel holds the wrist only")

    @property
    def fast(self) -> FlexibleKernel:
        assert self.kernel is not None
        return self.kernel

    def record(self, name: str, t: float, y: NDArray[np.float64]) -> None:
        super().record(name, t, y)
        self.kernel_events.append(KernelEvent(name, float(t), y.copy()))

    def start(self) -> NDArray[np.float64]:
        y0 = super().start()
        self.fast.arm_limit = self.q0_arm + TWO_PI
        n = self.n
        if y0[n + ARM] < 0.0 or (y0[n + ARM] <= 0.0 and self.start_acceleration < 0.0):
            raise KernelUnsupported("the arm starts by falling back: the reference path follows that")
        return y0

    def initial_acceleration(self, q0: NDArray, qd0: NDArray) -> float:
        self.start_acceleration = float(
            self.model.accelerations(q0, qd0, self.fast.torques(0.0, None)[0], 0.0, True)[0][ARM]
        )
        return self.start_acceleration

    # -- the events of a stretch -------------------------------------------
    def trigger_watch(self, name: str, trigger: Trigger, held: Held) -> tuple[str, int, int, float]:
        if trigger.kind == "time":
            return name, EV_TIME, trigger.direction, trigger.value
        i = self.index[trigger.coordinate]
        if trigger.kind == "angle" and i in (ARM, WRIST):
            return name, EV_ARM if i == ARM else EV_WRIST, trigger.direction, math.radians(trigger.value)
        if trigger.kind == "holding_torque" and i == WRIST and WRIST in held:
            return name, EV_HOLD, trigger.direction, trigger.value
        raise KernelUnsupported(f"the kernel watches no {trigger.describe()}")

    def impact_watch(self, held: Held, wrist_torque: TorqueLaw) -> tuple[str, int, int, float]:
        return "impact", CRITERION_KIND[self.criterion.name], self.criterion.direction, 0.0

    def stopper_watch(self, angle_rad: float) -> tuple[str, int, int, float]:
        return "stopper", EV_WRIST, -1, angle_rad

    def stopper_release_watch(self, held: Held, wrist_torque: TorqueLaw) -> tuple[str, int, int, float]:
        return "stopper_release", EV_HOLD, -1, 0.0

    def wrist_law(self, channel: Channel | None, phase: PhaseSpec) -> TorqueLaw:
        law = super().wrist_law(channel, phase)
        if channel is None or not channel.acting(phase):
            return law
        schedule = channel.schedule
        torque = schedule.torque
        if isinstance(torque, WristTorque):
            times, values = wrist_schedule(torque, 0.0)
        else:
            try:
                times, values, defined = shoulder_schedule(torque)  # type: ignore[arg-type]
            except ParameterError:
                raise KernelUnsupported(f"the kernel takes no wrist torque {torque!r}") from None
            if defined < math.inf:
                raise KernelUnsupported("the kernel takes no wrist torque table that ends")
        if schedule.clock == "switch":
            times = times + channel.on_since
        return CompiledLaw(law, times, values)

    def holding_torque_at(self, held: Held, coordinate: int, t: float, y: NDArray[np.float64]) -> float:
        if held == {WRIST} and coordinate == WRIST:
            return self.fast.holding_torque(t, y)
        raise KernelUnsupported("the kernel holds the wrist only")

    def stopper_holds(self, held: Held, wrist_torque: TorqueLaw, t: float, y: NDArray[np.float64]) -> bool:
        return self.fast.holding_torque(t, y, _compiled_schedule(wrist_torque)) >= 0.0

    # -- integration of one stretch ----------------------------------------
    def advance(
        self, t: float, y: NDArray[np.float64], held: Held, wrist_torque: TorqueLaw, watches: list[Any]
    ) -> tuple[str | None, float, NDArray[np.float64]]:
        kernel = self.fast
        mask = kernel.held_wrist if WRIST in held else kernel.held_free
        schedule = _compiled_schedule(wrist_torque)
        if schedule is not None and any(w[1] == EV_HOLD and w[0] != "stopper_release" for w in watches):
            # the compiled holding torque counts the acting wrist torque as the stopper's release does
            raise KernelUnsupported("the kernel watches no holding torque while a wrist torque acts")
        self.runs += 1
        if self.runs > MAX_PHASES:
            raise SwingError(f"the swing needs more than {MAX_PHASES} phases by t = {t:.4f} s: giving up")
        t0, y0 = t, y
        # the reference path restarts at every torque breakpoint: the history keeps its segments and events
        later = [b for b in self.breakpoints if b > t0 + 1e-12]
        restarts = np.array(later) if self.history and later else None
        name, t, y, _, crossed = kernel.phase(t, y, mask, schedule, watches, record=restarts)
        if self.history and name is not None:  # (a run that timed out fails the swing)
            self.keep_history(t0, y0, t, y, name, crossed, held, wrist_torque, (mask, schedule, watches))
        if name == "arm_stalled":
            raise TorqueTooWeak(
                f"the arm stops at t = {t:.4f} s, arm angle {math.degrees(y[ARM]):.2f} deg, before impact"
            )
        return name, t, y

    def keep_history(
        self,
        t0: float,
        y0: NDArray[np.float64],
        t1: float,
        y1: NDArray[np.float64],
        name: str,
        restarts: tuple[NDArray, NDArray] | None,
        held: Held,
        wrist_torque: TorqueLaw,
        run: tuple[Any, ...],
    ) -> None:
        """The stretch as the reference path's segments (split at its torque breakpoints, each with its grid)."""
        times, states = restarts if restarts is not None else (np.empty(0), np.empty((0, len(y0))))
        bounds = [(t0, y0), *((float(tb), yb) for tb, yb in zip(times, states)), (t1, y1)]
        grid = np.concatenate([np.arange(ta, tb, SAMPLE_DT)[1:] for (ta, _), (tb, _) in itertools.pairwise(bounds)])
        stretch = StretchRun(self.fast, t0, y0, t1, run, grid)
        for k, ((ta, ya), (tb, yb)) in enumerate(itertools.pairwise(bounds)):
            last = k == len(bounds) - 2
            segment = Segment(ta, tb, ya, yb, GridDense(stretch, ta, ya, tb, yb), name if last else None, 0)
            self.segments.append(Phase(segment, WRIST in held, wrist_torque, tuple(sorted(held))))
            if not last:
                self.record("breakpoint", tb, yb)


#: The output grid of a compiled SwingResult's histories (s): :meth:`SwingResult.sample`'s default step.
SAMPLE_DT = 5e-4


def run_compiled(
    model: object,
    plan: PhasePlan,
    wrist: object,
    criterion: Criterion,
    tolerances: Tolerances,
    t_max: float,
) -> SwingResult:
    """A plan (with its shoulder schedule) on the compiled kernel, as a SwingResult (``simulate(backend="compiled")``).

    The histories are the engine's states on the reference path's output grid
    (every :data:`SAMPLE_DT` from the start of each of its segments, and the
    segment's end; the segments end at the switches and, as the reference
    path restarts there, at the torques' breakpoints, recorded as
    ``breakpoint`` events); :meth:`~golfswing.simulation.result.SwingResult.sample`
    at another step interpolates between them (a quintic spline).

    Raises
    ------
    ParameterError
        For a model, plan or tolerance the kernel does not run (use the reference path).
    """
    where = "backend 'compiled'"
    if tolerances.method != "DOP853" or tolerances.max_step != math.inf:
        raise ParameterError(f"{where}: the compiled engine integrates with DOP853 without a step limit")
    shoulder = plan.schedule("shoulder").torque  # type: ignore[union-attr]
    try:
        kernel = FlexibleKernel(model, shoulder, criterion, tolerances.rtol, tolerances.atol, t_max)  # type: ignore[arg-type]
    except (KernelUnsupported, ParameterError) as exc:  # a model or shoulder torque it does not take
        raise ParameterError(f"{where}: {exc} (the reference backend runs it)") from None
    try:
        machine = kernel.machine(plan, history=True)
        y0, t, y = machine.execute()
    except KernelUnsupported as exc:
        raise ParameterError(f"{where}: {exc} (the reference backend runs it)") from None
    phases, events = machine.segments, machine.events
    return SwingResult.build(model, wrist, kernel.shoulder, criterion, phases, events, y0, t, y)  # type: ignore[arg-type]


def simulate_kernel(
    model: SwingModel,
    wrist: object = NaturalRelease(),
    shoulder: TorqueProfile | None = None,
    criterion: str | Criterion | None = None,
    rtol: float = 1e-10,
    atol: float = 1e-10,
    t_max: float = 3.0,
) -> KernelSwing:
    """One swing on the compiled kernel (the set-up's shoulder torque and criterion by default)."""
    shoulder = _shoulder_profile(model.params.setup.shoulder_torque if shoulder is None else shoulder)
    if criterion is None:
        criterion = getattr(model.params.setup, "impact_criterion", "maximum")
    kernel = FlexibleKernel(model, shoulder, get_criterion(criterion), rtol, atol, t_max)
    return kernel.swing(wrist)


# Shoulder torques parsed from the set-up's spec (a number or "ramp:..."), by spec: parsing and checking one
# costs ~10 us, a twentieth of a swing's Python side.  Only the closed forms are kept (a table spec reads a file).
_SHOULDER_PROFILES: dict[object, TorqueProfile] = {}


def _shoulder_profile(value: object) -> TorqueProfile:
    from golfswing.actuation.profiles import as_torque_profile

    key = (type(value), value) if isinstance(value, (str, int, float)) else None
    if key is not None and key in _SHOULDER_PROFILES:
        return _SHOULDER_PROFILES[key]
    profile = as_torque_profile(value)
    if key is not None and type(profile) in (Constant, Ramp, Trapezoid):
        if len(_SHOULDER_PROFILES) >= 256:
            _SHOULDER_PROFILES.clear()
        _SHOULDER_PROFILES[key] = profile
    return profile
