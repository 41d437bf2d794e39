"""Optimal control of the flexible model (issue 11 item 5): the shaft's constraints in the transcription, the
options refused for it, a solve that does not converge exiting 2, and a small verified optimum of the driver
(docs/optimal-control.md, "The flexible model")."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from golfswing import optimize
from golfswing.analysis import optimal as op
from golfswing.analysis.optimal_flexible import (
    CHECK_POINTS,
    RISING_FADE_SHARE,
    RISING_MARGIN,
    FlexibleSwingProblem,
    first_free_intervals,
    with_modes,
)
from golfswing.api import resolve_params
from golfswing.errors import ParameterError

T15 = 15.0


def _problem(preset: str, criterion: str = "maximum", modes: int = 1) -> FlexibleSwingProblem:
    from golfswing.actuation.profiles import parse_torque_spec
    from golfswing.models.flexible import FlexibleSwingModel

    params = with_modes(resolve_params(None, preset), modes)
    return FlexibleSwingProblem(
        params=params,
        model=FlexibleSwingModel(params),
        shoulder=parse_torque_spec(params.setup.shoulder_torque),
        wrist_torque_max_Nm=T15,
        criterion=criterion,
    )


@pytest.mark.parametrize("criterion, added", [("maximum", "head_speed_rising"), ("vertical", "club_before_vertical")])
def test_the_flexible_transcription_adds_the_first_impact_the_modal_bound_and_continuous_free_torque(criterion, added):
    problem = _problem("driver", criterion)
    phases = problem.transcribed(op.default_structure(4, 8)).phases
    locked, free = phases
    bound = 0.15 * problem.params.shaft.length_m * problem.validity_scale
    assert 0.5 < problem.validity_scale < 1.0  # the driver's 1-mode box loses a tenth of its inertia before 15 %
    for phase in phases:
        assert phase.state_lower[2] == -bound and phase.state_upper[2] == bound  # q_1 only
        assert all(math.isinf(v) for v in (*phase.state_upper[:2], *phase.state_upper[3:]))
    assert added in {c.name for c in free.path} and added not in {c.name for c in locked.path}
    assert free.control_order == 1 and locked.control_order == 0
    assert free.check_points == CHECK_POINTS and locked.check_points == ()
    # the driver has no stopper: the free wrist may re-cock (the rigid problem bounds it at its initial angle)
    assert math.isinf(free.state_lower[op.WRIST])


def test_each_modes_bound_stores_the_strain_energy_of_the_first_modes_bound():
    """|q_i| <= B sqrt(k_1 / k_i): the stiff second mode gets the smaller bound, and at its bound the shaft stores
    what mode 1 stores at B; the transcription bounds each q_i by its own."""
    from golfswing.actuation.profiles import parse_torque_spec
    from golfswing.models.flexible import FlexibleSwingModel

    params = resolve_params(None, "driver")  # its own 2 modes
    model = FlexibleSwingModel(params)
    problem = FlexibleSwingProblem(
        params=params, model=model, shoulder=parse_torque_spec(params.setup.shoulder_torque), wrist_torque_max_Nm=T15
    )
    first, second = problem.modal_bounds
    assert first == pytest.approx(0.15 * params.shaft.length_m * problem.validity_scale)
    assert second < 0.5 * first

    def energy(mode: int, amplitude: float) -> float:
        q = np.zeros(model.n_dof)
        q[2 + mode] = amplitude
        return model.elastic_energy(q)

    assert energy(1, second) == pytest.approx(energy(0, first), rel=1e-12)
    for phase in problem.transcribed(op.default_structure(4, 8)).phases:
        assert phase.state_upper[2:4] == [first, second] and phase.state_lower[2:4] == [-first, -second]
    one = _problem("driver")
    assert one.modal_bounds == (0.15 * params.shaft.length_m * one.validity_scale,)  # one mode: the one bound


def test_the_modal_bounds_keep_a_tenth_of_the_weakest_inertia_where_the_truncated_model_loses_it():
    """The second-order kinetic energy loses definiteness at large deflection (driver, 2 modes: at |q_1| of
    about 0.073 m); the bounds shrink so that every corner of their box keeps the mass matrix's smallest
    eigenvalue at a tenth of the straight club's or more, the next 0.5 % step does not, and where the whole
    box keeps it (robot-club, 1 and 2 modes) the bounds are as they were."""
    from golfswing.analysis.optimal_flexible import INERTIA_SHARE_MIN, MODAL_BOUND_SHARE

    driver = _problem("driver", modes=2)
    model = driver.model
    straight = np.array([0.3, -1.2, 0.0, 0.0])
    assert model.inertia_share(straight) == pytest.approx(1.0, rel=1e-12)
    assert model.inertia_share(np.array([0.3, -1.2, 0.1, 0.0])) < 0.0  # indefinite: no longer a mass matrix
    assert np.linalg.eigvalsh(model.mass_matrix(np.array([0.3, -1.2, -0.1, 0.0])))[0] < 0.0
    scale = driver.validity_scale
    assert 0.2 < scale < 0.6
    bounds = np.array(driver.modal_bounds)
    wrists = np.radians(np.arange(-180.0, 180.0, 15.0))

    def weakest(at: np.ndarray) -> float:
        return min(
            model.inertia_share(np.array([0.0, beta, s1 * at[0], s2 * at[1]]))
            for beta in wrists
            for s1 in (-1, 1)
            for s2 in (-1, 1)
        )

    assert weakest(bounds) >= INERTIA_SHARE_MIN
    assert weakest(bounds * (scale + 0.005) / scale) < INERTIA_SHARE_MIN
    for modes in (1, 2):
        club = _problem("robot-club", modes=modes)
        assert club.validity_scale == 1.0
        assert club.modal_bounds[0] == pytest.approx(MODAL_BOUND_SHARE * club.params.shaft.length_m)


def test_with_the_full_kinetic_energy_the_driver_keeps_its_equal_energy_bounds_and_a_refusal_points_there():
    """The second-order driver (2 modes) may use 0.2..0.6 of its equal-energy bounds; the full kinetic energy's
    mass matrix keeps its inertia over the whole box, so its bounds are the equal-energy ones.  The refusal on
    the second-order model's validity bound names the option that lifts it; on the full model it does not."""
    import dataclasses
    import types

    from golfswing.analysis.optimal_flexible import MODAL_BOUND_SHARE, RestsOnModalBound

    second = _problem("driver", modes=2)
    params = dataclasses.replace(
        second.params, shaft=dataclasses.replace(second.params.shaft, full_kinetic_energy=True)
    )
    full = dataclasses.replace(second, params=params, model=type(second.model)(params))
    assert full.model.equations.NAME == "flexible_full_m2"
    assert full.validity_scale == 1.0
    assert full.modal_bounds[0] == pytest.approx(MODAL_BOUND_SHARE * params.shaft.length_m)
    assert full.modal_bounds == pytest.approx(tuple(b / second.validity_scale for b in second.modal_bounds))
    last_mesh = types.SimpleNamespace(meshes=[types.SimpleNamespace(intervals=161)])
    hinted = str(RestsOnModalBound(second, (1, second.modal_bounds[0], second.modal_bounds[0]), last_mesh))
    assert "where the model keeps 10% of its weakest inertia at second order" in hinted
    assert "[shaft] full_kinetic_energy = true" in hinted
    plain = str(RestsOnModalBound(full, (1, full.modal_bounds[0], full.modal_bounds[0]), last_mesh))
    assert "full_kinetic_energy" not in plain and "where the model keeps" not in plain


def test_with_v_h_falling_first_or_by_the_vertical_criterion_the_lock_ends_at_or_after_the_natural_release():
    """The ordinary path refuses a release before the natural one, so on the falling-first problem and by the
    vertical criterion the lock's last holding torque is <= 0 (a little less, ``NATURAL_RELEASE_SLACK`` x T), once;
    the rising problem keeps its transcription (and stance-center its own copy of the bound)."""
    import dataclasses

    def bounds_on_release(problem: FlexibleSwingProblem) -> list[op.co.BoundaryConstraint]:
        boundary = problem.transcribed(problem.first_structure(8)).boundary
        return [c for c in boundary if c.name.startswith("release_not_before_natural")]

    problem = _problem("driver")
    (constraint,) = bounds_on_release(dataclasses.replace(problem, falling_first=True))
    assert constraint.name == "release_not_before_natural_0"
    assert constraint.upper == pytest.approx(-op.NATURAL_RELEASE_SLACK * T15) and constraint.lower == -math.inf
    assert bounds_on_release(problem) == []
    assert len(bounds_on_release(_problem("driver", "stance-center"))) == 1
    assert len(bounds_on_release(_problem("driver", "vertical"))) == 1


def test_a_stopper_bounds_the_free_wrist_where_the_parameters_have_one():
    problem = _problem("robot-club")
    free = problem.transcribed(op.default_structure(4, 8)).phases[1]
    assert free.state_lower[op.WRIST] == pytest.approx(math.radians(-90.0))


def test_with_modes_truncates_the_shaft_and_keeps_its_damping():
    params = resolve_params(None, "driver")
    one = with_modes(params, 1)
    assert one.shaft.n_modes == 1 and one.shaft.modal_damping_N_s_m == params.shaft.modal_damping_N_s_m[:1]
    assert with_modes(params, None) is params


def test_a_falling_first_arc_lets_v_h_fall_from_the_release_then_rise_with_no_maximum_between():
    """With ``falling_first`` the free phase is a falling arc (-d v_h/dt >= the margin, faded in from the release
    and out at its end) and a rising one (faded in from that minimum, out at impact); the default is unchanged."""
    import dataclasses

    problem = _problem("driver")
    assert problem.first_structure(24) == op.default_structure(8, 24)
    falling_problem = dataclasses.replace(problem, falling_first=True)
    structure = falling_problem.first_structure(24)
    assert [arc.wrist for arc in structure] == ["locked", "free", "free"]
    assert [arc.intervals for arc in structure] == [8, 6, 18]
    falling_arc, rising_arc = falling_problem.transcribed(structure).phases[1:]
    fall = next(c for c in falling_arc.path if c.name == "head_speed_falling")
    assert not any(c.name == "head_speed_rising" for c in falling_arc.path)
    rise = next(c for c in rising_arc.path if c.name == "head_speed_rising")
    f = RISING_FADE_SHARE
    assert [fall.lower_at(s) for s in (0.0, f, 0.5, 1.0 - f, 1.0)] == pytest.approx(
        [0, RISING_MARGIN, RISING_MARGIN, RISING_MARGIN, 0]
    )
    assert [rise.lower_at(s) for s in (0.0, 0.5 * f, f, 0.5, 1.0)] == pytest.approx(
        [0, 0.5 * RISING_MARGIN, RISING_MARGIN, RISING_MARGIN, 0]
    )
    # the falling constraint is -d v_h/dt: it holds where v_h falls and fails where it rises
    sym = falling_problem.symbolic
    q0, qd0 = falling_problem.model.initial_state()
    x = [*q0, *qd0]
    x[falling_problem.model.n_dof] = 5.0  # the arm turning at 5 rad/s
    rising_value = float(sym.head_acceleration_x(x, [0.0, 75.0], 0.0))
    assert abs(rising_value) > 1.0 and float(fall.function(x, [0.0, 75.0], 0.0)) == pytest.approx(-rising_value)


@pytest.mark.parametrize("preset", ["driver", "robot-club"])
def test_the_first_mesh_resolves_the_stiffest_shaft_mode_and_stays_coarse_for_one_mode(preset):
    """8 free intervals per period of the highest mode over the NW swing's free phase: the 2-mode presets get
    80-110, the 1-mode ones the coarse default (their first mode is slow: 4.3 and 5.7 Hz)."""
    from golfswing.actuation.wrist import NaturalRelease
    from golfswing.analysis.optimal_flexible import FREE_INTERVALS, INTERVALS_PER_PERIOD
    from golfswing.models.flexible import FlexibleSwingModel
    from golfswing.simulation.swing import simulate_swing

    intervals = {}
    for modes in (1, 2):
        problem = _problem(preset)
        params = with_modes(resolve_params(None, preset), modes)
        model = FlexibleSwingModel(params)
        nw = simulate_swing(model, NaturalRelease(), problem.shoulder, params.setup.impact_criterion)
        free_s = nw.impact.time_s - nw.release.time_s
        intervals[modes] = first_free_intervals(model, nw)
        period_s = 1.0 / max(model.frequencies_hz)
        if modes == 2:
            assert free_s / intervals[modes] <= period_s / INTERVALS_PER_PERIOD
            assert free_s / (intervals[modes] - 1) > period_s / INTERVALS_PER_PERIOD  # no more than needed
    assert intervals[1] == FREE_INTERVALS
    assert 80 <= intervals[2] <= 110  # measured: driver 84, robot-club 101


def test_objectives_the_flexible_model_does_not_solve_are_refused_before_any_solve():
    with pytest.raises(ParameterError, match="ball_position_m: not solved for the flexible model"):
        optimize(preset="driver", ball_position_m=0.2)
    with pytest.raises(ParameterError, match="n_modes 1: only for the flexible model"):
        optimize(preset="lampsa-driver", n_modes=1)


@pytest.mark.cli("optimize --modes")
def test_a_flexible_solve_that_does_not_converge_exits_2_in_one_line(invoke, monkeypatch):
    # IPOPT stopped after 3 iterations: the answer must be an error, never an optimum
    monkeypatch.setattr(op, "_ipopt", lambda tol=1e-9, on_iteration=None: op.co.SolverOptions(tol=tol, max_iter=3))
    code, out, err = invoke(
        "optimize", "--model", "flexible", "--preset", "driver", "--modes", "1", "--no-baseline", "--json"
    )
    assert code == 2 and out == "" and err.count("\n") == 1
    assert "IPOPT converged from none of the starts (NW: Maximum_Iterations_Exceeded)" in err


def test_the_rising_margin_holds_on_the_free_arcs_and_fades_out_over_a_share_of_the_last_arc_not_of_its_mesh():
    problem = _problem("driver")
    structure = (op.Arc("locked", intervals=4), op.Arc("free", 1.0, intervals=4), op.Arc("free", None, intervals=8))
    transcribed = problem.transcribed(structure)
    middle, last = (next(c for c in p.path if c.name == "head_speed_rising") for p in transcribed.phases[1:])
    assert [middle.lower_at(s) for s in (0.0, 0.5, 1.0)] == [RISING_MARGIN] * 3
    # impact is d v_h/dt = 0 at the last arc's end: the margin is whole until the fade's share before it
    assert last.lower_at(1.0 - RISING_FADE_SHARE) == RISING_MARGIN and last.lower_at(1.0) == 0.0
    assert last.lower_at(1.0 - 0.5 * RISING_FADE_SHARE) == pytest.approx(0.5 * RISING_MARGIN)
    finer = problem.transcribed(op.refined(structure, 2.0)).phases[-1]
    rising = next(c for c in finer.path if c.name == "head_speed_rising")
    assert [rising.lower_at(s) for s in (0.9, 0.95, 0.99)] == [last.lower_at(s) for s in (0.9, 0.95, 0.99)]
    # the NLP holds it at the first node, the 3 Radau points and the 3 check points of each interval
    nlp = op.co.Transcription(transcribed).nlp
    path_rows = [lo for lo, name in zip(nlp.lbg, nlp.g_names) if name == "path"]
    locked_rows = 1 + 4 * 3  # the holding torque, at the first node and the Radau points
    assert len(path_rows) == locked_rows + (1 + 4 * 6) + (1 + 8 * 6)
    assert min(path_rows[locked_rows:]) == 0.0 and path_rows[locked_rows] == RISING_MARGIN


@pytest.fixture(scope="module")
def small_optimum():
    """The driver (1 mode, T = 15 N m) from the default first mesh (24 free intervals), refined once where it needs
    it and settled to 1e-2 (the default 1e-5 takes minutes: docs/optimal-control.md)."""
    from golfswing.analysis.optimize import optimize_swing

    return optimize_swing(
        resolve_params(None, "driver"), wrist_torque_max_Nm=T15, n_modes=1, mesh_tolerance=1e-2, baseline=False
    )


@pytest.mark.slow  # the fixture's solve: about 15 CPU-s
def test_a_small_flexible_optimum_is_refined_where_it_needs_it_verifies_and_beats_the_grid_swings(small_optimum):
    """Re-simulated on the ordinary path to 1e-4, and faster than every PAW swing around the flexible grid's best
    (release 188 deg, +T from 208 deg: 43.8436 m/s by flexible_grid_baseline, 5187 swings)."""
    from golfswing.actuation.profiles import parse_torque_spec
    from golfswing.actuation.wrist import PassiveActiveWrist, WristTorque
    from golfswing.models.flexible import FlexibleSwingModel
    from golfswing.simulation.swing import simulate_swing

    result = small_optimum
    check = result.verification
    assert check.agrees and abs(check.relative_difference) <= 1e-4
    assert check.swing.impact.time_s == pytest.approx(result.impact_time, abs=1e-4)  # the same maximum
    meshes = result.solve.meshes
    assert meshes[-1].relative_change < 1e-2 and all(m.relative_change >= 1e-2 for m in meshes[1:-1])
    # refined where it needs it: more intervals, but not every one halved
    assert meshes[-2].intervals < meshes[-1].intervals < 2 * meshes[-2].intervals
    assert len(result.solve.notes) == len(meshes) + 1  # the meshes and the margin's round, in words
    assert result.head_speed == pytest.approx(44.7857, rel=1e-3)  # measured: 32: 44.5628, 55: 44.7857
    # the re-simulated v_h rises from the release to its impact maximum
    history = check.swing.sample(1e-4)
    free = (history["time_s"] > result.schedule.release_time_s) & (history["time_s"] < check.swing.impact.time_s - 1e-3)
    t, v = history["time_s"][free], history["head_vx_m_s"][free]
    step = np.diff(t) > 0  # the history repeats the instant of a phase change
    assert (np.diff(v)[step] / np.diff(t)[step]).min() > 0.0
    params = with_modes(resolve_params(None, "driver"), 1)
    model, shoulder = FlexibleSwingModel(params), parse_torque_spec(params.setup.shoulder_torque)
    around = [
        simulate_swing(model, PassiveActiveWrist(float(r), WristTorque(T15), float(o)), shoulder, "maximum").head_speed
        for r in (186, 187, 188, 189)  # 190 deg needs more than T to hold the lock
        for o in (206, 208, 210)
    ]
    assert max(around) == pytest.approx(43.8436, abs=1e-4)
    assert result.head_speed > max(around)


@pytest.mark.slow  # about 15 CPU-s: the first mesh and one refinement
def test_an_optimum_on_the_modal_bound_on_two_meshes_in_a_row_is_refused_there_with_its_verified_value():
    """The driver's 1-mode optimum bends the shaft to |q_1| = 0.080 m; held to 0.06 m (the NW swing reaches
    0.038 m) it rests on that bound on the first mesh and the next, and the run stops there (not after the
    refinements that would settle it) with exit 2's one line: the bound, the mode, and what the bounded swing
    re-simulates to."""
    from golfswing.analysis.optimal_flexible import optimize_flexible_swing
    from golfswing.errors import OptimizationError

    stages = []
    with pytest.raises(OptimizationError) as refused:
        optimize_flexible_swing(
            resolve_params(None, "driver"),
            wrist_torque_max_Nm=T15,
            n_modes=1,
            modal_bound_m=0.06,
            mesh_tolerance=1e-9,  # no mesh would settle: only the bound stops the run
            baseline=False,
            progress=lambda p: stages.append(p.message) if p.stage == "mesh" and p.iteration is None else None,
        )
    message = str(refused.value)
    assert message.startswith("the optimum rests on the modal bound |q_1| <= 0.06 m (reached 0.06")
    assert "where the model keeps" not in message  # a bound inside the model's validity is the user's own
    assert len(stages) == 1 and "refined mesh 1 " in stages[0]
    assert "\n" not in message
    verified = re.search(r"the best verified head speed, on the last mesh, is ([0-9.]+) m/s \(re-simulated\)", message)
    assert verified is not None and 40.0 < float(verified.group(1)) < 44.8433817  # below the unbounded optimum


@pytest.mark.slow  # the fixture's solve: about 15 CPU-s
def test_a_mesh_that_does_not_settle_is_refused_with_the_best_verified_value(small_optimum, monkeypatch):
    from golfswing.analysis import optimal_flexible as of
    from golfswing.errors import OptimizationError

    def unsettled(*args, **kwargs):
        raise of.MeshNotSettled(
            "the objective did not settle to 1e-05 relative in 6 mesh refinements", small_optimum.solve
        )

    monkeypatch.setattr(of, "solve_flexible_swing", unsettled)
    with pytest.raises(OptimizationError) as failure:
        of.optimize_flexible_swing(resolve_params(None, "driver"), n_modes=1, baseline=False)
    message = str(failure.value)
    assert "\n" not in message and message.startswith("the objective did not settle to 1e-05")
    v = small_optimum.verification.swing.head_speed
    assert f"the best verified head speed, on the last mesh, is {v:.6f} m/s (re-simulated)" in message


def test_a_failed_robot_solve_says_that_v_h_still_falls_after_the_release(monkeypatch):
    # measured: the robot-club at T = 1 N m is infeasible from NW (IPOPT Infeasible_Problem_Detected), because its
    # v_h falls until 0.285 s, after the release at 0.225 s, while the free arcs ask d v_h/dt >= the margin
    from golfswing.analysis.optimal_flexible import optimize_flexible_swing
    from golfswing.errors import OptimizationError

    def infeasible(*args, **kwargs):
        raise op.NoStartConverged("IPOPT converged from none of the starts (NW: Infeasible_Problem_Detected)")

    monkeypatch.setattr(op, "first_solves", infeasible)
    with pytest.raises(OptimizationError) as failure:
        optimize_flexible_swing(resolve_params(None, "robot-club"), n_modes=1, wrist_torque_max_Nm=1.0, baseline=False)
    message = str(failure.value)
    assert "\n" not in message and message.startswith("IPOPT converged from none of the starts")
    assert "v_h still falls after the release (NW: released at 0.225 s, lowest v_h at 0.285 s)" in message


def test_when_no_start_converges_rising_the_starts_whose_v_h_falls_are_solved_again_falling_first(monkeypatch):
    """robot-club's NW v_h falls from its release (0.225 s) to 0.285 s: the rising arcs rule it out, the fallback
    lets v_h fall on a first free arc; by the vertical criterion there is nothing to fall back on."""
    import dataclasses

    from golfswing.actuation.wrist import NaturalRelease
    from golfswing.analysis import optimal_flexible as of
    from golfswing.errors import OptimizationError
    from golfswing.simulation.swing import simulate_swing

    seen = []

    def solve(problem, starts, **options):
        seen.append((problem.falling_first, sorted(starts)))
        if not problem.falling_first:
            raise op.NoStartConverged("IPOPT converged from none of the starts (NW: Infeasible_Problem_Detected)")
        return "solved"

    monkeypatch.setattr(of, "solve_flexible_swing", solve)
    problem = _problem("robot-club")
    nw = simulate_swing(problem.model, NaturalRelease(), problem.shoulder, "maximum")
    assert of.lowest_after_release(nw) == pytest.approx(0.285, abs=1e-3)
    notes: list[str] = []
    solved, starts, answer = of._solve_rising_or_falling(problem, {"NW": nw}, notes, free_intervals=24)
    assert answer == "solved" and solved.falling_first and list(starts) == ["NW"]
    assert seen == [(False, ["NW"]), (True, ["NW"])]
    assert notes == [
        "IPOPT converged from none of the starts (NW: Infeasible_Problem_Detected); solved again with v_h falling "
        "on a first free arc (NW)"
    ]
    assert of.falling_arc_ends(nw) == pytest.approx([nw.release.time_s, 0.285, nw.impact.time_s], abs=1e-3)
    seen.clear()
    with pytest.raises(OptimizationError, match=r"^IPOPT converged from none of the starts"):
        of._solve_rising_or_falling(dataclasses.replace(problem, criterion="vertical"), {"NW": nw}, [])
    assert seen == [(False, ["NW"])]


@pytest.mark.slow  # about 40 CPU-s: the rising first solve is infeasible, the falling one and 3 refinements
def test_robot_club_by_the_maximum_criterion_verifies_with_v_h_falling_first_and_beats_the_paw_swings_around():
    """robot-club (1 mode, T = 1 N m, settled to 1e-3): infeasible with v_h rising from the release, solved with
    it falling first (measured: 32 -> 116 intervals, 13.1704 m/s, re-simulated to 1.1e-6).  On the ordinary
    path v_h falls after the release, turns once, and rises to its first maximum, the impact."""
    from golfswing.actuation.profiles import parse_torque_spec
    from golfswing.actuation.wrist import PassiveActiveWrist, WristTorque
    from golfswing.analysis.optimize import optimize_swing
    from golfswing.models.flexible import FlexibleSwingModel
    from golfswing.simulation.swing import simulate_swing

    params = resolve_params(None, "robot-club")
    result = optimize_swing(
        params, wrist_torque_max_Nm=1.0, n_modes=1, criterion="maximum", mesh_tolerance=1e-3, baseline=False
    )
    assert any("solved again with v_h falling on a first free arc (NW)" in note for note in result.solve.notes)
    assert [":locked" in phase.name for phase in result.solve.solution.phases] == [True, False, False]
    check = result.verification
    assert check.agrees and check.swing.impact.time_s == pytest.approx(result.impact_time, abs=1e-4)
    assert result.solve.meshes[-1].relative_change < 1e-3
    history = check.swing.sample(1e-4)
    free = (history["time_s"] > result.schedule.release_time_s + 1e-3) & (
        history["time_s"] < check.swing.impact.time_s - 1e-3
    )
    t, v = history["time_s"][free], history["head_vx_m_s"][free]
    step = np.diff(t) > 0
    rising = np.diff(v)[step] > 0
    assert not rising[0] and rising[-1]  # falls after the release, rises into the impact
    assert np.count_nonzero(np.diff(rising.astype(int)) != 0) == 1  # one turn, a minimum: no maximum before impact
    one_mode = with_modes(params, 1)
    model, shoulder = FlexibleSwingModel(one_mode), parse_torque_spec(one_mode.setup.shoulder_torque)
    around = [
        simulate_swing(model, PassiveActiveWrist(float(r), WristTorque(1.0), float(o)), shoulder, "maximum").head_speed
        for r in (164, 166, 168)  # 169 deg needs more than T to hold the lock
        for o in (170, 172, 174, 176)
    ]
    assert result.head_speed > max(around) > 12.0


def test_the_flexible_grid_baseline_walks_the_chapter2_grid_and_reruns_each_actions_best(monkeypatch):
    """The grid's enumeration with a stand-in runner (no swing integrated): PW from the first whole degree past the
    natural release until the lock would need more than T, AW onsets up to the NW impact angle, PAW every PW release
    with every onset from it on; each action's best re-run on the ordinary path, whose head speed is reported."""
    from types import SimpleNamespace

    from golfswing.actuation.wrist import ActiveWrist, PassiveActiveWrist, PassiveWrist
    from golfswing.analysis import optimal_flexible
    from golfswing.errors import TorqueLimitExceeded

    nw = SimpleNamespace(
        release=SimpleNamespace(arm_angle_deg=170.4), impact=SimpleNamespace(arm_angle_deg=175.2),
        head_speed=40.0, ball_position=0.0,
    )  # fmt: skip
    tried = []

    def speed(wrist) -> float:  # best PW at 172, AW at 174, PAW at (171, 173)
        if isinstance(wrist, PassiveWrist):
            return 41.0 - abs(wrist.release_deg - 172)
        if isinstance(wrist, ActiveWrist):
            return 42.0 - abs(wrist.onset_deg - 174)
        return 43.0 - abs(wrist.release_deg - 171) - abs(wrist.onset_deg - 173)

    def run(wrist) -> float:
        tried.append(wrist)
        if isinstance(wrist, PassiveWrist) and wrist.release_deg >= 174:
            raise TorqueLimitExceeded("the lock needs more than T")
        return speed(wrist)

    def ordinary(model, wrist, shoulder, criterion):
        if wrist.__class__.__name__ == "NaturalRelease":
            return nw
        return SimpleNamespace(head_speed=speed(wrist) + 0.01, ball_position=0.02)

    monkeypatch.setattr(optimal_flexible, "_swing_runner", lambda model, shoulder, criterion: run)
    monkeypatch.setattr("golfswing.simulation.swing.simulate_swing", ordinary)
    model = SimpleNamespace(name="flexible", n_modes=1)
    baseline = optimal_flexible.flexible_grid_baseline(model, None, 15.0, "maximum")
    kinds = [type(w) for w in tried]
    assert kinds.count(PassiveWrist) == 4 and kinds.count(ActiveWrist) == 5  # PW 171..174 (174 refused), AW 171..175
    assert [(w.release_deg, w.onset_deg) for w in tried if isinstance(w, PassiveActiveWrist)] == [
        (r, o) for r in (171.0, 172.0, 173.0) for o in range(int(r), 176)
    ]
    assert baseline.rows["PW"] == {"release_deg": 172.0, "head_speed_m_s": 41.01, "ball_position_m": 0.02}
    assert baseline.rows["AW"]["onset_deg"] == 174.0 and baseline.head_speeds_m_s["AW"] == 42.01
    assert baseline.rows["PAW"] == {
        "release_deg": 171.0, "onset_deg": 173.0, "head_speed_m_s": 43.01, "ball_position_m": 0.02
    }  # fmt: skip
    assert baseline.head_speeds_m_s["NW"] == 40.0 and baseline.best_action == "PAW"
    assert baseline.note.endswith("on the flexible model, 1 mode(s); 20 swings")  # 3 PW, 5 AW, 12 PAW
    assert set(baseline._swings) == {"NW", "PW", "AW", "PAW"} and baseline._swings["NW"] is nw


def test_the_collocation_defect_is_zero_for_an_exact_state_polynomial_and_measures_a_wrong_one():
    # x(t) = t^3 on one interval [0, h]: the degree-3 state polynomial holds it exactly, so x' = 3 t^2 has no
    # defect, while x' = 0 leaves h |p'| / max|x| = 3 s^2 at tau = s
    tau = op.co.radau_scheme(3)[0]
    h = 0.2
    times = tau * h
    phase = op.co.PhaseSolution(
        "cubic",
        0.0,
        h,
        np.array([0.0, h]),
        np.array([[0.0], [h**3]]),
        times[None, 1:],
        (times[1:] ** 3).reshape(1, 3, 1),
        np.zeros((1, 1)),
        tau,
    )
    exact = op.co.collocation_defects(phase, lambda x, u, t: [3.0 * t**2], at=(0.3, 0.5))
    wrong = op.co.collocation_defects(phase, lambda x, u, t: [0.0], at=(0.3, 0.5))
    assert exact[0] == pytest.approx(0.0, abs=1e-12)
    assert wrong[0] == pytest.approx(3 * 0.5**2)


def test_a_warm_start_that_ran_out_is_also_solved_from_where_it_stopped_and_the_better_answer_kept(monkeypatch):
    """The cold start from the last mesh and the one from the stalled warm start: the better converged one wins
    (objectives are minimized: -v_h), and a failed one never does."""
    import types

    from golfswing.analysis import optimal_flexible as of

    def answer(objective: float, success: bool = True):
        return types.SimpleNamespace(objective=objective, success=success, status="Solve_Succeeded")

    stalled = answer(-45.19, success=False)
    from_last_mesh = answer(-45.151)
    guesses = []
    monkeypatch.setattr(of.co, "guess_from_solution", lambda solution: guesses.append(solution) or solution)
    for onward, expected in ((answer(-45.161), "onward"), (answer(-45.10), "last"), (answer(-46.0, False), "last")):
        monkeypatch.setattr(of.co, "solve", lambda problem, guess, options, onward=onward: onward)
        notes: list[str] = []
        kept = of._better_from_where_it_stalled(None, stalled, from_last_mesh, None, 1, notes)  # type: ignore[arg-type]
        assert guesses.pop() is stalled
        assert kept is (onward if expected == "onward" else from_last_mesh)
        assert bool(notes) == (expected == "onward")
    notes = []
    monkeypatch.setattr(of.co, "solve", lambda problem, guess, options: answer(-45.0))
    assert of._better_from_where_it_stalled(None, stalled, answer(-45.3, False), None, 2, notes).objective == -45.0  # type: ignore[arg-type]
    assert notes == ["mesh 2: solved from where the warm start stopped (45.0000000 m/s)"]
