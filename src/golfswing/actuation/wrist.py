"""Wrist actions of Chapter 2: NW, PW, AW and PAW.

These are plain data.  Angles are arm angles theta1 in degrees (as the
dissertation and the CLI state them); the simulation converts to radians.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

from golfswing.errors import ActuationError


@dataclass(frozen=True)
class WristTorque:
    """The wrist torque applied while an action is active (N m).

    With ``slope_Nm_s`` unset the torque steps to ``peak_Nm`` at onset; with a
    slope it rises linearly from 0 at onset until it reaches ``peak_Nm``.
    A negative peak gives the mirror image (a retarding torque).
    """

    peak_Nm: float
    slope_Nm_s: float | None = None

    def __post_init__(self) -> None:
        if not math.isfinite(self.peak_Nm):
            raise ActuationError(f"wrist torque: must be finite, got {self.peak_Nm!r}")
        if self.slope_Nm_s is not None and not (self.slope_Nm_s > 0 and math.isfinite(self.slope_Nm_s)):
            raise ActuationError(f"wrist torque slope: must be positive, got {self.slope_Nm_s!r} N m/s")

    def value(self, time_since_onset: float) -> float:
        """Torque (N m) ``time_since_onset`` seconds after activation."""
        if self.slope_Nm_s is None:
            return self.peak_Nm
        magnitude = min(self.slope_Nm_s * max(time_since_onset, 0.0), abs(self.peak_Nm))
        return math.copysign(magnitude, self.peak_Nm)

    @property
    def rise_time_s(self) -> float | None:
        """Time from onset to the peak, where the ramp has a kink (None for a step)."""
        if self.slope_Nm_s is None:
            return None
        return abs(self.peak_Nm) / self.slope_Nm_s

    def describe(self) -> dict[str, object]:
        out: dict[str, object] = {"wrist_torque_Nm": self.peak_Nm}
        if self.slope_Nm_s is not None:
            out["wrist_torque_slope_Nm_s"] = self.slope_Nm_s
        return out


def _angle(name: str, value: float | None) -> None:
    if value is not None and not math.isfinite(value):
        raise ActuationError(f"{name}: must be finite, got {value!r}")


@dataclass(frozen=True)
class NaturalRelease:
    """NW: the wrist is free from the natural release point on, G2 = 0."""

    name: Literal["NW"] = "NW"

    def describe(self) -> dict[str, object]:
        return {"action": self.name}


@dataclass(frozen=True)
class PassiveWrist:
    """PW: hold the lock past natural release until arm angle ``release_deg``.

    The holding torque may not go below ``-torque_limit_Nm``; G2 = 0 after release.
    """

    release_deg: float
    torque_limit_Nm: float
    name: Literal["PW"] = "PW"

    def __post_init__(self) -> None:
        _angle("release angle", self.release_deg)
        if not self.torque_limit_Nm > 0:
            raise ActuationError(f"PW torque limit: must be positive, got {self.torque_limit_Nm!r} N m")

    def describe(self) -> dict[str, object]:
        return {"action": self.name, "release_deg": self.release_deg, "wrist_torque_Nm": self.torque_limit_Nm}


@dataclass(frozen=True)
class ActiveWrist:
    """AW: free from natural release; ``torque`` acts while onset <= theta1 < termination.

    ``termination_deg=None`` keeps the torque on until impact.
    """

    torque: WristTorque
    onset_deg: float
    termination_deg: float | None = None
    name: Literal["AW"] = "AW"

    def __post_init__(self) -> None:
        _angle("onset angle", self.onset_deg)
        _angle("termination angle", self.termination_deg)
        if self.termination_deg is not None and self.termination_deg <= self.onset_deg:
            raise ActuationError(
                f"termination angle: must exceed the onset angle {self.onset_deg!r} deg, "
                f"got {self.termination_deg!r} deg"
            )

    def describe(self) -> dict[str, object]:
        return {
            "action": self.name,
            "onset_deg": self.onset_deg,
            "termination_deg": self.termination_deg,
            **self.torque.describe(),
        }


@dataclass(frozen=True)
class PassiveActiveWrist:
    """PAW: lock until ``release_deg`` (limit -|peak|), then ``torque`` from ``onset_deg`` to impact."""

    release_deg: float
    torque: WristTorque
    onset_deg: float | None = None
    name: Literal["PAW"] = "PAW"

    def __post_init__(self) -> None:
        _angle("release angle", self.release_deg)
        _angle("onset angle", self.onset_deg)
        if self.onset_deg is not None and self.onset_deg < self.release_deg:
            raise ActuationError(
                f"onset angle: PAW activates at or after release ({self.release_deg!r} deg), got {self.onset_deg!r} deg"
            )
        if self.torque.peak_Nm <= 0:
            raise ActuationError(f"PAW wrist torque: must be positive, got {self.torque.peak_Nm!r} N m")

    @property
    def activation_deg(self) -> float:
        """Arm angle where the positive torque starts (release if onset unset)."""
        return self.release_deg if self.onset_deg is None else self.onset_deg

    @property
    def torque_limit_Nm(self) -> float:
        """The lock may hold down to -T where T is the positive torque's peak."""
        return abs(self.torque.peak_Nm)

    def describe(self) -> dict[str, object]:
        return {
            "action": self.name,
            "release_deg": self.release_deg,
            "onset_deg": self.activation_deg,
            **self.torque.describe(),
        }


WristAction = NaturalRelease | PassiveWrist | ActiveWrist | PassiveActiveWrist


def make_wrist_action(
    action: str,
    *,
    wrist_torque_Nm: float | None = None,
    release_deg: float | None = None,
    onset_deg: float | None = None,
    termination_deg: float | None = None,
    wrist_torque_slope_Nm_s: float | None = None,
) -> WristAction:
    """Build a wrist action from the CLI's flat options, naming any option that does not fit."""
    action = action.upper()
    given = {
        "--wrist-torque": wrist_torque_Nm,
        "--release-deg": release_deg,
        "--onset-deg": onset_deg,
        "--termination-deg": termination_deg,
        "--wrist-torque-slope": wrist_torque_slope_Nm_s,
    }
    uses = {
        "NW": set(),
        "PW": {"--wrist-torque", "--release-deg"},
        "AW": {"--wrist-torque", "--onset-deg", "--termination-deg", "--wrist-torque-slope"},
        "PAW": {"--wrist-torque", "--release-deg", "--onset-deg", "--wrist-torque-slope"},
    }
    required = {
        "NW": set(),
        "PW": {"--wrist-torque", "--release-deg"},
        "AW": {"--wrist-torque", "--onset-deg"},
        "PAW": {"--wrist-torque", "--release-deg"},
    }
    if action not in uses:
        raise ActuationError(f"wrist action {action!r}: unknown (expected NW, PW, AW or PAW)")
    for option, value in given.items():
        if value is not None and option not in uses[action]:
            raise ActuationError(f"{option}: not used by wrist action {action}")
    missing = sorted(option for option in required[action] if given[option] is None)
    if missing:
        raise ActuationError(f"{', '.join(missing)}: required by wrist action {action}")
    if action == "NW":
        return NaturalRelease()
    assert wrist_torque_Nm is not None
    if action == "PW":
        assert release_deg is not None
        return PassiveWrist(release_deg, wrist_torque_Nm)
    torque = WristTorque(wrist_torque_Nm, wrist_torque_slope_Nm_s)
    if action == "AW":
        assert onset_deg is not None
        return ActiveWrist(torque, onset_deg, termination_deg)
    assert release_deg is not None
    return PassiveActiveWrist(release_deg, torque, onset_deg)
