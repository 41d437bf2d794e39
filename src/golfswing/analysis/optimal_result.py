"""The answer of ``golfswing optimize``: the optimal swing, its structure, its verification and the grid baseline."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from golfswing.analysis.optimal import (
    BANG_TOLERANCE,
    Arc,
    OptimalSolve,
    OptimalSwingProblem,
    Schedule,
    Verification,
    describe_structure,
)
from golfswing.models.base import ARM, WRIST

if TYPE_CHECKING:
    import pandas as pd
    from matplotlib.figure import Figure

    from golfswing.simulation.collocation import PhaseSolution
    from golfswing.simulation.result import SwingResult


@dataclass(frozen=True)
class GridBaseline:
    """The best Chapter 2 grid swing per action (NW, PW, AW, PAW) at the same T and criterion."""

    head_speeds_m_s: dict[str, float]
    rows: dict[str, dict[str, float | None]]
    best_action: str
    best_swing: SwingResult | None
    note: str = ""

    @property
    def best_head_speed_m_s(self) -> float:
        return self.head_speeds_m_s[self.best_action]

    def to_dict(self) -> dict[str, Any]:
        return {
            "best_grid_action": self.best_action,
            "best_grid_head_speed_m_s": self.best_head_speed_m_s,
            "best_grid_swing": self.rows[self.best_action],
            "per_action_head_speed_m_s": dict(self.head_speeds_m_s),
            "note": self.note,
        }


@dataclass(frozen=True)
class OptimalSwingResult:
    """The verified optimum of :func:`golfswing.optimize`."""

    problem: OptimalSwingProblem
    solve: OptimalSolve
    schedule: Schedule
    verification: Verification
    baseline: GridBaseline | None
    total_time_s: float

    # -- the optimum ----------------------------------------------------------------------------
    @property
    def final_state(self) -> np.ndarray:
        return self.solve.solution.phases[-1].node_states[-1]

    @property
    def head_speed(self) -> float:
        """v_h at impact, as the optimizer has it (m/s); the re-simulated value agrees (``verification``)."""
        return self.verification.optimizer_head_speed_m_s

    @property
    def impact_time(self) -> float:
        return self.solve.solution.final_time

    @property
    def ball_position(self) -> float:
        n = self.problem.model.n_dof
        return float(self.problem.model.head_position(self.final_state[:n])[0])

    @property
    def wrist_effort(self) -> float:
        """Integral of the golfer's wrist torque squared over the swing (N^2 m^2 s), on the re-simulated swing."""
        return wrist_effort_of(self.verification.swing)

    def phases(self) -> list[dict[str, Any]]:
        """The phases of the optimum in words and numbers: locked / free, the torque level or shape, switch angles."""
        rows: list[dict[str, Any]] = []
        T = self.problem.wrist_torque_max_Nm
        for phase, arc in zip(self.solve.solution.phases, self._arcs()):
            if phase.duration <= 1e-9:
                continue
            if arc.wrist == "locked":
                holding = self._holding_torques(phase)
                row = _phase_row(phase, 0, len(phase.controls), "locked")
                row.update(
                    {
                        "kind": "locked",
                        "wrist_torque_Nm": float(holding[-1]),
                        "holding_torque_min_Nm": float(holding.min()),
                        "holding_torque_max_Nm": float(holding.max()),
                    }
                )
                _append(rows, row)
                continue
            level = phase.controls[:, 0] / T
            classes = np.where(level > 1 - BANG_TOLERANCE, 1, np.where(level < -1 + BANG_TOLERANCE, -1, 0))
            start = 0
            for i in range(1, len(classes) + 1):
                if i == len(classes) or classes[i] != classes[start]:
                    row = _phase_row(phase, start, i, "free")
                    torques = phase.controls[start:i, 0]
                    if phase.controls_end is not None:  # piecewise linear: each interval ends elsewhere than it starts
                        torques = np.concatenate([torques, phase.controls_end[start:i, 0]])
                    if classes[start] != 0:
                        row.update({"kind": "bang", "wrist_torque_Nm": float(classes[start] * T)})
                    else:
                        row.update(
                            {
                                "kind": "varying",
                                "wrist_torque_Nm": float(np.mean(torques)),
                                "wrist_torque_min_Nm": float(torques.min()),
                                "wrist_torque_max_Nm": float(torques.max()),
                            }
                        )
                    _append(rows, row)
                    start = i
        return rows

    def _arcs(self) -> tuple[Arc, ...]:
        if self.solve.structured:
            return self.solve.structure
        return tuple(Arc("locked" if ":locked" in p.name else "free") for p in self.solve.solution.phases)

    def _holding_torques(self, phase: PhaseSolution) -> np.ndarray:
        model, n = self.problem.model, self.problem.model.n_dof
        return np.array(
            [
                model.accelerations(x[:n], x[n : 2 * n], float(self.schedule.shoulder(t)), 0.0, True)[1]
                for t, x in zip(phase.node_times, phase.node_states)
            ]
        )

    def structure_text(self) -> str:
        """The optimum's structure in words: '... locked to 172.7 deg, -15 N m to 215.4 deg, +15 N m to impact'."""
        parts = []
        for row in self.phases():
            if row["kind"] == "locked":
                parts.append(
                    f"wrist locked to arm angle {row['end_arm_angle_deg']:.2f} deg "
                    f"(holding torque {row['wrist_torque_Nm']:+.2f} N m there)"
                )
            elif row["kind"] == "bang":
                parts.append(f"{row['wrist_torque_Nm']:+g} N m to {row['end_arm_angle_deg']:.2f} deg")
            else:
                parts.append(
                    f"a varying torque ({row['wrist_torque_min_Nm']:+.2f}..{row['wrist_torque_max_Nm']:+.2f} N m) "
                    f"to {row['end_arm_angle_deg']:.2f} deg"
                )
        if parts:
            parts[-1] = parts[-1].rsplit(" to ", 1)[0] + " to impact"
        return ", then ".join(parts)

    # -- output ---------------------------------------------------------------------------------
    def to_dict(self) -> dict[str, Any]:
        """The summary as ``golfswing optimize --json`` prints it."""
        p = self.problem
        x = self.final_state
        solution = self.solve.solution
        optimum: dict[str, Any] = {
            "head_speed_m_s": self.head_speed,
            "impact_time_s": self.impact_time,
            "ball_position_m": self.ball_position,
            "impact_arm_angle_deg": math.degrees(x[ARM]),
            "impact_wrist_angle_deg": math.degrees(x[WRIST]),
            "release_time_s": self.schedule.release_time_s,
            "release_arm_angle_deg": self.schedule.release_deg,
            "wrist_effort_N2m2s": self.wrist_effort,
            "objective_value": solution.objective,
        }
        out: dict[str, Any] = {
            "model": p.model.name,
            "objective": p.objective,
            "criterion": p.criterion,
            "wrist_torque_max_Nm": p.wrist_torque_max_Nm,
            "shoulder": (
                {"control": True, "torque_max_Nm": p.shoulder_torque_max_Nm, "power_max_W": p.shoulder_power_max_W}
                if p.shoulder_is_control
                else {"control": False, **p.shoulder.describe()}
            ),
            "target_head_speed_m_s": p.target_head_speed_m_s,
            "target_ball_position_m": p.ball_position_m,
            "optimum": optimum,
            "phases": self.phases(),
            "structure": {
                "text": self.structure_text(),
                "arcs": describe_structure(self._arcs()),
                "switch_arm_angles_deg": [row["end_arm_angle_deg"] for row in self.phases()[:-1]],
                "switching_structure_fixed": self.solve.structured,
            },
            "verification": self.verification.to_dict(),
            "baseline": None if self.baseline is None else self.baseline.to_dict(),
            "gain_over_best_grid": None
            if self.baseline is None
            else self.head_speed / self.baseline.best_head_speed_m_s - 1.0,
            "mesh": {
                "scheme": f"Radau collocation, degree {len(solution.phases[0].tau) - 1}, "
                + (
                    "piecewise-linear controls on the free-control arcs"
                    if any(ph.controls_end is not None for ph in solution.phases)
                    else "piecewise-constant controls"
                ),
                "intervals": self.solve.meshes[-1].intervals,
                "refinements": [
                    {
                        "intervals": m.intervals,
                        "objective": m.objective,
                        "relative_change": m.relative_change,
                        "status": m.status,
                    }
                    for m in self.solve.meshes
                ],
                "first_mesh_intervals": sum(len(ph.controls) for ph in self.solve.first.phases),
                "first_mesh_objective": self.solve.first.objective,
            },
            "solver": {
                "name": "IPOPT via CasADi",
                "status": solution.status,
                "iterations": solution.iterations,
                "time_s": self.solve.solver_time_s,
                "total_time_s": self.total_time_s,
                "constraint_violation": solution.constraint_violation,
                "starts": [
                    {"start": r.name, "status": r.status, "objective": r.objective, "iterations": r.iterations}
                    for r in self.solve.starts
                ],
                "notes": list(self.solve.notes),
            },
        }
        return out

    def to_pandas(self) -> pd.DataFrame:
        """The optimizer's state and torque history at every node and collocation point, indexed by ``time_s``."""
        import pandas as pd

        from golfswing.simulation.result import column_unit, history_coordinate_columns

        model, n = self.problem.model, self.problem.model.n_dof
        names = history_coordinate_columns(model)
        rows: list[dict[str, float]] = []
        for phase, arc in zip(self.solve.solution.phases, self._arcs()):
            locked = arc.wrist == "locked"
            for i in range(len(phase.controls)):
                times = [phase.node_times[i], *phase.point_times[i]]
                states = [phase.node_states[i], *phase.point_states[i]]
                for t, x in zip(times, states):
                    q, qd = x[:n], x[n : 2 * n]
                    tau1 = (
                        float(self.schedule.shoulder(t))
                        if not self.problem.shoulder_is_control
                        else phase.controls[i, 1]
                    )
                    qdd, tau2 = model.accelerations(q, qd, tau1, phase.controls[i, 0], locked)
                    row: dict[str, float] = {"time_s": float(t), "wrist_locked": float(locked)}
                    for k, (value, rate, acc) in enumerate(names):
                        row[value], row[rate], row[acc] = q[k], qd[k], qdd[k]
                    hx, hy = model.head_position(q)
                    vx, vy = model.head_velocity(q, qd)
                    row.update(
                        {
                            "shoulder_torque_Nm": tau1,
                            "wrist_torque_Nm": tau2,
                            "head_x_m": hx,
                            "head_y_m": hy,
                            "head_vx_m_s": vx,
                            "head_vy_m_s": vy,
                            "head_speed_m_s": math.hypot(vx, vy),
                        }
                    )
                    rows.append(row)
        frame = pd.DataFrame(rows).drop_duplicates("time_s", keep="last")
        for name in model.coordinate_names[:2]:
            frame[f"{name}_angle_deg"] = np.degrees(frame[f"{name}_angle_rad"])
        frame["wrist_locked"] = frame["wrist_locked"].astype(bool)
        frame = frame.set_index("time_s")
        frame.attrs["units"] = {"time_s": "s", **{c: column_unit(c) for c in frame.columns}}
        return frame

    def summary(self) -> str:
        d = self.to_dict()
        o, v = d["optimum"], d["verification"]
        lines = [
            f"model {d['model']}, objective {d['objective']}, criterion {d['criterion']}, "
            f"|wrist torque| <= {d['wrist_torque_max_Nm']:g} N m",
            f"optimal head speed v_h     {o['head_speed_m_s']:.4f} m/s",
            f"  re-simulated (simulate)  {v['resimulated_head_speed_m_s']:.4f} m/s "
            f"(relative difference {v['relative_difference']:.1e})",
            f"impact time                {o['impact_time_s']:.5f} s",
            f"ball position              {o['ball_position_m']:.4f} m",
            f"structure: {d['structure']['text']}",
        ]
        if self.baseline is not None:
            b = d["baseline"]
            lines.append(
                f"best grid swing ({b['best_grid_action']})     {b['best_grid_head_speed_m_s']:.4f} m/s "
                f"(optimum {100 * d['gain_over_best_grid']:+.2f} %)"
            )
        meshes = ", ".join(f"{m['intervals']}: {m['objective']:.8g}" for m in d["mesh"]["refinements"])
        lines.append(f"meshes (intervals: objective) {meshes}")
        lines.append(f"IPOPT {d['solver']['status']}, {d['solver']['time_s']:.2f} s in the solver")
        violations = {k: x for k, x in v["constraint_violations"].items() if x > 0}
        lines.append(
            "constraint violations on re-simulation: "
            + (", ".join(f"{k} {x:.1e}" for k, x in violations.items()) or "none")
        )
        return "\n".join(lines)

    def plot(self, path: str | None = None) -> Figure:
        """Wrist torque and wrist angle against arm angle, with the best grid pattern overlaid."""
        from golfswing.visualisation.optimal import plot_optimal_swing

        return plot_optimal_swing(self, path)


def wrist_effort_of(swing: SwingResult, dt: float = 2e-4) -> float:
    """Integral of the golfer's wrist torque squared over a swing (N^2 m^2 s), by the trapezoid rule at ``dt`` (s).

    While the wrist is locked the golfer supplies only the negative part of the holding torque (a positive one is
    the stopper's); once free, the whole wrist torque.
    """
    history = swing.sample(dt)
    locked = history["wrist_locked"] > 0.5
    torque = np.where(locked, np.minimum(history["wrist_torque_Nm"], 0.0), history["wrist_torque_Nm"])
    return float(np.trapezoid(torque**2, history["time_s"]))


def _phase_row(phase: PhaseSolution, first: int, last: int, wrist: str) -> dict[str, Any]:
    """Times and arm angles of intervals [first, last) of a phase."""
    return {
        "wrist": wrist,
        "start_time_s": float(phase.node_times[first]),
        "end_time_s": float(phase.node_times[last]),
        "start_arm_angle_deg": math.degrees(phase.node_states[first, ARM]),
        "end_arm_angle_deg": math.degrees(phase.node_states[last, ARM]),
    }


def _append(rows: list[dict[str, Any]], row: dict[str, Any]) -> None:
    """Append, joining a row with the previous one when both are the same bang level (an arc split at a kink)."""
    if (
        rows and row["kind"] == rows[-1]["kind"] == "bang" and row["wrist_torque_Nm"] == rows[-1]["wrist_torque_Nm"]
    ) or (rows and row["kind"] == rows[-1]["kind"] == "locked"):
        last = rows[-1]
        last["end_time_s"] = row["end_time_s"]
        last["end_arm_angle_deg"] = row["end_arm_angle_deg"]
        if row["kind"] == "locked":
            last["wrist_torque_Nm"] = row["wrist_torque_Nm"]
            last["holding_torque_min_Nm"] = min(last["holding_torque_min_Nm"], row["holding_torque_min_Nm"])
            last["holding_torque_max_Nm"] = max(last["holding_torque_max_Nm"], row["holding_torque_max_Nm"])
        return
    rows.append(row)
