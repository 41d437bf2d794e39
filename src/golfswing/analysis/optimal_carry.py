"""``golfswing optimize --objective carry``: the wrist torque history that sends the ball farthest.

The problem is the head-speed problem of :mod:`golfswing.analysis.optimal`
(the same phases, bounds, impact criterion) with another Mayer term: the
carry of the ball the impact state launches, as the smooth surrogate of
:mod:`golfswing.analysis.carry_surrogate` evaluated on the model's CasADi head
velocity and club angle at impact.  Steps (:func:`optimize_carry`):

1. the head-speed optimum (solved here, or given): the upper end of the head
   speeds, the first start, and the swing the answer is compared with;
2. the carry baseline: every Chapter 2 grid swing of the same T and criterion
   ranked by carry (the surrogate ranks, the shot pipeline confirms the
   leaders), the best of each action a further start;
3. a box of impact states around the starts, the carry tabulated on it and
   splined (fit error measured); the impact held inside the box, the box
   grown and the problem solved again when the optimum presses on a side;
4. the optimum re-simulated on the ordinary path (:func:`golfswing.simulate`,
   head speed to 1e-4 relative) and its shot flown by the reference flight
   (adaptive integration, landing located on the dense solution): the carry
   must agree with the surrogate's to ``CARRY_TOLERANCE_M``, or no answer.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Any

import numpy as np

from golfswing.analysis.carry_surrogate import (
    CARRY_TOLERANCE_M,
    Box,
    CarrySurrogate,
    box_around,
    build_carry_surrogate,
)
from golfswing.analysis.optimal import SymbolicSwing, schedule_of, solve_optimal_swing, verify
from golfswing.analysis.optimal_progress import OptimizationProgress, ProgressCallback, report
from golfswing.analysis.optimal_result import OptimalSwingResult
from golfswing.errors import OptimizationError, ParameterError
from golfswing.models.base import ARM, WRIST
from golfswing.params.shot import Air, Ball, ClubFace, Ground
from golfswing.simulation import collocation as co

if TYPE_CHECKING:
    import pandas as pd

    from golfswing.actuation.profiles import TorqueProfile
    from golfswing.params.base import ParameterSet
    from golfswing.simulation.result import SwingResult
    from golfswing.simulation.shot import ShotResult

#: How often the box of impact states may grow before the optimizer gives up.
MAX_BOX_GROWTHS = 3
#: An impact within this fraction of the box's width of a side presses on it.
BOX_MARGIN = 1e-3
ACTIONS = ("NW", "PW", "AW", "PAW")


@dataclass(frozen=True)
class CarryTerms:
    """The carry surrogate as the transcription's terms: the Mayer value and the box the impact stays in."""

    surrogate: CarrySurrogate

    def _impact(self, sym: SymbolicSwing, x: Any) -> Any:
        import casadi

        v = sym.head_velocity(x)
        return casadi.vertcat(v[0], v[1], sym.club_angle(x))

    def carry(self, sym: SymbolicSwing, x: Any) -> Any:
        """The surrogate's carry (m) at the state x as a CasADi expression."""
        return self.surrogate.function(self._impact(sym, x))

    def boundary(self, sym: SymbolicSwing) -> list[co.BoundaryConstraint]:
        b = self.surrogate.box
        lower = [b.vx_m_s[0], b.vy_m_s[0], b.club_angle_rad[0]]
        upper = [b.vx_m_s[1], b.vy_m_s[1], b.club_angle_rad[1]]
        return [co.BoundaryConstraint("carry_box", lambda e: self._impact(sym, e.x_end[-1]), lower, upper)]


def impact_point(model: Any, state: np.ndarray) -> tuple[float, float, float]:
    """(v_X, v_Y, club angle) of a state [q, q'] (m/s, m/s, rad)."""
    n = model.n_dof
    vx, vy = model.head_velocity(state[:n], state[n : 2 * n])
    return float(vx), float(vy), float(model.club_angle(state[:n]))


def pressed_sides(box: Box, point: tuple[float, float, float]) -> set[str]:
    """The sides of the box the point lies on (within BOX_MARGIN of its width)."""
    sides = set()
    ranges = (box.vx_m_s, box.vy_m_s, box.club_angle_rad)
    for name, value, (low, high) in zip(("vx", "vy", "club_angle"), point, ranges):
        margin = BOX_MARGIN * (high - low)
        if value <= low + margin:
            sides.add(f"{name}_low")
        if value >= high - margin:
            sides.add(f"{name}_high")
    return sides


@dataclass(frozen=True)
class CarryBaseline:
    """The best Chapter 2 grid swing per action by carry (same T and criterion), each confirmed by the pipeline."""

    carry_m: dict[str, float]
    rows: dict[str, dict[str, float | None]]
    swings: dict[str, SwingResult]
    confirmed: int  # grid rows whose carry the pipeline computed (the surrogate's leaders and any outside its box)

    @property
    def best_action(self) -> str:
        return max(self.carry_m, key=lambda a: self.carry_m[a])

    def to_dict(self) -> dict[str, Any]:
        return {
            "best_grid_action_by_carry": self.best_action,
            "best_grid_carry_m": self.carry_m[self.best_action],
            "best_grid_swing_by_carry": self.rows[self.best_action],
            "per_action_carry_m": dict(self.carry_m),
            "rows_confirmed_by_the_shot_pipeline": self.confirmed,
        }


def carry_baseline(
    params: ParameterSet,
    shoulder: TorqueProfile,
    torque: float,
    criterion: str,
    surrogate: CarrySurrogate,
    grid: pd.DataFrame | None = None,
) -> CarryBaseline:
    """Every grid swing of the Chapter 2 actions at T ranked by carry; the best per action re-simulated.

    ``grid`` is the sweep's grid at T when it has been run already (the head-speed baseline's), else it is run.

    The surrogate ranks the rows inside its box; the pipeline computes the carry of every row within twice the
    fit error of an action's best, and of every row outside the box, so the best is the pipeline's.
    """
    from golfswing.analysis.optimize import grid_row_summary
    from golfswing.analysis.sweeps import wrist_action_of
    from golfswing.api import simulate, sweep
    from golfswing.models import build_model

    model = build_model(params)
    if grid is None:
        grid = sweep(params, actions=ACTIONS, torques=[torque], shoulder=shoulder).grid
    grid = grid[grid["criterion"] == criterion].reset_index(drop=True)
    q = np.radians(grid[["impact_arm_angle_deg", "impact_wrist_angle_deg"]].to_numpy(dtype=float))
    qd = grid[["impact_arm_rate_rad_s", "impact_wrist_rate_rad_s"]].to_numpy(dtype=float)
    points = np.array([impact_point(model, np.concatenate([a, b])) for a, b in zip(q, qd)])
    inside = np.array([surrogate.inside(*p) for p in points])
    ranked = np.full(len(grid), -math.inf)
    if inside.any():
        ranked[inside] = surrogate(*points[inside].T)
    exact = np.full(len(grid), np.nan)
    actions = grid["action"].astype(str).to_numpy()
    confirm = ~inside
    for action in ACTIONS:
        mine = actions == action
        if mine.any() and np.isfinite(ranked[mine]).any():
            confirm |= mine & (ranked >= ranked[mine].max() - 2.0 * surrogate.fit_error_m - 1e-9)
    if confirm.any():
        exact[confirm] = surrogate.exact(*points[confirm].T)
    carry: dict[str, float] = {}
    rows: dict[str, dict[str, float | None]] = {}
    swings: dict[str, SwingResult] = {}
    for action in ACTIONS:
        candidates = np.flatnonzero((actions == action) & np.isfinite(exact))
        if len(candidates) == 0:
            continue
        k = candidates[np.argmax(exact[candidates])]
        row = grid.iloc[k]
        carry[action] = float(exact[k])
        rows[action] = {**grid_row_summary(row), "carry_m": carry[action]}
        swings[action] = simulate(params, wrist=wrist_action_of(row), shoulder=shoulder, criterion=criterion)
    return CarryBaseline(carry, rows, swings, int(confirm.sum()))


@dataclass(frozen=True)
class CarryOptimalSwingResult(OptimalSwingResult):
    """The verified carry optimum: the head-speed answer's fields, and the shot, the surrogate and the comparison."""

    surrogate: CarrySurrogate
    surrogate_carry_m: float
    shot: ShotResult
    head_speed_optimum: OptimalSwingResult
    head_speed_optimum_shot: ShotResult
    carry_grid: CarryBaseline | None
    box_growths: int

    @property
    def carry_m(self) -> float:
        """The carry of the re-simulated optimum by the reference flight (m)."""
        return self.shot.carry_m

    @property
    def carry_difference_m(self) -> float:
        return self.shot.carry_m - self.surrogate_carry_m

    @property
    def carry_agrees(self) -> bool:
        return abs(self.carry_difference_m) <= CARRY_TOLERANCE_M

    def to_dict(self) -> dict[str, Any]:
        out = super().to_dict()
        shot = self.shot.to_dict()
        out["optimum"]["carry_m"] = self.carry_m
        out["shot"] = shot
        out["carry_verification"] = {
            "surrogate_carry_m": self.surrogate_carry_m,
            "resimulated_carry_m": self.carry_m,
            "difference_m": self.carry_difference_m,
            "tolerance_m": CARRY_TOLERANCE_M,
            "agrees": self.carry_agrees,
            "path": "golfswing.simulate, then the shot: face, oblique impact, adaptive flight with the landing "
            "located on the dense solution (golfswing simulate --ball)",
        }
        out["surrogate"] = {**self.surrogate.to_dict(), "box_growths": self.box_growths}
        head, head_shot = self.head_speed_optimum, self.head_speed_optimum_shot
        out["head_speed_optimum"] = {
            "head_speed_m_s": head.head_speed,
            "carry_m": head_shot.carry_m,
            "ball_position_m": head.ball_position,
            "release_arm_angle_deg": head.schedule.release_deg,
            "launch_deg": head_shot.strike.launch.launch_deg,
            "spin_rpm": head_shot.strike.launch.spin_rpm,
            "ball_speed_m_s": head_shot.strike.launch.ball_speed_m_s,
            "structure": head.structure_text(),
            "phases": head.phases(),
        }
        out["carry_gain_over_head_speed_optimum_m"] = self.carry_m - head_shot.carry_m
        out["carry_baseline"] = None if self.carry_grid is None else self.carry_grid.to_dict()
        return out

    def summary(self) -> str:
        d = self.to_dict()
        s, h, c = d["shot"], d["head_speed_optimum"], d["carry_verification"]
        lines = [
            super().summary(),
            f"carry (re-simulated shot)  {s['carry_m']:.2f} m: ball {s['ball_speed_m_s']:.2f} m/s, launch "
            f"{s['launch_deg']:.2f} deg, spin {s['spin_rpm']:.0f} rpm (surrogate {c['surrogate_carry_m']:.2f} m, "
            f"difference {c['difference_m']:+.3f} m, tolerance {c['tolerance_m']:g} m)",
            f"surrogate fit error        {self.surrogate.fit_error_m:.3f} m max, {self.surrogate.fit_error_rms_m:.3f} "
            f"m rms over {self.surrogate.fit_samples} off-node points",
            f"head-speed optimum         v_h {h['head_speed_m_s']:.4f} m/s, carry {h['carry_m']:.2f} m, ball position "
            f"{h['ball_position_m']:.4f} m (carry optimum {d['carry_gain_over_head_speed_optimum_m']:+.2f} m)",
        ]
        if self.carry_grid is not None:
            b = d["carry_baseline"]
            lines.append(f"best grid swing by carry ({b['best_grid_action_by_carry']}) {b['best_grid_carry_m']:.2f} m")
        return "\n".join(lines)


def optimize_carry(
    params: ParameterSet,
    *,
    wrist_torque_max_Nm: float = 15.0,
    criterion: str = "maximum",
    ball_position_m: float | None = None,
    shoulder: TorqueProfile | str | None = None,
    shoulder_torque_max_Nm: float | None = None,
    shoulder_power_max_W: float | None = None,
    mesh_tolerance: float = 1e-5,
    baseline: bool = True,
    face: ClubFace | None = None,
    ball: Ball | None = None,
    air: Air | None = None,
    head_speed_optimum: OptimalSwingResult | None = None,
    progress: ProgressCallback | None = None,
) -> CarryOptimalSwingResult:
    """The swing of longest carry within the bounds, verified by re-simulation (see the module docstring).

    ``head_speed_optimum`` (the head-speed answer of the same parameters, bound, criterion and shoulder) saves
    its solve.  ``progress`` hears of the head-speed solve (the first half of the fraction) and the carry solve
    (the second), their messages prefixed.  Raises :class:`~golfswing.errors.OptimizationError` when the solve
    fails, the box cannot hold the optimum, or the re-simulated head speed or carry disagrees.
    """
    from golfswing.analysis.optimize import optimize_swing
    from golfswing.params.rigid import RigidParams
    from golfswing.simulation.shot import simulate_shot

    if not isinstance(params, RigidParams):
        why = "a flexible shaft's bent tip turns the face" if params.model == "flexible" else "no face or plane"
        raise ParameterError(
            f"objective carry: the rigid model only (the {params.model!r} model's impact is not in the carry "
            f"surrogate: {why}); use a rigid preset such as lampsa-driver"
        )
    started = time.perf_counter()
    face = face or getattr(params, "face", None) or ClubFace()
    ball, air = ball or Ball(), air or Air()
    if head_speed_optimum is None:
        head = optimize_swing(
            params, wrist_torque_max_Nm=wrist_torque_max_Nm, criterion=criterion, ball_position_m=ball_position_m,
            shoulder=shoulder, shoulder_torque_max_Nm=shoulder_torque_max_Nm,
            shoulder_power_max_W=shoulder_power_max_W, mesh_tolerance=mesh_tolerance, baseline=baseline,
            progress=_part(progress, 0.0, 0.5, "head speed: "),
        )  # fmt: skip
    else:
        head = head_speed_optimum
        p = head.problem
        if p.objective != "head-speed" or (p.wrist_torque_max_Nm, p.criterion, p.ball_position_m) != (
            wrist_torque_max_Nm,
            criterion,
            ball_position_m,
        ):
            raise ParameterError(
                "optimize: the given head-speed optimum is of another problem (objective, T, criterion or ball "
                "position differ)"
            )
    problem = head.problem
    model = problem.model
    ground = Ground()
    head_shot = simulate_shot(head.verification.swing, face, ball, air, ground)
    # the head-speed optimum, and the best AW and PAW grid swings by carry (the head-speed grid swings started the
    # head-speed problem already)
    starts: dict[str, SwingResult] = {"head-speed optimum": head.verification.swing}
    points = np.array([impact_point(model, s.impact_state) for s in starts.values()])
    v_top = impact_point(model, head.final_state)[0]
    box = box_around(points[:, 1], points[:, 2], v_top)
    phi = float(params.setup.plane_inclination_deg)  # type: ignore[attr-defined]
    surrogate = build_carry_surrogate(box, phi, face, model.head_mass, ball, air)
    grid = None
    if baseline:
        swept = getattr(head.baseline, "_sweep", None)
        grid = carry_baseline(
            params, problem.shoulder, wrist_torque_max_Nm, criterion, surrogate, None if swept is None else swept.grid
        )
        for action in ("AW", "PAW"):
            if action in grid.swings:
                starts[f"{action} grid optimum by carry"] = grid.swings[action]
        points = np.array([impact_point(model, s.impact_state) for s in starts.values()])
        if not all(surrogate.inside(*p) for p in points):
            box = box_around(points[:, 1], points[:, 2], v_top)
            surrogate = build_carry_surrogate(box, phi, face, model.head_mass, ball, air)
    growths = 0
    while True:
        carry_problem = replace(problem, objective="carry", carry=CarryTerms(surrogate))
        solve = solve_optimal_swing(
            carry_problem, starts, mesh_tolerance=mesh_tolerance, progress=_part(progress, 0.5, 1.0, "carry: ")
        )
        point = impact_point(model, solve.solution.phases[-1].node_states[-1])
        sides = pressed_sides(surrogate.box, point)
        if not sides:
            break
        if growths >= MAX_BOX_GROWTHS:
            raise OptimizationError(
                "objective carry: the optimum still presses on the box of impact states "
                f"({', '.join(sorted(sides))}) after {growths} growths: {surrogate.box.to_dict()}"
            )
        growths += 1
        surrogate = build_carry_surrogate(surrogate.box.grown(sides), phi, face, model.head_mass, ball, air)
    schedule = schedule_of(carry_problem, solve.solution)
    verification = verify(carry_problem, solve.solution, schedule)
    verification.require_agreement("objective carry: ")
    shot = simulate_shot(verification.swing, face, ball, air, ground)
    report(progress, "done", f"carry optimum {shot.carry_m:.2f} m, verified")
    surrogate_carry = float(surrogate(*np.array(point)[:, None])[0])
    if not abs(shot.carry_m - surrogate_carry) <= CARRY_TOLERANCE_M:
        raise OptimizationError(
            f"objective carry: the re-simulated shot carries {shot.carry_m:.3f} m against the surrogate's "
            f"{surrogate_carry:.3f} m (tolerance {CARRY_TOLERANCE_M} m); not reported as an optimum"
        )
    return CarryOptimalSwingResult(
        carry_problem, solve, schedule, verification, head.baseline, time.perf_counter() - started,
        surrogate, surrogate_carry, shot, head, head_shot, grid, growths,
    )  # fmt: skip


def _part(progress: ProgressCallback | None, low: float, high: float, prefix: str) -> ProgressCallback | None:
    """``progress`` for one of the two solves: its fraction mapped onto [low, high], its messages prefixed."""
    if progress is None:
        return None

    def hook(update: OptimizationProgress) -> None:
        progress(replace(update, fraction=low + (high - low) * update.fraction, message=prefix + update.message))

    return hook


def comparison_rows(carry: CarryOptimalSwingResult) -> list[dict[str, Any]]:
    """The best swing for carry beside the best for head speed: head speed, carry, launch, ball position, phases."""
    rows = []
    for name, result, shot in (
        ("head speed", carry.head_speed_optimum, carry.head_speed_optimum_shot),
        ("carry", carry, carry.shot),
    ):
        x = result.final_state
        launch = shot.strike.launch
        rows.append(
            {
                "best_for": name,
                "head_speed_m_s": result.head_speed,
                "carry_m": shot.carry_m,
                "ball_speed_m_s": launch.ball_speed_m_s,
                "launch_deg": launch.launch_deg,
                "spin_rpm": launch.spin_rpm,
                "attack_deg": shot.geometry.attack_deg,
                "dynamic_loft_deg": shot.geometry.dynamic_loft_deg,
                "ball_position_m": result.ball_position,
                "impact_arm_angle_deg": math.degrees(x[ARM]),
                "impact_wrist_angle_deg": math.degrees(x[WRIST]),
                "release_arm_angle_deg": result.schedule.release_deg,
                "switch_arm_angles_deg": ", ".join(f"{r['end_arm_angle_deg']:.2f}" for r in result.phases()[:-1]),
                "structure": result.structure_text(),
            }
        )
    return rows
