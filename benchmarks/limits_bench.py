"""Benchmark: the joint-angle limit against the thesis's way (no limit), side by side: PSO
on the thesis's exponential gait (bounds 3.3, the algorithm study's space) at 0.3 and
0.7 m/s, same seed and budget, and how much of that box the limit refuses.

    .venv/bin/python benchmarks/limits_bench.py [--population 100] [--iterations 300]
        [--out benchmarks/results/limits.json]
"""
from __future__ import annotations

import argparse
import json
import os
import time
from pathlib import Path

import numpy as np

from swimmer_ros import __version__
from swimmer_ros.gait_optimization.objectives import EfficiencyObjective
from swimmer_ros.optimizers import make_optimizer, run
from swimmer_ros.physics.limits import THESIS_LIMITS, JointLimits, peak_joint_angles

LIMITS = {"max_joint_angle 2 rad": JointLimits(), "none (thesis)": THESIS_LIMITS}


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--population", type=int, default=100)
    p.add_argument("--iterations", type=int, default=300)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--out", default=str(Path(__file__).parent / "results" / "limits.json"))
    args = p.parse_args()
    space = EfficiencyObjective("exponential", 0.3).space
    x = space.bounds.low + np.random.default_rng(0).random((2000, space.bounds.dims)) * space.bounds.span
    peaks = peak_joint_angles(space.coefficients(x, EfficiencyObjective("exponential", 0.3).params))
    refused = int(np.count_nonzero(peaks > JointLimits().max_joint_angle))
    print(f"random gaits of the exponential box beyond 2 rad: {refused} of 2000")
    runs = []
    for speed in (0.3, 0.7):
        for label, limits in LIMITS.items():
            objective = EfficiencyObjective("exponential", speed, limits=limits)
            optimizer = make_optimizer("pso", space.bounds, population=args.population,
                                       seed=args.seed)
            start = time.perf_counter()
            result = run(optimizer, objective, args.iterations)
            seconds = time.perf_counter() - start
            best = result.best_x[None, :]
            runs.append({"desired_speed": speed, "limit": label,
                         "best_fitness": result.best_fitness, "best_x": result.best_x.tolist(),
                         "speed": float(objective.details(best)[0][0]),
                         "peak_joint_angle": float(peak_joint_angles(
                             space.coefficients(best, objective.params))[0]),
                         "seconds": seconds})
            r = runs[-1]
            print(f"{speed} m/s, {label:22s}: fitness {r['best_fitness']:.6g}, speed "
                  f"{r['speed']:.5f} m/s, peak joint angle {r['peak_joint_angle']:.3f} rad, "
                  f"{seconds:.0f} s", flush=True)
    doc = {"benchmark": "limits", "swimmer_ros_version": __version__, "load": os.getloadavg(),
           "population": args.population, "iterations": args.iterations, "seed": args.seed,
           "random_exponential_gaits_beyond_2_rad": {"refused": refused, "of": 2000},
           "runs": runs}
    Path(args.out).write_text(json.dumps(doc, indent=1))
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
