"""The robot's fault matrix (issue 14, item 3): every fault injected into a swing, caught as documented.

Each fault starts mid-period in H3's swing at 1 ms (docs/robot.md, "Faults"); a fault the controller
can catch must stop the robot at the first sample it touches (within one control period of its start)
with a zero velocity command and the brake on, and the stop reason must name the faulty part and the
check; the faults it cannot catch must indeed run on, as the docs say.
"""

from __future__ import annotations

import dataclasses
import json
import math

import pytest

from golfswing.actuation.profiles import Constant
from golfswing.cli.main import main
from golfswing.errors import ParameterError
from golfswing.robot import RobotConfig, SensorSuite, emulate
from golfswing.robot.controller import ImpedanceConfig, ImpedanceController, frozen_repeats
from golfswing.robot.fault_matrix import EXPECTED, matrix_faults, matrix_markdown
from golfswing.robot.faults import KINDS, Fault
from golfswing.robot.golfers import GOLFERS, simulate_golfer
from golfswing.robot.interface import Measurement

PERIOD_MS = 1.0


@pytest.fixture(scope="module")
def h3_swing():
    return simulate_golfer(GOLFERS["H3"])


@pytest.fixture(scope="module")
def reports():
    return {}


def test_the_matrix_covers_every_kind_on_every_target():
    pairs = {(f.kind, f.target) for f in matrix_faults()}
    assert pairs == {(kind, target) for kind, targets in KINDS.items() for target in targets}
    assert pairs == set(EXPECTED)
    assert len(pairs) == 23


@pytest.mark.parametrize("fault", matrix_faults(), ids=lambda f: f.spec)
def test_fault_is_caught_as_documented(fault, h3_swing, reports):
    run = emulate("H3", PERIOD_MS, golfer_swing=h3_swing, fault=fault)
    report = run.robot.fault_report()
    reports[fault.spec] = report | {"period_s": run.period_s}
    expected = EXPECTED[fault.kind, fault.target]
    period_s = run.period_s
    assert report["injected_at_s"] == pytest.approx(fault.time_s, abs=period_s)  # it did start
    if expected.when == "undetected":
        assert not report["detected"]
        assert run.robot.stop_reason.startswith("impact")
        return
    assert report["detected"], report["stop_reason"]
    command = report["command_after_stop"]
    assert command == {"velocity_rad_s": 0.0, "brake": True}
    reason = report["stop_reason"]
    assert fault.target_name in reason and expected.reason_contains in reason, reason
    latency = report["detection_latency_s"]
    if expected.when == "one period":
        assert 0.0 <= latency <= period_s + 1e-9
        # and every later command keeps the motor stopped
        later = [r.command for r in run.robot.loop.records if r.measurement.time_s >= report["stop_time_s"] - 1e-12]
        assert later and all(c.velocity_rad_s == 0.0 and c.brake for c in later)
    else:
        assert latency > period_s


def test_the_docs_table_is_the_measured_matrix(reports):
    """docs/robot.md's table rows match what the runs above measured (same detection, latency, reason)."""
    from pathlib import Path

    if len(reports) < len(EXPECTED):
        pytest.skip("runs only after the whole matrix")
    docs = (Path(__file__).parents[1] / "docs" / "robot.md").read_text()
    rows = [{**reports[f.spec], **_expectation(f)} for f in matrix_faults()]
    for line in matrix_markdown(rows).splitlines()[2:]:
        assert line in docs, f"docs/robot.md lacks the measured row:\n{line}"


def _expectation(fault: Fault) -> dict:
    e = EXPECTED[fault.kind, fault.target]
    return {"check": e.check, "when": e.when, "why": e.why}


def test_a_stuck_resolver_at_10_ms_is_caught_by_the_arm_balance_within_a_period(h3_swing):
    # the jump check cannot (1000 rad/s^2 x 10 ms = 10 rad/s: the arm could stop dead within one period),
    # but the arm's balance of torques says it is still turning
    run = emulate("H3", 10.0, golfer_swing=h3_swing, fault=Fault("stuck", "resolver", 0.305))
    report = run.robot.fault_report()
    assert report["detected"] and report["detection_latency_s"] <= run.period_s + 1e-9
    assert "arm's balance" in report["stop_reason"] and "resolver stuck" in report["stop_reason"]


def test_a_healthy_swing_trips_no_check(h3_swing):
    # the worst cases for the plausibility checks: 10 ms (the loop rings, the motor saturates) and
    # forces sampled at the instant instead of averaged
    sampled = RobotConfig(sensors=dataclasses.replace(SensorSuite(), force_averaging=False))
    for period, robot in ((1.0, None), (10.0, None), (10.0, sampled)):
        run = emulate("H3", period, golfer_swing=h3_swing, robot=robot)
        assert run.robot.stop_reason.startswith("impact"), run.robot.stop_reason


@pytest.mark.parametrize(
    ("spec", "message"),
    [
        ("stuck:resolver", "expected KIND:SENSOR:TIME_S"),
        ("melt:resolver:0.3", "fault kind 'melt': unknown"),
        ("stuck:motor:0.3", "'stuck' applies to resolver"),
        ("glitch:resolver:0.3", "'glitch' applies to encoder"),
        ("nan:encoder:soon", "TIME_S 'soon' is not a number"),
        ("nan:encoder:-1", "must be a number of seconds >= 0"),
        ("nan:encoder:nan", "must be a number of seconds >= 0"),
    ],
)
def test_bad_fault_spec_is_one_line(spec, message, capsys):
    with pytest.raises(ParameterError, match=message):
        Fault.parse(spec)
    with pytest.raises(SystemExit) as stop:
        main(["robot", "--golfer", "H3", "--period-ms", "10", "--inject-fault", spec])
    assert stop.value.code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and message in err and spec in err


@pytest.mark.cli("robot --inject-fault")
def test_cli_runs_one_fault_and_names_it(capsys):
    with pytest.raises(SystemExit) as stop:
        main(["robot", "--golfer", "H3", "--period-ms", "4", "--inject-fault", "NaN:six-axis:0.3", "--json"])
    assert stop.value.code == 0
    report = json.loads(capsys.readouterr().out)["fault"]
    assert report["spec"] == "nan:six-axis:0.3" and report["detected"]
    assert "6-axis force sensor" in report["stop_reason"]
    assert report["stop_time_s"] == pytest.approx(0.3, abs=4e-3)
    assert 0.0 <= report["detection_latency_s"] <= 4e-3 + 1e-9
    with pytest.raises(SystemExit):
        main(["robot", "--golfer", "H3", "--period-ms", "4", "--inject-fault", "saturation:motor:0.2"])
    out = capsys.readouterr().out
    assert "fault saturation:motor:0.2: stopped at" in out and "motor saturation" in out


def test_a_fault_after_the_swing_never_begins(h3_swing):
    run = emulate("H3", 10.0, golfer_swing=h3_swing, fault=Fault("nan", "resolver", 5.0))
    report = run.robot.fault_report()
    assert report["injected_at_s"] is None and not report["detected"]
    assert "the swing ended before the fault began" in run.summary()
    assert math.isfinite(run.tracking["alpha_rate_rad_s"]["rms"])


# -- the controller's checks on hand-made samples ------------------------------------------------

ALPHA0, BETA0 = math.radians(120.0), -0.5 * math.pi


def sample(n: int, arm_rate: float = 0.0, **changes) -> Measurement:
    """Period n of an arm turning at ``arm_rate`` (rad/s) with the club on the stopper, counters running."""
    m = Measurement(
        n * 1e-3,
        ALPHA0 + arm_rate * n * 1e-3,
        BETA0,
        force_tx_N=4.0,
        force_ty_N=1.5,
        stopper_force_N=20.0,
        sample_counts=(n, n, n, n),
        motor_torque_limit_Nm=60.0,
    )
    return dataclasses.replace(m, **changes)


def controller_after(samples: list[Measurement]) -> ImpedanceController:
    controller = ImpedanceController(
        ImpedanceConfig(golfer_arm_inertia_kg_m2=0.06, period_s=1e-3, shoulder_torque=Constant(0.0))
    )
    for m in samples:
        controller.step(m)
    return controller


OFF_STOPPER = {"wrist_angle_rad": BETA0 + math.radians(2.0), "stopper_force_N": 0.0}


@pytest.mark.parametrize(
    ("base", "last", "reason"),
    [
        ({}, {"sample_counts": (3, 4, 4, 4)}, "resolver stale"),
        ({}, {"sample_counts": (4, 4, 4, 6)}, "1-axis force sensor sample counter jumped"),
        ({}, {"motor_torque_limit_Nm": 30.0}, "motor saturation"),
        ({}, {"motor_torque_Nm": math.nan}, "motor driver: motor_torque_Nm is not a finite number"),
        ({}, {"force_ty_N": 1.5 + 60.0}, "6-axis force sensor TY spike"),
        # docs/robot.md, "Faults": one of the two is wrong, a stuck or spiking load cell or an encoder glitch
        (OFF_STOPPER, {"stopper_force_N": 20.0}, "sensor disagreement"),
        (OFF_STOPPER, {"stopper_force_N": 20.0}, "load cell, or an encoder"),
        ({}, {"arm_angle_rad": ALPHA0 + 5.0 * 3e-3}, "resolver stuck"),  # the reading of period 3 again
    ],
)
def test_each_check_names_its_sensor(base, last, reason):
    samples = [sample(n, arm_rate=5.0, **base) for n in range(4)]
    healthy = controller_after([*samples, sample(4, arm_rate=5.0, **base)])
    assert not healthy.stopped  # the same swing without the fault runs on
    controller = controller_after([*samples, sample(4, arm_rate=5.0, **{**base, **last})])
    assert controller.stopped and reason in controller.stop_reason, controller.stop_reason


def test_the_jump_gate_is_the_acceleration_limit_plus_the_noise():
    cfg = ImpedanceConfig(golfer_arm_inertia_kg_m2=0.06, period_s=1e-3)
    gate = cfg.arm_acceleration_limit_rad_s2 * 1e-6 + 6.0 * math.sqrt(6.0) * cfg.resolver_std_rad
    for change, stops in ((0.99 * gate, False), (1.01 * gate, True)):
        samples = [sample(n, arm_rate=5.0) for n in range(4)]
        jumped = sample(4, arm_rate=5.0)
        jumped = dataclasses.replace(jumped, arm_angle_rad=jumped.arm_angle_rad + change)
        assert controller_after([*samples, jumped]).stopped is stops


@pytest.mark.parametrize(
    ("limit", "field", "start", "step", "reason"),
    [
        (
            "six_axis_frozen_repeats",
            "force_tx_N",
            4.0,
            0.05,
            "6-axis force sensor stuck: the same reading (TX 4.15 N, TY 1.50 N)",
        ),
        (
            "one_axis_frozen_repeats",
            "stopper_force_N",
            20.0,
            0.02,
            "1-axis force sensor stuck: the same reading (F_n 20.06 N)",
        ),
    ],
)
def test_a_noisy_force_sensor_that_repeats_its_reading_five_times_is_stuck(limit, field, start, step, reason):
    config = ImpedanceConfig(golfer_arm_inertia_kg_m2=0.06, period_s=1e-3, shoulder_torque=Constant(0.0), **{limit: 5})
    for repeats, stops in ((4, False), (5, True)):
        controller = ImpedanceController(config)
        live = [sample(n, arm_rate=5.0, **{field: start + step * n}) for n in range(4)]
        frozen = [sample(n, arm_rate=5.0, **{field: start + step * 3}) for n in range(4, 4 + repeats)]
        for m in [*live, *frozen]:
            controller.step(m)
        assert controller.stopped is stops, controller.stop_reason
    assert f"{reason} 6 samples" in controller.stop_reason
    # the same readings from a sensor that is not known to be noisy (an ideal one) are no evidence
    assert not controller_after([*live, *frozen]).stopped


def test_the_repeats_that_mean_frozen_follow_from_the_noise():
    # 6-axis: 0.2 N of noise on 0.05 N steps, two channels; load cell: 0.1 N on 0.02 N, one channel
    modelled = ImpedanceConfig.for_sensors(0.06, 1e-3, SensorSuite())
    assert (modelled.six_axis_frozen_repeats, modelled.one_axis_frozen_repeats) == (4, 7)
    ideal = ImpedanceConfig.for_sensors(0.06, 1e-3, SensorSuite().ideal())
    assert (ideal.six_axis_frozen_repeats, ideal.one_axis_frozen_repeats) == (0, 0)
    p = 1.0 / (5.0 * math.sqrt(2.0 * math.pi))  # the load cell's chance of its likeliest step
    assert p**7 / math.sqrt(8) < 1e-8 <= p**6 / math.sqrt(7)
    assert frozen_repeats(0.5, channels=1) == 0  # less than a step of noise: a repeat proves nothing
    # the least n whose chance p^n / sqrt(n + 1) falls below 1e-8, from a step and a half of noise to a
    # million steps (where one repeat, p / sqrt(2) = 2.8e-7, is still too likely and two are not)
    for noise in (1.5, 40.0, 1e6):
        q = 1.0 / (noise * math.sqrt(2.0 * math.pi))
        n = frozen_repeats(noise, channels=1)
        assert q**n / math.sqrt(n + 1) < 1e-8 <= q ** (n - 1) / math.sqrt(n), noise


def arm_balance_samples(count: int, torque_error_Nm: float, load_cell_step_N: float = 0.0) -> list[Measurement]:
    """An arm accelerating at 100 rad/s^2 from rest, the driver reading back its torque + ``torque_error_Nm``
    (the load cell's 20 N changing by ``load_cell_step_N`` a period)."""
    inertia, lever, accel, dt = 0.082 + 0.26 * 0.3**2, 0.3, 100.0, 1e-3
    samples = []
    for n in range(count):
        tx = 4.0 + 0.01 * n  # beta = -pi/2: L1 f_s = -L1 TX; N_r = -F_n b
        load = 20.0 + load_cell_step_N * n
        torque = inertia * accel + lever * tx + load * 0.03 + torque_error_Nm
        samples.append(
            sample(
                n,
                arm_angle_rad=ALPHA0 + 0.5 * accel * (n * dt) ** 2,
                force_tx_N=tx,
                stopper_force_N=load,
                motor_torque_Nm=torque,
            )
        )
    return samples


def test_the_arm_balance_cross_check_trips_at_its_gate():
    config = ImpedanceConfig(
        golfer_arm_inertia_kg_m2=0.06, period_s=1e-3, shoulder_torque=Constant(0.0), robot_arm_inertia_kg_m2=0.082
    )
    gate = ImpedanceController(config).balance_gate_Nm
    assert gate == pytest.approx(6 * math.sqrt(6) * config.resolver_std_rad * (0.082 + 0.26 * 0.09) / 0.01**2 + 0.35)
    for error, stops in ((0.0, False), (0.95 * gate, False), (1.05 * gate, True), (-1.05 * gate, True)):
        controller = ImpedanceController(config)
        for m in arm_balance_samples(40, error):
            controller.step(m)
        assert controller.stopped is stops, (error, controller.stop_reason)
        if not stops:
            # the residual is the motion's torque (J alpha'') minus the torques read: here -error
            assert controller.last.balance_residual_Nm == pytest.approx(-error, abs=1e-6)
    assert "sensor disagreement: the arm's balance is off by +" in controller.stop_reason
    assert "cross-check of the resolver with the driver's torque and the force sensors" in controller.stop_reason
    # the load cell reads 20 N in every sample, over 5 N of contact: the frozen reading the balance names
    assert controller.stop_reason.endswith("reading has not changed: 1-axis force sensor stuck")
    # a load cell whose reading moves is no suspect: no reading froze, so none is named
    controller = ImpedanceController(config)
    for m in arm_balance_samples(40, 1.05 * gate, load_cell_step_N=0.01):
        controller.step(m)
    assert controller.stop_reason.endswith(": the resolver, the driver's torque read-back or a force sensor is wrong")


def test_an_imbalance_at_the_gate_passes_and_one_a_bit_above_stops(monkeypatch):
    # the gate is the largest imbalance a healthy swing may show ("limit" in the stop message): a residual of
    # exactly the gate passes, the next float above it stops the swing, either sign
    config = ImpedanceConfig(
        golfer_arm_inertia_kg_m2=0.06, period_s=1e-3, shoulder_torque=Constant(0.0), robot_arm_inertia_kg_m2=0.082
    )
    gate = ImpedanceController(config).balance_gate_Nm
    for residual, stops in ((gate, False), (-gate, False), (math.nextafter(gate, math.inf), True)):
        controller = ImpedanceController(config)
        monkeypatch.setattr(controller, "_balance_residual", lambda *_, value=residual: value)
        for m in arm_balance_samples(5, 0.0):
            controller.step(m)
        assert controller.stopped is stops, (residual, controller.stop_reason)
