"""Beyond the dissertation: the shipped design studies, sampled so the report stays quick.

``shaft-fitting`` swings golfers drawn from a documented population with
drivers of EI = 20..70 N m^2 (flexible model, NW) and finds per golfer the EI
that maximises head speed and the *knee*, the softest EI within 0.1 % of it;
``wrist-strategy`` finds per golfer the best PW, AW and PAW timing of the
Chapter 2 sweep (T = 15 N m) and its gain over NW.  The full studies are one
command each (``golfswing study shaft-fitting --out DIR``); here they run on
the first few golfers of the same population (``--sample``).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from golfswing.analysis.study import StudyResult, run_study
from golfswing.analysis.study.evaluate import evaluate_row
from golfswing.reproduction.dissertation import compare_with_dissertation, load_chapter_data
from golfswing.reproduction.report import ChapterReport, Figure

TITLE = "Beyond the dissertation: studies"
SHAFT_GOLFERS = 12
WRIST_GOLFERS = 16
REFERENCE_EI = 35.0  # the grid value nearest the driver preset's 33.78 N m^2
LAMPSA_GOLFER = {"golfer.arm_mass_kg": 7.312, "golfer.arm_length_m": 0.615, "golfer.shoulder_torque_Nm": 110.0}


def results(shaft: StudyResult, wrist: StudyResult) -> dict[str, Any]:
    """The numbers ``data/studies.toml`` reads, from the two sampled studies and Lampsa's golfer."""
    frame = shaft.frame[shaft.frame["error"] == ""]
    at_reference = frame[np.isclose(frame["shaft.flexural_rigidity_N_m2"], REFERENCE_EI)]
    best = shaft.best
    out: dict[str, Any] = {
        "shaft_golfers": len(best),
        "population_median_head_speed_m_s": float(at_reference["head_speed_m_s"].median()),
        "ei_gain_median_m_s": float(best["spread_head_speed_m_s"].median()),
        "ei_gain_p5_m_s": float(best["spread_head_speed_m_s"].quantile(0.05)),
        "ei_gain_p95_m_s": float(best["spread_head_speed_m_s"].quantile(0.95)),
        "fraction_at_stiffest_pct": 100 * float(best["at_upper_edge"].mean()),
    }
    analysis = wrist.analysis["wrist"]
    chosen = analysis["chosen"]
    out["wrist_golfers"] = sum(chosen.values())
    out["best_action"] = next(iter(chosen)) if len(chosen) == 1 else "mixed"
    out["best_action_counts"] = ", ".join(f"{k} for {v}" for k, v in chosen.items())
    for action in ("PW", "AW", "PAW"):
        gains = analysis[f"sweep_{action}_gain_over_NW"]
        out |= {f"{action}_gain_{k}_pct": 100 * gains[k] for k in ("median", "p5", "p95")}
    lampsa = evaluate_row(wrist.spec, wrist.spec.base_params(), LAMPSA_GOLFER)
    out["lampsa_PAW_gain_pct"] = 100 * lampsa["gain_over_NW"]
    out["lampsa_PAW_head_speed_m_s"] = lampsa["head_speed_m_s"]
    return out


def _carry_note(best: dict[str, Any]) -> list[str]:
    by = best.get("by_carry_m")
    if not by:
        return []
    return [
        f"By carry (the shot of golfswing.simulation.shot: the driver's face, the default ball, still air) the "
        f"fastest EI is not always the longest: the EI of the longest carry has median "
        f"{by['best_flexural_rigidity_N_m2']['median']:.1f} N m^2 and is the stiffest for "
        f"{100 * by['fraction_at_upper_edge']:.0f} % of golfers; carry gained over the EI range: median "
        f"{by['spread_carry_m']['median']:.1f} m."
    ]


def _notes(shaft: StudyResult, wrist: StudyResult) -> list[str]:
    best = shaft.analysis["best"]
    regression = best["knee_flexural_rigidity_N_m2_regression"]
    knee = best["knee_flexural_rigidity_N_m2"]
    moves = ", ".join(f"{k.split('.', 1)[1]} {v:+.2f}" for k, v in regression.get("per_sd", {}).items())
    gain = wrist.analysis["wrist"]["gain_over_NW_regression"]
    gain_moves = ", ".join(f"{k.split('.', 1)[1]} {100 * v:+.2f}" for k, v in gain.get("per_sd", {}).items())
    notes = [
        f"shaft-fitting ({best['groups']} golfers x 11 EI): head speed rises with EI for "
        f"{100 * best['fraction_at_upper_edge']:.0f} % of golfers, so the fastest shaft is the stiffest of the range; "
        f"the knee EI (the softest within 0.1 % of the fastest) has median {knee['median']:.1f} N m^2 "
        f"(5-95 %: {knee['p5']:.1f}-{knee['p95']:.1f}) and moves per SD of each golfer factor by (N m^2): {moves} "
        f"(R^2 = {regression.get('r2', float('nan')):.2f}): stronger golfers need stiffer shafts before the gain "
        "levels off.",
        *_carry_note(best),
        f"wrist-strategy: the re-simulated gain of the best timing over NW moves per SD of each golfer factor by "
        f"(percentage points) {gain_moves} (R^2 = {gain.get('r2', float('nan')):.2f}). The optimal-control wrist "
        "torque joins this study as the action 'optimal' (docs/optimal-control.md).",
    ]
    for result in (shaft, wrist):
        d = result.to_dict()
        rate = d["swings_per_s"]
        notes.append(
            f"{d['study']}: {d['swings']} swings ({d['failed']} failed) in {d['time_s']:.1f} s on the "
            f"{d['engine']['name']} engine with {d['engine']['workers']} workers"
            + (f" ({rate:.1f} swings/s)" if rate else " (reused)")
            + f"; backend {', '.join(d['backends'])}. The whole study: golfswing study {d['study']} --out DIR."
        )
    return notes


def run(out_dir: Path, progress: bool = False) -> ChapterReport:
    """Both shipped studies on their first golfers, into ``out_dir/runs``, with figures and tables."""
    out = Path(out_dir)
    report = ChapterReport("studies", TITLE)
    shaft = run_study("shaft-fitting", out / "runs" / "shaft-fitting", sample=SHAFT_GOLFERS, progress=progress)
    wrist = run_study("wrist-strategy", out / "runs" / "wrist-strategy", sample=WRIST_GOLFERS, progress=progress)
    report.comparisons += compare_with_dissertation(load_chapter_data("studies"), results(shaft, wrist))
    report.notes += _notes(shaft, wrist)
    shaft.plot(out / "study_shaft_fitting.png")
    wrist.plot(out / "study_wrist_strategy.png")
    report.figures += [
        Figure(
            "study_shaft_fitting.png",
            "shaft-fitting: knee EI against shoulder torque (colour: arm mass); v_h gained between the softest "
            "and the fastest EI; v_h against EI for five golfers",
        ),
        Figure(
            "study_wrist_strategy.png",
            "wrist-strategy: gains of PW, AW and PAW over NW across the population (Chapter 2 sweep); the chosen "
            "action's re-simulated gain against shoulder torque",
        ),
    ]
    report.tables["shaft_fitting_best"] = shaft.best.drop(columns=["at_lower_edge"]).round(5)
    ok = wrist.frame[wrist.frame["error"] == ""]
    report.tables["wrist_strategy_golfers"] = pd.DataFrame(ok[WRIST_COLUMNS]).round(5)
    report.decisions += [
        "The golfer population (arm mass, arm length, shoulder torque) is documented with its sources in "
        "docs/studies.md and in the shipped spec files; the arm's centre of mass and inertia scale with its "
        "mass and length.",
        "The knee (the softest EI within 0.1 % of the fastest) answers 'how stiff is stiff enough' where head "
        "speed keeps rising with EI.",
        "Flexible golfers' wrist timing comes from the Chapter 2 sweep on the rigid club of the same mass "
        "distribution (FlexibleParams.rigid_equivalent()); wrist-strategy runs the rigid Lampsa driver itself.",
    ]
    return report


WRIST_COLUMNS = [
    "golfer",
    "golfer.arm_mass_kg",
    "golfer.arm_length_m",
    "golfer.shoulder_torque_Nm",
    "wrist_action",
    "release_deg",
    "onset_deg",
    "nw_head_speed_m_s",
    "head_speed_m_s",
    "gain_over_NW",
]
