"""Shaft modes (eqs 3-23..3-30): textbook eigenvalues, boundary conditions, normalization, orthogonality."""

from __future__ import annotations

import numpy as np
import pytest

from golfswing.errors import ParameterError
from golfswing.models.shaft_modes import compute_modes, gauss_nodes, modal_integrals

EI, RHO, L = 4.725, 0.242, 0.5  # the robot's aluminium beam (Table 5-1)


def test_bare_cantilever_eigenvalues():
    modes = compute_modes(EI, RHO, L, tip_mass=0.0, tip_rotary_inertia=0.0, n_modes=3)
    assert modes.eps * L == pytest.approx([1.875104, 4.694091, 7.854757], abs=1e-5)
    # omega = (eps L)^2 sqrt(EI / (rho L^4))
    assert modes.omega[0] == pytest.approx(1.875104**2 * np.sqrt(EI / (RHO * L**4)), rel=1e-6)


def test_tip_mass_equal_to_shaft_mass():
    modes = compute_modes(EI, RHO, L, tip_mass=RHO * L, tip_rotary_inertia=0.0, n_modes=2)
    assert modes.eps * L == pytest.approx([1.2479, 4.0311], abs=1e-4)


def test_rotary_inertia_lowers_every_frequency():
    light = compute_modes(EI, RHO, L, 0.06, 0.0, 3)
    heavy = compute_modes(EI, RHO, L, 0.06, 1e-3, 3)
    assert np.all(heavy.omega < light.omega)


@pytest.mark.parametrize("n_modes", [1, 2, 4])
def test_boundary_conditions_and_normalization(n_modes):
    m_tip, j_tip = 0.2, 3e-4
    modes = compute_modes(EI, RHO, L, m_tip, j_tip, n_modes)
    w2 = modes.omega**2
    at0 = [modes.shapes(0.0, k)[:, 0] for k in (0, 1)]
    atL = [modes.shapes(L, k)[:, 0] for k in range(4)]
    assert np.allclose(at0[0], 0.0, atol=1e-12) and np.allclose(at0[1], 0.0, atol=1e-12)  # eqs 3-24, 3-25
    scale = EI * np.abs(atL[2]).max()
    assert np.allclose(EI * atL[2], j_tip * w2 * atL[1], atol=1e-9 * scale)  # eq 3-26
    assert np.allclose(EI * atL[3], -m_tip * w2 * atL[0], atol=1e-9 * EI * np.abs(atL[3]).max())  # eq 3-27
    x, w = gauss_nodes(L)
    assert RHO * (modes.shapes(x) ** 2 @ w) == pytest.approx([RHO * L] * n_modes, rel=1e-12)  # eq 3-30
    assert np.all(modes.tip_values > 0)


def test_modes_are_orthogonal_with_the_tip_body_and_diagonalize_the_stiffness():
    m_tip, j_tip = 0.2, 3e-4
    modes = compute_modes(EI, RHO, L, m_tip, j_tip, 3)
    mi = modal_integrals(modes, RHO, EI, grip_length=0.1)
    mass = mi.M + m_tip * np.outer(mi.t, mi.t) + j_tip * np.outer(mi.r, mi.r)
    assert np.allclose(mass - np.diag(np.diag(mass)), 0.0, atol=1e-10 * mass.max())
    # K = omega^2 x (modal mass): the strain integral agrees with the frequency equation
    assert np.allclose(mi.K, np.diag(modes.omega**2 * np.diag(mass)), atol=1e-8 * mi.K.max())


def test_too_many_modes_is_a_parameter_error():
    with pytest.raises(ParameterError, match="n_modes"):
        compute_modes(EI, RHO, L, 0.06, 1e-5, 7)
