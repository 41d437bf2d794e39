"""The flexible optimizer's NLP derivatives: interval by interval against CasADi's own, MX and expanded.

One transcription of the flexible driver's problem (2 modes; ``--kinetic-energy``, default full) on a first
mesh of ``--intervals`` free intervals, built three ways (golfswing.simulation.collocation.SolverOptions):

- structured: MX, each interval's Jacobian and Hessian derived once in SX and assembled (the default of the
  flexible problem's MX meshes);
- casadi-mx: MX, CasADi's own derivatives of the mapped interval function (the baseline);
- expanded: the whole NLP expanded to SX (what the flexible problem does up to 128 first and 48 refined
  intervals).

Each is timed to build the solver and to evaluate its constraint Jacobian and Lagrangian Hessian at the NW
swing's point (``--repeat`` times, the best kept); an IPOPT iteration costs about one of each.  The ratios
are printed against casadi-mx.  The matrices are checked to agree first.

    .venv/bin/python benchmarks/bench_collocation_derivatives.py [--intervals N] [--repeat K]
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np

from golfswing.actuation.profiles import parse_torque_spec
from golfswing.actuation.wrist import NaturalRelease
from golfswing.analysis import optimal as op
from golfswing.analysis.optimal_flexible import FlexibleSwingProblem
from golfswing.models.flexible import FlexibleSwingModel
from golfswing.params import load_preset
from golfswing.simulation import collocation as co
from golfswing.simulation.swing import simulate_swing


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--intervals", type=int, default=112, help="free intervals of the mesh")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--kinetic-energy", choices=("full", "second-order"), default="full")
    args = parser.parse_args()
    import casadi

    params = load_preset("driver").with_changes(shaft={"full_kinetic_energy": args.kinetic_energy == "full"})
    model = FlexibleSwingModel(params)
    shoulder = parse_torque_spec(params.setup.shoulder_torque)
    nw = simulate_swing(model, NaturalRelease(), shoulder, "maximum")
    problem = FlexibleSwingProblem(
        params=params, model=model, shoulder=shoulder, wrist_torque_max_Nm=15.0, criterion="maximum"
    )
    structure = problem.first_structure(args.intervals)
    transcribed = problem.transcribed(structure)
    if len(structure) != 2:
        raise SystemExit(f"expected the lock and one free arc, got {len(structure)} arcs")
    guess = op.guess_for(structure, op.Trajectory.of_swing(nw), [nw.release.time_s, nw.impact.time_s])
    ways = {
        "structured": co.SolverOptions(structured_derivatives=True),
        "casadi-mx": co.SolverOptions(),
        "expanded": co.SolverOptions(expand=True),
    }
    rng = np.random.default_rng(1)
    results: dict[str, tuple[float, float, float, np.ndarray, np.ndarray]] = {}
    point: np.ndarray | None = None
    lam_g: np.ndarray | None = None
    for name, options in ways.items():
        started = time.perf_counter()
        transcription = co.Transcription(transcribed, options)
        build = time.perf_counter() - started
        if point is None:
            point = np.asarray(transcription.initial_point(guess))
            lam_g = rng.normal(size=transcription.n_constraints)
        jacobian = transcription.solver.get_function("nlp_jac_g")
        hessian = transcription.solver.get_function("nlp_hess_l")
        best_j = best_h = float("inf")
        for _ in range(args.repeat):
            started = time.perf_counter()
            J = jacobian(point, [])[1]
            best_j = min(best_j, time.perf_counter() - started)
            started = time.perf_counter()
            H = hessian(point, [], 1.0, lam_g)
            best_h = min(best_h, time.perf_counter() - started)
        results[name] = (build, best_j, best_h, np.asarray(casadi.densify(J)), np.asarray(casadi.densify(H)))
    _, _, _, J_ref, H_ref = results["casadi-mx"]
    for name, (_, _, _, J, H) in results.items():
        scale_j, scale_h = np.abs(J_ref).max(), np.abs(np.triu(H_ref)).max()
        assert np.abs(J - J_ref).max() <= 1e-9 * scale_j, name
        assert np.abs(np.triu(H) - np.triu(H_ref)).max() <= 1e-8 * scale_h, name
    load = os.getloadavg()[0]
    print(
        f"flexible driver, 2 modes, {args.kinetic_energy} kinetic energy, {args.intervals} free intervals "
        f"({transcription.n_variables} variables, {transcription.n_constraints} constraints); load {load:.1f}"
    )
    base = results["casadi-mx"]
    print(f"{'way':<12} {'build s':>9} {'jacobian s':>11} {'hessian s':>10} {'J+H vs casadi-mx':>17}")
    for name, (build, j, h, _, _) in results.items():
        print(f"{name:<12} {build:9.2f} {j:11.4f} {h:10.4f} {(base[1] + base[2]) / (j + h):16.1f}x")


if __name__ == "__main__":
    main()
