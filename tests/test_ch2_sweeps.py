"""Chapter 2 grid searches: the dissertation's optima at 15 N m, grid structure, sensitivity."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from golfswing.analysis.sensitivity import PARAMETER_NAMES, lumped_values, perturb, with_initial_angles
from golfswing.analysis.sweeps import Chapter2Sweep, SweepResult, wrist_action_of
from golfswing.errors import GolfswingError, ParameterError
from golfswing.reproduction.dissertation import load_chapter_data
from golfswing.simulation.integrate import Tolerances
from golfswing.simulation.swing import simulate_swing

T = 15.0
DISSERTATION = load_chapter_data("ch2").dissertation  # the dissertation's value of a data/ch2.toml result key


@pytest.fixture(scope="module")
def study(lampsa) -> SweepResult:
    return Chapter2Sweep(lampsa).run(torques=[T, 30.0])


def gain(study: SweepResult, action: str, criterion: str = "maximum") -> float:
    return float(study.optimum(action, criterion, T)["gain_over_NW"])


def test_nw_speed_and_the_gains_at_15_Nm(study):
    nw, paw = study.optimum("NW", "maximum"), study.optimum("PAW", "maximum", T)
    assert nw["head_speed_m_s"] == pytest.approx(DISSERTATION("NW_head_speed_m_s"), rel=5e-4)
    for action in ("PW", "AW", "PAW"):
        assert 100 * gain(study, action) == pytest.approx(DISSERTATION(f"{action}_gain_over_NW_pct"), abs=0.1)
    assert paw["head_speed_m_s"] == pytest.approx(DISSERTATION("PAW_head_speed_m_s"), rel=1e-3)


def test_optimum_activation_near_210_deg(study):
    for action in ("AW", "PAW"):
        assert abs(study.optimum(action, "maximum", T)["onset_deg"] - 210.0) <= 3.0
    assert np.isnan(study.optimum("AW", "maximum", T)["termination_deg"])  # best AW keeps the torque to impact


def test_advanced_and_delayed_activation(study):
    grid = study.grid
    grid = grid[(grid["criterion"] == "maximum") & (grid["wrist_torque_Nm"] == T)]
    for action, advanced, delayed in (("AW", -0.008, -0.003), ("PAW", -0.008, -0.002)):
        by_onset = grid[grid["action"] == action].groupby("onset_deg")["head_speed_m_s"].max()
        best = by_onset.max()
        assert by_onset[180] / best - 1 == pytest.approx(advanced, abs=0.002)
        assert by_onset[230] / best - 1 == pytest.approx(delayed, abs=0.002)


def test_criteria_differences(study):
    def diff(action: str, key: str, torque: float | None) -> float:
        return float(study.optimum(action, "maximum", torque)[key] - study.optimum(action, "vertical", torque)[key])

    assert diff("NW", "head_speed_m_s", None) == pytest.approx(
        DISSERTATION("NW_criteria_speed_difference_m_s"), abs=0.0001
    )
    assert 1000 * diff("NW", "ball_position_m", None) == pytest.approx(
        DISSERTATION("NW_criteria_ball_difference_mm"), abs=1.0
    )
    # the largest differences over T, which the dissertation finds at 30 N m
    largest = {a: DISSERTATION(f"{a}_largest_criteria_speed_difference_m_s") for a in ("PW", "AW", "PAW")}
    assert diff("PW", "head_speed_m_s", 30.0) == pytest.approx(largest["PW"], abs=0.0001)
    assert diff("AW", "head_speed_m_s", 30.0) == pytest.approx(largest["AW"], abs=0.0005)
    assert diff("PAW", "head_speed_m_s", 30.0) == pytest.approx(largest["PAW"], abs=0.0005)
    for action in ("AW", "PAW"):
        ball = DISSERTATION(f"{action}_largest_criteria_ball_difference_mm")
        assert 1000 * diff(action, "ball_position_m", 30.0) == pytest.approx(ball, abs=2.0)
    # same order as Table 2-4 at 15 N m (0.020..0.028 m/s, 40..47 mm)
    assert 0.02 <= diff("AW", "head_speed_m_s", T) <= 0.03
    assert 40 <= 1000 * diff("PAW", "ball_position_m", T) <= 48


def test_pw_grid_stops_at_the_torque_limit(study, lampsa):
    runner = Chapter2Sweep(lampsa)
    first = math.floor(runner.natural_release_deg) + 1
    pw = study.grid[(study.grid["action"] == "PW") & (study.grid["wrist_torque_Nm"] == T)]
    releases = sorted(pw["release_deg"].unique())
    limit = math.degrees(runner.torque_limit_angle(T))
    assert releases == list(range(first, math.floor(limit) + 1))
    assert (pw["holding_torque_Nm"] >= -T).all()
    # one degree later needs more than T: the reference refuses it
    with pytest.raises(GolfswingError, match="needs more than 15"):
        simulate_swing(runner.model, wrist_action_of(pd.Series({**pw.iloc[0], "release_deg": releases[-1] + 1})))


def test_aw_grid_covers_onsets_and_terminations(study):
    aw = study.grid[(study.grid["action"] == "AW") & (study.grid["wrist_torque_Nm"] == T)]
    ended = aw.dropna(subset=["termination_deg"])
    assert (ended["termination_deg"] > ended["onset_deg"]).all()
    # terminations end before the impact of the swing they branch from
    assert (np.radians(ended["termination_deg"]) < np.radians(ended["impact_arm_angle_deg"]) + 1e-12).all()
    per_onset = ended[ended["criterion"] == "maximum"].groupby("onset_deg")["termination_deg"].agg(["min", "count"])
    assert (per_onset["min"] == per_onset.index + 1).all()
    assert (per_onset["count"] > 0).all()
    assert np.isfinite(study.grid["head_speed_m_s"]).all()


def test_optima_agree_with_the_reference_solver(study):
    rows = study.optima[study.optima["wrist_torque_Nm"].isin([0.0, T])]
    for _, row in rows.iterrows():
        ref = simulate_swing(
            study.model, wrist_action_of(row), study.shoulder, str(row["criterion"]), Tolerances(1e-12, 1e-12)
        )
        # measured worst over these optima: 4.0e-11, 2.4e-10 m, 9.3e-11 and 5.8e-8 J (of about 430 J)
        assert ref.head_speed == pytest.approx(row["head_speed_m_s"], rel=3e-10)
        assert ref.ball_position == pytest.approx(row["ball_position_m"], abs=2e-9)
        assert ref.energy.total_work_J == pytest.approx(row["total_work_J"], rel=1e-9)
        assert abs(row["energy_balance_residual_J"]) < 3e-7


def test_energy_table_2_2_nw(study):
    nw = study.optimum("NW", "maximum")
    for row, column in (("shoulder", "shoulder_work_J"), ("gravity", "gravity_work_J"), ("arm", "arm_kinetic_J")):
        assert nw[column] == pytest.approx(DISSERTATION(f"table_2_2_{row}_NW"), abs=0.5)
    paw = study.optimum("PAW", "maximum", T)
    assert paw["wrist_work_J"] == pytest.approx(DISSERTATION("table_2_2_wrist_PAW"), abs=0.1)


@pytest.mark.parametrize("name", PARAMETER_NAMES)
def test_perturb_changes_one_lumped_constant(lampsa, name):
    before = lumped_values(lampsa)
    after = lumped_values(perturb(lampsa, name, 1.1))
    for key in before:
        expected = before[key] * (1.1 if key == name else 1.0)
        assert after[key] == pytest.approx(expected, rel=1e-12)


def test_perturb_rejects_unknown_names(lampsa):
    with pytest.raises(ParameterError, match="XYZ"):
        perturb(lampsa, "XYZ")


def test_table_2_4_sma_row(lampsa):
    res = Chapter2Sweep(perturb(lampsa, "SMA")).run(actions=["AW", "PAW"], torques=[T])
    for action in ("AW", "PAW"):
        speed = DISSERTATION(f"table_2_4_SMA_{action}_speed_difference_m_s")
        ball = DISSERTATION(f"table_2_4_SMA_{action}_ball_difference_mm")
        best_max, best_vert = res.optimum(action, "maximum", T), res.optimum(action, "vertical", T)
        assert best_max["head_speed_m_s"] - best_vert["head_speed_m_s"] == pytest.approx(speed, abs=0.0001)
        assert 1000 * (best_max["ball_position_m"] - best_vert["ball_position_m"]) == pytest.approx(ball, abs=1.0)


def test_initial_angle_variant_starts_where_asked(lampsa):
    runner = Chapter2Sweep(with_initial_angles(lampsa, wrist_angle_deg=-99.0))
    assert math.degrees(runner.fast.y_start[1]) == pytest.approx(-99.0, abs=1e-12)


def test_the_nw_run_is_the_natural_release_swing_recorded_at_whole_degrees(lampsa):
    from golfswing.actuation.profiles import Constant
    from golfswing.actuation.wrist import NaturalRelease
    from golfswing.models import RigidDoublePendulum
    from golfswing.simulation.fast_rigid import MAXIMUM, head_kinematics

    sweep = Chapter2Sweep(lampsa, workers=1)
    run = sweep.nw_run()
    recorded = np.flatnonzero(np.isfinite(run.record_t))
    assert np.allclose(np.degrees(run.record_y[recorded, 0]), recorded, atol=1e-9)
    reference = simulate_swing(RigidDoublePendulum(lampsa), NaturalRelease(), Constant(110.0), "maximum")
    head_speed = head_kinematics(sweep.fast.coef, run.impact_y[MAXIMUM])[0]
    assert head_speed == pytest.approx(reference.head_speed, rel=2e-12)  # measured 1.6e-13


def test_bad_sweep_inputs(lampsa):
    with pytest.raises(GolfswingError, match="XW"):
        Chapter2Sweep(lampsa).run(actions=["XW"])
    with pytest.raises(GolfswingError, match="-5"):
        Chapter2Sweep(lampsa).run(torques=[-5.0])


def test_grid_exports_are_whole(study, tmp_path):
    paths = study.write(tmp_path, stem="s")
    names = sorted(p.name for p in paths)
    assert names == ["s_grid.csv", "s_grid.parquet", "s_optima.csv", "s_optima.parquet"]
    back = pd.read_parquet(tmp_path / "s_grid.parquet")
    assert len(back) == len(study.grid)
    assert not list(tmp_path.glob(".*"))  # no temporary leftovers
