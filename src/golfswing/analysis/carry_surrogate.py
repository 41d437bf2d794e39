"""A smooth surrogate of the carry over the impact state, for the optimizer's ``--objective carry``.

The carry of a swing depends on its impact state only through the head's
velocity in the swing plane (v_X, v_Y) and the club's angle gamma: the face
geometry, the oblique impact and the flight (:func:`golfswing.analysis.carry.impact_shots`)
turn those three numbers into the ball's landing point.  The flight is an ODE
ended by an event and cannot enter the NLP as such, so the whole map
(v_X, v_Y, gamma) -> carry is tabulated on a box of impact states by that one
implementation (the compiled batch flights) and interpolated by a cubic
tensor-product B-spline (``casadi.interpolant(..., "bspline")``, C2, with
exact derivatives for IPOPT).  No equation of the impact or the flight is
written a second time.

Trust in steps: the spline's fit error is measured against the same pipeline
at points off the nodes (a fixed quasi-random sample of the box) and must stay
below :data:`FIT_TOLERANCE_M`; the optimizer keeps the impact inside the box
(boundary constraints, the box grown when the optimum presses on it); the
optimum is re-simulated on the ordinary path (``golfswing.simulate`` and the
adaptive reference flight with its events located on the dense solution), and
its carry must agree with the surrogate's to :data:`CARRY_TOLERANCE_M`
(:mod:`golfswing.analysis.optimal_carry`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property
from typing import Any

import numpy as np
from numpy.typing import NDArray

from golfswing.analysis.carry import impact_shots
from golfswing.params.shot import Air, Ball, ClubFace

Array = NDArray[np.float64]

#: Node spacing of the tabulated carry: head velocity (m/s) and club angle (deg).
VELOCITY_STEP_M_S = 1.0
CLUB_ANGLE_STEP_DEG = 1.0
#: Step of the batch flights that tabulate the carry (s): within 2e-4 m of the reference flight's carry.
FLIGHT_STEP_S = 0.02
#: Off-node points at which the fit is checked.
FIT_SAMPLES = 1000
#: The spline must reproduce the pipeline's carry to this at every checked point (m).  Measured: about 0.1 m at
#: most, 0.01 m rms.  The largest errors sit on the surface where the launch spin ratio is the lift fit's kink
#: S_min (C_L(S) piecewise linear, models/ball.py): there the carry's second derivative jumps (measured: by a
#: factor 2.4 across it), which a cubic spline smears over a cell.
FIT_TOLERANCE_M = 0.15
#: The optimum's carry on the ordinary path must agree with the surrogate's to this (m): the fit's error, the
#: head state's 1e-4 agreement (about 0.02 m of carry) and the batch flight's step, with room.
CARRY_TOLERANCE_M = 0.2


@dataclass(frozen=True)
class Box:
    """A box of impact states: head velocity in the plane (m/s) and club angle (rad)."""

    vx_m_s: tuple[float, float]
    vy_m_s: tuple[float, float]
    club_angle_rad: tuple[float, float]

    def grown(self, sides: set[str]) -> Box:
        """The box with each named side (``vx_low``, ``vy_high``, ``club_angle_low``, ...) moved out by half its
        width."""
        out = {}
        for short, name in (("vx", "vx_m_s"), ("vy", "vy_m_s"), ("club_angle", "club_angle_rad")):
            low, high = getattr(self, name)
            width = high - low
            out[name] = (low - 0.5 * width * (f"{short}_low" in sides), high + 0.5 * width * (f"{short}_high" in sides))
        return Box(**out)

    def to_dict(self) -> dict[str, list[float]]:
        return {
            "head_vx_m_s": list(self.vx_m_s),
            "head_vy_m_s": list(self.vy_m_s),
            "club_angle_deg": [math.degrees(a) for a in self.club_angle_rad],
        }


def box_around(vy: Array, club_angle: Array, vx_max: float) -> Box:
    """A box of impact states for the carry optimum, around the given ones (the starts' impacts).

    ``vx_max`` is the head-speed optimum's v_h: no swing within the bounds is faster, and the carry (about
    4.5 m per m/s of head speed) does not trade 10 m/s of it for launch; the club angle gets more room on the
    lofted side (the driver's 10.5 deg is less loft than the carry wants).  The optimizer keeps the impact inside
    and the box grows when the optimum presses on a side (:mod:`golfswing.analysis.optimal_carry`).
    """
    return Box(
        (float(vx_max - 10.0), float(vx_max + 1.0)),
        (float(np.min(vy) - 2.0), float(np.max(vy) + 6.0)),
        (float(np.min(club_angle) - math.radians(2.0)), float(np.max(club_angle) + math.radians(12.0))),
    )


def _axis(low: float, high: float, step: float) -> Array:
    n = max(4, math.ceil((high - low) / step - 1e-9) + 1)
    return np.linspace(low, high, n)


@dataclass(frozen=True)
class CarrySurrogate:
    """carry(v_X, v_Y, gamma) as a cubic B-spline on a grid of impact states, with its measured fit error."""

    box: Box
    axes: tuple[Array, Array, Array]
    carry_m: Array  # (len(vx), len(vy), len(gamma)) at the nodes
    fit_error_m: float  # largest |spline - pipeline| at the off-node checks
    fit_error_rms_m: float
    fit_samples: int
    plane_inclination_deg: float
    face: ClubFace
    head_mass_kg: float
    ball: Ball
    air: Air
    build_time_s: float

    @cached_property
    def function(self) -> Any:
        """The spline as a ``casadi.Function`` of the 3-vector [v_X, v_Y, gamma] (m/s, m/s, rad) -> carry (m).

        Built once per surrogate (fitting the B-spline's coefficients takes a good part of a second).
        """
        import casadi

        return casadi.interpolant(
            "carry", "bspline", [list(a) for a in self.axes], self.carry_m.ravel(order="F").tolist()
        )

    def __call__(self, vx: Array, vy: Array, club_angle: Array) -> Array:
        """The spline's carry at impact states (arrays, m)."""
        points = np.vstack([np.ravel(vx), np.ravel(vy), np.ravel(club_angle)])
        return np.asarray(self.function(points), dtype=float).reshape(-1)

    def exact(self, vx: Array, vy: Array, club_angle: Array) -> Array:
        """The pipeline's carry (face, impact, batch flight of step :data:`FLIGHT_STEP_S`) at impact states (m).

        NaN where the face moves away from the ball.
        """
        velocity = np.column_stack([np.ravel(vx), np.ravel(vy)])
        return impact_shots(
            velocity, np.ravel(club_angle), self.plane_inclination_deg, self.face, self.head_mass_kg,
            self.ball, self.air, FLIGHT_STEP_S,
        )["carry_m"]  # fmt: skip

    def inside(self, vx: float, vy: float, club_angle: float) -> bool:
        b = self.box
        return (
            b.vx_m_s[0] <= vx <= b.vx_m_s[1]
            and b.vy_m_s[0] <= vy <= b.vy_m_s[1]
            and b.club_angle_rad[0] <= club_angle <= b.club_angle_rad[1]
        )

    def to_dict(self) -> dict[str, Any]:
        return {
            "kind": "cubic tensor-product B-spline of carry over (head v_X, head v_Y, club angle) (casadi bspline)",
            "box": self.box.to_dict(),
            "nodes": [len(a) for a in self.axes],
            "fit_error_max_m": self.fit_error_m,
            "fit_error_rms_m": self.fit_error_rms_m,
            "fit_samples": self.fit_samples,
            "fit_tolerance_m": FIT_TOLERANCE_M,
            "build_time_s": self.build_time_s,
        }


def build_carry_surrogate(
    box: Box,
    plane_inclination_deg: float,
    face: ClubFace,
    head_mass_kg: float,
    ball: Ball = Ball(),
    air: Air = Air(),
    velocity_step_m_s: float = VELOCITY_STEP_M_S,
    club_angle_step_deg: float = CLUB_ANGLE_STEP_DEG,
    fit_samples: int = FIT_SAMPLES,
    refinements: int = 1,
) -> CarrySurrogate:
    """Tabulate the carry on ``box`` by the shot pipeline, fit the spline and measure its error off the nodes.

    When the fit error exceeds :data:`FIT_TOLERANCE_M` the node spacing is halved in every direction (eight
    times the nodes; up to ``refinements`` times) and the fit measured again.  Raises
    :class:`~golfswing.errors.OptimizationError` when the face misses the ball somewhere in the box (the carry
    is not defined there) or the error stays above the tolerance.
    """
    import time

    from golfswing.errors import OptimizationError

    started = time.perf_counter()
    # an unscrambled Halton sample: deterministic, spread over the box, off the nodes
    from scipy.stats import qmc

    unit = qmc.Halton(d=3, scramble=False).random(fit_samples + 1)[1:]
    lows = np.array([box.vx_m_s[0], box.vy_m_s[0], box.club_angle_rad[0]])
    highs = np.array([box.vx_m_s[1], box.vy_m_s[1], box.club_angle_rad[1]])
    points = lows + unit * (highs - lows)
    for level in range(refinements + 1):
        scale = 0.5**level
        axes = (
            _axis(*box.vx_m_s, velocity_step_m_s * scale),
            _axis(*box.vy_m_s, velocity_step_m_s * scale),
            _axis(*box.club_angle_rad, math.radians(club_angle_step_deg) * scale),
        )
        mesh = np.meshgrid(*axes, indexing="ij")
        velocity = np.column_stack([mesh[0].ravel(), mesh[1].ravel()])
        carry = impact_shots(
            velocity, mesh[2].ravel(), plane_inclination_deg, face, head_mass_kg, ball, air, FLIGHT_STEP_S
        )["carry_m"]
        if not np.all(np.isfinite(carry)):
            raise OptimizationError(
                "objective carry: the face moves away from the ball somewhere in the box of impact states "
                f"{box.to_dict()}; no carry to optimize there"
            )
        trial = CarrySurrogate(
            box, axes, carry.reshape(mesh[0].shape), math.nan, math.nan, 0, plane_inclination_deg, face,
            head_mass_kg, ball, air, 0.0,
        )  # fmt: skip
        error = trial(*points.T) - trial.exact(*points.T)
        result = CarrySurrogate(
            box, axes, trial.carry_m, float(np.max(np.abs(error))), float(np.sqrt(np.mean(error**2))),
            fit_samples, plane_inclination_deg, face, head_mass_kg, ball, air, time.perf_counter() - started,
        )  # fmt: skip
        result.__dict__["function"] = trial.function  # the spline fitted once (cached_property's slot)
        if result.fit_error_m <= FIT_TOLERANCE_M:
            return result
    raise OptimizationError(
        f"objective carry: the carry surrogate misses the shot pipeline by {result.fit_error_m:.3f} m "
        f"(tolerance {FIT_TOLERANCE_M} m) with {'x'.join(str(len(a)) for a in result.axes)} nodes"
    )
