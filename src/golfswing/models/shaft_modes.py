"""Bending modes of a shaft clamped at the grip with the club head as tip body (eqs 3-21..3-30).

A uniform Euler-Bernoulli beam of length L, mass per length rho and rigidity
EI, clamped at x = 0 (eqs 3-24, 3-25), carries at x = L a tip mass m_R and a
tip rotary inertia J_tip = J_R + m_R R^2 (eqs 3-26, 3-27).  With eq 3-28 the
mode is

    phi(x) = C1 (sin eps x - sinh eps x) + C2 (cos eps x - cosh eps x),

and the tip conditions give the 2x2 system of eq 3-29, whose determinant
vanishes at the eigenvalues eps_i; omega_i = eps_i^2 sqrt(EI / rho).  Modes
are scaled so that rho * integral(phi_i^2) = m3 = rho L (eq 3-30), which makes
phi dimensionless and the modal amplitudes q_i lengths (m), with phi_i(L) > 0.

:func:`modal_integrals` turns the shapes into the handful of numbers the
equations of motion need (see :mod:`golfswing.models.derivation`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property, lru_cache

import numpy as np
from numpy.typing import NDArray

from golfswing.errors import ParameterError

Array = NDArray[np.float64]

MAX_MODES = 6  # beyond this sin - sinh cancellation costs more than 1e-8 of accuracy
_QUADRATURE_NODES = 120


@dataclass(frozen=True)
class ShaftModes:
    """The first ``n`` modes of the clamped shaft with tip body.

    Attributes
    ----------
    length_m : float
        The shaft's free length a3 (m).
    eps : ndarray
        The wave numbers eps_i of eq 3-23 (1/m).
    omega : ndarray
        The natural circular frequencies (rad/s).
    c1, c2 : ndarray
        The coefficients of eq 3-23 after eq 3-28 and the normalization eq 3-30
        (phi_i in m per unit modal amplitude, so 1).
    """

    length_m: float
    eps: Array
    omega: Array
    c1: Array
    c2: Array

    @property
    def n_modes(self) -> int:
        """How many modes (count)."""
        return len(self.eps)

    @property
    def frequency_hz(self) -> Array:
        """The natural frequencies f_i = omega_i / 2 pi (Hz)."""
        return self.omega / (2.0 * math.pi)

    def shapes(self, x: Array | float, derivative: int = 0) -> Array:
        """phi_i^(k)(x) as an array of shape (n_modes, len(x)); ``derivative`` k = 0..3."""
        x = np.atleast_1d(np.asarray(x, dtype=float))
        e = self.eps[:, None]
        ex = e * x[None, :]
        s, c, sh, ch = np.sin(ex), np.cos(ex), np.sinh(ex), np.cosh(ex)
        # k-th derivatives (over eps^k) of sin - sinh and of cos - cosh
        sin_part = (s - sh, c - ch, -s - sh, -c - ch)
        cos_part = (c - ch, -s - sh, -c - ch, s - sh)
        if isinstance(derivative, bool) or derivative not in (0, 1, 2, 3):
            raise ParameterError(f"shapes: derivative must be 0, 1, 2 or 3, got {derivative!r}")
        a, b = sin_part[derivative], cos_part[derivative]
        return e**derivative * (self.c1[:, None] * a + self.c2[:, None] * b)

    @cached_property
    def tip_values(self) -> Array:
        """phi_i(L), the tip deflection per unit modal amplitude (eq 3-33)."""
        return self.shapes(self.length_m)[:, 0]

    @cached_property
    def tip_slopes(self) -> Array:
        """phi_i'(L) (1/m)."""
        return self.shapes(self.length_m, 1)[:, 0]

    def to_dict(self) -> list[dict[str, float]]:
        """One entry per mode, as ``golfswing modes --json`` prints it."""
        return [
            {
                "mode": i + 1,
                "frequency_hz": float(self.frequency_hz[i]),
                "omega_rad_s": float(self.omega[i]),
                "eps_per_m": float(self.eps[i]),
                "eps_L": float(self.eps[i] * self.length_m),
                "tip_value": float(self.tip_values[i]),
                "tip_slope_per_m": float(self.tip_slopes[i]),
            }
            for i in range(self.n_modes)
        ]


def _system(z: float, mass_ratio: float, inertia_ratio: float) -> Array:
    """Eq 3-29 in eps L = z, rows scaled by 1/cosh z; mass_ratio = m_R/(rho L), inertia_ratio = J_tip/(rho L^3)."""
    s, c = math.sin(z), math.cos(z)
    scale = math.cosh(z)
    sh, ch = math.sinh(z) / scale, 1.0
    s, c = s / scale, c / scale
    jz = inertia_ratio * z**3
    mz = mass_ratio * z
    # row 1: EI phi''(L) = J_tip omega^2 phi'(L);  row 2: EI phi'''(L) = -m_R omega^2 phi(L)
    return np.array(
        [
            [-(s + sh) - jz * (c - ch), -(c + ch) + jz * (s + sh)],
            [-(c + ch) + mz * (s - sh), (s - sh) + mz * (c - ch)],
        ]
    )


def _determinant(z: float, mass_ratio: float, inertia_ratio: float) -> float:
    a = _system(z, mass_ratio, inertia_ratio)
    return float(a[0, 0] * a[1, 1] - a[0, 1] * a[1, 0])


def eigenvalues(n: int, mass_ratio: float, inertia_ratio: float) -> Array:
    """The first ``n`` roots z = eps L of the frequency equation (dimensionless)."""
    from scipy.optimize import brentq  # on first use: scipy.optimize costs a quarter second of start-up

    found: list[float] = []
    z_hi = (n + 2) * math.pi
    grid = np.linspace(1e-4, z_hi, 400 * (n + 2))
    values = [_determinant(z, mass_ratio, inertia_ratio) for z in grid]
    for k in range(len(grid) - 1):
        if values[k] == 0.0:
            found.append(float(grid[k]))
        elif values[k] * values[k + 1] < 0.0:
            found.append(brentq(_determinant, grid[k], grid[k + 1], args=(mass_ratio, inertia_ratio), xtol=1e-14))
        if len(found) == n:
            return np.array(found)
    raise ParameterError(f"shaft modes: found only {len(found)} of {n} eigenvalues below eps L = {z_hi:.1f}")


@lru_cache(maxsize=256)
def compute_modes(
    flexural_rigidity: float,
    mass_per_length: float,
    length: float,
    tip_mass: float,
    tip_rotary_inertia: float,
    n_modes: int = 2,
) -> ShaftModes:
    """Modes of eqs 3-23..3-30.  ``tip_rotary_inertia`` is J_R + m_R R^2 (eq 3-26), SI units."""
    if not 1 <= n_modes <= MAX_MODES:
        raise ParameterError(f"[shaft] n_modes: must be 1..{MAX_MODES}, got {n_modes}")
    rho, L = mass_per_length, length
    mass_ratio = tip_mass / (rho * L)
    inertia_ratio = tip_rotary_inertia / (rho * L**3)
    z = eigenvalues(n_modes, mass_ratio, inertia_ratio)
    eps = z / L
    omega = eps**2 * math.sqrt(flexural_rigidity / rho)
    c1, c2 = np.empty(n_modes), np.empty(n_modes)
    for i, zi in enumerate(z):
        a = _system(float(zi), mass_ratio, inertia_ratio)
        row = a[0] if np.abs(a[0]).sum() >= np.abs(a[1]).sum() else a[1]
        c1[i], c2[i] = row[1], -row[0]  # null vector of the (singular) row
    raw = ShaftModes(L, eps, omega, c1, c2)
    x, w = gauss_nodes(L)
    norms = np.sqrt((raw.shapes(x) ** 2 @ w) / L)  # eq 3-30: integral(phi^2) = L
    signs = np.sign(raw.tip_values)
    signs[signs == 0] = 1.0
    return ShaftModes(L, eps, omega, c1 * signs / norms, c2 * signs / norms)


def gauss_nodes(length: float, n: int = _QUADRATURE_NODES) -> tuple[Array, Array]:
    """Gauss-Legendre nodes and weights on [0, length]."""
    x, w = _legendre(n)
    return 0.5 * length * (x + 1.0), 0.5 * length * w


@lru_cache(maxsize=8)
def _legendre(n: int) -> tuple[Array, Array]:
    x, w = np.polynomial.legendre.leggauss(n)
    x.flags.writeable = False
    w.flags.writeable = False
    return x, w


@dataclass(frozen=True)
class ModalIntegrals:
    """Shape integrals over the shaft, x from the clamp (0) to the tip (a3), s = a2 + x.

    Rigid: ``s0`` = rho int s, ``s00`` = rho int s^2.  Per mode: ``S`` = rho int phi,
    ``P`` = rho int s phi, tip value ``t`` = phi(a3) and slope ``r`` = phi'(a3).
    Matrices: ``M`` = rho int phi_i phi_j, ``K`` = EI int phi_i'' phi_j'' (eq 3-9),
    and the foreshortening u(x) = 1/2 int_0^x y'^2 weights of the axial-force
    terms: ``A`` = rho int (a3 - x) phi_i' phi_j', ``B`` = int W(x) phi_i' phi_j'
    with W(x) = rho int_x^a3 s, and ``C`` = int phi_i' phi_j' (the tip's u).
    """

    m3: float
    s0: float
    s00: float
    S: Array
    P: Array
    t: Array
    r: Array
    M: Array
    K: Array
    A: Array
    B: Array
    C: Array


def modal_integrals(
    modes: ShaftModes, mass_per_length: float, flexural_rigidity: float, grip_length: float
) -> ModalIntegrals:
    """Integrate the shapes numerically (Gauss-Legendre, exact to rounding for these smooth shapes)."""
    rho, a2, L = mass_per_length, grip_length, modes.length_m
    x, w = gauss_nodes(L)
    phi, dphi, ddphi = modes.shapes(x), modes.shapes(x, 1), modes.shapes(x, 2)
    s = a2 + x
    tail = rho * ((a2 * L + 0.5 * L**2) - (a2 * x + 0.5 * x**2))  # W(x) = rho int_x^L (a2 + xi) dxi
    return ModalIntegrals(
        m3=rho * L,
        s0=rho * (a2 * L + 0.5 * L**2),
        s00=rho * ((a2 + L) ** 3 - a2**3) / 3.0,
        S=rho * phi @ w,
        P=rho * phi @ (w * s),
        t=modes.tip_values.copy(),
        r=modes.tip_slopes.copy(),
        M=rho * (phi * w) @ phi.T,
        K=flexural_rigidity * (ddphi * w) @ ddphi.T,
        A=rho * (dphi * (w * (L - x))) @ dphi.T,
        B=(dphi * (w * tail)) @ dphi.T,
        C=(dphi * w) @ dphi.T,
    )


def foreshortening_integrals(modes: ShaftModes, mass_per_length: float) -> tuple[Array, Array]:
    """The full kinetic energy's integrals of G_ij(x) = int_0^x phi_i' phi_j' (the foreshortening's weights).

    Returns ``D[i, j, k, l]`` = rho int G_ij G_kl and ``E[i, j, k]`` = rho int phi_i G_jk over the shaft.
    G at each Gauss node comes from a Gauss rule of its own on [0, x].
    """
    x, w = gauss_nodes(modes.length_m)
    t, v = _legendre(_QUADRATURE_NODES)
    inner = np.outer(x, 0.5 * (t + 1.0))  # the nodes of [0, x_k], one row per node
    slopes = modes.shapes(inner.ravel(), 1).reshape(modes.n_modes, *inner.shape)
    G = np.einsum("ikm,jkm,km->kij", slopes, slopes, np.outer(0.5 * x, v))  # G_ij(x_k)
    phi = modes.shapes(x)
    D = mass_per_length * np.einsum("kij,klm,k->ijlm", G, G, w)
    E = mass_per_length * np.einsum("ik,kjl,k->ijl", phi, G, w)
    return D, E
