"""Actuation: shoulder torque profiles and wrist actions."""

from golfswing.actuation.profiles import (
    Constant,
    FunctionProfile,
    PiecewiseLinear,
    Ramp,
    TorqueProfile,
    Trapezoid,
    parse_torque_spec,
    read_torque_csv,
)
from golfswing.actuation.wrist import (
    ActiveWrist,
    NaturalRelease,
    PassiveActiveWrist,
    PassiveWrist,
    WristAction,
    WristTorque,
    make_wrist_action,
)

__all__ = [
    "ActiveWrist",
    "Constant",
    "FunctionProfile",
    "NaturalRelease",
    "PassiveActiveWrist",
    "PassiveWrist",
    "PiecewiseLinear",
    "Ramp",
    "TorqueProfile",
    "Trapezoid",
    "WristAction",
    "WristTorque",
    "make_wrist_action",
    "parse_torque_spec",
    "read_torque_csv",
]
