"""Parameters and presets of every model family."""

from golfswing.params.base import (
    ParameterSet,
    load_params,
    params_from_mapping,
    registered_models,
)
from golfswing.params.flexible import FlexibleParams
from golfswing.params.normalized import NormalizedParams
from golfswing.params.presets import load_preset, preset_names, preset_toml
from golfswing.params.rigid import RigidArm, RigidClub, RigidParams, SwingSetup

__all__ = [
    "FlexibleParams",
    "NormalizedParams",
    "ParameterSet",
    "RigidArm",
    "RigidClub",
    "RigidParams",
    "SwingSetup",
    "load_params",
    "load_preset",
    "params_from_mapping",
    "preset_names",
    "preset_toml",
    "registered_models",
]
