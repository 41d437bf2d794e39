"""The interface every swing model implements: parameters plus generated equations.

A swing model is data -- its parameter set and the numeric parameter vector
``p`` of its generated equations -- plus the numba module generated from its
sympy derivation (:mod:`golfswing.models.derivation`).  Its generalized
coordinates ``q`` start with the arm angle and the wrist (club-relative)
angle; the equations are

    M(q) q'' = f(q, q') + B u,

with u the actuator torques (``actuators``) and B the generated actuation
matrix.  Held coordinates (the locked wrist, the wrist on its stopper, the
braked arm) have q'' = 0; :meth:`SwingModel.constrained_accelerations`
returns q'' and the torques that hold them.  :func:`plastic_stop` is the
stopper's impulse.  Nothing here knows how the equations are integrated or
which equations they are.
"""

from __future__ import annotations

import types
from collections.abc import Callable, Sequence
from typing import ClassVar

import numpy as np
from numpy.typing import NDArray

from golfswing.params.base import ParameterSet

Vector = NDArray[np.float64]

ARM = 0
WRIST = 1

_REGISTRY: dict[str, type[SwingModel]] = {}


class SwingModel:
    """Equations of motion of an arm + club swing in the swing plane.

    Subclasses set ``name``, build ``params`` and call :meth:`bind` with the
    generated module and the parameter vector; they provide
    :meth:`initial_state` and :attr:`head_mass`.  A subclass that sets
    ``params_type`` is the model of that parameter family (see
    :mod:`golfswing.models.registry`).
    """

    name: ClassVar[str]
    params_type: ClassVar[type[ParameterSet] | None] = None
    params: ParameterSet
    equations: types.ModuleType
    """The generated numba module (:mod:`golfswing.models.generated`)."""
    p: Vector
    """The parameter vector, ordered as ``equations.PARAMETER_NAMES``."""
    drive: NDArray[np.float64]
    """(n_actuators, 2): actuator torques u = drive @ (tau_shoulder, tau_wrist) of the two-channel phase machine."""

    state_derivative: Callable[[Vector, float, float, bool], Vector]
    """Compiled right-hand side of the phase machine's whole state.

    ``state_derivative(y, tau_shoulder, tau_wrist, locked)`` returns d/dt of
    y = [q, q', W_shoulder, W_wrist, E_dissipated] (rad, rad/s, J).
    """

    def __init_subclass__(cls, **kwargs: object) -> None:
        super().__init_subclass__(**kwargs)
        params_type = cls.__dict__.get("params_type")
        if params_type is not None:
            _REGISTRY[params_type.model] = cls

    # -- binding to the generated code -----------------------------------------
    def bind(
        self,
        equations: types.ModuleType,
        values: Sequence[float] | dict[str, float],
        drive: Sequence[Sequence[float]] | None = None,
    ) -> None:
        """Attach the generated module, the parameter values (a vector or a mapping by name) and the drive."""
        self.equations = equations
        if isinstance(values, dict):
            missing = [k for k in equations.PARAMETER_NAMES if k not in values]
            if missing:
                raise KeyError(f"{self.name}: no value for the parameters {missing}")
            values = [values[k] for k in equations.PARAMETER_NAMES]
        self.p = np.ascontiguousarray(values, dtype=np.float64)
        n_act = len(equations.ACTUATOR_NAMES)
        self.drive = np.ascontiguousarray(np.eye(n_act, 2) if drive is None else drive, dtype=np.float64)
        if self.drive.shape != (n_act, 2):
            raise ValueError(f"{self.name}: the drive must be {n_act} x 2, got {self.drive.shape}")
        self._n = int(equations.N_DOF)
        self._zeros = np.zeros(self._n)
        self._held = {False: np.zeros(self._n, dtype=np.bool_), True: self.held_mask([WRIST])}
        self._body_count = len(equations.BODY_NAMES)
        kernel, p, g = equations.channel_state_derivative, self.p, self.drive

        def state_derivative(y: Vector, tau_shoulder: float, tau_wrist: float, locked: bool) -> Vector:
            """d/dt of the phase machine's state [q, q', W_shoulder, W_wrist, E_dissipated], compiled."""
            return kernel(y, p, g, float(tau_shoulder), float(tau_wrist), bool(locked))

        # an attribute, not a method: the integrator's hot path saves a bound-method layer
        self.state_derivative = state_derivative

    def parameter(self, name: str) -> float:
        """The value of one named parameter of the equations (``equations.PARAMETER_NAMES``)."""
        try:
            return float(self.p[self.equations.PARAMETER_NAMES.index(name)])
        except ValueError:
            raise KeyError(f"{self.name}: no parameter {name!r} in {self.equations.PARAMETER_NAMES}") from None

    # -- declarations ------------------------------------------------------------
    @property
    def coordinate_names(self) -> tuple[str, ...]:
        """Names of the generalized coordinates, arm and wrist first (history columns)."""
        return tuple(self.equations.COORDINATE_LABELS)

    @property
    def coordinate_units(self) -> tuple[str, ...]:
        """Unit of each coordinate (``rad`` for angles, ``m`` for lengths), as history columns name them."""
        return tuple(self.equations.COORDINATE_UNITS)

    @property
    def n_dof(self) -> int:
        return self._n

    @property
    def actuators(self) -> tuple[str, ...]:
        """Names of the actuator torques, in the order of u."""
        return tuple(self.equations.ACTUATOR_NAMES)

    @property
    def actuation(self) -> NDArray[np.float64]:
        """B (n_dof x n_actuators): actuator k's generalized force is B[:, k] u_k."""
        return np.array(self.equations.ACTUATION, dtype=float)

    @property
    def holdable(self) -> tuple[int, ...]:
        """Coordinates that a lock, stopper or brake can hold."""
        return tuple(self.equations.HOLDABLE)

    @property
    def club_bodies(self) -> tuple[str, ...]:
        """The bodies of :meth:`kinetic_energies` that make up the club (the rest are the golfer's)."""
        return tuple(self.equations.CLUB_BODIES)

    def held_mask(self, held: Sequence[int]) -> NDArray[np.bool_]:
        """The held-coordinates mask of the generated solvers for the coordinates ``held``."""
        mask = np.zeros(self._n, dtype=np.bool_)
        for i in held:
            if i not in self.equations.HOLDABLE:
                raise ValueError(f"{self.name}: coordinate {self.coordinate_names[i]!r} cannot be held")
            mask[i] = True
        return mask

    def initial_state(self) -> tuple[Vector, Vector]:
        """(q0, q0') from the parameters' set-up (rad, rad/s)."""
        raise NotImplementedError

    @property
    def head_mass(self) -> float:
        """Mass used for the head's horizontal kinetic energy K4 (kg)."""
        raise NotImplementedError

    @property
    def stopper_angle(self) -> float | None:
        """Wrist angle (rad) of a one-sided stop the club cannot cock past, or None without a stopper."""
        return None

    # -- equations ---------------------------------------------------------------
    def _eom(self, q: Vector, qd: Vector) -> tuple[NDArray[np.float64], Vector]:
        mass, force = np.empty((self._n, self._n)), np.empty(self._n)
        self.equations.eom(np.asarray(q, float), np.asarray(qd, float), self.p, mass, force)
        return mass, force

    def mass_matrix(self, q: Vector) -> NDArray[np.float64]:
        """M(q), symmetric positive definite."""
        return self._eom(q, self._zeros)[0]

    def forces(self, q: Vector, qd: Vector) -> Vector:
        """f(q, q'): velocity, gravity, stiffness and damping forces on the right-hand side (no actuators)."""
        return self._eom(q, qd)[1]

    def constrained_accelerations(
        self,
        q: Vector,
        qd: Vector,
        u: Sequence[float],
        held: Sequence[bool] | NDArray[np.bool_],
        extra: Vector | None = None,
    ) -> tuple[Vector, Vector]:
        """(q'', holding torques) for actuator torques ``u`` with the coordinates where ``held`` is true held.

        The generic solve of every model (the generated ``solve``): q''_i = 0
        for held i, and the holding torque (M q'' - f - B u - extra)_i there is
        what the lock, stopper or brake supplies on top of the actuators (0 for
        the free coordinates).  ``extra`` adds generalized forces of the
        surroundings (aerodynamic drag, ...), N m or N.
        """
        qdd, holding = np.empty(self._n), np.empty(self._n)
        self.equations.accelerations(
            np.asarray(q, float), np.asarray(qd, float), self.p, np.asarray(u, float),
            np.asarray(held, dtype=np.bool_), self._zeros if extra is None else np.asarray(extra, float),
            qdd, holding,
        )  # fmt: skip
        return qdd, holding

    def accelerations(
        self, q: Vector, qd: Vector, tau_shoulder: float, tau_wrist: float, wrist_locked: bool
    ) -> tuple[Vector, float]:
        """(q'', wrist torque) of the two-channel phase machine: locked, q''_wrist = 0 and the torque holds it.

        A thin wrapper of :meth:`constrained_accelerations` with u = drive @
        (tau_shoulder, tau_wrist); the wrist torque is ignored while locked.
        """
        qdd, torque = self.equations.channel_accelerations(
            np.asarray(q, float), np.asarray(qd, float), self.p, self.drive,
            float(tau_shoulder), float(tau_wrist), bool(wrist_locked),
        )  # fmt: skip
        return qdd, float(torque)

    # -- kinematics (m, m/s, m/s^2) ---------------------------------------------------
    def head_position(self, q: Vector) -> tuple[float, float]:
        return self.equations.head_position(np.asarray(q, float), self.p)  # type: ignore[no-any-return]

    def head_velocity(self, q: Vector, qd: Vector) -> tuple[float, float]:
        """(v_x, v_y); v_x is v_h of eqs 2-6 and 3-34."""
        return self.equations.head_velocity(np.asarray(q, float), np.asarray(qd, float), self.p)  # type: ignore[no-any-return]

    def head_acceleration(self, q: Vector, qd: Vector, qdd: Vector) -> tuple[float, float]:
        """(a_x, a_y); a_x is the left-hand side of eqs 2-5 and 3-35."""
        return self.equations.head_acceleration(  # type: ignore[no-any-return]
            np.asarray(q, float), np.asarray(qd, float), np.asarray(qdd, float), self.p
        )

    def wrist_acceleration(self, q: Vector, qd: Vector, qdd: Vector) -> tuple[float, float]:
        """Acceleration of the wrist point (m/s^2)."""
        return self.equations.wrist_acceleration(  # type: ignore[no-any-return]
            np.asarray(q, float), np.asarray(qd, float), np.asarray(qdd, float), self.p
        )

    def wrist_force(self, q: Vector, qd: Vector, qdd: Vector) -> tuple[float, float]:
        """Force of the arm on the club at the wrist in the swing plane (X, Y), N.

        Newton's law for the club: the rate of its momentum plus its weight.
        The club pushes back on the arm with the opposite force.
        """
        if not self.equations.HAS_WRIST_FORCE:
            raise NotImplementedError(f"{self.name}: the derivation gives no club momentum")
        return self.equations.wrist_force(  # type: ignore[no-any-return]
            np.asarray(q, float), np.asarray(qd, float), np.asarray(qdd, float), self.p
        )

    def club_angle(self, q: Vector) -> float:
        """Absolute angle of the club (grip) from +X (rad)."""
        return float(self.equations.club_angle(np.asarray(q, float), self.p))

    def link_points(self, q: Vector) -> NDArray[np.float64]:
        """Points to draw, shoulder (or hub) first: (k, 2) array in the swing plane (m)."""
        return np.array(self.equations.points(np.asarray(q, float), self.p)).reshape(-1, 2)

    # -- energies (J, W) ------------------------------------------------------------------
    def _energies(self, q: Vector, qd: Vector) -> tuple[float, ...]:
        return self.equations.energies(np.asarray(q, float), np.asarray(qd, float), self.p)  # type: ignore[no-any-return]

    def kinetic_energies(self, q: Vector, qd: Vector) -> dict[str, float]:
        """Kinetic energy of each body (``equations.BODY_NAMES``)."""
        return dict(zip(self.equations.BODY_NAMES, self._energies(q, qd)[: self._body_count]))

    def gravity_energy(self, q: Vector) -> float:
        """Potential energy of gravity in the inclined plane."""
        return float(self._energies(q, self._zeros)[self._body_count])

    def elastic_energy(self, q: Vector) -> float:
        """Strain energy stored in flexible parts (0 for rigid models)."""
        return float(self._energies(q, self._zeros)[self._body_count + 1])

    def dissipation_power(self, q: Vector, qd: Vector) -> float:
        """Power dissipated by dampers (W, >= 0): twice Rayleigh's function."""
        return float(self.equations.dissipation_power(np.asarray(q, float), np.asarray(qd, float), self.p))

    # -- reporting ------------------------------------------------------------------------
    def validity_notes(self, state_at: Callable[[float], Vector], end_s: float) -> list[str]:
        """Where a swing (its full state at a time in s, from 0 to ``end_s``) leaves what these equations
        describe, in words; none for a model without such a limit."""
        return []

    def history_extras(self, q: Vector, qd: Vector) -> dict[str, float]:
        """Model-specific history columns at one state, units in the names (for example ``tip_deflection_m``)."""
        return {}

    def impact_extras(self, y_impact: Vector, y0: Vector) -> dict[str, dict[str, object]]:
        """Model-specific summary blocks for the JSON output; models of more than two bodies list each."""
        if self._body_count <= 2:
            return {}
        n = self._n
        kinetic = self.kinetic_energies(y_impact[:n], y_impact[n : 2 * n])
        return {"bodies": {f"{body}_kinetic_J": value for body, value in kinetic.items()}}


def plastic_stop(model: SwingModel, q: Vector, qd: Vector, joint: int = WRIST) -> tuple[Vector, float, float]:
    """A perfectly plastic stop of coordinate ``joint``: (q' after, impulse, kinetic energy lost).

    The stop applies an impulse Lambda on that coordinate only, M (q'_after -
    q') = e_joint Lambda, just large enough that q'_after[joint] = 0; the
    other rates follow from the momentum balance.  The energy lost (J, >= 0)
    is what a phase machine books as dissipated.
    """
    q, qd = np.asarray(q, float), np.asarray(qd, float)
    column = np.linalg.solve(model.mass_matrix(q), np.eye(model.n_dof)[joint])
    impulse = -qd[joint] / column[joint]
    after = qd + column * impulse
    after[joint] = 0.0
    lost = sum(model.kinetic_energies(q, qd).values()) - sum(model.kinetic_energies(q, after).values())
    return after, float(impulse), float(lost)


def registered_model_classes() -> dict[str, type[SwingModel]]:
    """Parameter-family name to its dedicated model class (families without one use the parametric model)."""
    return dict(_REGISTRY)
