"""The inclined swing plane shared by the set-ups of models with gravity."""

from __future__ import annotations

import math

from golfswing.errors import ParameterError


class InclinedPlane:
    """Mixin for a set-up section with ``plane_inclination_deg`` (deg) and ``gravity_m_s2`` (m/s^2)."""

    plane_inclination_deg: float
    gravity_m_s2: float

    def check_inclination(self, section: str = "setup") -> None:
        """Reject a plane tilted past vertical (phi > 90 deg); the lower bound is the field's own."""
        if self.plane_inclination_deg > 90.0:
            raise ParameterError(f"[{section}] plane_inclination_deg: must be at most 90")

    @property
    def in_plane_gravity(self) -> float:
        """g0 = g sin(phi), gravity along -Y in the swing plane (m/s^2)."""
        return self.gravity_m_s2 * math.sin(math.radians(self.plane_inclination_deg))
