"""Physics benchmark: steady-state gait evaluations per second, side by side with the thesis's
literal method (the 6n-3 system at every step, adaptive RK45), for both ways to the steady
state: the periodic-orbit solver (cold, and warm-started from a nearby gait as within an
optimization run; cold at 64 steps; and, for comparison, the solver before the monodromy
Jacobian, "today" in the results, and the previous solver, before the stage geometry:
benchmarks/baseline_solver.py) and the thesis's 1 % rule from rest.

    .venv/bin/python benchmarks/physics_bench.py [--gaits 2000] [--out benchmarks/results/physics.json]
    .venv/bin/python benchmarks/physics_bench.py --quick     # 200 gaits, 2 literal: a smoke run

The >= 3000x target is measured by the full run (2000 gaits, 4 literal ones); --quick writes
its own file and says so. Everything is measured in one run on the same random spline-A gaits,
so the ratios are fair on a noisy machine. A batch's cost is its marginal cost per gait,
(t(N) - t(N/10)) / (0.9 N), each time the best of a few rounds that take every solver in
turn, so fixed per-call costs do not flatter or hurt and a burst of load hits all of them.
Periods per gait (in periods of 64 steps: the cycles column times steps/64, a period with
the tangent counted as TANGENT_COST, itself measured here) are the machine-independent figure.
Accuracy is judged against the literal method's own converged limit cycle (reference.py), and
how far the default moves each metric from today's solver over all the gaits is tabulated.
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
from baseline_solver import (  # the script's directory
    BASELINE_COMMIT,
    BASELINE_SETTINGS,
    PREVIOUS_COMMIT,
    baseline,
)

from swimmer_ros import __version__
from swimmer_ros.gaits import SplineA
from swimmer_ros.physics import _kernel, _periodic
from swimmer_ros.physics.evaluate import STEADY_COLUMNS, SimSettings, limit_cycles
from swimmer_ros.physics.params import SwimmerParams
from swimmer_ros.physics.reference import limit_cycle_reference, steady_state_reference

TARGETS = {"speedup": 3000, "speed_rel_diff": 1e-3, "power_rel_diff": 5e-3}
_CYCLES = STEADY_COLUMNS.index("cycles")
MOVING = 0.05   # [m/s] a slower crawl's relative speed is a small difference, reported apart
_MOVED = ("speed", "power_abs", "power_net", "te_abs", "te_net")


def _periods(rows: np.ndarray, settings: SimSettings) -> float:
    """Mean cost a gait in periods of 64 steps."""
    return float(rows[:, _CYCLES].mean() * settings.steps_per_cycle / 64)


def _tangent_cost(coefs: list, params: SwimmerParams, steps: int, repeats: int = 200) -> float:
    """Wall time of a period with the tangent over a plain one (the same gaits, interleaved)."""
    p = params.as_kernel_array()
    spent = np.zeros(2)
    for c in coefs:
        dt = c.period / steps
        table = _periodic._gait_table(c.amplitude, c.phase, c.offset, c.omega, p, dt, steps)
        W = np.empty((c.n_joints + 1, _kernel.N_WORK))
        rec = np.empty((steps + 1, _kernel.N_REC))
        jpow = np.empty((steps + 1, c.n_joints))
        z, g = np.array([0.3, 0.0, 0.3]), np.empty(3)
        for i, M in enumerate((_periodic.NO_MONODROMY, np.empty((3, 3)))):
            _periodic._period_map(z, table, dt, p, W, g, False, rec, jpow, M)
            t0 = time.perf_counter()
            for _ in range(repeats):
                _periodic._period_map(z, table, dt, p, W, g, False, rec, jpow, M)
            spent[i] += time.perf_counter() - t0
    return float(spent[1] / spent[0])


def _moved(rows: np.ndarray, before: np.ndarray, moving: np.ndarray) -> dict:
    """How far each metric moved from ``before``, relative: median, 99th percentile, worst, of
    every gait and of those faster than MOVING."""
    out = {}
    for name in _MOVED:
        i = STEADY_COLUMNS.index(name)
        d = np.abs(rows[:, i] / before[:, i] - 1)
        out[name] = {"median": float(np.median(d)), "p99": float(np.quantile(d, 0.99)),
                     "max": float(d.max()), "max_moving": float(d[moving].max())}
    return out


def _gaits(n: int, seed: int) -> list[SplineA]:
    """Random spline-A gaits from the thesis's bounds (amplitudes kept moderate)."""
    rng = np.random.default_rng(seed)
    return [SplineA(nodes=rng.uniform(0.02, 0.6, 5), wavelength=rng.uniform(0.6, 2.0),
                    period=rng.uniform(1.0, 2.0)) for _ in range(n)]


def _neighbours(gaits: list[SplineA], seed: int) -> list[SplineA]:
    """Each gait moved a little (1 % of its values), as a particle between two iterations."""
    rng = np.random.default_rng(seed + 1)
    return [SplineA(nodes=np.clip(np.array(g.nodes) * (1 + 0.01 * rng.normal(size=5)), 0.0, 1.5),
                    wavelength=g.wavelength * (1 + 0.01 * rng.normal()),
                    period=float(np.clip(g.period * (1 + 0.01 * rng.normal()), 1.0, 5.0)))
            for g in gaits]


_CLOCKS = (time.perf_counter, time.process_time)


def _marginal(jobs: dict, n: int, rounds: int = 3) -> tuple[dict[str, float], dict[str, float]]:
    """Marginal seconds per gait of each fn(k) (evaluates the first k gaits) between n/10 and
    n, best of ``rounds``, in wall time and in CPU time of this process (all its threads:
    under load it leaves out the time spent waiting for a core); every round times every
    job, so load bursts are shared."""
    sizes = (n, n // 10)
    best = {label: np.full((2, 2), np.inf) for label in jobs}
    for _ in range(rounds):
        for label, fn in jobs.items():
            for i, k in enumerate(sizes):
                t0 = [clock() for clock in _CLOCKS]
                fn(k)
                for c, clock in enumerate(_CLOCKS):
                    best[label][c, i] = min(best[label][c, i], clock() - t0[c])
    return tuple({label: (b[c, 0] - b[c, 1]) / (sizes[0] - sizes[1]) for label, b in best.items()}
                 for c in range(len(_CLOCKS)))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=None,
                    help="default benchmarks/results/physics.json (physics_quick.json with --quick)")
    ap.add_argument("--gaits", type=int, default=None, help="default 2000 (200 with --quick)")
    ap.add_argument("--baseline-gaits", type=int, default=None, help="default 4 (2 with --quick)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--quick", action="store_true",
                    help="a smoke run: fewer gaits; not the targets' methodology")
    args = ap.parse_args()
    args.gaits = args.gaits or (200 if args.quick else 2000)
    args.baseline_gaits = args.baseline_gaits or (2 if args.quick else 4)
    args.out = args.out or f"benchmarks/results/physics{'_quick' if args.quick else ''}.json"

    params = SwimmerParams()
    modes = {"periodic": SimSettings(), "periodic_64": SimSettings(steps_per_cycle=64),
             "thesis": SimSettings(steady="thesis")}
    gaits = _gaits(args.gaits, args.seed)
    coefs = [g.coefficients(params) for g in gaits]
    moved = [g.coefficients(params) for g in _neighbours(gaits, args.seed)]
    for settings in modes.values():
        limit_cycles(coefs[:2], params, settings)          # compile outside the timings
    with baseline():
        limit_cycles(coefs[:2], params, BASELINE_SETTINGS)
    with baseline(PREVIOUS_COMMIT):
        limit_cycles(coefs[:2], params, modes["periodic"])
    load_before = os.getloadavg()
    tangent_cost = _tangent_cost(coefs[:20], params, modes["periodic"].steps_per_cycle)

    def today(k: int, gaits: list = coefs, start: np.ndarray | None = None):
        with baseline():
            return limit_cycles(gaits[:k], params, BASELINE_SETTINGS,
                                None if start is None else start[:k])

    def previous(k: int):
        with baseline(PREVIOUS_COMMIT):
            return limit_cycles(coefs[:k], params, modes["periodic"])

    rows, cycles = limit_cycles(coefs, params, modes["periodic"])
    previous_rows = previous(len(coefs))[0]
    rows_64 = limit_cycles(coefs, params, modes["periodic_64"])[0]
    today_rows, today_cycles = today(len(coefs))
    thesis_rows = limit_cycles(coefs, params, modes["thesis"])[0]
    warm_rows = limit_cycles(moved, params, modes["periodic"], cycles)[0]
    today_warm_rows = today(len(coefs), moved, today_cycles)[0]
    cost, cpu_cost = _marginal({
        "periodic_cold": lambda k: limit_cycles(coefs[:k], params, modes["periodic"]),
        "periodic_warm": lambda k: limit_cycles(moved[:k], params, modes["periodic"], cycles[:k]),
        "periodic_cold_64_steps": lambda k: limit_cycles(coefs[:k], params,
                                                         modes["periodic_64"]),
        "today_cold": today,
        "today_warm": lambda k: today(k, moved, today_cycles),
        "previous_cold": previous,
        "thesis": lambda k: limit_cycles(coefs[:k], params, modes["thesis"]),
    }, len(coefs))
    periods = {"periodic_cold": _periods(rows, modes["periodic"]),
               "periodic_warm": _periods(warm_rows, modes["periodic"]),
               "periodic_cold_64_steps": _periods(rows_64, modes["periodic_64"]),
               "today_cold": _periods(today_rows, BASELINE_SETTINGS),
               "today_warm": _periods(today_warm_rows, BASELINE_SETTINGS),
               "previous_cold": _periods(previous_rows, modes["periodic"]),
               "thesis": _periods(thesis_rows, modes["thesis"])}
    moving = today_rows[:, 0] > MOVING

    base = []
    for g, c, row, cycle, thesis in zip(gaits, coefs, rows, cycles, thesis_rows):
        if len(base) == args.baseline_gaits:
            break
        t0, c0 = time.perf_counter(), time.process_time()
        literal = steady_state_reference(c, params, tol=0.01, rtol=1e-6, atol=1e-9)
        wall, cpu = time.perf_counter() - t0, time.process_time() - c0
        # The literal method's own limit cycle, iterated from the kernel's z until it closes.
        orbit = limit_cycle_reference(c, params, start=cycle[:3], tol=1e-7, rtol=1e-8, atol=1e-11)
        ref = np.array([orbit["speed"], orbit["power_abs"], orbit["power_net"]])
        base.append({"gait": g.to_dict(), "literal_thesis_rule_s": wall,
                     "literal_thesis_rule_cpu_s": cpu, "nfev": literal["nfev"],
                     "literal_cycles": literal["cycles"], "literal_orbit_cycles": orbit["cycles"],
                     "periodic_rel_diff": (np.abs(row[:3] / ref - 1)).tolist(),
                     "thesis_rule_rel_diff": (np.abs(thesis[:3] / ref - 1)).tolist(),
                     "literal_thesis_rule_rel_diff": (np.abs(
                         np.array([literal["speed"], literal["power_abs"], literal["power_net"]])
                         / ref - 1)).tolist()})
    literal_s = float(np.mean([b["literal_thesis_rule_s"] for b in base]))
    literal_cpu_s = float(np.mean([b["literal_thesis_rule_cpu_s"] for b in base]))
    diffs = np.array([b["periodic_rel_diff"] for b in base])
    thesis_gap = (thesis_rows[:, 0] / rows[:, 0] - 1)
    result = {
        "swimmer_ros": __version__, "machine": platform.machine(), "cpus": os.cpu_count(),
        "numba_threads": numba.config.NUMBA_NUM_THREADS,
        "load_average_before": load_before, "load_average_after": os.getloadavg(),
        "mode": "quick" if args.quick else "full",
        "settings": {"steps_per_cycle": modes["periodic"].steps_per_cycle,
                     "coarse_steps": modes["periodic"].coarse_steps,
                     "orbit_tol": modes["periodic"].orbit_tol, "thesis_tol": modes["thesis"].tol,
                     "coarse_tol": _periodic.COARSE_TOL,
                     "today": {"commit": BASELINE_COMMIT,
                               "steps_per_cycle": BASELINE_SETTINGS.steps_per_cycle,
                               "jacobian": "forward differences of the coarse period map",
                               "coarse_tol": 1e-2, "power_abs": "trapezoid rule"},
                     "previous": {"commit": PREVIOUS_COMMIT, "settings": "today's defaults",
                                  "right_hand_side": "every link's kinematics and the mass "
                                                     "matrix rebuilt at every stage"}},
        "tangent_cost": {"assumed": _periodic.TANGENT_COST, "measured": tangent_cost},
        "gaits": len(coefs),
        "ms_per_gait": {k: 1e3 * v for k, v in cost.items()},
        "cpu_ms_per_gait": {k: 1e3 * v for k, v in cpu_cost.items()},
        "periods_per_gait_of_64_steps": periods,
        "status_counts": {k: np.bincount(r[:, STEADY_COLUMNS.index("status")].astype(int),
                                         minlength=4).tolist()
                          for k, r in (("periodic_cold", rows), ("periodic_warm", warm_rows),
                                       ("periodic_cold_64_steps", rows_64),
                                       ("today_cold", today_rows), ("thesis", thesis_rows))},
        "moved_from_today": {"moving_means_faster_than_m_s": MOVING,
                             "gaits_moving": int(moving.sum()),
                             "default": _moved(rows, today_rows, moving),
                             "at_64_steps": _moved(rows_64, today_rows, moving)},
        "moved_from_previous": _moved(rows, previous_rows, moving),
        "thesis_rule_speed_vs_orbit": {"mean": float(thesis_gap.mean()),
                                       "min": float(thesis_gap.min())},
        "baseline": {"method": "6n-3 system + scipy RK45 rtol 1e-6 atol 1e-9, thesis 1 % rule",
                     "accuracy_reference": "6n-3 system + RK45 rtol 1e-8, iterated to its own "
                                           "limit cycle (change < 1e-7)",
                     "gaits": base, "s_per_gait": literal_s, "cpu_s_per_gait": literal_cpu_s},
        "speedup_vs_literal": {k: literal_s / v for k, v in cost.items()},
        "cpu_speedup_vs_literal": {k: literal_cpu_s / v for k, v in cpu_cost.items()},
        "max_speed_rel_diff": float(diffs[:, 0].max()),
        "max_power_abs_rel_diff": float(diffs[:, 1].max()),
        "max_power_net_rel_diff": float(diffs[:, 2].max()),
        "targets": TARGETS,
    }
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=2) + "\n")
    for k in cost:
        print(f"{k:22s}: {1e3 * cost[k]:.3f} ms/gait marginal over {len(coefs)} gaits, "
              f"{periods[k]:.2f} periods, {result['speedup_vs_literal'][k]:.0f}x the literal "
              f"method (CPU time: {1e3 * cpu_cost[k]:.3f} ms, "
              f"{result['cpu_speedup_vs_literal'][k]:.0f}x)")
    print(f"literal 6n-3 + RK45 (1 % rule): {literal_s:.3f} s/gait ({literal_cpu_s:.3f} s CPU)")
    print(f"periodic vs the literal limit cycle: speed {result['max_speed_rel_diff']:.2e}, power_abs "
          f"{result['max_power_abs_rel_diff']:.2e}, power_net {result['max_power_net_rel_diff']:.2e} "
          f"(targets {TARGETS['speed_rel_diff']:g} / {TARGETS['power_rel_diff']:g})")
    print(f"thesis rule vs the orbit, speed: mean {thesis_gap.mean():+.2%}, worst {thesis_gap.min():+.2%}")
    for label, table in result["moved_from_today"].items():
        if isinstance(table, dict):
            print(f"moved from today's solver ({label}): " + "; ".join(
                f"{k} median {v['median']:.1e} p99 {v['p99']:.1e} worst {v['max']:.1e} "
                f"(> {MOVING} m/s {v['max_moving']:.1e})" for k, v in table.items()))
    worst = max(v["max"] for v in result["moved_from_previous"].values())
    print(f"moved from the previous solver (same settings): at most {worst:.1e} relative")
    print(f"a period with the tangent costs {tangent_cost:.2f} plain ones "
          f"(counted as {_periodic.TANGENT_COST})")
    verdict = "met" if result["speedup_vs_literal"]["periodic_cold"] >= TARGETS["speedup"] else "missed"
    print(f"target >= {TARGETS['speedup']}x (cold, the default): {verdict}"
          + (" (quick run: not the target's methodology)" if args.quick else ""))
    print(f"load average {load_before[0]:.2f} -> {os.getloadavg()[0]:.2f}; written to {out}")


if __name__ == "__main__":
    main()
