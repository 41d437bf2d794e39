"""A swing's actuation as plain data: the phase plan every backend executes.

A wrist action (NW, PW, AW, PAW, a measured profile) and a shoulder torque
compile to a :class:`PhasePlan`:

- **phases**, each naming the coordinates it holds (``held = ["wrist"]``: the
  lock) and its **switches**: a :class:`Trigger` (an angle, a time, or the
  holding torque of a held coordinate crossing a value) and what follows it
  (the next phase, or a failure with its reason);
- **schedules**, one per actuator channel (``shoulder``, ``wrist``): a torque
  law of time, the clock it runs on (the swing's, or the time since it
  switched on), the phases it acts in and the triggers that switch it on
  and off.

The model supplies the rest: which coordinates exist and can be held, the
holding torque of a held coordinate, the stopper and its impulse, the
impact criterion.  Nothing here integrates; the phase machine of
:mod:`golfswing.simulation.swing` runs a plan.  A plan serialises to and
from TOML and JSON (:meth:`PhasePlan.to_toml`, :func:`plan_from_toml`), so a
command line, a browser or a distributed worker can ship it.

Angles are in degrees, times in seconds, torques in N m, as in the wrist
actions; every key of the serialised form names its unit.

>>> from golfswing import PassiveWrist, phase_plan
>>> plan = phase_plan(PassiveWrist(172.0, 15.0), 110.0)
>>> [phase.name for phase in plan.phases]
['locked', 'locked_past_natural', 'free']
>>> plan_from_toml(plan.to_toml()) == plan
True
"""

from __future__ import annotations

import json
import math
import tomllib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

from golfswing.errors import ParameterError
from golfswing.validation import check_fields, checked, strict_init

if TYPE_CHECKING:
    from golfswing.actuation.profiles import TorqueProfile
    from golfswing.actuation.wrist import WristTorque

FORMAT = "golfswing-phase-plan"
FORMAT_VERSION = 1
#: The actuator channels of the phase machine; a model's ``drive`` maps them onto its actuators.
CHANNELS = ("shoulder", "wrist")
#: Where a switch can lead besides a phase: the swing fails there.
FAIL = "fail"
#: Failure kinds, each raised as its error class (:mod:`golfswing.errors`).
FAILURES = ("swing", "actuation", "torque_limit", "release_not_reached", "impact_not_reached")
TRIGGER_KEYS = {"angle": "angle_deg", "time": "time_s", "holding_torque": "holding_torque_Nm"}
DIRECTIONS = {"rising": 1, "falling": -1}
CLOCKS = ("swing", "switch")


def _fail(where: str, message: str) -> ParameterError:
    return ParameterError(f"phase plan {where}: {message}")


def _set(out: dict[str, Any], **optional: Any) -> dict[str, Any]:
    """``out`` with the optional keys that are set (not None, not empty, not False): TOML has no null."""
    unset = [key for key, value in optional.items() if value is None or value is False or value in ("", [])]
    out.update({key: value for key, value in optional.items() if key not in unset})
    return out


def _checked(obj: object, *tuples: str) -> None:
    """Lists given for tuple fields become tuples; then every field is checked against its hint."""
    for name in tuples:
        value = getattr(obj, name)
        if isinstance(value, list):
            object.__setattr__(obj, name, tuple(value))
    check_fields(obj, f"phase plan {type(obj).__name__}")


@strict_init
@dataclass(frozen=True)
class Trigger:
    """A switching event: a quantity of the swing crossing ``value`` in ``direction``.

    Parameters
    ----------
    kind
        ``angle``: coordinate ``coordinate``'s angle (``value`` in deg);
        ``time``: the swing's time (s); ``holding_torque``: the torque that
        holds the held coordinate ``coordinate`` (N m; the lock's, a
        stopper's).
    value
        The threshold (deg, s or N m by ``kind``).
    coordinate
        A coordinate label of the model (``arm``, ``wrist``, ...); unused for ``time``.
    direction
        +1: fires as the quantity rises through ``value``; -1: as it falls.
    """

    kind: Literal["angle", "time", "holding_torque"]
    value: float
    coordinate: str = "arm"
    direction: int = 1

    def __post_init__(self) -> None:
        _checked(self)
        if self.direction not in (1, -1):
            raise _fail("Trigger direction", f"expected +1 (rising) or -1 (falling), got {self.direction!r}")

    def to_dict(self) -> dict[str, Any]:
        """The serialised form: the value under its unit's key (``angle_deg = 210.0``)."""
        out: dict[str, Any] = {TRIGGER_KEYS[self.kind]: self.value}
        if self.kind != "time":
            out["coordinate"] = self.coordinate
        out["direction"] = "rising" if self.direction > 0 else "falling"
        return out

    def describe(self) -> str:
        """``arm angle 210 deg``, ``wrist holding torque -15 N m``, ``time 0.2 s``."""
        unit = {"angle": "deg", "time": "s", "holding_torque": "N m"}[self.kind]
        what = "time" if self.kind == "time" else f"{self.coordinate} {self.kind.replace('_', ' ')}"
        return f"{what} {self.value:g} {unit}"


@strict_init
@dataclass(frozen=True)
class Switch:
    """What a phase does when ``when`` fires.

    Parameters
    ----------
    name
        The switch's name, given to the located event (``release``, ``torque_limit``).
    when
        The trigger.
    then
        The next phase's name, or ``"fail"``.
    records
        Events recorded in the result where it fires (``natural_release``, ``release``).
    at_entry
        Also fire on entering the phase when the quantity is already past the value.
    failure, reason
        With ``then = "fail"``: the kind of failure (:data:`FAILURES`) and its
        message; ``{time_s}`` and ``{arm_angle_deg}`` are filled in.
    """

    name: str
    when: Trigger
    then: str
    records: tuple[str, ...] = ()
    at_entry: bool = False
    failure: str = "swing"
    reason: str = ""

    def __post_init__(self) -> None:
        _checked(self, "records")

    def to_dict(self) -> dict[str, Any]:
        """The serialised form (failure keys only for a switch that fails)."""
        failing = self.then == FAIL
        return _set(
            {"name": self.name, "then": self.then, "when": self.when.to_dict()},
            records=list(self.records),
            at_entry=self.at_entry,
            failure=self.failure if failing else None,
            reason=self.reason if failing else None,
        )


@strict_init
@dataclass(frozen=True)
class PhaseSpec:
    """One phase of a plan: the coordinates held and the switches that end it.

    Parameters
    ----------
    name
        The phase's name (``locked``, ``free``).
    held
        Coordinate labels held (q'' = 0; the holding torque is solved for).
    switches
        The switches watched in this phase; where several fire at one instant the first wins.
    impact
        The impact criterion is watched: its root ends the swing.
    stopper
        The model's stopper (if it has one) may catch the wrist.
    end_failure, end_reason
        What it means when the phase reaches the swing's time limit, or the arm turns a full
        circle, with none of its switches: the kind of failure and its message
        (``{time_s}``, ``{arm_angle_deg}`` are filled in).
    """

    name: str
    held: tuple[str, ...] = ()
    switches: tuple[Switch, ...] = ()
    impact: bool = False
    stopper: bool = False
    end_failure: str = "swing"
    end_reason: str = ""

    def __post_init__(self) -> None:
        _checked(self, "held", "switches")

    def to_dict(self) -> dict[str, Any]:
        """The serialised form."""
        return _set(
            {"name": self.name, "held": list(self.held)},
            impact=self.impact,
            stopper=self.stopper,
            end_failure=self.end_failure,
            end_reason=self.end_reason,
            switches=[s.to_dict() for s in self.switches],
        )


@strict_init
@dataclass(frozen=True)
class Schedule:
    """The torque of one actuator channel over the swing.

    Parameters
    ----------
    channel
        ``shoulder`` or ``wrist`` (:data:`CHANNELS`).
    torque
        The torque law: a :class:`~golfswing.actuation.profiles.TorqueProfile`
        of its clock, or a :class:`~golfswing.actuation.wrist.WristTorque`
        (a step or a ramp to a peak), N m.
    clock
        ``swing``: the law's time is the swing's; ``switch``: the time since it switched on (s).
    phases
        The phases it acts in (empty: all).
    on, off
        Triggers that switch it on and off within those phases; ``on`` None:
        on from the start of the first phase it acts in.
    late_reason
        The message when the ``on`` angle is already behind the arm as the
        schedule's first phase begins (``{arm_angle_deg}`` filled in).
    """

    channel: str
    torque: TorqueProfile | WristTorque
    clock: Literal["swing", "switch"] = "swing"
    phases: tuple[str, ...] = ()
    on: Trigger | None = None
    off: Trigger | None = None
    late_reason: str = ""

    def __post_init__(self) -> None:
        from golfswing.actuation.profiles import TorqueProfile
        from golfswing.actuation.wrist import WristTorque

        if isinstance(self.phases, list):
            object.__setattr__(self, "phases", tuple(self.phases))
        if not isinstance(self.torque, (TorqueProfile, WristTorque)) or isinstance(self.torque, type):
            raise _fail("Schedule torque", f"expected a torque profile or a WristTorque, got {self.torque!r}")
        for name, kind in (("channel", str), ("clock", str), ("phases", tuple), ("late_reason", str)):
            if not isinstance(getattr(self, name), kind):
                raise _fail(f"Schedule {name}", f"expected {kind.__name__}, got {getattr(self, name)!r}")
        for name in ("on", "off"):
            if getattr(self, name) is not None and not isinstance(getattr(self, name), Trigger):
                raise _fail(f"Schedule {name}", f"expected a Trigger or None, got {getattr(self, name)!r}")
        if self.channel not in CHANNELS:
            raise _fail("Schedule channel", f"{self.channel!r} (expected one of {', '.join(CHANNELS)})")
        if self.clock not in CLOCKS:
            raise _fail("Schedule clock", f"{self.clock!r} (expected one of {', '.join(CLOCKS)})")

    def law(self) -> Any:
        """The torque of the clock's time (N m): a profile itself, a WristTorque's ``value``."""
        from golfswing.actuation.wrist import WristTorque

        return self.torque.value if isinstance(self.torque, WristTorque) else self.torque

    def breakpoints(self) -> tuple[float, ...]:
        """The clock's times where the law is not smooth (s): a ramp's top, a profile's corners."""
        from golfswing.actuation.wrist import WristTorque

        if isinstance(self.torque, WristTorque):
            rise = self.torque.rise_time_s
            return () if rise is None else (rise,)
        return tuple(self.torque.breakpoints)

    def to_dict(self) -> dict[str, Any]:
        """The serialised form."""
        return _set(
            {"channel": self.channel, "clock": self.clock, "torque": torque_to_dict(self.torque)},
            phases=list(self.phases),
            on=None if self.on is None else self.on.to_dict(),
            off=None if self.off is None else self.off.to_dict(),
            late_reason=self.late_reason,
        )


@strict_init
@dataclass(frozen=True)
class PhasePlan:
    """Phases, switches and torque schedules of one swing: what a backend executes.

    Parameters
    ----------
    phases
        The phases; the swing starts in the first.
    schedules
        At most one per channel; a channel without one has no torque (the
        phase machine fills in the set-up's shoulder torque when the plan has none).
    action
        The wrist action the plan was compiled from, as its JSON block
        (``{"action": "AW", "onset_deg": 210.0, ...}``; unset values left out), for summaries;
        empty for a hand-made plan.

    Raises
    ------
    ParameterError
        For a plan that does not hang together (an unknown phase, a doubled channel, ...).
    """

    phases: tuple[PhaseSpec, ...]
    schedules: tuple[Schedule, ...] = ()
    action: Mapping[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        for name in ("phases", "schedules"):
            if isinstance(getattr(self, name), list):
                object.__setattr__(self, name, tuple(getattr(self, name)))
        for name, kind in (("phases", PhaseSpec), ("schedules", Schedule)):
            value = getattr(self, name)
            if not isinstance(value, tuple) or not all(isinstance(v, kind) for v in value):
                raise _fail(name, f"expected a tuple of {kind.__name__}, got {value!r}")
        if not isinstance(self.action, Mapping):
            raise _fail("action", f"expected a mapping (the wrist action's JSON block), got {self.action!r}")
        # TOML has no null: an unset value is left out, so a plan reads back equal to itself
        object.__setattr__(self, "action", {k: v for k, v in self.action.items() if v is not None})
        validate_plan(self)

    # -- the result's view of it (a plan stands where a wrist action would) --------------
    @property
    def name(self) -> str:
        """The action's name (``NW``, ``AW``, ...) or ``plan`` for a hand-made plan."""
        return str(self.action.get("action", "plan"))

    def describe(self) -> dict[str, object]:
        """The JSON ``wrist_action`` block: the action's, or the plan's phases."""
        if self.action:
            return dict(self.action)
        return {"action": "plan", "phases": [p.name for p in self.phases]}

    def schedule(self, channel: str) -> Schedule | None:
        """The schedule of ``channel``, or None."""
        return next((s for s in self.schedules if s.channel == channel), None)

    def phase_index(self, name: str) -> int:
        """Position of the phase called ``name``."""
        return [p.name for p in self.phases].index(name)

    def with_shoulder(self, torque: TorqueProfile) -> PhasePlan:
        """The same plan with the shoulder torque ``torque`` of the swing's time."""
        others = tuple(s for s in self.schedules if s.channel != "shoulder")
        return PhasePlan(self.phases, (Schedule("shoulder", torque), *others), self.action)

    # -- serialisation -----------------------------------------------------------------
    def to_dict(self) -> dict[str, Any]:
        """Plain data (TOML and JSON shape): ``format``, ``version``, ``action``, ``phases``, ``schedules``."""
        out: dict[str, Any] = {"format": FORMAT, "version": FORMAT_VERSION}
        if self.action:
            out["action"] = dict(self.action)
        out["phases"] = [p.to_dict() for p in self.phases]
        out["schedules"] = [s.to_dict() for s in self.schedules]
        return out

    def to_json(self) -> str:
        """The plan as JSON text."""
        return json.dumps(self.to_dict(), indent=2)

    def to_toml(self) -> str:
        """The plan as TOML text (:func:`plan_from_toml` reads it back)."""
        import tomli_w

        return tomli_w.dumps(self.to_dict())

    def summary(self) -> str:
        """A readable outline: each phase with what it holds and how it ends, each schedule."""
        lines = []
        for phase in self.phases:
            held = ", ".join(phase.held) or "nothing"
            extra = (" watches impact" if phase.impact else "") + (" and the stopper" if phase.stopper else "")
            lines.append(f"phase {phase.name}: holds {held};{extra}".rstrip(";"))
            for switch in phase.switches:
                then = f"fail ({switch.failure})" if switch.then == FAIL else switch.then
                lines.append(f"  {switch.name}: {switch.when.describe()} {_word(switch.when)} -> {then}")
        for schedule in self.schedules:
            where = ", ".join(schedule.phases) or "every phase"
            torque = ", ".join(f"{k}={v}" for k, v in torque_to_dict(schedule.torque).items() if k != "kind")
            lines.append(f"{schedule.channel} torque: {torque_to_dict(schedule.torque)['kind']} {torque}".rstrip())
            lines.append(f"  clock {schedule.clock}, acts in {where}")
            for what, trigger in (("on", schedule.on), ("off", schedule.off)):
                if trigger is not None:
                    lines.append(f"  {what} at {trigger.describe()} {_word(trigger)}")
        return "\n".join(lines)


def _word(trigger: Trigger) -> str:
    return "rising" if trigger.direction > 0 else "falling"


# -- checks ------------------------------------------------------------------------------------
def validate_plan(plan: PhasePlan) -> None:
    """Refuse a plan whose parts do not fit together, naming the key (ParameterError)."""
    if not isinstance(plan.phases, tuple) or not plan.phases:
        raise _fail("phases", "needs at least one phase")
    names = [p.name for p in plan.phases]
    for i, phase in enumerate(plan.phases):
        if phase.name in names[:i]:
            raise _fail(f"phases[{i}].name", f"{phase.name!r} names two phases")
        if phase.name == FAIL:
            raise _fail(f"phases[{i}].name", f"{FAIL!r} is reserved for a switch that fails")
        if phase.end_failure not in FAILURES:
            raise _fail(f"phases[{i}].end_failure", f"{phase.end_failure!r} (expected one of {', '.join(FAILURES)})")
        for k, switch in enumerate(phase.switches):
            if switch.then != FAIL and switch.then not in names:
                raise _fail(
                    f"phases[{i}].switches[{k}].then",
                    f"{switch.then!r} is not a phase (expected {', '.join(names)} or {FAIL})",
                )
            if switch.failure not in FAILURES:
                raise _fail(
                    f"phases[{i}].switches[{k}].failure", f"{switch.failure!r} (expected one of {', '.join(FAILURES)})"
                )
            if switch.when.kind == "holding_torque" and switch.when.coordinate not in phase.held:
                raise _fail(
                    f"phases[{i}].switches[{k}].when.coordinate",
                    f"{switch.when.coordinate!r} is not held in phase {phase.name!r}, so it has no holding torque",
                )
    channels = [s.channel for s in plan.schedules]
    for j, schedule in enumerate(plan.schedules):
        if schedule.channel in channels[:j]:
            raise _fail(f"schedules[{j}].channel", f"{schedule.channel!r} has two schedules")
        for phase in schedule.phases:
            if phase not in names:
                raise _fail(f"schedules[{j}].phases", f"{phase!r} is not a phase (expected {', '.join(names)})")
        for what in ("on", "off"):
            trigger = getattr(schedule, what)
            if trigger is not None and trigger.kind == "holding_torque":
                raise _fail(f"schedules[{j}].{what}", "a schedule switches at angles and times, not holding torques")


# -- torque laws as data ------------------------------------------------------------------------
def torque_to_dict(torque: object) -> dict[str, Any]:
    """A torque law as plain data: ``{"kind": "ramp", "peak_Nm": 110.0, "rise_s": 0.11}`` and so on.

    Tables keep every row; a :class:`~golfswing.actuation.profiles.FunctionProfile`
    (Python code) cannot be written down and is refused.
    """
    from golfswing.actuation.profiles import Constant, PiecewiseLinear, Ramp, Trapezoid
    from golfswing.actuation.wrist import WristTorque

    if isinstance(torque, WristTorque):
        if torque.slope_Nm_s is None:
            return {"kind": "step", "peak_Nm": torque.peak_Nm}
        return {"kind": "slope", "peak_Nm": torque.peak_Nm, "slope_Nm_s": torque.slope_Nm_s}
    if isinstance(torque, (Constant, Ramp, Trapezoid)):
        return torque.describe()
    if isinstance(torque, PiecewiseLinear):
        return {
            "kind": "table",
            "source": torque.source,
            "hold": torque.hold,
            "times_s": list(torque.times_s),
            "torques_Nm": list(torque.torques_Nm),
        }
    raise ParameterError(
        f"phase plan torque: {torque!r} cannot be written as data (a Python function); "
        "use a constant, ramp, trapezoid or table"
    )


_TORQUE_KEYS = {
    "step": ("peak_Nm",),
    "slope": ("peak_Nm", "slope_Nm_s"),
    "constant": ("torque_Nm",),
    "ramp": ("peak_Nm", "rise_s"),
    "trapezoid": ("peak_Nm", "rise_s", "hold_s", "end_s"),
    "table": ("times_s", "torques_Nm"),
}


def torque_from_dict(data: object, where: str = "torque") -> TorqueProfile | WristTorque:
    """The torque law :func:`torque_to_dict` wrote (its own checks apply: ranges, increasing times)."""
    from golfswing.actuation.profiles import Constant, PiecewiseLinear, Ramp, Trapezoid
    from golfswing.actuation.wrist import WristTorque

    table = _mapping(data, where)
    kind = table.get("kind")
    if kind not in _TORQUE_KEYS:
        raise _fail(f"{where}.kind", f"{kind!r} (expected one of {', '.join(_TORQUE_KEYS)})")
    needed = _TORQUE_KEYS[kind]
    allowed = {"kind", *needed, *(("source", "hold") if kind == "table" else ())}
    _unknown(table, allowed, where)
    for key in needed:
        if key not in table:
            raise _fail(f"{where}.{key}", f"missing (a {kind} torque needs {', '.join(needed)})")
    try:
        if kind == "table":
            return PiecewiseLinear(
                table["times_s"],
                table["torques_Nm"],
                source=str(table.get("source", "table")),
                hold=bool(table.get("hold", False)),
            )
        values = [_number(table[key], f"{where}.{key}") for key in needed]
        if kind == "step":
            return WristTorque(values[0])
        if kind == "slope":
            return WristTorque(values[0], values[1])
        return {"constant": Constant, "ramp": Ramp, "trapezoid": Trapezoid}[kind](*values)  # type: ignore[no-any-return]
    except ParameterError as exc:
        raise _fail(where, str(exc)) from None


# -- reading ---------------------------------------------------------------------------------------
def plan_from_dict(data: object) -> PhasePlan:
    """The plan :meth:`PhasePlan.to_dict` wrote, every key checked.

    Raises
    ------
    ParameterError
        One line naming the key that is missing, unknown or wrong.
    """
    top = _mapping(data, "")
    _unknown(top, {"format", "version", "action", "phases", "schedules"}, "")
    if top.get("format", FORMAT) != FORMAT:
        raise _fail("format", f"{top.get('format')!r} (expected {FORMAT!r})")
    if top.get("version", FORMAT_VERSION) != FORMAT_VERSION:
        raise _fail("version", f"{top.get('version')!r} (this golfswing reads version {FORMAT_VERSION})")
    phases = tuple(_phase(p, f"phases[{i}]") for i, p in enumerate(_list(top.get("phases"), "phases")))
    schedules = tuple(
        _schedule(s, f"schedules[{j}]") for j, s in enumerate(_list(top.get("schedules", []), "schedules"))
    )
    action = _mapping(top.get("action", {}), "action")
    return PhasePlan(phases, schedules, dict(action))


def plan_from_json(text: str) -> PhasePlan:
    """A plan from JSON text."""
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise ParameterError(f"phase plan: not JSON ({exc})") from None
    return plan_from_dict(data)


def plan_from_toml(text: str) -> PhasePlan:
    """A plan from TOML text."""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ParameterError(f"phase plan: not TOML ({exc})") from None
    return plan_from_dict(data)


@checked()
def read_plan(path: str | Path) -> PhasePlan:
    """A plan from a ``.toml`` or ``.json`` file (by its suffix; anything else is read as TOML).

    Parameters
    ----------
    path
        The file, as :meth:`PhasePlan.to_toml` or :meth:`PhasePlan.to_json` wrote it.

    Returns
    -------
    PhasePlan

    Raises
    ------
    ParameterError
        For a file that cannot be read, is not TOML or JSON, or holds a bad plan (one line naming the key).
    """
    if not isinstance(path, (str, Path)):
        raise ParameterError(f"phase plan: expected a file path, got {path!r}")
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8-sig")
    except (OSError, UnicodeDecodeError) as exc:
        raise ParameterError(f"phase plan {path}: cannot read it ({exc})") from None
    try:
        return plan_from_json(text) if path.suffix.lower() == ".json" else plan_from_toml(text)
    except ParameterError as exc:
        raise ParameterError(f"{path}: {exc}") from None


def _mapping(value: object, where: str) -> Mapping[str, Any]:
    if not isinstance(value, Mapping):
        raise _fail(where or "top level", f"expected a table, got {value!r}")
    return value


def _list(value: object, where: str) -> Sequence[Any]:
    if not isinstance(value, (list, tuple)):
        raise _fail(where, f"expected a list, got {value!r}")
    return value


def _unknown(table: Mapping[str, Any], allowed: set[str], where: str) -> None:
    unknown = sorted(str(k) for k in table if k not in allowed)
    if unknown:
        prefix = f"{where}." if where else ""
        raise _fail(f"{prefix}{unknown[0]}", f"unknown key (expected one of {', '.join(sorted(allowed))})")


def _number(value: object, where: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise _fail(where, f"expected a finite number, got {value!r}")
    return float(value)


def _text(value: object, where: str) -> str:
    if not isinstance(value, str) or not value:
        raise _fail(where, f"expected a name, got {value!r}")
    return value


def _flag(value: object, where: str) -> bool:
    if not isinstance(value, bool):
        raise _fail(where, f"expected true or false, got {value!r}")
    return value


def _names(value: object, where: str) -> tuple[str, ...]:
    return tuple(_text(v, f"{where}[{i}]") for i, v in enumerate(_list(value, where)))


def _trigger(data: object, where: str) -> Trigger:
    table = _mapping(data, where)
    kinds = [kind for kind, key in TRIGGER_KEYS.items() if key in table]
    if len(kinds) != 1:
        raise _fail(where, f"needs exactly one of {', '.join(TRIGGER_KEYS.values())}")
    kind = kinds[0]
    _unknown(table, {TRIGGER_KEYS[kind], "coordinate", "direction"}, where)
    direction = table.get("direction", "rising")
    if direction not in DIRECTIONS:
        raise _fail(f"{where}.direction", f"{direction!r} (expected rising or falling)")
    coordinate = "arm" if kind == "time" else _text(table.get("coordinate"), f"{where}.coordinate")
    value = _number(table[TRIGGER_KEYS[kind]], f"{where}.{TRIGGER_KEYS[kind]}")
    return Trigger(kind, value, coordinate, DIRECTIONS[direction])  # type: ignore[arg-type]


def _switch(data: object, where: str) -> Switch:
    table = _mapping(data, where)
    _unknown(table, {"name", "when", "then", "records", "at_entry", "failure", "reason"}, where)
    for key in ("name", "when", "then"):
        if key not in table:
            raise _fail(f"{where}.{key}", "missing")
    return Switch(
        _text(table["name"], f"{where}.name"),
        _trigger(table["when"], f"{where}.when"),
        _text(table["then"], f"{where}.then"),
        _names(table.get("records", []), f"{where}.records"),
        _flag(table.get("at_entry", False), f"{where}.at_entry"),
        _text(table.get("failure", "swing"), f"{where}.failure"),
        str(table.get("reason", "")),
    )


def _phase(data: object, where: str) -> PhaseSpec:
    table = _mapping(data, where)
    _unknown(table, {"name", "held", "switches", "impact", "stopper", "end_failure", "end_reason"}, where)
    if "name" not in table:
        raise _fail(f"{where}.name", "missing")
    listed = _list(table.get("switches", []), f"{where}.switches")
    switches = tuple(_switch(s, f"{where}.switches[{k}]") for k, s in enumerate(listed))
    return PhaseSpec(
        _text(table["name"], f"{where}.name"),
        _names(table.get("held", []), f"{where}.held"),
        switches,
        _flag(table.get("impact", False), f"{where}.impact"),
        _flag(table.get("stopper", False), f"{where}.stopper"),
        _text(table.get("end_failure", "swing"), f"{where}.end_failure"),
        str(table.get("end_reason", "")),
    )


def _schedule(data: object, where: str) -> Schedule:
    table = _mapping(data, where)
    _unknown(table, {"channel", "torque", "clock", "phases", "on", "off", "late_reason"}, where)
    channel = table.get("channel")
    if channel not in CHANNELS:
        raise _fail(f"{where}.channel", f"{channel!r} (expected one of {', '.join(CHANNELS)})")
    clock = table.get("clock", "swing")
    if clock not in CLOCKS:
        raise _fail(f"{where}.clock", f"{clock!r} (expected one of {', '.join(CLOCKS)})")
    if "torque" not in table:
        raise _fail(f"{where}.torque", "missing")
    return Schedule(
        channel,
        torque_from_dict(table["torque"], f"{where}.torque"),
        clock,
        _names(table.get("phases", []), f"{where}.phases"),
        None if table.get("on") is None else _trigger(table["on"], f"{where}.on"),
        None if table.get("off") is None else _trigger(table["off"], f"{where}.off"),
        str(table.get("late_reason", "")),
    )


# -- the building blocks the wrist actions compile from ----------------------------------------
def natural_release_lock() -> PhaseSpec:
    """The lock held until its holding torque falls through zero, the natural release (NW, AW, profiles)."""
    natural = Trigger("holding_torque", 0.0, "wrist", -1)
    return PhaseSpec(
        "locked",
        ("wrist",),
        (Switch("natural_release", natural, "free", ("natural_release", "release"), at_entry=True),),
        end_failure="release_not_reached",
        end_reason="the holding torque never turns negative: no natural release by t = {time_s:.3f} s "
        "(arm angle {arm_angle_deg:.2f} deg)",
    )


def angle_release_lock(release_deg: float, torque_limit_Nm: float) -> tuple[PhaseSpec, PhaseSpec]:
    """The lock held past the natural release to the arm angle ``release_deg`` with holding torque >= -T (PW, PAW).

    Two phases: before the natural release (a release angle reached there
    would push the wrist open: refused) and after it.
    """
    natural = Trigger("holding_torque", 0.0, "wrist", -1)
    limit = Trigger("holding_torque", -torque_limit_Nm, "wrist", -1)
    release = Trigger("angle", release_deg, "arm", 1)
    never = (
        f"the arm never reaches the release angle {release_deg} deg "
        "(t = {time_s:.3f} s, arm angle {arm_angle_deg:.2f} deg)"
    )
    too_strong = (
        f"holding the wrist locked needs more than {torque_limit_Nm:g} N m at arm angle "
        f"{{arm_angle_deg:.2f}} deg, before the release at {release_deg} deg"
    )
    over_limit = Switch("torque_limit", limit, FAIL, failure="torque_limit", reason=too_strong)
    before = PhaseSpec(
        "locked",
        ("wrist",),
        (
            Switch("natural_release", natural, "locked_past_natural", ("natural_release",), at_entry=True),
            over_limit,
            Switch(
                "release",
                release,
                FAIL,
                reason=f"release angle {release_deg} deg comes before the natural release point: the wrist "
                "would have to be pushed open (use NW or a later release)",
            ),
        ),
        end_failure="release_not_reached",
        end_reason=never,
    )
    after = PhaseSpec(
        "locked_past_natural",
        ("wrist",),
        (over_limit, Switch("release", release, "free", ("release",))),
        end_failure="release_not_reached",
        end_reason=never,
    )
    return before, after


def free_phase() -> PhaseSpec:
    """The free wrist to impact, caught by the model's stopper if it has one."""
    return PhaseSpec("free", (), (), impact=True, stopper=True, end_failure="impact_not_reached")


def wrist_schedule(
    torque: TorqueProfile | WristTorque,
    clock: Literal["swing", "switch"],
    onset_deg: float | None = None,
    termination_deg: float | None = None,
    late_reason: str = "",
) -> Schedule:
    """A wrist torque acting in the free phase between two arm angles (None: from its start, to impact)."""
    return Schedule(
        "wrist",
        torque,
        clock,
        ("free",),
        None if onset_deg is None else Trigger("angle", onset_deg, "arm", 1),
        None if termination_deg is None else Trigger("angle", termination_deg, "arm", 1),
        late_reason,
    )


def compile_plan(wrist: object, shoulder: TorqueProfile | None = None) -> PhasePlan:
    """The plan of a wrist action and a shoulder torque.

    Parameters
    ----------
    wrist
        A wrist action (``NaturalRelease()``, ``PassiveWrist``, ``ActiveWrist``,
        ``PassiveActiveWrist``, a measured ``ProfileWrist``; any object with
        ``phase_plan()``) or a plan already.
    shoulder
        The shoulder torque of the swing's time (N m); None leaves the
        channel to the set-up's default.

    Returns
    -------
    PhasePlan

    Raises
    ------
    ParameterError
        For a wrist that is neither.
    """
    key = _cache_key(wrist, shoulder)
    if key is not None and key in _COMPILED:
        return _COMPILED[key]
    if isinstance(wrist, PhasePlan):
        plan = wrist
    else:
        build = getattr(wrist, "phase_plan", None)
        if build is None:
            raise ParameterError(f"phase plan: {wrist!r} is not a wrist action")
        plan = build()
    plan = plan if shoulder is None else plan.with_shoulder(shoulder)
    if key is not None:
        if len(_COMPILED) >= 1024:
            _COMPILED.clear()
        _COMPILED[key] = plan
    return plan


# Plans of the four wrist actions with a constant, ramp or trapezoid shoulder torque, by their reprs (which
# say every value as given: 170 and 170.0 stay apart, as their JSON blocks do).  Building and checking a
# plan costs as much as a compiled swing; a study or a sweep asks for the same few plans many times.
_COMPILED: dict[tuple[type, str, type, str], PhasePlan] = {}


def _cache_key(wrist: object, shoulder: object) -> tuple[type, str, type, str] | None:
    from golfswing.actuation.profiles import Constant, Ramp, Trapezoid
    from golfswing.actuation.wrist import ActiveWrist, NaturalRelease, PassiveActiveWrist, PassiveWrist

    if type(wrist) not in (NaturalRelease, PassiveWrist, ActiveWrist, PassiveActiveWrist):
        return None
    if shoulder is not None and type(shoulder) not in (Constant, Ramp, Trapezoid):
        return None
    return type(wrist), repr(wrist), type(shoulder), repr(shoulder)
