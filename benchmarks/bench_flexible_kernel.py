"""The compiled flexible kernel against the reference path, one 2-mode swing at a time.

For each flexible preset and wrist action below, the same swing runs on

1. the reference path, :func:`golfswing.simulate` (scipy's DOP853 through
   solve_ivp, the generated numba equations called from Python);
2. the compiled kernel, :func:`golfswing.simulation.fast_flexible.simulate_kernel`
   (the engine of :mod:`golfswing.simulation.engine` bound to the same equations,
   the phase plan run by the same phase machine): the impact and energy only, as
   the studies use it;
3. ``golfswing.simulate(params, backend="compiled")``: the same kernel returning
   the whole SwingResult (its histories on the reference path's output grid), as
   ``golfswing simulate --backend compiled`` runs it;

both at rtol = atol = 1e-10, after a warm-up (numba's cache load or compile
is timed separately).  It prints the milliseconds per swing (best of
``--repeat`` rounds, one core), the ratio, and the relative head-speed
difference; the kernel's bar is <= 1 ms per 2-mode swing and 1e-6, a single
compiled ``simulate`` <= 10 ms.  ``steps`` are the reference path's DOP853
steps (its right-hand-side calls / 12; the engine takes the same steps): a
swing's cost is about 0.2 ms plus 4 us per step, so NW, whose free wrist
reaches the maximum of v_h only at t = 0.39 s (arm angle 287 deg), costs
about twice PW's.

    .venv/bin/python benchmarks/bench_flexible_kernel.py [--repeat 20]
"""

from __future__ import annotations

import argparse
import os
import time
from functools import partial

from golfswing import load_preset, simulate
from golfswing.actuation.wrist import ActiveWrist, NaturalRelease, PassiveActiveWrist, PassiveWrist, WristTorque
from golfswing.models import build_model
from golfswing.simulation.fast_flexible import simulate_kernel

SWINGS = (
    ("driver", NaturalRelease()),
    ("driver", PassiveWrist(170.0, 20.0)),
    ("driver", ActiveWrist(WristTorque(10.0), 175.0)),
    ("driver", PassiveActiveWrist(170.0, WristTorque(10.0, 500.0), 185.0)),
    ("robot-club", NaturalRelease()),
    ("subject-a", NaturalRelease()),
)


def best_of(repeat: int, call) -> tuple[float, object]:
    best, result = float("inf"), None
    for _ in range(repeat):
        start = time.perf_counter()
        result = call()
        best = min(best, time.perf_counter() - start)
    return best, result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=20, help="rounds per swing (the best is kept)")
    args = parser.parse_args()
    start = time.perf_counter()
    simulate_kernel(build_model(load_preset("driver")))
    print(f"kernel load/compile: {time.perf_counter() - start:.2f} s; load average {os.getloadavg()[0]:.2f}")
    print(
        f"{'preset':<11} {'wrist':<4} {'reference ms':>12} {'kernel ms':>10} {'ratio':>7} {'v_h rel. diff':>14} "
        f"{'simulate compiled ms':>21} {'v_h rel. diff':>14} {'steps':>6}"
    )
    ratios = []
    for preset, wrist in SWINGS:
        params = load_preset(preset)
        model = build_model(params)
        reference_s, reference = best_of(max(args.repeat // 4, 2), partial(simulate, params, wrist=wrist))
        kernel_s, kernel = best_of(args.repeat, partial(simulate_kernel, model, wrist))
        compiled_s, compiled = best_of(args.repeat, partial(simulate, params, wrist=wrist, backend="compiled"))
        diff = kernel.head_speed / reference.head_speed - 1.0  # type: ignore[attr-defined]
        compiled_diff = compiled.head_speed / reference.head_speed - 1.0  # type: ignore[attr-defined]
        ratios.append(reference_s / kernel_s)
        steps = sum(phase.segment.n_rhs for phase in reference.phases) // 12  # type: ignore[attr-defined]
        print(
            f"{preset:<11} {wrist.name:<4} {1e3 * reference_s:12.2f} {1e3 * kernel_s:10.3f} "
            f"{reference_s / kernel_s:6.0f}x {diff:14.1e} {1e3 * compiled_s:21.3f} {compiled_diff:14.1e} {steps:6d}"
        )
    print(f"kernel speed-up over the reference path: {min(ratios):.0f}x .. {max(ratios):.0f}x")


if __name__ == "__main__":
    main()
