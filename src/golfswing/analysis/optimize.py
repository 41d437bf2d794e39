"""``golfswing optimize``: the optimal swing solved, refined, re-simulated and set beside the Chapter 2 grid.

:func:`optimize_swing` is what :func:`golfswing.optimize` calls.  Steps:

1. the baseline: the Chapter 2 grid searches (rigid model) at the same T and
   criterion, the best swing of each action (NW, PW, AW, PAW);
2. the starts: NW and the best PW, AW and PAW grid swings (simulated), each a
   guess for the first solve (:func:`golfswing.analysis.optimal.solve_optimal_swing`);
3. the switching structure of the best start fixed, switch times as
   variables, the mesh refined until the objective changes < 1e-5 relative;
4. the torque history re-simulated through :func:`golfswing.simulate`; the
   answer counts only when the head speeds agree to 1e-4 relative.

Targets that cannot be met (a head speed above the best attainable, a ball
position out of reach) and solver failures raise
:class:`~golfswing.errors.OptimizationError` with a one-line message that says
what could not be met and, where known, the best attainable value.
"""

from __future__ import annotations

import math
import time
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

from golfswing.analysis.optimal import (
    OptimalSwingProblem,
    schedule_of,
    solve_optimal_swing,
    verify,
)
from golfswing.analysis.optimal_progress import ProgressCallback, report
from golfswing.analysis.optimal_result import GridBaseline, OptimalSwingResult
from golfswing.errors import GolfswingError, OptimizationError, ParameterError

if TYPE_CHECKING:
    from golfswing.actuation.profiles import TorqueProfile
    from golfswing.models.base import SwingModel
    from golfswing.params.base import ParameterSet
    from golfswing.simulation.result import SwingResult

ACTIONS = ("NW", "PW", "AW", "PAW")


def grid_baseline(params: ParameterSet, shoulder: TorqueProfile, torque: float, criterion: str) -> GridBaseline:
    """The best grid swing of each Chapter 2 action at wrist torque T (rigid model), each re-simulated.

    A criterion the Chapter 2 sweeps do not locate (stance-center) gets the same whole-degree grid run swing by
    swing on the compiled kernel (:func:`golfswing.analysis.optimal_flexible.flexible_grid_baseline`, which takes
    any model the kernel runs).
    """
    from golfswing.analysis.sweeps import CRITERION_NAMES, wrist_action_of
    from golfswing.api import simulate, sweep

    if criterion not in CRITERION_NAMES:
        from golfswing.analysis.optimal_flexible import flexible_grid_baseline
        from golfswing.models import build_model

        return flexible_grid_baseline(build_model(params), shoulder, torque, criterion)

    result = sweep(params, actions=ACTIONS, torques=[torque], shoulder=shoulder)
    speeds: dict[str, float] = {}
    rows: dict[str, dict[str, float | None]] = {}
    swings: dict[str, SwingResult] = {}
    for action in ACTIONS:
        try:
            row = result.optimum(action, criterion, None if action == "NW" else torque)
        except GolfswingError:
            continue
        speeds[action] = float(row["head_speed_m_s"])
        rows[action] = grid_row_summary(row)
        swings[action] = simulate(params, wrist=wrist_action_of(row), shoulder=shoulder, criterion=criterion)
    best = max(speeds, key=lambda a: speeds[a])
    baseline = GridBaseline(speeds, rows, best, swings[best], note="Chapter 2 grid searches (eqs 2-10..2-14)")
    object.__setattr__(baseline, "_swings", swings)
    object.__setattr__(baseline, "_sweep", result)  # the grid, for a carry baseline of the same T (optimal_carry)
    return baseline


def grid_row_summary(row: Any) -> dict[str, float | None]:
    """A grid row's wrist timing, head speed and ball position (None for the angles an action has not)."""
    return {
        key: (None if row[key] != row[key] else float(row[key]))
        for key in ("release_deg", "onset_deg", "termination_deg", "head_speed_m_s", "ball_position_m")
    }


def _starts(
    params: ParameterSet, model: SwingModel, shoulder: TorqueProfile, torque: float, criterion: str, baseline: Any
) -> dict[str, SwingResult]:
    """NW and the best PW, AW and PAW grid swings (rigid), or NW and an AW from 210 deg (other models)."""
    from golfswing.actuation.wrist import ActiveWrist, WristTorque
    from golfswing.api import simulate

    if baseline is not None:
        swings: dict[str, SwingResult] = baseline._swings
        return {("PAW grid optimum" if a == "PAW" else f"{a} grid optimum"): s for a, s in swings.items()}
    starts: dict[str, SwingResult] = {}
    for name, wrist in (("NW", None), ("AW from 210 deg", ActiveWrist(WristTorque(torque), 210.0))):
        try:
            starts[name] = (
                simulate(params, shoulder=shoulder, criterion=criterion)
                if wrist is None
                else simulate(params, wrist=wrist, shoulder=shoulder, criterion=criterion)
            )
        except GolfswingError:
            continue
    if not starts:
        raise OptimizationError("no start: neither the NW swing nor an AW swing reaches impact with these parameters")
    return starts


def optimize_swing(
    params: ParameterSet,
    *,
    wrist_torque_max_Nm: float = 15.0,
    criterion: str = "maximum",
    objective: str = "head-speed",
    target_head_speed_m_s: float | None = None,
    ball_position_m: float | None = None,
    shoulder: TorqueProfile | str | None = None,
    shoulder_torque_max_Nm: float | None = None,
    shoulder_power_max_W: float | None = None,
    mesh_tolerance: float = 1e-5,
    free_intervals: int | None = None,
    baseline: bool = True,
    progress: ProgressCallback | None = None,
    n_modes: int | None = None,
) -> OptimalSwingResult:
    """Solve, refine and verify the optimal swing (see the module docstring); flexible parameters go to
    :func:`golfswing.analysis.optimal_flexible.optimize_flexible_swing` (head speed under the wrist bound).

    ``progress`` hears of each stage and IPOPT iteration (:mod:`golfswing.analysis.optimal_progress`); an
    exception it raises stops the run and propagates.
    """
    from golfswing.actuation.profiles import parse_torque_spec
    from golfswing.models import build_model
    from golfswing.models.generated import load_casadi
    from golfswing.params.flexible import FlexibleParams
    from golfswing.params.normalized import NormalizedParams
    from golfswing.params.rigid import RigidParams

    started = time.perf_counter()
    if isinstance(params, NormalizedParams):
        raise ParameterError("optimize: the normalized model (Chapter 4) has no optimal-control problem; use a preset")
    if isinstance(params, FlexibleParams):
        from golfswing.analysis.optimal_flexible import optimize_flexible_swing

        refused = {
            "objective": objective != "head-speed",
            "target_head_speed_m_s": target_head_speed_m_s is not None,
            "ball_position_m": ball_position_m is not None,
            "shoulder_torque_max_Nm": shoulder_torque_max_Nm is not None,
            "shoulder_power_max_W": shoulder_power_max_W is not None,
        }
        for option, given in refused.items():
            if given:
                raise ParameterError(f"{option}: not solved for the flexible model (head speed under the wrist bound)")
        return optimize_flexible_swing(
            params,
            wrist_torque_max_Nm=wrist_torque_max_Nm,
            criterion=criterion,
            shoulder=parse_torque_spec(shoulder) if isinstance(shoulder, str) else shoulder,
            mesh_tolerance=mesh_tolerance,
            baseline=baseline,
            n_modes=n_modes,
            free_intervals=free_intervals,
            progress=progress,
        )
    if n_modes is not None:
        raise ParameterError(f"n_modes {n_modes}: only for the flexible model, not the {params.model!r} one")
    model = build_model(params)
    try:  # any family with generated CasADi equations: its symbolic form is the optimal-control problem's dynamics
        load_casadi(model.equations.NAME)
    except ModuleNotFoundError:
        raise ParameterError(
            f"optimize: the {params.model!r} model has no generated CasADi equations, so no optimal-control "
            "problem; use a rigid preset such as lampsa-driver"
        ) from None
    if shoulder is None:
        shoulder = parse_torque_spec(params.setup.shoulder_torque)  # type: ignore[attr-defined]
    elif isinstance(shoulder, str):
        shoulder = parse_torque_spec(shoulder)
    problem = OptimalSwingProblem(
        params=params,
        model=model,
        shoulder=shoulder,
        wrist_torque_max_Nm=wrist_torque_max_Nm,
        criterion=criterion,
        objective=objective,
        target_head_speed_m_s=target_head_speed_m_s,
        ball_position_m=ball_position_m,
        shoulder_torque_max_Nm=shoulder_torque_max_Nm,
        shoulder_power_max_W=shoulder_power_max_W,
    )
    rigid = isinstance(params, RigidParams)
    if baseline and rigid:
        report(progress, "baseline", f"Chapter 2 grid searches at T = {wrist_torque_max_Nm:g} N m ({criterion})")
    grid = grid_baseline(params, shoulder, wrist_torque_max_Nm, criterion) if (baseline and rigid) else None
    starts = _starts(params, model, shoulder, wrist_torque_max_Nm, criterion, grid)
    if free_intervals is None:
        free_intervals = 48  # Chapter 2's mesh; the torso-driven families converge on it as well
    if objective == "min-wrist-effort":
        _check_target_speed(problem, starts, free_intervals)
    try:
        solve = solve_optimal_swing(
            problem, starts, free_intervals=free_intervals, mesh_tolerance=mesh_tolerance, progress=progress
        )
    except OptimizationError as exc:
        if ball_position_m is not None:
            low, high = _ball_position_range(problem, starts, free_intervals)
            raise OptimizationError(
                f"ball_position_m {ball_position_m:g}: no swing within the bounds has its impact there "
                f"({exc}); the attainable ball positions are {low:.4f} .. {high:.4f} m"
            ) from None
        raise
    schedule = schedule_of(problem, solve.solution)
    report(progress, "verify", "re-simulating the optimal torque history on the ordinary path")
    verification = verify(problem, solve.solution, schedule)
    verification.require_agreement()
    report(progress, "done", f"optimum v_h {verification.optimizer_head_speed_m_s:.4f} m/s, verified")
    return OptimalSwingResult(problem, solve, schedule, verification, grid, time.perf_counter() - started)


def _first_solve_objective(problem: OptimalSwingProblem, starts: dict[str, SwingResult], free_intervals: int) -> float:
    """The best objective of the first (unstructured) solve from the starts, or nan when none converges."""
    from golfswing.analysis.optimal import Trajectory, _ipopt, default_structure, guess_for, transcribe
    from golfswing.simulation import collocation as co

    base = default_structure(max(8, free_intervals // 3), free_intervals)
    transcription = co.Transcription(transcribe(problem, base), _ipopt())
    best = math.nan
    for swing in starts.values():
        release = swing.release.time_s if swing.release is not None else swing.impact.time_s / 2
        solution = transcription.solve(guess_for(base, Trajectory.of_swing(swing), [release, swing.impact.time_s]))
        if solution.success and not (solution.objective >= best):
            best = solution.objective
    return best


def _check_target_speed(problem: OptimalSwingProblem, starts: dict[str, SwingResult], free_intervals: int) -> None:
    """A target head speed above the best attainable one cannot be met: say so with that best value."""
    fastest = replace(problem, objective="head-speed", target_head_speed_m_s=None)
    best = -_first_solve_objective(fastest, starts, free_intervals)
    target = float(problem.target_head_speed_m_s)  # type: ignore[arg-type]
    if not math.isfinite(best):
        raise OptimizationError("the head-speed problem itself did not solve, so no target speed can be checked")
    if target > best:
        raise OptimizationError(
            f"target_head_speed_m_s {target:g}: cannot be reached with |wrist torque| <= "
            f"{problem.wrist_torque_max_Nm:g} N m by the {problem.criterion} criterion; the best attainable is "
            f"{best:.4f} m/s"
        )


def _ball_position_range(
    problem: OptimalSwingProblem, starts: dict[str, SwingResult], free_intervals: int
) -> tuple[float, float]:
    """The smallest and largest ball positions any swing within the bounds reaches at impact (m)."""
    free = replace(problem, ball_position_m=None)
    low = _first_solve_objective(replace(free, objective="ball-position-range"), starts, free_intervals)
    high = -_first_solve_objective(replace(free, objective="ball-position-range-max"), starts, free_intervals)
    return low, high


def write_csv(result: OptimalSwingResult, path: str | Path) -> Path:
    """The optimal state and torque history as CSV, whole or not at all."""
    from golfswing.io import atomic_write

    frame = result.to_pandas()
    return atomic_write(Path(path), lambda tmp: frame.to_csv(tmp))
