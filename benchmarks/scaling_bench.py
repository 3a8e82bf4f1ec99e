"""Scaling benchmark: how the physics cost grows with the link count (5, 10, 20, 40 links).

    .venv/bin/python benchmarks/scaling_bench.py [--gaits 400] [--out benchmarks/results/scaling.json]

For each link count, on a 1 m body (links of 1/n m, the thesis's cross-section), in one run:

- one steady-state evaluation (periodic-orbit solver, cold, as an optimizer's first
  iteration): marginal cost per gait, (t(N) - t(N/10)) / (0.9 N), best of three, on the same
  random spline-A gaits for every link count (a spline over the body coordinate fits any
  count), as physics_bench.py measures; also the periods it integrated, so a change in cost
  per period is told apart from a change in how soon the orbit closes;
- the plant node's physics per control period (in process, best of 200): what its timer
  runs every 1 / publish_rate = 50 ms of simulated time: the trajectory follower's joint
  motion and 10 RK4 steps of 5 ms (``Swimmer.advance``), as ros_bench.py's
  ``plant_physics_chunk``; the rest of the node's CPU is rclpy and DDS, which do not grow
  with the link count beyond the message size;
- the gait generator node's trajectory for the same control period (plain Python, its
  default), which the link count also lengthens.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import platform
import time
from pathlib import Path

import numba
import numpy as np

from swimmer_ros import __version__
from swimmer_ros.control.trajectory import Trajectory, TrajectoryFollower
from swimmer_ros.gaits import SplineA
from swimmer_ros.physics.evaluate import STEADY_COLUMNS, SimSettings, limit_cycles
from swimmer_ros.physics.params import SwimmerParams
from swimmer_ros.physics.simulator import Swimmer

LINK_COUNTS = (5, 10, 20, 40)
_CYCLES = STEADY_COLUMNS.index("cycles")
_PUBLISH_PERIOD, _STEP = 0.05, 0.005   # [s] the plant's defaults (config/nodes.yaml)


def _gaits(n: int, seed: int) -> list[SplineA]:
    rng = np.random.default_rng(seed)
    return [SplineA(nodes=rng.uniform(0.02, 0.6, 5), wavelength=rng.uniform(0.6, 2.0),
                    period=rng.uniform(1.0, 2.0)) for _ in range(n)]


def _best_time(fn, repeats: int) -> float:
    best = math.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def _marginal(fn, n: int, repeats: int = 3) -> float:
    small = n // 10
    return (_best_time(lambda: fn(n), repeats) - _best_time(lambda: fn(small), repeats)) / (n - small)


def _control_period(params: SwimmerParams, gait: SplineA) -> dict[str, float]:
    """Best-of-200 microseconds of the plant's physics chunk and of the gait generator's
    trajectory (0.6 s horizon, 50 ms points, as the node's defaults) for one control period."""
    coef = gait.coefficients(params)

    def motion(times: np.ndarray) -> np.ndarray:
        return np.stack([coef.joints(t) for t in np.atleast_1d(times)])

    follower = TrajectoryFollower(params.n_joints)
    swimmer = Swimmer(params)
    best = {"plant_physics_chunk": math.inf, "gait_trajectory": math.inf}
    for _ in range(200):
        t0 = time.perf_counter()
        trajectory = Trajectory.from_motion(motion, swimmer.t, 0.6, 0.05, include_start=False)
        t1 = time.perf_counter()
        follower.set_trajectory(trajectory, swimmer.t)
        t2 = time.perf_counter()
        swimmer.advance(_STEP, int(round(_PUBLISH_PERIOD / _STEP)), follower.sample)
        t3 = time.perf_counter()
        best["gait_trajectory"] = min(best["gait_trajectory"], t1 - t0)
        best["plant_physics_chunk"] = min(best["plant_physics_chunk"], t3 - t2)
    return {k: round(1e6 * v, 1) for k, v in best.items()}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="benchmarks/results/scaling.json")
    ap.add_argument("--gaits", type=int, default=400)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()

    gaits = _gaits(args.gaits, args.seed)
    settings = SimSettings()
    bodies = {n: SwimmerParams(n_links=n, link_length=1.0 / n) for n in LINK_COUNTS}
    coefs = {n: [g.coefficients(p) for g in gaits] for n, p in bodies.items()}
    for n in LINK_COUNTS:
        limit_cycles(coefs[n][:2], bodies[n], settings)   # compile outside the timings
        _control_period(bodies[n], gaits[0])
    load_before = os.getloadavg()
    rows = {}
    for n in LINK_COUNTS:
        cost = _marginal(lambda k, n=n: limit_cycles(coefs[n][:k], bodies[n], settings),
                         len(gaits))
        steady = limit_cycles(coefs[n], bodies[n], settings)[0]
        periods = float(steady[:, _CYCLES].mean())
        rows[n] = {"ms_per_evaluation": round(1e3 * cost, 4), "periods_per_evaluation":
                   round(periods, 3), "us_per_period": round(1e6 * cost / periods, 2),
                   **_control_period(bodies[n], gaits[0])}
        print(f"{n:3d} links: {1e3 * cost:.3f} ms/evaluation ({periods:.2f} periods, "
              f"{1e6 * cost / periods:.1f} us/period); plant physics per 50 ms control period "
              f"{rows[n]['plant_physics_chunk']:.0f} us, gait trajectory "
              f"{rows[n]['gait_trajectory']:.0f} us", flush=True)
    ref = rows[10]
    result = {
        "swimmer_ros": __version__, "machine": platform.machine(), "cpus": os.cpu_count(),
        "numba_threads": numba.config.NUMBA_NUM_THREADS,
        "load_average_before": load_before, "load_average_after": os.getloadavg(),
        "body": "1 m, links of 1/n m, thesis cross-section and fluid",
        "gaits": len(gaits), "steps_per_cycle": settings.steps_per_cycle,
        "plant": {"publish_period_s": _PUBLISH_PERIOD, "step_size_s": _STEP},
        "by_links": {str(n): r for n, r in rows.items()},
        "relative_to_10_links": {str(n): {k: round(r[k] / ref[k], 2) for k in
                                          ("ms_per_evaluation", "us_per_period",
                                           "plant_physics_chunk", "gait_trajectory")}
                                 for n, r in rows.items()},
    }
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=2) + "\n")
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
