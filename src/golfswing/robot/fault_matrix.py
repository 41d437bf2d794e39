"""The robot's fault matrix: every fault of :mod:`golfswing.robot.faults` injected into one swing.

:data:`EXPECTED` says, for each fault and target, which of the controller's
checks catches it and how soon (``"one period"``, ``"later"`` or
``"undetected"``, with the reason); :func:`run_fault_matrix` measures it.
docs/robot.md's table is :func:`matrix_markdown` of the default run, and
tests/test_robot_faults.py checks every row against :data:`EXPECTED`.

>>> rows = run_fault_matrix()                # doctest: +SKIP
>>> print(matrix_markdown(rows))             # doctest: +SKIP
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from golfswing.robot.experiments import emulate
from golfswing.robot.faults import KINDS, Fault
from golfswing.robot.golfers import GOLFERS, simulate_golfer


@dataclass(frozen=True)
class Expectation:
    """Which check catches a fault (a phrase of its stop reason), and when."""

    check: str
    reason_contains: str
    when: str = "one period"  # "one period", "later" or "undetected"
    why: str = ""


EXPECTED: dict[tuple[str, str], Expectation] = {
    **{
        ("nan", t): Expectation("non-finite reading", "is not a finite number")
        for t in ("resolver", "encoder", "six-axis", "one-axis")
    },
    ("stuck", "resolver"): Expectation("jump check: no change although the arm was turning", "stuck"),
    ("stuck", "encoder"): Expectation("jump check: no change although the club was turning", "stuck"),
    ("stuck", "six-axis"): Expectation(
        "frozen reading: the same TX and TY 5 samples running (ideal sensors: the arm-balance cross-check)",
        "stuck",
        "later",
    ),
    ("stuck", "one-axis"): Expectation(
        "frozen reading: the same F_n 8 samples running (ideal sensors: the arm-balance cross-check)",
        "stuck",
        "later",
    ),
    **{
        ("stale", t): Expectation("sample counter did not advance", "stale")
        for t in ("resolver", "encoder", "six-axis", "one-axis")
    },
    ("spike", "resolver"): Expectation("jump check", "jump"),
    ("spike", "encoder"): Expectation("jump check", "jump"),
    ("spike", "six-axis"): Expectation("force-rate check", "spike"),
    ("spike", "one-axis"): Expectation("force-rate check (and the stopper cross-check)", "spike"),
    ("out-of-range", "resolver"): Expectation("reading outside [0, 2 pi)", "out of range"),
    ("out-of-range", "encoder"): Expectation("wrist workspace", "out of range"),
    ("out-of-range", "six-axis"): Expectation("full scale", "out of range"),
    ("out-of-range", "one-axis"): Expectation("full scale", "out of range"),
    ("glitch", "encoder"): Expectation("jump check", "jump"),
    ("saturation", "motor"): Expectation("driver's torque-limit read-back below the command", "motor saturation"),
    ("deadline", "controller"): Expectation("compute budget (half a period)", "missed control deadline"),
}

#: When each fault starts in the matrix (s): mid-period, with arm and club turning (H3 at 1 ms releases
#: at 0.218 s; at 0.3 s the arm turns at 9.1 rad/s and the club at 5.1 rad/s); the load cell freezes
#: while it still carries the club, before release.
MATRIX_TIME_S = 0.3005
STUCK_LOAD_CELL_TIME_S = 0.2005


def matrix_faults() -> list[Fault]:
    """Every fault kind on every target it applies to, at the matrix's times."""
    faults = []
    for kind, targets in KINDS.items():
        for target in targets:
            time_s = STUCK_LOAD_CELL_TIME_S if (kind, target) == ("stuck", "one-axis") else MATRIX_TIME_S
            faults.append(Fault(kind, target, time_s))
    return faults


def run_fault_matrix(golfer: str = "H3", period_ms: float = 1.0, faults: list[Fault] | None = None) -> list[dict]:
    """Inject each fault into its own swing; one row per fault with what the controller did.

    Each row is the run's ``fault_report()`` plus the expectation (``check``, ``when``, ``why``).
    """
    swing = simulate_golfer(GOLFERS[golfer])
    rows = []
    for fault in faults or matrix_faults():
        run = emulate(golfer, period_ms, golfer_swing=swing, fault=fault)
        report: dict[str, Any] = run.robot.fault_report() or {}
        expected = EXPECTED[fault.kind, fault.target]
        rows.append(
            {**report, "period_s": run.period_s, "check": expected.check, "when": expected.when, "why": expected.why}
        )
    return rows


def matrix_markdown(rows: list[dict]) -> str:
    """The matrix as the Markdown table of docs/robot.md."""
    lines = [
        "| fault | target | starts (s) | detected by | latency (ms) | command after stop | stop reason |",
        "| --- | --- | --- | --- | --- | --- | --- |",
    ]
    for row in rows:
        latency = row["detection_latency_s"]
        command = row["command_after_stop"]
        if row["detected"]:
            after = f"{command['velocity_rad_s']:g} rad/s, brake" if command["brake"] else "running"
            detected_by, shown = row["check"], f"{1e3 * max(latency, 0.0):.2f}"
        else:
            after, detected_by, shown = "none (swing runs on to impact)", f"not detected: {row['why']}", "-"
        reason = (row["stop_reason"] or "").replace("|", "/")
        lines.append(
            f"| {row['kind']} | {row['target']} | {row['time_s']:g} | {detected_by} | {shown} | {after} | {reason} |"
        )
    return "\n".join(lines)
