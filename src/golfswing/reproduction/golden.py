"""Golden values: reference results of every model family and preset, pinned at the solver's accuracy.

The dissertation checks elsewhere in the suite compare with the dissertation at
its own precision (a few per cent, half a joule); they cannot see a change of
0.1 % in a preset.  The golden values can: a small set of swings, a Chapter 2
sweep, the scaling laws, the shaft modes and the robot's emulation are
computed through the public API and compared, number by number, with
``tests/data/golden.json`` at the accuracy the numerics achieve
(:data:`TOLERANCES`, measured by ``--measure``).

Commands (run from the repository root)::

    python -m golfswing.reproduction.golden --check [PATH]    # which numbers moved, and by how much
    python -m golfswing.reproduction.golden --write [PATH]    # regenerate the file (default tests/data/golden.json)
    python -m golfswing.reproduction.golden --write --only NAME_PREFIX [PATH]  # those cases only; others as recorded
    python -m golfswing.reproduction.golden --measure         # how far the numbers move with tightened tolerances

Regenerating is legitimate only for an intended change of physics or of a
preset, explained in the commit message (docs/testing.md).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import sys
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from golfswing.actuation.wrist import ActiveWrist, NaturalRelease, PassiveActiveWrist, PassiveWrist, WristTorque
from golfswing.analysis.energy import EnergySummary
from golfswing.analysis.sensitivity import table_2_4_variants
from golfswing.api import emulate, scale_golfers, shaft_modes, simulate, sweep
from golfswing.params.presets import load_preset, preset_names
from golfswing.robot import RobotConfig, simulate_golfer
from golfswing.robot.golfers import GOLFERS, robot_params
from golfswing.simulation.flight import FLIGHT_TOLERANCES
from golfswing.simulation.integrate import Tolerances
from golfswing.simulation.normalized import PRECISE
from golfswing.simulation.result import Impact, SwingResult

DEFAULT_PATH = Path("tests") / "data" / "golden.json"
FORMAT_VERSION = 1
KINDS = ("swing", "sweep", "scaling", "modes", "robot", "shot", "optimum", "capture", "study")

# -- the cases -------------------------------------------------------------------------------
RIGID = "lampsa-driver"
CHAPTER2_T_NM = 15.0  # the wrist torque of the dissertation's headline comparisons (Table 2-3)
PW_RELEASE_DEG = 172.0  # the last whole-degree release below the 15 N m limit (Chapter 2)
ONSET_DEG = 210.0  # the optimal activation angle "about 210 deg" (Chapter 2)
TERMINATION_DEG = 250.0
WRIST_RAMP_NM_S = 93.7  # Chapter 2's ramp pattern
RAMP_SHOULDER = "ramp:110:0.110"
RIGID_ACTIONS: dict[str, Any] = {
    "NW": NaturalRelease(),
    "PW": PassiveWrist(PW_RELEASE_DEG, CHAPTER2_T_NM),
    "AW": ActiveWrist(WristTorque(CHAPTER2_T_NM), ONSET_DEG),
    "PAW": PassiveActiveWrist(PW_RELEASE_DEG, WristTorque(CHAPTER2_T_NM), ONSET_DEG),
    "AW-ramped-wrist": ActiveWrist(WristTorque(CHAPTER2_T_NM, WRIST_RAMP_NM_S), ONSET_DEG),
    "AW-terminated": ActiveWrist(WristTorque(CHAPTER2_T_NM), ONSET_DEG, TERMINATION_DEG),
}
CRITERIA = ("maximum", "vertical")
SWEEP_ACTIONS = ("AW", "PAW")
GROUP_A = ("5,0.56,0.36,1.036", ("5,0.65,0.36,1.2025", "5,0.74,0.36,1.369"))  # A1 -> A2, A3 (k1 = 1.85)
GROUP_B = ("ch4-golfer", ("7,0.6,0.504,1.11",))  # B1 -> B3 (k2 = 0.072)
ROBOT_GOLFERS = ("H1", "H3")
ROBOT_PERIODS_MS = (1.0, 4.0)
ROBOT_SEED = 0
MODE_PRESETS = ("robot-club", "driver")
N_MODES = 3
GOLFER_PRESETS = ("golfer-h1", "golfer-h2", "golfer-h3")
# every preset with a [face] table, and robot-club for the default face
SHOT_PRESETS = ("lampsa-driver", "driver", "subject-a", "subject-b", "robot-club")
# a launch off the swing models' range: side spin, an aimed push, a quartering wind, thin warm humid air at altitude
FLIGHT_LAUNCH = {"ball_speed_m_s": 62.0, "launch_deg": 14.0, "spin_rpm": 3200.0}
FLIGHT_AIM = {"launch_direction_deg": 2.0, "spin_axis_deg": -6.0}
FLIGHT_AIR = {"temperature_c": 28.0, "relative_humidity": 0.6, "altitude_m": 1600.0, "wind_m_s": 4.0}
FLIGHT_WIND_FROM_DEG = 135.0
# a recording as tests/test_capture.py makes them: the driver on a 57 deg plane, 250 Hz, 1 mm noise, two gaps
CAPTURE_PLANE_DEG = 57.0
CAPTURE_SHOULDER = "ramp:110:0.110"
CAPTURE_RECORDING = {"rate_hz": 250.0, "noise_mm": 1.0, "seed": 3}
CAPTURE_GAPS = (("CLUB_HEAD", 0.6, 0.012), ("LWRB", 1.25, 0.016))
CAPTURE_BODY = {"body_mass_kg": 64.0, "height_m": 1.68, "sex": "female"}
DE_LEVA_BODIES = {"male": (82.0, 1.83), "female": (64.0, 1.68)}  # (kg, m)
STUDY_SAMPLES = {"shaft-fitting": 2, "wrist-strategy": 4}  # the first draws of each shipped study
_STUDY_SKIPPED = ("row", "golfer", "balance_residual_J")  # the row's numbering; an invariant checked elsewhere


DEFAULT_TOLERANCES = Tolerances()


@dataclass(frozen=True)
class Settings:
    """How the golden values are computed: the shipped defaults, or tightened for ``--measure``.

    ``robot_start_offset_deg`` moves the robot's start angle by a roundoff-sized
    amount: the robot's plant is a fixed-step loop with quantized sensors whose
    results do not depend on a tolerance, so its sensitivity is probed this way.
    """

    tolerances: Tolerances = DEFAULT_TOLERANCES  # simulate's default
    flight_tolerances: Tolerances = FLIGHT_TOLERANCES  # ball_flight's default
    mesh_tolerance: float = 1e-5  # optimize's default
    study_rtol: float = 1e-10  # a study spec's default
    scaling_tolerances: Tolerances = PRECISE  # scale_golfers' default
    sweep_rtol: float = 1e-10  # sweep's default
    robot_start_offset_deg: float = 0.0

    def tightened(self, factor: float = 100.0) -> Settings:
        """Every tolerance divided by ``factor`` (the reference for ``--measure``)."""
        return Settings(
            self.tolerances.tightened(factor),
            self.flight_tolerances.tightened(factor),
            self.mesh_tolerance / factor,
            self.study_rtol / factor,
            self.scaling_tolerances.tightened(min(factor, 10.0)),  # DOP853 stops gaining below ~1e-13
            self.sweep_rtol / factor,
            self.robot_start_offset_deg,
        )


@dataclass(frozen=True)
class Case:
    """One reference result: what it is and its numbers (units in the names)."""

    name: str
    kind: str  # one of KINDS
    family: str  # the parameter set's model family (rigid, flexible, normalized)
    preset: str | None  # None for a golfer given inline (M1,A1,M2,A2)
    setup: str  # a readable account of the inputs
    values: dict[str, float]

    def to_dict(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "family": self.family,
            "preset": self.preset,
            "setup": self.setup,
            "values": self.values,
        }


_ENERGY_FIELDS = tuple(f.name for f in dataclasses.fields(EnergySummary))


def impact_and_energy_values(impact: Impact, energy: EnergySummary) -> dict[str, float]:
    """The impact's position, speed, time, angles and rates and every work and energy term."""
    values = {
        "head_speed_m_s": impact.head_speed_m_s,
        "ball_position_m": impact.ball_position_m,
        "head_height_m": impact.head_height_m,
        "impact_time_s": impact.time_s,
        "impact_arm_angle_deg": impact.arm_angle_deg,
        "impact_wrist_angle_deg": impact.wrist_angle_deg,
        "impact_arm_rate_rad_s": impact.arm_rate_rad_s,
        "impact_wrist_rate_rad_s": impact.wrist_rate_rad_s,
    }
    values.update({key: getattr(energy, key) for key in _ENERGY_FIELDS})
    values["total_work_J"] = energy.total_work_J
    values["efficiency"] = energy.efficiency
    return values


def swing_values(result: SwingResult) -> dict[str, float]:
    """Impact, events, every work and energy term and the model's own numbers of one swing.

    Not golden: the energy balance residual and the criterion residual, which
    are zero up to integration error and are checked as invariants elsewhere.
    """
    values = impact_and_energy_values(result.impact, result.energy)
    for event in result.events:
        if event.name in ("impact", "breakpoint") or f"{event.name}_time_s" in values:
            continue  # impact is above; breakpoints are the shoulder profile's own input times
        values[f"{event.name}_time_s"] = event.time_s
        values[f"{event.name}_arm_angle_deg"] = event.arm_angle_deg
    extras = result.to_dict()
    if "shaft" in extras:
        shaft = extras["shaft"]
        values["tip_deflection_m"] = shaft["tip_deflection_m"]
        values["tip_foreshortening_m"] = shaft["tip_foreshortening_m"]
        for i, amplitude in enumerate(shaft["mode_amplitudes_m"], start=1):
            values[f"mode_{i}_amplitude_m"] = amplitude
    for key, value in extras.get("bodies", {}).items():
        if key != "arm_kinetic_J":  # the arm's is arm_kinetic_J above
            values[f"body_{key}"] = value
    if "normalized" in extras:
        block = extras["normalized"]
        for key in ("impact_p", "head_speed_scaled", "ball_position_scaled", "club_position_deg"):
            values[f"normalized_{key}"] = block[key]
    return {key: float(value) for key, value in values.items()}


def _swing_case(name: str, preset: str, setup: str, result: SwingResult) -> Case:
    return Case(name, "swing", load_preset(preset).model, preset, setup, swing_values(result))


def rigid_cases(settings: Settings) -> Iterator[Case]:
    """lampsa-driver: NW, PW, AW, PAW, a ramped wrist torque and a terminated AW under both criteria,
    a ramp shoulder torque, and the Table 2-4 variants (eqs 2-20, 2-21) of the NW swing."""
    tol = settings.tolerances
    for action, wrist in RIGID_ACTIONS.items():
        for criterion in CRITERIA:
            result = simulate(preset=RIGID, wrist=wrist, criterion=criterion, tolerances=tol)
            yield _swing_case(f"rigid/{action}/{criterion}", RIGID, f"{wrist.describe()}, {criterion}", result)
    result = simulate(preset=RIGID, shoulder=RAMP_SHOULDER, tolerances=tol)
    yield _swing_case("rigid/NW-ramp-shoulder/maximum", RIGID, f"NW, shoulder {RAMP_SHOULDER}, maximum", result)
    base = load_preset(RIGID)
    for label, params in table_2_4_variants(base).items():  # type: ignore[arg-type]
        result = simulate(params, tolerances=tol)
        key = label.replace(" ", "")
        yield _swing_case(f"rigid/sensitivity/{key}", RIGID, f"NW, maximum, Table 2-4 variant {label}", result)


def sweep_cases(settings: Settings) -> Iterator[Case]:
    """The Chapter 2 grid optimum of AW and PAW at T = 15 N m under both criteria."""
    result = sweep(preset=RIGID, actions=SWEEP_ACTIONS, torques=[CHAPTER2_T_NM], rtol=settings.sweep_rtol)
    counts = result.grid.groupby("action", observed=True).size()
    for action in SWEEP_ACTIONS:
        for criterion in CRITERIA:
            row = result.optimum(action, criterion, CHAPTER2_T_NM)
            values = {"natural_release_deg": result.natural_release_deg, "grid_rows": float(counts[action])}
            for key, value in row.items():
                if key in _SWEEP_SKIPPED or not isinstance(value, (int, float)) or math.isnan(value):
                    continue
                values[str(key)] = float(value)
            yield Case(
                f"sweep/{action}/T15/{criterion}",
                "sweep",
                "rigid",
                RIGID,
                f"sweep(actions=[{action}], torques=[15]), optimum by the {criterion} criterion",
                values,
            )


_SWEEP_SKIPPED = {"wrist_torque_Nm", "gain_over_NW", "energy_balance_residual_J"}


def normalized_cases(settings: Settings) -> Iterator[Case]:
    """ch4-golfer under both criteria; the group A and group B predictions of the scaling laws."""
    for criterion in CRITERIA:
        result = simulate(preset="ch4-golfer", criterion=criterion, tolerances=settings.tolerances)
        yield _swing_case(f"normalized/ch4-golfer/{criterion}", "ch4-golfer", f"NW, {criterion}", result)
    for group, (source, targets) in (("A", GROUP_A), ("B", GROUP_B)):
        report = scale_golfers(source, list(targets), tolerances=settings.scaling_tolerances)
        preset = None if source[0].isdigit() else source  # an inline golfer M1,A1,M2,A2 has no preset
        yield Case(
            f"scaling/group-{group}/source",
            "scaling",
            "normalized",
            preset,
            f"scale_golfers({source!r}): the solved source",
            swing_values(report.source),
        )
        for target, prediction in zip(targets, report.predictions):
            values = impact_and_energy_values(prediction.impact, prediction.energy)
            values["club_position_deg"] = prediction.club_position_deg
            if prediction.release is not None:
                values["release_time_s"] = prediction.release.time_s
                values["release_arm_angle_deg"] = prediction.release.arm_angle_deg
            yield Case(
                f"scaling/group-{group}/{target}",
                "scaling",
                "normalized",
                preset,
                f"predict_swing from {source} to {target}",
                values,
            )


def flexible_cases(settings: Settings) -> Iterator[Case]:
    """driver NW and the three Chapter 3 actions; robot-club and H1..H3 to the stance centre; subjects A, B."""
    from golfswing.reproduction.ch3 import ACTIONS, wrist_action

    tol = settings.tolerances
    result = simulate(preset="driver", tolerances=tol)
    yield _swing_case("flexible/driver/NW", "driver", "NW, maximum", result)
    for action in ACTIONS:
        wrist = wrist_action(action)
        result = simulate(preset="driver", wrist=wrist, tolerances=tol)
        yield _swing_case(f"flexible/driver/ch3-{action}", "driver", f"{wrist.describe()}, maximum", result)
    for preset in ("robot-club", *GOLFER_PRESETS):
        result = simulate(preset=preset, criterion="stance-center", tolerances=tol)
        yield _swing_case(f"flexible/{preset}/NW", preset, "NW, stance-center", result)
    yield from subject_cases(settings)


def subject_cases(settings: Settings) -> Iterator[Case]:
    """Chapter 3's identified subjects A and B: their own negative action, neutral and positive."""
    from golfswing.reproduction.ch3 import ACTIONS
    from golfswing.reproduction.subjects import SUBJECTS, shipped_subject

    for name, design in SUBJECTS.items():
        params, torques = shipped_subject(name)
        for action in ACTIONS:
            wrist = torques.action(action)
            result = simulate(params, wrist=wrist, tolerances=settings.tolerances)
            name_ = f"flexible/{design.preset}/ch3-{action}"
            yield _swing_case(name_, design.preset, f"{wrist.describe()}, maximum", result)


def mode_cases(settings: Settings) -> Iterator[Case]:
    """The first three bending modes of the robot's club and the driver (eqs 3-23..3-30)."""
    del settings  # the modes are roots found to 1e-14 (brentq), with no tolerance to tighten
    for preset in MODE_PRESETS:
        modes = shaft_modes(preset=preset, n_modes=N_MODES)
        values = {}
        for entry in modes.to_dict():
            i = entry.pop("mode")
            values.update({f"mode_{i}_{key}": float(value) for key, value in entry.items()})
        yield Case(f"modes/{preset}", "modes", "flexible", preset, f"shaft_modes(n_modes={N_MODES})", values)


def robot_cases(settings: Settings) -> Iterator[Case]:
    """The robot emulating H1 and H3 at 1 and 4 ms with modelled sensors, seed 0."""
    params = robot_params()
    if settings.robot_start_offset_deg:
        start = params.setup.arm_angle_deg + settings.robot_start_offset_deg
        params = params.with_changes(setup={"arm_angle_deg": start})
    config = RobotConfig(params=params)
    for golfer in ROBOT_GOLFERS:
        swing = simulate_golfer(GOLFERS[golfer], tolerances=settings.tolerances)
        for period in ROBOT_PERIODS_MS:
            run = emulate(golfer, period, seed=ROBOT_SEED, robot=config, golfer_swing=swing)
            d = run.to_dict()
            values = {}
            for signal, stats in d["tracking"].items():
                values[f"tracking_{signal}_rms"] = stats["rms"]
                values[f"tracking_{signal}_max"] = stats["max"]
            for who in ("golfer", "robot"):
                for key, value in d[f"{who}_peaks"].items():
                    values[f"{who}_peak_{key}"] = value
                for key, value in d["impact"][who].items():
                    values[f"{who}_impact_{key}"] = value
            values["peak_motor_torque_Nm"] = d["robot"]["peak_motor_torque_Nm"]
            values = {key: float(value) for key, value in values.items()}
            yield Case(
                f"robot/{golfer}/{period:g}ms",
                "robot",
                "flexible",
                "robot-club",
                f"emulate({golfer!r}, period_ms={period:g}, seed={ROBOT_SEED})",
                values,
            )


def _numbers(block: dict[str, Any], prefix: str = "") -> dict[str, float]:
    """The numeric entries of a ``to_dict`` block, nested blocks flattened with their key as prefix (no flags)."""
    values: dict[str, float] = {}
    for key, value in block.items():
        if isinstance(value, dict):
            values.update(_numbers(value, f"{prefix}{key}_"))
        elif isinstance(value, (int, float)) and not isinstance(value, bool):
            values[f"{prefix}{key}"] = float(value)
    return values


def _flight_values(flight: Any) -> dict[str, float]:
    block = flight.to_dict()
    del block["launch"]  # the launch is the input (or the strike's, already counted)
    return _numbers(block)


def shot_cases(settings: Settings) -> Iterator[Case]:
    """The NW swing's shot of a rigid, a flexible and the robot's club (face at impact, launch, flight, bounce
    and roll), and one flight with side spin, wind and thin air at altitude."""
    from golfswing.analysis.impact import swing_face
    from golfswing.params.shot import Air, Ball, Ground
    from golfswing.simulation.flight import simulate_flight
    from golfswing.simulation.shot import simulate_shot

    for preset in SHOT_PRESETS:
        swing = simulate(preset=preset, tolerances=settings.tolerances)
        result = simulate_shot(swing, swing_face(swing), Ball(), Air(), Ground(), settings.flight_tolerances)
        values = {**_numbers(result.strike.to_dict()), **_numbers(result.geometry.to_dict(), "impact_")}
        values.update(_flight_values(result.flight))
        family = load_preset(preset).model
        yield Case(f"shot/{preset}/NW", "shot", family, preset, "shot(preset), the face of the preset", values)
    from golfswing.params.shot import Launch

    air = Air(**FLIGHT_AIR, wind_direction_deg=FLIGHT_WIND_FROM_DEG)
    flight = simulate_flight(Launch(**FLIGHT_LAUNCH, **FLIGHT_AIM), Ball(), air, Ground(), settings.flight_tolerances)
    setup = f"ball_flight({FLIGHT_LAUNCH}, {FLIGHT_AIM}, air {FLIGHT_AIR}, wind from {FLIGHT_WIND_FROM_DEG:g} deg)"
    yield Case("shot/flight/side-spin-wind-altitude", "shot", "ball", None, setup, _flight_values(flight))


def optimum_cases(settings: Settings) -> Iterator[Case]:
    """The optimal wrist torque of lampsa-driver at T = 15 N m under both criteria (no grid baseline): the
    optimum, where its phases switch, and its re-simulation."""
    from golfswing.api import optimize

    for criterion in CRITERIA:
        result = optimize(
            preset=RIGID,
            wrist_torque_max_Nm=CHAPTER2_T_NM,
            criterion=criterion,
            baseline=False,
            mesh_tolerance=settings.mesh_tolerance,
        )
        d = result.to_dict()
        values = _numbers(d["optimum"], "optimum_")
        for k, phase in enumerate(d["phases"]):
            values[f"phase_{k}_end_arm_angle_deg"] = float(phase["end_arm_angle_deg"])
            values[f"phase_{k}_wrist_torque_Nm"] = float(phase["wrist_torque_Nm"])
        values["resimulated_head_speed_m_s"] = float(d["verification"]["resimulated_head_speed_m_s"])
        setup = f"optimize(wrist_torque_max_Nm=15, criterion={criterion!r}, baseline=False)"
        yield Case(f"optimum/{RIGID}/T15/{criterion}", "optimum", "rigid", RIGID, setup, values)


def capture_cases(settings: Settings) -> Iterator[Case]:
    """A synthetic Plug-in Gait recording (TRC) of a lampsa-driver swing through the motion-capture pipeline:
    filter cut-offs, plane, top, impact, inverse-dynamics torques and the replay."""
    import tempfile

    from golfswing.analysis.capture import analyse_capture, write_trc
    from golfswing.analysis.capture.inverse import de_leva_arms
    from golfswing.analysis.capture.synthetic import synthetic_recording

    params = load_preset(RIGID).with_changes(setup={"plane_inclination_deg": CAPTURE_PLANE_DEG})
    swing = simulate(params, shoulder=CAPTURE_SHOULDER, tolerances=settings.tolerances)
    data, _ = synthetic_recording(swing, gaps=CAPTURE_GAPS, **CAPTURE_RECORDING)  # type: ignore[arg-type]
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "swing.trc"
        write_trc(path, data)
        values = _numbers(analyse_capture(path, params=params).to_dict())
        # the arm scaled from body size by de Leva's female table (no replay: the torques are the point)
        scaled = analyse_capture(path, params=params, replay=False, **CAPTURE_BODY)  # type: ignore[arg-type]
        scaled_values = _numbers(scaled.to_dict())
    for sex, (mass_kg, height_m) in DE_LEVA_BODIES.items():  # both of de Leva's tables, on their own
        scaled_values.update(_numbers(de_leva_arms(mass_kg, height_m, sex), f"de_leva_{sex}_arm_"))  # type: ignore[arg-type]
    setup = f"synthetic_recording({CAPTURE_RECORDING}, gaps), TRC, analyse_capture; shoulder {CAPTURE_SHOULDER}"
    yield Case(f"capture/{RIGID}/plug-in-gait-trc", "capture", "rigid", RIGID, setup, values)
    setup = f"{setup}; arm from {CAPTURE_BODY}, no replay"
    yield Case(f"capture/{RIGID}/plug-in-gait-trc-de-leva", "capture", "rigid", RIGID, setup, scaled_values)


def study_cases(settings: Settings) -> Iterator[Case]:
    """The first rows of each shipped study (one local worker): every golfer's drawn factors and outputs."""
    import tempfile

    from golfswing.analysis.study import run_study
    from golfswing.analysis.study.spec import load_spec

    for name, rows in STUDY_SAMPLES.items():
        spec = dataclasses.replace(load_spec(name), rtol=settings.study_rtol)
        with tempfile.TemporaryDirectory() as folder:
            table = run_study(spec, Path(folder) / "out", workers=1, sample=rows).to_pandas()
        values: dict[str, float] = {}
        for index, row in table.iterrows():
            for column, value in row.items():
                if column in _STUDY_SKIPPED or not isinstance(value, (int, float)) or math.isnan(value):
                    continue
                values[f"row_{index}_{column}"] = float(value)
        setup = f"run_study({name!r}, sample={rows}, workers=1)"
        yield Case(f"study/{name}", "study", spec.model, spec.base, setup, values)


def _study_quantity_type(quantity: str) -> str:
    """A study column's type: its drawn factors exact, its outputs typed as a swing's or a shot's."""
    column = quantity.split("_", 2)[2]  # row_<i>_<column>
    if "." in column:
        return "draw"
    if "gain_over_NW" in column:
        return "ratio"
    if column == "tip_deflection_m" or column.endswith("_J"):
        return "study_energy"
    shot_type = _shot_quantity_type(column)
    if column in ("release_deg", "onset_deg", "termination_deg"):
        return "count"  # whole degrees of the Chapter 2 grid
    if shot_type == "distance" and column != "ball_position_m":
        return shot_type
    return quantity_type("swing", column)


_DEDICATED_FAMILIES = ("rigid", "normalized", "flexible")  # the groups above cover their presets


def family_cases(settings: Settings) -> Iterator[Case]:
    """Every other family's presets (added without a case group of their own): NW under both criteria."""
    for preset in preset_names():
        family = load_preset(preset).model
        if family in _DEDICATED_FAMILIES:
            continue
        for criterion in CRITERIA:
            result = simulate(preset=preset, criterion=criterion, tolerances=settings.tolerances)
            yield _swing_case(f"{family}/{preset}/NW/{criterion}", preset, f"NW, {criterion}", result)


GROUPS: tuple[Callable[[Settings], Iterator[Case]], ...] = (
    rigid_cases,
    sweep_cases,
    normalized_cases,
    flexible_cases,
    mode_cases,
    robot_cases,
    family_cases,
    shot_cases,
    optimum_cases,
    capture_cases,
    study_cases,
)


def compute(
    settings: Settings = Settings(), groups: tuple[Callable[[Settings], Iterator[Case]], ...] = GROUPS
) -> dict[str, Case]:
    """Every golden case of ``groups`` (default all), by name."""
    cases: dict[str, Case] = {}
    for group in groups:
        for case in group(settings):
            if case.name in cases:
                raise ValueError(f"golden case {case.name!r} defined twice")
            cases[case.name] = case
    return cases


# -- tolerances ------------------------------------------------------------------------------
@dataclass(frozen=True)
class Tolerance:
    """A number passes when |now - golden| <= rtol |golden| + atol (atol in the quantity's unit)."""

    rtol: float
    atol: float
    what: str

    def allows(self, golden: float, now: float) -> bool:
        return abs(now - golden) <= self.rtol * abs(golden) + self.atol

    def usage(self, golden: float, now: float) -> float:
        """|now - golden| as a fraction of what is allowed (> 1 fails)."""
        allowed = self.rtol * abs(golden) + self.atol
        difference = abs(now - golden)
        return difference / allowed if allowed > 0 else (0.0 if difference == 0 else math.inf)


#: Per quantity type, a few times what the numerics achieve.  Measured by ``--measure``: every
#: golden value recomputed with tolerances 100 times tighter (simulate 1e-12, sweep 1e-12,
#: scale_golfers 1e-13) and the robot started 1e-11 deg off; the worst moves are in the comments.
#: An absolute floor (atol) is set only where values sit at or near zero, stated in ``what``.
TOLERANCES: dict[str, Tolerance] = {
    # head speed 4.6e-9 m/s of 47 m/s (1e-10); rates 4.3e-10 relative (H1's wrist rate at impact)
    "rate": Tolerance(1e-8, 0.0, "speeds and angular rates (m/s, rad/s)"),
    # ball position 1.5e-9 relative (sweep AW, vertical); at the stance centre it is 0 up to 1.6e-15 m
    "position": Tolerance(1e-8, 1e-12, "ball position, head height (m); floor 1e-12 m: 0 at the stance centre"),
    # tip deflection 6.3e-9 relative; mode 2 at impact is ~1e-6 m and moves 1.2e-12 m
    "deflection": Tolerance(3e-8, 1e-11, "tip deflection, modal amplitudes (m); floor 1e-11 m: modes near 0"),
    # impact times 3.4e-11 relative; the robot's are exact
    "time": Tolerance(1e-8, 0.0, "impact times (s)"),
    # the flexible driver's natural release: 3.1e-9 relative (release is a root of the holding torque)
    "event_time": Tolerance(2e-8, 0.0, "release and wrist-torque switch times (s)"),
    # impact wrist angle 2.3e-8 deg (sweep AW); club position 0 at the vertical criterion
    "angle": Tolerance(0.0, 1e-7, "impact angles (deg), absolute"),
    # the flexible driver's natural release angle 3.7e-7 deg (converges 10x per decade of rtol)
    "event_angle": Tolerance(0.0, 2e-6, "release and switch angles (deg), absolute"),
    # kinetic energies 1.9e-10 relative; strain energy at impact ~3e-4 J moves 3.8e-12 J;
    # wrist work of NW and gravity work without gravity are exactly 0
    "energy": Tolerance(1e-8, 1e-10, "works, kinetic, strain and dissipated energy (J); floor 1e-10 J"),
    "ratio": Tolerance(1e-8, 1e-12, "efficiency and scaled quantities (dimensionless); 2e-10 relative"),
    "torque": Tolerance(1e-8, 0.0, "holding and motor torques (N m); 7e-11 relative"),
    # the robot side moves < 1e-10 relative; the golfer reference carries 4e-9 rad/s of integration error
    "tracking": Tolerance(5e-8, 0.0, "robot tracking errors, rms and max (rad, rad/s); 1.4e-8 relative"),
    # roots of eq 3-29 found to 1e-14 (brentq); nothing to tighten, exact on recomputation
    "mode": Tolerance(1e-11, 0.0, "shaft mode frequencies, eigenvalues, tip values and slopes"),
    "count": Tolerance(0.0, 0.0, "number of swings in a grid, of bounces; exact"),
    "spin": Tolerance(1e-8, 0.0, "ball spin at launch (rpm)"),
    "distance": Tolerance(1e-8, 1e-9, "carry, total, apex, lateral and roll of a ball's flight (m); floor 1e-9 m"),
    "air": Tolerance(1e-12, 0.0, "the air's density, viscosity, pressure and temperature (closed forms)"),
    "optimum": Tolerance(1e-7, 1e-7, "the optimizer's answers (its mesh settled to 1e-5; floor 1e-7 in their units)"),
    "draw": Tolerance(1e-12, 0.0, "a study's drawn factors (seeded draws, exact but for roundoff)"),
    # the compiled flexible kernel's dissipated energy and tip deflection: 9e-8 relative (shaft-fitting rows)
    "study_energy": Tolerance(5e-7, 1e-10, "a study's works, energies (J) and tip deflections (m); floor 1e-10"),
    # differentiated marker positions amplify the swing's integration error: 4.9e-7 relative (peak wrist power)
    "capture": Tolerance(3e-6, 1e-6, "the motion-capture pipeline's results; floor 1e-6 in their units"),
}

_EVENT_PREFIXES = ("natural_release", "release", "wrist_torque_on", "wrist_torque_off", "stopper")
_RATIOS = ("efficiency", "normalized_head_speed_scaled", "normalized_impact_p", "normalized_ball_position_scaled")


def quantity_type(kind: str, quantity: str) -> str:
    """The :data:`TOLERANCES` key of ``quantity`` in a case of ``kind``; KeyError if it has none."""
    if kind == "modes":
        return "mode"
    if kind in ("optimum", "capture"):
        return kind
    if kind == "study":
        return _study_quantity_type(quantity)
    if quantity in ("grid_rows", "bounces"):
        return "count"
    if kind == "shot":
        shot_type = _shot_quantity_type(quantity)
        if shot_type is not None:
            return shot_type
    if quantity.startswith("tracking_"):
        return "tracking"
    event = quantity.startswith(_EVENT_PREFIXES)
    if quantity.endswith("_deg"):
        return "event_angle" if event else "angle"
    if quantity.endswith("_time_s"):
        return "event_time" if event else "time"
    if quantity.endswith(("_m_s", "_rad_s")):
        return "rate"
    if quantity in ("tip_deflection_m", "tip_foreshortening_m") or (
        quantity.startswith("mode_") and quantity.endswith("_amplitude_m")
    ):
        return "deflection"
    if quantity in ("ball_position_m", "head_height_m"):
        return "position"
    if quantity.endswith("_J"):
        return "energy"
    if quantity.endswith("_Nm"):
        return "torque"
    if quantity in _RATIOS:
        return "ratio"
    raise KeyError(f"golden quantity {quantity!r} ({kind}) has no tolerance type: add it to quantity_type")


def _shot_quantity_type(quantity: str) -> str | None:
    """The types only a shot has (its angles, times and speeds are typed as a swing's)."""
    if quantity.startswith("air_"):
        return "air"
    if quantity in ("smash_factor", "restitution"):
        return "ratio"
    if quantity.endswith("_rpm"):
        return "spin"
    if quantity.endswith("_m"):
        return "distance"
    return None


def tolerance_of(kind: str, quantity: str) -> Tolerance:
    return TOLERANCES[quantity_type(kind, quantity)]


# -- comparison ------------------------------------------------------------------------------
WHOLE_CASE = "(whole case)"


@dataclass(frozen=True)
class Moved:
    """A golden number that is no longer what it was (or is missing, or new)."""

    case: str
    quantity: str
    golden: float | None
    now: float | None
    tolerance: Tolerance | None

    @property
    def relative_change(self) -> float:
        if self.golden is None or self.now is None:
            return math.nan
        if self.golden == 0:
            return math.inf if self.now != 0 else 0.0
        return (self.now - self.golden) / abs(self.golden)

    def describe(self) -> str:
        if self.quantity == WHOLE_CASE:
            state = "new, not in the golden file" if self.golden is None else "no longer computed"
            return f"{self.case}: the whole case is {state}"
        if self.golden is None:
            return f"{self.case}: {self.quantity}: new (now {self.now!r}); not in the golden file"
        if self.now is None:
            return f"{self.case}: {self.quantity}: missing now (golden {self.golden!r})"
        assert self.tolerance is not None
        t = self.tolerance
        return (
            f"{self.case}: {self.quantity}: golden {self.golden!r}, now {self.now!r}, "
            f"relative change {self.relative_change:+.3e} (abs {self.now - self.golden:+.3e}; "
            f"allowed rtol {t.rtol:g} + atol {t.atol:g})"
        )


def compare(golden: dict[str, Any], cases: dict[str, Case]) -> list[Moved]:
    """Every number of ``cases`` outside its tolerance of the ``golden`` file's, plus missing and new ones."""
    moved: list[Moved] = []
    recorded = golden["cases"]
    for name in sorted(set(recorded) | set(cases)):
        if name not in cases:
            moved.append(Moved(name, WHOLE_CASE, math.nan, None, None))
            continue
        if name not in recorded:
            moved.append(Moved(name, WHOLE_CASE, None, math.nan, None))
            continue
        kind = cases[name].kind
        old, new = recorded[name]["values"], cases[name].values
        for quantity in sorted(set(old) | set(new)):
            if quantity not in new or quantity not in old:
                moved.append(Moved(name, quantity, old.get(quantity), new.get(quantity), None))
                continue
            tolerance = tolerance_of(kind, quantity)
            if not tolerance.allows(old[quantity], new[quantity]):
                moved.append(Moved(name, quantity, old[quantity], new[quantity], tolerance))
    return moved


def report_moved(moved: list[Moved]) -> str:
    """One line per moved number."""
    head = f"{len(moved)} golden value(s) moved:"
    return "\n".join([head, *("  " + m.describe() for m in moved)])


# -- the file --------------------------------------------------------------------------------
def to_json(cases: dict[str, Case]) -> str:
    """The golden file's text: sorted keys, every float in full (repr), no NaN."""
    document = {
        "about": "golden values of golfswing (issue 16); regenerate only for an intended change of physics "
        "or presets, explained in the commit message (docs/testing.md)",
        "command": "python -m golfswing.reproduction.golden --write",
        "format_version": FORMAT_VERSION,
        "cases": {name: case.to_dict() for name, case in cases.items()},
    }
    return json.dumps(document, sort_keys=True, indent=1, allow_nan=False) + "\n"


def load(path: str | Path = DEFAULT_PATH) -> dict[str, Any]:
    """The golden file as written by :func:`to_json`."""
    from golfswing.errors import GolfswingError

    path = Path(path)
    try:
        document = json.loads(path.read_text())
    except FileNotFoundError:
        raise GolfswingError(
            f"golden file {path}: not found (write it with python -m golfswing.reproduction.golden --write)"
        ) from None
    except json.JSONDecodeError as exc:
        raise GolfswingError(f"golden file {path}: not JSON ({exc})") from None
    if document.get("format_version") != FORMAT_VERSION:
        raise GolfswingError(
            f"golden file {path}: format_version {document.get('format_version')!r}, expected {FORMAT_VERSION}"
        )
    return document


def write(path: str | Path = DEFAULT_PATH, cases: dict[str, Case] | None = None) -> Path:
    """Compute the golden values (unless given) and write them to ``path`` atomically."""
    from golfswing.io import atomic_write_text

    return atomic_write_text(path, to_json(compute() if cases is None else cases))


def merge(recorded: dict[str, Any], cases: dict[str, Case], prefixes: tuple[str, ...]) -> dict[str, Case]:
    """The ``recorded`` file's cases with those whose names start with one of ``prefixes`` taken from ``cases``.

    Every other case keeps its recorded numbers bit for bit (a regeneration for a change that should move
    only some cases must not rewrite the rest with the last digits of today's numerics).
    """
    from golfswing.errors import ParameterError

    def chosen(name: str) -> bool:
        return name.startswith(prefixes)

    unmatched = [p for p in prefixes if not any(name.startswith(p) for name in cases)]
    if unmatched:
        raise ParameterError(f"prefix {unmatched[0]!r}: no golden case starts with it")
    kept = {name: Case(name, **entry) for name, entry in recorded["cases"].items() if not chosen(name)}
    return {**kept, **{name: case for name, case in cases.items() if chosen(name)}}


def measure(factor: float = 100.0, robot_offset_deg: float = 1e-11) -> str:
    """How far every number moves with tolerances ``factor`` times tighter (and the robot's start
    ``robot_offset_deg`` off), per quantity type, against its tolerance."""
    default = compute()
    tight = compute(Settings().tightened(factor))
    nudged = compute(Settings(robot_start_offset_deg=robot_offset_deg), groups=(robot_cases,))
    worst: dict[str, tuple[float, float, float, str]] = {}
    count: dict[str, int] = {}
    for name, case in default.items():
        for quantity, value in case.values.items():
            qtype = quantity_type(case.kind, quantity)
            tolerance = TOLERANCES[qtype]
            count[qtype] = count.get(qtype, 0) + 1
            for other in (tight, nudged):
                if name not in other:
                    continue  # the nudge probes the robot's cases only
                ref = other[name].values[quantity]
                usage = tolerance.usage(ref, value)
                relative = abs(value - ref) / abs(ref) if ref else (0.0 if value == ref else math.inf)
                entry = (usage, relative, abs(value - ref), f"{name} {quantity}")
                if qtype not in worst or entry[0] > worst[qtype][0]:
                    worst[qtype] = entry
    lines = [
        f"default against {factor:g}x tighter tolerances and a robot start {robot_offset_deg:g} deg off",
        f"{'type':<12} {'n':>4} {'rtol':>7} {'atol':>7} {'worst rel':>10} {'worst abs':>10} {'used':>6}  where",
    ]
    for qtype, tolerance in TOLERANCES.items():
        if qtype not in worst:
            continue
        usage, relative, absolute, where = worst[qtype]
        lines.append(
            f"{qtype:<12} {count[qtype]:>4} {tolerance.rtol:>7.0e} {tolerance.atol:>7.0e} "
            f"{relative:>10.2e} {absolute:>10.2e} {usage:>6.1%}  {where}"
        )
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    """``python -m golfswing.reproduction.golden --write|--check|--measure [PATH]``."""
    from golfswing.errors import GolfswingError

    parser = argparse.ArgumentParser(
        prog="python -m golfswing.reproduction.golden",
        description="Golden values of golfswing: write them, check them, or measure their accuracy.",
    )
    mode = parser.add_mutually_exclusive_group(required=True)
    mode.add_argument("--write", action="store_true", help="recompute and write the golden file")
    mode.add_argument("--check", action="store_true", help="recompute and list every number that moved (exit 1)")
    mode.add_argument("--measure", action="store_true", help="how far the numbers move with tighter tolerances")
    parser.add_argument(
        "--only",
        action="append",
        metavar="NAME_PREFIX",
        help="with --write: rewrite only the cases whose names start with this (repeatable); the rest as recorded",
    )
    parser.add_argument("path", nargs="?", default=str(DEFAULT_PATH), help=f"golden file (default {DEFAULT_PATH})")
    args = parser.parse_args(argv)
    if args.only and not args.write:
        parser.error("--only goes with --write")
    try:
        start = time.perf_counter()
        if args.measure:
            print(measure())
            return 0
        if args.write:
            cases = compute()
            if args.only:
                cases = merge(load(args.path), cases, tuple(args.only))
            path = write(args.path, cases)
            n = sum(len(c.values) for c in cases.values())
            print(f"wrote {n} golden values of {len(cases)} cases to {path} ({time.perf_counter() - start:.1f} s)")
            return 0
        golden = load(args.path)
        cases = compute()
        moved = compare(golden, cases)
        if moved:
            print(report_moved(moved))
            return 1
        n = sum(len(c.values) for c in cases.values())
        print(f"all {n} golden values of {len(cases)} cases within tolerance ({time.perf_counter() - start:.1f} s)")
        return 0
    except GolfswingError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
