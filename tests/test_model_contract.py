"""The contract every model family keeps, checked for every family of the registry.

- the numeric equations are the derivation's, evaluated symbolically at random states;
- the numba functions, their plain-Python execution and the CasADi module agree to 1e-12;
- the held wrist's torque is the constraint force, and applied as a wrist torque it reproduces the locked motion;
- the stopper's plastic impulse conserves the momentum of the other coordinates and dissipates energy;
- energy balances over a simulated swing.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
import sympy as sp

from golfswing.models import build_model, default_preset, model_types, plastic_stop
from golfswing.models.base import ARM, WRIST, SwingModel
from golfswing.models.derivation import derivation, planar_models
from golfswing.models.flexible import FlexibleSwingModel
from golfswing.models.generated import compiled_equations, load, load_casadi
from golfswing.params import load_preset
from golfswing.simulation.swing import simulate_swing

FAMILIES = sorted(model_types())
#: the families and the flexible model's variant that keeps every order of its kinetic energy
VARIANTS = [*FAMILIES, "flexible-full"]


def variant_params(variant: str):
    params = load_preset(default_preset(variant.removesuffix("-full")))
    if variant.endswith("-full"):
        shaft = dataclasses.replace(params.shaft, full_kinetic_energy=True)
        params = dataclasses.replace(params, shaft=shaft)
    return params


def family_model(family: str) -> SwingModel:
    params = variant_params(family)
    if family.startswith("flexible"):  # one mode: the cheapest symbolic derivation of the family
        return FlexibleSwingModel(params, n_modes=1)  # type: ignore[arg-type]
    return build_model(params)


@pytest.fixture(scope="module", params=VARIANTS)
def model(request) -> SwingModel:
    return family_model(request.param)


def random_states(model: SwingModel, count: int, seed: int = 5):
    rng = np.random.default_rng(seed)
    angle = np.array([u == "rad" for u in model.coordinate_units])
    for _ in range(count):
        q = np.where(angle, rng.uniform(-math.pi, math.pi, model.n_dof), rng.uniform(-0.01, 0.01, model.n_dof))
        qd = np.where(angle, rng.uniform(-25, 25, model.n_dof), rng.uniform(-1, 1, model.n_dof))
        qdd = np.where(angle, rng.uniform(-500, 500, model.n_dof), rng.uniform(-50, 50, model.n_dof))
        yield q, qd, qdd


def close(ours, reference, rtol=1e-11) -> bool:
    ours, reference = np.asarray(ours, float), np.asarray(reference, float)
    scale = np.max(np.abs(reference)) + 1e-300
    return bool(np.max(np.abs(ours - reference)) <= rtol * scale)


def test_the_registry_knows_every_family_and_its_equations():
    assert {"rigid", "normalized", "flexible", "triple"} <= set(FAMILIES)
    for family in FAMILIES:
        model = build_model(load_preset(default_preset(family)))
        assert model.coordinate_names[:2] == ("arm", "wrist")
        assert model.equations.NAME in planar_models()
        assert {ARM, WRIST} <= set(model.holdable)
        assert len(model.p) == len(model.equations.PARAMETER_NAMES)


def test_numeric_equations_are_the_derivation(model):
    d = derivation(model.equations.NAME)
    m = d.model
    args = (*m.coordinates, *m.rates, *m.accelerations, *m.parameters)

    def numeric(expr):
        return sp.lambdify(args, expr, "numpy")

    mass, force = numeric(d.mass_matrix), numeric(d.forces)
    energies = numeric(sp.Matrix([*m.kinetic.values(), m.gravity, m.strain]))
    head, wrist_acc = numeric(sp.Matrix(d.head)), numeric(sp.Matrix(d.wrist_acceleration))
    wrist_force = numeric(sp.Matrix(d.wrist_force))
    power, angle = numeric(d.dissipation_power), numeric(m.club_angle)
    points = numeric(sp.Matrix([list(point) for point in m.points]))
    for q, qd, qdd in random_states(model, 12):
        values = (*q, *qd, *qdd, *model.p)
        assert close(model.mass_matrix(q), mass(*values))
        assert close(model.forces(q, qd), np.ravel(force(*values)))
        kinetic = model.kinetic_energies(q, qd)
        ours = [*kinetic.values(), model.gravity_energy(q), model.elastic_energy(q)]
        assert list(kinetic) == list(m.kinetic)
        reference = np.ravel(energies(*values))
        assert close(ours[: len(kinetic)], reference[: len(kinetic)])
        at_rest = np.ravel(energies(*q, *np.zeros(2 * model.n_dof), *model.p))
        assert close(ours[len(kinetic) :], at_rest[len(kinetic) :])
        h = np.ravel(head(*values))
        assert close(model.head_position(q), h[:2]) and close(model.head_velocity(q, qd), h[2:4])
        assert close(model.head_acceleration(q, qd, qdd), h[4:])
        assert close(model.wrist_acceleration(q, qd, qdd), np.ravel(wrist_acc(*values)))
        assert close(model.wrist_force(q, qd, qdd), np.ravel(wrist_force(*values)))
        assert model.dissipation_power(q, qd) == pytest.approx(float(power(*values)), rel=1e-11, abs=1e-12)
        assert model.club_angle(q) == pytest.approx(float(angle(*values)), rel=1e-14)
        generated_points = model.equations.points(q, model.p)
        assert close(generated_points, np.ravel(points(*values)))


def _casadi_numbers(function, *vectors) -> np.ndarray:
    import casadi

    symbols = [casadi.SX.sym(f"v{k}", len(v)) for k, v in enumerate(vectors)]
    compiled = casadi.Function("f", symbols, [function(*symbols)])
    return np.array(compiled(*[casadi.DM(v) for v in vectors]), dtype=float).ravel()


def test_numba_plain_python_and_casadi_agree_to_1e_12(model):
    with compiled_equations():  # the reference path may run the same text as plain Python: take the numba form
        eq = load(model.equations.NAME)
    ca = load_casadi(model.equations.NAME)
    assert hasattr(eq.eom, "py_func"), "not the numba form"
    p, n = model.p, model.n_dof
    for q, qd, qdd in random_states(model, 6, seed=11):
        mass, force = np.empty((n, n)), np.empty(n)
        eq.eom(q, qd, p, mass, force)
        mass_py, force_py = np.empty((n, n)), np.empty(n)
        eq.eom.py_func(q, qd, p, mass_py, force_py)
        assert close(mass_py, mass, 1e-12) and close(force_py, force, 1e-12)
        assert close(_casadi_numbers(ca.mass_matrix, q, p), mass.T.ravel(), 1e-12)  # CasADi is column-major
        assert close(_casadi_numbers(ca.forces, q, qd, p), force, 1e-12)
        pairs = [
            ("energies", (q, qd, p)),
            ("head_position", (q, p)),
            ("head_velocity", (q, qd, p)),
            ("head_acceleration", (q, qd, qdd, p)),
            ("wrist_acceleration", (q, qd, qdd, p)),
            ("wrist_force", (q, qd, qdd, p)),
        ]
        for name, vectors in pairs:
            compiled = np.atleast_1d(getattr(eq, name)(*vectors))
            assert close(np.atleast_1d(getattr(eq, name).py_func(*vectors)), compiled, 1e-12), name
            assert close(_casadi_numbers(getattr(ca, name), *vectors), compiled, 1e-12), name
        u = np.linspace(-40.0, 60.0, len(model.actuators))
        for held in ([], [WRIST], [ARM, WRIST]):
            mask = model.held_mask(held)
            ours, holding = model.constrained_accelerations(q, qd, u, mask)
            symbolic = _casadi_numbers(lambda Q, dQ, P, U, h=held: ca.accelerations(Q, dQ, P, U, h)[0], q, qd, p, u)
            torque = _casadi_numbers(lambda Q, dQ, P, U, h=held: ca.accelerations(Q, dQ, P, U, h)[1], q, qd, p, u)
            assert close(ours, symbolic, 1e-12) and close(holding, torque, 1e-11)


def test_held_wrist_torque_is_the_constraint_force(model):
    for q, qd, _ in random_states(model, 10, seed=17):
        u = np.linspace(30.0, -20.0, len(model.actuators))
        qdd, holding = model.constrained_accelerations(q, qd, u, model.held_mask([WRIST]))
        assert qdd[WRIST] == 0.0
        assert np.count_nonzero(holding) == 1
        # M q'' - f - B u is the constraint force: on the wrist coordinate only, and equal to the holding torque
        residual = model.mass_matrix(q) @ qdd - model.forces(q, qd) - model.actuation @ u
        expected = np.zeros(model.n_dof)
        expected[WRIST] = holding[WRIST]
        assert close(residual, expected, 1e-10)
        # the holding torque applied by the wrist actuator to a free wrist gives the same motion
        wrist_actuator = [k for k in range(len(model.actuators)) if model.actuation[WRIST, k] != 0.0]
        pushed = u.copy()
        pushed[wrist_actuator[0]] += holding[WRIST] / model.actuation[WRIST, wrist_actuator[0]]
        free, _ = model.constrained_accelerations(q, qd, pushed, model.held_mask([]))
        assert close(free, qdd, 1e-9)
        # the phase machine's two-channel wrapper is the same solve (its wrist torque ignored while locked)
        locked, torque = model.accelerations(q, qd, 40.0, 7.0, True)
        reference, hold = model.constrained_accelerations(q, qd, model.drive @ [40.0, 0.0], model.held_mask([WRIST]))
        assert np.array_equal(locked, reference) and torque == hold[WRIST]


def test_stopper_impulse_conserves_momentum_and_dissipates(model):
    for q, qd, _ in random_states(model, 10, seed=23):
        after, impulse, lost = plastic_stop(model, q, qd, WRIST)
        assert after[WRIST] == 0.0
        change = model.mass_matrix(q) @ (after - qd)
        others = np.delete(change, WRIST)
        assert np.max(np.abs(others)) <= 1e-10 * (np.max(np.abs(change)) + 1.0)
        assert change[WRIST] == pytest.approx(impulse, rel=1e-10)
        assert lost >= 0.0
        # the energy of a plastic impact: Lambda^2 (M^-1)_ww / 2
        flexibility = np.linalg.inv(model.mass_matrix(q))[WRIST, WRIST]
        assert lost == pytest.approx(0.5 * impulse**2 * flexibility, rel=1e-8, abs=1e-12)


@pytest.mark.parametrize("family", VARIANTS)
def test_energy_balances_over_a_simulated_swing(family):
    model = build_model(variant_params(family))
    swing = simulate_swing(model)
    energy = swing.energy
    assert energy.total_work_J > 0.0 and energy.kinetic_J > 0.0
    assert abs(energy.balance_residual_J) < 1e-7 * energy.total_work_J
    # the swing really moved the club from the locked start through release to impact
    assert swing.release is not None and swing.impact.time_s > swing.release.time_s
