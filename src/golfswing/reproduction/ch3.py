"""Chapter 3: wrist action in the flexible-shaft model (Figures 3-7..3-11, the EI study).

The golfers are the dissertation's subjects A and B as identified by
:mod:`golfswing.reproduction.subjects` from the few numbers the text prints
about them (the shipped presets ``subject-a``, ``subject-b``; the fit itself
is not rerun here).  Each swings its own negative wrist torque and the
neutral and positive actions from alpha = 210 deg (a linear rise to 0 or
+8 N m), at EI = 33.78 N m^2 and 20, 50, 70 N m^2.  In ``data/ch3.toml`` the
numbers the identification used are ``role = "fitted"`` and every other
number is ``role = "predicted"``.  The subject-like ``driver`` golfer of the
first version of this study stays as a labelled extra.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
from tqdm import tqdm

from golfswing.actuation.wrist import ActiveWrist, WristTorque
from golfswing.api import simulate
from golfswing.models.flexible import FlexibleSwingModel
from golfswing.params.flexible import FlexibleParams
from golfswing.params.presets import load_preset
from golfswing.reproduction.dissertation import DissertationDataError, compare_with_dissertation, load_chapter_data
from golfswing.reproduction.report import ChapterReport, Figure
from golfswing.simulation.result import SwingResult
from golfswing.visualisation.modes import plot_modes
from golfswing.visualisation.style import new_figure, save_figure

TITLE = "Wrist action in the flexible-shaft swing model"

ONSET_DEG = 210.0  # optimal timing of Jorgensen, Sprigings & Neal and Chapter 2
PEAK_NM = 8.0
# The dissertation gives the rise (0 -> 8 N m, linear in time) but not its rate.  Chapter 2's
# ramp pattern rises at 93.7 N m/s; at that rate 8 N m is reached 85 ms after the onset, just
# before the neutral swing's impact (92 ms after the onset with the driver preset).
SLOPE_NM_S = 93.7
ACTIONS = {"negative": -PEAK_NM, "neutral": 0.0, "positive": PEAK_NM}
REFERENCE_EI = 33.78
EI_VALUES = (20.0, REFERENCE_EI, 50.0, 70.0)
PRESET = "driver"  # the subject-like extra golfer (and the report's animation)
SUBJECTS = ("A", "B")


def wrist_action(name: str) -> ActiveWrist:
    """Chapter 3's negative / neutral / positive wrist torque from alpha = 210 deg."""
    return ActiveWrist(WristTorque(ACTIONS[name], SLOPE_NM_S), onset_deg=ONSET_DEG)


@dataclass(frozen=True)
class Case:
    action: str
    flexural_rigidity_N_m2: float
    result: SwingResult
    golfer: str = "driver"  # "driver", "subject A" or "subject B"

    def row(self) -> dict[str, object]:
        e, shaft = self.result.energy, self.result.extras["shaft"]
        return {
            "golfer": self.golfer,
            "action": self.action,
            "EI_N_m2": self.flexural_rigidity_N_m2,
            "head_speed_m_s": self.result.head_speed,
            "ball_position_m": self.result.ball_position,
            "impact_time_s": self.result.impact.time_s,
            "release_arm_angle_deg": self.result.release.arm_angle_deg if self.result.release else np.nan,
            "total_work_J": e.total_work_J,
            "shoulder_work_J": e.shoulder_work_J,
            "wrist_work_J": e.wrist_work_J,
            "gravity_work_J": e.gravity_work_J,
            "head_kinetic_horizontal_J": e.head_kinetic_horizontal_J,
            "efficiency": e.efficiency,
            "strain_energy_J": shaft["strain_energy_J"],
            "strain_energy_change_J": shaft["strain_energy_change_J"],
            "tip_deflection_m": shaft["tip_deflection_m"],
            "dissipated_J": e.dissipated_J,
            "balance_residual_J": e.balance_residual_J,
        }


def run_cases(params: FlexibleParams, progress: bool = False) -> list[Case]:
    """Every wrist action at every EI for the subject-like driver golfer (the extra)."""
    jobs = [(a, ei) for ei in EI_VALUES for a in ACTIONS]
    cases = []
    for action, ei in tqdm(jobs, desc="ch3 driver swings", disable=not progress):
        swing = simulate(params.with_changes(shaft={"flexural_rigidity_N_m2": ei}), wrist=wrist_action(action))
        cases.append(Case(action, ei, swing))
    return cases


def run_subject_cases(progress: bool = False) -> list[Case]:
    """Every action (the subject's own negative, neutral, positive) at every EI for subjects A and B."""
    from golfswing.reproduction.subjects import shipped_subject

    jobs = [(name, ei, a) for name in SUBJECTS for ei in EI_VALUES for a in ACTIONS]
    golfers = {name: shipped_subject(name) for name in SUBJECTS}
    cases = []
    for name, ei, action in tqdm(jobs, desc="ch3 subject swings", disable=not progress):
        params, torques = golfers[name]
        swing = simulate(params.with_changes(shaft={"flexural_rigidity_N_m2": ei}), wrist=torques.action(action))
        cases.append(Case(action, ei, swing, f"subject {name}"))
    return cases


def mode_convergence(params: FlexibleParams) -> pd.DataFrame:
    """Results with 1, 2 and 3 shaft modes (the reference club, neutral and positive actions)."""
    rows = []
    damping = params.shaft.modal_damping_N_s_m
    for m in (1, 2, 3):
        p = params.with_changes(shaft={"n_modes": m, "modal_damping_N_s_m": damping[:m]})
        for action in ("neutral", "positive"):
            swing = simulate(p, wrist=wrist_action(action))
            shaft = swing.extras["shaft"]
            rows.append(
                {
                    "n_modes": m,
                    "action": action,
                    "modes_hz": ", ".join(f"{f:.2f}" for f in shaft["modes_hz"]),
                    "head_speed_m_s": swing.head_speed,
                    "ball_position_m": swing.ball_position,
                    "tip_deflection_m": shaft["tip_deflection_m"],
                    "strain_energy_change_J": shaft["strain_energy_change_J"],
                    "efficiency": swing.energy.efficiency,
                }
            )
    return pd.DataFrame(rows)


def _bar_figure(
    table: pd.DataFrame,
    column: str,
    ylabel: str,
    title: str,
    path: Path,
    printed: dict[str, dict[str, float]] | None = None,
) -> None:
    """Bars by action and EI, one panel per golfer in ``table``; the dissertation's printed values as diamonds."""
    golfers = list(dict.fromkeys(table["golfer"]))
    fig = new_figure(4.2 * len(golfers) + 1.0, 4.5)
    axes = np.atleast_1d(fig.subplots(1, len(golfers), sharey=True))
    width = 0.8 / len(EI_VALUES)
    for ax, golfer in zip(axes, golfers):
        own = table[table["golfer"] == golfer]
        for k, ei in enumerate(EI_VALUES):
            sub = own[own["EI_N_m2"] == ei].set_index("action").loc[list(ACTIONS)]
            x = np.arange(len(ACTIONS)) + (k - (len(EI_VALUES) - 1) / 2) * width
            ax.bar(x, sub[column], width, label=f"EI = {ei:g} N m^2", edgecolor="k", lw=0.4)
        marks = (printed or {}).get(golfer, {})
        if marks:
            x = [list(ACTIONS).index(a) for a in marks]
            ax.plot(x, list(marks.values()), "D", color="k", ms=7, label="dissertation (printed or implied)")
        ax.set_xticks(np.arange(len(ACTIONS)), list(ACTIONS))
        ax.set_title(golfer)
        ax.axhline(0.0, color="0.6", lw=0.8)
    axes[0].set_ylabel(ylabel)
    values = table[column]
    if values.min() > 0:
        span = values.max() - values.min()
        axes[0].set_ylim(values.min() - 0.6 * span - 1e-9, values.max() + 0.3 * span + 1e-9)
    axes[-1].legend(fontsize=7)
    fig.suptitle(title)
    save_figure(fig, path)


def _history_figure(cases: list[Case], path: Path) -> None:
    fig = new_figure(10.0, 9.0)
    axes = fig.subplots(3, 2)
    columns = [
        ("head_vx_m_s", "horizontal head speed v_h (m/s)", "eq 3-34"),
        ("shoulder_torque_Nm", "shoulder torque (N m)", "fitted profile"),
        ("tip_deflection_m", "tip deflection y_c (mm)", "eq 3-33"),
        ("strain_energy_J", "bending strain energy U31 (J)", "eq 3-9"),
        ("wrist_torque_Nm", "wrist torque (N m; holding while locked)", ""),
        ("arm_angle_rad", "arm angle alpha (deg)", ""),
    ]
    scale = {"tip_deflection_m": 1000.0, "arm_angle_rad": 180.0 / np.pi}
    styles = {"negative": ":", "neutral": "--", "positive": "-"}
    colours = {"subject A": "C0", "subject B": "C3"}
    for case in cases:
        if case.flexural_rigidity_N_m2 != REFERENCE_EI or case.golfer not in colours:
            continue
        h = case.result.history
        for ax, (column, _, _) in zip(axes.flat, columns):
            ax.plot(
                h["time_s"],
                scale.get(column, 1.0) * h[column],
                styles[case.action],
                color=colours[case.golfer],
                label=f"{case.golfer}, {case.action}",
            )
    for ax, (_, label, eq) in zip(axes.flat, columns):
        ax.set_ylabel(label)
        ax.set_xlabel("time (s)")
        if eq:
            ax.set_title(eq, fontsize=8)
    axes[0, 0].legend(fontsize=7)
    fig.suptitle(f"subjects A and B, EI = {REFERENCE_EI} N m^2: their own negative action, neutral and positive")
    save_figure(fig, path)


def _golfer_results(ref: pd.DataFrame, prefix: str) -> dict[str, object]:
    """The numbers and findings of one golfer at the reference EI (``ref`` indexed by action)."""
    speed = ref["head_speed_m_s"].to_dict()
    work = ref["total_work_J"].to_dict()
    eta = ref["efficiency"].to_dict()
    strain = ref["strain_energy_change_J"].to_dict()
    return {
        f"{prefix}order_head_speed": _order_text(speed),
        f"{prefix}gain_positive_vs_negative_pct": 100 * (speed["positive"] / speed["negative"] - 1),
        f"{prefix}gain_neutral_vs_negative_pct": 100 * (speed["neutral"] / speed["negative"] - 1),
        f"{prefix}gain_positive_vs_neutral_pct": 100 * (speed["positive"] / speed["neutral"] - 1),
        f"{prefix}head_speed_positive_m_s": speed["positive"],
        f"{prefix}head_speed_negative_m_s": speed["negative"],
        f"{prefix}downswing_ms": 1000 * float(ref.loc["negative", "impact_time_s"]),
        f"{prefix}order_ball_position": _order_text(ref["ball_position_m"].to_dict()),
        f"{prefix}order_total_work": _order_text(work),
        f"{prefix}largest_efficiency_action": max(eta, key=eta.get),
        f"{prefix}efficiency_positive_pct": 100 * eta["positive"],
        f"{prefix}strain_energy_change_negative_J": strain["negative"],
        f"{prefix}strain_energy_change_neutral_J": strain["neutral"],
        f"{prefix}strain_energy_change_positive_J": strain["positive"],
        f"{prefix}neutral_releases_more_strain_energy": strain["neutral"] < strain["positive"],
        f"{prefix}negative_absorbs_strain_energy": strain["negative"] > 0,
        f"{prefix}released_strain_share_neutral_pct": 100 * -strain["neutral"] / work["neutral"],
    }


def _ei_spread(table: pd.DataFrame) -> tuple[float, float]:
    """Largest spread (max - min over the four clubs) of v_h (m/s) and ball position (mm), over golfers and actions."""
    groups = table.groupby(["golfer", "action"])
    speed = groups["head_speed_m_s"].agg(lambda s: s.max() - s.min())
    ball = groups["ball_position_m"].agg(lambda s: s.max() - s.min())
    return float(speed.max()), 1000 * float(ball.max())


def results(table: pd.DataFrame) -> dict[str, object]:
    """Chapter 3's numbers and findings under the keys of data/ch3.toml (``table``: :meth:`Case.row` rows)."""
    from golfswing.reproduction.subjects import implied_negative_head_speeds

    out: dict[str, object] = {}
    driver = table[table["golfer"] == "driver"]
    if len(driver):  # the extra golfer's keys carry no prefix (the first version of this study)
        out.update(_golfer_results(driver[driver["EI_N_m2"] == REFERENCE_EI].set_index("action"), ""))
        out["ei_largest_head_speed_change_m_s"], out["ei_largest_ball_change_mm"] = _ei_spread(driver)
    subjects = table[table["golfer"].str.startswith("subject")]
    for golfer, own in subjects.groupby("golfer"):
        prefix = f"subject_{str(golfer)[-1].lower()}_"
        out.update(_golfer_results(own[own["EI_N_m2"] == REFERENCE_EI].set_index("action"), prefix))
    if len(subjects):
        out["subjects_ei_largest_head_speed_change_m_s"], out["subjects_ei_largest_ball_change_mm"] = _ei_spread(
            subjects
        )
        out.update(implied_negative_head_speeds())
    return out


def _printed(column: str) -> dict[str, dict[str, float]]:
    """The dissertation's values of a figure's quantity for subjects A and B, printed or implied by printed gains."""
    from golfswing.reproduction.subjects import implied_negative_head_speeds

    data = load_chapter_data("ch3")
    out: dict[str, dict[str, float]] = {}
    implied = implied_negative_head_speeds(data)
    for name in SUBJECTS:
        p = f"subject_{name.lower()}_"
        if column == "head_speed_m_s":
            negative = implied[f"{p}head_speed_negative_implied_m_s"]
            neutral = negative * (1 + float(data.dissertation(f"{p}gain_neutral_vs_negative_pct")) / 100)
            positive = float(data.dissertation(f"{p}head_speed_positive_m_s"))
            out[f"subject {name}"] = {"negative": negative, "neutral": neutral, "positive": positive}
        elif column == "efficiency":
            out[f"subject {name}"] = {"positive": float(data.dissertation(f"{p}efficiency_positive_pct")) / 100}
        elif column == "strain_energy_change_J":
            marks = {a: f"{p}strain_energy_change_{a}_J" for a in ACTIONS}
            found = {}
            for action, key in marks.items():
                try:
                    found[action] = float(data.dissertation(key))
                except DissertationDataError:
                    continue  # B's negative strain energy is not printed
            out[f"subject {name}"] = found
        elif column == "total_work_J":  # the neutral release divided by its printed share
            released = -float(data.dissertation(f"{p}strain_energy_change_neutral_J"))
            share = float(data.dissertation(f"{p}released_strain_share_neutral_pct")) / 100
            out[f"subject {name}"] = {"neutral": released / share}
    return out


def subject_fit_table() -> pd.DataFrame:
    """The shipped identification of subjects A and B: parameters with their standard errors (the fit record)."""
    from golfswing.reproduction.subjects import fit_record

    rows = []
    for name, entry in fit_record()["subject"].items():
        for parameter, p in entry["parameters"].items():
            rows.append(
                {
                    "subject": name,
                    "parameter": parameter,
                    "unit": p["unit"],
                    "value": p["value"],
                    "standard_error": p["standard_error"],
                    "fitted": True,
                }
            )
        for parameter, value in entry["fixed"].items():
            rows.append({"subject": name, "parameter": parameter, "unit": "N m", "value": value, "fitted": False})
    return pd.DataFrame(rows)


def run(out_dir: Path, progress: bool = False) -> ChapterReport:
    """Run the Chapter 3 study and write its figures into ``out_dir``."""
    from golfswing.reproduction.subjects import INITIAL_SHOULDER_TORQUE_NM, shipped_subject

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    params = load_preset(PRESET)
    assert isinstance(params, FlexibleParams)
    subject_cases = run_subject_cases(progress)
    driver_cases = run_cases(params, progress)
    table = pd.DataFrame([c.row() for c in subject_cases + driver_cases])
    subjects = table[table["golfer"] != "driver"]

    report = ChapterReport("ch3", TITLE)
    figures = [
        ("head_speed_m_s", "maximum horizontal head speed v_h (m/s)", "Figure 3-7: head speed at impact"),
        ("ball_position_m", "optimum ball position (m)", "Figure 3-8: optimum ball position"),
        ("total_work_J", "total work E (J)", "Figure 3-9: total work"),
        ("efficiency", "efficiency eta = K4 / E", "Figure 3-10: efficiency index"),
        (
            "strain_energy_change_J",
            "strain energy at impact minus initial (J)",
            "Figure 3-11: 'absorbed' (> 0) or 'released' (< 0) strain energy",
        ),
    ]
    for k, (column, ylabel, caption) in enumerate(figures, start=7):
        name = f"fig3-{k}.png"
        _bar_figure(subjects, column, ylabel, caption, out_dir / name, _printed(column))
        report.figures.append(Figure(name, f"{caption}, subjects A and B by wrist action and EI"))
    _history_figure(subject_cases, out_dir / "ch3-histories.png")
    report.figures.append(Figure("ch3-histories.png", "time histories of subjects A and B (EI = 33.78)"))
    _bar_figure(
        table[table["golfer"] == "driver"],
        "head_speed_m_s",
        "maximum horizontal head speed v_h (m/s)",
        "the subject-like driver golfer (extra)",
        out_dir / "ch3-driver-extra.png",
    )
    report.figures.append(Figure("ch3-driver-extra.png", "extra: the subject-like driver golfer's head speeds"))
    subject_a, _ = shipped_subject("A")
    model = FlexibleSwingModel(subject_a, n_modes=3)
    save_figure(plot_modes(model.modes), out_dir / "ch3-modes.png")
    report.figures.append(Figure("ch3-modes.png", "first three bending modes of the club (351 g, 110 cm, EI 33.78)"))

    report.comparisons += compare_with_dissertation(load_chapter_data("ch3"), results(table))
    report.tables["ch3_swings"] = table
    report.tables["ch3_subject_fits"] = subject_fit_table()
    report.tables["ch3_mode_convergence"] = mode_convergence(subject_a)
    report.decisions += [
        "Subjects A and B are identified from the text (golfswing.reproduction.subjects, docs/subjects.md): a "
        "piecewise-linear shoulder torque (peak and end; Chapter 5's trapezoid proportions) and, for A, the size of "
        "its negative wrist torque, fitted by least squares to the rows marked 'fitted', all results of the "
        "subject's own negative swing. Every other row is a prediction of the shipped presets subject-a, "
        "subject-b; the fit is not rerun here.",
        "The subjects' own wrist action: held until the natural release, free, then from alpha = 210 deg a linear "
        f"fall to -N over {1000 * PEAK_NM / SLOPE_NM_S:.1f} ms (the positive action's rise, mirrored); N fitted to "
        "A's +1.06 J, B's N = 8 N m (REFERENCE.md's mirror image: no printed number identifies it).",
        f"The shaft starts bent as the initial shoulder torque holds it (preload_shaft). That initial torque is not "
        f"fitted (no fitted number pins it): it is the driver preset's {INITIAL_SHOULDER_TORQUE_NM:g} N m, so both "
        "subjects start from that preset's state (0.50 J of strain energy), and the neutral action's release is a "
        "prediction.",
        "Arm (Lampsa's, Table 2-1), club (351 g, 110 cm, EI 33.78 N m^2), plane 60 deg and start angles are the "
        "driver preset's; the dissertation's arm values (from Ae et al.'s formula) and start angles are not printed.",
        f"Neutral and positive actions: a linear rise from 0 at {SLOPE_NM_S} N m/s (Chapter 2's ramp rate) to "
        f"0 or +{PEAK_NM:g} N m from alpha = {ONSET_DEG:g} deg; the dissertation gives the rise but not its rate.",
        "Impact by the maximum criterion (eq 3-35) located as a root on the continuous solution.",
        "The subject-like driver golfer of the first version stays as a labelled extra (rows 'driver (extra)').",
    ]
    report.notes += [
        "Fitted rows show that the identification reproduces its targets when the shipped presets are simulated "
        "on the ordinary path; predicted rows are the test of the identified golfers.",
        "The gain positive vs negative and the positive v_h are one prediction (the negative v_h is fitted); the "
        "gain positive vs neutral follows from the other two gains.",
    ]
    return report


def _order_text(values: dict[str, float]) -> str:
    return " > ".join(sorted(values, key=values.get, reverse=True))
