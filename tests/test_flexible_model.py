"""The flexible-shaft model by invariants: energy, the rigid limit, Newton at the wrist, convergence."""

from __future__ import annotations

import math

import numpy as np
import pytest

from golfswing import ActiveWrist, WristTorque, load_preset, simulate
from golfswing.models import FlexibleSwingModel, RigidDoublePendulum
from golfswing.models.shaft_modes import gauss_nodes
from golfswing.params import FlexibleParams
from golfswing.simulation import Tolerances, simulate_free

CH3_SLOPE = 93.7  # N m/s, as reproduction.ch3


@pytest.fixture(scope="module")
def driver() -> FlexibleParams:
    params = load_preset("driver")
    assert isinstance(params, FlexibleParams)
    return params


@pytest.fixture(scope="module")
def robot() -> FlexibleParams:
    params = load_preset("robot-club")
    assert isinstance(params, FlexibleParams)
    return params


def _random_states(model: FlexibleSwingModel, count: int, seed: int = 7, amplitude: float = 0.02):
    rng = np.random.default_rng(seed)
    for _ in range(count):
        # higher modes get the smaller amplitudes they have in swings (same strain energy per mode)
        modal = amplitude * model.modes.omega[0] / model.modes.omega
        q = np.concatenate([rng.uniform(-np.pi, np.pi, 2), rng.uniform(-1, 1, model.n_modes) * modal])
        qd = np.concatenate([rng.uniform(-30, 30, 2), rng.uniform(-1, 1, model.n_modes)])
        yield q, qd


@pytest.mark.parametrize("n_modes", [1, 2, 3])
def test_mass_matrix_is_the_kinetic_energy_hessian(driver, n_modes):
    model = FlexibleSwingModel(driver, n_modes=n_modes)
    for q, qd in _random_states(model, 20):
        mass = model.mass_matrix(q)
        assert np.allclose(mass, mass.T)
        assert np.linalg.eigvalsh(mass).min() > 0
        # measured worst 9e-16 (1 to 3 modes)
        assert 0.5 * qd @ mass @ qd == pytest.approx(sum(model.kinetic_energies(q, qd).values()), rel=1e-14)


@pytest.mark.parametrize("n_modes", [1, 2, 3])
def test_energy_is_conserved_without_damping_torque_or_gravity(robot, n_modes):
    params = robot.with_changes(
        shaft={"modal_damping_N_s_m": (), "n_modes": n_modes},
        wrist={"viscosity_N_m_s_rad": 0.0},
        setup={
            "arm_rate_rad_s": 12.0,
            "wrist_rate_rad_s": 15.0,
            "mode_amplitudes_m": (0.01,) + (0.0,) * (n_modes - 1),
            "mode_rates_m_s": (0.0,) * (n_modes - 1) + (0.3,),
        },
    )
    model = FlexibleSwingModel(params)
    segment = simulate_free(model, 0.6, shoulder=0.0, tolerances=Tolerances(rtol=1e-12, atol=1e-12))
    n = model.n_dof

    def energy(y):
        q, qd = y[:n], y[n : 2 * n]
        return sum(model.kinetic_energies(q, qd).values()) + model.elastic_energy(q) + model.gravity_energy(q)

    e0 = energy(segment.y0)
    drift = max(abs(energy(segment(t)) - e0) for t in np.linspace(0.0, segment.t1, 61))
    assert drift / e0 < 1e-11  # measured 7e-13 (1 mode), 4e-14 (2, 3 modes) at rtol = atol = 1e-12
    # the shaft exchanged a real amount of energy with the rigid bodies meanwhile
    strains = [model.elastic_energy(segment(t)[:n]) for t in np.linspace(0.0, segment.t1, 61)]
    assert max(strains) - min(strains) > 1e-2 * e0  # measured 1.4 % of e0


def test_energy_balance_of_a_driven_damped_swing(driver):
    swing = simulate(driver, wrist=ActiveWrist(WristTorque(8.0, CH3_SLOPE), onset_deg=210.0))
    e = swing.energy
    assert e.dissipated_J > 0
    assert abs(e.balance_residual_J) < 1e-12 * e.total_work_J  # measured 7e-15
    shaft = swing.to_dict()["shaft"]
    assert shaft["strain_energy_J"] == e.strain_energy_J > 0
    # the tip deflection is where the head sits off the straight shaft (eq 3-36: head = wrist + lr e + y_c n),
    # read from the generated head kinematics rather than from the modal sum the code uses
    model, n = swing.model, swing.model.n_dof
    q = swing.impact_state[:n]
    a1, lr = driver.arm.length_m, driver.grip.length_m + driver.shaft.length_m + driver.head.radius_m
    theta = q[0] + q[1]
    offset = np.array(model.head_position(q)) - a1 * np.array([math.cos(q[0]), math.sin(q[0])])
    along, across = offset @ [math.cos(theta), math.sin(theta)], offset @ [-math.sin(theta), math.cos(theta)]
    assert along == pytest.approx(lr, rel=1e-13)
    assert shaft["tip_deflection_m"] == pytest.approx(across, rel=1e-12)
    assert abs(shaft["tip_deflection_m"]) > 1e-3  # measured 27 mm: the check is not about a straight shaft


def test_stiff_shaft_converges_to_the_rigid_model(driver):
    wrist = ActiveWrist(WristTorque(8.0, CH3_SLOPE), onset_deg=210.0)
    rigid = simulate(driver.rigid_equivalent(), wrist=wrist).head_speed
    gaps = []
    for ei in (33.78e1, 33.78e3, 33.78e5):
        stiff = driver.with_changes(shaft={"flexural_rigidity_N_m2": ei, "n_modes": 1, "modal_damping_N_s_m": (0.5,)})
        gaps.append(abs(simulate(stiff, wrist=wrist).head_speed - rigid))
    # the gap falls in proportion to the compliance 1/EI: measured ratios 97.3 and 103.1 per factor 100 in EI
    assert 90 < gaps[0] / gaps[1] < 110 and 90 < gaps[1] / gaps[2] < 110
    assert gaps[2] < 1e-5  # m/s, of about 40 m/s; measured 7.0e-6
    assert isinstance(RigidDoublePendulum(driver.rigid_equivalent()), RigidDoublePendulum)


def test_the_rigid_equivalent_starts_from_the_flexible_state_with_its_criterion(driver):
    moving = driver.with_changes(
        setup={"arm_rate_rad_s": 1.5, "wrist_rate_rad_s": -0.7, "arm_angle_deg": 200.0, "impact_criterion": "vertical"}
    )
    rigid = moving.rigid_equivalent()
    assert rigid.arm.mass_kg == moving.arm.mass_kg and rigid.arm.length_m == moving.arm.length_m
    assert rigid.club.head_mass_kg == moving.head.mass_kg
    # the club's mass is the grip's, the shaft's and the head's; its length runs to the head's centre
    assert rigid.club.mass_kg == pytest.approx(moving.grip.mass_kg + moving.shaft.mass_kg + moving.head.mass_kg)
    assert rigid.club.length_m == pytest.approx(moving.grip.length_m + moving.shaft.length_m + moving.head.radius_m)
    for key in (
        "plane_inclination_deg",
        "gravity_m_s2",
        "arm_angle_deg",
        "wrist_angle_deg",
        "shoulder_torque",
        "impact_criterion",
    ):
        assert getattr(rigid.setup, key) == getattr(moving.setup, key), key
    assert (rigid.setup.arm_rate_rad_s, rigid.setup.wrist_rate_rad_s) == (1.5, -0.7)


def test_halving_the_tolerance_moves_head_speed_less_than_1e_4(driver):
    wrist = ActiveWrist(WristTorque(8.0, CH3_SLOPE), onset_deg=210.0)
    base = simulate(driver, wrist=wrist)
    half = simulate(driver, wrist=wrist, tolerances=Tolerances().tightened(2.0))
    # measured 3.3e-10 m/s and 2.7e-11 m at the default rtol = atol = 1e-10
    assert abs(half.head_speed - base.head_speed) < 3e-9
    assert abs(half.ball_position - base.ball_position) < 3e-10


def test_chapter3_order_positive_neutral_negative(driver):
    speeds = {
        name: simulate(driver, wrist=ActiveWrist(WristTorque(peak, CH3_SLOPE), onset_deg=210.0)).head_speed
        for name, peak in (("negative", -8.0), ("neutral", 0.0), ("positive", 8.0))
    }
    assert speeds["positive"] > speeds["neutral"] > speeds["negative"]


def test_flexural_rigidity_20_to_70_moves_head_speed_well_under_1_m_s(driver):
    wrist = ActiveWrist(WristTorque(8.0, CH3_SLOPE), onset_deg=210.0)
    speeds = [
        simulate(driver.with_changes(shaft={"flexural_rigidity_N_m2": ei}), wrist=wrist).head_speed
        for ei in (20.0, 33.78, 50.0, 70.0)
    ]
    assert max(speeds) - min(speeds) < 1.0  # the dissertation: at most 0.54 m/s for its subjects
    # a stiffer shaft is faster here, by 0.755 m/s over the range (measured)
    assert speeds == sorted(speeds) and max(speeds) - min(speeds) > 0.6


def test_wrist_force_obeys_newton_for_the_arm(robot):
    """J1 alpha'' = tau1 - tau_wrist - (r_wrist x F) - m1 g0 l1 cos(alpha), F = force of the arm on the club."""
    params = robot.with_changes(setup={"gravity_m_s2": 9.81, "plane_inclination_deg": 40.0})
    model = FlexibleSwingModel(params)
    a1, j1 = params.arm.length_m, params.arm.inertia_about_shoulder_kg_m2
    g0l1m1 = params.setup.in_plane_gravity * params.arm.mass_kg * params.arm.com_from_shoulder_m
    c = params.wrist.viscosity_N_m_s_rad
    for amplitude, tolerance in ((0.0, 1e-13), (1e-3, 1e-13)):  # measured 3.3e-15 and 4.2e-15
        for q, qd in _random_states(model, 10, amplitude=amplitude):
            qdd, tau2 = model.accelerations(q, qd, 3.0, -1.5, False)
            fx, fy = model.wrist_force(q, qd, qdd)
            rx, ry = a1 * math.cos(q[0]), a1 * math.sin(q[0])
            wrist_on_club = tau2 - c * qd[1]
            lhs = j1 * qdd[0]
            rhs = 3.0 - wrist_on_club - (rx * fy - ry * fx) - g0l1m1 * math.cos(q[0])
            assert lhs == pytest.approx(rhs, abs=tolerance * (abs(lhs) + 10.0))


def test_robot_swing_reaches_the_stance_centre_with_the_stopper_holding(robot):
    swing = simulate(robot, criterion="stance-center")
    assert swing.ball_position == pytest.approx(0.0, abs=1e-12)  # measured 1e-15
    # the stopper held until 0.225 s, the head reached 10.97 m/s (measured)
    assert swing.release is not None and 0.2 < swing.release.time_s < 0.25
    frame = swing.to_pandas()
    assert frame["wrist_angle_rad"].min() >= math.radians(-90.0) - 1e-12
    assert 10.5 < swing.head_speed < 11.5


def test_more_modes_change_little(driver):
    wrist = ActiveWrist(WristTorque(8.0, CH3_SLOPE), onset_deg=210.0)
    speeds = [
        simulate(driver.with_changes(shaft={"n_modes": m, "modal_damping_N_s_m": (0.519, 0.479)[:m]}), wrist=wrist)
        for m in (1, 2, 3)
    ]
    v = [s.head_speed for s in speeds]
    # measured: the second mode moves v_h by 5.6e-3 m/s, the third by 7.9e-5 m/s
    assert abs(v[2] - v[1]) < 0.05 * abs(v[1] - v[0])
    assert abs(v[2] - v[1]) < 3e-4


def test_stiffening_in_the_modal_equations_is_the_axial_force_of_eqs_3_12_to_3_15(robot):
    """-d f_i/d q_j at q = 0 is K + int f_x phi_i' phi_j' (eqs 3-11, 3-13..3-15) minus the rotational softening."""
    params = robot.with_changes(shaft={"n_modes": 2})
    model = FlexibleSwingModel(params)
    rho, a2, a3 = params.shaft.mass_per_length_kg_m, params.grip.length_m, params.shaft.length_m
    a1, m_head = params.arm.length_m, params.head.mass_kg
    lr = a2 + a3 + params.head.radius_m
    x, w = gauss_nodes(a3)
    dphi = model.modes.shapes(x, 1)
    mi = model.integrals
    for beta, da, db in ((-1.2, 9.0, 4.0), (0.4, 3.0, -14.0), (-2.5, 11.0, 20.0)):
        omega = da + db
        # eq 3-15 without the alpha'' term (that one sits in the mass matrix), and eq 3-14 for the head
        fx = 0.5 * (a3 - x) * rho * ((2 * a2 + a3 + x + 2 * a1 * math.cos(beta)) * da**2
                                     + 2 * (2 * a2 + a3 + x) * da * db + (2 * a2 + a3 + x) * db**2)  # fmt: skip
        fx += m_head * (lr * omega**2 + a1 * math.cos(beta) * da**2)
        geometric = (dphi * (w * fx)) @ dphi.T
        softening = omega**2 * (mi.M + m_head * np.outer(mi.t, mi.t))
        expected = mi.K + geometric - softening
        q0 = np.array([0.3, beta, 0.0, 0.0])
        qd = np.array([da, db, 0.0, 0.0])
        # the forces are quadratic in the modal amplitudes, so the central difference is exact but for
        # roundoff: h = 1e-4 gives 1e-15 (measured; h = 1e-7 gives 1e-12 of roundoff)
        h = 1e-4
        numeric = np.empty((2, 2))
        for j in range(2):
            dq = np.zeros(4)
            dq[2 + j] = h
            numeric[:, j] = -(model.forces(q0 + dq, qd)[2:] - model.forces(q0 - dq, qd)[2:]) / (2 * h)
        assert np.allclose(numeric, expected, rtol=1e-11, atol=1e-11 * np.abs(expected).max())
        # the alpha'' part of eq 3-15 (and of -m_R A_x for the head) couples through the mass matrix
        coupling = np.empty((2, 2))
        for j in range(2):
            dq = np.zeros(4)
            dq[2 + j] = h
            coupling[:, j] = (model.mass_matrix(q0 + dq)[2:, 0] - model.mass_matrix(q0 - dq)[2:, 0]) / (2 * h)
        tail = -(a3 - x) * rho * a1 * math.sin(beta)
        expected_coupling = (dphi * (w * tail)) @ dphi.T - m_head * a1 * math.sin(beta) * mi.C
        # measured 3e-13 of the largest entry
        assert np.allclose(coupling, expected_coupling, rtol=1e-10, atol=1e-10 * np.abs(expected_coupling).max())


def test_the_stopper_catches_a_wrist_pushed_back_and_lets_go_when_it_would_pull(robot):
    wrist = ActiveWrist(WristTorque(-2.0), onset_deg=165.0)
    swing = simulate(robot, criterion="stance-center", wrist=wrist)
    names = [e.name for e in swing.events]
    assert "stopper_contact" in names and names.index("stopper_release") > names.index("stopper_contact")
    frame = swing.to_pandas()
    assert frame["wrist_angle_rad"].min() >= math.radians(-90.0) - 1e-12
    contact, release = swing.event("stopper_contact").time_s, swing.event("stopper_release").time_s
    held = frame[(frame.index > contact) & (frame.index < release)]
    assert len(held) > 5 and np.allclose(held["wrist_rate_rad_s"], 0.0)
    assert (held["wrist_torque_Nm"] >= -2.0 - 1e-9).all()  # the stopper pushes, never pulls
    # the plastic impact's kinetic-energy loss is booked as dissipation: the balance still closes
    assert abs(swing.energy.balance_residual_J) < 1e-10 * swing.energy.total_work_J  # measured 3.8e-12
    free = simulate(robot.with_changes(wrist={"stopper": False}), criterion="stance-center", wrist=wrist)
    assert free.to_pandas()["wrist_angle_rad"].min() < math.radians(
        -90.0
    )  # without the stopper the wrist cocks further


def test_head_kinematics_are_eqs_3_33_to_3_36(driver):
    model = FlexibleSwingModel(driver)
    a1, lr = driver.arm.length_m, driver.grip.length_m + driver.shaft.length_m + driver.head.radius_m
    t = model.integrals.t
    for q, qd in _random_states(model, 10, seed=11):
        qdd, _ = model.accelerations(q, qd, 40.0, 3.0, False)
        al, th, w1, w = q[0], q[0] + q[1], qd[0], qd[0] + qd[1]
        acc1, acc = qdd[0], qdd[0] + qdd[1]
        yc, dyc, ddyc = t @ q[2:], t @ qd[2:], t @ qdd[2:]  # eq 3-33
        vh = -a1 * math.sin(al) * w1 - lr * math.sin(th) * w - dyc * math.sin(th) - yc * math.cos(th) * w  # 3-34
        dvh = (
            -a1 * (math.cos(al) * w1**2 + math.sin(al) * acc1)
            - lr * (math.cos(th) * w**2 + math.sin(th) * acc)
            - ddyc * math.sin(th)
            - 2 * dyc * math.cos(th) * w
            + yc * (math.sin(th) * w**2 - math.cos(th) * acc)
        )  # eq 3-35
        ph = a1 * math.cos(al) + lr * math.cos(th) - yc * math.sin(th)  # eq 3-36
        assert model.head_velocity(q, qd)[0] == pytest.approx(vh, rel=1e-12, abs=1e-12)
        assert model.head_acceleration(q, qd, qdd)[0] == pytest.approx(dvh, rel=1e-10, abs=1e-9)
        assert model.head_position(q)[0] == pytest.approx(ph, rel=1e-12, abs=1e-12)


def test_a_swing_that_bends_the_shaft_past_the_models_validity_says_so(driver):
    """A shaft soft enough (EI = 10 N m^2 on the driver) bends the NW swing to |q_1| of about 0.12 m, where the
    second-order mass matrix is no longer positive definite: the swing still runs, and its notes (summary and
    JSON) say where and how far; the preset's own shaft stays inside (its weakest inertia keeps 73 %)."""
    import dataclasses

    from golfswing.models.flexible import VALID_INERTIA_SHARE

    inside = simulate(driver)
    assert not any("validity" in note for note in inside.notes)
    soft = dataclasses.replace(driver, shaft=dataclasses.replace(driver.shaft, flexural_rigidity_N_m2=10.0))
    swing = simulate(soft)
    notes = [note for note in swing.notes if note.startswith("outside the flexible model's validity")]
    assert len(notes) == 1 and "no longer positive definite" in notes[0]
    t = float(notes[0].split("at t = ")[1].split(" s")[0])
    model = FlexibleSwingModel(soft)
    state = swing.state_at(t)[: model.n_dof]
    assert model.inertia_share(state) < 0.0 < VALID_INERTIA_SHARE
    assert abs(state[2]) > 0.1 and f"q_1 = {state[2]:.4f} m" in notes[0]
    assert notes[0] in swing.to_dict()["notes"] and notes[0] in swing.summary()
    # what tables of many swings read instead of the whole dict (and its notes): the same shaft block
    assert swing.extras["shaft"] == swing.to_dict()["shaft"] and "notes" not in swing.extras
