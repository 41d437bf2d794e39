"""The direct-drive motor and its driver's PI velocity loop (Figure 5-7).

The controller commands a velocity (a voltage on the D/A converter); the
driver closes a PI loop on the motor's own velocity and the motor delivers
the torque, up to its limit:

    e = omega_ref - alpha',   tau = clip(Kp e + Ki z, -tau_max, tau_max),
    z' = e + (tau - (Kp e + Ki z)) / (Ki T_t)

with back-calculation anti-windup (time constant T_t): while the torque is
saturated the integral bleeds off the excess instead of winding up.  Unlike
conditional integration this keeps the right-hand side continuous, so the
fixed-step integration keeps its order.  The current loop is taken as
ideal (much faster than the velocity loop) and the rotor's inertia is part
of the arm's J1r (Table 5-1).  The gains and the limit are not in the
dissertation: the defaults give a velocity loop of about 30 Hz on J1r =
0.082 kg m^2 with damping ratio about 0.95, and a peak torque of a mid-size
direct-drive motor (docs/robot.md).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from golfswing.robot.checks import require_nonnegative, require_positive


@dataclass(frozen=True)
class VelocityDriver:
    """PI velocity loop of the motor driver and the motor's torque limit."""

    proportional_gain_Nm_s_rad: float = 30.0
    integral_gain_Nm_rad: float = 3000.0
    torque_limit_Nm: float = 60.0
    anti_windup_time_s: float = 0.002

    def __post_init__(self) -> None:
        require_positive("motor driver", self, "proportional_gain_Nm_s_rad", "torque_limit_Nm", "anti_windup_time_s")
        require_nonnegative("motor driver", self, "integral_gain_Nm_rad")

    def torque(
        self, reference_rad_s: float, rate_rad_s: float, integral_rad: float, limit_Nm: float
    ) -> tuple[float, float]:
        """(motor torque N m, d integral / dt rad/s) for the current loop state.

        ``limit_Nm`` is the commanded torque limit; the motor's own limit caps it.
        """
        limit = min(limit_Nm, self.torque_limit_Nm)
        error = reference_rad_s - rate_rad_s
        demand = self.proportional_gain_Nm_s_rad * error + self.integral_gain_Nm_rad * integral_rad
        torque = min(limit, max(-limit, demand))
        if torque == demand or self.integral_gain_Nm_rad == 0.0:
            return torque, error
        # back-calculation: the integral bleeds off what the motor cannot deliver
        return torque, error + (torque - demand) / (self.integral_gain_Nm_rad * self.anti_windup_time_s)

    def loop_natural_frequency(self, inertia_kg_m2: float) -> tuple[float, float]:
        """(natural frequency rad/s, damping ratio) of the linear loop on a bare inertia."""
        wn = math.sqrt(self.integral_gain_Nm_rad / inertia_kg_m2)
        zeta = self.proportional_gain_Nm_s_rad / (2.0 * math.sqrt(inertia_kg_m2 * self.integral_gain_Nm_rad))
        return wn, zeta
