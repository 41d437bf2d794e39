"""Checks of the robot's hardware and controller settings (one-line ParameterError naming the field)."""

from __future__ import annotations

import math

from golfswing.errors import ParameterError


def require_positive(owner: str, settings: object, *names: str) -> None:
    """Each field ``names`` of ``settings`` must be a finite number above zero (``owner`` names it in errors)."""
    for name in names:
        value = getattr(settings, name)
        if not (math.isfinite(value) and value > 0):
            raise ParameterError(f"{owner} {name}: must be positive, got {value!r}")


def require_nonnegative(owner: str, settings: object, *names: str) -> None:
    """Each field ``names`` of ``settings`` must be a finite number at or above zero."""
    for name in names:
        value = getattr(settings, name)
        if not (math.isfinite(value) and value >= 0):
            raise ParameterError(f"{owner} {name}: must not be negative, got {value!r}")
