"""Flexible swings through ``golfswing study``: swings per second beside the per-swing ``simulate`` loop.

Three runs of the same rows, the first golfers of the shipped ``shaft-fitting``
study (11 flexible 2-mode swings per golfer, NW, to the maximum of v_h):

1. the baseline: a plain Python loop of ``golfswing.simulate`` over a sample
   of the rows in this process, one core, extrapolated to every row;
2. ``golfswing study shaft-fitting --out DIR --sample G --workers W --json``
   (local processes, one per core by default), wall time of the whole command;
3. the same study on a Dask cluster of two worker processes on 127.0.0.1
   (``--scheduler``), wall time without the cluster's start-up: the engine's overhead.

It prints the backend the evaluator used for the flexible swings: ``reference``
(the solve_ivp phase machine) until a compiled flexible kernel registers itself,
then that one.  Results of runs 2 and 3 are checked to be identical.

    .venv/bin/python benchmarks/bench_study.py [--swings 1100] [--baseline 40] [--workers 2]

More than 11 000 swings draw more golfers from the same population (the shipped spec has 1000).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import logging
import math
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pandas as pd

from golfswing import simulate
from golfswing.analysis.study import Design, StudyResult, apply_factors, load_spec


def study_command(spec: str, out: Path, golfers: int, *extra: str) -> tuple[float, dict]:
    command = [sys.executable, "-m", "golfswing", "study", spec, "--out", str(out)]
    command += ["--sample", str(golfers), "--json", "--quiet", *extra]
    start = time.perf_counter()
    done = subprocess.run(command, capture_output=True, text=True, check=False)
    wall = time.perf_counter() - start
    if done.returncode != 0:
        raise SystemExit(f"golfswing study failed: {done.stderr}")
    return wall, json.loads(done.stdout)


def population_spec(tmp: Path, golfers: int) -> str:
    """The shipped spec, or (more golfers than its population) the same spec drawing ``golfers`` golfers."""
    spec = load_spec("shaft-fitting")
    if golfers <= spec.samples:
        return "shaft-fitting"
    path = tmp / "shaft-fitting-large.toml"
    path.write_text(dataclasses.replace(spec, samples=golfers).to_toml())
    return str(path)


def baseline_loop(golfers: int, count: int) -> float:
    """Seconds per swing of a plain simulate loop over ``count`` rows spread over the study.

    Each swing does what the study asks of it: ``simulate``, and ``simulate_shot`` where the spec's
    outputs have carry.
    """
    from golfswing.simulation.shot import simulate_shot

    spec = load_spec("shaft-fitting").sampled(golfers)
    design = Design(spec)
    rows = design.rows(0, design.n_rows)
    base = spec.base_params()
    picks = [round(k * (design.n_rows - 1) / max(count - 1, 1)) for k in range(count)]
    params = [apply_factors(base, {n: float(rows[n][k]) for n in design.factor_names}) for k in picks]
    shot = "carry" in spec.outputs
    simulate_shot(simulate(params[0])) if shot else simulate(params[0])  # warm-up: kernel load and compile
    start = time.perf_counter()
    for p in params:
        swing = simulate(p)
        if shot:
            simulate_shot(swing)
    return (time.perf_counter() - start) / len(params)


OVERHEAD_SPEC = """
[study]
name = "engine-overhead"
preset = "lampsa-driver"
design = "grid"
chunk_size = 1

[factors.golfer]
shoulder_torque_Nm = { start = 80.0, stop = 119.5, step = 0.5 }
"""


def engine_overhead(tmp: Path, address: str | None, workers: int) -> tuple[float, float]:
    """(ms per chunk of engine and file work, ms per swing) from 80 one-swing chunks of rigid kernel swings."""
    from golfswing.analysis.study import run_study
    from golfswing.analysis.study.evaluate import evaluate_row

    spec_path = tmp / "overhead.toml"
    spec_path.write_text(OVERHEAD_SPEC)
    spec = load_spec(spec_path)
    base = spec.base_params()
    evaluate_row(spec, base, {"golfer.shoulder_torque_Nm": 100.0})  # warm-up
    start = time.perf_counter()
    for torque in range(80, 120):
        evaluate_row(spec, base, {"golfer.shoulder_torque_Nm": float(torque)})
    per_swing = (time.perf_counter() - start) / 40
    out = tmp / f"overhead-{address is not None}"
    result = run_study(spec, out, scheduler=address, workers=None if address else workers)
    tasks = result.chunks
    return (result.time_s - per_swing * tasks / max(result.engine.workers, 1)) / tasks * 1e3, per_swing * 1e3


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--swings", type=int, default=1100, help="flexible swings in the study (rounded to golfers)")
    parser.add_argument("--baseline", type=int, default=40, help="swings timed in the simulate loop")
    parser.add_argument("--workers", type=int, default=2, help="local worker processes")
    parser.add_argument("--no-dask", action="store_true", help="skip the Dask run")
    options = parser.parse_args()
    logging.getLogger("distributed").setLevel(logging.ERROR)  # the cluster's shutdown chatter
    golfers = max(1, math.ceil(options.swings / 11))
    swings = golfers * 11
    carry = "carry" in load_spec("shaft-fitting").outputs
    print(f"shaft-fitting, first {golfers} golfers x 11 EI = {swings} flexible swings (2 modes, rtol 1e-10)"
          + (", each with its shot (carry)" if carry else ""))  # fmt: skip

    per_swing = baseline_loop(golfers, options.baseline)
    loop_s = per_swing * swings
    print(f"baseline simulate loop, 1 core: {1e3 * per_swing:.1f} ms/swing on {options.baseline} swings "
          f"-> {loop_s:.0f} s extrapolated, {1 / per_swing:.1f} swings/s")  # fmt: skip

    with tempfile.TemporaryDirectory() as tmp:
        local_out = Path(tmp) / "local"
        spec = population_spec(Path(tmp), golfers)
        wall, summary = study_command(spec, local_out, golfers, "--workers", str(options.workers))
        if summary["swings"] != swings:  # the rates below divide by the swings asked for
            raise SystemExit(f"the study ran {summary['swings']} swings, not {swings}")
        backends = ", ".join(f"{k} ({v} swings)" for k, v in summary["backends"].items())
        print(f"evaluator backend: {backends}" + ("  [provisional: reference path]" if "reference" in backends else ""))
        print(f"golfswing study, local, {options.workers} workers: {wall:.1f} s wall (command), "
              f"{summary['time_s']:.1f} s in run_study; {swings / wall:.1f} swings/s; "
              f"ratio to the loop {loop_s / wall:.2f}")  # fmt: skip
        if options.no_dask:
            return
        from distributed import LocalCluster

        start = time.perf_counter()
        with LocalCluster(
            n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None
        ) as cluster:
            up = time.perf_counter() - start
            dask_out = Path(tmp) / "dask"
            dask_wall, dask_summary = study_command(spec, dask_out, golfers, "--scheduler", cluster.scheduler_address)
            local_ms, swing_ms = engine_overhead(Path(tmp), None, options.workers)
            dask_ms, _ = engine_overhead(Path(tmp), cluster.scheduler_address, options.workers)
        print(f"golfswing study, Dask (2 worker processes, cluster start-up {up:.1f} s not counted): "
              f"{dask_wall:.1f} s wall; {swings / dask_wall:.1f} swings/s; ratio to the loop {loop_s / dask_wall:.2f}; "
              f"engine overhead vs local {dask_wall / wall - 1:+.1%}")  # fmt: skip
        same = StudyResult.load(local_out).to_pandas().equals(StudyResult.load(dask_out).to_pandas())
        pd.testing.assert_frame_equal(StudyResult.load(local_out).to_pandas(), StudyResult.load(dask_out).to_pandas())
        print(f"local and Dask rows identical: {same}; failed swings: {summary['failed']} / {dask_summary['failed']}")
        print(f"engine overhead per chunk (80 one-swing chunks of {swing_ms:.1f} ms rigid kernel swings, "
              f"start-up included): local {local_ms:.1f} ms, Dask {dask_ms:.1f} ms")  # fmt: skip


if __name__ == "__main__":
    main()
