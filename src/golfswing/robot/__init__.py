"""The golf-swing robot under impedance control (Chapter 5).

- :mod:`interface`: Measurement, Command and the RobotIO protocol (hardware I/O);
- :mod:`sensors`: resolver, encoder, 6-axis and 1-axis force sensors;
- :mod:`estimator`: constant-gain Kalman filter for the arm velocity;
- :mod:`controller`: the impedance controller (eq 5-10) with limits and fault stops;
- :mod:`motor`: the direct-drive motor's driver (PI velocity loop, torque limit);
- :mod:`plant`: the robot (arm, motor, passive wrist with stopper, club, brake) simulated at 10 kHz;
- :mod:`closed_loop`: the sampled-data loop plant -> sensors -> controller -> driver.
"""

from golfswing.robot.controller import ControllerStep, ImpedanceConfig, ImpedanceController
from golfswing.robot.estimator import KalmanDesign, VelocityKalmanFilter
from golfswing.robot.interface import Command, Measurement, RobotIO
from golfswing.robot.motor import VelocityDriver
from golfswing.robot.sensors import (
    OneAxisForceSensor,
    RotarySensor,
    SensorBank,
    SensorSuite,
    SensorTruth,
    SixAxisForceSensor,
)

__all__ = [
    "Command",
    "ControllerStep",
    "ImpedanceConfig",
    "ImpedanceController",
    "KalmanDesign",
    "Measurement",
    "OneAxisForceSensor",
    "RobotIO",
    "RotarySensor",
    "SensorBank",
    "SensorSuite",
    "SensorTruth",
    "SixAxisForceSensor",
    "VelocityDriver",
    "VelocityKalmanFilter",
]
