"""Beyond the dissertation: optimal wrist torque.

Chapter 2 grid-searches three hand-made wrist patterns (PW, AW, PAW); here
the same golfer (Lampsa's arm and driver, 110 N m at the shoulder) gets the
best wrist-torque history of any shape within |G2| <= T
(:func:`golfswing.optimize`: CasADi + IPOPT, refined meshes, re-simulated on
the ordinary path), for T = 5..30 N m and both impact criteria, beside the
best grid swing of each pattern at the same T and criterion.

Lampsa (1975, J. Dyn. Sys. Meas. Control 97, 362-367) posed this problem for
the same arm and club and solved it by steepest ascent with penalty
functions; the numbers of his optimum are not in any source this project
holds (the abstract gives the method only), so the comparison here is with
the dissertation's patterns.
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

import pandas as pd

from golfswing.reproduction.dissertation import compare_with_dissertation, load_chapter_data
from golfswing.reproduction.report import ChapterReport, Figure

TITLE = "Beyond the dissertation: optimal wrist torque"
TORQUES_NM = (5.0, 10.0, 15.0, 20.0, 25.0, 30.0)
CRITERIA = ("maximum", "vertical")
PRESET = "lampsa-driver"
#: The bound of the best-for-carry against best-for-head-speed comparison.
CARRY_TORQUE_NM = 15.0


def solve_all(torques: tuple[float, ...] = TORQUES_NM) -> dict[tuple[float, str], Any]:
    """The verified optimum for every T and criterion (each with its Chapter 2 grid baseline)."""
    from golfswing.api import optimize

    return {
        (T, criterion): optimize(preset=PRESET, wrist_torque_max_Nm=T, criterion=criterion)
        for criterion in CRITERIA
        for T in torques
    }


def table(optima: dict[tuple[float, str], Any]) -> pd.DataFrame:
    """One row per T and criterion: the optimum, each pattern's best grid swing, the gain, the structure."""
    rows = []
    for (T, criterion), result in optima.items():
        grid = result.baseline.head_speeds_m_s
        best = result.baseline.best_action
        phases = result.phases()
        rows.append(
            {
                "criterion": criterion,
                "wrist_torque_max_Nm": T,
                "optimal_head_speed_m_s": result.head_speed,
                "resimulated_head_speed_m_s": result.verification.swing.head_speed,
                "resimulation_relative_difference": result.verification.relative_difference,
                **{f"{a}_head_speed_m_s": grid.get(a, float("nan")) for a in ("NW", "PW", "AW", "PAW")},
                "best_grid_action": best,
                "gain_over_best_grid_pct": 100 * (result.head_speed / grid[best] - 1.0),
                "release_arm_angle_deg": result.schedule.release_deg,
                "switch_arm_angles_deg": ", ".join(f"{row['end_arm_angle_deg']:.2f}" for row in phases[:-1]),
                "structure": result.structure_text(),
                "mesh_intervals": result.solve.meshes[-1].intervals,
                "mesh_relative_change": result.solve.meshes[-1].relative_change,
                "solver_time_s": result.solve.solver_time_s,
            }
        )
    return pd.DataFrame(rows)


def results(frame: pd.DataFrame) -> dict[str, Any]:
    """The numbers ``data/optimal.toml`` reads."""
    out: dict[str, Any] = {}
    for _, row in frame.iterrows():
        tag = f"{row['criterion']}_{row['wrist_torque_max_Nm']:g}"
        out[f"optimal_{tag}_m_s"] = float(row["optimal_head_speed_m_s"])
        out[f"PAW_{tag}_m_s"] = float(row["PAW_head_speed_m_s"])
        out[f"gain_{tag}_pct"] = float(row["gain_over_best_grid_pct"])
    grid_best = frame[["NW_head_speed_m_s", "PW_head_speed_m_s", "AW_head_speed_m_s", "PAW_head_speed_m_s"]].max(axis=1)
    out["optimum_never_below_grid"] = bool((frame["optimal_head_speed_m_s"] >= grid_best).all())
    out["smallest_gain_pct"] = float(frame["gain_over_best_grid_pct"].min())
    out["largest_gain_pct"] = float(frame["gain_over_best_grid_pct"].max())
    worst = float(frame["resimulation_relative_difference"].abs().max())
    out["largest_resimulation_difference"] = worst
    out["all_resimulated"] = bool(worst <= 1e-4)
    out["largest_mesh_change"] = float(frame["mesh_relative_change"].max())
    out["all_meshes_settled"] = bool(out["largest_mesh_change"] < 1e-5)
    maximum = frame[frame["criterion"] == "maximum"]
    shapes = {_shape(s) for s in maximum["structure"]}
    out["structure_maximum"] = " / ".join(sorted(shapes))
    out["bang_bang_every_T"] = shapes == {"locked, -T, +T"}
    out["optima"] = len(frame)
    return out


def _shape(text: str) -> str:
    """'wrist locked to ..., then -15 N m to ..., then +15 N m to impact' -> 'locked, -T, +T'."""
    parts = []
    for part in text.split(", then "):
        if part.startswith("wrist locked"):
            parts.append("locked")
        elif part.startswith("-"):
            parts.append("-T")
        elif part.startswith("+"):
            parts.append("+T")
        else:
            parts.append("varying")
    return ", ".join(parts)


def carry_comparison(optima: dict[tuple[float, str], Any]) -> tuple[Any, pd.DataFrame]:
    """The carry optimum at T = 15 N m (maximum criterion) beside the head-speed optimum already solved."""
    from golfswing.analysis.optimal_carry import comparison_rows, optimize_carry
    from golfswing.params.presets import load_preset

    head = optima[(CARRY_TORQUE_NM, "maximum")]
    carry = optimize_carry(load_preset(PRESET), wrist_torque_max_Nm=CARRY_TORQUE_NM, head_speed_optimum=head)
    return carry, pd.DataFrame(comparison_rows(carry))


def carry_results(carry: Any, frame: pd.DataFrame) -> dict[str, Any]:
    """The numbers of the carry rows of ``data/optimal.toml``."""
    speed, far = frame.iloc[0], frame.iloc[1]
    grid = carry.carry_grid
    return {
        "carry_optimum_carry_m": float(far["carry_m"]),
        "carry_optimum_head_speed_m_s": float(far["head_speed_m_s"]),
        "speed_optimum_carry_m": float(speed["carry_m"]),
        "speed_optimum_head_speed_m_s": float(speed["head_speed_m_s"]),
        "carry_gain_m": float(far["carry_m"] - speed["carry_m"]),
        "carry_ball_shift_mm": 1000.0 * float(far["ball_position_m"] - speed["ball_position_m"]),
        "carry_switch_deg": far["switch_arm_angles_deg"],
        "speed_switch_deg": speed["switch_arm_angles_deg"],
        "best_grid_carry_m": float(grid.carry_m[grid.best_action]),
        "carry_not_below_both": bool(far["carry_m"] >= max(speed["carry_m"], grid.carry_m[grid.best_action])),
        "carry_difference_m": float(carry.carry_difference_m),
        "carry_resimulated": bool(carry.carry_agrees and carry.verification.agrees),
        "carry_resimulation_head_speed_difference": float(carry.verification.relative_difference),
        "surrogate_fit_error_m": float(carry.surrogate.fit_error_m),
    }


def plot_gains(frame: pd.DataFrame, path: Path) -> None:
    """v_h of the optimum and of each pattern's best grid swing against T, one panel per criterion."""
    from golfswing.visualisation.style import new_figure, save_figure

    figure = new_figure(11.0, 4.5)
    axes = figure.subplots(1, 2, sharey=True)
    for ax, criterion in zip(axes, CRITERIA):
        part = frame[frame["criterion"] == criterion]
        T = part["wrist_torque_max_Nm"]
        ax.plot(T, part["optimal_head_speed_m_s"], "o-", color="tab:red", lw=2.0, label="optimal control")
        for action, style in (("PAW", "s--"), ("AW", "^:"), ("PW", "v:"), ("NW", "-")):
            ax.plot(T, part[f"{action}_head_speed_m_s"], style, lw=1.0, label=f"best {action} (Chapter 2 grid)")
        ax.set_title(f"{criterion} criterion")
        ax.set_xlabel("wrist torque bound T (N m)")
        ax.grid(True, alpha=0.3)
    axes[0].set_ylabel("head speed at impact v_h (m/s)")
    axes[0].legend(fontsize=8)
    save_figure(figure, path)


def run(out_dir: Path, progress: bool = False) -> ChapterReport:
    """Every optimum, its table, figures and comparisons, into ``out_dir``."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    report = ChapterReport("optimal", TITLE)
    started = time.perf_counter()
    optima = solve_all()
    elapsed = time.perf_counter() - started
    frame = table(optima)
    found = results(frame)
    carry_started = time.perf_counter()
    carry, carry_frame = carry_comparison(optima)
    carry_elapsed = time.perf_counter() - carry_started
    found.update(carry_results(carry, carry_frame))
    report.comparisons += compare_with_dissertation(load_chapter_data("optimal"), found)
    plot_gains(frame, out / "optimal_gain.png")
    optima[(15.0, "maximum")].plot(out / "optimal_torque_T15.png")
    report.figures += [
        Figure(
            "optimal_gain.png",
            "v_h at impact of the optimal wrist torque and of the best PW, AW, PAW (and NW) grid swing of Chapter 2 "
            "against the torque bound T, maximum and vertical criteria",
        ),
        Figure(
            "optimal_torque_T15.png",
            "the optimum at T = 15 N m (maximum criterion): wrist torque (holding torque while locked) and wrist "
            "angle against arm angle, its re-simulation and the best PAW grid swing",
        ),
    ]
    report.tables["optimal_vs_grid"] = frame.round(6)
    report.tables["optimal_carry_vs_head_speed"] = carry_frame.round(6)
    report.notes += [
        f"{len(frame)} optimal-control problems solved, refined and re-simulated in {elapsed:.1f} s "
        f"(IPOPT {frame['solver_time_s'].sum():.1f} s of it; the rest is the Chapter 2 grids and re-simulation).",
        "Structure of the optimum (maximum criterion): " + found["structure_maximum"] + ". The wrist is held until "
        "the holding torque reaches -T (as in PW), then the golfer keeps pulling against the uncocking at -T, "
        "then switches to +T at one arm angle and keeps it to impact: a bang-bang control whose switch angles "
        "are not whole degrees and whose first arc is a retarding torque that PAW does not have.",
        f"Best for carry against best for head speed (T = {CARRY_TORQUE_NM:g} N m, maximum criterion; "
        f"{carry_elapsed:.1f} s): the carry optimum is {carry_frame.iloc[1]['structure']}; the head-speed optimum "
        f"switches at {found['speed_switch_deg']} deg. The ball position moves by {found['carry_ball_shift_mm']:+.1f} "
        f"mm, the carry by {found['carry_gain_m']:+.2f} m, the head speed by "
        f"{found['carry_optimum_head_speed_m_s'] - found['speed_optimum_head_speed_m_s']:+.4f} m/s.",
        "Lampsa (1975) solved the same problem by steepest ascent with penalty functions for this arm and club; "
        "his optimal head speed and torque histories are not available to this project (only the paper's "
        "abstract), so they are not compared here.",
    ]
    report.decisions += [
        "Radau collocation (degree 3) on CasADi with IPOPT; the switching structure read off a first solve is "
        "re-solved with the switch times as variables, then meshes are doubled until the objective changes by "
        "less than 1e-5 relative (docs/optimal-control.md).",
        "An answer counts only when golfswing.simulate (the phase machine, event location on the dense "
        "solution) re-runs its torque history to the same head speed within 1e-4 relative.",
        "The carry objective: a cubic B-spline of the carry over the impact state (head velocity in the plane, "
        "club angle), tabulated by the shot pipeline (face, oblique impact, batch flights), in the NLP; the "
        "optimum counts only when its re-simulated shot (reference flight) carries the surrogate's distance "
        "within 0.2 m (docs/optimal-control.md).",
        "The grid baseline is this project's own Chapter 2 sweep at the same T and criterion (whole-degree "
        "angles, the dissertation's grid), so the gain is measured against swings that are themselves verified.",
    ]
    return report
