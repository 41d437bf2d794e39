"""The impedance controller of the swing robot (eqs 5-10..5-16).

A plain object: ``step(measurement) -> command`` once per control period,
with no knowledge of what produces the measurements.  Each period it

1. checks the sample (NaN, stale sensors, saturated force sensors, angles
   outside the workspace, a clock that did not advance by one period, a motor
   driver that cannot deliver the torque limit, readings that jump further
   than the joints can accelerate or forces faster than they can change, the
   load cell and the encoder disagreeing about the stopper, a noisy force
   sensor repeating its reading to the bit, the arm's own balance of torques
   contradicting the resolver) and stops for good with the brake on if
   anything is wrong (docs/robot.md, "Faults");
2. filters the resolver angle with the constant-gain Kalman filter and
   differences the filtered velocity for the arm acceleration;
3. reconstructs the reaction force and torque from the club on the arm,

       F_r = -m_s alpha_r'' L1 + TX sin(beta) - TY cos(beta)        (eq 5-16)
       N_r = -F_n b  (+ c beta', see below)                          (eq 5-11)

4. advances the virtual golfer's arm by one Euler step (eq 5-10),

       w[n+1] = w[n] + dt / J1h (tau_1h(t_n) + F_r L1 + fg_h(alpha_r) + N_r),

   and sends w[n+1], clipped to the velocity limit, as the driver's
   velocity reference for the coming period.

The dissertation writes eq 5-10 with the forces of "the (n-1)th period";
here they are the sample read at the start of the period the reference is
for (the forces at the end of the previous one), which is the same one
period of delay.  The 1-axis sensor sits at the stopper, so after release it
no longer sees the wrist's viscous torque c beta' that the golfer's arm feels
(eq 5-1); ``wrist_viscosity_Nms_rad`` adds it back from the encoder's rate
(set it to 0 for eq 5-11 as printed).
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, field

from golfswing.actuation.profiles import TorqueProfile, Trapezoid
from golfswing.errors import ParameterError
from golfswing.robot.checks import require_nonnegative, require_positive
from golfswing.robot.estimator import KalmanDesign, VelocityKalmanFilter
from golfswing.robot.interface import Command, Measurement
from golfswing.robot.sensors import SensorSuite
from golfswing.validation import check_fields, is_number

TWO_PI = 2.0 * math.pi
IDEAL_RESOLVER_STD_RAD = 1e-6

#: Figure 5-11: 0 -> 10 N m over 0.148 s, held 0.05 s, back to 0 at 0.346 s.
CHAPTER5_SHOULDER_TORQUE = Trapezoid(10.0, 0.148, 0.05, 0.346)


@dataclass(frozen=True)
class ImpedanceConfig:
    """Everything the controller needs to know about the golfer and the robot.

    Golfer: ``golfer_arm_inertia_kg_m2`` (J1h), ``shoulder_torque`` (tau_1h of
    time since the swing started), ``golfer_gravity_moment_Nm`` (Fg l1 of
    fg_h = -Fg l1 cos(alpha); 0 for the robot's horizontal plane).
    Robot calibration: ``arm_length_m`` (L1, wrist joint to shoulder),
    ``sensor_mass_kg`` (m_s), ``lever_arm_m`` (b), ``wrist_viscosity_Nms_rad``.
    Limits: velocity reference, the driver's torque limit, the workspace, the
    force sensors' full scales, the clock's tolerance (fraction of a period).
    """

    golfer_arm_inertia_kg_m2: float
    period_s: float = 0.001
    shoulder_torque: TorqueProfile = CHAPTER5_SHOULDER_TORQUE
    arm_length_m: float = 0.3
    sensor_mass_kg: float = 0.26
    lever_arm_m: float = 0.03
    wrist_viscosity_Nms_rad: float = 0.033
    golfer_gravity_moment_Nm: float = 0.0
    velocity_limit_rad_s: float = 40.0
    torque_limit_Nm: float = 60.0
    arm_angle_limits_rad: tuple[float, float] = (math.radians(90.0), math.radians(360.0))
    wrist_angle_limits_rad: tuple[float, float] = (math.radians(-100.0), math.radians(150.0))
    six_axis_range_N: float = 1000.0
    one_axis_range_N: float = 500.0
    clock_tolerance: float = 0.25
    kalman: KalmanDesign | None = field(default=None)
    # plausibility of the readings (docs/robot.md, "Faults"): what a healthy robot cannot do in one period
    arm_acceleration_limit_rad_s2: float = 1000.0
    wrist_acceleration_limit_rad_s2: float = 1500.0
    force_rate_limit_N_s: float = 5.0e4
    force_step_allowance_N: float = 5.0
    resolver_std_rad: float = TWO_PI / 51200 * math.sqrt(1.0 / 12.0 + 1.0)
    encoder_resolution_rad: float = TWO_PI / 9000
    stopper_angle_rad: float = -0.5 * math.pi
    stopper_contact_force_N: float = 5.0
    stopper_tolerance_rad: float = math.radians(1.0)
    compute_budget: float = 0.5
    # the arm-balance cross-check (docs/robot.md, "Faults"): J1r of the robot's arm (None: check off), the
    # window of the angle's second difference, and the torque imbalance allowed beyond the resolver's noise
    robot_arm_inertia_kg_m2: float | None = None
    balance_window_s: float = 0.01
    balance_allowance_Nm: float = 0.25
    balance_allowance_rate_Nm_s: float = 100.0
    # the frozen-reading check: a noisy force sensor repeating its reading to the bit this many times running
    # has frozen (0: check off; ``for_sensors`` works them out from the noise with :func:`frozen_repeats`)
    six_axis_frozen_repeats: int = 0
    one_axis_frozen_repeats: int = 0

    def __post_init__(self) -> None:
        check_fields(self, "controller")  # types first: the checks below compare numbers
        require_positive(
            "controller",
            self,
            "golfer_arm_inertia_kg_m2",
            "period_s",
            "arm_length_m",
            "lever_arm_m",
            "velocity_limit_rad_s",
            "torque_limit_Nm",
            "six_axis_range_N",
            "one_axis_range_N",
            "clock_tolerance",
            "arm_acceleration_limit_rad_s2",
            "wrist_acceleration_limit_rad_s2",
            "force_rate_limit_N_s",
            "encoder_resolution_rad",
            "stopper_contact_force_N",
            "stopper_tolerance_rad",
            "compute_budget",
        )
        require_nonnegative(
            "controller",
            self,
            "sensor_mass_kg",
            "wrist_viscosity_Nms_rad",
            "force_step_allowance_N",
            "resolver_std_rad",
        )
        if self.kalman is not None and not math.isclose(self.kalman.period_s, self.period_s):
            raise ParameterError(
                f"controller kalman.period_s: {self.kalman.period_s!r} s differs from "
                f"the control period {self.period_s!r} s"
            )

    @classmethod
    def for_sensors(
        cls, golfer_arm_inertia_kg_m2: float, period_s: float, sensors: SensorSuite, **overrides
    ) -> ImpedanceConfig:
        """A configuration calibrated for ``sensors`` (their mass, lever arm, ranges, resolver noise).

        Parameters
        ----------
        golfer_arm_inertia_kg_m2
            J1h of the golfer emulated (kg m^2).
        period_s
            The control period in seconds (``emulate`` takes ``period_ms`` or ``period_s``).
        sensors
            The sensor suite the controller reads.
        **overrides
            Any other field of :class:`ImpedanceConfig`.

        Returns
        -------
        ImpedanceConfig
        """
        if not isinstance(sensors, SensorSuite):
            raise ParameterError(f"controller sensors: expected a SensorSuite, got {sensors!r}")
        if not (is_number(period_s) and math.isfinite(period_s) and period_s > 0):
            raise ParameterError(f"controller period_s: expected a positive number of seconds, got {period_s!r}")
        resolver_std = sensors.resolver.measurement_std_rad
        # An ideal resolver still needs a finite R for the Riccati equation: 1e-6 rad keeps it well
        # conditioned and gives a filter close to exact differencing.
        kalman = KalmanDesign(period_s, max(resolver_std, IDEAL_RESOLVER_STD_RAD))
        values = {
            "sensor_mass_kg": sensors.six_axis.mass_kg,
            "lever_arm_m": sensors.one_axis.lever_arm_m,
            "six_axis_range_N": sensors.six_axis.range_N,
            "one_axis_range_N": sensors.one_axis.range_N,
            "resolver_std_rad": resolver_std,
            "encoder_resolution_rad": sensors.encoder.resolution_rad,
            "kalman": kalman,
            "six_axis_frozen_repeats": 0
            if sensors.six_axis.ideal
            else frozen_repeats(sensors.six_axis.noise_std_N / sensors.six_axis.resolution_N, channels=2),
            "one_axis_frozen_repeats": 0
            if sensors.one_axis.ideal
            else frozen_repeats(sensors.one_axis.noise_std_N / sensors.one_axis.resolution_N, channels=1),
        }
        values.update(overrides)
        return cls(golfer_arm_inertia_kg_m2, period_s, **values)


@dataclass(frozen=True)
class ControllerStep:
    """What the controller worked out in one period (for logs and plots)."""

    time_s: float
    arm_angle_rad: float  # unwrapped resolver reading
    wrist_angle_rad: float
    arm_rate_estimate_rad_s: float  # Kalman-filtered alpha_r'
    arm_acceleration_estimate_rad_s2: float  # differenced filtered velocity
    wrist_rate_estimate_rad_s: float  # differenced encoder
    reaction_force_N: float  # F_r, eq 5-16
    reaction_torque_Nm: float  # N_r, eq 5-11 (+ c beta')
    shoulder_torque_Nm: float  # tau_1h
    reference_rad_s: float  # the velocity reference sent for the coming period
    limited: bool  # the reference was clipped at the velocity limit
    balance_residual_Nm: float = math.nan  # the arm balance's mean imbalance over its window (NaN: not checked)


class ImpedanceController:
    """Makes the robot's arm move as the virtual golfer's would (eq 5-10).

    ``step`` once per period; ``last`` holds what the latest step computed;
    after a stop (fault or impact) every step returns the same braking command
    until ``reset``.
    """

    def __init__(self, config: ImpedanceConfig) -> None:
        self.config = config
        design = config.kalman or KalmanDesign(config.period_s, TWO_PI / 51200 / math.sqrt(12.0))
        self._filter = VelocityKalmanFilter(design)
        self.reset()

    def reset(self) -> None:
        """Forget the swing: the next step starts a new one (the arm at rest)."""
        self._n = 0
        self._t0 = math.nan
        self._t_prev = math.nan
        self._alpha_prev_wrapped = math.nan
        self._alpha = math.nan
        self._beta_prev = math.nan
        self._alpha_before = math.nan  # the readings two periods back, for the jump checks
        self._beta_before = math.nan
        self._forces_prev: tuple[float, float, float] | None = None
        self._counts_prev: tuple[int, ...] | None = None
        self._repeats = (0, 0)  # successive samples the 6-axis and the 1-axis readings repeated to the bit
        self._rate_prev = 0.0
        self._reference = 0.0
        self._predicted_angle = 0.0  # the arm balance's double integral (rad, rad/s), from zero
        self._predicted_rate = 0.0
        self._angle_errors: deque[float] = deque(maxlen=2 * self.balance_window_periods + 1)
        self.stop_reason: str | None = None
        self.last: ControllerStep | None = None

    @property
    def balance_window_periods(self) -> int:
        """k of the arm-balance check: its window in whole periods, at least 2."""
        return max(2, round(self.config.balance_window_s / self.config.period_s))

    @property
    def balance_gate_Nm(self) -> float:
        """The arm-balance check's limit (N m): 6 sigma of the resolver's noise in the second difference
        (sqrt(6) sigma over (k dt)^2, times the inertia) plus the allowance for the period-mean model
        (``balance_allowance_Nm`` plus ``balance_allowance_rate_Nm_s`` times the period)."""
        cfg = self.config
        inertia = (cfg.robot_arm_inertia_kg_m2 or 0.0) + cfg.sensor_mass_kg * cfg.arm_length_m**2
        window = self.balance_window_periods * cfg.period_s
        noise = 6.0 * math.sqrt(6.0) * cfg.resolver_std_rad * inertia / window**2
        return noise + cfg.balance_allowance_Nm + cfg.balance_allowance_rate_Nm_s * cfg.period_s

    @property
    def stopped(self) -> bool:
        return self.stop_reason is not None

    # -- the control law -----------------------------------------------------
    def step(self, m: Measurement) -> Command:
        """One control period: the sample taken now -> the command for the coming period."""
        if self.stop_reason is not None:
            return self._stop(self.stop_reason)
        alpha = self._unwrap(m.arm_angle_rad)
        fault = self._fault(m, alpha)
        if fault is not None:
            return self._stop(fault)
        self._alpha_before, self._beta_before = self._alpha, self._beta_prev
        self._alpha_prev_wrapped, self._alpha = m.arm_angle_rad, alpha
        forces_before, self._forces_prev = self._forces_prev, (m.force_tx_N, m.force_ty_N, m.stopper_force_N)
        self._repeats = self._repeated(m, forces_before)
        self._counts_prev = m.sample_counts
        cfg = self.config
        dt = cfg.period_s
        beta = m.wrist_angle_rad
        first = self._n == 0
        if first:
            self._t0 = m.time_s
            self._filter.reset(alpha, 0.0)
            rate, acceleration, wrist_rate = 0.0, 0.0, 0.0
        else:
            _, rate = self._filter.update(alpha)
            acceleration = (rate - self._rate_prev) / dt
            wrist_rate = (beta - self._beta_prev) / dt
        sb, cb = math.sin(beta), math.cos(beta)
        reaction_force = -cfg.sensor_mass_kg * acceleration * cfg.arm_length_m + m.force_tx_N * sb - m.force_ty_N * cb
        # the stopper's contact force (eq 5-11) plus the joint's viscous torque, which the load cell
        # cannot see (zero while the club rests on the stopper, since beta' = 0 there)
        reaction_torque = -m.stopper_force_N * cfg.lever_arm_m + cfg.wrist_viscosity_Nms_rad * wrist_rate
        tau = cfg.shoulder_torque(m.time_s - self._t0)
        gravity = -cfg.golfer_gravity_moment_Nm * math.cos(alpha)
        reference = self._reference + dt / cfg.golfer_arm_inertia_kg_m2 * (
            tau + reaction_force * cfg.arm_length_m + gravity + reaction_torque
        )
        residual = self._balance_residual(m, alpha, sb, cb, reaction_torque)
        if abs(residual) > self.balance_gate_Nm:
            return self._stop(self._imbalance_reason(m, forces_before, residual))
        limited = abs(reference) > cfg.velocity_limit_rad_s
        reference = max(-cfg.velocity_limit_rad_s, min(cfg.velocity_limit_rad_s, reference))
        self._reference = reference
        self._rate_prev, self._beta_prev, self._t_prev = rate, beta, m.time_s
        self._n += 1
        self.last = ControllerStep(
            m.time_s,
            alpha,
            beta,
            rate,
            acceleration,
            wrist_rate,
            reaction_force,
            reaction_torque,
            tau,
            reference,
            limited,
            residual,
        )
        if m.impact:
            self.stop_reason = "impact: swing complete"
            return self._stop(self.stop_reason)
        return Command(reference, cfg.torque_limit_Nm)

    # -- supervision -----------------------------------------------------------
    def _stop(self, reason: str) -> Command:
        self.stop_reason = reason
        return Command(0.0, self.config.torque_limit_Nm, brake=True, stop_reason=reason)

    def missed_deadline(self, computation_time_s: float) -> Command:
        """The command of this period was ready ``computation_time_s`` after its sample: too late, stop."""
        cfg = self.config
        return self._stop(
            f"missed control deadline: control loop took {computation_time_s * 1e3:.3f} ms after the sample "
            f"(budget {cfg.compute_budget * cfg.period_s * 1e3:g} ms of the {cfg.period_s * 1e3:g} ms period)"
        )

    def _fault(self, m: Measurement, alpha: float) -> str | None:
        """Why the sample ``m`` (arm angle ``alpha`` unwrapped, rad) must stop the robot, or None."""
        cfg = self.config
        bad = m.non_finite_field()
        if bad is not None:
            return f"sensor fault: {FIELD_SENSORS.get(bad, 'control clock')}: {bad} is not a finite number"
        if self._n > 0:
            elapsed = m.time_s - self._t_prev
            if abs(elapsed - cfg.period_s) > cfg.clock_tolerance * cfg.period_s:
                return (
                    f"sensor fault: control clock: stale or late sample, {elapsed * 1e3:.3f} ms since the last one "
                    f"(period {cfg.period_s * 1e3:g} ms)"
                )
            stale = self._stale_sensor(m)
            if stale is not None:
                return stale
        if m.motor_torque_limit_Nm is not None and m.motor_torque_limit_Nm < cfg.torque_limit_Nm * (1.0 - 1e-9):
            return (
                f"motor saturation: the driver delivers at most {m.motor_torque_limit_Nm:.3g} N m, "
                f"below the commanded limit {cfg.torque_limit_Nm:g} N m"
            )
        if abs(m.force_tx_N) >= cfg.six_axis_range_N or abs(m.force_ty_N) >= cfg.six_axis_range_N:
            return (
                f"out of range: 6-axis force sensor saturated (TX {m.force_tx_N:.1f} N, TY {m.force_ty_N:.1f} N, "
                f"full scale {cfg.six_axis_range_N:g} N)"
            )
        if abs(m.stopper_force_N) >= cfg.one_axis_range_N:
            return (
                f"out of range: 1-axis force sensor saturated (F_n {m.stopper_force_N:.1f} N, "
                f"full scale {cfg.one_axis_range_N:g} N)"
            )
        if not 0.0 <= m.arm_angle_rad < TWO_PI + 1e-12:
            return f"out of range: resolver reading {m.arm_angle_rad!r} rad outside [0, 2 pi)"
        lo, hi = cfg.arm_angle_limits_rad
        if not lo <= alpha <= hi:
            return (
                f"out of range: resolver reads an arm angle of {math.degrees(alpha):.2f} deg, outside "
                f"[{math.degrees(lo):g}, {math.degrees(hi):g}] deg"
            )
        lo, hi = cfg.wrist_angle_limits_rad
        if not lo <= m.wrist_angle_rad <= hi:
            return (
                f"out of range: encoder reads a wrist angle of {math.degrees(m.wrist_angle_rad):.2f} deg, outside "
                f"[{math.degrees(lo):g}, {math.degrees(hi):g}] deg"
            )
        return self._implausible(m, alpha)

    def _stale_sensor(self, m: Measurement) -> str | None:
        """A sensor whose sample counter did not advance by exactly one since the last period."""
        if m.sample_counts is None or self._counts_prev is None:
            return None
        for name, now, before in zip(SENSOR_NAMES, m.sample_counts, self._counts_prev):
            if now == before:
                return f"sensor fault: {name} stale: no new sample this period (sample counter stays at {now})"
            if now != before + 1:
                return f"sensor fault: {name} sample counter jumped from {before} to {now}"
        return None

    def _implausible(self, m: Measurement, alpha: float) -> str | None:
        """Readings no healthy robot produces in one period: the jump checks and the stopper cross-check.

        A joint reading's second difference is its change of motion over the last period; the joint's
        acceleration limit bounds it (plus the readings' noise and quantization), so a reading that
        stops dead while the joint was turning (stuck), or jumps (a spike, a count glitch), exceeds it.
        """
        cfg = self.config
        dt2 = cfg.period_s**2
        if self._n >= 2:
            jump = alpha - 2.0 * self._alpha + self._alpha_before
            gate = cfg.arm_acceleration_limit_rad_s2 * dt2 + 6.0 * math.sqrt(6.0) * cfg.resolver_std_rad
            if abs(jump) > gate:
                return _jump_reason("resolver", "arm", alpha, self._alpha, self._alpha_before, jump, gate, cfg.period_s)
            beta = m.wrist_angle_rad
            at_stopper = abs(beta - cfg.stopper_angle_rad) <= cfg.stopper_tolerance_rad  # a catch stops it dead
            jump = beta - 2.0 * self._beta_prev + self._beta_before
            gate = cfg.wrist_acceleration_limit_rad_s2 * dt2 + 3.0 * cfg.encoder_resolution_rad
            if abs(jump) > gate and not at_stopper:
                return _jump_reason(
                    "encoder", "club", beta, self._beta_prev, self._beta_before, jump, gate, cfg.period_s
                )
        if self._forces_prev is not None:
            gate = cfg.force_rate_limit_N_s * cfg.period_s + cfg.force_step_allowance_N
            now = (m.force_tx_N, m.force_ty_N, m.stopper_force_N)
            for label, value, before in zip(
                ("6-axis force sensor TX", "6-axis force sensor TY", "1-axis force sensor F_n"), now, self._forces_prev
            ):
                if abs(value - before) > gate:
                    return (
                        f"sensor fault: {label} spike: changed by {value - before:+.1f} N in one period "
                        f"(a healthy swing stays within {gate:.0f} N)"
                    )
        six, one = self._repeated(m, self._forces_prev)
        six_reading = f"TX {m.force_tx_N:.2f} N, TY {m.force_ty_N:.2f} N"
        for limit, repeats, name, reading in (
            (cfg.six_axis_frozen_repeats, six, "6-axis force sensor", six_reading),
            (cfg.one_axis_frozen_repeats, one, "1-axis force sensor", f"F_n {m.stopper_force_N:.2f} N"),
        ):
            if limit and repeats >= limit:
                return (
                    f"sensor fault: {name} stuck: the same reading ({reading}) {repeats + 1} samples running, "
                    "although its noise spans several converter steps"
                )
        off = m.wrist_angle_rad - cfg.stopper_angle_rad
        if m.stopper_force_N > cfg.stopper_contact_force_N and abs(off) > cfg.stopper_tolerance_rad:
            return (
                f"sensor disagreement: the 1-axis force sensor reads {m.stopper_force_N:.1f} N of stopper contact "
                f"but the encoder puts the club {math.degrees(off):.2f} deg off the stopper "
                "(a stuck or spiking load cell, or an encoder count glitch)"
            )
        return None

    def _balance_residual(self, m: Measurement, alpha: float, sb: float, cb: float, reaction_torque: float) -> float:
        """How far the resolver's arm angle strays from the arm's own balance over the last two windows (N m).

        The balance (J1r + m_s L1^2) alpha'' = tau + L1 f_s + N_r, with the period means of the driver's torque
        read-back and of the forces, integrated twice gives the angle the readings predict; the unknown start
        (angle and rate) drops out of the second difference over ``balance_window_periods`` k,
        e[n] - 2 e[n-k] + e[n-2k] of the error e = alpha - predicted, which divided by (k dt)^2 and scaled by
        the inertia is the mean torque imbalance: zero for consistent readings, whatever the golfer.
        """
        cfg = self.config
        if cfg.robot_arm_inertia_kg_m2 is None or m.motor_torque_Nm is None:
            return math.nan
        dt, lever = cfg.period_s, cfg.arm_length_m
        inertia = cfg.robot_arm_inertia_kg_m2 + cfg.sensor_mass_kg * lever**2
        if self._n > 0:
            torque = m.motor_torque_Nm + lever * (m.force_tx_N * sb - m.force_ty_N * cb) + reaction_torque
            acceleration = torque / inertia  # the mean over the period that just ended
            self._predicted_angle += dt * self._predicted_rate + 0.5 * dt * dt * acceleration
            self._predicted_rate += dt * acceleration
        self._angle_errors.append(alpha - self._predicted_angle)
        k = self.balance_window_periods
        if len(self._angle_errors) <= 2 * k:
            return math.nan
        e = self._angle_errors
        return inertia * (e[-1] - 2.0 * e[-1 - k] + e[0]) / (k * dt) ** 2

    def _repeated(self, m: Measurement, before: tuple[float, float, float] | None) -> tuple[int, int]:
        """The 6-axis and 1-axis repeat counts if ``m`` follows the forces ``before``."""
        if before is None:
            return 0, 0
        six, one = self._repeats
        six = six + 1 if (m.force_tx_N, m.force_ty_N) == before[:2] else 0
        one = one + 1 if m.stopper_force_N == before[2] else 0
        return six, one

    def _imbalance_reason(
        self, m: Measurement, forces_before: tuple[float, float, float] | None, residual: float
    ) -> str:
        """Why the arm balance failed, naming the force sensor whose reading froze if one did."""
        cfg = self.config
        suspect = "the resolver, the driver's torque read-back or a force sensor is wrong"
        off_stopper = abs(m.wrist_angle_rad - cfg.stopper_angle_rad) > cfg.stopper_tolerance_rad
        if self._alpha == self._alpha_before:
            suspect = "the resolver's reading has not changed: resolver stuck"
        elif forces_before is not None and (m.force_tx_N, m.force_ty_N) == forces_before[:2]:
            suspect = "the 6-axis force sensor's reading has not changed: 6-axis force sensor stuck"
        elif (
            forces_before is not None
            and m.stopper_force_N == forces_before[2]
            and m.stopper_force_N > cfg.stopper_contact_force_N
        ):
            suspect = "the 1-axis force sensor's reading has not changed: 1-axis force sensor stuck"
        elif off_stopper and m.wrist_angle_rad == self._beta_prev:
            suspect = "the encoder's reading has not changed: encoder stuck"
        return (
            f"sensor disagreement: the arm's balance is off by {residual:+.2f} N m over the last "
            f"{2 * self.balance_window_periods} periods (limit {self.balance_gate_Nm:.2f} N m; cross-check of the "
            f"resolver with the driver's torque and the force sensors): {suspect}"
        )

    def _unwrap(self, wrapped: float) -> float:
        """The resolver's [0, 2 pi) reading made continuous with the last accepted one (rad).

        The arm turns less than pi per period, so the nearest turn is the right one.
        """
        if math.isnan(self._alpha_prev_wrapped):
            return wrapped
        turn = (wrapped - self._alpha_prev_wrapped + math.pi) % TWO_PI - math.pi
        return self._alpha + turn


FROZEN_FALSE_ALARM_PER_PERIOD = 1e-8


def frozen_repeats(noise_steps: float, channels: int, false_alarm: float = FROZEN_FALSE_ALARM_PER_PERIOD) -> int:
    """How many repeats of a reading to the bit mean a frozen converter (0: none do; the check is off).

    A live reading of a force that holds still, with Gaussian noise of ``noise_steps`` converter steps,
    gives n + 1 equal samples with a chance of about p^n / sqrt(n + 1), p = 1 / (noise_steps sqrt(2 pi))
    the chance of the most likely step, per channel; the answer is the least n that makes it, for all
    ``channels`` at once, smaller than ``false_alarm`` per period.  A sensor with less than one step of
    noise can legitimately repeat itself: 0.
    """
    if not noise_steps >= 1.0:
        return 0
    p = 1.0 / (noise_steps * math.sqrt(2.0 * math.pi))
    n = 2
    while (p**n / math.sqrt(n + 1)) ** channels >= false_alarm:
        n += 1
    return n


#: The sensors in the order of Measurement.sample_counts, and the sensor behind each reading.
SENSOR_NAMES = ("resolver", "encoder", "6-axis force sensor", "1-axis force sensor")
FIELD_SENSORS = {
    "arm_angle_rad": "resolver",
    "wrist_angle_rad": "encoder",
    "force_tx_N": "6-axis force sensor",
    "force_ty_N": "6-axis force sensor",
    "stopper_force_N": "1-axis force sensor",
    "motor_torque_limit_Nm": "motor driver",
    "motor_torque_Nm": "motor driver",
}


def _jump_reason(
    sensor: str, joint: str, now: float, before: float, before2: float, jump: float, gate: float, period_s: float
) -> str:
    """Why a joint reading's change of motion over one period is not plausible: stuck, or a jump."""
    rate = (before - before2) / period_s
    if now == before:
        return (
            f"sensor fault: {sensor} stuck: the reading did not change although the {joint} was turning at "
            f"{rate:.2f} rad/s (cross-check with the last period's motion)"
        )
    return (
        f"sensor fault: {sensor} jump: the reading moved {jump:+.4f} rad more than the last period's motion "
        f"predicts (limit {gate:.4f} rad; a spike or a count glitch)"
    )
