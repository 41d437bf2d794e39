"""Evaluating one chunk of a study: rows in, one result row per swing out.

:func:`evaluate_chunk` is a pure function of the spec and the chunk (it
builds its rows from :class:`~golfswing.analysis.study.design.Design`), so
any process on any machine computes the same table for the same chunk.  A row
whose parameters are invalid or whose swing fails comes back with its factor
values, NaN outputs and the error text in ``error``: a failing parameter set
never stops the study.

One swing is evaluated by a *backend*: the first registered
:class:`SwingBackend` (highest priority) that supports the row's model, wrist
action, criterion and outputs.  Three are built in: ``chapter2-kernel`` (the
compiled rigid integrator of the Chapter 2 sweeps, NW swings of the rigid
model), ``flexible-kernel`` (:mod:`golfswing.simulation.fast_flexible`, the
compiled flexible model: NW, PW, AW and PAW swings of 1..3 shaft modes) and
``reference`` (:func:`golfswing.simulate`, every model).  Another engine
registers itself with :func:`register_backend`, as the flexible kernel does::

    register_backend(SwingBackend("flexible-kernel", supports=..., evaluate=..., priority=20))

and every study picks it up where it applies; ``backend = "NAME"`` in the spec
forces one.  The ``backend`` column says which one computed each row.

With ``[wrist] action = "sweep"`` each row's wrist action is chosen first:
the best of ``actions`` (PW, AW, PAW) by the Chapter 2 grid search at torque T
on the row's rigid parameters (for a flexible club, on its rigid equivalent,
:meth:`golfswing.params.flexible.FlexibleParams.rigid_equivalent`), then re-simulated on
the study's model.  ``optimal`` is the optimal-control wrist torque within
|G2| <= T (:func:`golfswing.optimize`, one solve per golfer); other strategies
plug in with :func:`register_wrist_strategy`.
"""

from __future__ import annotations

import dataclasses
import importlib.util
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from types import SimpleNamespace
from typing import TYPE_CHECKING, Any

import numpy as np

from golfswing.actuation.wrist import NaturalRelease, WristAction, make_wrist_action
from golfswing.analysis.study.design import GOLFER, ROW, Chunk, Design
from golfswing.analysis.study.spec import GOLFER_SECTION, StudySpec
from golfswing.errors import GolfswingError, ImpactNotReached, TorqueTooWeak
from golfswing.params.base import ParameterSet

if TYPE_CHECKING:
    import pandas as pd

    from golfswing.simulation.result import SwingResult

# Output groups of the spec and the columns each one adds.
OUTPUT_COLUMNS: dict[str, tuple[str, ...]] = {
    "head_speed": ("head_speed_m_s", "impact_time_s"),
    "ball_position": ("ball_position_m",),
    "energy": (
        "total_work_J",
        "shoulder_work_J",
        "wrist_work_J",
        "gravity_work_J",
        "arm_kinetic_J",
        "club_kinetic_J",
        "head_kinetic_horizontal_J",
        "efficiency",
        "dissipated_J",
        "balance_residual_J",
    ),
    "shaft": ("tip_deflection_m", "strain_energy_J", "strain_energy_change_J"),
    "carry": ("carry_m",),
}
ERROR = "error"
BACKEND = "backend"
SweepOutcome = dict[str, float | str]


# -- factors -> parameters -----------------------------------------------------------------
def _with_peak(spec: str, peak: float) -> str:
    """A shoulder-torque spec with its peak replaced (``110`` -> ``90``, ``ramp:110:0.11`` -> ``ramp:90:0.11``)."""
    parts = spec.strip().split(":")
    index = 1 if parts[0].strip().lower() in ("ramp", "trapezoid") else 0
    parts[index] = repr(float(peak))
    return ":".join(parts)


def apply_factors(base: ParameterSet, values: Mapping[str, float]) -> ParameterSet:
    """``base`` with the factor values of one row (``section.key`` -> value) put in.

    ``golfer.arm_mass_kg`` and ``golfer.arm_length_m`` rescale the arm as a
    body of the same shape (centre of mass ~ a, inertia about the shoulder ~
    m a^2); ``golfer.shoulder_torque_Nm`` sets the shoulder torque's peak.
    Other factors set their key; they are applied after the golfer factors.
    """
    changes: dict[str, dict[str, Any]] = {}
    golfer = {name.split(".", 1)[1]: v for name, v in values.items() if name.startswith(f"{GOLFER_SECTION}.")}
    if golfer:
        arm, setup = base.arm, base.setup  # type: ignore[attr-defined]
        mass = golfer.get("arm_mass_kg", arm.mass_kg)
        length = golfer.get("arm_length_m", arm.length_m)
        if "arm_mass_kg" in golfer or "arm_length_m" in golfer:
            arm_changes: dict[str, float] = {"mass_kg": mass, "length_m": length}
            if hasattr(arm, "inertia_about_shoulder_kg_m2"):  # the normalized arm is a uniform rod already
                mass_ratio = mass / arm.mass_kg if arm.mass_kg > 0 else 1.0
                scale = length / arm.length_m
                arm_changes["inertia_about_shoulder_kg_m2"] = arm.inertia_about_shoulder_kg_m2 * mass_ratio * scale**2
                arm_changes["com_from_shoulder_m"] = arm.com_from_shoulder_m * scale
            changes["arm"] = arm_changes
        if "shoulder_torque_Nm" in golfer:
            peak = golfer["shoulder_torque_Nm"]
            if hasattr(setup, "shoulder_torque_Nm"):
                changes["setup"] = {"shoulder_torque_Nm": peak}
            else:
                changes["setup"] = {"shoulder_torque": _with_peak(setup.shoulder_torque, peak)}
    types = base.section_types()
    for name, value in values.items():
        section, key = name.split(".", 1)
        if section == GOLFER_SECTION:
            continue
        field = {f.name: f for f in dataclasses.fields(types[section])}[key]
        if field.metadata.get("bound") == "integer":
            if value != round(value):
                raise GolfswingError(f"{name}: expected a whole number, got {value!r}")
            value = round(value)
        changes.setdefault(section, {})[key] = value
    return base.with_changes(**changes) if changes else base


# -- backends ------------------------------------------------------------------------------
@dataclass(frozen=True)
class SwingBackend:
    """A way to evaluate one swing: ``evaluate(params, wrist, criterion, rtol, outputs)`` -> output columns.

    ``supports(params, wrist, criterion, outputs)`` says whether it can; the
    highest ``priority`` among those that can is used.
    """

    name: str
    supports: Callable[[ParameterSet, WristAction, str, tuple[str, ...]], bool]
    evaluate: Callable[[ParameterSet, WristAction, str, float, tuple[str, ...]], dict[str, float]]
    priority: int = 0


_BACKENDS: dict[str, SwingBackend] = {}


def register_backend(backend: SwingBackend) -> None:
    """Make ``backend`` available to every study (replacing one of the same name)."""
    _BACKENDS[backend.name] = backend


def backend_names() -> list[str]:
    return sorted(_BACKENDS, key=lambda n: -_BACKENDS[n].priority)


def select_backend(
    params: ParameterSet, wrist: WristAction, criterion: str, outputs: tuple[str, ...], forced: str = "auto"
) -> SwingBackend:
    """The backend for one swing: the forced one, or the highest-priority one that supports it."""
    if forced != "auto":
        backend = _BACKENDS[forced]
        if not backend.supports(params, wrist, criterion, outputs):
            raise GolfswingError(f"backend {forced!r} cannot evaluate this swing ({params.model}, {wrist.name})")
        return backend
    for name in backend_names():
        if _BACKENDS[name].supports(params, wrist, criterion, outputs):
            return _BACKENDS[name]
    raise GolfswingError(f"no backend evaluates a {params.model} swing with {wrist.name}")


def outputs_of_result(result: SwingResult, outputs: tuple[str, ...]) -> dict[str, float]:
    """The study's output columns of one simulated swing."""
    e = result.energy
    out: dict[str, float] = {
        "head_speed_m_s": result.head_speed,
        "impact_time_s": result.impact.time_s,
        "ball_position_m": result.ball_position,
        "total_work_J": e.total_work_J,
        "shoulder_work_J": e.shoulder_work_J,
        "wrist_work_J": e.wrist_work_J,
        "gravity_work_J": e.gravity_work_J,
        "arm_kinetic_J": e.arm_kinetic_J,
        "club_kinetic_J": e.club_kinetic_J,
        "head_kinetic_horizontal_J": e.head_kinetic_horizontal_J,
        "efficiency": e.efficiency,
        "dissipated_J": e.dissipated_J,
        "balance_residual_J": e.balance_residual_J,
    }
    if "shaft" in outputs:
        shaft = result.extras["shaft"]
        out |= {k: float(shaft[k]) for k in OUTPUT_COLUMNS["shaft"]}
    if "carry" in outputs:
        out["carry_m"] = carry_of(result)
    return out


def _reference_evaluate(
    params: ParameterSet, wrist: WristAction, criterion: str, rtol: float, outputs: tuple[str, ...]
) -> dict[str, float]:
    from golfswing.api import simulate
    from golfswing.simulation.integrate import Tolerances

    result = simulate(params, wrist=wrist, criterion=criterion, tolerances=Tolerances(rtol=rtol, atol=rtol))
    return outputs_of_result(result, outputs)


def _kernel_supports(params: ParameterSet, wrist: WristAction, criterion: str, outputs: tuple[str, ...]) -> bool:
    from golfswing.actuation.profiles import Constant, Ramp, parse_torque_spec
    from golfswing.params.rigid import RigidParams

    if not isinstance(params, RigidParams) or not isinstance(wrist, NaturalRelease) or "carry" in outputs:
        return False
    if criterion not in ("maximum", "vertical"):
        return False
    return isinstance(parse_torque_spec(params.setup.shoulder_torque), (Constant, Ramp))


def _kernel_evaluate(
    params: ParameterSet, wrist: WristAction, criterion: str, rtol: float, outputs: tuple[str, ...]
) -> dict[str, float]:
    """A rigid NW swing on the Chapter 2 kernel: its phase plan on the tree executor, one swing."""
    from golfswing.actuation.plan import compile_plan
    from golfswing.actuation.profiles import parse_torque_spec
    from golfswing.analysis.sweeps import impact_energy
    from golfswing.models.rigid import RigidDoublePendulum
    from golfswing.simulation.fast_rigid import MAXIMUM, VERTICAL, FastRigidSwing, head_kinematics
    from golfswing.simulation.tree import PlanTree

    model = RigidDoublePendulum(params)  # type: ignore[arg-type]
    shoulder = parse_torque_spec(params.setup.shoulder_torque)
    fast = FastRigidSwing.from_model(model, shoulder, rtol=rtol, atol=rtol)
    q0, qd0 = model.initial_state()
    qdd0, _ = model.accelerations(q0, qd0, shoulder(0.0), 0.0, True)
    if qd0[0] <= 0.0 and qdd0[0] <= 0.0 and not shoulder.breakpoints:  # as the phase machine says it
        raise TorqueTooWeak(
            f"the shoulder torque {shoulder(0.0):.4g} N m is too weak to start the downswing "
            f"(initial arm acceleration {qdd0[0]:.4g} rad/s^2)"
        )
    tree = PlanTree(fast, np.zeros(1), lambda family, angles: "the Chapter 2 kernel")
    node = tree.swing(compile_plan(wrist, shoulder), model)
    impact_t, impact_y = node.impacts
    c = MAXIMUM if criterion == "maximum" else VERTICAL
    if not math.isfinite(impact_t[c]):
        ended = getattr(node.run, "stopped_by", None) or node.run.outcome.name.lower()
        raise ImpactNotReached(f"no impact by the {criterion} criterion (the kernel's run ended: {ended})")
    state = impact_y[c]
    speed, position = head_kinematics(fast.coef, state)
    row = SimpleNamespace(
        impact_arm_angle_deg=math.degrees(state[0]),
        impact_wrist_angle_deg=math.degrees(state[1]),
        impact_arm_rate_rad_s=state[2],
        impact_wrist_rate_rad_s=state[3],
        shoulder_work_J=state[4],
        wrist_work_J=state[5],
        head_speed_m_s=float(speed),
    )
    energy = impact_energy(model, row)
    return {
        "head_speed_m_s": float(speed),
        "impact_time_s": float(impact_t[c]),
        "ball_position_m": float(position),
        "total_work_J": energy["total_work_J"],
        "shoulder_work_J": float(state[4]),
        "wrist_work_J": float(state[5]),
        "gravity_work_J": energy["gravity_work_J"],
        "arm_kinetic_J": energy["arm_kinetic_J"],
        "club_kinetic_J": energy["club_kinetic_J"],
        "head_kinetic_horizontal_J": energy["head_kinetic_horizontal_J"],
        "efficiency": energy["efficiency"],
        "dissipated_J": 0.0,
        "balance_residual_J": energy["energy_balance_residual_J"],
    }


def _flexible_supports(params: ParameterSet, wrist: WristAction, criterion: str, outputs: tuple[str, ...]) -> bool:
    from golfswing.actuation.profiles import parse_torque_spec
    from golfswing.params.flexible import FlexibleParams
    from golfswing.simulation.fast_flexible import CRITERION_KIND, MAX_MODES, kernel_supports_action

    if not isinstance(params, FlexibleParams) or params.shaft.n_modes > MAX_MODES or criterion not in CRITERION_KIND:
        return False
    return kernel_supports_action(wrist, parse_torque_spec(params.setup.shoulder_torque))


def _flexible_evaluate(
    params: ParameterSet, wrist: WristAction, criterion: str, rtol: float, outputs: tuple[str, ...]
) -> dict[str, float]:
    """A flexible swing on the compiled flexible kernel (the reference path where the kernel declines it)."""
    from golfswing.models.flexible import FlexibleSwingModel
    from golfswing.simulation.fast_flexible import KernelUnsupported, simulate_kernel

    try:
        swing = simulate_kernel(FlexibleSwingModel(params), wrist, criterion=criterion, rtol=rtol, atol=rtol)  # type: ignore[arg-type]
    except KernelUnsupported:
        return _reference_evaluate(params, wrist, criterion, rtol, outputs)
    return outputs_of_result(swing, outputs)  # type: ignore[arg-type]


register_backend(SwingBackend("reference", lambda *_: True, _reference_evaluate, priority=0))
register_backend(SwingBackend("chapter2-kernel", _kernel_supports, _kernel_evaluate, priority=10))
register_backend(SwingBackend("flexible-kernel", _flexible_supports, _flexible_evaluate, priority=20))


# -- ball flight (carry) --------------------------------------------------------------------
def carry_available() -> bool:
    """True when ball flight (``golfswing.analysis.impact`` and ``golfswing.simulation.flight``) is installed."""
    modules = ("golfswing.analysis.impact", "golfswing.simulation.flight", "golfswing.simulation.shot")
    try:
        return all(importlib.util.find_spec(m) is not None for m in modules)
    except ModuleNotFoundError:
        return False


def carry_of(result: SwingResult) -> float:
    """Carry of the ball (m) this swing's impact launches: the club's face, the default ball, still air."""
    from golfswing.simulation.shot import simulate_shot

    return float(simulate_shot(result).carry_m)


# -- wrist strategies --------------------------------------------------------------------------
WristStrategy = Callable[[ParameterSet, float, str], tuple[WristAction, float]]
"""(params, torque T in N m, criterion) -> (wrist action, its predicted head speed in m/s)."""

_STRATEGIES: dict[str, WristStrategy] = {}


def register_wrist_strategy(name: str, strategy: WristStrategy) -> None:
    """Offer ``name`` in ``[wrist] actions`` of sweep studies (``optimal`` is registered below)."""
    _STRATEGIES[name] = strategy


def wrist_strategies() -> list[str]:
    return sorted(_STRATEGIES)


def _optimal_wrist(params: ParameterSet, torque: float, criterion: str) -> tuple[WristAction, float]:
    """The optimal-control wrist torque within |G2| <= T (golfswing.optimize, no grid baseline), verified."""
    from golfswing.analysis.optimize import optimize_swing

    result = optimize_swing(params, wrist_torque_max_Nm=torque, criterion=criterion, baseline=False)
    return result.schedule.wrist, result.head_speed


register_wrist_strategy("optimal", _optimal_wrist)


def _rigid_of(params: ParameterSet) -> ParameterSet:
    from golfswing.params.flexible import FlexibleParams

    return params.rigid_equivalent() if isinstance(params, FlexibleParams) else params


def chapter2_choice(
    params: ParameterSet, actions: tuple[str, ...], torque: float, criterion: str
) -> tuple[WristAction, SweepOutcome]:
    """The best of ``actions`` for these parameters and its Chapter 2 sweep numbers.

    Returns the wrist action and the columns ``wrist_action``, ``release_deg``,
    ``onset_deg``, ``termination_deg``, ``sweep_nw_head_speed_m_s`` and per
    action ``sweep_A_head_speed_m_s`` and ``sweep_A_gain_over_NW`` (sweep
    numbers on the rigid or rigid-equivalent model).
    """
    from golfswing.analysis.sweeps import Chapter2Sweep, wrist_action_of

    rigid = _rigid_of(params)
    grid_actions = [a for a in actions if a not in _STRATEGIES]
    result = Chapter2Sweep(rigid, workers=1).run(actions=["NW", *grid_actions], torques=[torque])  # type: ignore[arg-type]
    nw = float(result.optimum("NW", criterion)["head_speed_m_s"])
    out: SweepOutcome = {"sweep_nw_head_speed_m_s": nw}
    best: tuple[float, WristAction, Any] | None = None
    for action in actions:
        if action in _STRATEGIES:
            wrist, speed = _STRATEGIES[action](rigid, torque, criterion)
            row = None
        else:
            row = result.optimum(action, criterion, torque)
            speed, wrist = float(row["head_speed_m_s"]), wrist_action_of(row)
        out[f"sweep_{action}_head_speed_m_s"] = speed
        out[f"sweep_{action}_gain_over_NW"] = speed / nw - 1.0
        if best is None or speed > best[0]:
            best = (speed, wrist, row)
    assert best is not None
    _, wrist, row = best
    out["wrist_action"] = wrist.name
    for key in ("release_deg", "onset_deg", "termination_deg"):
        out[key] = float(row[key]) if row is not None else math.nan
    return wrist, out


def sweep_columns(spec: StudySpec) -> list[str]:
    """The columns a sweep study adds to each row."""
    if not spec.wrist.is_sweep:
        return []
    columns = ["wrist_action", "release_deg", "onset_deg", "termination_deg", "sweep_nw_head_speed_m_s"]
    for action in spec.wrist.actions:
        columns += [f"sweep_{action}_head_speed_m_s", f"sweep_{action}_gain_over_NW"]
    return [*columns, "nw_head_speed_m_s", "gain_over_NW"]


def output_columns(spec: StudySpec) -> list[str]:
    """Every result column after ``row``, ``golfer`` and the factors, in order."""
    columns = [c for group in spec.outputs for c in OUTPUT_COLUMNS[group]]
    return [*columns, *sweep_columns(spec), BACKEND, ERROR]


def fixed_wrist(spec: StudySpec) -> WristAction:
    w = spec.wrist
    return make_wrist_action(
        w.action,
        wrist_torque_Nm=w.wrist_torque_Nm,
        release_deg=w.release_deg,
        onset_deg=w.onset_deg,
        termination_deg=w.termination_deg,
        wrist_torque_slope_Nm_s=w.wrist_torque_slope_Nm_s,
    )


# -- one row, one chunk ----------------------------------------------------------------------
def _describe(exc: BaseException) -> str:
    text = str(exc).splitlines()[0] if str(exc) else ""
    return f"{type(exc).__name__}: {text}" if text else type(exc).__name__


def evaluate_row(spec: StudySpec, base: ParameterSet, values: Mapping[str, float]) -> dict[str, Any]:
    """The output columns of one row; raises whatever the row's parameters or swing raise."""
    params = apply_factors(base, values)
    out: dict[str, Any] = {}
    if spec.wrist.is_sweep:
        assert spec.wrist.wrist_torque_Nm is not None
        wrist, numbers = chapter2_choice(params, spec.wrist.actions, spec.wrist.wrist_torque_Nm, spec.criterion)
        out |= numbers
        nw_backend = select_backend(params, NaturalRelease(), spec.criterion, ("head_speed",), spec.backend)
        nw = nw_backend.evaluate(params, NaturalRelease(), spec.criterion, spec.rtol, ("head_speed",))
        out["nw_head_speed_m_s"] = nw["head_speed_m_s"]
    else:
        wrist = fixed_wrist(spec)
    backend = select_backend(params, wrist, spec.criterion, spec.outputs, spec.backend)
    out |= backend.evaluate(params, wrist, spec.criterion, spec.rtol, spec.outputs)
    if not out["head_speed_m_s"] > 0.0:
        # e.g. a flexible shaft ringing after a late release gives the maximum criterion an early root
        raise ImpactNotReached(
            f"not a forward impact: v_h = {out['head_speed_m_s']:.4g} m/s at t = {out['impact_time_s']:.4f} s "
            f"by the {spec.criterion} criterion ({wrist.name})"
        )
    if spec.wrist.is_sweep:
        out["gain_over_NW"] = out["head_speed_m_s"] / out["nw_head_speed_m_s"] - 1.0
    out[BACKEND] = backend.name
    return out


def evaluate_chunk(spec: StudySpec, chunk: Chunk) -> pd.DataFrame:
    """The result table of one chunk: ``row``, ``golfer``, the factors, the outputs, ``backend``, ``error``.

    Pure: the same spec and chunk give the same table in any process.
    """
    import pandas as pd

    design = Design(spec)
    rows = design.rows(chunk.start, chunk.stop)
    names = design.factor_names
    columns = output_columns(spec)
    text_columns = {"wrist_action", BACKEND, ERROR}
    results: dict[str, list[Any]] = {c: [] for c in columns}
    base = spec.base_params()
    for k in range(chunk.size):
        values = {name: float(rows[name][k]) for name in names}
        try:
            out = evaluate_row(spec, base, values)
            out[ERROR] = ""
        except Exception as exc:  # a failing parameter set is a result, not a crashed study
            out = {BACKEND: "", ERROR: _describe(exc)}
        for column in columns:
            results[column].append(out.get(column, "" if column in text_columns else math.nan))
    frame = pd.DataFrame({ROW: rows[ROW], GOLFER: rows[GOLFER], **{n: rows[n] for n in names}})
    for column in columns:
        if column in text_columns:
            frame[column] = pd.array(results[column], dtype="string")
        else:
            frame[column] = np.asarray(results[column], dtype=float)
    return frame
