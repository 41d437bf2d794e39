"""Simulation: integration with events, and the phases of a swing."""

from golfswing.simulation.integrate import Event, Segment, Tolerances, integrate_segment
from golfswing.simulation.result import Impact, SwingEvent, SwingResult
from golfswing.simulation.swing import simulate_free, simulate_swing

__all__ = [
    "Event",
    "Impact",
    "Segment",
    "SwingEvent",
    "SwingResult",
    "Tolerances",
    "integrate_segment",
    "simulate_free",
    "simulate_swing",
]
