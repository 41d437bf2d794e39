"""The sampled-data loop: plant -> sensors -> controller -> driver (Figure 5-3).

:class:`SimulatedRobot` is the simulator's implementation of
:class:`~golfswing.robot.interface.RobotIO`: ``read`` samples the plant
through the sensor models, ``write`` hands the command to the driver and
integrates the plant over one control period.  :func:`run_closed_loop` is the
controller's main loop, the same one a real robot would run, with a log of
everything for the analyses.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np

from golfswing.errors import ParameterError
from golfswing.robot.controller import ControllerStep, ImpedanceController
from golfswing.robot.interface import Command, Measurement, RobotIO, TimedRobotIO
from golfswing.robot.plant import PlantSample, RobotPlant
from golfswing.robot.sensors import SensorBank, SensorTruth


class SimulatedRobot:
    """The robot plant seen through its sensors, one control period per ``write``.

    With the suite's ``force_averaging`` the force readings and the driver's
    torque read-back are the means over the plant steps of the period just
    ended (else their values at the sample).  The plant is also logged every
    ``log_step_s`` (rounded to a whole number of plant steps dividing the
    period) for time histories finer than the period.
    """

    def __init__(
        self,
        plant: RobotPlant,
        sensors: SensorBank,
        period_s: float,
        log_step_s: float = 5e-4,
    ) -> None:
        self.plant = plant
        self.sensors = sensors
        self.period_s = period_s
        step = plant.hardware.step_s
        self._steps = round(period_s / step)
        if self._steps < 1 or abs(self._steps * step - period_s) > 1e-9:
            raise ParameterError(f"control period {period_s!r} s: must be a whole number of plant steps of {step!r} s")
        self._log_every = max(1, min(round(log_step_s / step), self._steps))
        self._force_sum = np.zeros(4)  # TX, TY (plane axes), F_n, motor torque
        self._force_count = 0
        self.log: list[PlantSample] = [plant.sample()]

    def _truth(self, sample: PlantSample | None = None) -> SensorTruth:
        six, one = self.sensors.suite.six_axis, self.sensors.suite.one_axis
        return self.plant.sensor_truth(six.mass_kg, one.lever_arm_m, sample)

    def read(self) -> Measurement:
        sample = self.plant.sample()
        truth = self._truth(sample)
        torque = sample.motor_torque_Nm
        if self.sensors.suite.force_averaging and self._force_count:
            fx, fy, fn, torque = self._force_sum / self._force_count
            truth = dataclasses.replace(truth, sensor_force_xy_N=(float(fx), float(fy)), stopper_force_N=float(fn))
        self._force_sum[:] = 0.0
        self._force_count = 0
        limit = min(self.plant.command.torque_limit_Nm, self.plant.hardware.driver.torque_limit_Nm)
        return self.sensors.measure(truth, motor_torque_limit_Nm=limit, motor_torque_Nm=float(torque))

    def write(self, command: Command) -> None:
        plant = self.plant
        plant.apply(command)
        step = plant.hardware.step_s
        averaging = self.sensors.suite.force_averaging
        for k in range(1, self._steps + 1):
            plant.advance(step)
            logged = k % self._log_every == 0 or k == self._steps
            if not (averaging or logged):
                continue
            sample = plant.sample()  # one per step serves both the force average and the log
            if averaging:
                truth = self._truth(sample)
                self._force_sum += (*truth.sensor_force_xy_N, truth.stopper_force_N, sample.motor_torque_Nm)
                self._force_count += 1
            if logged:
                self.log.append(sample)


@dataclass
class LoopRecord:
    """One control period: what was read, what the controller worked out, what it sent."""

    measurement: Measurement
    step: ControllerStep | None
    command: Command


@dataclass
class LoopLog:
    """The controller's side of a run."""

    records: list[LoopRecord] = field(default_factory=list)
    stop_reason: str | None = None
    stop_time_s: float | None = None  # the sample the controller stopped at, from the first sample (s)

    def column(self, name: str) -> np.ndarray:
        """One ControllerStep field per period that ran the control law (NaN where it stopped)."""
        return np.array([math.nan if r.step is None else getattr(r.step, name) for r in self.records])


def run_closed_loop(
    io: RobotIO,
    controller: ImpedanceController,
    max_time_s: float = 1.0,
    follow_through_s: float = 0.0,
) -> LoopLog:
    """Run the controller on ``io`` until it stops (impact or fault), then ``follow_through_s`` more.

    ``max_time_s`` bounds a swing that never reaches impact (the log's
    stop_reason then says so and the brake is applied).  On a
    :class:`TimedRobotIO` a command ready later than the controller's compute
    budget is replaced by the stop (a missed deadline).
    """
    log = LoopLog()
    period = controller.config.period_s
    t_start: float | None = None
    stopped_at: float | None = None
    while True:
        measurement = io.read()
        t_start = measurement.time_s if t_start is None else t_start
        elapsed = measurement.time_s - t_start
        if not controller.stopped and elapsed > max_time_s + 0.5 * period:
            controller.stop_reason = f"no impact within {max_time_s:g} s"
        was_stopped = controller.stopped
        command = controller.step(measurement)
        if not was_stopped and isinstance(io, TimedRobotIO):
            took = io.computation_time_s()
            if took > controller.config.compute_budget * period:
                command = controller.missed_deadline(took)
        step = controller.last if not was_stopped and controller.last is not None else None
        if step is not None and step.time_s != measurement.time_s:
            step = None
        log.records.append(LoopRecord(measurement, step, command))
        if command.stopped and stopped_at is None:
            stopped_at = elapsed
            log.stop_reason, log.stop_time_s = command.stop_reason, elapsed
        io.write(command)
        if stopped_at is not None and elapsed >= stopped_at + follow_through_s - 0.5 * period:
            return log
