"""Flexible-shaft swing model (Chapter 3, eqs 3-1..3-36; Chapter 5, eqs 5-1, 5-2).

Generalized coordinates Q = [alpha, beta, q_1..q_m]: the arm angle from +X,
the club (grip) angle relative to the arm, and the modal amplitudes of the
shaft's in-plane bending (m).  The equations M(Q) Q'' = f(Q, Q') + tau come
from the sympy derivation in :mod:`golfswing.models.derivation.lagrangian`
and run as generated numba code (:mod:`golfswing.models.generated`); the
shape-dependent numbers are integrated here from the mode shapes of
:mod:`golfswing.models.shaft_modes`.

The wrist stopper is the phase machine's lock: while it holds, beta stays at
its initial value and the stopper supplies the holding torque; it lets go
when that torque would have to pull (the natural release).
"""

from __future__ import annotations

import math
import types
from collections.abc import Callable
from functools import cached_property

import numpy as np
from numpy.typing import NDArray

from golfswing.actuation.profiles import parse_torque_spec
from golfswing.errors import ParameterError
from golfswing.models.base import SwingModel, Vector
from golfswing.models.generated import load_flexible
from golfswing.models.shaft_modes import (
    MAX_MODES,
    ModalIntegrals,
    ShaftModes,
    compute_modes,
    foreshortening_integrals,
    modal_integrals,
)
from golfswing.params.flexible import FlexibleParams
from golfswing.validation import is_whole, strict_init

#: The mass matrix keeps at least this share of the straight club's weakest inertia inside the model's validity
#: (:meth:`FlexibleSwingModel.inertia_share`): a tenth lets the free wrist's fastest mode run at most about
#: sqrt(10) = 3.2 times its frequency.  The optimizer bounds the bending there; a swing past it is told so.
VALID_INERTIA_SHARE = 0.1
#: :meth:`FlexibleSwingModel.validity_notes` looks at the swing this often (s).
VALIDITY_SAMPLE_S = 1e-3


@strict_init
class FlexibleSwingModel(SwingModel):
    """Arm, grip, flexible shaft and head in the swing plane.

    ``n_modes`` overrides ``params.shaft.n_modes`` (for convergence studies).
    Besides the :class:`SwingModel` interface it offers ``modes``,
    ``integrals``, :meth:`tip_deflection`, :meth:`wrist_force` (the force the
    arm exerts on the club at the wrist, for robot plants) and
    :meth:`state_derivative` (the compiled right-hand side).
    """

    name = "flexible"
    params_type = FlexibleParams

    def __init__(self, params: FlexibleParams, n_modes: int | None = None) -> None:
        if not isinstance(params, FlexibleParams):
            raise ParameterError(f"FlexibleSwingModel: params: expected FlexibleParams, got {params!r}")
        if n_modes is not None and not (is_whole(n_modes) and 1 <= n_modes <= MAX_MODES):
            raise ParameterError(
                f"FlexibleSwingModel: n_modes: expected a whole number 1..{MAX_MODES}, got {n_modes!r}"
            )
        self.params = params
        shaft, head, grip = params.shaft, params.head, params.grip
        self.n_modes = shaft.n_modes if n_modes is None else int(n_modes)
        self.modes: ShaftModes = compute_modes(
            shaft.flexural_rigidity_N_m2,
            shaft.mass_per_length_kg_m,
            shaft.length_m,
            head.mass_kg,
            head.inertia_kg_m2 + head.mass_kg * head.radius_m**2,  # eq 3-26
            self.n_modes,
        )
        self.integrals: ModalIntegrals = modal_integrals(
            self.modes, shaft.mass_per_length_kg_m, shaft.flexural_rigidity_N_m2, grip.length_m
        )
        equations = load_flexible(self.n_modes, shaft.full_kinetic_energy)
        self.bind(equations, self._parameter_values(equations.PARAMETER_NAMES))

    @property
    def kernel(self) -> types.ModuleType:
        """The generated numba module (the same as ``equations``)."""
        return self.equations

    def _parameter_values(self, names: tuple[str, ...]) -> dict[str, float]:
        prm, mi = self.params, self.integrals
        arm, grip, shaft, head = prm.arm, prm.grip, prm.shaft, prm.head
        damping = shaft.damping(self.n_modes)
        values: dict[str, float] = {
            "J1": arm.inertia_about_shoulder_kg_m2,
            "a1": arm.length_m,
            "m1l1": arm.mass_kg * arm.com_from_shoulder_m,
            "m2": grip.mass_kg,
            "J2": grip.inertia_about_com_kg_m2,
            "a2": grip.length_m,
            "mR": head.mass_kg,
            "JR": head.inertia_kg_m2,
            "LR": grip.length_m + shaft.length_m + head.radius_m,
            "g0": prm.setup.in_plane_gravity,
            "c": prm.wrist.viscosity_N_m_s_rad,
            "kappa": 1.0 if shaft.centrifugal_stiffening else 0.0,
            "m3": mi.m3,
            "s0": mi.s0,
            "s00": mi.s00,
        }
        for i in range(self.n_modes):
            values[f"S{i}"], values[f"P{i}"] = mi.S[i], mi.P[i]
            values[f"t{i}"], values[f"r{i}"], values[f"d{i}"] = mi.t[i], mi.r[i], damping[i]
            for j in range(i, self.n_modes):
                for key in ("M", "K", "A", "B", "C"):
                    values[f"{key}{i}{j}"] = getattr(mi, key)[i, j]
        if shaft.full_kinetic_energy:  # D<ijkl> and E<ijk> name their indices (at most 6 modes: one digit each)
            integrals = dict(zip("DE", foreshortening_integrals(self.modes, shaft.mass_per_length_kg_m)))
            for name in names:
                if name[0] in integrals:
                    values[name] = float(integrals[name[0]][tuple(int(c) for c in name[1:])])
        return values

    # -- interface ---------------------------------------------------------
    @property
    def stopper_angle(self) -> float | None:
        """The wrist stop (rad): the initial beta when the stopper is on, else None."""
        if not self.params.wrist.stopper:
            return None
        return math.radians(self.params.setup.wrist_angle_deg)

    @property
    def head_mass(self) -> float:
        return self.params.head.mass_kg

    def initial_state(self) -> tuple[Vector, Vector]:
        q0, qd0 = self._initial_state
        return q0.copy(), qd0.copy()

    @cached_property
    def _initial_state(self) -> tuple[Vector, Vector]:
        # a pure function of the (frozen) parameters, and its preload's Newton solve costs ~0.1 ms:
        # a model that swings several times (the compiled kernel's studies of wrist actions) solves it once
        s = self.params.setup
        m = self.n_modes
        amps = (list(s.mode_amplitudes_m) + [0.0] * m)[:m]
        rates = (list(s.mode_rates_m_s) + [0.0] * m)[:m]
        q0 = np.array([math.radians(s.arm_angle_deg), math.radians(s.wrist_angle_deg), *amps])
        qd0 = np.array([s.arm_rate_rad_s, s.wrist_rate_rad_s, *rates])
        if s.preload_shaft:
            q0[2:] = self.preloaded_amplitudes(q0, qd0, parse_torque_spec(s.shoulder_torque)(0.0))
        return q0, qd0

    def preloaded_amplitudes(self, q: Vector, qd: Vector, tau_shoulder: float) -> Vector:
        """Modal amplitudes at which the locked shaft is in equilibrium relative to the grip (q_i'' = 0), m.

        The bending the initial load (shoulder torque, rates, gravity) holds the
        shaft in, so the swing starts without the ringing of a straight shaft
        suddenly loaded.  Newton's method with a finite-difference Jacobian; the
        modal accelerations are nearly linear in the amplitudes.
        """
        state = np.array(q, dtype=float)

        def modal_acc(amps: Vector) -> Vector:
            state[2:] = amps
            return self.accelerations(state, qd, tau_shoulder, 0.0, True)[0][2:]

        amps = np.zeros(self.n_modes)
        step = 1e-6
        for _ in range(20):
            r = modal_acc(amps)
            jac = np.column_stack([(modal_acc(amps + step * e) - r) / step for e in np.eye(self.n_modes)])
            delta = np.linalg.solve(jac, -r)
            amps = amps + delta
            if np.abs(delta).max() < 1e-15 + 1e-12 * np.abs(amps).max():
                break
        return amps

    # -- shaft ---------------------------------------------------------------
    def tip_deflection(self, q: Vector) -> float:
        """y_c = sum phi_i(a3) q_i (eq 3-33), m; positive towards +n (ahead of the shaft)."""
        return float(self.equations.extras(np.asarray(q, float), self.p)[0])

    def tip_foreshortening(self, q: Vector) -> float:
        """u(a3) = 1/2 int y'^2, how far the bent tip moved back along the shaft (m)."""
        return float(self.equations.extras(np.asarray(q, float), self.p)[1])

    def inertia_share(self, q: Vector) -> float:
        """The mass matrix's smallest eigenvalue at ``q`` over the undeflected club's at the same angles.

        The kinetic energy is truncated at second order in the modal amplitudes (docs/flexible-model.md), so at
        large deflections the mass matrix loses its weakest inertia and then its definiteness: 1 at no deflection,
        0 where the model stops being a model (measured on the driver with 2 modes at |q_1| of about 0.073 m).
        """
        q = np.asarray(q, float)
        straight = q.copy()
        straight[2:] = 0.0
        return float(np.linalg.eigvalsh(self.mass_matrix(q))[0] / np.linalg.eigvalsh(self.mass_matrix(straight))[0])

    def valid_deflection_scale(self, amplitudes: Vector, share: float, steps: int = 200) -> float:
        """The largest s <= 1 (to 1/``steps``) such that every corner of the box |q_i| <= s ``amplitudes``
        keeps :meth:`inertia_share` >= ``share`` at every wrist angle (15 deg apart; the mass matrix depends on
        the angles through the wrist angle only).  0 when even the smallest step falls short."""
        corners = np.array(np.meshgrid(*[(-1.0, 1.0)] * self.n_modes)).reshape(self.n_modes, -1).T
        wrists = np.radians(np.arange(-180.0, 180.0, 15.0))
        for k in range(1, steps + 1):
            s = k / steps
            for corner in corners:
                for beta in wrists:
                    if self.inertia_share(np.array([0.0, beta, *(s * corner * amplitudes)])) < share:
                        return (k - 1) / steps
        return 1.0

    def validity_notes(self, state_at: Callable[[float], Vector], end_s: float) -> list[str]:
        """A note when the swing bends the shaft past :data:`VALID_INERTIA_SHARE` (looked at every
        ``VALIDITY_SAMPLE_S`` and at ``end_s``): its numbers there come from the truncation, not the shaft.
        Measured: the driver's NW swing with EI = 10 N m^2 bends to |q_1| = 0.116 m, where the mass matrix is
        indefinite, and reports 38.57 m/s."""
        n = self.n_dof
        times = np.append(np.arange(0.0, end_s, VALIDITY_SAMPLE_S), end_s)
        shares = [self.inertia_share(np.asarray(state_at(float(t)))[:n]) for t in times]
        worst = int(np.argmin(shares))
        share = shares[worst]
        if share >= VALID_INERTIA_SHARE:
            return []
        q = np.asarray(state_at(float(times[worst])))[:n]
        kept = (
            "is no longer positive definite"
            if share <= 0.0
            else f"keeps {share:.0%} of the straight club's weakest inertia"
        )
        return [
            f"outside the flexible model's validity: at t = {times[worst]:.4f} s the shaft is bent to "
            f"q_1 = {q[2]:.4f} m (tip {self.tip_deflection(q):.3f} m), where its second-order mass matrix {kept} "
            f"(the model asks {VALID_INERTIA_SHARE:.0%}; docs/flexible-model.md)"
        ]

    @cached_property
    def frequencies_hz(self) -> tuple[float, ...]:
        return tuple(float(f) for f in self.modes.frequency_hz)

    def history_extras(self, q: Vector, qd: Vector) -> dict[str, float]:
        """The shaft's tip deflection y_c (m) and strain energy (J) at each instant."""
        return {"tip_deflection_m": self.tip_deflection(q), "strain_energy_J": self.elastic_energy(q)}

    def impact_extras(self, y_impact: Vector, y0: Vector) -> dict[str, dict[str, object]]:
        n = self.n_dof
        q, q0, qd = y_impact[:n], y0[:n], y_impact[n : 2 * n]
        strain, strain0 = self.elastic_energy(q), self.elastic_energy(q0)
        return {
            "shaft": {
                "tip_deflection_m": self.tip_deflection(q),
                "strain_energy_J": strain,
                "strain_energy_change_J": strain - strain0,
                "modes_hz": list(self.frequencies_hz),
                "mode_amplitudes_m": [float(v) for v in q[2:]],
                "tip_foreshortening_m": self.tip_foreshortening(q),
            },
            "bodies": {f"{body}_kinetic_J": value for body, value in self.kinetic_energies(q, qd).items()},
        }

    def link_points(self, q: Vector) -> NDArray[np.float64]:
        """Shoulder, wrist, points along the bent shaft from the clamp, head centre (m).

        The generated points give the shoulder, wrist, clamp and head; the
        shaft between them is drawn with the mode shapes, y(x) = sum phi_i(x) q_i (eq 3-20).
        """
        q = np.asarray(q, float)
        shoulder, wrist, clamp, head = super().link_points(q)
        along = (clamp - wrist) / self.params.grip.length_m
        normal = np.array([-along[1], along[0]])
        xs = np.linspace(0.0, self.params.shaft.length_m, 9)
        deflection = self.modes.shapes(xs).T @ q[2:]
        shaft = clamp + np.outer(xs, along) + np.outer(deflection, normal)
        return np.vstack([shoulder, wrist, shaft, head])
