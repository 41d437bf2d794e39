"""Sensor models of the swing robot (Chapter 5, section 5.4).

Each sensor is a frozen dataclass of documented parameters with a
``read(true_value, rng)`` method; the noise comes from a numpy Generator the
caller owns (:class:`SensorBank` seeds one per sensor), so runs repeat
exactly.  ``ideal=True`` turns a sensor into a perfect one: no noise, no
quantization, no saturation.

- arm: absolute resolver, 51200 pulses/rev, reading wrapped to [0, 2 pi);
- wrist: incremental encoder, 9000 pulses/rev, counting from the start;
- 6-axis force sensor (TX, TY in its own axes), which is part of the hand-grip
  and has mass ``mass_kg`` (the m_s of eq 5-13);
- 1-axis force sensor at the stopper contact, at lever arm b from the wrist
  joint (eq 5-11).

The numbers the dissertation does not give (noise levels, ranges, the sensor
mass, the lever arm) are documented choices, listed in docs/robot.md.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from golfswing.errors import ParameterError
from golfswing.robot.checks import require_nonnegative, require_positive
from golfswing.robot.interface import Measurement

TWO_PI = 2.0 * math.pi


@dataclass(frozen=True)
class RotarySensor:
    """A shaft-angle sensor counting ``pulses_per_rev`` steps per revolution.

    ``absolute`` sensors (the resolver) report the angle wrapped to
    [0, 2 pi), rounded to the nearest count; incremental ones (the encoder)
    count whole steps from the angle they were zeroed at (``read``'s
    ``zero_rad``), as an up/down counter does.  ``noise_counts`` is the
    standard deviation of electrical noise before quantization, in counts.
    """

    name: str
    pulses_per_rev: int
    absolute: bool
    noise_counts: float = 0.0
    ideal: bool = False

    def __post_init__(self) -> None:
        if isinstance(self.pulses_per_rev, bool) or not isinstance(self.pulses_per_rev, int) or self.pulses_per_rev < 1:
            raise ParameterError(
                f"{self.name} pulses_per_rev: must be a whole number >= 1, got {self.pulses_per_rev!r}"
            )
        require_nonnegative(self.name, self, "noise_counts")

    @property
    def resolution_rad(self) -> float:
        """One count (rad)."""
        return TWO_PI / self.pulses_per_rev

    @property
    def measurement_std_rad(self) -> float:
        """Standard deviation of the reading's error: quantization (uniform) plus noise (rad)."""
        if self.ideal:
            return 0.0
        return self.resolution_rad * math.sqrt(1.0 / 12.0 + self.noise_counts**2)

    def read(self, angle_rad: float, rng: np.random.Generator, zero_rad: float = 0.0) -> float:
        """The reading for the true angle ``angle_rad`` (rad)."""
        if self.ideal:
            return angle_rad % TWO_PI if self.absolute else angle_rad
        step = self.resolution_rad
        noisy = angle_rad + (rng.normal(0.0, self.noise_counts * step) if self.noise_counts else 0.0)
        if self.absolute:
            count = round(noisy / step) % self.pulses_per_rev
            return count * step
        return zero_rad + math.floor((noisy - zero_rad) / step) * step


@dataclass(frozen=True)
class SixAxisForceSensor:
    """The 6-axis force sensor in the hand-grip, read through its DSP receiver.

    Only the two in-plane forces TX, TY are used.  Its axes turn with the
    club: TX along the club pointing from the head towards the wrist, TY
    perpendicular to the club (the club direction turned +90 deg), so that
    the force perpendicular to the arm is f_s = -TX sin(beta) + TY cos(beta)
    (eq 5-15).  The sensor's mass ``mass_kg`` (m_s, eq 5-13) is lumped on the
    wrist axis.
    """

    mass_kg: float = 0.26
    range_N: float = 1000.0
    noise_std_N: float = 0.2
    resolution_N: float = 0.05
    ideal: bool = False

    def __post_init__(self) -> None:
        require_nonnegative("6-axis force sensor", self, "mass_kg", "noise_std_N")
        require_positive("6-axis force sensor", self, "range_N", "resolution_N")

    def read(self, force_sensor_axes_N: tuple[float, float], rng: np.random.Generator) -> tuple[float, float]:
        """(TX, TY) for the true force transmitted through the sensor, in its axes (N)."""
        if self.ideal:
            return float(force_sensor_axes_N[0]), float(force_sensor_axes_N[1])
        noise = rng.normal(0.0, self.noise_std_N, 2) if self.noise_std_N else (0.0, 0.0)
        return tuple(  # type: ignore[return-value]
            _digitize(f + n, self.resolution_N, self.range_N) for f, n in zip(force_sensor_axes_N, noise)
        )

    @staticmethod
    def to_sensor_axes(force_xy_N: tuple[float, float], club_angle_rad: float) -> tuple[float, float]:
        """A force given in the plane's X, Y axes, in the sensor's (TX, TY) axes."""
        c, s = math.cos(club_angle_rad), math.sin(club_angle_rad)
        fx, fy = force_xy_N
        return -(fx * c + fy * s), -fx * s + fy * c

    def saturated(self, value_N: float) -> bool:
        return not self.ideal and abs(value_N) >= self.range_N


@dataclass(frozen=True)
class OneAxisForceSensor:
    """The 1-axis force sensor (load cell) where the stopper touches the club.

    It measures the contact force F_n (compression positive) at lever arm
    ``lever_arm_m`` (b) from the wrist joint, so the reaction torque it
    reports is N_r = -F_n b (eq 5-11).
    """

    lever_arm_m: float = 0.03
    range_N: float = 500.0
    noise_std_N: float = 0.1
    resolution_N: float = 0.02
    ideal: bool = False

    def __post_init__(self) -> None:
        require_positive("1-axis force sensor", self, "lever_arm_m", "range_N", "resolution_N")
        require_nonnegative("1-axis force sensor", self, "noise_std_N")

    def read(self, force_N: float, rng: np.random.Generator) -> float:
        if self.ideal:
            return float(force_N)
        noise = rng.normal(0.0, self.noise_std_N) if self.noise_std_N else 0.0
        return _digitize(force_N + noise, self.resolution_N, self.range_N)

    def saturated(self, value_N: float) -> bool:
        return not self.ideal and abs(value_N) >= self.range_N


def _digitize(value: float, resolution: float, full_scale: float) -> float:
    """Round to the converter's resolution and clip at full scale, as an A/D converter does."""
    return float(np.clip(round(value / resolution) * resolution, -full_scale, full_scale))


@dataclass(frozen=True)
class SensorTruth:
    """What the sensors physically see at an instant (from the plant or the world).

    ``sensor_force_xy_N`` is the force the 6-axis sensor transmits to the
    rest of the club (the arm's force on the club minus the sensor mass
    times its acceleration), in the plane's X, Y axes.
    """

    time_s: float
    arm_angle_rad: float
    wrist_angle_rad: float
    sensor_force_xy_N: tuple[float, float]
    stopper_force_N: float
    impact: bool = False


@dataclass(frozen=True)
class SensorSuite:
    """The robot's four sensors (Chapter 5's hardware, section 5.4)."""

    resolver: RotarySensor = RotarySensor("resolver", 51200, absolute=True, noise_counts=1.0)
    encoder: RotarySensor = RotarySensor("encoder", 9000, absolute=False)
    six_axis: SixAxisForceSensor = SixAxisForceSensor()
    one_axis: OneAxisForceSensor = OneAxisForceSensor()
    #: The force receivers (the 6-axis sensor's DSP board, the load cell's amplifier and A/D) deliver the
    #: mean force over the control period, an anti-aliasing decimation filter; False samples the force
    #: at the instant of the sample, as an unfiltered A/D would.
    force_averaging: bool = True

    _SENSORS = ("resolver", "encoder", "six_axis", "one_axis")

    def ideal(self) -> SensorSuite:
        """The same sensors made perfect: no noise, no quantization, no saturation (same masses, lever arm)."""
        perfect = {name: dataclasses.replace(getattr(self, name), ideal=True) for name in self._SENSORS}
        return dataclasses.replace(self, **perfect)

    @property
    def is_ideal(self) -> bool:
        return all(getattr(self, name).ideal for name in self._SENSORS)


class SensorBank:
    """A sensor suite with its noise sources: one seeded Generator per sensor.

    ``wrist_zero_rad`` is the angle the incremental encoder was zeroed at
    (the stopper position at the start of the swing).
    """

    def __init__(self, suite: SensorSuite, seed: int = 0, wrist_zero_rad: float = -0.5 * math.pi) -> None:
        self.suite = suite
        self.wrist_zero_rad = wrist_zero_rad
        streams = np.random.SeedSequence(seed).spawn(4)
        self._rng = {name: np.random.default_rng(s) for name, s in zip(("resolver", "encoder", "six", "one"), streams)}
        self._samples = 0  # the receivers' frame counter, one per measurement

    def measure(
        self, truth: SensorTruth, motor_torque_limit_Nm: float | None = None, motor_torque_Nm: float | None = None
    ) -> Measurement:
        """Every sensor's reading of ``truth``, with the driver's torque-limit and torque read-backs if given."""
        self._samples += 1
        return dataclasses.replace(
            self._read(truth),
            sample_counts=(self._samples,) * 4,
            motor_torque_limit_Nm=motor_torque_limit_Nm,
            motor_torque_Nm=motor_torque_Nm,
        )

    def _read(self, truth: SensorTruth) -> Measurement:
        s = self.suite
        club_angle = truth.arm_angle_rad + truth.wrist_angle_rad
        tx, ty = s.six_axis.read(s.six_axis.to_sensor_axes(truth.sensor_force_xy_N, club_angle), self._rng["six"])
        return Measurement(
            time_s=truth.time_s,
            arm_angle_rad=s.resolver.read(truth.arm_angle_rad, self._rng["resolver"]),
            wrist_angle_rad=s.encoder.read(truth.wrist_angle_rad, self._rng["encoder"], self.wrist_zero_rad),
            force_tx_N=tx,
            force_ty_N=ty,
            stopper_force_N=s.one_axis.read(truth.stopper_force_N, self._rng["one"]),
            impact=truth.impact,
        )
