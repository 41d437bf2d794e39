"""The best swing of the flexible-shaft model (Chapter 3): the rigid problem's phases on the flexible equations.

The problem is :class:`~golfswing.analysis.optimal.OptimalSwingProblem`'s
(the lock with its holding torque >= -T, then |G2| <= T, free release and
impact times, the same starts as :func:`~golfswing.analysis.optimal.solve_optimal_swing`)
on the generated CasADi equations of the flexible model
(``golfswing.models.generated.flexible_m<m>_casadi``), whose head velocity
counts the shaft tip's velocity (eq 3-36), as the flexible ``simulate`` path does.
Six things differ, each because the shaft vibrates:

- **the mesh is refined where it needs it, the structure left free**
  (:func:`solve_flexible_swing`): the optimum pumps the shaft with -T pulses
  of a few ms between +T arcs; fixed as arcs read off the first mesh they
  shrank to nothing and the structured problem stopped solving, so the torque
  stays a control and the intervals with a large collocation defect or a
  torque off its bounds are halved, mesh after mesh;

- **a first mesh that resolves the stiffest mode** (:func:`first_free_intervals`): 8 free intervals per
  period of the highest shaft mode; a coarser one let the optimizer pump an aliased second mode;

- **the first maximum, with a margin**: the ordinary path's impact by the
  maximum criterion is the *first* maximum of v_h after the release (eq 3-35),
  and a vibrating shaft gives v_h many; every free arc therefore keeps
  d v_h/dt >= ``rising_margin_m_s2`` (fading to 0 over the last twelfth of the
  last arc, where impact is d v_h/dt = 0) at its first node, its collocation
  points and ``check_points`` between them, else the optimum rides the
  constraint and d v_h/dt dips below zero between the points (measured: the
  re-simulated impact 72 ms early); :func:`optimize_flexible_swing` solves
  again with a larger margin when the re-simulated impact still comes early
  (the vertical criterion likewise keeps the club short of vertical); where v_h still falls after every
  release the lock allows (robot-club at T = 1 N m), no start converges that way, and the problem is solved
  again with v_h falling on a first free arc and rising on the next (``falling_first``): the turn between
  them is a minimum, so the impact is still the first maximum;
- **continuous torque on free-control arcs**: there the wrist torque is
  piecewise linear and continuous (``control_order=1``), so that d v_h/dt has
  no jumps between the collocation points where the first-maximum constraint
  is checked (measured: with piecewise-constant torque the re-simulated
  impact came 90 ms early, on a dip between two points);
- **a bound on the modal amplitudes**, |q_1| <= ``modal_bound_m`` (default
  15 % of the shaft's length) and each further mode's bound storing the same
  strain energy (:attr:`FlexibleSwingProblem.modal_bounds`): without it the
  first solves ended on under-resolved meshes with the tip 0.2 m off the
  shaft's line; all of them shrunk to where the second-order model's mass
  matrix keeps a tenth of its weakest inertia (:attr:`FlexibleSwingProblem.validity_scale`);
  an optimum on a bound is refused, never reported;
- **the stopper** holds only where the parameters have one (``wrist.stopper``):
  the ``driver`` preset's human wrist may re-cock after the release.

The Chapter 2 grid searches are rigid-only; the baseline here is the same grid
(whole degrees of arm angle, NW, PW, AW, PAW at the same T) run on the
flexible model (:func:`flexible_grid_baseline`), on the compiled flexible
kernel (:mod:`golfswing.simulation.fast_flexible`) where it applies, each
action's best re-run on the ordinary path.
"""

from __future__ import annotations

import dataclasses
import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import cached_property
from typing import TYPE_CHECKING, Any

import numpy as np

from golfswing.analysis import optimal as op
from golfswing.analysis.optimal_result import GridBaseline, OptimalSwingResult
from golfswing.errors import OptimizationError, ParameterError, SwingError
from golfswing.models.base import WRIST
from golfswing.models.flexible import VALID_INERTIA_SHARE
from golfswing.simulation import collocation as co

if TYPE_CHECKING:
    from golfswing.actuation.profiles import TorqueProfile
    from golfswing.models.flexible import FlexibleSwingModel
    from golfswing.params.flexible import FlexibleParams
    from golfswing.simulation.result import SwingResult

#: The default bound on each modal amplitude, as a share of the shaft's length.
MODAL_BOUND_SHARE = 0.15
#: The modal bounds keep the mass matrix's weakest inertia at the model's valid share of the straight club's or
#: more (:attr:`FlexibleSwingProblem.validity_scale`).  It leaves robot-club's bounds as they were (1 and 2 modes)
#: and the driver's 1-mode optimum inside (|q_1| = 0.080 m, where the share is 0.47; its bound 0.105 m instead of
#: 0.1275 m).
INERTIA_SHARE_MIN = VALID_INERTIA_SHARE
#: An optimum within this share of the modal bound rests on it: refused.
MODAL_BOUND_ACTIVE = 1e-3
#: First-solve mesh of the free phase (intervals), at least.  Coarse on purpose: the refinement adds intervals where
#: the defect or the torque asks (:func:`refined_fractions`), and the first mesh is expanded to SX (fast).
FREE_INTERVALS = 24
#: ... and at least this many free intervals per period of the stiffest shaft mode over the NW swing's free phase
#: (:func:`first_free_intervals`).  A first mesh that does not resolve a mode lets the optimizer pump an aliased
#: one: measured on the driver with 2 modes (4.3 and 56.4 Hz; 32 first intervals, 2 per period of mode 2), the
#: 64-interval mesh climbed past 49 m/s before IPOPT gave up, against 44.84 with 1 mode.  8 per period (84 free
#: intervals on the driver, 2.2 ms each; 101 on robot-club) resolve it; 96 settled robot-club's 2-mode problem at
#: T = 1 N m, where 24 had not settled with 1 mode.
INTERVALS_PER_PERIOD = 8
#: d v_h/dt >= this on the free arcs but at the very end (m/s^2): the optimum keeps off a plateau of v_h.
RISING_MARGIN = 20.0
#: On the last free arc the margin fades linearly to 0 over this last share of it.  It was 2 intervals of the first
#: mesh, which made the problem depend on the mesh: on the driver (T = 15 N m) a fade of 1/48 (96 first intervals)
#: gave 44.7843 m/s, 1/12 (24) 44.84 m/s: a wider fade leaves the last ms before impact freer, where the optimum
#: ends with a -T pulse.  1/12 of the driver's free phase is about 10 ms.
RISING_FADE_SHARE = 1.0 / 12.0
#: Where inside each free interval the path constraints hold besides the collocation points: halfway between
#: the Radau points of degree 3 (0, 0.155, 0.645, 1).
CHECK_POINTS = (0.0776, 0.4, 0.8225)
#: Up to this many free intervals the NLP of a refined mesh is expanded to SX (CasADi's ``expand``): measured on
#: the driver at 32 intervals, the first solve took 1.4 s of CPU instead of 9.2 s; at 128 the expansion itself took
#: minutes at a load of 11, so large refined problems stay MX, with each interval's derivatives taken once in SX
#: (``structured_derivatives``).  Measured on the driver with 2 modes and the full kinetic energy (160 intervals),
#: an IPOPT iteration then takes 0.29 s instead of 3.2 s with CasADi's own MX derivatives (expanded: 0.44 s, after
#: about 190 s of expansion).  Expanded and MX problems are the same NLP, but IPOPT's path through it differs in
#: rounding: on the driver's 1-mode first mesh of 32 intervals it ends at another local optimum, 44.5628 m/s
#: expanded and 44.5197 in MX (refined once: 44.7857 and 44.7362), so small meshes stay expanded as before.
EXPAND_UP_TO_INTERVALS = 48
#: The first mesh is expanded up to this many free intervals: measured on the driver with 2 modes (96 free, 128 in
#: all, load 2), the expansion took about 30 s and an IPOPT iteration 0.17 s instead of 0.86 s in MX, and the
#: first solve needs hundreds of them.
EXPAND_FIRST_UP_TO_INTERVALS = 128
#: The re-simulated impact counts as early (an earlier maximum of v_h) this much before the optimizer's (s).
EARLY_IMPACT_S = 1e-4
#: Solves with a growing rising margin before an early re-simulated impact is given up on, and the growth.
MARGIN_ROUNDS = 3
MARGIN_GROWTH = 4.0
#: The mesh refinement halves each interval whose collocation defect (:func:`~golfswing.simulation.collocation.
#: collocation_defects`, at the check points) exceeds this share of the state's scale.  Measured on the driver's
#: first mesh (96 free intervals): about 1e-6 while locked, 2e-5..2e-3 on the free phase, the largest near impact.
DEFECT_SPLIT = 1e-3
#: Refinements before a mesh that has not settled is given up on.  Measured on the driver (1 mode, T = 15 N m):
#: settled to 1e-5 at the 7th (32 -> 316 intervals, the change falling 5e-3 .. 3e-6).
MAX_REFINEMENTS = 8
#: IPOPT's start on a refined mesh, from the last mesh's solution: a small barrier and the point left at its bounds
#: (the bang intervals sit on them).  Measured on the driver (143 free intervals): 36 iterations instead of 55.
WARM_START = {
    "mu_init": 1e-6,
    "bound_push": 1e-9,
    "bound_frac": 1e-9,
    "warm_start_init_point": "yes",
    "warm_start_bound_push": 1e-9,
    "warm_start_bound_frac": 1e-9,
    "warm_start_mult_bound_push": 1e-9,
}
#: A warm start that needs more iterations than this is given up for a cold one (measured: 36-57 on the driver with
#: 1 mode).  It was 300: on the driver's 2 modes with the full kinetic energy the warm start on the 160-interval
#: mesh was still climbing there (45.1983 m/s) and converged after about 450 iterations to 45.2223 m/s, from
#: which the meshes settle at 45.2361; the cold start from the last mesh had fallen on 45.1511 and the one from
#: the stalled point on 45.1611 (45.1847 and 45.1887 at the end).  At 0.3 s an iteration the wait costs at most
#: about 5 min.
WARM_MAX_ITERATIONS = 1000


@dataclass(frozen=True)
class FlexibleSwingProblem(op.OptimalSwingProblem):
    """The optimal-swing problem on the flexible model (head speed under a wrist-torque bound).

    ``modal_bound_m`` bounds the first modal amplitude |q_1| (m) before the shrinking to the model's validity
    (:attr:`validity_scale`, the same for a bound given); None: 15 % of the shaft's length.
    ``falling_first``: by the maximum criterion, v_h falls on the first free arc and rises on the next ones
    (:meth:`first_structure`); else it rises from the release on.
    """

    modal_bound_m: float | None = None
    rising_margin_m_s2: float = RISING_MARGIN
    check_points: tuple[float, ...] = CHECK_POINTS
    expand: bool = False
    falling_first: bool = False

    def first_structure(self, free_intervals: int) -> tuple[op.Arc, ...]:
        """The first mesh's arcs: locked, then free (the default structure); with ``falling_first`` the free
        phase is two arcs, v_h falling on the first quarter of its intervals and rising on the rest."""
        locked, free = op.default_structure(max(8, free_intervals // 3), free_intervals)
        if not self.falling_first:
            return (locked, free)
        falling = max(4, free_intervals // 4)
        return (locked, op.Arc("free", intervals=falling), op.Arc("free", intervals=free_intervals - falling))

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.objective != "head-speed":
            raise ParameterError(f"objective {self.objective}: the flexible model solves only head-speed")
        if self.ball_position_m is not None:
            raise ParameterError("ball_position_m: not solved for the flexible model (only the free impact)")
        if self.shoulder_is_control:
            raise ParameterError("shoulder_torque_max_Nm: not solved for the flexible model (the preset's profile)")
        B = self.modal_bound_m
        if B is not None and not (math.isfinite(B) and B > 0):
            raise ParameterError(f"modal_bound_m: must be a positive length in m, got {B!r}")

    @property
    def modal_bound(self) -> float:
        """|q_1| <= this (m): the first mode's bound."""
        if self.modal_bound_m is not None:
            return float(self.modal_bound_m)
        return MODAL_BOUND_SHARE * float(self.params.shaft.length_m)  # type: ignore[attr-defined]

    @cached_property
    def modal_bounds(self) -> tuple[float, ...]:
        """|q_i| <= these (m): mode i's bound stores the strain energy mode 1 stores at :attr:`modal_bound`,
        B sqrt(k_1 / k_i) with k_i mode i's stiffness (the strain energy is diagonal in the modes), all scaled by
        :attr:`validity_scale`.  One bound for all would let the stiff mode 2 (driver: 56 Hz, k_2 = 21 k_1) move
        the tip at omega_2 B, 60 m/s."""
        return tuple(self.validity_scale * bound for bound in self._energy_bounds)

    @cached_property
    def _energy_bounds(self) -> tuple[float, ...]:
        n = self.model.n_dof
        stiffness = []
        for i in range(2, n):
            unit = np.zeros(n)
            unit[i] = 1.0
            stiffness.append(2.0 * self.model.elastic_energy(unit))
        return tuple(self.modal_bound * math.sqrt(stiffness[0] / k) for k in stiffness)

    @cached_property
    def validity_scale(self) -> float:
        """The share of the equal-energy bounds the shaft may use: the largest (to 0.5 %) whose every corner keeps
        the mass matrix's weakest inertia at ``INERTIA_SHARE_MIN`` of the straight club's or more
        (:meth:`~golfswing.models.flexible.FlexibleSwingModel.valid_deflection_scale`); 1 where the whole box does.

        The kinetic energy is truncated at second order, and past this the optimum moves into a model that is
        no longer one.  Measured on the driver with 2 modes and the bound at 15 % of the shaft: the optimum
        reached |q_1| = 0.070 m, where that inertia was 3 % of the straight club's and the free wrist's fastest
        mode ran at 465 Hz instead of 105 Hz; the mesh did not resolve it, and the re-simulated impact came
        85 ms early.  Driver: 0.385 with 2 modes, 0.82 with 1; robot-club: 1."""
        return self.model.valid_deflection_scale(np.array(self._energy_bounds), INERTIA_SHARE_MIN)

    @property
    def stopper_angle_rad(self) -> float:
        """The initial wrist angle where the parameters have a stopper, else -inf (no bound)."""
        if self.model.stopper_angle is None:
            return -math.inf
        return float(self.model.initial_state()[0][WRIST])

    def solver_options(self, on_iteration: Callable[[int, float], None] | None = None) -> co.SolverOptions:
        """The rigid problem's settings without IPOPT's early stop at its "acceptable" level.

        Measured: the structured driver problem (12 bang arcs) stopped there on its first mesh, which counts as
        no answer; run on, IPOPT reaches its tolerance.  A mesh that is not expanded gets the interval-by-interval
        derivatives (:class:`~golfswing.simulation.collocation.SolverOptions`, ``EXPAND_UP_TO_INTERVALS``).
        """
        options = op._ipopt(on_iteration=on_iteration)
        return dataclasses.replace(
            options, extra={**options.extra, "acceptable_iter": 0}, expand=self.expand, structured_derivatives=True
        )

    @cached_property
    def symbolic(self) -> op.SymbolicSwing:
        return op.SymbolicSwing(self)

    def transcribed(self, structure: Sequence[op.Arc], degree: int = 3) -> co.Problem:
        """The rigid problem's transcription with the shaft's constraints added (module docstring)."""
        problem = op.transcribe(self, structure, degree)
        sym, n = self.symbolic, self.model.n_dof
        bounds = self.modal_bounds
        phases = []
        first_free = next(k for k, arc in enumerate(structure) if arc.wrist == "free")
        for k, (phase, arc) in enumerate(zip(problem.phases, structure)):
            lower = list(phase.state_lower) if phase.state_lower is not None else [-math.inf] * (2 * n)
            upper = list(phase.state_upper) if phase.state_upper is not None else [math.inf] * (2 * n)
            for i, B in enumerate(bounds, start=2):
                lower[i], upper[i] = max(lower[i], -B), min(upper[i], B)
            path = list(phase.path)
            order = phase.control_order
            if arc.wrist == "free":
                path = [c for c in path if c.name != "head_speed_rising"]
                if self.criterion == "maximum" and self.falling_first and k == first_free:
                    path.append(self._falling())
                elif self.criterion == "maximum":
                    after_fall = self.falling_first and k == first_free + 1
                    path.append(self._rising(last=k == len(structure) - 1, after_fall=after_fall))
                if self.criterion == "vertical":
                    path.append(
                        co.PathConstraint(
                            "club_before_vertical", lambda x, u, t: sym.club_angle(x), -math.inf, 1.5 * math.pi
                        )
                    )
                if arc.level is None:
                    order = 1
            checks = self.check_points if arc.wrist == "free" else ()
            phases.append(
                dataclasses.replace(
                    phase, state_lower=lower, state_upper=upper, path=path, control_order=order, check_points=checks
                )
            )
        return dataclasses.replace(problem, phases=phases)

    @property
    def lock_ends_after_natural_release(self) -> bool:
        """Stance-center's bound on the release, and also by the vertical criterion and with v_h falling first.

        Measured on the driver with 2 modes: without it the first mesh solved with the lock ended at 91 deg and
        +T from there (falling first, 50.5 m/s), and at 123 deg by the vertical criterion (77.6 m/s), releases the
        ordinary path refuses.  Not on the rising problem, where no measured optimum ended its lock early: there
        the bound, inactive, still changed IPOPT's path to another local optimum (driver, 1 mode, first mesh:
        44.5197 instead of 44.5628 m/s)."""
        return self.criterion in ("stance-center", "vertical") or (self.falling_first and self.criterion == "maximum")

    def _rising(self, last: bool, after_fall: bool = False) -> co.PathConstraint:
        """d v_h/dt >= the margin on a free arc; on the last one the margin fades out over its last
        ``RISING_FADE_SHARE`` (impact is d v_h/dt = 0 at its end), a share of the arc, not of its mesh, so that
        refining does not change the problem; after a falling arc it fades in over its first share (v_h turns
        from falling to rising there)."""
        margin = self.rising_margin_m_s2
        fade = RISING_FADE_SHARE

        def lower_at(s: float) -> float:
            share = min(1.0, max(0.0, (1.0 - s) / fade)) if last else 1.0
            if after_fall:
                share = min(share, max(0.0, s / fade))
            return margin * share

        return co.PathConstraint(
            "head_speed_rising", self.symbolic.head_acceleration_x, 0.0, math.inf, lower_at=lower_at if margin else None
        )

    def _falling(self) -> co.PathConstraint:
        """-d v_h/dt >= the margin on the falling arc, faded in from the release and out towards its end over
        ``RISING_FADE_SHARE`` of it: v_h falls there without an earlier maximum (its turn to rising is a
        minimum, no impact)."""
        margin = self.rising_margin_m_s2
        fade = RISING_FADE_SHARE

        def lower_at(s: float) -> float:
            return margin * min(1.0, max(0.0, s / fade), max(0.0, (1.0 - s) / fade))

        sym = self.symbolic
        return co.PathConstraint(
            "head_speed_falling",
            lambda x, u, t: -sym.head_acceleration_x(x, u, t),
            0.0,
            math.inf,
            lower_at=lower_at if margin else None,
        )


# -- the grid baseline on the flexible model -------------------------------------------------------------------


def _swing_runner(model: FlexibleSwingModel, shoulder: TorqueProfile, criterion: str) -> Any:
    """wrist -> head speed (m/s) of the swing: the compiled flexible kernel where it applies, else the ordinary path."""
    from golfswing.actuation.wrist import NaturalRelease
    from golfswing.analysis.criteria import get_criterion
    from golfswing.simulation.fast_flexible import FlexibleKernel, kernel_supports
    from golfswing.simulation.swing import simulate_swing

    if kernel_supports(model, NaturalRelease(), shoulder):
        kernel = FlexibleKernel(model, shoulder, get_criterion(criterion))
        return lambda wrist: float(kernel.swing(wrist).head_speed)
    return lambda wrist: float(simulate_swing(model, wrist, shoulder, criterion).head_speed)


def flexible_grid_baseline(
    model: FlexibleSwingModel, shoulder: TorqueProfile, torque: float, criterion: str
) -> GridBaseline:
    """The best NW, PW, AW and PAW swing of the flexible model at wrist torque T, angles in whole degrees.

    The grid of Chapter 2 (eqs 2-10..2-14): PW releases from the first whole degree past the natural release
    until the lock would need more than T; AW onsets from there to the NW swing's impact angle; PAW every
    PW release with every onset from it on.  Each action's best is re-run on the ordinary path, whose head
    speed is the one reported.
    """
    from golfswing.actuation.wrist import ActiveWrist, NaturalRelease, PassiveActiveWrist, PassiveWrist, WristTorque
    from golfswing.errors import TorqueLimitExceeded
    from golfswing.simulation.swing import simulate_swing

    nw = simulate_swing(model, NaturalRelease(), shoulder, criterion)
    if nw.release is None:
        raise OptimizationError("the flexible NW swing has no natural release: no grid baseline")
    run = _swing_runner(model, shoulder, criterion)
    first = math.floor(nw.release.arm_angle_deg) + 1
    last = math.ceil(nw.impact.arm_angle_deg)
    candidates: dict[str, list[tuple[float, Any, dict[str, float | None]]]] = {"PW": [], "AW": [], "PAW": []}

    def attempt(action: str, wrist: Any, row: dict[str, float | None]) -> bool:
        try:
            candidates[action].append((run(wrist), wrist, row))
        except TorqueLimitExceeded:
            return False
        except SwingError:
            pass
        return True

    releases = []
    for r in range(first, last):
        if not attempt("PW", PassiveWrist(float(r), torque), {"release_deg": float(r)}):
            break
        releases.append(r)
    for o in range(first, last):
        attempt("AW", ActiveWrist(WristTorque(torque), float(o)), {"onset_deg": float(o)})
    for r in releases:
        for o in range(r, last):
            wrist = PassiveActiveWrist(float(r), WristTorque(torque), float(o))
            attempt("PAW", wrist, {"release_deg": float(r), "onset_deg": float(o)})
    speeds = {"NW": float(nw.head_speed)}
    rows: dict[str, dict[str, float | None]] = {
        "NW": {"head_speed_m_s": float(nw.head_speed), "ball_position_m": float(nw.ball_position)}
    }
    swings: dict[str, SwingResult] = {"NW": nw}
    for action, found in candidates.items():
        if not found:
            continue
        _, wrist, row = max(found, key=lambda c: c[0])
        swing = simulate_swing(model, wrist, shoulder, criterion)
        speeds[action] = float(swing.head_speed)
        rows[action] = {**row, "head_speed_m_s": float(swing.head_speed), "ball_position_m": float(swing.ball_position)}
        swings[action] = swing
    best = max(speeds, key=lambda a: speeds[a])
    modes = getattr(model, "n_modes", None)  # the same grid serves a rigid model's criteria the sweeps lack
    note = (
        f"Chapter 2 grid (whole degrees) on the {model.name} model"
        + ("" if modes is None else f", {modes} mode(s)")
        + f"; {sum(len(c) for c in candidates.values())} swings"
    )
    baseline = GridBaseline(speeds, rows, best, swings[best], note=note)
    object.__setattr__(baseline, "_swings", swings)
    return baseline


# -- the solve --------------------------------------------------------------------------------------------------


def first_free_intervals(model: FlexibleSwingModel, nw: SwingResult) -> int:
    """Free intervals of the first mesh: ``FREE_INTERVALS``, or ``INTERVALS_PER_PERIOD`` per period of the
    stiffest mode over the NW swing's free phase (release to impact) when that is more."""
    free_s = nw.impact.time_s - (nw.release.time_s if nw.release is not None else 0.0)
    highest_hz = max(model.frequencies_hz, default=0.0)
    return max(FREE_INTERVALS, math.ceil(INTERVALS_PER_PERIOD * highest_hz * free_s))


def with_modes(params: FlexibleParams, n_modes: int | None) -> FlexibleParams:
    """The parameters with ``n_modes`` shaft modes (None: as they are)."""
    if n_modes is None or n_modes == params.shaft.n_modes:
        return params
    shaft = dataclasses.replace(params.shaft, n_modes=n_modes, modal_damping_N_s_m=params.shaft.damping(n_modes))
    return dataclasses.replace(params, shaft=shaft)


def modal_peaks(solution: co.OCPSolution, n_dof: int) -> np.ndarray:
    """Each mode's largest |q_i| over the solution's nodes and collocation points (m)."""
    peaks = [np.abs(p.point_states[:, :, 2:n_dof]).max(axis=(0, 1), initial=0.0) for p in solution.phases]
    peaks += [np.abs(p.node_states[:, 2:n_dof]).max(axis=0, initial=0.0) for p in solution.phases]
    return np.max(peaks, axis=0)


def bound_reached(problem: FlexibleSwingProblem, solution: co.OCPSolution) -> tuple[int, float, float] | None:
    """The first mode whose amplitude rests on its bound (within ``MODAL_BOUND_ACTIVE``), as (mode from 1, bound,
    peak) in m; None when every mode stays inside."""
    peaks = modal_peaks(solution, problem.model.n_dof)
    for mode, (peak, bound) in enumerate(zip(peaks, problem.modal_bounds), start=1):
        if peak >= (1.0 - MODAL_BOUND_ACTIVE) * bound:
            return mode, float(bound), float(peak)
    return None


class RestsOnModalBound(OptimizationError):
    """The optimum rests on the same mode's bound on two meshes in a row, or on the last one; ``solve`` holds
    the last mesh's solve."""

    def __init__(
        self, problem: FlexibleSwingProblem, reached: tuple[int, float, float], solve: op.OptimalSolve
    ) -> None:
        mode, bound, peak = reached
        where = (
            f", where the model keeps {INERTIA_SHARE_MIN:.0%} of its weakest inertia"
            if problem.validity_scale < 1.0
            else ""
        )
        if where and not problem.model.params.shaft.full_kinetic_energy:
            where += " at second order ([shaft] full_kinetic_energy = true keeps it whole)"
        super().__init__(
            f"the optimum rests on the modal bound |q_{mode}| <= {bound:g} m{where} (reached {peak:.4g} m on "
            f"{solve.meshes[-1].intervals} intervals), an artefact of the bound"
        )
        self.solve = solve


class MeshNotSettled(OptimizationError):
    """The objective still changed by more than the tolerance on the last mesh allowed; ``solve`` holds that mesh."""

    def __init__(self, message: str, solve: op.OptimalSolve) -> None:
        super().__init__(message)
        self.solve = solve


def on_mesh(problem: co.Problem, fractions: Sequence[np.ndarray]) -> co.Problem:
    """The transcribed problem with each phase's intervals given as fractions of its duration."""
    phases = [
        dataclasses.replace(p, mesh=tuple(float(v) for v in f), intervals=len(f))
        for p, f in zip(problem.phases, fractions)
    ]
    return dataclasses.replace(problem, phases=phases)


def refined_fractions(
    problem: FlexibleSwingProblem, solution: co.OCPSolution, fractions: Sequence[np.ndarray]
) -> tuple[list[np.ndarray], str]:
    """The next mesh: each interval halved where its collocation defect exceeds ``DEFECT_SPLIT`` or, on a free
    phase, where the wrist torque is not at one bound throughout (a switch, or a torque shaped by the rising
    margin); every interval halved when none is singled out.  Returns the fractions and what was halved."""
    T = problem.wrist_torque_max_Nm
    flagged = []
    counts = {"defect": 0, "torque": 0}
    for phase in solution.phases:
        locked = ":locked" in phase.name
        rough = co.collocation_defects(phase, problem.symbolic.dynamics(locked), problem.check_points) > DEFECT_SPLIT
        split = rough.copy()
        if not locked:
            ends = phase.controls if phase.controls_end is None else phase.controls_end
            level_start, level_end = phase.controls[:, 0] / T, ends[:, 0] / T
            at_bound = (np.abs(level_start - level_end) < op.BANG_TOLERANCE) & (
                np.abs(level_start) > 1 - op.BANG_TOLERANCE
            )
            split |= ~at_bound
            counts["torque"] += int((~at_bound & ~rough).sum())
        counts["defect"] += int(rough.sum())
        flagged.append(split)
    if not any(split.any() for split in flagged):
        flagged = [np.ones(len(f), dtype=bool) for f in fractions]
        what = "every interval halved (none singled out)"
    else:
        what = (
            f"{counts['defect']} interval(s) with a defect > {DEFECT_SPLIT:g} and {counts['torque']} where the torque "
            "is off its bounds halved"
        )
    return [np.repeat(f / (1 + split), 1 + split) for f, split in zip(fractions, flagged)], what


def solve_flexible_swing(
    problem: FlexibleSwingProblem,
    starts: dict[str, SwingResult],
    *,
    free_intervals: int = FREE_INTERVALS,
    mesh_tolerance: float = 1e-5,
    max_refinements: int = MAX_REFINEMENTS,
    progress: Any = None,
) -> op.OptimalSolve:
    """The first mesh from every start (:func:`~golfswing.analysis.optimal.first_solves`), then the best one's
    mesh refined where it needs it (:func:`refined_fractions`), each mesh started from the last one's solution,
    until the objective changes by less than ``mesh_tolerance`` relative.

    The switching structure is not fixed here (unlike the rigid problem): the wrist torque stays a continuous
    piecewise-linear control on the refined mesh.  The driver's optimum pumps the shaft with short -T pulses
    between +T arcs, arcs too short for a structure read off the first mesh: fixed as arcs, they shrank to nothing
    and the structured problem stopped solving.  Raises :class:`MeshNotSettled` (with the last mesh's solve) when
    the objective has not settled after ``max_refinements`` refinements, and :class:`RestsOnModalBound` when two
    meshes in a row, or the last one, rest on the same mode's bound (:func:`bound_reached`).
    """
    reporter = op._Reporter(progress)
    arc_ends = falling_arc_ends if problem.falling_first else None
    base, best, records, solver_time = op.first_solves(
        problem, starts, free_intervals, reporter, problem.first_structure(free_intervals), arc_ends
    )
    transcribed = problem.transcribed(base)
    fractions = [phase.fractions() for phase in transcribed.phases]
    first_time = next(r.time_s for r in records if r.objective == best.objective)
    meshes = [op.MeshRecord(sum(len(f) for f in fractions), best.objective, None, best.status, first_time)]
    notes = [f"first mesh {meshes[0].intervals} intervals: {-best.objective:.7f} m/s"]
    solution = best
    options = problem.solver_options(on_iteration=reporter.hook)
    warm = dataclasses.replace(options, extra={**options.extra, **WARM_START}, max_iter=WARM_MAX_ITERATIONS)
    settled = False
    on_bound = bound_reached(problem, best)
    for level in range(1, max_refinements + 1):
        fractions, what = refined_fractions(problem, solution, fractions)
        total = sum(len(f) for f in fractions)
        reporter.stage("mesh", f"refined mesh {level} ({total} intervals)", level / (max_refinements + 1))
        started = time.perf_counter()
        free = sum(len(f) for p, f in zip(transcribed.phases, fractions) if ":locked" not in p.name)
        expand = problem.expand and free <= EXPAND_UP_TO_INTERVALS
        refined = on_mesh(transcribed, fractions)
        attempt = co.solve(refined, co.guess_from_solution(solution), dataclasses.replace(warm, expand=expand))
        if not attempt.success:
            # the small barrier can stall (measured at T = 25 N m: 3000 iterations on 56 intervals): start cold
            notes.append(f"mesh {level}: the warm start ended {attempt.status}; solved again from IPOPT's own start")
            stalled, cold = attempt, dataclasses.replace(options, expand=expand)
            attempt = co.solve(refined, co.guess_from_solution(solution), cold)
            if stalled.status == "Maximum_Iterations_Exceeded":
                attempt = _better_from_where_it_stalled(refined, stalled, attempt, cold, level, notes)
        elapsed = time.perf_counter() - started
        solver_time += elapsed
        if not attempt.success:
            raise OptimizationError(
                f"IPOPT did not converge on the refined mesh of {total} intervals ({attempt.status})"
            )
        change = abs(attempt.objective - solution.objective) / max(abs(attempt.objective), 1e-12)
        meshes.append(op.MeshRecord(total, attempt.objective, change, attempt.status, elapsed))
        notes.append(f"mesh {level}, {what}: {total} intervals, {-attempt.objective:.7f} m/s (change {change:.1e})")
        solution = attempt
        was_on_bound, on_bound = on_bound, bound_reached(problem, solution)
        if change < mesh_tolerance:
            settled = True
            break
        if on_bound is not None and was_on_bound is not None and on_bound[0] == was_on_bound[0]:
            # two meshes in a row on the same mode's bound: measured on the driver's 2 modes, it was still there
            # on the settled 5th refinement, 24 min later
            break
    solve = op.OptimalSolve(
        problem, solution, base, best, tuple(records), tuple(meshes), solver_time, False, tuple(notes)
    )
    if on_bound is not None:
        raise RestsOnModalBound(problem, on_bound, solve)
    if not settled:
        raise MeshNotSettled(
            f"the objective did not settle to {mesh_tolerance:g} relative in {max_refinements} mesh refinements "
            f"(meshes {', '.join(f'{m.intervals}: {-m.objective:.6f}' for m in meshes)} m/s)",
            solve,
        )
    return solve


def _better_from_where_it_stalled(
    refined: co.Problem,
    stalled: co.OCPSolution,
    attempt: co.OCPSolution,
    cold: co.SolverOptions,
    level: int,
    notes: list[str],
) -> co.OCPSolution:
    """A cold start from where the warm start ran out of iterations too; the better of the two that converged.

    The problem has local optima close together: measured on the driver with 2 modes and the full kinetic
    energy (T = 15 N m), the warm start on the first refined mesh (160 intervals) was still climbing at its 300th
    iteration (45.198 m/s), and the cold start from the last mesh's solution ended at 45.1511 or 45.2223 m/s
    depending on that solution's last digits (first mesh expanded or MX); the meshes then settled to 45.1847 and
    45.2361.  From the stalled point: 45.1611, and 45.1887 at the end.
    """
    onward = co.solve(refined, co.guess_from_solution(stalled), cold)
    if onward.success and (not attempt.success or onward.objective < attempt.objective):
        notes.append(
            f"mesh {level}: from where the warm start stopped, {-onward.objective:.7f} m/s, better than from the "
            f"last mesh ({-attempt.objective:.7f} m/s)"
            if attempt.success
            else f"mesh {level}: solved from where the warm start stopped ({-onward.objective:.7f} m/s)"
        )
        return onward
    return attempt


def optimize_flexible_swing(
    params: FlexibleParams,
    *,
    wrist_torque_max_Nm: float = 15.0,
    criterion: str = "maximum",
    shoulder: TorqueProfile | None = None,
    mesh_tolerance: float = 1e-5,
    baseline: bool = True,
    n_modes: int | None = None,
    free_intervals: int | None = None,
    modal_bound_m: float | None = None,
    rising_margin_m_s2: float = RISING_MARGIN,
    check_points: tuple[float, ...] = CHECK_POINTS,
    max_refinements: int = MAX_REFINEMENTS,
    progress: Any = None,
) -> OptimalSwingResult:
    """Solve, refine and verify the optimal flexible swing (the steps of :func:`golfswing.analysis.optimize`).

    The mesh is refined where it needs it (:func:`solve_flexible_swing`) at most ``max_refinements`` times.
    Raises :class:`~golfswing.errors.OptimizationError` when no start converges, the mesh does not settle (the
    message gives the last mesh's re-simulated head speed), the optimum rests on the modal bound, or the
    re-simulation disagrees.
    """
    from golfswing.actuation.profiles import parse_torque_spec
    from golfswing.actuation.wrist import NaturalRelease
    from golfswing.models.flexible import FlexibleSwingModel
    from golfswing.simulation.swing import simulate_swing

    started = time.perf_counter()
    params = with_modes(params, n_modes)
    model = FlexibleSwingModel(params)
    if shoulder is None:
        shoulder = parse_torque_spec(params.setup.shoulder_torque)
    if baseline:
        grid: GridBaseline | None = flexible_grid_baseline(model, shoulder, wrist_torque_max_Nm, criterion)
        # NW and the best grid swing: each first solve of the flexible problem costs tens of seconds
        swings = grid._swings  # type: ignore[union-attr]
        starts = {"NW": swings["NW"], f"{grid.best_action} grid optimum": swings[grid.best_action]}
    else:
        grid = None
        try:
            starts = {"NW": simulate_swing(model, NaturalRelease(), shoulder, criterion)}
        except SwingError as exc:
            raise OptimizationError(f"no start: the flexible NW swing does not reach impact ({exc})") from None
    if free_intervals is None:
        free_intervals = first_free_intervals(model, starts["NW"])
    problem = FlexibleSwingProblem(
        params=params,
        model=model,
        shoulder=shoulder,
        wrist_torque_max_Nm=wrist_torque_max_Nm,
        criterion=criterion,
        modal_bound_m=modal_bound_m,
        rising_margin_m_s2=rising_margin_m_s2,
        check_points=check_points,
        expand=free_intervals <= EXPAND_FIRST_UP_TO_INTERVALS,
    )
    rounds: list[str] = []
    attempts: list[str] = []  # a solve again with v_h falling first, in words
    for round_number in range(1, MARGIN_ROUNDS + 1):
        try:
            problem, starts, solve = _solve_rising_or_falling(
                problem,
                starts,
                attempts,
                free_intervals=free_intervals,
                mesh_tolerance=mesh_tolerance,
                max_refinements=max_refinements,
                progress=progress,
            )
        except (MeshNotSettled, RestsOnModalBound) as exc:
            raise OptimizationError(f"{exc}; {_best_verified(exc.solve.problem, exc.solve)}") from None  # type: ignore[arg-type]
        schedule = op.schedule_of(problem, solve.solution)
        verification = op.verify(problem, solve.solution, schedule)
        early = verification.swing.impact.time_s < solve.solution.final_time - EARLY_IMPACT_S
        rounds.append(
            f"round {round_number}: rising margin {problem.rising_margin_m_s2:g} m/s^2, optimizer "
            f"{verification.optimizer_head_speed_m_s:.6f} m/s, re-simulated {verification.swing.head_speed:.6f} m/s"
            + (
                f" (impact {1e3 * (solve.solution.final_time - verification.swing.impact.time_s):.1f} ms early)"
                if early
                else ""
            )
        )
        if verification.agrees or not early or criterion != "maximum":
            break
        # the re-simulated swing met an earlier maximum of v_h: keep d v_h/dt further from zero and solve again
        problem = dataclasses.replace(problem, rising_margin_m_s2=MARGIN_GROWTH * max(problem.rising_margin_m_s2, 1.0))
    solve = dataclasses.replace(solve, notes=(*solve.notes, *attempts, *rounds))
    verification.require_agreement(f"{len(rounds)} round(s) of the rising margin: " if len(rounds) > 1 else "")
    return OptimalSwingResult(problem, solve, schedule, verification, grid, time.perf_counter() - started)


def _solve_rising_or_falling(
    problem: FlexibleSwingProblem, starts: dict[str, SwingResult], notes: list[str], **options: Any
) -> tuple[FlexibleSwingProblem, dict[str, SwingResult], op.OptimalSolve]:
    """:func:`solve_flexible_swing` with v_h rising from the release on; when no start converges and some
    start's v_h falls after its release (maximum criterion), again from those starts with v_h falling on a first
    free arc (``falling_first``), said in ``notes``.  Returns the problem and starts solved, and the solve."""
    try:
        return problem, starts, solve_flexible_swing(problem, starts, **options)
    except op.NoStartConverged as exc:
        falling = {name: swing for name, swing in starts.items() if lowest_after_release(swing) is not None}
        if problem.falling_first or problem.criterion != "maximum" or not falling:
            raise OptimizationError(f"{exc}{_falling_at_release(problem, starts)}") from None
        notes.append(f"{exc}; solved again with v_h falling on a first free arc ({', '.join(falling)})")
        problem = dataclasses.replace(problem, falling_first=True)
        try:
            return problem, falling, solve_flexible_swing(problem, falling, **options)
        except op.NoStartConverged as again:
            raise OptimizationError(
                f"{exc}{_falling_at_release(problem, starts)}; with v_h falling first: {again}"
            ) from None


def _best_verified(problem: FlexibleSwingProblem, solve: op.OptimalSolve) -> str:
    """What the last mesh's solution is worth on the ordinary path (a clause for the message of a failed run)."""
    try:
        verification = op.verify(problem, solve.solution, op.schedule_of(problem, solve.solution))
    except OptimizationError as exc:
        return f"the last mesh's optimum does not re-simulate ({exc})"
    v = verification.swing.head_speed
    if verification.agrees:
        return (
            f"the best verified head speed, on the last mesh, is {v:.6f} m/s (re-simulated), not reported as an optimum"
        )
    return (
        f"the last mesh's optimum re-simulates to {v:.6f} m/s "
        f"(relative {verification.relative_difference:.1e}): unverified"
    )


def lowest_after_release(swing: SwingResult) -> float | None:
    """When v_h is lowest after the release (s), if it still falls for more than 1 ms after it; else None."""
    if swing.release is None:
        return None
    history = swing.sample(5e-4)
    after = history["time_s"] >= swing.release.time_s
    lowest = float(history["time_s"][after][int(np.argmin(history["head_vx_m_s"][after]))])
    return lowest if lowest > swing.release.time_s + 1e-3 else None


def falling_arc_ends(swing: SwingResult) -> list[float]:
    """A start's arc ends for the falling-first structure: the release, v_h's lowest point, the impact (s)."""
    assert swing.release is not None
    lowest = lowest_after_release(swing)
    release = swing.release.time_s
    return [release, lowest if lowest is not None else release + 1e-3, swing.impact.time_s]


def _falling_at_release(problem: FlexibleSwingProblem, starts: dict[str, SwingResult]) -> str:
    """Why a failed solve may be infeasible: the starts whose v_h still falls after their release (a clause)."""
    if problem.criterion != "maximum":
        return ""
    falling = []
    for name, swing in starts.items():
        lowest = lowest_after_release(swing)
        if lowest is not None:
            assert swing.release is not None
            falling.append(f"{name}: released at {swing.release.time_s:.3f} s, lowest v_h at {lowest:.3f} s")
    if not falling:
        return ""
    return (
        f"; possibly why: the free arcs keep d v_h/dt >= {problem.rising_margin_m_s2:g} m/s^2 from the release on, "
        f"but v_h still falls after the release ({'; '.join(falling)})"
    )
