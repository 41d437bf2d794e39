"""Direct collocation of multi-phase optimal-control problems, solved by IPOPT through CasADi.

Nothing here knows about golf.  A problem is data: a sequence of phases, each
with its own dynamics x' = f(x, u, t), control and state bounds, path
constraints, running cost and a free duration; boundary constraints and a
Mayer objective on the phases' end points; a fixed initial state.  The states
are continuous across phase boundaries (the last node of one phase is the
first node of the next), the controls are piecewise constant on each mesh
interval, or (``control_order=1``) piecewise linear and continuous inside a
phase, so that a solution can be re-run exactly by any integrator that
restarts at the interval boundaries.

Transcription: Legendre-Gauss-Radau collocation of degree ``d`` (default 3,
order 2d - 1 = 5 on smooth arcs) on each mesh interval, the interval lengths
being fixed fractions of the phase's free duration; the state polynomial of an
interval interpolates its start node and the ``d`` collocation points, the last
of which is the interval's end (Radau), and the dynamics hold at the ``d``
collocation points.  The NLP is built from CasADi SX expressions and solved by
IPOPT (``casadi.nlpsol``).  A solution counts only when IPOPT reports
``Solve_Succeeded``; :attr:`OCPSolution.success` says so and callers must check
it.

References: C. R. Hargraves and S. W. Paris, "Direct trajectory optimization
using nonlinear programming and collocation", J. Guid. Control Dyn. 10 (1987);
L. T. Biegler, *Nonlinear Programming* (SIAM 2010), ch. 10 (Radau collocation on
finite elements); J. A. E. Andersson et al., "CasADi", Math. Prog. Comp. 11
(2019); A. Waechter and L. T. Biegler, "On the implementation of an
interior-point filter line-search algorithm" (IPOPT), Math. Prog. 106 (2006).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]
Symbolic = Any  # casadi.SX: casadi is imported where the problem is transcribed
Dynamics = Callable[[Symbolic, Symbolic, Symbolic], Symbolic]
"""(x, u, t) -> x' as CasADi expressions."""


@dataclass(frozen=True)
class PathConstraint:
    """lower <= function(x, u, t) <= upper at every collocation point of a phase (and its first node).

    ``lower_at(s)``, when given, is the lower bound at a point a fraction s in [0, 1] of the way through the
    phase (by its mesh, so a number, not a variable) instead of ``lower``: a margin that fades out towards the
    phase's end, for example.
    """

    name: str
    function: Callable[[Symbolic, Symbolic, Symbolic], Symbolic]
    lower: float | Sequence[float]
    upper: float | Sequence[float]
    lower_at: Callable[[float], float | Sequence[float]] | None = None


@dataclass(frozen=True)
class Phase:
    """One phase: dynamics, bounds and mesh.  Set lower = upper to fix a control or a state component.

    ``mesh`` gives the interval lengths as fractions of the phase's duration
    (they are normalised to sum to 1); by default ``intervals`` equal ones.
    ``running_cost(x, u, t)`` is integrated over the phase by the collocation
    quadrature and added to the objective (minimized).
    """

    name: str
    n_states: int
    n_controls: int
    dynamics: Dynamics
    control_lower: Sequence[float]
    control_upper: Sequence[float]
    duration_bounds: tuple[float, float]
    intervals: int = 20
    mesh: Sequence[float] | None = None
    state_lower: Sequence[float] | None = None
    state_upper: Sequence[float] | None = None
    path: Sequence[PathConstraint] = ()
    running_cost: Callable[[Symbolic, Symbolic, Symbolic], Symbolic] | None = None
    control_order: int = 0  # 0: constant on each interval; 1: linear between the nodes, continuous in the phase
    # tau in (0, 1) inside every interval where the path constraints hold too, on the state polynomial (a path
    # constraint checked only at the collocation points may be broken between them)
    check_points: Sequence[float] = ()

    def fractions(self) -> Array:
        """Interval lengths as fractions of the duration, summing to 1."""
        if self.mesh is None:
            return np.full(self.intervals, 1.0 / self.intervals)
        f = np.asarray(self.mesh, dtype=float)
        if f.ndim != 1 or len(f) == 0 or np.any(~np.isfinite(f)) or np.any(f <= 0):
            raise ValueError(f"phase {self.name!r}: the mesh must be positive interval lengths")
        return f / f.sum()

    @property
    def n_intervals(self) -> int:
        return len(self.fractions())


class Ends:
    """Symbolic access to the phases' end points, for boundary constraints and the objective."""

    def __init__(self) -> None:
        self.x_start: list[Symbolic] = []
        self.x_end: list[Symbolic] = []
        self.u_start: list[Symbolic] = []
        self.u_end: list[Symbolic] = []
        self.t_start: list[Symbolic] = []
        self.t_end: list[Symbolic] = []
        self.duration: list[Symbolic] = []


@dataclass(frozen=True)
class BoundaryConstraint:
    """lower <= function(ends) <= upper on the phases' end points (:class:`Ends`)."""

    name: str
    function: Callable[[Ends], Symbolic]
    lower: float | Sequence[float]
    upper: float | Sequence[float]


@dataclass(frozen=True)
class Problem:
    """A multi-phase optimal-control problem: minimize mayer(ends) + the phases' running costs."""

    phases: Sequence[Phase]
    initial_state: Sequence[float]
    mayer: Callable[[Ends], Symbolic] | None = None
    boundary: Sequence[BoundaryConstraint] = ()
    degree: int = 3


@dataclass(frozen=True)
class Guess:
    """An initial guess: each phase's duration, and its state and control as functions of tau in [0, 1]."""

    durations: Sequence[float]
    states: Sequence[Callable[[float], Sequence[float]]]
    controls: Sequence[Callable[[float], Sequence[float]]]


@dataclass(frozen=True)
class SolverOptions:
    """IPOPT settings; ``tol`` is IPOPT's convergence tolerance on the scaled NLP error.

    ``on_iteration(iteration, objective)`` is called after every IPOPT iteration
    (CasADi's ``iteration_callback``); an exception raised from it stops IPOPT at
    once and propagates from :meth:`Transcription.solve`.
    """

    tol: float = 1e-10
    max_iter: int = 3000
    print_level: int = 0
    extra: dict[str, Any] = field(default_factory=dict)
    on_iteration: Callable[[int, float], None] | None = None
    expand: bool = False  # CasADi's expand: the NLP's MX graph turned into SX (faster to evaluate, slower to build)
    #: Without ``expand``: the constraint Jacobian and the Lagrangian's Hessian assembled from each interval's own,
    #: differentiated once in SX (:class:`_StructuredDerivatives`); False leaves them to CasADi's MX differentiation.
    #: The same matrices to rounding, but IPOPT's path may then differ in its last digits, so it is off unless
    #: asked (the flexible problem asks: its refined meshes are too large to expand).
    structured_derivatives: bool = False


def _iteration_callback(n_variables: int, n_constraints: int, hook: Callable[[int, float], None]) -> Any:
    """A CasADi callback that hands IPOPT's iterations to ``hook`` and stops IPOPT when the hook raises."""
    import casadi

    class IterationCallback(casadi.Callback):  # type: ignore[misc]
        def __init__(self) -> None:
            casadi.Callback.__init__(self)
            self.iteration = 0
            self.error: BaseException | None = None
            self.construct("iteration_callback", {})

        def get_n_in(self) -> int:
            return int(casadi.nlpsol_n_out())

        def get_n_out(self) -> int:
            return 1

        def get_name_in(self, i: int) -> str:
            return str(casadi.nlpsol_out(i))

        def get_name_out(self, i: int) -> str:
            return "stop"

        def get_sparsity_in(self, i: int) -> Any:
            size = {"f": 1, "x": n_variables, "lam_x": n_variables, "g": n_constraints, "lam_g": n_constraints}
            rows = size.get(str(casadi.nlpsol_out(i)))
            return casadi.Sparsity(0, 0) if rows is None else casadi.Sparsity.dense(rows)

        def eval(self, arg: Any) -> list[int]:
            if self.error is not None:
                return [1]
            try:
                hook(self.iteration, float(arg[casadi.nlpsol_out().index("f")]))
            except BaseException as exc:  # handed back to the caller after IPOPT stops
                self.error = exc
                return [1]
            self.iteration += 1
            return [0]

    return IterationCallback()


def radau_scheme(degree: int) -> tuple[Array, Array, Array, Array]:
    """(tau, C, D, B) of Radau collocation: tau = [0, tau_1..tau_d = 1] on the unit interval.

    C[j, r] = L_j'(tau_r) (the state polynomial's slope at point r is sum_j C[j, r] X_j / h),
    D[j] = L_j(1) (its end value), B[j] = integral of L_j over [0, 1] (the quadrature
    weight), with L_j the Lagrange basis polynomials of the points tau.
    """
    if not 1 <= degree <= 9:
        raise ValueError(f"collocation degree {degree}: must be 1..9")
    # Radau IIA points: the roots of P_d(2 tau - 1) - P_{d-1}(2 tau - 1) on (0, 1], the last being 1
    legendre = np.polynomial.legendre
    coefficients = np.zeros(degree + 1)
    coefficients[degree], coefficients[degree - 1] = 1.0, -1.0
    roots = np.sort(np.real(legendre.legroots(coefficients)))
    tau = np.concatenate([[0.0], (roots + 1.0) / 2.0])
    tau[-1] = 1.0
    n = degree + 1
    C, D, B = np.zeros((n, n)), np.zeros(n), np.zeros(n)
    for j, basis in enumerate(_lagrange_basis(tau)):
        D[j] = basis(1.0)
        slope = basis.deriv()
        C[j] = slope(tau)
        B[j] = basis.integ()(1.0)
    return tau, C, D, B


def _lagrange_basis(tau: Array) -> list[np.polynomial.Polynomial]:
    """The Lagrange basis polynomials L_j of the points ``tau`` (L_j(tau_r) = 1 if j = r, else 0)."""
    basis = []
    for j in range(len(tau)):
        polynomial = np.polynomial.Polynomial([1.0])
        for r in range(len(tau)):
            if r != j:
                polynomial = polynomial * np.polynomial.Polynomial([-tau[r], 1.0]) / (tau[j] - tau[r])
        basis.append(polynomial)
    return basis


@dataclass(frozen=True)
class PhaseSolution:
    """One phase of a solution: nodes, collocation points and the piecewise-constant control."""

    name: str
    t0: float
    t1: float
    node_times: Array  # (N + 1,)
    node_states: Array  # (N + 1, n)
    point_times: Array  # (N, d): collocation points
    point_states: Array  # (N, d, n)
    controls: Array  # (N, m): the control at each interval's start
    tau: Array
    controls_end: Array | None = None  # (N, m): at each interval's end (None: constant on each interval)

    @property
    def duration(self) -> float:
        return self.t1 - self.t0

    def interval_of(self, t: float) -> int:
        i = int(np.searchsorted(self.node_times, t, side="right") - 1)
        return min(max(i, 0), len(self.controls) - 1)

    def state_at(self, t: float) -> Array:
        """The state polynomial of the interval containing ``t`` evaluated at ``t``."""
        i = self.interval_of(t)
        a, b = self.node_times[i], self.node_times[i + 1]
        s = 0.0 if b <= a else (t - a) / (b - a)
        values = np.vstack([self.node_states[i], self.point_states[i]])
        return _lagrange_weights(self.tau, s) @ values

    def control_at(self, t: float) -> Array:
        i = self.interval_of(t)
        if self.controls_end is None:
            return self.controls[i]
        a, b = self.node_times[i], self.node_times[i + 1]
        s = 0.0 if b <= a else min(max((t - a) / (b - a), 0.0), 1.0)
        return self.controls[i] + s * (self.controls_end[i] - self.controls[i])


@dataclass(frozen=True)
class OCPSolution:
    """IPOPT's answer on one mesh.  Use it only when ``success`` is true."""

    phases: tuple[PhaseSolution, ...]
    objective: float
    status: str
    success: bool
    iterations: int
    solve_time_s: float
    constraint_violation: float
    n_variables: int
    n_constraints: int
    boundary_values: dict[str, Array]

    @property
    def final_time(self) -> float:
        return self.phases[-1].t1

    def phase(self, name: str) -> PhaseSolution:
        for p in self.phases:
            if p.name == name:
                return p
        raise KeyError(name)


def _vector(value: float | Sequence[float], size: int) -> list[float]:
    if isinstance(value, (int, float)):
        return [float(value)] * size
    out = [float(v) for v in value]
    if len(out) != size:
        raise ValueError(f"expected {size} values, got {len(out)}")
    return out


def _bounds(lower: Sequence[float] | None, upper: Sequence[float] | None, size: int) -> tuple[list[float], list[float]]:
    lo = [-math.inf] * size if lower is None else _vector(lower, size)
    hi = [math.inf] * size if upper is None else _vector(upper, size)
    return lo, hi


class _NLP:
    """Variables, constraints and their bounds as they are added."""

    def __init__(self) -> None:
        self.w: list[Symbolic] = []
        self.lbw: list[float] = []
        self.ubw: list[float] = []
        self.g: list[Symbolic] = []
        self.lbg: list[float] = []
        self.ubg: list[float] = []
        self.g_names: list[str] = []
        self.mapped_rows: list[tuple[int, int, int]] = []  # (first row, mapped call, its output) of mapped blocks

    def variable(self, name: str, rows: int, columns: int, lower: list[float], upper: list[float]) -> Symbolic:
        """A rows x columns block of variables, each column bounded by ``lower``/``upper``."""
        import casadi

        v = casadi.MX.sym(name, rows, columns)
        self.w.append(casadi.vec(v))
        self.lbw += lower * columns
        self.ubw += upper * columns
        return v

    def constrain(
        self,
        name: str,
        expression: Symbolic,
        lower: float | Sequence[float],
        upper: float | Sequence[float],
        mapped: tuple[int, int] | None = None,
    ) -> None:
        """lower <= expression <= upper; matrix expressions are taken column by column, bounds per row.
        ``mapped`` = (call, output) when the expression is that output of a mapped interval function."""
        import casadi

        rows, columns = int(expression.shape[0]), int(expression.shape[1])
        if mapped is not None:
            self.mapped_rows.append((len(self.lbg), *mapped))
        self.g.append(casadi.vec(expression))
        self.lbg += _vector(lower, rows) * columns
        self.ubg += _vector(upper, rows) * columns
        self.g_names += [name] * (rows * columns)


def _interval_function(phase: Phase, C: Array, B: Array, tau: Array) -> Any:
    """One mesh interval's collocation residuals, path values at its points and quadrature of the running cost.

    The path values are taken at the collocation points, then at the phase's ``check_points`` (on the state
    polynomial through the interval's start node and collocation points).

    F(x_start, xc, u_start, u_end, h, t_start) with xc the n x d states at the collocation points; built once per phase
    from SX symbols and mapped over the phase's intervals (so the NLP's derivatives are built once, not N times).
    """
    import casadi

    n, m, d = phase.n_states, phase.n_controls, len(tau) - 1
    x_start, xc = casadi.SX.sym("x_start", n), casadi.SX.sym("xc", n, d)
    u_a, u_b = casadi.SX.sym("u_start", m), casadi.SX.sym("u_end", m)
    h, t_start = casadi.SX.sym("h"), casadi.SX.sym("t_start")
    stack = [x_start, *[xc[:, j] for j in range(d)]]
    residuals, path, cost = [], [], casadi.SX(0.0)
    for j in range(1, d + 1):
        t = t_start + float(tau[j]) * h
        u = u_a + float(tau[j]) * (u_b - u_a)
        slope = float(C[0, j]) * stack[0]
        for r in range(1, d + 1):
            slope = slope + float(C[r, j]) * stack[r]
        residuals.append(h * phase.dynamics(stack[j], u, t) - slope)
        path.append(
            casadi.vertcat(*[c.function(stack[j], u, t) for c in phase.path]) if phase.path else casadi.SX(0, 1)
        )
        if phase.running_cost is not None:
            cost = cost + float(B[j]) * h * phase.running_cost(stack[j], u, t)
    if phase.path:
        for s in phase.check_points:
            weights = _lagrange_weights(tau, float(s))
            x = sum((float(w) * stack[r] for r, w in enumerate(weights)), casadi.SX.zeros(n))
            u = u_a + float(s) * (u_b - u_a)
            path.append(casadi.vertcat(*[c.function(x, u, t_start + float(s) * h) for c in phase.path]))
    return casadi.Function(
        "interval",
        [x_start, xc, u_a, u_b, h, t_start],
        [casadi.horzcat(*residuals), casadi.horzcat(*path), cost],
    )


class _StructuredDerivatives:
    """The NLP's constraint Jacobian and Lagrangian Hessian, assembled interval by interval.

    CasADi differentiates a mapped function inside an MX graph by seeding it once per colour of the whole
    Jacobian: on the flexible driver (160 intervals) an IPOPT iteration then took 3.2 s, 0.56 s of it in the
    Jacobian and 2.5 s in the Hessian, against 9 ms for the constraints themselves.  Here each interval
    function's Jacobian and Hessian are derived once in SX and mapped; since every interval's arguments z_k are
    affine in the NLP's variables w (z = A w + b, A constant), its part of the Jacobian is J_k A_k and of the
    Hessian A_k^T H_k A_k.  The rest of the NLP (boundary constraints, first nodes' path constraints, the Mayer
    term) is left to CasADi.  The result is the same matrices (a test compares them with CasADi's own).
    """

    def __init__(self, w: Symbolic, nlp: _NLP, calls: list[tuple[Any, int, list[Symbolic], bool]], mayer: Symbolic):
        import casadi

        n_rows = len(nlp.lbg)
        lam_f, lam_g = casadi.MX.sym("lam_f"), casadi.MX.sym("lam_g", n_rows)
        p = casadi.MX.sym("p", 0, 1)
        mapped = {row: (call, output) for row, call, output in nlp.mapped_rows}
        multipliers: dict[int, dict[int, Symbolic]] = {}
        blocks, rest, row = [], lam_f * mayer, 0
        stacked = [self._stacked(arguments) for _, _, arguments, _ in calls]
        selections = [casadi.evalf(casadi.jacobian(z, w)) for z in stacked]
        for expression in nlp.g:
            size = int(expression.shape[0])
            if row in mapped:
                call, output = mapped[row]
                function, count, arguments, _ = calls[call]
                jacobians = self._interval_jacobian(function, output).map(count)(*arguments)
                blocks.append(casadi.mtimes(self._diagonal(jacobians, count), selections[call]))
                multipliers.setdefault(call, {})[output] = casadi.reshape(lam_g[row : row + size], size // count, count)
            else:
                blocks.append(casadi.jacobian(expression, w))
                rest = rest + casadi.dot(lam_g[row : row + size], expression)
            row += size
        hessian = casadi.hessian(rest, w)[0]
        for call, (function, count, arguments, has_cost) in enumerate(calls):
            weights = multipliers.get(call, {})
            hessians = self._interval_hessian(function, sorted(weights), has_cost).map(count)(
                *arguments, *[weights[o] for o in sorted(weights)], casadi.repmat(lam_f, 1, count)
            )
            A = selections[call]
            hessian = hessian + casadi.mtimes([A.T, self._diagonal(hessians, count), A])
        g = casadi.vertcat(*nlp.g)
        self.jacobian = casadi.Function("nlp_jac_g", [w, p], [g, casadi.vertcat(*blocks)], ["x", "p"], ["g", "jac_g_x"])
        self.hessian = casadi.Function(
            "nlp_hess_l",
            [w, p, lam_f, lam_g],
            [casadi.triu(hessian)],
            ["x", "p", "lam_f", "lam_g"],
            ["triu_hess_gamma_x_x"],
        )

    @staticmethod
    def _stacked(arguments: list[Symbolic]) -> Symbolic:
        """vec of the intervals' arguments, interval after interval (each column-major, as ``_symbols`` orders)."""
        import casadi

        count = int(arguments[0].shape[1])
        return casadi.vec(casadi.vertcat(*[casadi.reshape(a, int(a.numel()) // count, count) for a in arguments]))

    @staticmethod
    def _symbols(function: Any) -> tuple[list[Any], Any]:
        import casadi

        inputs = [casadi.SX.sym(f"z{i}", function.sparsity_in(i)) for i in range(function.n_in())]
        return inputs, casadi.vertcat(*[casadi.vec(v) for v in inputs])

    def _interval_jacobian(self, function: Any, output: int) -> Any:
        import casadi

        inputs, z = self._symbols(function)
        value = casadi.vec(function(*inputs)[output])
        return casadi.Function("interval_jacobian", inputs, [casadi.densify(casadi.jacobian(value, z))])

    def _interval_hessian(self, function: Any, outputs: list[int], has_cost: bool) -> Any:
        import casadi

        inputs, z = self._symbols(function)
        values = function(*inputs)
        weights = [casadi.SX.sym(f"lam{o}", int(values[o].numel())) for o in outputs]
        sigma = casadi.SX.sym("sigma")
        lagrangian = sum((casadi.dot(lam, casadi.vec(values[o])) for lam, o in zip(weights, outputs)), casadi.SX(0.0))
        if has_cost:
            lagrangian = lagrangian + sigma * values[2]
        hessian = casadi.densify(casadi.hessian(lagrangian, z)[0])
        return casadi.Function("interval_hessian", [*inputs, *weights, sigma], [hessian])

    @staticmethod
    def _diagonal(mapped: Any, count: int) -> Any:
        """The block diagonal of a map's horizontally stacked outputs, one block per interval."""
        import casadi

        width = int(mapped.shape[1]) // count
        return casadi.diagcat(*casadi.horzsplit(mapped, width))


def _lagrange_slopes(tau: Array, s: float) -> Array:
    """The derivatives of the Lagrange basis polynomials of the points ``tau`` at s (per unit of tau)."""
    return np.array([basis.deriv()(s) for basis in _lagrange_basis(tau)])


def collocation_defects(
    phase: PhaseSolution, dynamics: Callable[[Any, Any, Any], Any], at: Sequence[float] = (0.25, 0.5, 0.75)
) -> Array:
    """How far each interval's state polynomial is from solving x' = f(x, u, t) between its collocation points.

    Per interval: the largest over the points ``at`` (tau in (0, 1)) and the state components of
    h |p'(tau) - f(p(tau), u(tau), t)| / scale, with h the interval's length and scale each component's largest
    magnitude over the phase's nodes (at least 1e-3): an estimate of the local error relative to the state, to
    say where a mesh needs more intervals (J. T. Betts, *Practical Methods for Optimal Control and Estimation
    Using Nonlinear Programming*, 2nd ed., SIAM 2010, sec. 4.7).  ``dynamics`` is evaluated on numbers.
    """
    scale = np.maximum(np.abs(phase.node_states).max(axis=0), 1e-3)
    ends = phase.controls if phase.controls_end is None else phase.controls_end
    weights = [(float(s), _lagrange_weights(phase.tau, float(s)), _lagrange_slopes(phase.tau, float(s))) for s in at]
    defects = np.zeros(len(phase.controls))
    for i in range(len(phase.controls)):
        a, b = phase.node_times[i], phase.node_times[i + 1]
        h = b - a
        if h <= 0.0:
            continue
        values = np.vstack([phase.node_states[i], phase.point_states[i]])
        for s, w, dw in weights:
            u = phase.controls[i] + s * (ends[i] - phase.controls[i])
            f = np.asarray(dynamics(w @ values, u, a + s * h), dtype=float).reshape(-1)
            defects[i] = max(defects[i], float(np.max(np.abs(dw @ values - h * f) / scale)))
    return defects


def _lagrange_weights(tau: Array, s: float) -> Array:
    """The Lagrange basis polynomials of the points ``tau`` at s (the state polynomial is their sum with X_j)."""
    weights = np.ones(len(tau))
    for j in range(len(tau)):
        for r in range(len(tau)):
            if r != j:
                weights[j] *= (s - tau[r]) / (tau[j] - tau[r])
    return weights


def _check_positions(phase: Phase, tau: Array, offsets: Array, fractions: Array) -> Array:
    """Where in the phase (fraction of its duration) each column of the path values lies, in their order."""
    inside = np.concatenate([tau[1:], np.asarray(phase.check_points, dtype=float)])
    return (offsets[:-1, None] + inside[None, :] * fractions[:, None]).reshape(-1)


def _path_lower(phase: Phase, s: float, rows: Sequence[int]) -> list[float]:
    """The path constraints' lower bounds at a point a fraction s through the phase."""
    return [v for c, r in zip(phase.path, rows) for v in _vector(c.lower if c.lower_at is None else c.lower_at(s), r)]


class Transcription:
    """A problem transcribed once (the NLP and IPOPT built), to be solved from any number of guesses.

    For Radau points the last collocation point of an interval is its end, so the
    states at the mesh nodes are the last collocation states of each interval and
    continuity inside a phase holds by construction; a phase starts from the
    previous phase's last state (or the fixed initial state).
    """

    def __init__(self, problem: Problem, options: SolverOptions = SolverOptions()) -> None:
        import casadi

        self.problem = problem
        tau, C, _, B = radau_scheme(problem.degree)
        self.tau = tau
        d = problem.degree
        nlp = _NLP()
        ends = Ends()
        objective: Symbolic = casadi.MX(0.0)
        x0 = [float(v) for v in problem.initial_state]
        n0 = problem.phases[0].n_states
        if len(x0) != n0:
            raise ValueError(f"initial state has {len(x0)} values, the first phase {n0} states")
        start: Symbolic = casadi.MX(casadi.DM(x0))
        t_start: Symbolic = casadi.MX(0.0)
        layout: list[dict[str, Any]] = []
        calls: list[tuple[Any, int, list[Symbolic], bool]] = []  # each phase's interval function, mapped
        for k, phase in enumerate(problem.phases):
            n, m = phase.n_states, phase.n_controls
            if int(start.shape[0]) != n:
                raise ValueError(f"phase {phase.name!r} has {n} states, the phase before it {int(start.shape[0])}")
            fractions = phase.fractions()
            N = len(fractions)
            offsets = np.concatenate([[0.0], np.cumsum(fractions)])
            lo_x, hi_x = _bounds(phase.state_lower, phase.state_upper, n)
            lo_u, hi_u = _bounds(phase.control_lower, phase.control_upper, m)
            duration = nlp.variable(f"T{k}", 1, 1, [phase.duration_bounds[0]], [phase.duration_bounds[1]])
            if phase.control_order not in (0, 1):
                raise ValueError(f"phase {phase.name!r}: control order must be 0 or 1")
            controls = nlp.variable(f"U{k}", m, N + phase.control_order, lo_u, hi_u)
            u_start, u_end = (controls, controls) if phase.control_order == 0 else (controls[:, :-1], controls[:, 1:])
            points = nlp.variable(f"X{k}", n, d * N, lo_x, hi_x)
            nodes = casadi.horzcat(start, points[:, d - 1 :: d])
            h = duration * casadi.DM(fractions).T
            t_intervals = t_start + duration * casadi.DM(offsets[:-1]).T
            interval = _interval_function(phase, C, B, tau)
            arguments = [nodes[:, :-1], points, u_start, u_end, h, t_intervals]
            residual, path, cost = interval.map(N)(*arguments)
            calls.append((interval, N, arguments, phase.running_cost is not None))
            nlp.constrain("dynamics", residual, 0.0, 0.0, mapped=(len(calls) - 1, 0))
            if phase.path:
                # the phase's first node, then every collocation point (the others' nodes are points already)
                # and check point
                values = [c.function(start, controls[:, 0], t_start) for c in phase.path]
                rows = [int(v.shape[0]) for v in values]
                upper = [v for c, r in zip(phase.path, rows) for v in _vector(c.upper, r)]
                nlp.constrain("path", casadi.vertcat(*values), _path_lower(phase, 0.0, rows), upper)
                positions = _check_positions(phase, tau, offsets, fractions)
                lower = [v for s in positions for v in _path_lower(phase, float(s), rows)]
                nlp.constrain("path", casadi.vec(path), lower, upper * len(positions), mapped=(len(calls) - 1, 1))
            if phase.running_cost is not None:
                objective = objective + casadi.sum2(cost)
            ends.x_start.append(start)
            ends.t_start.append(t_start)
            ends.duration.append(duration)
            ends.u_start.append(controls[:, 0])
            ends.u_end.append(controls[:, -1])  # the last interval's (order 0) or the last node's (order 1)
            start = nodes[:, -1]
            t_end = t_start + duration
            ends.x_end.append(start)
            ends.t_end.append(t_end)
            layout.append(
                {
                    "T": duration,
                    "t0": t_start,
                    "nodes": nodes,
                    "points": points,
                    "controls": controls,
                    "fractions": fractions,
                }
            )
            t_start = t_end
        for c in problem.boundary:
            nlp.constrain(c.name, casadi.vertcat(c.function(ends)), c.lower, c.upper)
        mayer: Symbolic = casadi.MX(0.0)
        if problem.mayer is not None:
            mayer = problem.mayer(ends)
            objective = objective + mayer
        w = casadi.vertcat(*nlp.w)
        g = casadi.vertcat(*nlp.g)
        settings = {
            "ipopt.tol": options.tol,
            "ipopt.max_iter": options.max_iter,
            "ipopt.print_level": options.print_level,
            "ipopt.sb": "yes",
            "print_time": False,
            "expand": options.expand,
            **{f"ipopt.{k}": v for k, v in options.extra.items()},
        }
        self.iteration_callback = None  # kept alive as long as the solver that calls it
        if options.on_iteration is not None:
            self.iteration_callback = _iteration_callback(int(w.shape[0]), int(g.shape[0]), options.on_iteration)
            settings["iteration_callback"] = self.iteration_callback
        if options.structured_derivatives and not options.expand:
            derivatives = _StructuredDerivatives(w, nlp, calls, mayer)
            settings["jac_g"], settings["hess_lag"] = derivatives.jacobian, derivatives.hessian
        self.solver = casadi.nlpsol("collocation", "ipopt", {"x": w, "f": objective, "g": g}, settings)
        self.read = casadi.Function("read", [w], _flatten_layout(layout))
        self.layout = layout
        self.nlp = nlp
        self.n_variables = int(w.shape[0])
        self.n_constraints = int(g.shape[0])

    def initial_point(self, guess: Guess) -> list[float]:
        """The NLP's starting point from a guess (in the order of the variable blocks), moved inside the bounds."""
        values: list[float] = []
        d = self.problem.degree
        for k, entry in enumerate(self.layout):
            fractions = entry["fractions"]
            offsets = np.concatenate([[0.0], np.cumsum(fractions)])
            values.append(float(guess.durations[k]))
            order = self.problem.phases[k].control_order
            where = offsets[:-1] + 0.5 * fractions if order == 0 else offsets
            for s in where:
                values += [float(v) for v in np.asarray(guess.controls[k](float(s)), float).reshape(-1)]
            for i, f in enumerate(fractions):
                for j in range(1, d + 1):
                    state = guess.states[k](offsets[i] + self.tau[j] * f)
                    values += [float(v) for v in np.asarray(state, float).reshape(-1)]
        lo, hi = np.asarray(self.nlp.lbw), np.asarray(self.nlp.ubw)
        return np.minimum(np.maximum(np.asarray(values, dtype=float), lo), hi).tolist()

    def solve(self, guess: Guess) -> OCPSolution:
        """IPOPT from ``guess``; check ``success`` before using the answer."""
        nlp = self.nlp
        callback = self.iteration_callback
        if callback is not None:
            callback.iteration, callback.error = 0, None
        started = time.perf_counter()
        result = self.solver(x0=self.initial_point(guess), lbx=nlp.lbw, ubx=nlp.ubw, lbg=nlp.lbg, ubg=nlp.ubg)
        elapsed = time.perf_counter() - started
        if callback is not None and callback.error is not None:
            raise callback.error
        stats = self.solver.stats()
        status = str(stats.get("return_status", "unknown"))
        phases = _phase_solutions(self.problem, self.layout, self.read(result["x"]), self.tau)
        g_value = np.asarray(result["g"], dtype=float).reshape(-1)
        lbg, ubg = np.asarray(nlp.lbg), np.asarray(nlp.ubg)
        violation = float(np.max(np.concatenate([[0.0], lbg - g_value, g_value - ubg])))
        names = np.asarray(nlp.g_names)
        boundary_values = {c.name: g_value[names == c.name] for c in self.problem.boundary}
        return OCPSolution(
            phases=phases,
            objective=float(result["f"]),
            status=status,
            success=status == "Solve_Succeeded",
            iterations=int(stats.get("iter_count", -1)),
            solve_time_s=elapsed,
            constraint_violation=violation,
            n_variables=self.n_variables,
            n_constraints=self.n_constraints,
            boundary_values=boundary_values,
        )


def solve(problem: Problem, guess: Guess, options: SolverOptions = SolverOptions()) -> OCPSolution:
    """Transcribe ``problem`` by Radau collocation and solve it with IPOPT from ``guess``."""
    return Transcription(problem, options).solve(guess)


def _flatten_layout(layout: list[dict[str, Any]]) -> list[Symbolic]:
    out = []
    for entry in layout:
        out += [entry["T"], entry["t0"], entry["nodes"], entry["points"], entry["controls"]]
    return out


def _phase_solutions(
    problem: Problem, layout: list[dict[str, Any]], read_out: Sequence[Any], tau: Array
) -> tuple[PhaseSolution, ...]:
    d = problem.degree
    phases = []
    for k, (phase, entry) in enumerate(zip(problem.phases, layout)):
        T = float(read_out[5 * k])
        t0 = float(read_out[5 * k + 1])
        nodes = np.asarray(read_out[5 * k + 2], dtype=float).T
        fractions = np.asarray(entry["fractions"])
        N = len(fractions)
        points = np.asarray(read_out[5 * k + 3], dtype=float).T.reshape(N, d, phase.n_states)
        controls = np.asarray(read_out[5 * k + 4], dtype=float).T.reshape(-1, phase.n_controls)
        controls, controls_end = (controls, None) if phase.control_order == 0 else (controls[:-1], controls[1:])
        offsets = np.concatenate([[0.0], np.cumsum(fractions)])
        node_times = t0 + T * offsets
        point_times = t0 + T * (offsets[:-1, None] + tau[None, 1:] * fractions[:, None])
        phases.append(
            PhaseSolution(phase.name, t0, t0 + T, node_times, nodes, point_times, points, controls, tau, controls_end)
        )
    return tuple(phases)


def guess_from_solution(solution: OCPSolution) -> Guess:
    """A guess that interpolates a solution (for a re-solve on another mesh or with a changed structure)."""
    states, controls = [], []
    for p in solution.phases:
        states.append(lambda s, p=p: p.state_at(p.t0 + s * p.duration))
        controls.append(lambda s, p=p: p.control_at(p.t0 + s * p.duration))
    return Guess([p.duration for p in solution.phases], states, controls)
