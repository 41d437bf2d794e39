"""The hardware I/O interface between the impedance controller and a robot.

The controller sees the robot only through these three types, so the same
controller object drives the simulated robot (:mod:`golfswing.robot.closed_loop`)
or a real one (an implementation of :class:`RobotIO` around the D/A board,
the resolver/encoder counters and the force-sensor receivers).  See
``docs/robot.md`` for the wiring each field stands for.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from typing import Protocol, runtime_checkable


@dataclass(frozen=True)
class Measurement:
    """One sample of every sensor, taken at the start of a control period.

    Angles are the sensors' readings (rad), not unwrapped: the absolute
    resolver reports the arm angle in [0, 2 pi); the incremental encoder
    reports the wrist angle relative to its start plus the known start angle.
    Forces are in N in the sensors' own axes (see docs/robot.md for the
    6-axis sensor's axes).  ``sample_counts`` (the receivers' frame counters)
    tells a stale sensor from a still one; ``motor_torque_limit_Nm`` is the
    driver's read-back of the torque it can deliver now, ``motor_torque_Nm``
    of the torque it delivered over the last period (N m).
    """

    time_s: float  # sample instant on the controller's clock
    arm_angle_rad: float  # absolute resolver, alpha (wrapped to [0, 2 pi))
    wrist_angle_rad: float  # incremental encoder, beta
    force_tx_N: float  # 6-axis sensor TX (along the club, pointing from the head to the wrist)
    force_ty_N: float  # 6-axis sensor TY (perpendicular to the club, the club direction turned +90 deg)
    stopper_force_N: float  # 1-axis sensor F_n at the stopper contact (compression positive)
    impact: bool = False  # ball-contact signal (a switch on the ball tee on the real robot)
    # each sensor's own sample counter (resolver, encoder, 6-axis, 1-axis), +1 per new sample; None: not wired
    sample_counts: tuple[int, int, int, int] | None = None
    motor_torque_limit_Nm: float | None = None  # the torque limit the driver reports in force; None: not wired
    # the driver's torque read-back (its current times the torque constant), the mean over the period just
    # ended, as the force receivers deliver theirs; None: not wired
    motor_torque_Nm: float | None = None

    def non_finite_field(self) -> str | None:
        """The name of the first field that is NaN or infinite, if any."""
        for field in fields(self):
            value = getattr(self, field.name)
            if isinstance(value, float) and not math.isfinite(value):
                return field.name
        return None


@dataclass(frozen=True)
class Command:
    """What the controller sends to the motor driver for the coming period.

    ``velocity_rad_s`` is the velocity reference of the driver's PI loop (a
    voltage on the D/A converter on the real robot), held until the next
    command.  ``torque_limit_Nm`` is the driver's torque limit.  ``brake``
    engages the mechanical brake and ``stop_reason`` says why the controller
    stopped (None while it runs).
    """

    velocity_rad_s: float
    torque_limit_Nm: float
    brake: bool = False
    stop_reason: str | None = None

    @property
    def stopped(self) -> bool:
        return self.stop_reason is not None


@runtime_checkable
class RobotIO(Protocol):
    """A robot the controller can run: the simulator or the real hardware.

    ``read`` returns the sensor sample of the current control tick (on
    hardware it blocks until the tick's timer fires); ``write`` sends the
    command, which the driver holds until the next ``write``.
    """

    def read(self) -> Measurement: ...

    def write(self, command: Command) -> None: ...


@runtime_checkable
class TimedRobotIO(RobotIO, Protocol):
    """A robot that also tells how long the controller took over the current tick.

    ``computation_time_s`` is the time from this tick's sample to now on the
    real-time clock; the control loop stops the robot when it exceeds the
    controller's compute budget (a missed deadline).  The simulator's robot
    computes in no time and does not implement it.
    """

    def computation_time_s(self) -> float: ...
