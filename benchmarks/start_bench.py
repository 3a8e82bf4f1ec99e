"""Benchmark: the efficiency study's start, "known" (random plus known gaits) against the
thesis's "random", side by side: same specs and seeds, spline-A PSO at the given speeds and
work modes, each run resumable in OUT/<start>/<work>_v<speed>_s<seed>/.

The known gaits come from finished runs under --studies (acceleration/ and efficiency/, as
``studies.known_start`` reads them).

    .venv/bin/python benchmarks/start_bench.py --speeds 1.0 --works absolute,net \
        --seeds 1,2,3 [--population 200] [--iterations 600] [--studies studies] \
        [--out out/start_bench] [--json benchmarks/results/start.json]
"""
from __future__ import annotations

import argparse
import json
import os
import time
from pathlib import Path

from swimmer_ros import __version__
from swimmer_ros.gait_optimization.runs import RunSpec, optimize
from swimmer_ros.gait_optimization.studies import STARTS, starting


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--speeds", default="1.0")
    p.add_argument("--works", default="absolute,net")
    p.add_argument("--seeds", default="1,2,3")
    p.add_argument("--population", type=int, default=200)
    p.add_argument("--iterations", type=int, default=600)
    p.add_argument("--studies", default="studies")
    p.add_argument("--out", default="out/start_bench")
    p.add_argument("--json", default=str(Path(__file__).parent / "results" / "start.json"))
    args = p.parse_args()
    rows = []
    for speed in (float(v) for v in args.speeds.split(",")):
        for work in args.works.split(","):
            for seed in (int(v) for v in args.seeds.split(",")):
                for start in STARTS:
                    spec = RunSpec("efficiency", "spline-a", "pso", speed, work, args.population,
                                   args.iterations, seed)
                    directory = Path(args.out) / start / f"{work}_v{speed:.2f}_s{seed}"
                    spec = starting(spec, directory, args.studies, start)
                    begun = time.perf_counter()
                    doc = optimize(spec, directory, command="benchmarks/start_bench.py",
                                   resume=True)
                    steady = doc["metrics"]["steady"]
                    row = {"speed": speed, "work": work, "seed": seed, "start": start,
                           "known_points": len(spec.start), "fitness": doc["best_fitness"],
                           "reached": steady["speed"], "power_abs": steady["power_abs"],
                           "power_net": steady["power_net"],
                           "wavelength": doc["gait"]["wavelength"],
                           "frequency": steady["frequency"], "problem": doc["problem"],
                           "compute_seconds": doc["provenance"]["compute_seconds"],
                           "wall_seconds": round(time.perf_counter() - begun, 1)}
                    rows.append(row)
                    print(f"v={speed:.2f} {work:8s} seed {seed} {start:6s}: fitness "
                          f"{row['fitness']:.5g}, {row['reached']:.4f} m/s, P_abs "
                          f"{row['power_abs']:.2f} W, P_net {row['power_net']:.2f} W, lambda "
                          f"{row['wavelength']:.3f} m, {row['compute_seconds']:.0f} s", flush=True)
    result = {"benchmark": "start", "swimmer_ros_version": __version__,
              "population": args.population, "iterations": args.iterations,
              "load_average": os.getloadavg(), "runs": rows}
    Path(args.json).write_text(json.dumps(result, indent=1) + "\n")
    print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
