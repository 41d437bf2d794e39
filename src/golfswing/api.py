"""The public API: the functions the CLI calls, one per command (``golfswing.__all__`` exports them).

=====================  ==========================================
``golfswing simulate``  :func:`simulate` (``--ball``: :func:`shot`; ``--print-plan``: :func:`phase_plan`)
``golfswing sweep``     :func:`sweep`
``golfswing modes``     :func:`shaft_modes`
``golfswing scale``     :func:`scale_golfers`
``golfswing robot``     :func:`emulate`
``golfswing ball``      :func:`ball_flight`
``golfswing capture``   :func:`capture`
``golfswing explore``   :func:`explore`
``golfswing study``     :func:`study`
``golfswing optimize``  :func:`optimize`
=====================  ==========================================

Heavy libraries are imported inside the functions that need them, so
importing this module stays light.
"""

from __future__ import annotations

import dataclasses
import importlib
import os
from collections.abc import Callable, Iterable, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

from golfswing.actuation.measured import ProfileWrist
from golfswing.actuation.plan import PhasePlan, compile_plan
from golfswing.actuation.profiles import TorqueProfile, as_torque_profile
from golfswing.actuation.schedule import ScheduledWrist
from golfswing.actuation.wrist import ACTION_NAMES, NaturalRelease, WristAction, as_wrist_action
from golfswing.analysis.criteria import Criterion
from golfswing.analysis.optimal_progress import OptimizationProgress
from golfswing.analysis.scaling import ScalingReport, Verification, predict_swing, relative_differences
from golfswing.errors import ParameterError
from golfswing.io import writable_folder
from golfswing.models import build_model
from golfswing.models.shaft_modes import ShaftModes
from golfswing.params.base import ParameterSet, load_params
from golfswing.params.normalized import NormalizedParams, resolve_golfer
from golfswing.params.presets import load_preset
from golfswing.params.shot import RANGES, Air, Ball, ClubFace, Ground, Launch
from golfswing.simulation.integrate import Tolerances
from golfswing.simulation.normalized import PRECISE, simulate_normalized
from golfswing.simulation.result import SwingResult
from golfswing.validation import Plausible, checked
from golfswing.visualisation.explorer import DEFAULT_PORT

if TYPE_CHECKING:
    from golfswing.analysis.capture.result import CaptureResult
    from golfswing.analysis.optimal_result import OptimalSwingResult
    from golfswing.analysis.study import StudyResult, StudySpec
    from golfswing.analysis.sweeps import SweepResult
    from golfswing.robot.experiments import emulate
    from golfswing.simulation.flight import FlightResult
    from golfswing.simulation.shot import ShotResult


@checked()
def resolve_params(params: ParameterSet | str | Path | None = None, preset: str | None = None) -> ParameterSet:
    """A parameter set from an object, a TOML path or a preset name.

    Parameters
    ----------
    params
        A parameter set, or the path of a TOML parameter file.
    preset
        The name of a shipped preset (``golfswing presets``); default ``lampsa-driver``
        when neither is given.

    Returns
    -------
    ParameterSet

    Raises
    ------
    ParameterError
        When both are given, or the file or preset is missing or malformed.
    """
    if params is not None and preset is not None:
        raise ParameterError("give either params or preset, not both")
    if isinstance(params, ParameterSet):
        return params
    if isinstance(params, (str, os.PathLike)):
        return load_params(params)
    return load_preset(preset or "lampsa-driver")


@checked()
def simulate(
    params: ParameterSet | str | Path | None = None,
    *,
    preset: str | None = None,
    wrist: WristAction | ProfileWrist | ScheduledWrist | PhasePlan | str | Mapping[str, Any] | None = NaturalRelease(),
    shoulder: TorqueProfile | str | float | None = None,
    criterion: str | Criterion | None = None,
    tolerances: Tolerances = Tolerances(),
    backend: str = "reference",
) -> SwingResult:
    """Simulate one downswing to impact (what ``golfswing simulate`` runs).

    Parameters
    ----------
    params
        A parameter set of any model, or the path of a TOML parameter file.
    preset
        A shipped preset's name instead (default ``lampsa-driver``).
    wrist
        The wrist action: ``NaturalRelease()`` (NW, the default),
        ``PassiveWrist(release_deg, torque_limit_Nm)``,
        ``ActiveWrist(WristTorque(T_Nm), onset_deg)``,
        ``PassiveActiveWrist(release_deg, WristTorque(T_Nm), onset_deg)``;
        also ``"NW"`` or a mapping such as ``{"action": "AW",
        "wrist_torque_Nm": 15, "onset_deg": 210}`` (the JSON ``wrist_action``
        block); a measured :class:`~golfswing.actuation.measured.ProfileWrist`;
        or a whole :class:`~golfswing.actuation.plan.PhasePlan` (:func:`phase_plan`,
        :func:`~golfswing.actuation.plan.read_plan`).  Angles are arm angles in degrees.
    shoulder
        The shoulder torque: a profile, a spec (``"110"``,
        ``"ramp:110:0.110"``, ``"trapezoid:10:0.148:0.05:0.346"``) or a
        number in N m; None: the parameters' ``shoulder_torque``.
    criterion
        The impact criterion: ``"maximum"`` (d v_h/dt = 0, eq 2-5),
        ``"vertical"`` (shaft vertical, eq 2-9) or ``"stance-center"`` (head
        at X = 0); None: the parameters' ``impact_criterion``.
    tolerances
        Integrator settings (rtol = atol = 1e-10, DOP853 by default).
    backend
        ``reference`` (scipy's solve_ivp, the default) or ``compiled`` (the
        compiled engine; every model with generated equations: the rigid and
        flexible (1..3 shaft modes) ones and those added with their Lagrangian): the same plan,
        the same result to ~1e-12, about a hundred times faster.

    Returns
    -------
    SwingResult
        ``head_speed`` (m/s), ``ball_position`` (m), ``impact``, ``release``,
        ``energy`` (J), ``notes``, ``to_pandas()``, ``plot(path)``,
        ``summary()``, ``to_dict()``.  A normalized-model parameter set gives
        a :class:`~golfswing.simulation.normalized.NormalizedSwingResult`.

    Raises
    ------
    ParameterError
        For inputs of the wrong type, unknown names, implausible values, or
        wrist angles that do not fit the swing.
    SwingError
        When the swing cannot reach impact (``TorqueTooWeak``,
        ``ReleaseNotReached``, ``TorqueLimitExceeded``, ``ImpactNotReached``).

    Examples
    --------
    >>> from golfswing import simulate
    >>> round(simulate(preset="lampsa-driver").head_speed, 1)
    47.1
    """
    resolved = resolve_params(params, preset)
    options = {"wrist": wrist, "shoulder": shoulder, "criterion": criterion, "tolerances": tolerances}
    named = type(resolved).swing_solver  # a family may solve its own way (the normalized model: in scaled time)
    if named is not None:
        if backend != "reference":
            raise ParameterError(f"simulate: backend: {backend!r} runs models with generated equations; the "
                                 f"{resolved.model} model has only the reference backend")  # fmt: skip
        module, _, function = named.partition(":")
        return getattr(importlib.import_module(module), function)(resolved, **options)  # type: ignore[no-any-return]
    from golfswing.simulation.swing import simulate_swing

    return simulate_swing(build_model(resolved), **options, backend=backend)


@checked()
def phase_plan(
    wrist: WristAction | ProfileWrist | ScheduledWrist | PhasePlan | str | Mapping[str, Any] | None = NaturalRelease(),
    shoulder: TorqueProfile | str | float | None = None,
) -> PhasePlan:
    """The phase plan a wrist action and a shoulder torque compile to (what ``simulate --print-plan`` prints).

    Parameters
    ----------
    wrist
        A wrist action in any spelling :func:`simulate` takes (or a plan, returned as it is).
    shoulder
        The shoulder torque (a profile, a spec or N m); None leaves it to the
        parameters' ``shoulder_torque`` when the plan runs.

    Returns
    -------
    PhasePlan
        Phases (held coordinates, switches), torque schedules; ``to_toml()``,
        ``to_json()``, ``summary()``.

    Raises
    ------
    ParameterError
        For a wrist action or shoulder torque that cannot be read, or one that
        cannot be written down (a Python function).

    Examples
    --------
    >>> from golfswing import PassiveWrist, phase_plan
    >>> [p.name for p in phase_plan(PassiveWrist(172.0, 15.0)).phases]
    ['locked', 'locked_past_natural', 'free']
    """
    if not isinstance(wrist, (ProfileWrist, ScheduledWrist, PhasePlan)):
        wrist = as_wrist_action(wrist)
    return compile_plan(wrist, None if shoulder is None else as_torque_profile(shoulder))


@checked()
def shaft_modes(
    params: ParameterSet | str | Path | None = None, *, preset: str | None = None, n_modes: int | None = None
) -> ShaftModes:
    """Bending modes of a flexible club's shaft (eqs 3-23..3-30), as ``golfswing modes`` prints them.

    Parameters
    ----------
    params
        Flexible-model parameters, or the path of their TOML file.
    preset
        A flexible preset's name instead (default ``driver``).
    n_modes
        How many modes (1..6); default the parameters' ``n_modes``.

    Returns
    -------
    ShaftModes
        ``frequency_hz`` (Hz), ``omega`` (rad/s), ``eps`` (1/m), ``shapes(x)``, ``to_dict()``.

    Raises
    ------
    ParameterError
        For parameters that are not a flexible club's, or a bad mode count.

    Examples
    --------
    >>> from golfswing.api import shaft_modes
    >>> round(float(shaft_modes(preset="robot-club").frequency_hz[0]), 2)
    5.69
    """
    from golfswing.models.flexible import FlexibleSwingModel
    from golfswing.params.flexible import FlexibleParams

    resolved = resolve_params(params, preset or (None if params is not None else "driver"))
    if not isinstance(resolved, FlexibleParams):
        raise ParameterError(f"modes: the parameters are for the {resolved.model!r} model, not a flexible club")
    return FlexibleSwingModel(resolved, n_modes=n_modes).modes


@checked(wrist_slope_Nm_s=Plausible(1e-3, 1e6, "N m/s"), rtol=Plausible(1e-13, 1e-4))
def sweep(
    params: ParameterSet | str | Path | None = None,  # any model: a non-rigid one is refused by name below
    *,
    preset: str | None = None,
    actions: Iterable[str] = ACTION_NAMES,
    torques: Sequence[float] | None = None,
    shoulder: TorqueProfile | str | None = None,
    wrist_slope_Nm_s: float | None = None,
    progress: bool = False,
    rtol: float = 1e-10,
) -> SweepResult:
    """Run the Chapter 2 grid searches of wrist timing (what ``golfswing sweep`` calls).

    Parameters
    ----------
    params
        Rigid-model parameters, or the path of their TOML file.
    preset
        A rigid preset's name instead (default ``lampsa-driver``).
    actions
        Which grids: any of ``NW``, ``PW``, ``AW``, ``PAW`` (eqs 2-10..2-14).
    torques
        The wrist torques T to search at (N m, positive; at most 80 N m for PW and PAW); None: 5..30 N m by 5.
    shoulder
        A constant or ramp shoulder torque (profile or spec); default the parameters'.
    wrist_slope_Nm_s
        Ramp the positive wrist torque up at this rate (N m/s) instead of a step.
    progress
        Show a progress bar on stderr.
    rtol
        The grid kernel's relative (and absolute) tolerance.

    Returns
    -------
    SweepResult
        ``grid`` (every swing), ``optima`` (per action, T and criterion, with
        ``gain_over_NW``), ``locked`` (holding torque per degree, Figure 2-5),
        ``natural_release_deg``; ``optimum(action, criterion, T)``, ``write(dir)``.
        Column units are in the names and in ``frame.attrs["units"]``.

    Raises
    ------
    ParameterError
        For non-rigid parameters, unknown actions, or torques out of range.

    Examples
    --------
    >>> from golfswing import sweep
    >>> result = sweep(preset="lampsa-driver", actions=["PW"], torques=[15.0])
    >>> int(result.optimum("PW", "maximum", 15.0)["release_deg"])
    172
    """
    from golfswing.analysis.sweeps import TORQUES_NM, Chapter2Sweep, check_grid
    from golfswing.params.rigid import RigidParams

    torques = TORQUES_NM if torques is None else torques
    check_grid(actions, torques)
    resolved = resolve_params(params, preset)
    if not isinstance(resolved, RigidParams):
        raise ParameterError(f"sweep: the Chapter 2 grid searches need the rigid model, got {resolved.model!r}")
    runner = Chapter2Sweep(resolved, shoulder=shoulder, wrist_slope_Nm_s=wrist_slope_Nm_s, rtol=rtol, atol=rtol)
    return runner.run(actions=actions, torques=torques, progress=progress)


@checked()
def scale_golfers(
    source: str | Path | NormalizedParams,
    targets: Sequence[str | Path | NormalizedParams] | str | Path | NormalizedParams,
    *,
    criterion: str | Criterion | None = None,
    tolerances: Tolerances = PRECISE,
    verify: bool = False,
) -> ScalingReport:
    """Solve ``source`` once and predict every target's swing by eqs 4-5..4-18 (what ``golfswing scale`` runs).

    Parameters
    ----------
    source
        The golfer solved: normalized-model parameters, a TOML file, a preset
        name or ``"M1,A1,M2,A2[,G1[,K]]"`` (arm kg, arm m, club kg, club m,
        shoulder torque N m = 100, wrist torque ratio = 0).
    targets
        The golfers predicted (one or a list, in the same forms); each must
        share k1, k2, k and the initial state with ``source``.
    criterion
        The impact criterion; None: the source's ``impact_criterion`` (maximum).
    tolerances
        Integrator settings of the solves (rtol = atol = 1e-12 by default).
    verify
        Also solve each target directly in SI units and report the relative
        differences (they are at the solver's precision).

    Returns
    -------
    ScalingReport
        ``source`` (a solved swing), ``predictions`` (head speeds m/s, times s,
        ...), ``verifications``; ``summary()``, ``to_dict()``.

    Raises
    ------
    ScalingNotApplicable
        If a target differs from the source in k1, k2, k or the initial state.
    ParameterError
        For golfers that cannot be read.

    Examples
    --------

    >>> report = scale_golfers("5,0.56,0.36,1.036", ["5,0.74,0.36,1.369"])
    >>> bool(abs(report.predictions[0].head_speed - report.source.head_speed) < 1e-9)
    True
    """
    if isinstance(targets, (str, os.PathLike, NormalizedParams)):
        targets = [targets]  # one golfer, not a sequence of characters
    source_params = resolve_golfer(source, "source")
    target_params = [resolve_golfer(t, "targets") for t in targets]
    if not target_params:
        raise ParameterError("targets: give at least one golfer to predict")
    solved = simulate_normalized(source_params, criterion=criterion, tolerances=tolerances)
    predictions = tuple(predict_swing(solved, t) for t in target_params)
    verifications = None
    if verify:
        checks = []
        for prediction in predictions:
            direct = simulate_normalized(
                prediction.target, criterion=criterion, tolerances=tolerances, solve_in="physical"
            )
            checks.append(Verification(direct, relative_differences(prediction.impact, direct.impact)))
        verifications = tuple(checks)
    return ScalingReport(solved, predictions, verifications)


@checked()
def ball_flight(
    ball_speed_m_s: float,
    launch_deg: float,
    spin_rpm: float,
    *,
    launch_direction_deg: float = 0.0,
    spin_axis_deg: float = 0.0,
    ball: Ball | None = None,
    air: Air | None = None,
    ground: Ground | None = None,
) -> FlightResult:
    """Fly a ball from its launch: speed (m/s), vertical launch angle (deg), spin (rpm, > 0 backspin).

    Parameters
    ----------
    ball_speed_m_s, launch_deg, spin_rpm
        Ball speed (m/s), vertical launch angle (deg), spin rate (rpm, > 0 backspin).
    launch_direction_deg, spin_axis_deg
        Aim (deg, + right of the target) and spin-axis tilt (deg, + curving right).
    ball, air, ground
        The ball, the air (temperature, pressure, humidity, altitude, wind) and
        the bounce and roll (docs/ball-flight.md); default the sections' defaults.

    Returns
    -------
    FlightResult
        ``carry_m``, ``total_m``, ``lateral_m`` (m), apex, flight time (s), the trajectory.

    Raises
    ------
    ParameterError
        For values of the wrong type or outside their range (:data:`golfswing.params.shot.RANGES`).
    """
    launch = Launch(
        ball_speed_m_s=ball_speed_m_s,
        launch_deg=launch_deg,
        spin_rpm=spin_rpm,
        launch_direction_deg=launch_direction_deg,
        spin_axis_deg=spin_axis_deg,
    )
    from golfswing.simulation.flight import simulate_flight

    return simulate_flight(launch, ball or Ball(), air or Air(), ground or Ground())


@checked(loft_deg=Plausible(*RANGES["loft_deg"].bounds, "deg"))
def shot(
    swing: SwingResult | None = None,
    *,
    params: ParameterSet | str | Path | None = None,
    preset: str | None = None,
    loft_deg: float | None = None,
    face: ClubFace | None = None,
    ball: Ball | None = None,
    air: Air | None = None,
    ground: Ground | None = None,
    **swing_options: Any,
) -> ShotResult:
    """The shot of a swing: face at impact, launch, flight.

    Parameters
    ----------
    swing
        A simulated swing; or none, and ``params``/``preset`` (and any
        :func:`golfswing.simulate` option in ``swing_options``) to simulate one.
    params, preset
        The parameters to simulate the swing with.
    loft_deg
        Overrides the face's static loft (deg).
    face
        The club face; default the parameters' ``[face]`` table.
    ball, air, ground
        The ball, the air and wind, the bounce and roll (docs/ball-flight.md).
    **swing_options
        Passed to :func:`golfswing.simulate` (``wrist``, ``shoulder``, ``criterion``, ...).

    Returns
    -------
    ShotResult
        The strike (launch speed m/s, angles deg, spin rpm, smash factor) and
        the flight (``carry_m``, ``total_m``, ``lateral_m`` in m).

    Raises
    ------
    ParameterError
        For a swing and simulate options together, or bad values.

    >>> from golfswing import shot
    >>> s = shot(preset="lampsa-driver")
    >>> round(s.strike.smash_factor, 2), round(s.carry_m)
    (1.48, 214)
    """
    if swing is None:
        swing = simulate(params, preset=preset, **swing_options)
    elif params is not None or preset is not None or swing_options:
        given = [n for n, v in (("params", params), ("preset", preset)) if v is not None] + sorted(swing_options)
        raise ParameterError(f"shot: {', '.join(given)}: give a swing or the options to simulate one, not both")
    from golfswing.analysis.impact import swing_face
    from golfswing.simulation.shot import simulate_shot

    face = face or swing_face(swing)
    if loft_deg is not None:
        face = dataclasses.replace(face, loft_deg=loft_deg)
    return simulate_shot(swing, face, ball or Ball(), air or Air(), ground or Ground())


@checked(
    body_mass_kg=Plausible(20.0, 250.0, "kg"),
    height_m=Plausible(1.0, 2.5, "m"),
    cutoff_hz=Plausible(0.1, 1000.0, "Hz"),
    kinetics_cutoff_hz=Plausible(0.1, 1000.0, "Hz"),
    max_gap_s=Plausible(0.0, 10.0, "s"),
)
def capture(
    path: str | Path,
    *,
    markers: str | Path | None = None,
    params: ParameterSet | str | Path | None = None,
    preset: str | None = None,
    body_mass_kg: float | None = None,
    height_m: float | None = None,
    sex: Literal["male", "female"] = "male",
    cutoff_hz: float | None = None,
    kinetics_cutoff_hz: float | None = None,
    max_gap_s: float | None = None,
    replay: bool = True,
) -> CaptureResult:
    """A recorded swing (C3D or TRC) seen through a rigid model, as ``golfswing capture`` reports it.

    See :func:`golfswing.analysis.capture.pipeline.analyse_capture`; None keeps each default.

    Parameters
    ----------
    path
        The recording, a ``.c3d`` or ``.trc`` file.
    markers
        A marker map (TOML file or shipped map's name); default the map the labels fit.
    params, preset
        The rigid model (parameters, a TOML file or a preset name; default ``lampsa-driver``).
    body_mass_kg, height_m, sex
        Scale the arm after de Leva (1996) to a golfer of this mass (kg) and stature (m).
    cutoff_hz
        One low-pass cut-off for every marker (Hz); default each role's by residual analysis.
    kinetics_cutoff_hz
        The angles' low-pass before the inverse dynamics (Hz).
    max_gap_s
        The longest occlusion gap filled (s).
    replay
        Also simulate the inverse torques forward.

    Returns
    -------
    CaptureResult
        The downswing's angles (rad), the inverse torques (N m), the plane and the replay.
    """
    from golfswing.analysis.capture.pipeline import analyse_capture

    options: dict[str, object] = {"kinetics_cutoff_hz": kinetics_cutoff_hz, "max_gap_s": max_gap_s}
    return analyse_capture(
        path,
        markers=markers,
        params=params,
        preset=preset,
        body_mass_kg=body_mass_kg,
        height_m=height_m,
        sex=sex,  # type: ignore[arg-type]
        cutoff_hz=cutoff_hz,
        replay=replay,
        **{k: v for k, v in options.items() if v is not None},  # type: ignore[arg-type]
    )


@checked()  # the port's range is the server's own check (0: a free port)
def explore(
    *,
    port: int = DEFAULT_PORT,
    host: str = "127.0.0.1",
    open_browser: bool = True,
    preset: str = "lampsa-driver",
    shot: Callable[..., Any] | None = None,
) -> None:
    """Serve the swing explorer at ``http://host:port/`` until Ctrl-C (what ``golfswing explore`` calls).

    Parameters
    ----------
    port
        The TCP port (0 picks a free one).
    host
        The address to bind: the loopback address unless given (then a warning is printed).
    open_browser
        Open the page in the default browser.
    preset
        The preset the page starts with.
    shot
        The ball-flight hook of :mod:`golfswing.visualisation.explorer.shot`.

    Returns
    -------
    None
        It returns when the server stops (Ctrl-C).  Needs Panel.

    Raises
    ------
    ParameterError
        For bad arguments or an unknown preset, before anything is served.
    """
    load_preset(preset)  # an unknown preset is refused here, not in the page
    from golfswing.visualisation.explorer.app import serve

    serve(port=port, host=host, open_browser=open_browser, shot=shot, preset=preset)


@checked(workers=Plausible(1, 4096), sample=Plausible(1, 10**9))
def study(
    spec: StudySpec | str | Path,
    out_dir: str | Path,
    *,
    scheduler: str | None = None,
    workers: int | None = None,
    sample: int | None = None,
    **options: Any,
) -> StudyResult:
    """Run a design study into ``out_dir``, as ``golfswing study SPEC --out DIR`` does.

    Parameters
    ----------
    spec
        A shipped study's name (``shaft-fitting``, ``wrist-strategy``), a TOML
        file or a :class:`~golfswing.analysis.study.StudySpec`.
    out_dir
        The folder the study writes (and resumes) into; checked for writing before anything runs.
    scheduler
        A Dask scheduler address (``tcp://HOST:PORT``); default local processes.
    workers
        Local worker processes (default one per core).
    sample
        Only the first N draws (a grid: N rows spread over it).
    **options
        Passed to :func:`golfswing.analysis.study.run_study` (``retries``, ``progress``, ``log``).

    Returns
    -------
    StudyResult
        The table of every swing (units in the column names), the best row, ``summary()``, ``plot(path)``.

    Raises
    ------
    ParameterError
        For a bad spec or argument, or an output folder that cannot be written.

    See :func:`golfswing.analysis.study.run_study` (this is that call) and docs/studies.md.

    >>> from golfswing.api import study
    >>> study("shaft-fitting", "out/shaft", sample=2).best  # doctest: +SKIP
    """
    from golfswing.analysis.study import StudySpec, run_study

    if not isinstance(spec, (StudySpec, str, os.PathLike)):
        raise ParameterError(f"study: spec: expected a study name, a TOML file or a StudySpec, got {spec!r}")
    unknown = sorted(set(options) - {"retries", "progress", "log"})
    if unknown:
        raise ParameterError(f"study: {unknown[0]}: unknown option (expected retries, progress or log)")
    writable_folder(out_dir, "study out_dir")
    return run_study(spec, out_dir, scheduler=scheduler, workers=workers, sample=sample, **options)


@checked(
    wrist_torque_max_Nm=Plausible(0.01, 1000.0, "N m"),
    target_head_speed_m_s=Plausible(0.1, 150.0, "m/s"),
    ball_position_m=Plausible(-5.0, 5.0, "m"),
    shoulder_torque_max_Nm=Plausible(0.01, 10000.0, "N m"),
    shoulder_power_max_W=Plausible(1.0, 1e6, "W"),
    mesh_tolerance=Plausible(1e-12, 0.1),
)
def optimize(
    params: ParameterSet | str | Path | None = None,
    *,
    preset: str | None = None,
    model: str | None = None,
    wrist_torque_max_Nm: float = 15.0,
    criterion: Literal["maximum", "vertical", "stance-center"] = "maximum",
    objective: Literal["head-speed", "min-wrist-effort", "carry"] = "head-speed",
    target_head_speed_m_s: float | None = None,
    ball_position_m: float | None = None,
    shoulder: TorqueProfile | str | None = None,
    shoulder_torque_max_Nm: float | None = None,
    shoulder_power_max_W: float | None = None,
    mesh_tolerance: float = 1e-5,
    baseline: bool = True,
    progress: Callable[[OptimizationProgress], None] | None = None,
    n_modes: int | None = None,
    kinetic_energy: Literal["second-order", "full"] | None = None,
) -> OptimalSwingResult:
    """The best wrist (and shoulder) torque history within the golfer's limits, verified by re-simulation.

    What ``golfswing optimize`` runs: an optimal-control problem on CasADi + IPOPT
    (Radau collocation, free release and impact times) with Chapter 2's physics:
    the wrist held locked first (its holding torque >= -T), then
    |G2| <= T, no re-cocking past the initial wrist angle (the stopper); the
    mesh is refined until the objective changes by less than
    ``mesh_tolerance`` and the torque history is re-simulated by
    :func:`simulate`, which must agree to 1e-4 relative.  See
    docs/optimal-control.md.

    Parameters
    ----------
    params
        A rigid or flexible parameter set, or the path of a TOML parameter file (the flexible model solves the
        head-speed objective under the wrist bound, with the preset's shoulder torque).
    preset
        A shipped preset's name instead (default ``lampsa-driver``, or the model's default preset).
    model
        A model family (``"rigid"``, ``"flexible"``, any of :func:`golfswing.models.model_types`): refuse
        parameters of another family; alone, picks its default preset (``flexible`` -> ``driver``).
    wrist_torque_max_Nm
        T, the bound on the golfer's wrist torque in both directions (N m).
    criterion
        Impact by ``"maximum"`` (d v_h/dt = 0, eq 2-5), ``"vertical"`` (shaft vertical, eq 2-9) or
        ``"stance-center"`` (the head passes X = 0 below the shoulder, Chapter 5; the ball position is then 0, so
        not with ``ball_position_m``, nor with the carry objective).
    objective
        ``"head-speed"`` (maximize v_h at impact), ``"min-wrist-effort"`` (least integral of G2^2 reaching
        ``target_head_speed_m_s``), ``"carry"`` (the ball's carry, through a surrogate of the impact and flight
        verified by the re-simulated shot; the result is a
        :class:`~golfswing.analysis.optimal_carry.CarryOptimalSwingResult` with ``carry_m``, ``shot`` and the
        head-speed optimum beside it; docs/optimal-control.md).
    target_head_speed_m_s
        The least head speed at impact of ``min-wrist-effort`` (m/s).
    ball_position_m
        Impact with the head at this X (m, eq 2-8); None: wherever the criterion puts it.
    shoulder
        The shoulder torque profile or spec (default: the preset's); piecewise linear.
    shoulder_torque_max_Nm
        Make the shoulder torque a control within +-this (N m) instead of the profile.
    shoulder_power_max_W
        With the shoulder a control: G1 theta1' at most this (W).
    mesh_tolerance
        Refine until the objective changes by less than this between meshes (fraction, relative).
    baseline
        Run the Chapter 2 grid searches at the same T and criterion (True), for the comparison and the PAW
        warm start.
    progress
        Called with an :class:`~golfswing.analysis.optimal_progress.OptimizationProgress` (stage, message,
        fraction done, IPOPT iteration) at every stage and IPOPT iteration, on the calling thread; an exception
        it raises stops the run within one iteration and propagates (how a page cancels a run).
    n_modes
        Flexible model only: the number of shaft modes to solve with (default: the parameters').
    kinetic_energy
        Flexible model only: ``"second-order"`` (the dissertation's) or ``"full"`` (every order, whose mass matrix
        stays positive definite however far the shaft bends; ``[shaft] full_kinetic_energy``); default: the
        parameters'.  The re-simulation uses the same model.

    Returns
    -------
    OptimalSwingResult
        ``head_speed`` (m/s), ``impact_time`` (s), ``ball_position`` (m), ``phases()``, ``verification``,
        ``baseline``, ``to_dict()`` (the ``--json`` shape), ``to_pandas()``, ``summary()``, ``plot(path)``.

    Raises
    ------
    ParameterError
        For bad arguments, before any solve.
    OptimizationError
        When a target cannot be met (saying the best attainable value where known), IPOPT does not converge,
        the mesh does not settle, or the re-simulation disagrees: never a non-converged answer.

    >>> from golfswing import optimize
    >>> result = optimize(preset="lampsa-driver", wrist_torque_max_Nm=15.0)  # doctest: +SKIP
    >>> round(result.head_speed, 2)  # doctest: +SKIP
    51.03
    """
    from golfswing.analysis.optimize import optimize_swing
    from golfswing.models import registry

    if model is not None and model not in registry.model_types():
        raise ParameterError(f"model {model!r}: not a model family (known: {', '.join(registry.model_types())})")
    if model is not None and params is None and preset is None:
        preset = registry.default_preset(model)
    resolved = resolve_params(params, preset)
    if model is not None and model != resolved.model:
        raise ParameterError(f"model {model}: the parameters are for the {resolved.model!r} model")
    if kinetic_energy is not None:
        if resolved.model != "flexible":
            raise ParameterError(
                f"kinetic_energy {kinetic_energy}: only for the flexible model, not the {resolved.model!r} one"
            )
        resolved = resolved.with_changes(shaft={"full_kinetic_energy": kinetic_energy == "full"})
    shared = dict(
        wrist_torque_max_Nm=wrist_torque_max_Nm,
        criterion=criterion,
        ball_position_m=ball_position_m,
        shoulder=shoulder,
        shoulder_torque_max_Nm=shoulder_torque_max_Nm,
        shoulder_power_max_W=shoulder_power_max_W,
        mesh_tolerance=mesh_tolerance,
        baseline=baseline,
        progress=progress,
    )
    if objective == "carry":
        from golfswing.analysis.optimal_carry import optimize_carry

        if target_head_speed_m_s is not None:
            raise ParameterError("target_head_speed_m_s: only used by objective min-wrist-effort")
        if criterion == "stance-center":  # its surrogate and grid are of the maximum and vertical impacts
            raise ParameterError("objective carry: not solved by the stance-center criterion (maximum or vertical)")
        return optimize_carry(resolved, **shared)  # type: ignore[arg-type]
    return optimize_swing(
        resolved, objective=objective, target_head_speed_m_s=target_head_speed_m_s, n_modes=n_modes, **shared
    )  # type: ignore[arg-type]


__all__ = [
    "ball_flight",
    "capture",
    "emulate",
    "explore",
    "optimize",
    "phase_plan",
    "resolve_params",
    "scale_golfers",
    "shaft_modes",
    "shot",
    "simulate",
    "study",
    "sweep",
]


def __getattr__(name: str) -> Any:
    # the robot's modules are imported on first use, so a simulate does not load them
    if name == "emulate":
        from golfswing.robot.experiments import emulate

        return emulate
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
