"""Progress of a long optimization, as the optimizer reports it to whoever asked (a page, a progress bar).

:func:`golfswing.optimize` (and :func:`golfswing.analysis.optimize.optimize_swing`)
take ``progress=callback``; the callback receives an :class:`OptimizationProgress`
at the start of every stage (the Chapter 2 grid baseline, each start of the first
solve, the structured solve on each mesh, the re-simulation), after every
IPOPT iteration and when the answer is verified.  It runs on the optimizer's
thread, between IPOPT iterations, so it should be quick.

An exception raised by the callback stops the optimization (within one IPOPT
iteration; the grid searches and the re-simulation, which have no iterations,
at their end) and propagates unchanged from :func:`golfswing.optimize`: that is how
a caller cancels a run.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal

Stage = Literal["baseline", "start", "mesh", "verify", "done"]

#: The share of the work done when each stage begins (a rough guide for a progress bar).
STAGE_START: dict[str, float] = {"baseline": 0.0, "start": 0.15, "mesh": 0.6, "verify": 0.95, "done": 1.0}


@dataclass(frozen=True)
class OptimizationProgress:
    """Where an optimization is.

    Attributes
    ----------
    stage
        ``baseline`` (the grid searches), ``start`` (the first mesh, from one start), ``mesh`` (the
        structured problem on one mesh of the refinement), ``verify`` (the re-simulation), ``done``.
    message
        One line for a person: the stage, the start's name or the mesh's intervals, the iteration.
    fraction
        A rough share of the work done, 0..1 (never decreasing within a run).
    iteration
        The IPOPT iteration of the current solve (None between solves).
    objective
        IPOPT's objective at that iteration (for the head-speed problem, -v_h in m/s).
    """

    stage: Stage
    message: str
    fraction: float
    iteration: int | None = None
    objective: float | None = None


ProgressCallback = Callable[[OptimizationProgress], None]


def _fraction(stage: Stage, share: float) -> float:
    """The share of the whole run done when ``stage`` is ``share`` (0..1) of its way through."""
    stages = list(STAGE_START)
    start = STAGE_START[stage]
    end = STAGE_START[stages[min(stages.index(stage) + 1, len(stages) - 1)]]
    return start + min(max(share, 0.0), 1.0) * (end - start)


def report(progress: ProgressCallback | None, stage: Stage, message: str, share: float = 0.0) -> None:
    """Tell ``progress`` (if any) that ``stage`` is ``share`` (0..1) of its way through."""
    if progress is not None:
        progress(OptimizationProgress(stage, message, _fraction(stage, share)))


def iteration_reporter(
    progress: ProgressCallback | None, stage: Stage, message: str, share: float = 0.0
) -> Callable[[int, float], None] | None:
    """An IPOPT iteration hook (``SolverOptions.on_iteration`` of the collocation) reporting to ``progress``."""
    if progress is None:
        return None
    fraction = _fraction(stage, share)

    def hook(iteration: int, objective: float) -> None:
        progress(OptimizationProgress(stage, f"{message}: IPOPT iteration {iteration}", fraction, iteration, objective))

    return hook
