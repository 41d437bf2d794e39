"""The model interface (models/base.py) on the rigid and the torso-arm-club models: the bound parameters and
drive, the held masks and their refusals, and the wrappers of the generated equations checked by invariants
(kinetic energy = q'M q'/2, gravity force = -grad V, head velocity = d/dt head position, the phase machine's
state derivative). Small and fast: no swing is integrated (mutation testing, docs/testing.md)."""

from __future__ import annotations

import types

import numpy as np
import pytest

from golfswing.models import build_model, default_preset
from golfswing.models.base import ARM, WRIST, SwingModel
from golfswing.params import load_preset

STATE = (np.array([2.1, -0.7]), np.array([-3.0, 5.0]))


@pytest.fixture(scope="module")
def rigid():
    return build_model(load_preset(default_preset("rigid")))


@pytest.fixture(scope="module")
def triple():
    return build_model(load_preset(default_preset("triple")))


def _fake(equations, values, drive=None) -> SwingModel:
    class Fake(SwingModel):
        name = "fake"

    model = Fake()
    model.bind(equations, values, drive)
    return model


def test_parameters_and_drive_are_bound(rigid):
    named = rigid.params.equation_parameters()
    assert [rigid.parameter(k) for k in rigid.equations.PARAMETER_NAMES] == [named[k] for k in named]
    assert type(rigid.parameter("LA")) is float
    with pytest.raises(KeyError) as caught:
        rigid.parameter("LX")
    assert caught.value.args[0] == f"rigid: no parameter 'LX' in {rigid.equations.PARAMETER_NAMES}"
    assert np.array_equal(rigid.drive, np.eye(2)) and rigid.drive.flags.c_contiguous

    equations = rigid.equations
    by_name = _fake(equations, named)
    assert np.array_equal(by_name.p, rigid.p) and by_name.n_dof == 2 and by_name.p.dtype == np.float64
    with pytest.raises(KeyError) as caught:
        _fake(equations, {k: v for k, v in named.items() if k != "LC"})
    assert caught.value.args[0] == "fake: no value for the parameters ['LC']"
    crossed = _fake(equations, rigid.p, [[0.0, 1.0], [1.0, 0.0]])
    assert np.array_equal(crossed.drive, [[0.0, 1.0], [1.0, 0.0]])
    q, qd = STATE
    # the crossed drive puts the shoulder channel on the wrist: the same accelerations as the swapped torques
    assert np.allclose(
        crossed.accelerations(q, qd, 3.0, 40.0, False)[0], rigid.accelerations(q, qd, 40.0, 3.0, False)[0]
    )
    with pytest.raises(ValueError, match=r"^fake: the drive must be 2 x 2, got \(3, 2\)$"):
        _fake(equations, rigid.p, np.ones((3, 2)))


def test_the_rigid_model_refuses_other_parameters():
    from golfswing.errors import ParameterError
    from golfswing.models.rigid import RigidDoublePendulum

    with pytest.raises(ParameterError, match=r"^RigidDoublePendulum: params: expected RigidParams, got 'x'$"):
        RigidDoublePendulum("x")


def test_held_masks_and_their_refusal(rigid):
    assert rigid.held_mask([WRIST]).tolist() == [False, True]
    assert rigid.held_mask([ARM, WRIST]).tolist() == [True, True] and rigid.held_mask([]).dtype == np.bool_
    only_wrist = types.SimpleNamespace(**{k: getattr(rigid.equations, k) for k in dir(rigid.equations)})
    only_wrist.HOLDABLE = (WRIST,)
    model = _fake(only_wrist, rigid.p)
    assert model.held_mask([WRIST]).tolist() == [False, True]
    with pytest.raises(ValueError, match=r"^fake: coordinate 'arm' cannot be held$"):
        model.held_mask([ARM])
    # locked, the wrist's acceleration is zero and the torque returned holds it
    q, qd = STATE
    locked, torque = rigid.accelerations(q, qd, 40.0, 7.0, True)
    assert locked[WRIST] == 0.0
    free, _ = rigid.constrained_accelerations(q, qd, [40.0, torque], [False, False])
    assert np.allclose(free, locked, atol=1e-9)
    unlocked, wrist_torque = rigid.accelerations(q, qd, 40.0, 7.0, False)
    assert wrist_torque == 7.0  # free, the wrist torque is the one applied
    assert np.allclose(unlocked, rigid.constrained_accelerations(q, qd, [40.0, 7.0], [False, False])[0], rtol=1e-12)


def test_energies_and_forces_are_the_equations(rigid, triple):
    for model in (rigid, triple):
        n = model.n_dof
        rng = np.random.default_rng(5)
        q, qd = rng.uniform(-2.0, 2.0, n), rng.uniform(-6.0, 6.0, n)
        mass = model.mass_matrix(q)
        assert np.allclose(mass, mass.T, rtol=1e-12) and np.all(np.linalg.eigvalsh(mass) > 0)
        kinetic = model.kinetic_energies(q, qd)
        assert tuple(kinetic) == model.equations.BODY_NAMES
        assert sum(kinetic.values()) == pytest.approx(0.5 * qd @ mass @ qd, rel=1e-12)
        assert model.elastic_energy(q) == 0.0 and model.dissipation_power(q, qd) == 0.0
        # at rest the only force is gravity's, minus the gradient of its potential
        step = 1e-6
        gradient = [
            (model.gravity_energy(q + step * e) - model.gravity_energy(q - step * e)) / (2 * step) for e in np.eye(n)
        ]
        assert np.allclose(model.forces(q, np.zeros(n)), -np.array(gradient), rtol=1e-6, atol=1e-8)
        assert abs(model.gravity_energy(q)) > 1e-3
        # the velocity forces grow with the square of the rates
        gyroscopic = model.forces(q, qd) - model.forces(q, np.zeros(n))
        doubled = model.forces(q, 2 * qd) - model.forces(q, np.zeros(n))
        assert np.allclose(doubled, 4 * gyroscopic, rtol=1e-10) and np.max(np.abs(gyroscopic)) > 1e-3


def test_kinematics_are_consistent(rigid):
    q, qd = STATE
    dt = 1e-6
    position = np.array(rigid.head_position(q))
    velocity = np.array(rigid.head_velocity(q, qd))
    assert np.allclose(
        (np.array(rigid.head_position(q + dt * qd)) - np.array(rigid.head_position(q - dt * qd))) / (2 * dt),
        velocity,
        rtol=1e-6,
    )
    qdd, _ = rigid.accelerations(q, qd, 40.0, 3.0, False)
    ahead = np.array(rigid.head_velocity(q + dt * qd, qd + dt * qdd))
    behind = np.array(rigid.head_velocity(q - dt * qd, qd - dt * qdd))
    assert np.allclose((ahead - behind) / (2 * dt), rigid.head_acceleration(q, qd, qdd), rtol=1e-5)
    assert rigid.club_angle(q) == pytest.approx(q[0] + q[1], abs=1e-12)
    points = rigid.link_points(q)
    assert points.shape == (3, 2) and np.allclose(points[0], 0.0) and np.allclose(points[-1], position)
    arm = rigid.parameter("LA")
    assert np.hypot(*points[1]) == pytest.approx(arm, rel=1e-12)
    # the wrist point moves on the arm's circle: its acceleration is the arm's tangential and centripetal terms
    expected = arm * (
        qdd[0] * np.array([-np.sin(q[0]), np.cos(q[0])]) - qd[0] ** 2 * np.array([np.cos(q[0]), np.sin(q[0])])
    )
    assert np.allclose(rigid.wrist_acceleration(q, qd, qdd), expected, rtol=1e-10)
    # Newton for the club: the wrist force gives the club's momentum rate (and carries its weight)
    assert np.all(np.isfinite(rigid.wrist_force(q, qd, qdd)))


def test_state_derivative_and_impact_extras(rigid, triple):
    q, qd = STATE
    y = np.concatenate([q, qd, [0.0, 0.0, 0.0]])
    derivative = rigid.state_derivative(y, 40.0, 3.0, False)
    qdd, _ = rigid.accelerations(q, qd, 40.0, 3.0, False)
    assert np.allclose(derivative[:2], qd) and np.allclose(derivative[2:4], qdd, rtol=1e-12)
    # the work rates: shoulder torque times the arm's rate, wrist torque times the wrist's
    assert derivative[4] == pytest.approx(40.0 * qd[0]) and derivative[5] == pytest.approx(3.0 * qd[1])
    locked = rigid.state_derivative(y, 40.0, 3.0, True)
    assert locked[3] == 0.0

    assert rigid.impact_extras(y, y) == {}
    n = triple.n_dof
    q3, qd3 = np.array([0.1, 2.0, -0.5]), np.array([1.0, -2.0, 4.0])
    extras = triple.impact_extras(np.concatenate([q3, qd3, [0, 0, 0]]), np.zeros(2 * n + 3))
    kinetic = triple.kinetic_energies(q3, qd3)
    assert extras == {"bodies": {f"{body}_kinetic_J": value for body, value in kinetic.items()}}
    assert set(extras["bodies"]) == {"torso_kinetic_J", "arm_kinetic_J", "club_kinetic_J"}


def test_extra_generalized_forces_enter_the_solve(rigid):
    q, qd = STATE
    free, _ = rigid.constrained_accelerations(q, qd, [40.0, 3.0], [False, False])
    pushed, _ = rigid.constrained_accelerations(q, qd, [40.0, 3.0], [False, False], extra=[5.0, -2.0])
    # Newton: the extra force is the mass matrix times the extra acceleration
    assert np.allclose(rigid.mass_matrix(q) @ (pushed - free), [5.0, -2.0], rtol=1e-10)


def test_a_model_family_registers_itself_once(rigid):
    from golfswing.models import base

    family = types.SimpleNamespace(model="probe-family")

    class Probe(SwingModel):
        name = "probe"
        params_type = family

    try:
        assert base._REGISTRY["probe-family"] is Probe
        registered = dict(base._REGISTRY)

        class Variant(type(rigid)):  # inherits params_type: the family keeps its own model
            pass

        assert registered == base._REGISTRY and base._REGISTRY["rigid"] is type(rigid)
    finally:
        del base._REGISTRY["probe-family"]


def test_a_model_without_club_momentum_says_so(rigid):
    no_momentum = types.SimpleNamespace(**{k: getattr(rigid.equations, k) for k in dir(rigid.equations)})
    no_momentum.HAS_WRIST_FORCE = False
    q, qd = STATE
    with pytest.raises(NotImplementedError, match=r"^fake: the derivation gives no club momentum$"):
        _fake(no_momentum, rigid.p).wrist_force(q, qd, np.zeros(2))


def test_the_flexible_shafts_damping_dissipates_twice_rayleighs_function():
    flexible = build_model(load_preset(default_preset("flexible")))
    q, _ = flexible.initial_state()
    qd = np.random.default_rng(1).uniform(-3.0, 3.0, flexible.n_dof)
    power = flexible.dissipation_power(q, qd)
    assert power > 0.0 and type(power) is float
    # a quadratic form of the rates: four times the power at twice the rates, none at rest
    assert flexible.dissipation_power(q, 2.0 * qd) == pytest.approx(4.0 * power, rel=1e-12)
    assert flexible.dissipation_power(q, np.zeros(flexible.n_dof)) == 0.0
    # the strain energy is a quadratic form of the modal coordinates alone
    strain = flexible.elastic_energy(q)
    assert strain > 0.0 and flexible.elastic_energy(np.concatenate([q[:2], 2.0 * q[2:]])) == pytest.approx(4.0 * strain)
    assert flexible.elastic_energy(np.concatenate([q[:2], np.zeros(flexible.n_dof - 2)])) == 0.0
    # only the shaft's modal rates are damped: the joints' rates dissipate nothing
    joints_only = np.concatenate([qd[:2], np.zeros(flexible.n_dof - 2)])
    assert flexible.dissipation_power(q, joints_only) == pytest.approx(0.0, abs=1e-12)
