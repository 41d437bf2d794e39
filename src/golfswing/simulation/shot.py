"""A swing carried through impact into the ball's flight: the shot."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from golfswing.analysis.impact import ImpactGeometry, Strike, impact_geometry, strike, swing_face
from golfswing.params.shot import Air, Ball, ClubFace, Ground
from golfswing.simulation.flight import FLIGHT_TOLERANCES, FlightResult, format_summary, simulate_flight
from golfswing.simulation.integrate import Tolerances

if TYPE_CHECKING:
    import pandas as pd
    from matplotlib.figure import Figure

    from golfswing.simulation.result import SwingResult

SHOT_KEYS = (
    "ball_speed_m_s",
    "launch_deg",
    "spin_rpm",
    "smash_factor",
    "carry_m",
    "apex_m",
    "landing_angle_deg",
)
"""The keys ``golfswing simulate --ball --json`` promises in its ``shot`` block (more follow them)."""


@dataclass(frozen=True)
class ShotResult:
    """The face at impact, the ball it launches, and that ball's flight."""

    swing: SwingResult
    face: ClubFace
    geometry: ImpactGeometry
    strike: Strike
    flight: FlightResult

    @property
    def carry_m(self) -> float:
        return self.flight.carry_m

    @property
    def total_m(self) -> float:
        return self.flight.total_m

    def to_dict(self) -> dict[str, Any]:
        """The ``shot`` block of ``golfswing simulate --ball --json``."""
        launch = self.strike.to_dict()
        flight = self.flight.to_dict()
        out: dict[str, Any] = {key: launch[key] if key in launch else flight[key] for key in SHOT_KEYS}
        out.update(
            {
                "launch_direction_deg": launch["launch_direction_deg"],
                "spin_axis_deg": launch["spin_axis_deg"],
                "total_m": flight["total_m"],
                "lateral_m": flight["lateral_m"],
                "flight_time_s": flight["flight_time_s"],
                "restitution": launch["restitution"],
                "ball_rolls_off_face": launch["ball_rolls_off_face"],
                "head_mass_kg": self.strike.head_mass_kg,
                "static_loft_deg": self.face.loft_deg,
                "impact": self.geometry.to_dict(),
                "air_density_kg_m3": self.flight.air_state.density_kg_m3,
            }
        )
        return out

    def summary_rows(self) -> list[tuple[str, str, str]]:
        g = self.geometry
        rows = [
            ("static loft", f"{self.face.loft_deg:.2f}", "deg"),
            ("head speed |v|", f"{g.head_speed_m_s:.3f}", "m/s"),
            ("attack angle", f"{g.attack_deg:+.2f}", "deg (+ up)"),
            ("club path", f"{g.path_deg:+.2f}", "deg (+ right)"),
            ("dynamic loft", f"{g.dynamic_loft_deg:.2f}", "deg"),
            ("face angle", f"{g.face_angle_deg:+.2f}", "deg (+ open)"),
            ("spin loft", f"{g.spin_loft_deg:.2f}", "deg"),
            ("smash factor", f"{self.strike.smash_factor:.4f}", ""),
            ("coefficient of restitution", f"{self.strike.restitution:.4f}", ""),
        ]
        return rows + self.flight.summary_rows()

    def summary(self) -> str:
        """A readable table of the face at impact, the launch and the flight."""
        return format_summary(self.summary_rows())

    def to_pandas(self, dt: float = 0.01) -> pd.DataFrame:
        """The ball's trajectory (:meth:`FlightResult.to_pandas`)."""
        return self.flight.to_pandas(dt)

    def plot(self, path: str | None = None) -> Figure:
        """The flight's figure, titled with the impact."""
        from golfswing.visualisation.flight import plot_shot

        return plot_shot(self, path)


def simulate_shot(
    swing: SwingResult,
    face: ClubFace | None = None,
    ball: Ball = Ball(),
    air: Air = Air(),
    ground: Ground = Ground(),
    tolerances: Tolerances = FLIGHT_TOLERANCES,
) -> ShotResult:
    """Carry ``swing`` through impact into the flight (face: the club's ``[face]`` unless given; the flight
    integrated to ``tolerances``)."""
    face = face or swing_face(swing)
    geometry = impact_geometry(swing, face)
    struck = strike(geometry, face, ball, swing.model.head_mass)
    flight = simulate_flight(struck.launch, ball, air, ground, tolerances)
    return ShotResult(swing, face, geometry, struck, flight)
