"""The stance-center criterion in the optimizer (issue 11.5): impact where the head passes X = 0 below the shoulder
(Chapter 5), on the rigid lampsa-driver problem; the grid of the same criterion as the floor, the re-simulated
impact the same one."""

from __future__ import annotations

import math

import numpy as np
import pytest

from golfswing import optimize, simulate
from golfswing.errors import ParameterError

T15 = 15.0


@pytest.fixture(scope="module")
def best_stance():
    return optimize(preset="lampsa-driver", wrist_torque_max_Nm=T15, criterion="stance-center")


def test_the_stance_center_optimum_beats_every_grid_swing_of_that_criterion(best_stance):
    grid = best_stance.baseline
    assert set(grid.head_speeds_m_s) == {"NW", "PW", "AW", "PAW"}
    assert "whole degrees" in grid.note  # the ordinary-path grid: the Chapter 2 sweeps locate no stance centre
    for action, row in grid.rows.items():
        assert abs(row["ball_position_m"]) < 1e-9, action  # every grid swing is judged at X = 0 as well
        assert best_stance.head_speed >= grid.head_speeds_m_s[action], action
    assert best_stance.head_speed > grid.head_speeds_m_s["PAW"] * (1 + 1e-3)
    # an earlier impact than the maximum of v_h: the stance centre comes first on the same swings
    assert grid.head_speeds_m_s["NW"] < simulate(preset="lampsa-driver").head_speed


def test_the_re_simulated_impact_is_the_same_crossing_of_the_stance_center(best_stance):
    v = best_stance.verification
    assert v.agrees and abs(v.relative_difference) <= 1e-4
    assert v.swing.impact.time_s == pytest.approx(best_stance.impact_time, abs=1e-4)
    assert abs(v.swing.impact.ball_position_m) < 1e-9 and abs(best_stance.ball_position) < 1e-6
    assert all(value <= 1e-6 for value in v.violations.values()), v.violations
    # the head comes from behind the stance centre (its polar angle about the shoulder below pi/2 until impact)
    h = v.swing.sample(1e-3)
    angle = np.arctan2(-h["head_y_m"], -h["head_x_m"])
    assert angle[:-1].max() < 0.5 * math.pi and h["head_y_m"][-1] < 0 and h["head_vx_m_s"][-1] > 0
    assert np.diff(angle).min() >= 0.0  # the head swings round monotonically: no X = 0 crossing passed on the way


def test_its_switch_from_minus_t_to_plus_t_is_optimal_on_the_ordinary_path_by_that_criterion(best_stance):
    """Lock, -T, +T as under the maximum criterion; the switch moved by 1 ms either way loses head speed."""
    from golfswing.actuation.schedule import PiecewiseTorque, ScheduledWrist

    rows = best_stance.phases()
    assert [(r["wrist"], r["wrist_torque_Nm"] if r["wrist"] == "free" else None) for r in rows] == [
        ("locked", None),
        ("free", -T15),
        ("free", T15),
    ]
    wrist, schedule = best_stance.schedule.wrist, best_stance.schedule
    switch = rows[1]["end_time_s"] - schedule.release_time_s
    for shift in (-1e-3, 1e-3):
        moved = ScheduledWrist(
            wrist.release_deg, PiecewiseTorque((0.0, switch + shift, 1.0), (-T15, T15)), wrist.torque_limit_Nm
        )
        swing = simulate(best_stance.problem.params, wrist=moved, shoulder=schedule.shoulder, criterion="stance-center")
        assert swing.head_speed < best_stance.head_speed


def test_a_ball_position_or_the_carry_with_the_stance_center_is_refused_in_one_line():
    for options in ({"ball_position_m": 0.1}, {"objective": "carry"}):
        with pytest.raises(ParameterError, match="stance-center") as refused:
            optimize(preset="lampsa-driver", criterion="stance-center", baseline=False, **options)
        assert "\n" not in str(refused.value)


@pytest.mark.cli("optimize --criterion")
def test_optimize_stance_center_with_a_ball_position_exits_2_naming_the_options(invoke):
    code, out, err = invoke("optimize", "--criterion", "stance-center", "--ball-position-m", "0.1")
    assert code == 2 and out == ""
    assert "--ball-position-m" in err and "stance-center" in err and "Traceback" not in err


def test_the_flexible_transcription_carries_the_stance_center_and_the_ordinary_paths_bounds():
    """robot-club's own criterion, built (not solved): the polar-angle path constraint on the free arcs, checked
    between the collocation points too, and the head's angle is pi/2 exactly where the ordinary path's impact is."""
    from golfswing import load_preset
    from golfswing.actuation.profiles import parse_torque_spec
    from golfswing.analysis import optimal as op
    from golfswing.analysis.optimal_flexible import FlexibleSwingProblem, with_modes
    from golfswing.models.base import ARM
    from golfswing.models.flexible import FlexibleSwingModel

    params = with_modes(load_preset("robot-club"), 1)
    model = FlexibleSwingModel(params)
    shoulder = parse_torque_spec(params.setup.shoulder_torque)
    problem = FlexibleSwingProblem(
        params=params, model=model, shoulder=shoulder, wrist_torque_max_Nm=1.0, criterion="stance-center"
    )
    built = problem.transcribed(op.default_structure(4, 4))
    locked, free = built.phases
    assert "head_before_stance_center" in [c.name for c in free.path] and free.check_points
    assert "head_before_stance_center" not in [c.name for c in locked.path]
    assert free.state_lower[model.n_dof + ARM] == op.ARM_RATE_MIN_RAD_S
    names = {b.name for b in built.boundary}
    assert {"impact", "impact_below_shoulder", "impact_towards_target", "release_not_before_natural_0"} <= names
    nw = simulate(params, criterion="stance-center")
    n = model.n_dof
    at_impact = [*nw.impact_state[:n], *nw.impact_state[n : 2 * n]]
    assert float(problem.symbolic.head_polar_angle(at_impact)) == pytest.approx(0.5 * math.pi, abs=1e-9)
    q0, qd0 = model.initial_state()
    assert float(problem.symbolic.head_polar_angle([*q0, *qd0])) < -0.5 * math.pi  # above the shoulder, ahead
