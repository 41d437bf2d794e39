"""The flexible-shaft swing for Lagrange's method (eqs 3-1..3-19, 3-31, 5-1).

Kinematics are written in the club frame {e, n}: e along the undeformed
shaft (angle theta = alpha + beta from +X), n a quarter turn further.  A
point with club-frame coordinates (a, b) moves with

    d/dt (a e + b n) = (a' - b theta') e + (b' + a theta') n,

so |r'|^2 = v_e^2 + v_n^2 needs no trigonometric simplification.

Bodies (positions from the shoulder O):

* arm: rotation alpha about O, kinetic energy J1 alpha'^2 / 2 (eq 3-2);
* wrist: a1 (cos beta e - sin beta n);
* grip centre: wrist + a2/2 e, rotation theta (eq 3-3);
* shaft point at x in [0, a3]: wrist + (a2 + x - kappa u(x)) e + y(x) n (eq 3-4), where
  y = sum phi_i(x) q_i (eq 3-20) and u(x) = 1/2 int_0^x y'^2 is the foreshortening
  of the bent shaft along e;
* head centre: wrist + (a2 + a3 + R - kappa u(a3)) e + y(a3) n (eqs 3-5, 3-34, 3-36),
  rotation theta + y'(a3).

Centrifugal stiffening.  Eqs 3-11..3-15 write it as the potential U33 of the
axial force.  Keeping the foreshortening u in the kinematics to second order
in the modal amplitudes gives, in the modal equations, exactly the stiffness
of eq 3-11 with the axial force of eqs 3-13..3-15 (centripetal terms and the
a1 alpha'' sin beta term included) plus that of the head (eq 3-14); it also
gives the matching second-order terms in the arm and wrist equations, so the
energy T + U31 + U_gravity is conserved exactly.  ``kappa`` (0 or 1) switches
it off.  The rotational softening y^2 theta'^2 of the shaft's kinetic energy
is kept as Lagrange's method gives it.

Everything is truncated consistently at second order in (q, q'), the order
of the assumed-modes model: the kinetic energy keeps terms of total degree
<= 2 in the modal amplitudes and their rates.  The truncated mass matrix is
not a sum of squares: at large deflections it loses its weakest inertia and
then its definiteness (driver, 2 modes: from |q_1| = 0.073 m).  The *full*
variant (``full=True``, modules ``flexible_full_m<m>``) keeps every order of
the same kinematics instead, terms up to degree 4, so its mass matrix is
J^T J of the bodies' velocities and stays positive definite; the potentials
and the momentum are of degree <= 2 in either variant.

Shaft integrals are taken by mapping each monomial of the integrand in the
placeholders s = a2 + x, phi_i(x) and G_ij(x) = int_0^x phi_i' phi_j' onto the
numbers of :class:`golfswing.models.shaft_modes.ModalIntegrals`, which are
computed numerically from the mode shapes; the symbolic code never sees x.
"""

from __future__ import annotations

from functools import cache, partial

import sympy as sp

from golfswing.models.derivation.multibody import Actuator, Derivation, PlanarModel, collect_by_rates, derive
from golfswing.models.generated import flexible_module_stem as module_stem

SCALARS = (
    "J1",  # arm inertia about the shoulder
    "a1",  # arm length
    "m1l1",  # arm first moment m1 l1 (gravity)
    "m2",  # grip mass
    "J2",  # grip inertia about its centre
    "a2",  # grip length
    "mR",  # head mass
    "JR",  # head inertia about its centre
    "LR",  # wrist to head centre along the undeformed club, a2 + a3 + R
    "g0",  # in-plane gravity g sin(phi)
    "c",  # wrist viscosity (eq 5-1)
    "kappa",  # 1: centrifugal stiffening on, 0: off
    "m3",  # shaft mass, rho int 1
    "s0",  # rho int s
    "s00",  # rho int s^2
)
VECTORS = ("S", "P", "t", "r", "d")  # per mode: rho int phi, rho int s phi, phi(a3), phi'(a3), damping
MATRICES = ("M", "K", "A", "B", "C")  # symmetric: stored upper triangle, row by row
# the full variant's shaft integrals of the foreshortening: D = rho int G_ij G_kl, E = rho int phi_i G_jk


def mode_pairs(n_modes: int) -> list[tuple[int, int]]:
    """The index pairs (i <= j) of a symmetric modal matrix, row by row."""
    return [(i, j) for i in range(n_modes) for j in range(i, n_modes)]


def parameter_names(n_modes: int, full: bool = False) -> tuple[str, ...]:
    """Order of the numeric parameter vector ``p`` the generated functions take."""
    names = list(SCALARS)
    for v in VECTORS:
        names += [f"{v}{i}" for i in range(n_modes)]
    for m in MATRICES:
        names += [f"{m}{i}{j}" for i, j in mode_pairs(n_modes)]
    if full:
        pairs = mode_pairs(n_modes)
        names += [f"D{i}{j}{k}{m}" for a, (i, j) in enumerate(pairs) for (k, m) in pairs[a:]]
        names += [f"E{i}{j}{k}" for i in range(n_modes) for j, k in pairs]
    return tuple(names)


class _Symbols:
    def __init__(self, n: int, full: bool = False) -> None:
        self.n = n
        self.alpha, self.beta = sp.symbols("alpha beta")
        self.q = sp.symbols(f"q0:{n}")
        self.dalpha, self.dbeta = sp.symbols("dalpha dbeta")
        self.dq = sp.symbols(f"dq0:{n}")
        self.ddalpha, self.ddbeta = sp.symbols("ddalpha ddbeta")
        self.ddq = sp.symbols(f"ddq0:{n}")
        self.p = {name: sp.Symbol(name) for name in parameter_names(n, full)}
        # placeholders for functions of x along the shaft
        self.sx = sp.Symbol("s_x")
        self.phi = sp.symbols(f"phi0:{n}")
        self.G = {(i, j): sp.Symbol(f"G{i}{j}") for i in range(n) for j in range(i, n)}

    def sym(self, kind: str, i: int, j: int | None = None) -> sp.Symbol:
        if j is None:
            return self.p[f"{kind}{i}"]
        i, j = min(i, j), max(i, j)
        return self.p[f"{kind}{i}{j}"]

    def foreshortening_product(self, first: tuple[int, int], second: tuple[int, int]) -> sp.Symbol:
        """D for rho int G_first G_second (pairs in either order)."""
        a, b = sorted((tuple(sorted(first)), tuple(sorted(second))))
        return self.p[f"D{a[0]}{a[1]}{b[0]}{b[1]}"]

    def quadratic(self, kind: str) -> sp.Expr:
        """1/2 q^T X q for a symmetric matrix of parameters X."""
        n, q = self.n, self.q
        return sp.Rational(1, 2) * sum(self.sym(kind, i, j) * q[i] * q[j] for i in range(n) for j in range(n))

    @property
    def Q(self) -> tuple[sp.Symbol, ...]:
        return (self.alpha, self.beta, *self.q)

    @property
    def dQ(self) -> tuple[sp.Symbol, ...]:
        return (self.dalpha, self.dbeta, *self.dq)

    @property
    def ddQ(self) -> tuple[sp.Symbol, ...]:
        return (self.ddalpha, self.ddbeta, *self.ddq)


def _time_derivative(expr: sp.Expr, s: _Symbols) -> sp.Expr:
    """d/dt of a function of the coordinates (chain rule)."""
    return sum(sp.diff(expr, x) * dx for x, dx in zip(s.Q, s.dQ))


def _truncate(expr: sp.Expr, s: _Symbols, order: int = 2) -> sp.Expr:
    """Drop terms of total degree > ``order`` in the modal amplitudes and rates."""
    modal = (*s.q, *s.dq)
    lam = sp.Symbol("lambda_order")
    scaled = sp.expand(expr.subs({v: lam * v for v in modal}, simultaneous=True))
    poly = sp.Poly(scaled, lam)
    kept = sum(coeff * lam**k for (k,), coeff in poly.terms() if k <= order)
    return sp.expand(kept.subs(lam, 1))


def _integrate_shaft(expr: sp.Expr, s: _Symbols) -> sp.Expr:
    """rho int_0^a3 (expr) dx, mapping monomials of the placeholders onto modal integrals."""
    placeholders = (s.sx, *s.phi, *s.G.values())
    poly = sp.Poly(sp.expand(expr), *placeholders)
    total = sp.Integer(0)
    n = s.n
    for powers, coeff in poly.terms():
        p_sx, p_phi, p_g = powers[0], powers[1 : 1 + n], powers[1 + n :]
        phis = [i for i in range(n) for _ in range(p_phi[i])]
        gs = [key for key, k in zip(s.G, p_g) for _ in range(k)]
        if not phis and not gs and p_sx <= 2:
            value = (s.p["m3"], s.p["s0"], s.p["s00"])[p_sx]
        elif len(phis) == 1 and not gs and p_sx <= 1:
            value = s.sym("S" if p_sx == 0 else "P", phis[0])
        elif len(phis) == 2 and not gs and p_sx == 0:
            value = s.sym("M", *phis)
        elif len(gs) == 1 and not phis and p_sx <= 1:
            value = s.sym("A" if p_sx == 0 else "B", *gs[0])
        elif len(gs) == 2 and not phis and p_sx == 0 and "D0000" in s.p:
            value = s.foreshortening_product(*gs)
        elif len(gs) == 1 and len(phis) == 1 and p_sx == 0 and "E000" in s.p:
            value = s.p[f"E{phis[0]}{gs[0][0]}{gs[0][1]}"]
        else:
            raise ValueError(f"no modal integral for the monomial s^{p_sx} phi{phis} G{gs}")
        total += coeff * value
    return total


def _speed_squared(a: sp.Expr, b: sp.Expr, s: _Symbols) -> sp.Expr:
    """|d/dt (a e + b n)|^2 for club-frame coordinates (a, b)."""
    omega = s.dalpha + s.dbeta
    ve = _time_derivative(a, s) - b * omega
    vn = _time_derivative(b, s) + a * omega
    return ve**2 + vn**2


def _fixed_frame(a: sp.Expr, b: sp.Expr, theta: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    return a * sp.cos(theta) - b * sp.sin(theta), a * sp.sin(theta) + b * sp.cos(theta)


def _tidy_for(beta: sp.Symbol):
    def tidy(expr: sp.Expr) -> sp.Expr:
        """sin^2 beta -> 1 - cos^2 beta, so the arm-club terms collapse before CSE."""
        return sp.expand(sp.expand(expr).subs(sp.sin(beta) ** 2, 1 - sp.cos(beta) ** 2))

    return tidy


@cache
def model(n_modes: int, full: bool = False) -> PlanarModel:
    """The description with ``n_modes`` shaft modes (cached per process); ``full`` keeps every order of the
    kinetic energy instead of the second."""
    s = _Symbols(n_modes, full)
    order = 4 if full else 2  # the kinematics are of degree <= 2 in the amplitudes, so 4 keeps everything
    p, n, q = s.p, n_modes, s.q
    half = sp.Rational(1, 2)
    theta = s.alpha + s.beta
    omega = s.dalpha + s.dbeta
    kappa = p["kappa"]

    wrist_a, wrist_b = p["a1"] * sp.cos(s.beta), -p["a1"] * sp.sin(s.beta)
    grip = (wrist_a + p["a2"] / 2, wrist_b)
    y = sum(s.phi[i] * q[i] for i in range(n))
    u = half * sum(s.G[min(i, j), max(i, j)] * q[i] * q[j] for i in range(n) for j in range(n))
    shaft_point = (wrist_a + s.sx - kappa * u, wrist_b + y)
    y_tip = sum(s.sym("t", i) * q[i] for i in range(n))
    slope_rate = sum(s.sym("r", i) * s.dq[i] for i in range(n))
    head = (wrist_a + p["LR"] - kappa * s.quadratic("C"), wrist_b + y_tip)

    kinetic = {
        "arm": half * p["J1"] * s.dalpha**2,
        "grip": half * p["J2"] * omega**2 + half * p["m2"] * sp.expand(_speed_squared(*grip, s)),
        "shaft": half * _integrate_shaft(_truncate(_speed_squared(*shaft_point, s), s, order), s),
        "head": _truncate(
            half * p["mR"] * _speed_squared(*head, s) + half * p["JR"] * (omega + slope_rate) ** 2, s, order
        ),
    }
    height = {
        "grip": _fixed_frame(*grip, theta)[1],
        "shaft": _integrate_shaft(_truncate(_fixed_frame(*shaft_point, theta)[1], s), s),
        "head": _truncate(_fixed_frame(*head, theta)[1], s),
    }
    gravity = p["g0"] * (
        p["m1l1"] * sp.sin(s.alpha) + p["m2"] * height["grip"] + height["shaft"] + p["mR"] * height["head"]
    )
    strain = s.quadratic("K")  # eq 3-9
    rayleigh = half * p["c"] * s.dbeta**2 + half * sum(s.sym("d", i) * s.dq[i] ** 2 for i in range(n))

    # Newton for the club (grip + shaft + head): its linear momentum
    def velocity(a: sp.Expr, b: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
        x, yy = _fixed_frame(a, b, theta)
        return _time_derivative(x, s), _time_derivative(yy, s)

    gv, sv, rv = velocity(*grip), velocity(*shaft_point), velocity(*head)
    momentum = tuple(
        p["m2"] * gv[k] + _integrate_shaft(_truncate(sv[k], s), s) + p["mR"] * _truncate(rv[k], s) for k in range(2)
    )
    # reported head kinematics are eqs 3-33, 3-34, 3-36: centre at a2 + a3 + R along the undeformed
    # axis plus y_c (the millimetre foreshortening stays in the dynamics only)
    head_point = tuple(h.subs(kappa, 0) for h in _fixed_frame(*head, theta))
    wrist_point = (p["a1"] * sp.cos(s.alpha), p["a1"] * sp.sin(s.alpha))
    clamp = (wrist_point[0] + p["a2"] * sp.cos(theta), wrist_point[1] + p["a2"] * sp.sin(theta))
    return PlanarModel(
        name=module_stem(n_modes, full),
        title=f"Flexible-shaft swing, {n_modes} mode{'s' if n_modes > 1 else ''}"
        + (", full kinetic energy" if full else ""),
        source=__name__,
        coordinates=s.Q,
        coordinate_units=("rad", "rad", *("m",) * n),
        labels=("arm", "wrist", *(f"q{i + 1}" for i in range(n))),
        parameters=tuple(p[name] for name in parameter_names(n, full)),
        kinetic=kinetic,
        gravity=sp.expand(gravity),
        strain=sp.expand(strain),
        rayleigh=rayleigh,
        actuators=(Actuator("shoulder", s.alpha), Actuator("wrist", s.beta)),
        holdable=(0, 1),
        club_bodies=("grip", "shaft", "head"),
        head=head_point,  # type: ignore[arg-type]
        wrist=wrist_point,
        club_angle=theta,
        points=((sp.Integer(0), sp.Integer(0)), wrist_point, clamp, head_point),  # type: ignore[arg-type]
        club_momentum=momentum,  # type: ignore[arg-type]
        club_mass=p["m2"] + p["m3"] + p["mR"],
        gravity_symbol=p["g0"],
        tidy=_tidy_for(s.beta),
        kernel_tidy=collect_by_rates((s.dalpha, s.dbeta, *s.dq)),
        extras={"tip_deflection_m": y_tip, "tip_foreshortening_m": s.quadratic("C")},  # eq 3-33; u(a3)
        notes=(
            "Q = [alpha, beta, q_1..q_m] (rad, rad, m); the head is the centre of eqs 3-33, 3-34, 3-36;",
            "points are the shoulder, wrist, the shaft's clamp at the grip's end and the head centre.",
        ),
    )


@cache
def derive_modes(n_modes: int, full: bool = False) -> Derivation:
    """The derived equations for ``n_modes`` modes (cached per process, shared with the registry's cache)."""
    if n_modes in COMMITTED_MODES:
        from golfswing.models.derivation import derivation

        return derivation(module_stem(n_modes, full))
    return derive(model(n_modes, full))


COMMITTED_MODES = (1, 2, 3)
MODELS = {module_stem(n, full): partial(model, n, full) for n in COMMITTED_MODES for full in (False, True)}
