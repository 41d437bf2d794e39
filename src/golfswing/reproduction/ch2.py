"""Chapter 2: wrist action in the rigid double-pendulum swing (Figures 2-2..2-8, Tables 2-2..2-4).

Runs the dissertation's grid searches (eqs 2-10..2-14) for PW, AW and PAW at
T = 5..30 N m under both criteria plus NW, the sensitivity study of Table 2-4
and the ramp torque patterns of section 2.5, then puts every number the
chapter reports beside ours.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pandas as pd

from golfswing.analysis.sensitivity import PARAMETER_NAMES, UNITS, lumped_values, table_2_4_variants
from golfswing.analysis.sweeps import ACTIONS, TORQUES_NM, Chapter2Sweep, SweepResult, wrist_action_of
from golfswing.io import atomic_write
from golfswing.params.presets import load_preset
from golfswing.params.rigid import RigidParams
from golfswing.reproduction.report import ChapterReport, Comparison, Figure
from golfswing.simulation.integrate import Tolerances
from golfswing.simulation.swing import simulate_swing
from golfswing.visualisation.style import new_figure, save_figure

TITLE = "Wrist action in a double-pendulum swing model (rigid arm and club)"
PRESET = "lampsa-driver"
TABLE_T = 15.0  # N m, the torque of Tables 2-2..2-4 and Figure 2-7
ADVANCED_DEG, DELAYED_DEG = 180, 230  # Figure 2-7
RAMP_SHOULDER = "ramp:110:0.110"
RAMP_WRIST_SLOPE = 93.7  # N m/s, up to 15 N m

# Table 2-2 (J), maximum criterion.
TABLE_2_2 = {
    "NW": {"total": 431.5, "shoulder": 386.0, "wrist": 0.0, "gravity": 45.5, "arm": 142.7, "head": 227.3},
    "PW": {"total": 438.4, "shoulder": 392.9, "wrist": 0.0, "gravity": 45.5, "arm": 140.8, "head": 234.3},
    "AW": {"total": 437.7, "shoulder": 373.2, "wrist": 18.2, "gravity": 46.3, "arm": 118.7, "head": 253.2},
    "PAW": {"total": 444.0, "shoulder": 379.9, "wrist": 18.2, "gravity": 45.9, "arm": 116.5, "head": 260.3},
}
# Table 2-3 (J): maximum criterion minus vertical criterion.
TABLE_2_3 = {
    "NW": {"total": 0.14, "shoulder": 0.15, "wrist": 0.0, "gravity": -0.01, "arm": 0.02, "head": 0.09},
    "PW": {"total": 0.71, "shoulder": 0.19, "wrist": 0.0, "gravity": 0.52, "arm": 0.0, "head": 0.14},
    "AW": {"total": 1.68, "shoulder": 1.44, "wrist": 0.31, "gravity": -0.07, "arm": 0.24, "head": 1.14},
    "PAW": {"total": 1.62, "shoulder": 1.39, "wrist": 0.32, "gravity": -0.09, "arm": -0.02, "head": 1.31},
}
ENERGY_ROWS = {
    "total": ("Total work", "total_work_J"),
    "shoulder": ("Work by shoulder joint", "shoulder_work_J"),
    "wrist": ("Work by wrist joint", "wrist_work_J"),
    "gravity": ("Work by gravity", "gravity_work_J"),
    "arm": ("Kinetic energy of arm", "arm_kinetic_J"),
    "head": ("Kinetic energy of club head (K4)", "head_kinetic_horizontal_J"),
}
# Table 2-3's club-head row matches the head's whole kinetic energy m_head |v|^2 / 2, not K4.
ENERGY_DIFF_COLUMNS = {**{k: v[1] for k, v in ENERGY_ROWS.items()}, "head": "head_kinetic_J"}
# Table 2-4: criteria differences at 15 N m, speed (m/s) and ball position (mm).
TABLE_2_4_ORIGINAL = {
    "SMC": 0.3004,
    "FMC": 0.2967,
    "MC": 0.3940,
    "SMA": 1.1500,
    "FMA": 2.3837,
    "LA": 0.6150,
    "IP": 60.0,
}
TABLE_2_4_SPEED = {
    "SMC": (0.0001, 0.0, 0.0215, 0.0204),
    "FMC": (0.0, 0.0003, 0.0228, 0.0241),
    "MC": (0.0002, 0.0004, 0.0263, 0.0263),
    "SMA": (0.0002, 0.0004, 0.0279, 0.0278),
    "FMA": (0.0002, 0.0004, 0.0258, 0.0258),
    "LA": (0.0, 0.0001, 0.0244, 0.0243),
    "IP": (0.0002, 0.0004, 0.0259, 0.0259),
}
TABLE_2_4_BALL_MM = {
    "SMC": (0, 0, 42, 40),
    "FMC": (2, 5, 42, 42),
    "MC": (4, 5, 46, 44),
    "SMA": (4, 6, 47, 47),
    "FMA": (4, 5, 47, 44),
    "LA": (1, 3, 44, 44),
    "IP": (4, 5, 47, 44),
}
SPEED_DIFF_TOL = 0.0001  # m/s: one unit of the last digit Table 2-4 prints
BALL_DIFF_TOL_MM = 1.0  # mm, likewise
ENERGY_TOL_REL = 0.003  # Table 2-2: its own K4 column scatters by ~0.2 % about m_head v_h^2 / 2
ENERGY_TOL_J = 0.5  # ... and at least the 0.5 J REFERENCE.md accepts for NW
ENERGY_DIFF_TOL_J = 0.15
_PW_RELEASE_NOTE = (
    "the text's +1.4 % for PW is the release at 172 deg (the last below the 15 N m limit, 172.66 deg), which we use; "
    "this column fits a later release, past the limit (173 deg gives 438.1 J and 233.9 J)"
)
ENERGY_NOTES = {
    ("Table 2-2", "PW", "total"): _PW_RELEASE_NOTE,
    ("Table 2-2", "PW", "head"): _PW_RELEASE_NOTE,
    ("Table 2-2", "PAW", "head"): "260.3 J is not m_head v_h^2 / 2 of the text's own 50.3454 m/s (259.8 J at 0.205 kg)",
    ("Table 2-3", "PW", "total"): "the dissertation's 0.71 J is its 0.19 J shoulder plus 0.52 J gravity difference",
    ("Table 2-3", "PW", "gravity"): (
        "0.52 J would need the arm to turn ~4 deg between the two impacts; they are ~0.1 deg (5 mm of ball "
        "position) apart, which gives -0.02 J, as NW's -0.01 J: most likely a slip in the dissertation"
    ),
}


def _rel_tol(absolute: float, value: float) -> float:
    """An absolute tolerance as the report's relative one."""
    return math.inf if value == 0 else absolute / abs(value)


def _num(
    report: ChapterReport, quantity: str, dissertation: float, ours: float, unit: str, abs_tol: float, note: str = ""
) -> None:
    agrees = None
    if dissertation == 0:
        agrees = abs(ours) <= abs_tol
    report.comparisons.append(
        Comparison(
            quantity,
            float(dissertation),
            float(ours),
            unit,
            tolerance=None if dissertation == 0 else _rel_tol(abs_tol, dissertation),
            agrees=agrees,
            note=note or f"accepted: ±{abs_tol:g} {unit}".strip(),
        )
    )


def _finding(report: ChapterReport, quantity: str, dissertation: str, ours: str, agrees: bool) -> None:
    report.comparisons.append(Comparison(quantity, dissertation, ours, agrees=bool(agrees)))


# -- tables --------------------------------------------------------------------------------------
def criteria_difference(res: SweepResult, action: str, torque: float | None, key: str) -> float:
    """Maximum-criterion optimum minus vertical-criterion optimum of ``key``."""
    return float(res.optimum(action, "maximum", torque)[key] - res.optimum(action, "vertical", torque)[key])


def table_2_2(res: SweepResult, torque: float = TABLE_T) -> pd.DataFrame:
    rows = []
    for key, (label, column) in ENERGY_ROWS.items():
        row: dict[str, object] = {"quantity": label}
        for action in ACTIONS:
            best = res.optimum(action, "maximum", torque)
            row[f"{action}_J"] = float(best[column])
            row[f"{action}_pct_total"] = 100.0 * float(best[column]) / float(best["total_work_J"])
            row[f"{action}_dissertation_J"] = TABLE_2_2[action][key]
        rows.append(row)
    return pd.DataFrame(rows)


def table_2_3(res: SweepResult, torque: float = TABLE_T) -> pd.DataFrame:
    rows = []
    for key, (label, _) in ENERGY_ROWS.items():
        row: dict[str, object] = {"quantity": label}
        column = ENERGY_DIFF_COLUMNS[key]
        for action in ACTIONS:
            row[f"{action}_J"] = criteria_difference(res, action, torque, column)
            row[f"{action}_dissertation_J"] = TABLE_2_3[action][key]
        rows.append(row)
    return pd.DataFrame(rows)


def activation_table(res: SweepResult, torque: float = TABLE_T) -> pd.DataFrame:
    """Figure 2-7: the best v_h for every onset angle (AW over terminations, PAW over releases)."""
    grid = res.grid
    grid = grid[(grid["criterion"] == "maximum") & np.isclose(grid["wrist_torque_Nm"], torque)]
    parts = {}
    for action in ("AW", "PAW"):
        sub = grid[grid["action"] == action]
        parts[f"{action}_head_speed_m_s"] = sub.groupby("onset_deg")["head_speed_m_s"].max()
    return pd.DataFrame(parts).reset_index()  # the groupby keeps the index name onset_deg


def optima_frame(res: SweepResult) -> pd.DataFrame:
    columns = [
        "action",
        "wrist_torque_Nm",
        "criterion",
        "release_deg",
        "onset_deg",
        "termination_deg",
        "head_speed_m_s",
        "gain_over_NW",
        "ball_position_m",
        "impact_time_s",
        "impact_arm_angle_deg",
        "holding_torque_Nm",
        "total_work_J",
        "efficiency",
    ]
    return res.optima[columns].copy()


def sensitivity_table(
    params: RigidParams, variants: dict[str, RigidParams], progress: bool, base: SweepResult
) -> pd.DataFrame:
    """Table 2-4 and the text after it: both criteria at 15 N m for each varied parameter set."""
    rows = []
    for label, varied in [("original", params), *variants.items()]:
        res = (
            base
            if label == "original"
            else Chapter2Sweep(varied).run(torques=[TABLE_T], progress=progress, label=label)
        )
        for action in ACTIONS:
            best_max = res.optimum(action, "maximum", TABLE_T)
            best_vert = res.optimum(action, "vertical", TABLE_T)
            orig = base.optimum(action, "maximum", TABLE_T)
            rows.append(
                {
                    "variant": label,
                    "action": action,
                    "head_speed_max_m_s": float(best_max["head_speed_m_s"]),
                    "head_speed_vertical_m_s": float(best_vert["head_speed_m_s"]),
                    "speed_difference_m_s": float(best_max["head_speed_m_s"] - best_vert["head_speed_m_s"]),
                    "ball_position_max_m": float(best_max["ball_position_m"]),
                    "ball_position_vertical_m": float(best_vert["ball_position_m"]),
                    "ball_difference_mm": 1000.0 * float(best_max["ball_position_m"] - best_vert["ball_position_m"]),
                    "speed_change_m_s": float(best_max["head_speed_m_s"] - orig["head_speed_m_s"]),
                    "ball_change_mm": 1000.0 * float(best_max["ball_position_m"] - orig["ball_position_m"]),
                }
            )
    return pd.DataFrame(rows)


def convergence_table(
    params: RigidParams, base: SweepResult, tolerances: Sequence[float] = (1e-8, 1e-12)
) -> pd.DataFrame:
    """Optima at 15 N m (maximum criterion) as the kernel's tolerance tightens, and the reference solver's value."""
    runs = {1e-10: base}
    for tol in tolerances:
        runs[tol] = Chapter2Sweep(params, rtol=tol, atol=tol).run(torques=[TABLE_T])
    rows = []
    for action in ACTIONS:
        best = base.optimum(action, "maximum", TABLE_T)
        reference = simulate_swing(
            base.model, wrist_action_of(best), base.shoulder, "maximum", Tolerances(1e-12, 1e-12)
        ).head_speed
        for tol in sorted(runs, reverse=True):
            row = runs[tol].optimum(action, "maximum", TABLE_T)
            rows.append(
                {
                    "action": action,
                    "kernel_rtol": tol,
                    "release_deg": row["release_deg"],
                    "onset_deg": row["onset_deg"],
                    "head_speed_m_s": float(row["head_speed_m_s"]),
                    "reference_head_speed_m_s": reference,
                    "relative_difference": float(row["head_speed_m_s"]) / reference - 1.0,
                }
            )
    return pd.DataFrame(rows)


def ramp_study(params: RigidParams, progress: bool, torques: Sequence[float] = (TABLE_T,)) -> SweepResult:
    """Shoulder ramp over 110 ms to 110 N m and a wrist torque rising at 93.7 N m/s up to T."""
    return Chapter2Sweep(params, shoulder=RAMP_SHOULDER, wrist_slope_Nm_s=RAMP_WRIST_SLOPE).run(
        torques=torques, progress=progress, label="ramp patterns"
    )


# -- figures -------------------------------------------------------------------------------------
def _optima_curve(res: SweepResult, action: str, criterion: str, column: str) -> tuple[np.ndarray, np.ndarray]:
    sub = res.optima[(res.optima["action"] == action) & (res.optima["criterion"] == criterion)]
    return sub["wrist_torque_Nm"].to_numpy(), sub[column].to_numpy()


def figures(res: SweepResult, activation: pd.DataFrame, out: Path) -> list[Figure]:
    made: list[Figure] = []
    styles = {"PW": "s-", "AW": "o-", "PAW": "^-"}

    def save(fig, name: str, caption: str) -> None:
        save_figure(fig, out / name)
        made.append(Figure(name, caption))

    nw = res.optimum("NW", "maximum")
    fig = new_figure(6.5, 4.5)
    ax = fig.add_subplot()
    for action, style in styles.items():
        ax.plot(*_optima_curve(res, action, "maximum", "head_speed_m_s"), style, label=action)
    ax.axhline(nw["head_speed_m_s"], color="k", lw=1, ls="--", label="NW")
    ax.set(xlabel="wrist torque T (N m)", ylabel="maximal horizontal head speed v_h (m/s)")
    ax.legend()
    save(fig, "fig2-2_head_speed.png", "Figure 2-2: maximal horizontal club-head speed at impact, maximum criterion")

    fig = new_figure(6.5, 4.5)
    ax = fig.add_subplot()
    for action, style in styles.items():
        x, y = _optima_curve(res, action, "maximum", "ball_position_m")
        ax.plot(x, 1000 * y, style, label=action)
    ax.axhline(1000 * nw["ball_position_m"], color="k", lw=1, ls="--", label="NW")
    ax.set(xlabel="wrist torque T (N m)", ylabel="optimum ball position (mm)")
    ax.legend()
    save(fig, "fig2-3_ball_position.png", "Figure 2-3: optimum ball position, maximum criterion")

    locked = res.locked
    locked = locked[locked["arm_angle_deg"] >= math.floor(res.natural_release_deg) + 1]
    fig = new_figure(6.5, 4.5)
    ax = fig.add_subplot()
    ax.plot(locked["arm_angle_deg"], -locked["holding_torque_Nm"], "-", label="required negative wrist torque")
    ax.axhline(30.0, color="r", lw=1, ls="--", label="30 N m (Neal et al.)")
    ax.axvline(res.natural_release_deg, color="k", lw=1, ls=":", label="natural release")
    ax.set(xlabel="arm release angle theta1^r (deg)", ylabel="|wrist torque| needed to hold the lock (N m)")
    ax.legend()
    save(fig, "fig2-5_required_wrist_torque.png", "Figure 2-5: wrist torque required for a delayed release")

    fig = new_figure(6.5, 4.5)
    ax = fig.add_subplot()
    for action, style in (("AW", "o-"), ("PAW", "^-")):
        for criterion, fill in (("maximum", None), ("vertical", "none")):
            x, y = _optima_curve(res, action, criterion, "onset_deg")
            ax.plot(x, y, style, mfc=fill, label=f"{action}, {criterion}")
    ax.axhline(210.0, color="k", lw=1, ls="--", label="210 deg")
    ax.set(xlabel="wrist torque T (N m)", ylabel="arm angle at optimum activation (deg)")
    ax.legend()
    save(fig, "fig2-6_activation_angle.png", "Figure 2-6: arm angle of the optimum activation of positive wrist torque")

    fig = new_figure(6.5, 4.5)
    ax = fig.add_subplot()
    for action, lw in (("AW", 2.5), ("PAW", 1.0)):
        column = f"{action}_head_speed_m_s"
        ax.plot(activation["onset_deg"], activation[column], "-", label=action)
        ax.axvline(activation.loc[activation[column].idxmax(), "onset_deg"], color="k", lw=lw)
    ax.set(xlabel="arm angle at activation (deg)", ylabel="horizontal head speed v_h (m/s)")
    ax.legend()
    save(
        fig,
        "fig2-7_activation_timing.png",
        f"Figure 2-7: v_h against the activation angle at {TABLE_T:g} N m (thick line: AW optimum, thin: PAW)",
    )

    fig = new_figure(10, 4.5)
    for k, action in enumerate(("AW", "PAW")):
        ax = fig.add_subplot(1, 2, k + 1)
        for criterion, style in (("maximum", "o-"), ("vertical", "s--")):
            x, y = _optima_curve(res, action, criterion, "ball_position_m")
            ax.plot(x, 1000 * y, style, label=criterion)
        ax.set(title=f"({'ab'[k]}) {action}", xlabel="wrist torque T (N m)", ylabel="optimum ball position (mm)")
        ax.legend()
    save(fig, "fig2-8_ball_position_criteria.png", "Figure 2-8: optimum ball position by both criteria")
    return made


# -- comparisons ---------------------------------------------------------------------------------
def compare(
    report: ChapterReport,
    res: SweepResult,
    t22: pd.DataFrame,
    t23: pd.DataFrame,
    activation: pd.DataFrame,
    sens: pd.DataFrame,
    ramp: SweepResult,
    torques: Sequence[float],
) -> None:
    nw_max = res.optimum("NW", "maximum")
    _num(report, "NW v_h, maximum criterion", 47.0741, nw_max["head_speed_m_s"], "m/s", 0.0005 * 47.0741)
    _num(
        report,
        "NW v_h, maximum minus vertical",
        0.0002,
        criteria_difference(res, "NW", None, "head_speed_m_s"),
        "m/s",
        SPEED_DIFF_TOL,
    )
    _num(
        report,
        "NW ball position, maximum minus vertical",
        4.0,
        1000 * criteria_difference(res, "NW", None, "ball_position_m"),
        "mm",
        BALL_DIFF_TOL_MM,
    )

    def largest(action: str, key: str, scale: float = 1.0) -> float:
        return max(abs(criteria_difference(res, action, t, key)) for t in torques) * scale

    _num(
        report,
        "PW largest v_h difference between criteria",
        0.0008,
        largest("PW", "head_speed_m_s"),
        "m/s",
        SPEED_DIFF_TOL,
    )
    _num(
        report,
        "PW largest ball-position difference between criteria",
        8.0,
        largest("PW", "ball_position_m", 1000),
        "mm",
        BALL_DIFF_TOL_MM,
    )
    for action, speed, ball in (("AW", 0.0797, 78.0), ("PAW", 0.0785, 73.0)):
        _num(
            report,
            f"{action} largest v_h difference between criteria",
            speed,
            largest(action, "head_speed_m_s"),
            "m/s",
            SPEED_DIFF_TOL,
        )
        _num(
            report,
            f"{action} largest ball-position difference between criteria",
            ball,
            largest(action, "ball_position_m", 1000),
            "mm",
            1.0,
        )

    for action, gain in (("PW", 1.4), ("AW", 5.6), ("PAW", 6.9)):
        ours = 100 * float(res.optimum(action, "maximum", TABLE_T)["gain_over_NW"])
        _num(
            report, f"{action} gain over NW at {TABLE_T:g} N m", gain, ours, "%", 0.1, "accepted: ±0.1 percentage point"
        )
    paw = res.optimum("PAW", "maximum", TABLE_T)
    _num(
        report,
        f"PAW v_h at {TABLE_T:g} N m",
        50.3454,
        paw["head_speed_m_s"],
        "m/s",
        0.001 * 50.3454,
        "accepted: ±0.1 %",
    )
    for action in ("AW", "PAW"):
        onset = float(res.optimum(action, "maximum", TABLE_T)["onset_deg"])
        _num(
            report, f"{action} optimum activation angle at {TABLE_T:g} N m", 210.0, onset, "deg", 5.0, "'about 210 deg'"
        )
    for action in ("AW", "PAW"):
        angles = [float(res.optimum(action, "maximum", t)["onset_deg"]) for t in torques]
        spread = max(angles) - min(angles)
        _finding(
            report,
            f"{action} optimum activation over T = {min(torques):g}..{max(torques):g} N m",
            "about 210 deg, changing slightly with T",
            f"{min(angles):g}..{max(angles):g} deg",
            spread <= 10 and all(abs(a - 210) <= 10 for a in angles),
        )

    for action, adv, dly in (("AW", -0.8, -0.3), ("PAW", -0.8, -0.2)):
        column = f"{action}_head_speed_m_s"
        table = activation.set_index("onset_deg")[column]
        best = table.max()
        _num(
            report,
            f"{action} activation advanced to {ADVANCED_DEG} deg",
            adv,
            100 * (table[ADVANCED_DEG] / best - 1),
            "%",
            0.2,
            "accepted: ±0.2 percentage point",
        )
        _num(
            report,
            f"{action} activation delayed to {DELAYED_DEG} deg",
            dly,
            100 * (table[DELAYED_DEG] / best - 1),
            "%",
            0.2,
            "accepted: ±0.2 percentage point",
        )

    # Figure 2-2, 2-3, 2-5, 2-8 findings
    order_ok = all(
        res.optimum("PAW", "maximum", t)["head_speed_m_s"]
        > max(res.optimum("PW", "maximum", t)["head_speed_m_s"], res.optimum("AW", "maximum", t)["head_speed_m_s"])
        > res.optimum("NW", "maximum")["head_speed_m_s"]
        for t in torques
    )
    _finding(
        report,
        "Figure 2-2: ordering at every T",
        "PAW highest; every action beats NW",
        "PAW highest; all beat NW" if order_ok else "not so",
        order_ok,
    )
    speeds_rise = all(
        np.all(np.diff(_optima_curve(res, a, "maximum", "head_speed_m_s")[1]) > 0) for a in ("PW", "AW", "PAW")
    )
    _finding(report, "Figure 2-2: larger T, higher v_h", "yes", "yes" if speeds_rise else "no", speeds_rise)
    pw_ball = _optima_curve(res, "PW", "maximum", "ball_position_m")[1]
    paw_ball = _optima_curve(res, "PAW", "maximum", "ball_position_m")[1]
    aw_ball = _optima_curve(res, "AW", "maximum", "ball_position_m")[1]
    ok = bool(np.all(np.diff(pw_ball) > 0) and np.all(paw_ball < pw_ball) and np.all(aw_ball < pw_ball))
    _finding(
        report,
        "Figure 2-3: ball positions",
        "PW's grows with T; PAW's and AW's smaller than PW's",
        "same" if ok else "differs",
        ok,
    )
    needed = -res.locked["holding_torque_Nm"]
    beyond = bool((needed > 30.0).any())
    _finding(report, "Figure 2-5: late releases need more than 30 N m", "yes", "yes" if beyond else "no", beyond)
    fig8 = all(
        np.all(
            _optima_curve(res, a, "maximum", "ball_position_m")[1]
            > _optima_curve(res, a, "vertical", "ball_position_m")[1]
        )
        and np.all(np.diff([criteria_difference(res, a, t, "ball_position_m") for t in torques]) > 0)
        for a in ("AW", "PAW")
    )
    _finding(
        report,
        "Figure 2-8: maximum-criterion ball position",
        "larger than vertical's; the gap grows with T",
        "same" if fig8 else "differs",
        fig8,
    )

    # Tables 2-2 and 2-3
    for table, reference, tol, name in (
        (t22, TABLE_2_2, None, "Table 2-2"),
        (t23, TABLE_2_3, ENERGY_DIFF_TOL_J, "Table 2-3"),
    ):
        for _, row in table.iterrows():
            key = next(k for k, v in ENERGY_ROWS.items() if v[0] == row["quantity"])
            for action in ACTIONS:
                value = reference[action][key]
                accepted = tol if tol is not None else max(ENERGY_TOL_REL * abs(value), ENERGY_TOL_J)
                note = ENERGY_NOTES.get((name, action, key), "")
                _num(report, f"{name}: {row['quantity']}, {action}", value, row[f"{action}_J"], "J", accepted, note)
    eta = {a: float(res.optimum(a, "maximum", TABLE_T)["efficiency"]) for a in ACTIONS}
    ok = all(eta[a] > eta["NW"] for a in ("PW", "AW", "PAW"))
    _finding(
        report,
        "Table 2-2: K4/E enhanced for PW, AW, PAW over NW",
        "yes",
        ", ".join(f"{a} {v:.4f}" for a, v in eta.items()),
        ok,
    )

    # Table 2-4
    for name in PARAMETER_NAMES:
        variant = next((v for v in sens["variant"].unique() if v.startswith(f"{name} ")), None)
        if variant is None:
            continue
        sub = sens[sens["variant"] == variant].set_index("action")
        for k, action in enumerate(ACTIONS):
            _num(
                report,
                f"Table 2-4: {name} +10 %, {action} speed difference",
                TABLE_2_4_SPEED[name][k],
                sub.loc[action, "speed_difference_m_s"],
                "m/s",
                SPEED_DIFF_TOL,
            )
            _num(
                report,
                f"Table 2-4: {name} +10 %, {action} ball difference",
                TABLE_2_4_BALL_MM[name][k],
                sub.loc[action, "ball_difference_mm"],
                "mm",
                BALL_DIFF_TOL_MM,
            )
    params_rows = sens[sens["variant"].str.contains("%")]
    angle_rows = sens[sens["variant"].str.startswith("theta")]
    if len(params_rows):
        _num(
            report,
            "Sensitivity (+10 %): largest v_h change",
            1.2913,
            params_rows["speed_change_m_s"].abs().max(),
            "m/s",
            0.01 * 1.2913,
            "accepted: ±1 %",
        )
        _num(
            report,
            "Sensitivity (+10 %): largest ball-position change",
            78.0,
            params_rows["ball_change_mm"].abs().max(),
            "mm",
            2.0,
        )
        _num(
            report,
            "Sensitivity (+10 %): largest v_h difference between criteria",
            0.0279,
            params_rows["speed_difference_m_s"].abs().max(),
            "m/s",
            SPEED_DIFF_TOL,
        )
    if len(angle_rows):
        _num(
            report,
            "Sensitivity (99 / -99 deg start): largest v_h change",
            1.1746,
            angle_rows["speed_change_m_s"].abs().max(),
            "m/s",
            0.01 * 1.1746,
            "accepted: ±1 %. The text does not say over which actions; ours is the largest over NW..PAW "
            "(NW alone: "
            + f"{abs(float(angle_rows[angle_rows['action'] == 'NW']['speed_change_m_s'].abs().max())):.4f} m/s)",
        )
        _num(
            report,
            "Sensitivity (99 / -99 deg start): largest ball-position change",
            35.0,
            angle_rows["ball_change_mm"].abs().max(),
            "mm",
            2.0,
        )
        _num(
            report,
            "Sensitivity (99 / -99 deg start): largest v_h difference between criteria",
            0.0282,
            angle_rows["speed_difference_m_s"].abs().max(),
            "m/s",
            SPEED_DIFF_TOL,
        )

    # Ramp torque patterns
    ramp_diff = max(abs(criteria_difference(ramp, a, TABLE_T, "head_speed_m_s")) for a in ACTIONS)
    _num(report, "Ramp patterns: largest v_h difference between criteria", 0.0277, ramp_diff, "m/s", 0.001)
    speeds = {a: float(ramp.optimum(a, "maximum", TABLE_T)["head_speed_m_s"]) for a in ACTIONS}
    _finding(
        report,
        "Ramp patterns: PAW gives the highest v_h",
        "yes",
        ", ".join(f"{a} {v:.3f}" for a, v in speeds.items()),
        max(speeds, key=speeds.get) == "PAW",
    )


def run(
    out_dir: Path,
    progress: bool = False,
    torques: Sequence[float] = TORQUES_NM,
    variants: Sequence[str] | None = None,
) -> ChapterReport:
    """The whole Chapter 2 study into ``out_dir``.

    ``torques`` and ``variants`` (labels of :func:`table_2_4_variants`, all by
    default) shrink the study for quick checks; the defaults are the dissertation's.
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    params = load_preset(PRESET)
    assert isinstance(params, RigidParams)
    torques = sorted({float(t) for t in [*torques, TABLE_T]})
    report = ChapterReport("ch2", TITLE)

    res = Chapter2Sweep(params).run(torques=torques, progress=progress, label="Chapter 2 grids")
    all_variants = table_2_4_variants(params)
    chosen = {k: v for k, v in all_variants.items() if variants is None or k in variants}
    sens = sensitivity_table(params, chosen, progress, res)
    ramp = ramp_study(params, progress)
    activation = activation_table(res)
    t22, t23 = table_2_2(res), table_2_3(res)
    convergence = convergence_table(params, res)
    at_default = convergence[convergence["kernel_rtol"] == 1e-10]
    report.notes.append(
        "Kernel optima at 15 N m against the reference solver at rtol 1e-12: largest relative v_h difference "
        f"{float(at_default['relative_difference'].abs().max()):.1e} (requirement: 1e-6); convergence with the "
        "kernel's tolerance in ch2_kernel_convergence."
    )

    report.figures += figures(res, activation, out)
    compare(report, res, t22, t23, activation, sens, ramp, torques)

    original = pd.DataFrame(
        [
            {"parameter": n, "ours": v, "dissertation": TABLE_2_4_ORIGINAL[n], "unit": UNITS[n]}
            for n, v in lumped_values(params).items()
        ]
    )
    for row in original.itertuples():
        _num(
            report,
            f"Table 2-4 original {row.parameter}",
            row.dissertation,
            row.ours,
            row.unit,
            0.00006 * max(1, abs(row.dissertation)),
        )
    table_2_4 = sens.pivot(index="variant", columns="action", values=["speed_difference_m_s", "ball_difference_mm"])
    table_2_4.columns = [f"{a}_{v}" for v, a in table_2_4.columns]
    report.tables.update(
        {
            "ch2_optima": optima_frame(res),
            "table_2_2_energy": t22,
            "table_2_3_criteria_energy_difference": t23,
            "table_2_4_original_values": original,
            "table_2_4_criteria_difference": table_2_4.reset_index(),
            "ch2_sensitivity": sens,
            "ch2_ramp_patterns": optima_frame(ramp),
            "fig2_5_holding_torque": res.locked,
            "fig2_7_activation_timing": activation,
            "ch2_kernel_convergence": convergence,
        }
    )
    atomic_write(out / "ch2_sweep_grid.parquet", lambda tmp: res.grid.to_parquet(tmp, index=False))
    report.decisions += [
        "Grids on whole degrees of arm angle from floor(theta1^n) + 1 (eqs 2-10..2-14); a grid point belongs to a "
        "criterion's grid when its switch comes before that criterion's impact on the swing it branches from.",
        "AW terminations run from onset + 1 deg to below the impact angle of the swing with the torque left on; "
        "'until impact' is the last grid point (termination_deg empty).",
        "PAW onsets run from the release itself (p4 = 0) to below the impact angle of the PW swing released there.",
        "The holding torque reported for PW and PAW is the most negative one between theta1^n and the release, "
        "read at whole degrees and at the release.",
        "Figure 2-7 takes, for each activation angle, the best swing over the other grid variables (AW: "
        "terminations, PAW: releases); advanced/delayed effects are relative to the best activation.",
        "Table 2-4 perturbations scale one of the seven eq 2-20 constants and keep the other six (e.g. FMC + 10 % "
        "moves l2 and lowers J); the head mass and club length stay.",
        "The ramp study uses a shoulder ramp of 110 ms to 110 N m and a wrist torque rising at 93.7 N m/s from "
        "each activation, capped at 15 N m; PW is re-run under the ramp shoulder torque.",
        "Table 2-3's club-head row is the difference of the head's whole kinetic energy m_head |v|^2 / 2 (its "
        "values match that, not K4); Table 2-2's is K4 = m_head v_h^2 / 2 as REFERENCE.md says.",
        "Swings computed by the compiled DOP853 kernel (golfswing.simulation.fast_rigid) at rtol = atol = 1e-10; "
        "every optimum agrees with the reference solve_ivp path to ~1e-9 relative (tests).",
    ]
    report.notes.append(
        f"{res.n_swings} swings in the main grids (both criteria read off each); full grid in "
        "ch2_sweep_grid.parquet (`golfswing sweep --csv` writes it as CSV)."
    )
    return report
