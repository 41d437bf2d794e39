"""Optimal control of the wrist torque (issue 11): known answers, the Chapter 2 grid as a floor, re-simulation on
the ordinary path, bounds, mesh convergence and the command line."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from golfswing import optimize, simulate
from golfswing.actuation.schedule import PiecewiseTorque, ScheduledWrist
from golfswing.analysis.optimal_result import wrist_effort_of
from golfswing.errors import OptimizationError, ParameterError
from golfswing.simulation import collocation as co

T15 = 15.0


@pytest.fixture(scope="module")
def best_max():
    return optimize(preset="lampsa-driver", wrist_torque_max_Nm=T15)


@pytest.fixture(scope="module")
def best_vertical():
    return optimize(preset="lampsa-driver", wrist_torque_max_Nm=T15, criterion="vertical")


# -- the transcription on a problem with a known answer -------------------------------------------------------------
def test_radau_collocation_finds_the_bang_bang_minimum_time_of_a_double_integrator():
    """x'' = u, |u| <= 1, from x = 1 at rest to the origin at rest in least time: T = 2, u = -1 then +1 at t = 1."""
    phase = co.Phase(
        name="only",
        n_states=2,
        n_controls=1,
        dynamics=lambda x, u, t: __import__("casadi").vertcat(x[1], u[0]),
        control_lower=[-1.0],
        control_upper=[1.0],
        duration_bounds=(0.1, 10.0),
        intervals=20,
    )
    problem = co.Problem(
        phases=[phase],
        initial_state=[1.0, 0.0],
        mayer=lambda e: e.duration[0],
        boundary=[co.BoundaryConstraint("rest_at_origin", lambda e: e.x_end[0], [0.0, 0.0], [0.0, 0.0])],
    )
    guess = co.Guess([3.0], [lambda s: [1.0 - s, 0.0]], [lambda s: [0.0]])
    solution = co.solve(problem, guess)
    assert solution.success, solution.status
    assert solution.final_time == pytest.approx(2.0, abs=1e-7)
    u = solution.phases[0].controls[:, 0]
    np.testing.assert_allclose(u[:10], -1.0, atol=1e-6)
    np.testing.assert_allclose(u[10:], 1.0, atol=1e-6)
    # the collocation polynomial is exact for this dynamics: x(t) = 1 - t^2 / 2 on the first half
    assert solution.phases[0].state_at(0.5)[0] == pytest.approx(1.0 - 0.125, abs=1e-7)
    # the iteration hook hears every IPOPT iteration (0 is the start) and an exception from it stops IPOPT
    heard: list[tuple[int, float]] = []
    watched = co.Transcription(problem, co.SolverOptions(on_iteration=lambda k, f: heard.append((k, f))))
    again = watched.solve(guess)
    assert again.success and [k for k, _ in heard] == list(range(again.iterations + 1))
    assert heard[-1][1] == pytest.approx(again.objective, rel=1e-9)

    class Stop(Exception):
        pass

    def stop_at_3(k: int, f: float) -> None:
        if k == 3:
            raise Stop

    with pytest.raises(Stop):
        co.Transcription(problem, co.SolverOptions(on_iteration=stop_at_3)).solve(guess)


def test_the_structured_derivatives_are_casadis_own():
    """The constraint Jacobian and the Lagrangian's Hessian assembled interval by interval equal CasADi's own MX
    derivatives, on a nonlinear problem with every part: two phases (controls constant, then linear), path
    constraints with check points, a running cost, a Mayer term and boundary constraints."""
    import casadi

    def pendulum(x, u, t):
        return casadi.vertcat(x[1], -9.81 * casadi.sin(x[0]) + u[0] * casadi.cos(x[0]) + 0.1 * t * x[1] ** 2)

    path = [co.PathConstraint("speed", lambda x, u, t: x[1] ** 2 + casadi.sin(x[0]) * u[0], -10.0, 10.0)]
    common = dict(n_states=2, n_controls=1, dynamics=pendulum, control_lower=[-2.0], control_upper=[2.0])
    phases = [
        co.Phase(
            name="a",
            duration_bounds=(0.1, 3.0),
            mesh=[1.0, 2.0, 1.5],
            path=path,
            check_points=(0.3, 0.8),
            running_cost=lambda x, u, t: u[0] ** 2 * casadi.exp(x[0]),
            **common,
        ),
        co.Phase(name="b", duration_bounds=(0.1, 3.0), intervals=4, control_order=1, path=path, **common),
    ]
    problem = co.Problem(
        phases=phases,
        initial_state=[0.2, 0.0],
        mayer=lambda e: casadi.sin(e.x_end[1][0]) * e.t_end[1] + e.x_end[0][1] ** 2,
        boundary=[co.BoundaryConstraint("end", lambda e: e.x_end[1][0] * e.duration[0], 0.5, 0.5)],
    )
    ours = co.Transcription(problem, co.SolverOptions(structured_derivatives=True)).solver
    theirs = co.Transcription(problem, co.SolverOptions(structured_derivatives=False)).solver
    rng = np.random.default_rng(4)
    jac, jac_ref = ours.get_function("nlp_jac_g"), theirs.get_function("nlp_jac_g")
    hess, hess_ref = ours.get_function("nlp_hess_l"), theirs.get_function("nlp_hess_l")
    n_x, n_g = jac.size1_in(0), jac.size1_out(0)
    for _ in range(3):
        x, lam_g, lam_f = rng.uniform(0.2, 1.5, n_x), rng.normal(size=n_g), rng.uniform(0.5, 2.0)
        g, J = (np.asarray(casadi.densify(v)) for v in jac(x, []))
        g_ref, J_ref = (np.asarray(casadi.densify(v)) for v in jac_ref(x, []))
        np.testing.assert_allclose(g, g_ref, rtol=1e-13, atol=1e-13)
        np.testing.assert_allclose(J, J_ref, rtol=1e-11, atol=1e-11)
        H = np.asarray(casadi.densify(hess(x, [], lam_f, lam_g)))
        H_ref = np.asarray(casadi.densify(hess_ref(x, [], lam_f, lam_g)))
        assert np.abs(H).max() > 1.0 and np.count_nonzero(np.tril(H, -1)) == 0  # the upper triangle, as IPOPT asks
        np.testing.assert_allclose(H, np.triu(H_ref), rtol=1e-10, atol=1e-10 * np.abs(H_ref).max())


# -- the golf problem -------------------------------------------------------------------------------------------
@pytest.mark.parametrize("which", ["best_max", "best_vertical"])
def test_the_optimum_is_at_least_every_chapter2_grid_swing_of_the_same_torque_and_criterion(which, request):
    result = request.getfixturevalue(which)
    grid = result.baseline
    assert set(grid.head_speeds_m_s) == {"NW", "PW", "AW", "PAW"}
    for action, speed in grid.head_speeds_m_s.items():
        assert result.head_speed >= speed, action
    # and strictly better than PAW: its whole-degree switch angles and constant torques are not optimal
    assert result.head_speed > grid.head_speeds_m_s["PAW"] * (1 + 1e-3)


@pytest.mark.parametrize("which", ["best_max", "best_vertical"])
def test_the_torque_history_re_simulated_on_the_ordinary_path_agrees(which, request):
    result = request.getfixturevalue(which)
    v = result.verification
    assert v.agrees and abs(v.relative_difference) <= 1e-4
    # and once more, independently, through the public simulate with the schedule's wrist and shoulder
    again = simulate(
        result.problem.params,
        wrist=result.schedule.wrist,
        shoulder=result.schedule.shoulder,
        criterion=result.problem.criterion,
    )
    assert again.head_speed == pytest.approx(result.head_speed, rel=1e-4)
    assert again.impact.time_s == pytest.approx(result.impact_time, abs=1e-4)
    assert all(value <= 1e-6 for value in v.violations.values()), v.violations


def test_the_optimum_stays_within_its_bounds(best_max):
    frame = best_max.to_pandas()
    locked = frame["wrist_locked"].to_numpy()
    torque = frame["wrist_torque_Nm"].to_numpy()
    assert np.abs(torque[~locked]).max() <= T15 * (1 + 1e-9)
    assert torque[locked].min() >= -T15 * (1 + 1e-6)  # the holding torque: the golfer holds with at most T
    stopper = best_max.problem.stopper_angle_rad
    assert frame["wrist_angle_rad"].to_numpy()[~locked].min() >= stopper - 1e-7


def test_the_history_reads_the_shoulder_torque_at_each_rows_time(best_max):
    import dataclasses

    from golfswing.actuation.profiles import parse_torque_spec

    assert set(best_max.to_pandas()["shoulder_torque_Nm"]) == {110.0}  # the preset's constant
    ramp = parse_torque_spec("ramp:110:0.05")
    ramped = dataclasses.replace(best_max, schedule=dataclasses.replace(best_max.schedule, shoulder=ramp))
    frame = ramped.to_pandas()
    assert frame["shoulder_torque_Nm"].tolist() == [float(ramp(t)) for t in frame.index]
    assert frame["shoulder_torque_Nm"].iloc[0] == 0.0 and frame["shoulder_torque_Nm"].iloc[-1] == 110.0


def test_a_linear_control_runs_across_its_interval_and_a_phase_of_no_duration_keeps_its_start():
    def phase(times: list[float], start: list[float], end: list[float]) -> co.PhaseSolution:
        n = len(start)
        return co.PhaseSolution(
            "p", times[0], times[-1], np.array(times), np.zeros((n + 1, 1)), np.zeros((n, 1)), np.zeros((n, 1, 1)),
            np.array([start]).T, np.array([1.0]), controls_end=np.array([end]).T,
        )  # fmt: skip

    ramped = phase([0.0, 0.1, 0.2], [1.0, 3.0], [2.0, 5.0])
    assert [ramped.control_at(t)[0] for t in (0.0, 0.05, 0.15, 0.2, 0.3)] == pytest.approx([1.0, 1.5, 4.0, 5.0, 5.0])
    assert phase([0.3, 0.3], [1.0], [2.0]).control_at(0.3)[0] == 1.0  # an interval of no length: no slope to read


def test_the_mesh_is_refined_until_the_objective_settles(best_max):
    meshes = best_max.solve.meshes
    assert len(meshes) >= 2
    assert meshes[-1].relative_change < 1e-5
    assert meshes[-1].intervals >= 2 * meshes[0].intervals - len(best_max.solve.structure)


def test_the_structure_is_lock_then_minus_t_then_plus_t_and_its_switches_are_optimal_on_the_ordinary_path(best_max):
    """The switch from -T to +T, moved by 1 ms either way on the ordinary path, loses head speed."""
    rows = best_max.phases()
    assert [(r["wrist"], r["wrist_torque_Nm"] if r["wrist"] == "free" else None) for r in rows] == [
        ("locked", None),
        ("free", -T15),
        ("free", T15),
    ]
    assert rows[0]["wrist_torque_Nm"] == pytest.approx(-T15, rel=1e-6)  # released where the hold reaches -T
    wrist = best_max.schedule.wrist
    switch = rows[1]["end_time_s"] - best_max.schedule.release_time_s
    params, shoulder = best_max.problem.params, best_max.schedule.shoulder
    for shift in (-1e-3, 1e-3):
        moved = PiecewiseTorque((0.0, switch + shift, 1.0), (-T15, T15))
        swing = simulate(
            params, wrist=ScheduledWrist(wrist.release_deg, moved, wrist.torque_limit_Nm), shoulder=shoulder
        )
        assert swing.head_speed < best_max.head_speed


def test_least_wrist_effort_meets_its_target_with_less_effort_than_the_paw_grid_swing(best_max):
    target = 50.0  # below the best PAW (50.33 m/s at 15 N m), so the PAW grid swing is a feasible point
    result = optimize(
        preset="lampsa-driver", wrist_torque_max_Nm=T15, objective="min-wrist-effort", target_head_speed_m_s=target
    )
    assert result.verification.agrees
    assert result.verification.swing.head_speed >= target * (1 - 1e-6)
    paw = result.baseline.best_swing if result.baseline.best_action == "PAW" else None
    paw = paw or best_max.baseline.best_swing
    assert result.wrist_effort < wrist_effort_of(paw)
    assert result.wrist_effort < best_max.wrist_effort


def test_a_prescribed_ball_position_is_met_and_costs_head_speed(best_max):
    result = optimize(preset="lampsa-driver", wrist_torque_max_Nm=T15, ball_position_m=0.4, baseline=False)
    assert result.ball_position == pytest.approx(0.4, abs=1e-6)
    assert result.verification.swing.ball_position == pytest.approx(0.4, abs=1e-3)
    assert result.head_speed <= best_max.head_speed * (1 + 1e-9)


def test_an_unreachable_target_speed_says_what_is_attainable():
    with pytest.raises(OptimizationError, match=r"cannot be reached.*best attainable is 51\.0\d* m/s"):
        optimize(
            preset="lampsa-driver",
            wrist_torque_max_Nm=T15,
            objective="min-wrist-effort",
            target_head_speed_m_s=80.0,
            baseline=False,
        )


@pytest.mark.parametrize(
    ("options", "fragment"),
    [
        ({"wrist_torque_max_Nm": -1.0}, "wrist_torque_max_Nm: -1 N m is outside the plausible range"),
        ({"objective": "min-wrist-effort"}, "needs target_head_speed_m_s"),
        ({"target_head_speed_m_s": 50.0}, "only used by objective min-wrist-effort"),
        ({"shoulder_power_max_W": 1000.0}, "needs shoulder_torque_max_Nm"),
        ({"criterion": "sideways"}, "criterion"),
    ],
)
def test_bad_options_are_refused_by_name_before_any_solve(options, fragment):
    with pytest.raises(ParameterError, match=fragment) as refused:
        optimize(preset="lampsa-driver", baseline=False, **options)
    assert "--" not in str(refused.value)  # the library names its arguments; the CLI renames them as options


# -- the command line -----------------------------------------------------------------------------------------------
@pytest.mark.cli(
    "optimize",
    "optimize --preset",
    "optimize --wrist-torque-max",
    "optimize --json",
    "optimize --csv",
    "optimize --plot",
)
def test_optimize_json_csv_and_plot_carry_what_the_issue_asks(invoke, tmp_path, best_max):
    csv, png = tmp_path / "opt.csv", tmp_path / "opt.png"
    code, out, err = invoke(
        "optimize",
        "--preset",
        "lampsa-driver",
        "--wrist-torque-max",
        "15",
        "--json",
        "--csv",
        csv,
        "--plot",
        png,
    )
    assert code == 0, err
    d = json.loads(out)
    assert d["optimum"]["head_speed_m_s"] == pytest.approx(best_max.head_speed, rel=1e-7)
    assert d["optimum"]["impact_time_s"] > 0 and math.isfinite(d["optimum"]["ball_position_m"])
    assert [p["wrist"] for p in d["phases"]] == ["locked", "free", "free"]
    assert {"start_arm_angle_deg", "end_arm_angle_deg", "wrist", "wrist_torque_Nm"} <= set(d["phases"][1])
    assert d["verification"]["resimulated_head_speed_m_s"] == pytest.approx(d["optimum"]["head_speed_m_s"], rel=1e-4)
    assert d["baseline"]["best_grid_action"] == "PAW"
    assert d["baseline"]["best_grid_head_speed_m_s"] < d["optimum"]["head_speed_m_s"]
    assert d["mesh"]["intervals"] > 0 and d["solver"]["status"] == "Solve_Succeeded" and d["solver"]["time_s"] > 0
    import pandas as pd

    frame = pd.read_csv(csv, index_col="time_s")
    assert {"wrist_torque_Nm", "arm_angle_deg", "wrist_angle_rad", "head_speed_m_s"} <= set(frame.columns)
    assert frame["head_vx_m_s"].iloc[-1] == pytest.approx(d["optimum"]["head_speed_m_s"], rel=1e-6)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.cli("optimize --criterion", "optimize --no-baseline", "optimize --mesh-tolerance")
def test_optimize_vertical_criterion_without_baseline_and_a_looser_mesh_tolerance(invoke, best_vertical):
    code, out, err = invoke(
        "optimize", "--criterion", "vertical", "--no-baseline", "--mesh-tolerance", "1e-3", "--json"
    )
    assert code == 0, err
    d = json.loads(out)
    assert d["criterion"] == "vertical" and d["baseline"] is None
    assert d["mesh"]["refinements"][-1]["relative_change"] < 1e-3
    assert d["optimum"]["head_speed_m_s"] == pytest.approx(best_vertical.head_speed, rel=1e-3)
    # the vertical criterion: the club angle theta1 + theta2 is 270 deg at impact (eq 2-9)
    o = d["optimum"]
    assert o["impact_arm_angle_deg"] + o["impact_wrist_angle_deg"] == pytest.approx(270.0, abs=1e-6)


@pytest.mark.cli("optimize --objective", "optimize --target-head-speed-m-s")
def test_optimize_least_effort_from_the_command_line(invoke):
    code, out, err = invoke(
        "optimize",
        "--objective",
        "min-wrist-effort",
        "--target-head-speed-m-s",
        "50",
        "--no-baseline",
        "--json",
    )
    assert code == 0, err
    d = json.loads(out)
    assert d["objective"] == "min-wrist-effort"
    assert d["verification"]["resimulated_head_speed_m_s"] >= 50.0 * (1 - 1e-6)
    # least effort is smooth: a torque between the bounds somewhere, not only bang arcs
    assert any(p.get("kind") == "varying" for p in d["phases"])


@pytest.mark.cli("optimize --ball-position-m")
def test_optimize_an_unreachable_ball_position_exits_2_with_the_attainable_range(invoke):
    code, out, err = invoke("optimize", "--ball-position-m", "5", "--no-baseline")
    assert code == 2 and out == "" and err.count("\n") == 1, err
    assert "--ball-position-m 5" in err and "attainable ball positions are" in err


@pytest.mark.cli("optimize --shoulder-torque")
def test_optimize_with_a_ramped_shoulder_torque(invoke):
    code, out, err = invoke("optimize", "--shoulder-torque", "ramp:110:0.05", "--no-baseline", "--json")
    assert code == 0, err
    d = json.loads(out)
    assert d["shoulder"]["control"] is False and d["verification"]["agrees"]
    # a slower start of the shoulder torque costs speed against the constant 110 N m
    assert d["optimum"]["head_speed_m_s"] < 51.03


@pytest.mark.slow
@pytest.mark.cli("optimize --shoulder-torque-max")
def test_the_shoulder_as_a_control_does_at_least_as_well_as_the_presets_constant_torque(invoke, best_max):
    # S = 110 N m admits the preset's constant 110 N m, so the optimum cannot be slower
    code, out, err = invoke("optimize", "--shoulder-torque-max", "110", "--no-baseline", "--json")
    assert code == 0, err
    d = json.loads(out)
    assert d["shoulder"] == {"control": True, "torque_max_Nm": 110.0, "power_max_W": None}
    assert d["optimum"]["head_speed_m_s"] >= best_max.head_speed * (1 - 1e-9)
    assert d["verification"]["agrees"]
    assert max(d["verification"]["constraint_violations"].values()) <= 1e-6
    # the arm is braked at -S just before impact: the last arc of the structure
    assert d["structure"]["arcs"].endswith("free +1T, shoulder -1S")


@pytest.mark.cli("optimize --shoulder-power-max-W")
def test_a_shoulder_power_bound_needs_the_shoulder_as_a_control_and_a_plausible_value(invoke):
    code, out, err = invoke("optimize", "--shoulder-power-max-W", "1500")
    assert code == 2 and out == "" and err.count("\n") == 1
    assert "--shoulder-power-max-W: needs --shoulder-torque-max" in err
    code, out, err = invoke("optimize", "--shoulder-torque-max", "110", "--shoulder-power-max-W", "0")
    assert code == 2 and "--shoulder-power-max-W: 0 W is outside the plausible range" in err, err


@pytest.mark.cli("optimize --model")
def test_the_model_option_refuses_a_mismatch_and_the_flexible_models_unsolved_objectives_in_one_line(invoke):
    code, out, err = invoke("optimize", "--model", "flexible", "--preset", "lampsa-driver")
    assert code == 2 and out == "" and err.count("\n") == 1
    assert "--model flexible: the parameters are for the 'rigid' model" in err
    # its default preset, driver: only the head speed is solved for the flexible model (tests/test_optimal_flexible.py)
    code, out, err = invoke(
        "optimize", "--model", "flexible", "--objective", "min-wrist-effort", "--target-head-speed-m-s", "40"
    )
    assert code == 2 and out == "" and err.count("\n") == 1
    assert "--objective: not solved for the flexible model" in err


@pytest.mark.cli("optimize --kinetic-energy")
def test_the_kinetic_energy_option_reaches_the_flexible_model_and_is_refused_elsewhere(invoke, monkeypatch):
    from golfswing.analysis import optimal_flexible

    code, out, err = invoke("optimize", "--preset", "lampsa-driver", "--kinetic-energy", "full")
    assert code == 2 and out == "" and err.count("\n") == 1
    assert "--kinetic-energy full: only for the flexible model, not the 'rigid' one" in err
    with pytest.raises(
        ParameterError, match="kinetic_energy: expected one of 'second-order', 'full' or None, got 'exact'"
    ):
        optimize(preset="driver", kinetic_energy="exact")  # type: ignore[arg-type]
    seen = []

    def record(params, **options):
        seen.append(params.shaft.full_kinetic_energy)
        raise OptimizationError("stopped by the test")

    monkeypatch.setattr(optimal_flexible, "optimize_flexible_swing", record)
    for choice, full in (("full", True), ("second-order", False)):
        code, out, err = invoke("optimize", "--preset", "driver", "--kinetic-energy", choice)
        assert code == 2 and err.strip().endswith("stopped by the test")
        assert seen.pop() is full
    invoke("optimize", "--preset", "driver")
    assert seen.pop() is False  # the preset's own: the dissertation's second order


@pytest.mark.cli("optimize --params")
def test_optimize_reads_a_parameter_file_and_refuses_a_bad_bound_in_one_line(invoke, tmp_path):
    from golfswing import preset_toml

    path = tmp_path / "lampsa.toml"
    path.write_text(preset_toml("lampsa-driver"))
    code, out, err = invoke("optimize", "--params", path, "--wrist-torque-max", "-3")
    assert code == 2 and out == "" and err.count("\n") == 1, err
    assert "--wrist-torque-max: -3 N m is outside the plausible range" in err


def test_a_study_can_choose_the_optimal_wrist_action_per_golfer(best_max):
    import tomllib

    from golfswing.analysis.study import study_toml
    from golfswing.analysis.study.evaluate import evaluate_row, wrist_strategies
    from golfswing.analysis.study.spec import spec_from_mapping

    assert "optimal" in wrist_strategies()
    data = tomllib.loads(study_toml("wrist-strategy"))
    data["wrist"]["actions"] = ["PAW", "optimal"]
    spec = spec_from_mapping(data)
    lampsa = {"golfer.arm_mass_kg": 7.312, "golfer.arm_length_m": 0.615, "golfer.shoulder_torque_Nm": 110.0}
    row = evaluate_row(spec, spec.base_params(), lampsa)
    assert row["wrist_action"] == "scheduled"
    assert row["sweep_optimal_head_speed_m_s"] == pytest.approx(best_max.head_speed, rel=1e-6)
    assert row["sweep_optimal_head_speed_m_s"] > row["sweep_PAW_head_speed_m_s"]
    assert row["head_speed_m_s"] == pytest.approx(best_max.head_speed, rel=1e-4)  # re-simulated by the study


@pytest.mark.cli("optimize --csv", "optimize --plot")
def test_unwritable_outputs_are_refused_before_the_solve(invoke, tmp_path):
    blocker = tmp_path / "a-file"
    blocker.write_text("")
    for option, name in (("--csv", "x.csv"), ("--plot", "x.png")):
        started = __import__("time").perf_counter()
        code, out, err = invoke("optimize", option, blocker / name)
        assert code == 2 and out == "" and err.count("\n") == 1 and option in err, err
        assert __import__("time").perf_counter() - started < 5.0  # refused when the command line is read


def test_a_varying_stretch_of_a_linear_control_reports_the_range_it_sweeps():
    """One interval ramping from -5 to +10 N m between two +T bangs reads as varying from -5 to +10, not -5..-5."""
    from types import SimpleNamespace

    from golfswing.analysis.optimal import Arc
    from golfswing.analysis.optimal_result import OptimalSwingResult

    T = 15.0
    times = np.array([0.0, 0.01, 0.02, 0.03])
    states = np.zeros((4, 4))
    states[:, 0] = np.radians([170.0, 180.0, 190.0, 200.0])
    phase = co.PhaseSolution(
        name="0:free",
        t0=0.0,
        t1=0.03,
        node_times=times,
        node_states=states,
        point_times=np.zeros((3, 3)),
        point_states=np.zeros((3, 3, 4)),
        controls=np.array([[T, 0.0], [-5.0, 0.0], [T, 0.0]]),
        tau=np.zeros(4),
        controls_end=np.array([[T, 0.0], [10.0, 0.0], [T, 0.0]]),
    )
    stand_in = SimpleNamespace(
        problem=SimpleNamespace(wrist_torque_max_Nm=T),
        solve=SimpleNamespace(solution=SimpleNamespace(phases=[phase])),
        _arcs=lambda: (Arc("free"),),
    )
    rows = OptimalSwingResult.phases(stand_in)  # type: ignore[arg-type]
    assert [r["kind"] for r in rows] == ["bang", "varying", "bang"]
    varying = rows[1]
    assert (varying["wrist_torque_min_Nm"], varying["wrist_torque_max_Nm"]) == (-5.0, 10.0)
    assert (varying["start_arm_angle_deg"], varying["end_arm_angle_deg"]) == pytest.approx((180.0, 190.0))
