"""Impact criteria: where on the swing the club meets the ball.

A criterion is a residual of the kinematic state whose root (crossed in
``direction``) is the impact.  Criteria know the model's kinematics, not how
the swing is integrated.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

from golfswing.errors import GolfswingError
from golfswing.models.base import SwingModel, Vector

CriterionName = Literal["maximum", "vertical", "stance-center"]


@dataclass(frozen=True)
class Criterion:
    """Impact where ``residual`` crosses zero in ``direction`` (+1 rising, -1 falling)."""

    name: CriterionName
    direction: int
    description: str

    def residual(self, model: SwingModel, q: Vector, qd: Vector, qdd: Vector) -> float:
        if self.name == "maximum":
            # d v_h / dt (eq 2-5 / 3-35): v_h is at its maximum where this falls through 0
            return model.head_acceleration(q, qd, qdd)[0]
        if self.name == "vertical":
            # eq 2-9: shaft vertical when viewed face-on
            return model.club_angle(q) - 1.5 * math.pi
        # head directly below the shoulder, on the way down (Chapter 5)
        return model.head_position(q)[0]


CRITERIA: dict[str, Criterion] = {
    "maximum": Criterion("maximum", -1, "maximum horizontal head speed, d v_h/dt = 0 (eq 2-5)"),
    "vertical": Criterion("vertical", +1, "shaft vertical, theta1 + theta2 = 270 deg (eq 2-9)"),
    "stance-center": Criterion("stance-center", +1, "head at X = 0, below the shoulder (Ch. 5)"),
}


def get_criterion(name: str | Criterion) -> Criterion:
    """Look up a criterion by name; GolfswingError names the choices."""
    if isinstance(name, Criterion):
        return name
    try:
        return CRITERIA[name]
    except KeyError:
        raise GolfswingError(f"criterion {name!r}: unknown (expected one of: {', '.join(CRITERIA)})") from None
