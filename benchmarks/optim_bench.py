"""Benchmark: one full-size efficiency run (thesis Ch. 4.2: 200 particles x 600 iterations,
spline-A gait, one speed), its wall time and evaluations per second, and the best fitness
PSO, GA and CMA-ES reach per evaluation budget on the same problem.

    .venv/bin/python benchmarks/optim_bench.py [--speed 0.5] [--population 200]
        [--iterations 600] [--algorithms pso,ga,cmaes] [--out benchmarks/results/optim.json]

Prints a summary and writes JSON. The thesis took 10-15 hours per run; the target here is
under 3 minutes. The machine's load average is recorded, since other work shares the cores.
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import time
from pathlib import Path

import numpy as np

from swimmer_ros import __version__
from swimmer_ros.optim import run
from swimmer_ros.optimization.runs import RunSpec
from swimmer_ros.optimization.studies import EFFICIENCY_SPEEDS

BUDGET_FRACTIONS = (0.05, 0.1, 0.25, 0.5, 0.75, 1.0)
TARGET_SECONDS = 180.0


def _one(spec: RunSpec) -> dict:
    objective = spec.objective_fn()
    optimizer = spec.optimizer()
    objective(optimizer.ask()[:2])   # compile/load the kernel outside the timing
    start = time.perf_counter()
    result = run(optimizer, objective, spec.iterations)
    seconds = time.perf_counter() - start
    best = np.asarray(result.history.best_so_far)
    evals = np.asarray(result.history.evaluations)
    per_budget = {}
    for fraction in BUDGET_FRACTIONS:
        k = int(np.searchsorted(evals, fraction * evals[-1]))
        per_budget[str(int(evals[min(k, evals.size - 1)]))] = float(best[min(k, best.size - 1)])
    steady = objective.details(result.best_x[None, :])[0]
    return {"algorithm": spec.algorithm, "seconds": seconds, "evaluations": result.evaluations,
            "evaluations_per_second": result.evaluations / seconds,
            "best_fitness": result.best_fitness, "best_fitness_per_evaluations": per_budget,
            "best_speed": float(steady[0]), "best_x": result.best_x.tolist()}


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--speed", type=float, default=0.5, choices=EFFICIENCY_SPEEDS)
    p.add_argument("--population", type=int, default=200)
    p.add_argument("--iterations", type=int, default=600)
    p.add_argument("--algorithms", default="pso,ga,cmaes")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--out", default=str(Path(__file__).parent / "results" / "optim.json"))
    args = p.parse_args()
    load_before = os.getloadavg()
    runs = []
    for algorithm in args.algorithms.split(","):
        spec = RunSpec("efficiency", "spline-a", algorithm, args.speed, "absolute",
                       args.population, args.iterations, args.seed)
        row = _one(spec)
        runs.append(row)
        print(f"{algorithm:6s} {row['seconds']:7.1f} s  {row['evaluations_per_second']:7.0f} evals/s  "
              f"best {row['best_fitness']:.6g}  (target < {TARGET_SECONDS:.0f} s: "
              f"{'met' if row['seconds'] < TARGET_SECONDS else 'missed'})", flush=True)
    print("best fitness per evaluation budget:")
    budgets = list(runs[0]["best_fitness_per_evaluations"])
    print("  evaluations " + " ".join(f"{b:>10s}" for b in budgets))
    for row in runs:
        print(f"  {row['algorithm']:11s} " + " ".join(
            f"{v:10.5g}" for v in row["best_fitness_per_evaluations"].values()))
    doc = {"benchmark": "optim", "problem": {"objective": "efficiency", "parameterisation": "spline-a",
                                             "work": "absolute", "desired_speed": args.speed,
                                             "population": args.population,
                                             "iterations": args.iterations, "seed": args.seed},
           "target_seconds": TARGET_SECONDS, "runs": runs,
           "machine": {"cpus": os.cpu_count(), "python": platform.python_version(),
                       "numba_threads": int(os.environ.get("NUMBA_NUM_THREADS", os.cpu_count() or 1)),
                       "load_average_before": load_before, "load_average_after": os.getloadavg()},
           "swimmer_ros_version": __version__}
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(doc, indent=1))
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
