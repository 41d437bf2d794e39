"""Long jobs of the explorer, run on a worker thread so the page stays live.

A :class:`SweepJob` runs the Chapter 2 grid searches
(:func:`golfswing.api.sweep`) one wrist torque at a time, reports
the fraction done after each, and can be cancelled between torques.  An
:class:`OptimizeJob` runs :func:`golfswing.optimize` for the page's set-up,
reports its stages and IPOPT iterations through the optimizer's progress hook,
and is cancelled within one IPOPT iteration.  The callbacks run on the worker
thread; the page hands them to its own event loop.  (CasADi's IPOPT and the
compiled kernels leave the interpreter to the page's thread often enough that
a redraw during a job stays quick: benchmarks/bench_explorer.py measures it.)
"""

from __future__ import annotations

import logging
import math
import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from golfswing.analysis.sweeps import GRID_COLUMNS
from golfswing.errors import GolfswingError

if TYPE_CHECKING:
    import pandas as pd

    from golfswing.actuation.profiles import TorqueProfile
    from golfswing.analysis.optimal_progress import OptimizationProgress
    from golfswing.analysis.optimal_result import OptimalSwingResult
    from golfswing.params.base import ParameterSet

log = logging.getLogger("golfswing.explorer")

#: The models the card optimizes.  ``golfswing.optimize`` also takes flexible parameters and settles on its default
#: mesh, but in minutes (the driver: 168 CPU-s, 7 refinements; docs/optimal-control.md), too long for the page.
OPTIMIZABLE_MODELS: tuple[str, ...] = ("rigid",)
#: The objectives the card offers (``golfswing optimize --objective``), by their label in the page.
OPTIMIZABLE_OBJECTIVES: dict[str, str] = {"head speed": "head-speed", "carry": "carry"}
#: The impact criteria the optimizer knows (the page's stance-center one is not among them).
OPTIMIZABLE_CRITERIA: tuple[str, ...] = ("maximum", "vertical")
CANCELLED = "cancelled"  # how the message of a cancelled job begins, after the job's name


class _Background:
    """Start, cancel and wait for a job's worker thread (``_run``)."""

    _cancelled: threading.Event
    _thread: threading.Thread | None
    thread_name = "golfswing-explorer-job"

    def start(self) -> None:
        self._thread = threading.Thread(target=self._run, name=self.thread_name, daemon=True)
        self._thread.start()

    def cancel(self) -> None:
        """Stop at the job's next check (between torques, or within one IPOPT iteration)."""
        self._cancelled.set()

    @property
    def running(self) -> bool:
        return self._thread is not None and self._thread.is_alive()

    def join(self, timeout: float | None = None) -> None:
        if self._thread is not None:
            self._thread.join(timeout)

    def _run(self) -> None:
        raise NotImplementedError


# the optimum's wrist timing and head speed, then how it compares
OPTIMA_COLUMNS = [*GRID_COLUMNS[: GRID_COLUMNS.index("ball_position_m") + 1], "gain_over_NW", "efficiency"]


@dataclass
class SweepJob(_Background):
    """The best wrist timing per action and torque, computed in the background."""

    params: ParameterSet
    actions: Sequence[str]
    torques: Sequence[float]
    shoulder: TorqueProfile | None
    on_progress: Callable[[float, str], None]
    on_done: Callable[[pd.DataFrame | None, str | None], None]
    _cancelled: threading.Event = field(default_factory=threading.Event)
    _thread: threading.Thread | None = None
    thread_name = "golfswing-explorer-sweep"

    def _run(self) -> None:
        import pandas as pd

        from golfswing.api import sweep

        parts: list[pd.DataFrame] = []
        actions = sorted({a.upper() for a in self.actions} | {"NW"})  # NW is the reference of the gain
        try:
            for k, torque in enumerate(self.torques):
                if self._cancelled.is_set():
                    self.on_done(None, f"sweep {CANCELLED} after {k} of {len(self.torques)} torques")
                    return
                self.on_progress(
                    k / len(self.torques), f"wrist torque T = {torque:g} N m ({k + 1}/{len(self.torques)})"
                )
                result = sweep(self.params, actions=actions, torques=[float(torque)], shoulder=self.shoulder)  # type: ignore[arg-type]
                parts.append(result.optima)
        except GolfswingError as exc:
            self.on_done(None, str(exc))
            return
        optima = pd.concat(parts, ignore_index=True)
        optima = optima.drop_duplicates(subset=["action", "wrist_torque_Nm", "criterion"])
        wanted = {a.upper() for a in self.actions}
        optima = optima[optima["action"].isin(wanted)].reset_index(drop=True)
        self.on_progress(1.0, "done")
        self.on_done(optima[[c for c in OPTIMA_COLUMNS if c in optima.columns]], None)


@dataclass(frozen=True)
class OptimumView:
    """What the page shows of a verified optimum: its numbers, phases and torque history (plain data)."""

    label: str  # the set-up it was solved for
    head_speed_m_s: float  # the optimizer's v_h at impact
    resimulated_head_speed_m_s: float  # the same torque history on the ordinary path (golfswing.simulate)
    grid_action: str | None  # the best Chapter 2 pattern at the same T and criterion
    grid_head_speed_m_s: float | None
    gain: float | None  # optimum / best grid - 1
    structure: str  # the phases in words
    phases: tuple[dict[str, Any], ...]
    time_s: np.ndarray  # the re-simulated swing's history
    wrist_torque_Nm: np.ndarray
    shoulder_torque_Nm: np.ndarray
    summary: dict[str, Any]  # OptimalSwingResult.to_dict(): the ``golfswing optimize --json`` shape
    objective: str = "head-speed"
    # the carry objective's answer (m): the re-simulated shot, the surrogate's value the solve maximised, the
    # best Chapter 2 swing by carry, and the carry of the head-speed optimum
    carry_m: float | None = None
    surrogate_carry_m: float | None = None
    grid_carry_action: str | None = None
    grid_carry_m: float | None = None
    head_speed_optimum_carry_m: float | None = None

    @classmethod
    def of(cls, result: OptimalSwingResult, label: str) -> OptimumView:
        d = result.to_dict()
        baseline = d["baseline"]
        history = result.verification.swing.sample(5e-4)
        return cls(
            label=label,
            head_speed_m_s=float(d["optimum"]["head_speed_m_s"]),
            resimulated_head_speed_m_s=float(d["verification"]["resimulated_head_speed_m_s"]),
            grid_action=None if baseline is None else baseline["best_grid_action"],
            grid_head_speed_m_s=None if baseline is None else float(baseline["best_grid_head_speed_m_s"]),
            gain=d["gain_over_best_grid"],
            structure=d["structure"]["text"],
            phases=tuple(d["phases"]),
            time_s=np.asarray(history["time_s"]),
            wrist_torque_Nm=np.asarray(history["wrist_torque_Nm"]),
            shoulder_torque_Nm=np.asarray(history["shoulder_torque_Nm"]),
            summary=d,
            **_carry_fields(d),
        )


def _carry_fields(d: dict[str, Any]) -> dict[str, Any]:
    """The carry answer of a ``--objective carry`` result's dict (nothing for another objective)."""
    if d.get("objective") != "carry":
        return {}
    baseline = d.get("carry_baseline")
    return {
        "objective": "carry",
        "carry_m": float(d["shot"]["carry_m"]),
        "surrogate_carry_m": float(d["carry_verification"]["surrogate_carry_m"]),
        "grid_carry_action": None if baseline is None else baseline["best_grid_action_by_carry"],
        "grid_carry_m": None if baseline is None else float(baseline["best_grid_carry_m"]),
        "head_speed_optimum_carry_m": float(d["head_speed_optimum"]["carry_m"]),
    }


class _Stop(Exception):
    """Raised from the optimizer's progress hook to cancel it (never a GolfswingError: not a failure)."""


@dataclass
class OptimizeJob(_Background):
    """:func:`golfswing.optimize` for the page's set-up, in the background, with its progress.

    ``on_progress(fraction, message)`` hears of every stage and, at most every
    ``min_interval_s``, of IPOPT's iterations; ``on_done(view, error)`` gets an
    :class:`OptimumView` or the one-line message of the failure (it begins with
    ``"optimization cancelled"`` when cancelled).
    """

    params: ParameterSet
    wrist_torque_max_Nm: float
    criterion: str
    shoulder: TorqueProfile | None
    on_progress: Callable[[float, str], None]
    on_done: Callable[[OptimumView | None, str | None], None]
    label: str = ""
    min_interval_s: float = 0.1
    objective: str = "head-speed"  # or "carry" (golfswing optimize --objective)
    _cancelled: threading.Event = field(default_factory=threading.Event)
    _thread: threading.Thread | None = None
    _last_report: float = -math.inf
    thread_name = "golfswing-explorer-optimize"

    def _progress(self, progress: OptimizationProgress) -> None:
        if self._cancelled.is_set():
            raise _Stop
        now = time.monotonic()
        if progress.iteration is None or progress.iteration == 0 or now - self._last_report >= self.min_interval_s:
            self._last_report = now
            self.on_progress(progress.fraction, progress.message)

    def _run(self) -> None:
        from golfswing.api import optimize

        try:
            result = optimize(
                self.params,
                wrist_torque_max_Nm=self.wrist_torque_max_Nm,
                criterion=self.criterion,  # type: ignore[arg-type]
                shoulder=self.shoulder,
                objective=self.objective,  # type: ignore[arg-type]
                progress=self._progress,
            )
            view = OptimumView.of(result, self.label)
        except _Stop:
            self.on_done(None, f"optimization {CANCELLED}")
            return
        except GolfswingError as exc:
            self.on_done(None, str(exc))
            return
        except Exception as exc:  # a failure of ours: say so in the page and keep serving
            log.exception("explorer: the optimization failed")
            self.on_done(None, f"internal error ({type(exc).__name__}: {exc}); please report it")
            return
        self.on_done(view, None)
