"""The optimizer's ``--objective carry`` (issues 10.6 and 11.2): the surrogate's error bound, the carry optimum
against the head-speed optimum and the PAW grid ranked by carry, re-simulation of the shot, the command line."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from golfswing import optimize, shot
from golfswing.analysis.carry_surrogate import (
    CARRY_TOLERANCE_M,
    FIT_TOLERANCE_M,
    Box,
    build_carry_surrogate,
)
from golfswing.errors import OptimizationError
from golfswing.params.shot import ClubFace

T15 = 15.0


@pytest.fixture(scope="module")
def speed_optimum():
    return optimize(preset="lampsa-driver", wrist_torque_max_Nm=T15)


@pytest.fixture(scope="module")
def carry_optimum(speed_optimum):
    from golfswing.analysis.optimal_carry import optimize_carry
    from golfswing.params.presets import load_preset

    return optimize_carry(load_preset("lampsa-driver"), wrist_torque_max_Nm=T15, head_speed_optimum=speed_optimum)


def test_the_surrogate_meets_its_error_bound_off_its_nodes_and_interpolates_at_them(carry_optimum):
    surrogate = carry_optimum.surrogate
    assert surrogate.fit_error_m <= FIT_TOLERANCE_M and surrogate.fit_samples >= 500
    # fresh points, not the build's Halton sample
    rng = np.random.default_rng(11)
    b = surrogate.box
    lows = np.array([b.vx_m_s[0], b.vy_m_s[0], b.club_angle_rad[0]])
    highs = np.array([b.vx_m_s[1], b.vy_m_s[1], b.club_angle_rad[1]])
    points = lows + rng.random((200, 3)) * (highs - lows)
    error = surrogate(*points.T) - surrogate.exact(*points.T)
    assert np.max(np.abs(error)) <= FIT_TOLERANCE_M
    # at the nodes the spline is the tabulated carry
    vx, vy, gamma = (axis[k] for axis, k in zip(surrogate.axes, (2, 3, 4)))
    assert surrogate(vx, vy, gamma)[0] == pytest.approx(surrogate.carry_m[2, 3, 4], abs=1e-6)


def test_a_too_coarse_surrogate_is_refused_with_its_error():
    box = Box((41.0, 52.0), (1.6, 11.4), (math.radians(270.0), math.radians(284.0)))
    with pytest.raises(
        OptimizationError, match=r"misses the shot pipeline by \d+\.\d+ m \(tolerance 0.15 m\) with 4x4x5 nodes"
    ):
        build_carry_surrogate(
            box, 60.0, ClubFace(), 0.205, velocity_step_m_s=4.0, club_angle_step_deg=4.0, refinements=0
        )


def test_the_carry_optimum_carries_at_least_the_head_speed_optimum_and_the_best_paw_grid_swing(
    carry_optimum, speed_optimum
):
    from golfswing.analysis.carry import with_carry
    from golfswing.api import sweep

    # the head-speed optimum's shot by the public path (golfswing.shot: its re-simulated swing, the reference flight)
    speed_carry = shot(speed_optimum.verification.swing).carry_m
    assert carry_optimum.head_speed_optimum_shot.carry_m == pytest.approx(speed_carry, abs=1e-9)
    assert carry_optimum.carry_m >= speed_carry - CARRY_TOLERANCE_M
    # what `golfswing sweep --objective carry` ranks: the PAW grid at the same T
    grid = with_carry(sweep(preset="lampsa-driver", actions=("PAW",), torques=[T15]))
    best_paw = float(grid.optimum("PAW", "maximum", T15)["carry_m"])
    assert carry_optimum.carry_m >= best_paw - CARRY_TOLERANCE_M
    assert carry_optimum.carry_grid.carry_m["PAW"] == pytest.approx(best_paw, abs=1e-6)
    # and no swing within the bounds is faster than the head-speed optimum, the carry optimum included
    assert carry_optimum.head_speed <= speed_optimum.head_speed * (1 + 1e-6)


def test_progress_hears_both_solves_in_order_and_a_raising_callback_cancels(speed_optimum):
    from golfswing.analysis.optimal_carry import optimize_carry
    from golfswing.params.presets import load_preset

    heard = []

    def stop_at_the_first_carry_iteration(update):
        heard.append(update)
        if update.iteration is not None:
            raise KeyboardInterrupt("cancelled")

    with pytest.raises(KeyboardInterrupt, match="cancelled"):
        optimize_carry(
            load_preset("lampsa-driver"), head_speed_optimum=speed_optimum, progress=stop_at_the_first_carry_iteration
        )
    assert heard[-1].message.startswith("carry: ") and 0.5 <= heard[-1].fraction <= 1.0
    fractions = [u.fraction for u in heard]
    assert fractions == sorted(fractions)


def test_the_carry_optimum_re_simulates_on_the_ordinary_path(carry_optimum):
    v = carry_optimum.verification
    assert v.agrees and abs(v.relative_difference) <= 1e-4
    assert carry_optimum.carry_agrees and abs(carry_optimum.carry_difference_m) <= CARRY_TOLERANCE_M
    # the shot of the re-simulated swing, flown again by the public path
    again = shot(v.swing)
    assert again.carry_m == pytest.approx(carry_optimum.carry_m, abs=1e-9)
    from golfswing.analysis.optimal_carry import impact_point

    assert carry_optimum.surrogate.inside(*impact_point(v.swing.model, v.swing.impact_state))
    assert carry_optimum.solve.meshes[-1].relative_change < 1e-5


def test_the_carry_json_adds_the_shot_and_its_verification(carry_optimum):
    d = json.loads(json.dumps(carry_optimum.to_dict()))
    assert d["objective"] == "carry"
    for key in ("carry_m", "ball_speed_m_s", "launch_deg", "spin_rpm"):
        assert math.isfinite(d["shot"][key])
    assert d["shot"]["carry_m"] == d["optimum"]["carry_m"] == d["carry_verification"]["resimulated_carry_m"]
    assert d["carry_verification"]["agrees"] is True
    assert d["surrogate"]["fit_error_max_m"] <= d["surrogate"]["fit_tolerance_m"]
    assert d["head_speed_optimum"]["carry_m"] <= d["shot"]["carry_m"] + CARRY_TOLERANCE_M
    assert d["phases"][0]["wrist"] == "locked" and d["phases"][-1]["wrist"] == "free"
    assert "carry (re-simulated shot)" in carry_optimum.summary()


def test_without_a_head_speed_optimum_the_carry_solve_first_solves_the_same_head_speed_problem(monkeypatch):
    from golfswing.analysis.optimal_carry import optimize_carry
    from golfswing.params.presets import load_preset

    class Solved(Exception):  # stops the carry solve where the head-speed solve would have run
        pass

    seen = {}

    def head_speed_solve(params, **options):
        seen.update(options, params=params)
        raise Solved

    monkeypatch.setattr("golfswing.analysis.optimize.optimize_swing", head_speed_solve)
    params = load_preset("lampsa-driver")
    with pytest.raises(Solved):
        optimize_carry(params, wrist_torque_max_Nm=12.0, criterion="vertical", shoulder_torque_max_Nm=120.0)
    assert seen["params"] is params
    assert (seen["wrist_torque_max_Nm"], seen["criterion"], seen["shoulder_torque_max_Nm"]) == (12.0, "vertical", 120.0)
    assert (seen["ball_position_m"], seen["shoulder"], seen["shoulder_power_max_W"]) == (None, None, None)
    assert (seen["mesh_tolerance"], seen["baseline"]) == (1e-5, True)


@pytest.mark.cli("optimize --objective")
def test_optimize_objective_carry_on_the_command_line_prints_the_shot(invoke, monkeypatch, carry_optimum):
    seen = {}

    def solved(params, **options):  # the solve is the fixture's; the command's plumbing is what is checked
        seen.update(options)
        return carry_optimum

    monkeypatch.setattr("golfswing.api.optimize", solved)
    code, out, _ = invoke("optimize", "--objective", "carry", "--json")
    assert code == 0 and seen["objective"] == "carry"
    assert json.loads(out)["shot"]["carry_m"] == pytest.approx(carry_optimum.carry_m)
    code, out, _ = invoke("optimize", "--objective", "carry")
    assert code == 0 and "carry (re-simulated shot)" in out


@pytest.mark.parametrize(
    "options, fragment",
    [
        (("--target-head-speed-m-s", "50"), "--target-head-speed-m-s: only used by --objective min-wrist-effort"),
        (("--wrist-torque-max", "-1"), "--wrist-torque-max"),
        (("--model", "flexible"), "--objective carry: the rigid model only"),
    ],
)
def test_bad_carry_options_exit_2_in_one_line(invoke, options, fragment):
    code, out, err = invoke("optimize", "--objective", "carry", *options)
    assert code == 2 and out == ""
    assert fragment in err and len(err.strip().splitlines()) == 1 and "Traceback" not in err


def test_the_box_around_the_starts_contains_them_with_room_on_every_side():
    from golfswing.analysis.carry_surrogate import box_around

    vy, club_angle = np.array([-3.0, 1.0, 2.5]), np.radians([80.0, 95.0, 101.0])
    box = box_around(vy, club_angle, vx_max=45.0)
    # every start strictly inside, and the head-speed optimum's v_h under the top of the v_x range
    for (low, high), values in ((box.vy_m_s, vy), (box.club_angle_rad, club_angle), (box.vx_m_s, [45.0])):
        assert low < min(values) and max(values) < high
