"""Robot versus virtual golfer (section 5.5): one emulation experiment and its results.

:func:`emulate` simulates a golfer's own swing (:mod:`golfers`), then the robot
swinging the same club under the impedance controller at a control period of
1, 4 or 10 ms (or any whole number of plant steps), and compares the two: time
histories of the arm and club angles and rates (Figures 5-12..5-15), the
tracking errors until impact (RMS and maximum of alpha, alpha', beta, beta')
and the peak rates.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from functools import cached_property
from typing import TYPE_CHECKING, Any

import numpy as np

from golfswing.actuation.profiles import TorqueProfile, as_torque_profile
from golfswing.errors import ParameterError
from golfswing.models.base import ARM, WRIST
from golfswing.models.flexible import FlexibleSwingModel
from golfswing.params.flexible import FlexibleParams
from golfswing.robot.closed_loop import LoopLog, SimulatedRobot, run_closed_loop
from golfswing.robot.controller import CHAPTER5_SHOULDER_TORQUE, ImpedanceConfig, ImpedanceController
from golfswing.robot.faults import Fault, FaultyRobot
from golfswing.robot.golfers import GOLFERS, VirtualGolfer, robot_params, simulate_golfer
from golfswing.robot.plant import HeadDrag, PlantSample, RobotHardware, RobotPlant
from golfswing.robot.sensors import SensorBank, SensorSuite
from golfswing.simulation.result import SwingResult
from golfswing.units import unit_of
from golfswing.validation import Plausible, check_fields, checked, ranged, strict_init

if TYPE_CHECKING:
    import pandas as pd
    from matplotlib.figure import Figure

#: The signals compared, with their units in the output keys.
SIGNALS: dict[str, str] = {
    "alpha_rad": "arm angle alpha",
    "alpha_rate_rad_s": "arm rate alpha'",
    "beta_rad": "club angle beta (relative to the arm)",
    "beta_rate_rad_s": "club rate beta'",
}


@strict_init
@dataclass(frozen=True)
class RobotConfig:
    """The robot side of an experiment: its club model, hardware, sensors and noise seed.

    ``params`` default: the ``robot-club`` preset (Table 5-1, J1r = 0.082 kg m^2).
    ``wrist_viscosity_compensation`` adds c beta' to the load cell's N_r (see
    :mod:`golfswing.robot.controller`); False uses eq 5-11 as printed.
    """

    params: FlexibleParams | None = None
    hardware: RobotHardware = field(default_factory=RobotHardware)
    sensors: SensorSuite = field(default_factory=SensorSuite)
    seed: int = ranged(0, 2**32 - 1, default=0)
    wrist_viscosity_compensation: bool = True
    velocity_limit_rad_s: float = ranged(1e-3, 1e3, default=40.0)

    def __post_init__(self) -> None:
        check_fields(self, "robot")

    def robot_params(self) -> FlexibleParams:
        """The robot's club and arm: ``params``, or the ``robot-club`` preset."""
        return robot_params() if self.params is None else self.params


_ROBOT_COLUMNS = {
    "time_s": lambda s: s.time_s,
    "alpha_rad": lambda s: s.q[ARM],
    "beta_rad": lambda s: s.q[WRIST],
    "alpha_rate_rad_s": lambda s: s.qd[ARM],
    "beta_rate_rad_s": lambda s: s.qd[WRIST],
    "motor_torque_Nm": lambda s: s.motor_torque_Nm,
    "reaction_force_N": lambda s: s.reaction_force_N,
    "reaction_torque_Nm": lambda s: s.reaction_torque_Nm,
    "head_x_m": lambda s: s.head_x_m,
}
#: The names without units that column() accepted before they carried their units.
_ROBOT_COLUMN_ALIASES = {
    "alpha": "alpha_rad",
    "beta": "beta_rad",
    "alpha_rate": "alpha_rate_rad_s",
    "beta_rate": "beta_rate_rad_s",
    "motor_torque": "motor_torque_Nm",
    "reaction_force": "reaction_force_N",
    "reaction_torque": "reaction_torque_Nm",
    "head_x": "head_x_m",
}


@dataclass(frozen=True)
class RobotRun:
    """The robot's swing: the plant's log, the controller's log and what happened when.

    Attributes
    ----------
    samples : tuple of PlantSample
        The plant's state every log step (:meth:`column` reads them by name and unit).
    loop : LoopLog
        The controller's side: each period's measurement, step and command.
    period_s : float
        The control period (s).
    events : tuple of (str, float)
        The plant's events (release, stopper contact, impact) and their times (s).
    impact_time_s, release_time_s : float or None
        When the head reached X = 0 and when the wrist left its stopper (s); None if never.
    impact_state : ndarray or None
        [q, q'] at the robot's impact (rad, m, rad/s, m/s).
    fault : Fault or None
        The fault injected into the run (:mod:`golfswing.robot.faults`), if any.
    fault_injected_at_s : float or None
        The first sample the fault touched (s from the start); None if it never began.
    """

    samples: tuple[PlantSample, ...]
    loop: LoopLog
    period_s: float
    events: tuple[tuple[str, float], ...]
    impact_time_s: float | None
    impact_state: np.ndarray | None
    release_time_s: float | None
    fault: Fault | None = None
    fault_injected_at_s: float | None = None  # the first sample the fault touched (s from the start)

    @property
    def stop_reason(self) -> str | None:
        """Why the controller stopped: ``impact: swing complete``, a fault, or ``no impact within ...``."""
        return self.loop.stop_reason

    def fault_report(self) -> dict[str, Any] | None:
        """The injected fault and what the controller did about it (None without a fault).

        ``detection_latency_s`` runs from the fault's start to the sample the
        controller stopped at; ``detected`` is False when the swing ran on
        (to impact or the time limit) without noticing.
        """
        if self.fault is None:
            return None
        records = self.loop.records
        stopped = next((r for r in records if r.command.stopped), None)
        detected = stopped is not None and not (self.loop.stop_reason or "").startswith(("impact", "no impact"))
        stop_time = self.loop.stop_time_s
        return {
            **self.fault.to_dict(),
            "injected_at_s": self.fault_injected_at_s,
            "detected": detected,
            "stop_time_s": stop_time,
            "detection_latency_s": round(stop_time - self.fault.time_s, 9)
            if detected and stop_time is not None
            else None,
            "stop_reason": self.loop.stop_reason,
            "command_after_stop": None
            if stopped is None
            else {"velocity_rad_s": stopped.command.velocity_rad_s, "brake": stopped.command.brake},
        }

    @property
    def reached_impact(self) -> bool:
        """Whether the robot's head reached impact (X = 0) before the controller stopped."""
        return self.impact_time_s is not None

    def column(self, name: str) -> np.ndarray:
        """A plant signal at every logged instant, named with its unit.

        Parameters
        ----------
        name
            ``time_s``, ``alpha_rad``, ``beta_rad``, ``alpha_rate_rad_s``,
            ``beta_rate_rad_s``, ``motor_torque_Nm``, ``reaction_force_N``,
            ``reaction_torque_Nm`` or ``head_x_m`` (the names without units,
            ``alpha``, ``motor_torque``, ..., are accepted as before).

        Returns
        -------
        ndarray
        """
        key = _ROBOT_COLUMN_ALIASES.get(name, name)
        if key not in _ROBOT_COLUMNS:
            raise ParameterError(f"robot column {name!r}: unknown (expected one of: {', '.join(_ROBOT_COLUMNS)})")
        getter = _ROBOT_COLUMNS[key]
        return np.array([getter(s) for s in self.samples])


@dataclass(frozen=True)
class Emulation:
    """The robot emulating one golfer at one control period (what :func:`emulate` returns).

    Attributes
    ----------
    golfer : VirtualGolfer
        The golfer emulated.
    golfer_arm_inertia_kg_m2, robot_arm_inertia_kg_m2 : float
        J1h and J1r about the shoulder (kg m^2).
    period_s : float
        The control period (s).
    ideal_sensors : bool
        Whether the sensors were noise-free and unquantized.
    seed : int
        The sensor noise's seed.
    head_drag : HeadDrag or None
        Air drag on the robot's head (none on the golfer's).
    golfer_swing : SwingResult
        The golfer's own swing, the reference.
    robot : RobotRun
        The robot's swing; ``robot.reached_impact`` and ``robot.stop_reason`` say how it ended.
    """

    golfer: VirtualGolfer
    golfer_arm_inertia_kg_m2: float
    robot_arm_inertia_kg_m2: float
    period_s: float
    ideal_sensors: bool
    seed: int
    head_drag: HeadDrag | None
    golfer_swing: SwingResult
    robot: RobotRun

    # -- histories ---------------------------------------------------------------
    @cached_property
    def _histories(self) -> dict[str, np.ndarray]:
        robot = self.robot
        t = robot.column("time_s")
        n = self.golfer_swing.model.n_dof
        t_golfer_end = self.golfer_swing.impact.time_s
        golfer = np.full((len(t), 2 * n), math.nan)
        for k, time in enumerate(t):
            if time <= t_golfer_end:
                golfer[k] = self.golfer_swing.state_at(float(time))[: 2 * n]
        records = robot.loop.records
        command_times = np.array([r.measurement.time_s for r in records])
        references = np.array([r.command.velocity_rad_s for r in records])
        index = np.searchsorted(command_times, t, side="right") - 1
        reference = np.where(index >= 0, references[np.clip(index, 0, None)], 0.0)
        return {
            "time_s": t,
            "golfer_alpha_rad": golfer[:, ARM],
            "robot_alpha_rad": robot.column("alpha_rad"),
            "golfer_beta_rad": golfer[:, WRIST],
            "robot_beta_rad": robot.column("beta_rad"),
            "golfer_alpha_rate_rad_s": golfer[:, n + ARM],
            "robot_alpha_rate_rad_s": robot.column("alpha_rate_rad_s"),
            "golfer_beta_rate_rad_s": golfer[:, n + WRIST],
            "robot_beta_rate_rad_s": robot.column("beta_rate_rad_s"),
            "reference_rate_rad_s": reference,
            "motor_torque_Nm": robot.column("motor_torque_Nm"),
            "reaction_force_N": robot.column("reaction_force_N"),
            "reaction_torque_Nm": robot.column("reaction_torque_Nm"),
        }

    def to_pandas(self) -> pd.DataFrame:
        """Golfer and robot side by side, indexed by ``time_s``; angles in rad and deg, rates in rad/s.

        The golfer's columns are NaN after the golfer's impact; ``reference_rate_rad_s``
        is the velocity command held over each control period.
        """
        import pandas as pd

        from golfswing.simulation.result import column_unit

        frame = pd.DataFrame(self._histories).set_index("time_s")
        for who in ("golfer", "robot"):
            for angle in ("alpha", "beta"):
                frame[f"{who}_{angle}_deg"] = np.degrees(frame[f"{who}_{angle}_rad"])
        frame.attrs["units"] = {"time_s": "s", **{c: column_unit(c) for c in frame.columns}}
        return frame

    @property
    def comparison_end_s(self) -> float:
        """Errors are measured up to the first of the two impacts."""
        robot_end = self.robot.impact_time_s if self.robot.impact_time_s is not None else math.inf
        return min(self.golfer_swing.impact.time_s, robot_end)

    def _pairs(self) -> dict[str, tuple[np.ndarray, np.ndarray]]:
        h = self._histories
        keep = h["time_s"] <= self.comparison_end_s + 1e-12
        return {
            "alpha_rad": (h["robot_alpha_rad"][keep], h["golfer_alpha_rad"][keep]),
            "alpha_rate_rad_s": (h["robot_alpha_rate_rad_s"][keep], h["golfer_alpha_rate_rad_s"][keep]),
            "beta_rad": (h["robot_beta_rad"][keep], h["golfer_beta_rad"][keep]),
            "beta_rate_rad_s": (h["robot_beta_rate_rad_s"][keep], h["golfer_beta_rate_rad_s"][keep]),
        }

    @cached_property
    def tracking(self) -> dict[str, dict[str, float]]:
        """Per signal: RMS and maximum of |robot - golfer| until impact, and the maximum over the golfer's peak."""
        out: dict[str, dict[str, float]] = {}
        for key, (robot, golfer) in self._pairs().items():
            error = robot - golfer
            peak = float(np.nanmax(np.abs(golfer)))
            worst = float(np.nanmax(np.abs(error)))
            out[key] = {
                "rms": float(np.sqrt(np.nanmean(error**2))),
                "max": worst,
                "max_over_golfer_peak": worst / peak if peak > 0 else math.nan,
            }
        return out

    def tracking_frame(self) -> pd.DataFrame:
        """:attr:`tracking` as a table, one row per signal, with the signal's ``unit`` (rad or rad/s)."""
        import pandas as pd

        rows = [
            {"signal": key, "description": SIGNALS[key], "unit": unit_of(key), **values}
            for key, values in self.tracking.items()
        ]
        frame = pd.DataFrame(rows)
        # rms and max are in each row's unit (rad or rad/s); the ratio has none
        frame.attrs["units"] = {"rms": "per row: unit", "max": "per row: unit", "max_over_golfer_peak": ""}
        return frame

    @cached_property
    def golfer_peaks(self) -> dict[str, float]:
        """The golfer's peak rates over the swing: alpha', beta' and the club's absolute alpha' + beta' (rad/s)."""
        return peak_rates(self.golfer_swing.history["arm_rate_rad_s"], self.golfer_swing.history["wrist_rate_rad_s"])

    @cached_property
    def robot_peaks(self) -> dict[str, float]:
        """The same peaks for the robot until its impact (rad/s)."""
        h = self._histories
        end = self.robot.impact_time_s if self.robot.impact_time_s is not None else math.inf
        keep = h["time_s"] <= end + 1e-12
        return peak_rates(h["robot_alpha_rate_rad_s"][keep], h["robot_beta_rate_rad_s"][keep])

    # -- summaries -----------------------------------------------------------------
    def to_dict(self) -> dict[str, Any]:
        """The summary the CLI's ``--json`` prints."""
        impact = self.golfer_swing.impact
        robot_impact: dict[str, Any] = {"time_s": self.robot.impact_time_s}
        if self.robot.impact_state is not None:
            n = self.golfer_swing.model.n_dof
            y = self.robot.impact_state
            robot_impact.update(
                arm_angle_deg=math.degrees(y[ARM]),
                wrist_angle_deg=math.degrees(y[WRIST]),
                arm_rate_rad_s=float(y[n + ARM]),
                wrist_rate_rad_s=float(y[n + WRIST]),
            )
        return {
            "golfer": {
                "name": self.golfer.name,
                "arm_mass_kg": self.golfer.arm_mass_kg,
                "arm_inertia_kg_m2": self.golfer_arm_inertia_kg_m2,
            },
            "robot": {
                "arm_inertia_kg_m2": self.robot_arm_inertia_kg_m2,
                "period_ms": 1e3 * self.period_s,
                "ideal_sensors": self.ideal_sensors,
                "seed": self.seed,
                "head_drag_area_m2": None if self.head_drag is None else self.head_drag.drag_area_m2,
                "stop_reason": self.robot.stop_reason,
                "stop_time_s": self.robot.loop.stop_time_s,
                "peak_motor_torque_Nm": float(np.nanmax(np.abs(self._histories["motor_torque_Nm"]))),
            },
            "tracking": self.tracking,
            "golfer_peaks": self.golfer_peaks,
            "robot_peaks": self.robot_peaks,
            "impact": {
                "golfer": {
                    "time_s": impact.time_s,
                    "arm_angle_deg": impact.arm_angle_deg,
                    "wrist_angle_deg": impact.wrist_angle_deg,
                    "arm_rate_rad_s": impact.arm_rate_rad_s,
                    "wrist_rate_rad_s": impact.wrist_rate_rad_s,
                    "head_speed_m_s": impact.head_speed_m_s,
                },
                "robot": robot_impact,
            },
            "compared_until_s": self.comparison_end_s,
            **({"fault": self.robot.fault_report()} if self.robot.fault is not None else {}),
        }

    def summary(self) -> str:
        """A readable table of the tracking errors and peaks."""
        d = self.to_dict()
        lines = [
            f"golfer {d['golfer']['name']} (J1h = {self.golfer_arm_inertia_kg_m2:.4g} kg m^2) emulated by the robot "
            f"(J1r = {self.robot_arm_inertia_kg_m2:.4g} kg m^2) at {1e3 * self.period_s:g} ms"
            + (", ideal sensors" if self.ideal_sensors else ""),
            f"impact: golfer {d['impact']['golfer']['time_s']:.4f} s, robot "
            + (
                f"{self.robot.impact_time_s:.4f} s"
                if self.robot.impact_time_s is not None
                else f"none ({self.robot.stop_reason})"
            ),
            f"{'signal':<18} {'rms':>10} {'max':>10} {'max/peak':>9}",
        ]
        for key, v in d["tracking"].items():
            lines.append(f"{key:<18} {v['rms']:>10.4g} {v['max']:>10.4g} {100 * v['max_over_golfer_peak']:>8.2f}%")
        g, r = d["golfer_peaks"], d["robot_peaks"]
        lines.append(f"peak arm rate   golfer {g['arm_rate_rad_s']:.3f}  robot {r['arm_rate_rad_s']:.3f} rad/s")
        lines.append(f"peak club rate  golfer {g['club_rate_rad_s']:.3f}  robot {r['club_rate_rad_s']:.3f} rad/s")
        lines.append(f"stop: {d['robot']['stop_reason']}")
        fault = d.get("fault")
        if fault is not None:
            if fault["detected"]:
                latency_ms = 1e3 * fault["detection_latency_s"]
                outcome = f"stopped at {fault['stop_time_s']:.4f} s, {latency_ms:.2f} ms after it began"
            elif fault["injected_at_s"] is None:
                outcome = "the swing ended before the fault began"
            else:
                outcome = "not detected (docs/robot.md, Faults, says which faults cannot be)"
            lines.append(f"fault {fault['spec']}: {outcome}")
        return "\n".join(lines)

    def plot(self, path: str | None = None) -> Figure:
        """Angles, rates (golfer vs robot, Figures 5-12..5-15), rate errors, motor torque and interaction."""
        from golfswing.robot.plots import plot_emulation

        return plot_emulation(self, path)


def peak_rates(arm_rate: np.ndarray, wrist_rate: np.ndarray) -> dict[str, float]:
    """Peaks of alpha', beta' and the club's absolute rate alpha' + beta' over a history (rad/s, NaN ignored)."""
    return {
        "arm_rate_rad_s": float(np.nanmax(arm_rate)),
        "club_rate_rad_s": float(np.nanmax(wrist_rate)),
        "club_absolute_rate_rad_s": float(np.nanmax(np.asarray(arm_rate) + np.asarray(wrist_rate))),
    }


@checked()
def resolve_golfer(golfer: VirtualGolfer | str | float, arm_inertia_kg_m2: float | None = None) -> VirtualGolfer:
    """A golfer from a VirtualGolfer, a name (H1, H2, H3) or an arm mass in kg (inertia in kg m^2)."""
    if isinstance(golfer, VirtualGolfer):
        if arm_inertia_kg_m2 is not None:
            return VirtualGolfer(golfer.name, golfer.arm_mass_kg, arm_inertia_kg_m2)
        return golfer
    if isinstance(golfer, str):
        key = golfer.upper()
        if key not in GOLFERS:
            raise ParameterError(f"golfer {golfer!r}: unknown (expected one of: {', '.join(GOLFERS)} or an arm mass)")
        return resolve_golfer(GOLFERS[key], arm_inertia_kg_m2)
    return VirtualGolfer.with_arm_mass(float(golfer), arm_inertia_kg_m2)


@checked(
    period_ms=Plausible(0.1, 1000.0, "ms"),
    period_s=Plausible(1e-4, 1.0, "s"),
    seed=Plausible(0, 2**32 - 1),
    max_time_s=Plausible(1e-3, 60.0, "s"),
    follow_through_s=Plausible(0.0, 10.0, "s"),
)
def emulate(
    golfer: VirtualGolfer | str | float = "H1",
    period_ms: float | None = None,
    *,
    period_s: float | None = None,
    ideal_sensors: bool = False,
    seed: int | None = None,
    head_drag: HeadDrag | None = None,
    arm_inertia_kg_m2: float | None = None,
    robot: RobotConfig | None = None,
    shoulder: TorqueProfile | str | float = CHAPTER5_SHOULDER_TORQUE,
    golfer_swing: SwingResult | None = None,
    max_time_s: float = 1.5,
    follow_through_s: float = 0.0,
    fault: Fault | None = None,
) -> Emulation:
    """Run the robot emulating ``golfer`` at one control period and compare (what ``golfswing robot`` runs).

    Parameters
    ----------
    golfer
        ``"H1"``, ``"H2"``, ``"H3"``, a :class:`VirtualGolfer` or an arm mass (kg).
    period_ms
        The control period in milliseconds (1, 4, 10, ...; a whole number of
        0.1 ms plant steps), as ``--period-ms``.  Default 1 ms.
    period_s
        The same period in seconds, as :meth:`ImpedanceConfig.for_sensors
        <golfswing.robot.controller.ImpedanceConfig.for_sensors>` takes it;
        give one of the two.
    ideal_sensors
        No sensor noise and no quantization.
    seed
        Seed of the sensor noise (default the robot configuration's, 0).
    head_drag
        Air drag on the robot's club head (the golfer simulation has none, as in the dissertation).
    arm_inertia_kg_m2
        The golfer's J1h (kg m^2), overriding m a1^2 / 3.
    robot
        The robot side (club, hardware, sensors); default the ``robot-club`` preset's robot.
    shoulder
        The golfer's shoulder torque of time: a profile, a spec string or a number (N m);
        default Figure 5-11's trapezoid.
    golfer_swing
        An already simulated golfer swing to reuse.
    max_time_s
        The longest robot run looked at (s).
    follow_through_s
        How long the loop runs on after the stop (s).
    fault
        A fault injected into the robot (:mod:`golfswing.robot.faults`); the
        run's ``to_dict()["fault"]`` says when the controller stopped and why.

    Returns
    -------
    Emulation
        ``tracking`` (rad, rad/s), ``golfer_peaks``/``robot_peaks`` (rad/s),
        ``robot.stop_reason``, ``robot.reached_impact``, ``to_pandas()``,
        ``plot(path)``, ``summary()``, ``to_dict()``.  A run that does not
        reach impact is returned (its ``stop_reason`` says why); the CLI
        exits 2 for it.

    Raises
    ------
    ParameterError
        For inputs of the wrong type or out of range.
    SwingError
        When the golfer's own swing cannot reach impact.

    Examples
    --------
    >>> from golfswing.robot import emulate
    >>> run = emulate("H3", period_ms=1.0)
    >>> run.tracking["alpha_rate_rad_s"]["max_over_golfer_peak"] < 0.05
    True
    """
    if period_ms is not None and period_s is not None:
        raise ParameterError("emulate: give period_ms or period_s, not both")
    if period_s is not None:
        period_ms = 1e3 * period_s
    config = RobotConfig() if robot is None else robot
    who = resolve_golfer(golfer, arm_inertia_kg_m2)
    shoulder = as_torque_profile(shoulder, "golfer shoulder torque")
    robot_parameters = config.robot_params()
    period_s = _period(1.0 if period_ms is None else period_ms, config.hardware.step_s)
    golfer_j = who.inertia(robot_parameters.arm.length_m)
    swing = simulate_golfer(who, robot_parameters, shoulder) if golfer_swing is None else golfer_swing

    hardware = config.hardware
    if head_drag is not None:
        hardware = dataclasses.replace(hardware, head_drag=head_drag)
    suite = config.sensors.ideal() if ideal_sensors else config.sensors
    rng_seed = config.seed if seed is None else seed
    model = FlexibleSwingModel(robot_parameters)
    plant = RobotPlant(model, hardware)
    simulated = SimulatedRobot(plant, SensorBank(suite, seed=rng_seed, wrist_zero_rad=plant.stopper_angle), period_s)
    io = simulated if fault is None else FaultyRobot(simulated, fault, period_s)
    viscosity = robot_parameters.wrist.viscosity_N_m_s_rad if config.wrist_viscosity_compensation else 0.0
    controller = ImpedanceController(
        ImpedanceConfig.for_sensors(
            golfer_j,
            period_s,
            suite,
            shoulder_torque=shoulder,
            arm_length_m=robot_parameters.arm.length_m,
            wrist_viscosity_Nms_rad=viscosity,
            torque_limit_Nm=hardware.driver.torque_limit_Nm,
            velocity_limit_rad_s=config.velocity_limit_rad_s,
            stopper_angle_rad=plant.stopper_angle,
            # the arm-balance check needs the period means a decimating receiver delivers
            robot_arm_inertia_kg_m2=plant.arm_inertia_kg_m2 if suite.force_averaging else None,
        )
    )
    loop = run_closed_loop(io, controller, max_time_s=max_time_s, follow_through_s=follow_through_s)
    run = RobotRun(
        samples=tuple(simulated.log),
        loop=loop,
        period_s=period_s,
        events=tuple(plant.events),
        impact_time_s=plant.impact_time,
        impact_state=plant.impact_state,
        release_time_s=plant.release_time,
        fault=fault,
        fault_injected_at_s=None if fault is None else io.injected_at_s,  # type: ignore[union-attr]
    )
    return Emulation(
        golfer=who,
        golfer_arm_inertia_kg_m2=golfer_j,
        robot_arm_inertia_kg_m2=robot_parameters.arm.inertia_about_shoulder_kg_m2,
        period_s=period_s,
        ideal_sensors=ideal_sensors,
        seed=rng_seed,
        head_drag=head_drag,
        golfer_swing=swing,
        robot=run,
    )


def _period(period_ms: float, step_s: float) -> float:
    if not (isinstance(period_ms, (int, float)) and math.isfinite(period_ms) and period_ms > 0):
        raise ParameterError(f"control period {period_ms!r} ms: must be a positive number")
    period_s = period_ms * 1e-3
    steps = round(period_s / step_s)
    if steps < 1 or abs(steps * step_s - period_s) > 1e-9:
        raise ParameterError(
            f"control period {period_ms!r} ms: must be a whole number of plant steps ({step_s * 1e3:g} ms)"
        )
    return steps * step_s
