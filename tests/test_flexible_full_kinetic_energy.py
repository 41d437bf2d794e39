"""The flexible model's full kinetic energy (``shaft.full_kinetic_energy``): the same kinematics as the
dissertation's second-order model, every order kept.

- its new shaft integrals are those of G_ij(x) = int_0^x phi_i' phi_j' computed another way;
- at no deflection its equations are the second-order model's, and the kinetic energies differ at third order;
- its mass matrix stays positive definite where the second-order one is not;
- the preset swings agree with the second-order model's to the size of the terms it adds.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from scipy.integrate import cumulative_trapezoid, trapezoid

import golfswing as gs
from golfswing.models.flexible import FlexibleSwingModel
from golfswing.models.shaft_modes import compute_modes, foreshortening_integrals
from golfswing.params import load_preset


def full(params):
    return dataclasses.replace(params, shaft=dataclasses.replace(params.shaft, full_kinetic_energy=True))


@pytest.fixture(scope="module")
def driver_pair() -> tuple[FlexibleSwingModel, FlexibleSwingModel]:
    params = load_preset("driver")
    return FlexibleSwingModel(params), FlexibleSwingModel(full(params))


def test_the_foreshortening_integrals_match_a_fine_trapezoid_rule():
    rho = 0.065
    modes = compute_modes(33.78, rho, 1.0, 0.2, 1e-4, 3)
    D, E = foreshortening_integrals(modes, rho)
    x = np.linspace(0.0, 1.0, 40001)
    slopes, shapes = modes.shapes(x, 1), modes.shapes(x)
    G = np.array([[cumulative_trapezoid(slopes[i] * slopes[j], x, initial=0.0) for j in range(3)] for i in range(3)])
    D_ref = rho * trapezoid(np.einsum("ijx,klx->ijklx", G, G), x)
    E_ref = rho * trapezoid(np.einsum("ix,jkx->ijkx", shapes, G), x)
    assert np.abs(D - D_ref).max() <= 1e-6 * np.abs(D_ref).max()
    assert np.abs(E - E_ref).max() <= 1e-6 * np.abs(E_ref).max()
    assert pytest.approx(np.transpose(D, (2, 3, 0, 1)), rel=1e-12, abs=1e-15) == D  # rho int G_ij G_kl is symmetric


def test_the_flag_selects_the_generated_full_model(driver_pair):
    second, full_model = driver_pair
    assert second.equations.NAME == "flexible_m2"
    assert full_model.equations.NAME == "flexible_full_m2"
    assert len(full_model.p) > len(second.p)


def test_at_no_deflection_the_equations_are_the_second_order_models(driver_pair):
    second, full_model = driver_pair
    rng = np.random.default_rng(3)
    for _ in range(5):
        q = np.array([*rng.uniform(-3.0, 3.0, 2), 0.0, 0.0])
        qd = np.array([*rng.uniform(-30.0, 30.0, 2), *rng.uniform(-3.0, 3.0, 2)])
        assert full_model.mass_matrix(q) == pytest.approx(second.mass_matrix(q), rel=1e-12, abs=1e-14)
        assert full_model.forces(q, qd) == pytest.approx(second.forces(q, qd), rel=1e-11, abs=1e-9)


def test_the_kinetic_energies_differ_at_third_order_in_the_bending(driver_pair):
    second, full_model = driver_pair
    rng = np.random.default_rng(8)
    q, qd = np.array([0.4, 1.2, 0.0, 0.0]), np.array([8.0, 20.0, 0.0, 0.0])
    direction, rates = rng.uniform(-1.0, 1.0, 2), rng.uniform(-10.0, 10.0, 2)

    def gap(scale: float) -> float:
        q[2:], qd[2:] = scale * direction, scale * rates
        return sum(full_model.kinetic_energies(q, qd).values()) - sum(second.kinetic_energies(q, qd).values())

    scales = np.linspace(-0.04, 0.04, 9)
    gaps = np.array([gap(scale) for scale in scales])
    # the kinematics are of degree 2 in the amplitudes, so the gap is a polynomial of degrees 3 and 4 exactly
    c4, c3, c2, c1, c0 = np.polyfit(scales, gaps, 4)
    size = np.abs(gaps).max()
    assert size > 1e-3  # J: the terms the second-order model drops are there
    assert max(abs(c0), abs(c1) * 0.04, abs(c2) * 0.04**2) < 1e-7 * size
    assert abs(c3) * 0.04**3 > 1e-3 * size and abs(c4) * 0.04**4 > 1e-3 * size
    assert np.abs(np.polyval([c4, c3, c2, c1, c0], scales) - gaps).max() < 1e-8 * size


def test_the_full_mass_matrix_stays_positive_definite_where_the_second_order_one_is_not(driver_pair):
    second, full_model = driver_pair
    for bend in (0.1, -0.1, 0.15):
        for wrist in (0.0, 1.5, 3.0):
            q = np.array([0.3, wrist, bend, -0.01])
            assert full_model.inertia_share(q) > 0.5
    assert second.inertia_share(np.array([0.3, 1.5, 0.1, 0.0])) < 0.0  # measured -0.90
    # inside the validity the full model keeps all the inertia the second-order one does, and more
    assert full_model.valid_deflection_scale(np.array([0.1275, 0.0278]), 0.1) == 1.0


def test_the_preset_swings_agree_with_the_second_order_model_to_the_terms_it_adds():
    params = load_preset("driver")
    for wrist in ("NW", {"action": "PAW", "release_deg": 163, "wrist_torque_Nm": 15, "onset_deg": 222}):
        second, full_swing = gs.simulate(params, wrist=wrist), gs.simulate(full(params), wrist=wrist)
        # measured 39.6838 / 39.6776 m/s (NW) and 43.2429 / 43.2870 (PAW)
        assert full_swing.head_speed == pytest.approx(second.head_speed, rel=2e-3)
        assert full_swing.head_speed != second.head_speed
        assert not full_swing.notes
