"""The result of one simulated swing: histories, events, impact and energy."""

from __future__ import annotations

import math
import typing
from collections.abc import Callable
from dataclasses import dataclass
from functools import cached_property
from typing import TYPE_CHECKING, Any

import numpy as np

from golfswing.analysis.energy import EnergySummary
from golfswing.errors import ParameterError
from golfswing.models.base import ARM, WRIST, SwingModel, Vector
from golfswing.simulation.integrate import Segment
from golfswing.units import unit_of
from golfswing.validation import Plausible, is_number, strict_init

#: The step of sampled histories (s): below 1 us a history of one swing would fill the memory.
SAMPLE_STEP = Plausible(1e-6, 1.0, "s")


def _number(value: object, where: str) -> float:
    if not is_number(value) or not math.isfinite(float(value)):  # type: ignore[arg-type]
        raise ParameterError(f"{where}: expected a finite number, got {value!r}")
    return float(value)  # type: ignore[arg-type]


if TYPE_CHECKING:
    import pandas as pd
    from matplotlib.figure import Figure

    from golfswing.actuation.profiles import TorqueProfile
    from golfswing.actuation.wrist import WristAction
    from golfswing.analysis.criteria import Criterion


@dataclass(frozen=True)
class Phase:
    """A smooth stretch of the swing with its wrist condition.

    ``locked``: the wrist is held (the lock or the stopper); ``held``: every
    held coordinate (empty when only the wrist is, or none).
    """

    segment: Segment
    locked: bool
    wrist_torque: Callable[[float], float]
    held: tuple[int, ...] = ()

    def accelerations(
        self, model: SwingModel, q: Vector, qd: Vector, tau_shoulder: float, t: float
    ) -> tuple[Vector, float]:
        """(q'', wrist torque) in this stretch: the holding torque while the wrist is held, else the applied one."""
        if set(self.held) <= {WRIST}:
            return model.accelerations(q, qd, tau_shoulder, self.wrist_torque(t), self.locked)
        u = model.drive @ np.array([tau_shoulder, self.wrist_torque(t)])
        qdd, holding = model.constrained_accelerations(q, qd, u, model.held_mask(self.held))
        return qdd, float(holding[WRIST] if self.locked else self.wrist_torque(t))


@dataclass(frozen=True)
class SwingEvent:
    """Something that happened at an instant of the swing.

    Attributes
    ----------
    name : str
        ``natural_release``, ``release``, ``wrist_torque_on``, ``wrist_torque_off``,
        ``stopper_contact``, ``stopper_release``, ``breakpoint`` or ``impact``.
    time_s : float
        Time from the start of the downswing (s).
    arm_angle_deg, wrist_angle_deg : float
        theta1 and theta2 then (deg).
    """

    name: str
    time_s: float
    arm_angle_deg: float
    wrist_angle_deg: float

    def to_dict(self) -> dict[str, float]:
        """The JSON block: ``time_s`` (s) and ``arm_angle_deg`` (deg)."""
        return {"time_s": self.time_s, "arm_angle_deg": self.arm_angle_deg}


@dataclass(frozen=True)
class Impact:
    """The state at impact and what the criterion measured there.

    Attributes
    ----------
    time_s : float
        Impact time from the start of the downswing (s).
    head_speed_m_s : float
        v_h, the horizontal (X) head speed (m/s, eqs 2-6, 3-34).
    ball_position_m : float
        The head's X at impact, the optimum ball position (m, eqs 2-8, 3-36).
    head_height_m : float
        The head's Y at impact (m).
    arm_angle_deg, wrist_angle_deg : float
        theta1, theta2 at impact (deg).
    arm_rate_rad_s, wrist_rate_rad_s : float
        theta1', theta2' at impact (rad/s).
    criterion_residual : float
        The criterion's residual at the located root (its own unit; ~0).
    """

    time_s: float
    head_speed_m_s: float
    ball_position_m: float
    head_height_m: float
    arm_angle_deg: float
    wrist_angle_deg: float
    arm_rate_rad_s: float
    wrist_rate_rad_s: float
    criterion_residual: float

    def to_dict(self) -> dict[str, float]:
        """The JSON ``impact`` block (units in the keys)."""
        return {
            "time_s": self.time_s,
            "head_speed_m_s": self.head_speed_m_s,
            "ball_position_m": self.ball_position_m,
            "arm_angle_deg": self.arm_angle_deg,
            "wrist_angle_deg": self.wrist_angle_deg,
            "arm_rate_rad_s": self.arm_rate_rad_s,
            "wrist_rate_rad_s": self.wrist_rate_rad_s,
        }


@strict_init
@dataclass(frozen=True)
class SwingResult:
    """One downswing from the start to impact.

    Time histories come from the integrator's dense output (``sample``,
    ``to_pandas``); ``impact``, ``release`` and ``energy`` summarise it.
    Build one with :func:`~golfswing.simulate`; :meth:`build` is the phase
    machine's constructor.

    Attributes
    ----------
    model : SwingModel
        The equations the swing was solved with (``model.params`` its parameters).
    wrist : WristAction
        The wrist action as given (a :class:`~golfswing.actuation.plan.PhasePlan` when the swing ran one).
    shoulder : TorqueProfile
        The shoulder torque of time (N m).
    criterion : Criterion
        The impact criterion.
    phases : tuple of Phase
        The smooth stretches (segments of the dense solution) between restarts.
    events : tuple of SwingEvent
        Release, torque switches, stopper contacts and impact, in order.
    initial_state, impact_state : ndarray
        [q, q', shoulder work (J), wrist work (J), dissipated energy (J)] at
        the start and at impact (q in rad and m, q' in rad/s and m/s).
    impact : Impact
        The state at impact (m/s, m, deg, rad/s).
    energy : EnergySummary
        Work and energies at impact (J, eqs 2-16..2-19).
    """

    model: SwingModel
    wrist: WristAction
    shoulder: TorqueProfile
    criterion: Criterion
    phases: tuple[Phase, ...]
    events: tuple[SwingEvent, ...]
    initial_state: Vector
    impact: Impact
    impact_state: Vector
    energy: EnergySummary

    def __post_init__(self) -> None:
        # built by the phase machine; a hand-made one with the wrong parts fails here, not in a summary
        from golfswing.actuation.measured import ProfileWrist
        from golfswing.actuation.plan import PhasePlan
        from golfswing.actuation.profiles import TorqueProfile
        from golfswing.actuation.schedule import ScheduledWrist
        from golfswing.actuation.wrist import WristAction
        from golfswing.analysis.criteria import Criterion

        wrist_kinds = (*typing.get_args(WristAction), ProfileWrist, ScheduledWrist, PhasePlan)
        for name, kind in (
            ("model", SwingModel),
            ("wrist", wrist_kinds),
            ("shoulder", TorqueProfile),
            ("criterion", Criterion),
            ("impact", Impact),
            ("energy", EnergySummary),
        ):
            if not isinstance(getattr(self, name), kind):
                shown = " or ".join(k.__name__ for k in kind) if isinstance(kind, tuple) else kind.__name__
                raise ParameterError(f"SwingResult {name}: expected {shown}, got {getattr(self, name)!r}")
        for name in ("phases", "events"):
            if not isinstance(getattr(self, name), tuple):
                raise ParameterError(f"SwingResult {name}: expected a tuple, got {getattr(self, name)!r}")
        for name in ("initial_state", "impact_state"):
            if not isinstance(getattr(self, name), np.ndarray):
                raise ParameterError(f"SwingResult {name}: expected an array, got {getattr(self, name)!r}")

    @classmethod
    def build(
        cls,
        model: SwingModel,
        wrist: WristAction,
        shoulder: TorqueProfile,
        criterion: Criterion,
        phases: list[Phase],
        events: list[SwingEvent],
        y0: Vector,
        t_impact: float,
        y_impact: Vector,
    ) -> SwingResult:
        """The result of a finished swing (called by the phase machine).

        Parameters
        ----------
        model, wrist, shoulder, criterion
            What the swing was solved with.
        phases, events
            The smooth stretches and the events, in order.
        y0, y_impact
            The phase machine's state at the start and at impact.
        t_impact
            Impact time (s).

        Returns
        -------
        SwingResult
        """
        n = model.n_dof
        last = phases[-1]
        qdd, _ = last.accelerations(model, y_impact[:n], y_impact[n : 2 * n], shoulder(t_impact), t_impact)
        impact, energy = impact_summary(model, criterion, y0, t_impact, y_impact, qdd)
        return cls(model, wrist, shoulder, criterion, tuple(phases), tuple(events), y0, impact, y_impact, energy)

    # -- events --------------------------------------------------------
    def event(self, name: str) -> SwingEvent | None:
        """The first event called ``name`` (``release``, ``natural_release``, ...), or None."""
        return next((e for e in self.events if e.name == name), None)

    @property
    def release(self) -> SwingEvent | None:
        """Where the wrist was let go (time s, arm angle deg): the natural release for NW and AW,
        theta1^r for PW and PAW; None if it never was (the swing then raised instead)."""
        return self.event("release")

    @property
    def natural_release(self) -> SwingEvent | None:
        """Where the holding torque of the locked wrist falls through zero (theta1^n; time s, angle deg)."""
        return self.event("natural_release")

    @property
    def wrist_torque_acted(self) -> bool | None:
        """Whether the wrist action's torque ever switched on (None for actions without one: NW, PW)."""
        name = getattr(self.wrist, "name", None)
        if name not in ("AW", "PAW"):
            return None
        return self.event("wrist_torque_on") is not None

    @cached_property
    def _validity_notes(self) -> tuple[str, ...]:
        return tuple(self.model.validity_notes(self.state_at, self.impact.time_s))

    @property
    def notes(self) -> tuple[str, ...]:
        """Things the numbers alone do not say: a requested torque that never acted, a torque table held
        past its end, a swing that leaves the model's validity.  Printed by :meth:`summary` and in
        ``to_dict()["notes"]``."""
        out = list(self._validity_notes)
        if self.wrist_torque_acted is False:
            onset = self.wrist.describe().get("onset_deg")
            out.append(
                f"the {self.wrist.name} wrist torque never acted: impact at arm angle "
                f"{self.impact.arm_angle_deg:.2f} deg came before its onset at {onset:g} deg"
            )
        for what, profile in (("shoulder", self.shoulder), ("wrist", getattr(self.wrist, "profile", None))):
            times = getattr(profile, "times_s", None)
            if getattr(profile, "hold", False) and times and self.impact.time_s > times[-1]:
                out.append(
                    f"the {what} torque table {profile.source} ends at {times[-1]:g} s; its last value was held "  # type: ignore[union-attr]
                    f"until impact at {self.impact.time_s:.4f} s"
                )
        return tuple(out)

    @property
    def head_speed(self) -> float:
        """Horizontal head speed v_h at impact (m/s)."""
        return self.impact.head_speed_m_s

    @property
    def ball_position(self) -> float:
        """Head X at impact, the optimum ball position (m)."""
        return self.impact.ball_position_m

    # -- histories -----------------------------------------------------
    def state_at(self, t: float) -> Vector:
        """Full state (q, q', work integrals) at time ``t`` from the dense solution."""
        if not is_number(t):
            raise ParameterError(f"state_at: t: expected a number of seconds, got {t!r}")
        for phase in self.phases:
            if phase.segment.t0 <= t <= phase.segment.t1:
                return np.asarray(phase.segment(t))
        raise ParameterError(f"state_at: t = {t} s is outside the swing [0, {self.impact.time_s}] s")

    def sample(self, dt: float = 5e-4) -> dict[str, np.ndarray]:
        """Time histories on a grid of step ``dt`` (s) plus every phase boundary.

        Every column names its unit (:data:`HISTORY_UNITS` and the model's
        coordinates): ``time_s``; ``wrist_locked``; per coordinate its value,
        rate and acceleration (``arm_angle_rad``, ``arm_rate_rad_s``,
        ``arm_acc_rad_s2``; shaft modes ``q1_m``, ``q1_rate_m_s``, ...);
        ``shoulder_torque_Nm`` and ``wrist_torque_Nm`` (the holding torque
        while the wrist is locked); the head's position ``head_x_m``,
        ``head_y_m``, velocity ``head_vx_m_s`` (v_h, eq 2-6), ``head_vy_m_s``
        and speed ``head_speed_m_s`` (the magnitude); plus the model's own
        columns (the flexible shaft's ``tip_deflection_m``).
        """
        SAMPLE_STEP.check(_number(dt, "sample: dt"), "sample: dt", "s")
        model, n = self.model, self.model.n_dof
        names = history_coordinate_columns(model)
        columns: dict[str, list[float]] = {"time_s": [], "wrist_locked": []}
        for value_rate_acc in names:
            for column in value_rate_acc:
                columns[column] = []
        for key in ("shoulder_torque_Nm", "wrist_torque_Nm", "head_x_m", "head_y_m", "head_vx_m_s", "head_vy_m_s"):
            columns[key] = []
        columns["head_speed_m_s"] = []
        extras: dict[str, list[float]] = {}
        for phase in self.phases:
            seg = phase.segment
            if seg.t1 <= seg.t0:
                continue
            times = np.append(np.arange(seg.t0, seg.t1, dt), seg.t1)
            states = np.asarray(seg(times)).T
            for t, y in zip(times, states):
                q, qd = y[:n], y[n : 2 * n]
                tau1 = self.shoulder(t)
                qdd, tau2 = phase.accelerations(model, q, qd, tau1, t)
                columns["time_s"].append(t)
                columns["wrist_locked"].append(float(phase.locked))
                for i, (value, rate, acc) in enumerate(names):
                    columns[value].append(q[i])
                    columns[rate].append(qd[i])
                    columns[acc].append(qdd[i])
                columns["shoulder_torque_Nm"].append(tau1)
                columns["wrist_torque_Nm"].append(tau2)
                hx, hy = model.head_position(q)
                vx, vy = model.head_velocity(q, qd)
                columns["head_x_m"].append(hx)
                columns["head_y_m"].append(hy)
                columns["head_vx_m_s"].append(vx)
                columns["head_vy_m_s"].append(vy)
                columns["head_speed_m_s"].append(math.hypot(vx, vy))
                for key, value in model.history_extras(q, qd).items():
                    extras.setdefault(key, []).append(value)
        columns.update(extras)
        return {k: np.asarray(v) for k, v in columns.items()}

    @cached_property
    def history(self) -> dict[str, np.ndarray]:
        """:meth:`sample` at the default step, computed once."""
        return self.sample()

    def to_pandas(self, dt: float | None = None) -> pd.DataFrame:
        """Time histories as a DataFrame indexed by ``time_s`` (columns of :meth:`sample`).

        Arm and wrist angles are also given in degrees (``arm_angle_deg``,
        ``wrist_angle_deg``); ``frame.attrs["units"]`` maps every column to its unit.
        """
        import pandas as pd

        data = self.history if dt is None else self.sample(dt)
        frame = pd.DataFrame(data)
        for name in self.model.coordinate_names[:2]:
            frame[f"{name}_angle_deg"] = np.degrees(frame[f"{name}_angle_rad"])
        frame["wrist_locked"] = frame["wrist_locked"].astype(bool)
        frame = frame.set_index("time_s")
        frame.attrs["units"] = {"time_s": "s", **{c: column_unit(c) for c in frame.columns}}
        return frame

    # -- summaries -----------------------------------------------------
    def to_dict(self) -> dict[str, Any]:
        """The summary as the CLI's ``--json`` prints it."""
        out: dict[str, Any] = {
            "model": self.model.name,
            "criterion": self.criterion.name,
            "wrist_action": self.wrist.describe(),
            "shoulder_torque": self.shoulder.describe(),
            "natural_release": None if self.natural_release is None else self.natural_release.to_dict(),
            "release": None if self.release is None else self.release.to_dict(),
            "impact": self.impact.to_dict(),
            "energy": self.energy.to_dict(),
            "notes": list(self.notes),
        }
        if self.wrist_torque_acted is not None:
            out["wrist_torque_acted"] = self.wrist_torque_acted
        out.update(self.extras)
        return out

    @property
    def extras(self) -> dict[str, dict[str, object]]:
        """The model's own blocks of :meth:`to_dict` (the flexible ``shaft``, each body's energy), without the
        rest: what a table of many swings reads (:meth:`~golfswing.models.base.SwingModel.impact_extras`)."""
        return self.model.impact_extras(self.impact_state, self.initial_state)

    def summary_rows(self) -> list[tuple[str, str, str]]:
        """The (label, value, unit) rows of :meth:`summary`; subclasses append their own."""
        d = self.to_dict()
        rows = [
            ("model", d["model"], ""),
            ("criterion", d["criterion"], ""),
            ("wrist action", ", ".join(f"{k}={v}" for k, v in d["wrist_action"].items()), ""),
        ]
        if self.natural_release is not None:
            rows.append(("natural release arm angle", f"{self.natural_release.arm_angle_deg:.3f}", "deg"))
        if self.release is not None:
            rows.append(("release time", f"{self.release.time_s:.5f}", "s"))
            rows.append(("release arm angle", f"{self.release.arm_angle_deg:.3f}", "deg"))
        imp = self.impact
        rows += [
            ("impact time", f"{imp.time_s:.5f}", "s"),
            ("head speed v_h", f"{imp.head_speed_m_s:.4f}", "m/s"),
            ("ball position", f"{imp.ball_position_m:.4f}", "m"),
            ("arm angle", f"{imp.arm_angle_deg:.3f}", "deg"),
            ("wrist angle", f"{imp.wrist_angle_deg:.3f}", "deg"),
            ("arm rate", f"{imp.arm_rate_rad_s:.4f}", "rad/s"),
            ("wrist rate", f"{imp.wrist_rate_rad_s:.4f}", "rad/s"),
        ]
        e = self.energy
        rows += [
            ("total work E", f"{e.total_work_J:.2f}", "J"),
            ("  shoulder work", f"{e.shoulder_work_J:.2f}", "J"),
            ("  wrist work", f"{e.wrist_work_J:.2f}", "J"),
            ("  gravity work", f"{e.gravity_work_J:.2f}", "J"),
            ("kinetic energy, arm", f"{e.arm_kinetic_J:.2f}", "J"),
            ("kinetic energy, club", f"{e.club_kinetic_J:.2f}", "J"),
            ("head horizontal K4", f"{e.head_kinetic_horizontal_J:.2f}", "J"),
            ("efficiency eta = K4/E", f"{e.efficiency:.4f}", ""),
            ("energy balance residual", f"{e.balance_residual_J:.2e}", "J"),
        ]
        for block, values in self.extras.items():
            for key, value in values.items():
                rows.append((f"{block}: {key}", f"{value:.6g}" if isinstance(value, float) else str(value), ""))
        rows += [("note", note, "") for note in self.notes]
        return rows

    def summary(self) -> str:
        """A readable table of the impact, release and energy."""
        rows = self.summary_rows()
        width = max(len(r[0]) for r in rows)
        return "\n".join(f"{label:<{width}}  {value} {unit}".rstrip() for label, value, unit in rows)

    def plot(self, path: str | None = None) -> Figure:
        """Angles, rates, v_h and torques against time plus a stroboscopic stick figure."""
        from golfswing.visualisation.swing import plot_swing

        return plot_swing(self, path)


def history_coordinate_columns(model: SwingModel) -> list[tuple[str, str, str]]:
    """(value, rate, acceleration) column names of each coordinate, units in the names."""
    out = []
    for name, unit in zip(model.coordinate_names, model.coordinate_units):
        value = f"{name}_angle_rad" if unit == "rad" else f"{name}_{unit}"
        out.append((value, f"{name}_rate_{unit}_s", f"{name}_acc_{unit}_s2"))
    return out


def column_unit(column: str) -> str:
    """The unit a history column's name ends in (``head_vx_m_s`` -> ``m/s``); "" for flags."""
    return unit_of(column)


def impact_summary(
    model: SwingModel, criterion: Criterion, y0: Vector, t_impact: float, y_impact: Vector, qdd: Vector
) -> tuple[Impact, EnergySummary]:
    """The impact block and the energy balance of a swing that reached impact at ``t_impact`` in ``y_impact``.

    ``y0``, ``y_impact`` are phase-machine states [q, q', W_shoulder, W_wrist, E_dissipated] (rad, m,
    rad/s, m/s, J) and ``qdd`` the accelerations at impact; any backend's phase machine calls this.
    """
    n = model.n_dof
    q, qd = y_impact[:n], y_impact[n : 2 * n]
    x, y = model.head_position(q)
    impact = Impact(
        time_s=float(t_impact),
        head_speed_m_s=float(model.head_velocity(q, qd)[0]),
        ball_position_m=float(x),
        head_height_m=float(y),
        arm_angle_deg=math.degrees(q[ARM]),
        wrist_angle_deg=math.degrees(q[WRIST]),
        arm_rate_rad_s=float(qd[ARM]),
        wrist_rate_rad_s=float(qd[WRIST]),
        criterion_residual=float(criterion.residual(model, q, qd, qdd)),
    )
    q0, qd0 = y0[:n], y0[n : 2 * n]
    kinetic = model.kinetic_energies(q, qd)
    strain0, strain = model.elastic_energy(q0), model.elastic_energy(q)
    energy = EnergySummary(
        shoulder_work_J=float(y_impact[2 * n]),
        wrist_work_J=float(y_impact[2 * n + 1]),
        gravity_work_J=model.gravity_energy(q0) - model.gravity_energy(q),
        # the golfer's bodies (the arm; the torso too where a model has one) and the club's
        arm_kinetic_J=float(sum(v for k, v in kinetic.items() if k not in model.club_bodies)),
        club_kinetic_J=float(sum(v for k, v in kinetic.items() if k in model.club_bodies)),
        head_kinetic_horizontal_J=0.5 * model.head_mass * impact.head_speed_m_s**2,
        initial_kinetic_J=float(sum(model.kinetic_energies(q0, qd0).values())),
        strain_energy_J=float(strain),
        strain_energy_change_J=float(strain - strain0),
        dissipated_J=float(y_impact[2 * n + 2]),
    )
    return impact, energy
