"""Parameters of the flexible-shaft swing model (Chapter 3, Chapter 5 and Table 5-1).

Bodies (eqs 3-1..3-17): a rigid arm pivoting at the shoulder, a rigid grip
(hand-grip) pivoting at the wrist, a uniform Euler-Bernoulli shaft clamped to
the grip's far end, and a club head at the shaft's tip.  The shaft's in-plane
bending is expanded in ``n_modes`` clamped-tip-mass modes (eqs 3-20..3-30).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from golfswing.errors import ParameterError
from golfswing.params.base import ParameterSet
from golfswing.params.plane import InclinedPlane
from golfswing.params.rigid import (
    ANGLE_DEG,
    ARM_INERTIA_KG_M2,
    ARM_LENGTH_M,
    ARM_MASS_KG,
    GRAVITY_M_S2,
    HEAD_MASS_KG,
    INCLINATION_DEG,
    RATE_RAD_S,
    RigidArm,
    RigidParams,
    SwingSetup,
    assemble_club,
)
from golfswing.params.schema import (
    IMPACT_CRITERIA,
    choice,
    flag,
    integer,
    numbers,
    quantity,
    torque_spec,
    validate_section,
)
from golfswing.params.shot import ClubFace
from golfswing.validation import strict_init

#: beta_1 L of a clamped-free uniform beam: omega_1 = 1.8751^2 sqrt(EI / (rho L^4)) without a tip body.
CLAMPED_FREE_FIRST = 1.8751
#: The stiffest shaft accepted: its first mode (estimated without the head, which lowers it) below this.
MAX_FIRST_MODE_HZ = 20_000.0


def _as_tuple(obj: object, name: str) -> None:
    # TOML and Python callers may hand in lists; sections are frozen, so store tuples.
    object.__setattr__(obj, name, tuple(float(v) for v in getattr(obj, name)))


@strict_init
@dataclass(frozen=True)
class FlexibleArm:
    """The arm link (rigid), shoulder to wrist."""

    inertia_about_shoulder_kg_m2: float = quantity(
        "J1, moment of inertia of the arm about the shoulder", plausible=ARM_INERTIA_KG_M2
    )
    length_m: float = quantity("a1, shoulder to wrist", plausible=ARM_LENGTH_M)
    mass_kg: float = quantity(
        "m1, mass of the arm (enters gravity only)", bound="nonnegative", plausible=(0.0, ARM_MASS_KG[1])
    )
    com_from_shoulder_m: float = quantity(
        "l1, shoulder to the arm's centre of mass (gravity only)", bound="nonnegative", plausible=(0.0, ARM_LENGTH_M[1])
    )

    def __post_init__(self) -> None:
        validate_section(self, "arm")
        if self.com_from_shoulder_m > self.length_m:
            raise ParameterError("[arm] com_from_shoulder_m: must not exceed length_m")


@strict_init
@dataclass(frozen=True)
class Grip:
    """The rigid hand-grip from the wrist to the shaft's clamped end; its centre is at a2/2."""

    mass_kg: float = quantity("m2, mass of the (hand-)grip", bound="nonnegative", plausible=(0.0, 5.0))
    inertia_about_com_kg_m2: float = quantity(
        "J2, moment of inertia of the grip about its centre", bound="nonnegative", plausible=(0.0, 1.0)
    )
    length_m: float = quantity("a2, wrist to the clamped end of the shaft", bound="nonnegative", plausible=(0.0, 1.5))

    def __post_init__(self) -> None:
        validate_section(self, "grip")


@strict_init
@dataclass(frozen=True)
class Shaft:
    """Uniform Euler-Bernoulli shaft, clamped at the grip (x = 0), head at x = a3."""

    mass_per_length_kg_m: float = quantity("rho, mass per unit length of the shaft", plausible=(1e-3, 10.0))
    length_m: float = quantity("a3, free length of the shaft", plausible=(0.05, 3.0))
    flexural_rigidity_N_m2: float = quantity("EI, Young's modulus times area moment of inertia", plausible=(1e-2, 1e7))
    n_modes: int = integer("m, number of assumed bending modes", default=2)
    modal_damping_N_s_m: tuple[float, ...] = numbers(
        "d_i, Rayleigh damping of mode i (eq 3-19); missing modes get the last value, [] = none",
        plausible=(0.0, 1e3),
    )
    centrifugal_stiffening: bool = flag("axial-force stiffening U33 (eqs 3-11..3-15) on/off", default=True)
    full_kinetic_energy: bool = flag(
        "keep every order of the modal amplitudes in the kinetic energy, not the dissertation's second "
        "(its mass matrix stays positive definite at large deflections; docs/flexible-model.md)",
        default=False,
    )

    def __post_init__(self) -> None:
        validate_section(self, "shaft")
        _as_tuple(self, "modal_damping_N_s_m")
        from golfswing.models.shaft_modes import MAX_MODES  # lazy: models import params

        if self.n_modes > MAX_MODES:
            raise ParameterError(f"n_modes: at most {MAX_MODES} modes, got {self.n_modes}")
        first_hz = (
            CLAMPED_FREE_FIRST**2
            * math.sqrt(self.flexural_rigidity_N_m2 / (self.mass_per_length_kg_m * self.length_m**4))
            / (2.0 * math.pi)
        )
        if first_hz > MAX_FIRST_MODE_HZ:
            raise ParameterError(
                f"[shaft] flexural_rigidity_N_m2: with mass_per_length_kg_m = {self.mass_per_length_kg_m:g} and "
                f"length_m = {self.length_m:g} the shaft's first bending mode is near {first_hz:.3g} Hz (above "
                f"{MAX_FIRST_MODE_HZ:g} Hz the integrator would need millions of steps per swing); for a rigid "
                "club use the rigid model (FlexibleParams.rigid_equivalent())"
            )
        if len(self.modal_damping_N_s_m) > self.n_modes:
            raise ParameterError(
                f"[shaft] modal_damping_N_s_m: {len(self.modal_damping_N_s_m)} values for n_modes = {self.n_modes}"
            )

    @property
    def mass_kg(self) -> float:
        """m3 = rho a3 (kg)."""
        return self.mass_per_length_kg_m * self.length_m

    def damping(self, n_modes: int | None = None) -> tuple[float, ...]:
        """d_1..d_m (N s/m) for m = ``n_modes`` (default: the shaft's); the last given value repeats upwards."""
        m = self.n_modes if n_modes is None else n_modes
        given = self.modal_damping_N_s_m
        if not given:
            return (0.0,) * m
        return tuple(given[min(i, len(given) - 1)] for i in range(m))


@strict_init
@dataclass(frozen=True)
class Head:
    """The club head: a tip body whose centre lies R beyond the shaft's tip."""

    mass_kg: float = quantity("m_R, mass of the club head", plausible=HEAD_MASS_KG)
    inertia_kg_m2: float = quantity(
        "J_R, moment of inertia of the head about its centre", bound="nonnegative", plausible=(0.0, 0.1)
    )
    radius_m: float = quantity("R, shaft tip to the head's centre", bound="nonnegative", plausible=(0.0, 0.5))

    def __post_init__(self) -> None:
        validate_section(self, "head")


@strict_init
@dataclass(frozen=True)
class FlexibleWrist:
    """The wrist joint: viscosity (eq 5-1) and the one-sided stopper."""

    viscosity_N_m_s_rad: float = quantity(
        "c, viscous wrist damping, tau_f = c beta' (eq 5-1)", bound="nonnegative", plausible=(0.0, 100.0)
    )
    stopper: bool = flag("stopper at the initial wrist angle: beta cannot cock further", default=True)

    def __post_init__(self) -> None:
        validate_section(self, "wrist")


@strict_init
@dataclass(frozen=True)
class FlexibleSetup(InclinedPlane):
    """Plane, gravity, initial state and default shoulder torque of a flexible swing."""

    plane_inclination_deg: float = quantity(
        "phi, inclination of the swing plane to the ground", bound="nonnegative", plausible=INCLINATION_DEG
    )
    gravity_m_s2: float = quantity(
        "g, gravitational acceleration (0 = none)", bound="nonnegative", plausible=GRAVITY_M_S2
    )
    arm_angle_deg: float = quantity("alpha(0), arm angle from +X", bound="any", plausible=ANGLE_DEG)
    wrist_angle_deg: float = quantity(
        "beta(0), club angle relative to the arm (the stopper's angle)", bound="any", plausible=ANGLE_DEG
    )
    arm_rate_rad_s: float = quantity("alpha'(0)", bound="any", default=0.0, plausible=RATE_RAD_S)
    wrist_rate_rad_s: float = quantity("beta'(0)", bound="any", default=0.0, plausible=RATE_RAD_S)
    mode_amplitudes_m: tuple[float, ...] = numbers(
        "q_i(0), initial modal amplitudes ([] = straight)", bound="any", plausible=(-0.5, 0.5)
    )
    mode_rates_m_s: tuple[float, ...] = numbers(
        "q_i'(0), initial modal rates ([] = at rest)", bound="any", plausible=(-100.0, 100.0)
    )
    preload_shaft: bool = flag(
        "start with the shaft bent as the initial load holds it (q_i'' = 0), not straight: no start-up ringing",
        default=False,
    )
    shoulder_torque: str = torque_spec(
        "default shoulder torque: N m constant, ramp:PEAK:RISE_S or trapezoid:PEAK:RISE_S:HOLD_S:END_S",
        default="110",
    )
    impact_criterion: str = choice(
        "default impact criterion: maximum, vertical or stance-center (--criterion overrides it)",
        IMPACT_CRITERIA,
        default="maximum",
    )

    def __post_init__(self) -> None:
        validate_section(self, "setup")
        _as_tuple(self, "mode_amplitudes_m")
        _as_tuple(self, "mode_rates_m_s")
        self.check_inclination()
        if self.preload_shaft and self.mode_amplitudes_m:
            raise ParameterError("[setup] preload_shaft: give either preload_shaft = true or mode_amplitudes_m")


@strict_init
@dataclass(frozen=True)
class FlexibleParams(ParameterSet):
    """Arm, grip, shaft, head, wrist and set-up of the flexible-shaft swing."""

    model = "flexible"
    default_preset = "driver"
    arm: FlexibleArm
    grip: Grip
    shaft: Shaft
    head: Head
    wrist: FlexibleWrist
    setup: FlexibleSetup
    face: ClubFace = field(default_factory=ClubFace)  # the shot (docs/ball-flight.md); optional in files

    def __post_init__(self) -> None:
        super().__post_init__()
        m = self.shaft.n_modes
        for key in ("mode_amplitudes_m", "mode_rates_m_s"):
            given = getattr(self.setup, key)
            if given and len(given) != m:
                raise ParameterError(f"[setup] {key}: {len(given)} values for n_modes = {m} (give {m} or none)")

    def rigid_equivalent(self) -> RigidParams:
        """The rigid double pendulum with this club held straight (the limit of an infinitely stiff shaft).

        The club is :func:`~golfswing.params.rigid.assemble_club` of the grip,
        the shaft and the head; arm and set-up carry over.  The rigid model has
        no wrist viscosity or stopper, so those are dropped.

        Returns
        -------
        RigidParams
            Arm, straight club and set-up.
        """
        arm, grip, shaft, head, setup = self.arm, self.grip, self.shaft, self.head, self.setup
        club = assemble_club(
            (grip.mass_kg, grip.length_m, grip.inertia_about_com_kg_m2),
            (shaft.mass_kg, shaft.length_m),
            (head.mass_kg, head.radius_m, head.inertia_kg_m2),
        )
        return RigidParams(
            RigidArm(arm.mass_kg, arm.length_m, arm.com_from_shoulder_m, arm.inertia_about_shoulder_kg_m2),
            club,
            SwingSetup(
                setup.plane_inclination_deg,
                setup.gravity_m_s2,
                setup.arm_angle_deg,
                setup.wrist_angle_deg,
                setup.arm_rate_rad_s,
                setup.wrist_rate_rad_s,
                setup.shoulder_torque,
                setup.impact_criterion,
            ),
        )
