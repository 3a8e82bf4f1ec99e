"""Physics benchmark: steady-state gait evaluations per second, batched and single, side by side
with the thesis's literal method (the 6n-3 system at every step, adaptive RK45).

    .venv/bin/python benchmarks/physics_bench.py [--out benchmarks/results/physics.json]

Everything is measured in one run on the same gaits, so the ratios are fair on a
noisy machine; each timing is the best of a few repeats.
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import time
from pathlib import Path

import numba
import numpy as np

from swimmer_ros import __version__
from swimmer_ros.gaits import SplineA
from swimmer_ros.physics.evaluate import SimSettings, steady_state
from swimmer_ros.physics.params import SwimmerParams
from swimmer_ros.physics.reference import steady_state_reference


def _gaits(n: int, seed: int) -> list[SplineA]:
    """Random spline-A gaits from the thesis's bounds (amplitudes kept moderate)."""
    rng = np.random.default_rng(seed)
    return [SplineA(nodes=rng.uniform(0.02, 0.6, 5), wavelength=rng.uniform(0.6, 2.0),
                    period=rng.uniform(1.0, 2.0)) for _ in range(n)]


def _best_time(fn, repeats: int) -> float:
    best = np.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="benchmarks/results/physics.json")
    ap.add_argument("--batch", type=int, default=200)
    ap.add_argument("--baseline-gaits", type=int, default=4)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()

    params, settings = SwimmerParams(), SimSettings()
    gaits = _gaits(args.batch, args.seed)
    coefs = [g.coefficients(params) for g in gaits]
    steady_state(coefs[:2], params, settings)          # compile outside the timings

    batch_s = _best_time(lambda: steady_state(coefs, params, settings), 3)
    batch = steady_state(coefs, params, settings)
    singles = coefs[:20]
    single_s = _best_time(lambda: [steady_state([c], params, settings) for c in singles], 2)

    base = []
    for g, c, row in zip(gaits, coefs, batch):
        if len(base) == args.baseline_gaits:
            break
        t0 = time.perf_counter()
        ref = steady_state_reference(c, params, tol=settings.tol, rtol=1e-6, atol=1e-9)
        wall = time.perf_counter() - t0
        base.append({"gait": g.to_dict(), "wall_s": wall, "nfev": ref["nfev"],
                     "cycles_ref": ref["cycles"], "cycles_fast": int(row[-1]),
                     "speed_rel_diff": abs(row[0] - ref["speed"]) / ref["speed"],
                     "power_abs_rel_diff": abs(row[1] - ref["power_abs"]) / ref["power_abs"],
                     "power_net_rel_diff": abs(row[2] - ref["power_net"]) / abs(ref["power_net"])})
    base_per_gait = float(np.mean([b["wall_s"] for b in base]))
    per_gait_batch = batch_s / len(coefs)
    per_gait_single = single_s / len(singles)
    result = {
        "swimmer_ros": __version__, "machine": platform.machine(), "cpus": os.cpu_count(),
        "numba_threads": numba.config.NUMBA_NUM_THREADS,
        "settings": {"steps_per_cycle": settings.steps_per_cycle, "tol": settings.tol},
        "batch_size": len(coefs),
        "mean_cycles_to_steady": float(batch[:, -1].mean()),
        "batched_ms_per_gait": 1e3 * per_gait_batch,
        "batched_gaits_per_s": 1.0 / per_gait_batch,
        "single_ms_per_gait": 1e3 * per_gait_single,
        "single_gaits_per_s": 1.0 / per_gait_single,
        "baseline": {"method": "6n-3 system + scipy RK45 rtol 1e-6 atol 1e-9", "gaits": base,
                     "s_per_gait": base_per_gait},
        "speedup_batched_vs_baseline": base_per_gait / per_gait_batch,
        "speedup_single_vs_baseline": base_per_gait / per_gait_single,
        "max_speed_rel_diff": max(b["speed_rel_diff"] for b in base),
        "max_power_abs_rel_diff": max(b["power_abs_rel_diff"] for b in base),
        "max_power_net_rel_diff": max(b["power_net_rel_diff"] for b in base),
        "targets": {"speedup": 1000, "speed_rel_diff": 1e-3, "power_rel_diff": 5e-3},
    }
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=2) + "\n")
    print(f"batched: {result['batched_ms_per_gait']:.3f} ms/gait ({result['batched_gaits_per_s']:.0f}/s, "
          f"{len(coefs)} gaits, {result['mean_cycles_to_steady']:.1f} cycles on average)")
    print(f"single : {result['single_ms_per_gait']:.3f} ms/gait")
    print(f"literal 6n-3 + RK45: {base_per_gait:.3f} s/gait")
    print(f"speed-up batched {result['speedup_batched_vs_baseline']:.0f}x, single "
          f"{result['speedup_single_vs_baseline']:.0f}x")
    print(f"max differences vs literal: speed {result['max_speed_rel_diff']:.2e}, power_abs "
          f"{result['max_power_abs_rel_diff']:.2e}, power_net {result['max_power_net_rel_diff']:.2e}")
    print(f"written to {out}")


if __name__ == "__main__":
    main()
