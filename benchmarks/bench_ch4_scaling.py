"""Chapter 4: predicting golfers by the scaling laws against solving each one directly.

For each of ``--ratios`` random (k1, k2, k) it draws ``--golfers`` golfers
sharing them (random arm mass, arm length and shoulder torque), then

- baseline: solves every golfer directly in SI units (eqs 4-1, 4-2);
- laws: solves the first golfer once in scaled time (eqs 4-3, 4-4) and
  predicts the others with :func:`golfswing.analysis.scaling.predict_swing`.

Both at rtol = atol = 1e-12.  It prints the two wall times side by side, their
ratio and the worst relative difference between predicted and solved impacts.

    .venv/bin/python benchmarks/bench_ch4_scaling.py [--ratios 20] [--golfers 10] [--seed 1]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from golfswing.analysis.scaling import predict_swing, relative_differences
from golfswing.params.normalized import NormalizedParams
from golfswing.simulation.normalized import PRECISE, simulate_normalized


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ratios", type=int, default=20, help="random (k1, k2, k) triples")
    parser.add_argument("--golfers", type=int, default=10, help="golfers per triple")
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    rng = np.random.default_rng(args.seed)
    groups = []
    for _ in range(args.ratios):
        k1, k2, k = rng.uniform(1.4, 2.2), rng.uniform(0.04, 0.11), rng.choice([0.0, 0.05])
        golfers = []
        for _ in range(args.golfers):
            m1, a1, g1 = rng.uniform(4, 8), rng.uniform(0.55, 0.75), rng.uniform(60, 160)
            golfers.append(NormalizedParams.golfer(m1, a1, k2 * m1, k1 * a1, g1, float(k)))
        groups.append(golfers)

    start = time.perf_counter()
    solved = [[simulate_normalized(p, tolerances=PRECISE, solve_in="physical") for p in g] for g in groups]
    baseline_s = time.perf_counter() - start

    start = time.perf_counter()
    predicted = []
    for golfers in groups:
        first = simulate_normalized(golfers[0], tolerances=PRECISE)
        predicted.append([predict_swing(first, p) for p in golfers])
    laws_s = time.perf_counter() - start

    worst = max(
        abs(d)
        for sg, pg in zip(solved, predicted)
        for s, p in zip(sg, pg)
        for d in relative_differences(p.impact, s.impact).values()
    )
    n = args.ratios * args.golfers
    print(f"{n} golfers in {args.ratios} groups of equal (k1, k2, k), rtol = atol = 1e-12")
    print(f"{'':28}{'wall time (s)':>14}{'per golfer (ms)':>17}")
    print(f"{'baseline: solve each (SI)':28}{baseline_s:14.3f}{1e3 * baseline_s / n:17.3f}")
    print(f"{'laws: one solve per group':28}{laws_s:14.3f}{1e3 * laws_s / n:17.3f}")
    print(f"speed-up {baseline_s / laws_s:.1f}x; worst relative difference predicted vs solved {worst:.1e}")


if __name__ == "__main__":
    main()
