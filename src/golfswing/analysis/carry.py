"""Carry for every swing of a Chapter 2 grid: distance as the goal of a sweep.

Each grid row holds the impact state (arm and wrist angles and rates), so
the head's velocity and the club angle follow from the rigid model's
kinematics; the face geometry and the impact are evaluated for all rows at
once (:mod:`golfswing.analysis.impact`) and the flights run in the compiled
batch kernel (:mod:`golfswing.simulation.flight_batch`).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pandas as pd

from golfswing.analysis.impact import face_geometry, strike_arrays
from golfswing.analysis.sweeps import SweepResult, optima_table
from golfswing.models.ball import launch_states
from golfswing.models.rigid import RigidDoublePendulum
from golfswing.params.shot import Air, Ball, ClubFace
from golfswing.simulation.flight_batch import fly_many

SHOT_COLUMNS = (
    "carry_m",
    "ball_speed_m_s",
    "launch_deg",
    "spin_rpm",
    "smash_factor",
    "apex_m",
    "landing_angle_deg",
    "lateral_m",
    "attack_deg",
    "dynamic_loft_deg",
    "path_deg",
)


def grid_shots(
    grid: pd.DataFrame, model: RigidDoublePendulum, face: ClubFace, ball: Ball = Ball(), air: Air = Air()
) -> pd.DataFrame:
    """The shot of every grid row: launch, carry, apex, landing angle and the face at impact (columns of
    :data:`SHOT_COLUMNS`, same index as ``grid``)."""
    q = np.radians(grid[["impact_arm_angle_deg", "impact_wrist_angle_deg"]].to_numpy(dtype=float))
    qd = grid[["impact_arm_rate_rad_s", "impact_wrist_rate_rad_s"]].to_numpy(dtype=float)
    out = pd.DataFrame(index=grid.index, columns=list(SHOT_COLUMNS), dtype=float)
    if len(grid) == 0:
        return out
    velocity = np.array([model.head_velocity(a, b) for a, b in zip(q, qd)])
    gamma = np.array([model.club_angle(a) for a in q])
    shots = impact_shots(velocity, gamma, model.params.setup.plane_inclination_deg, face, model.head_mass, ball, air)
    for key in SHOT_COLUMNS:
        out[key] = shots[key]
    return out


def impact_shots(
    head_velocity_plane: np.ndarray,
    club_angle_rad: np.ndarray,
    plane_inclination_deg: float,
    face: ClubFace,
    head_mass_kg: float,
    ball: Ball = Ball(),
    air: Air = Air(),
    dt: float | None = None,
) -> dict[str, np.ndarray]:
    """The shot of N impacts given by the head's velocity in the plane (N, 2) (m/s) and the club angle (N,) (rad).

    The face geometry, the oblique impact and the first flight (compiled batch kernel, step ``dt`` s, default
    :data:`~golfswing.simulation.flight_batch.DEFAULT_STEP_S`): every column of :data:`SHOT_COLUMNS`, NaN where
    the face moves away from the ball.  The one path from an impact state to its carry, shared by the sweeps and
    the optimizer's carry surrogate (:mod:`golfswing.analysis.carry_surrogate`).
    """
    geometry = face_geometry(head_velocity_plane, club_angle_rad, plane_inclination_deg, face)
    launch = strike_arrays(geometry, face, ball, head_mass_kg)
    hit = np.isfinite(launch["ball_speed_m_s"])
    states = launch_states(
        np.where(hit, launch["ball_speed_m_s"], 1.0),
        np.where(hit, launch["launch_deg"], 0.0),
        np.where(hit, launch["spin_rpm"], 0.0),
        np.where(hit, launch["launch_direction_deg"], 0.0),
        np.where(hit, launch["spin_axis_deg"], 0.0),
    )
    flights = fly_many(states, ball, air) if dt is None else fly_many(states, ball, air, dt)
    out = {}
    for key in SHOT_COLUMNS:
        source = flights if key in flights else launch if key in launch else geometry
        out[key] = np.where(hit, source[key], np.nan)
    return out


def with_carry(result: SweepResult, face: ClubFace | None = None, ball: Ball = Ball(), air: Air = Air()) -> SweepResult:
    """The sweep with every row's shot added and its optima chosen by carry instead of head speed."""
    face = face or getattr(result.model.params, "face", None) or ClubFace()
    shots = grid_shots(result.grid, result.model, face, ball, air)
    grid = pd.concat([result.grid, shots], axis=1)
    optima = optima_table(grid, result.model, objective="carry_m")
    return dataclasses.replace(result, grid=grid, optima=optima)
