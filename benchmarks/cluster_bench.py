"""Benchmark: one study run in one process, and on a Dask LocalCluster of 2 workers (whole
runs, and population by population), side by side in the same run; and the wall time of
the full thesis study set on N machines projected from the measured per-evaluation cost.

    .venv/bin/python benchmarks/cluster_bench.py [--budget 40x50] [--workers 2]
        [--out benchmarks/results/cluster.json]

The study is the efficiency study (absolute work, 10 speeds) at a small budget; all three
ways must give bit-identical histories (checked). Every address is on 127.0.0.1.

Projection: a machine like this one processes the measured study's evaluations at the
rate the LocalCluster reached run by run. Each run of the full set (default budgets)
weighs its evaluations by its objective's and search space's cost relative to the
measured one (sampled on one population of random in-bounds gaits). On N machines the
wall time is max(total / N, longest run on one worker): a run is never split.
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import tempfile
import time
from collections import defaultdict
from pathlib import Path

import numba
import numpy as np

from swimmer_ros import __version__
from swimmer_ros.gait_optimization.distributed import run_on_cluster
from swimmer_ros.gait_optimization.studies import (
    DEFAULT_BUDGETS,
    STUDIES,
    Budget,
    plan,
    run_study,
    study_runs,
)
from swimmer_ros.optimizers import DaskExecutor, cluster

MACHINES = (1, 2, 4, 8, 16, 32)


def _warm() -> None:
    from swimmer_ros.gait_optimization.objectives import EfficiencyObjective

    objective = EfficiencyObjective("spline-a", 0.1)
    objective(objective.space.bounds.low[None, :] + 0.5 * objective.space.bounds.span)


def _histories(root: Path) -> dict:
    out = {}
    for path in sorted(root.glob("efficiency/*/history.json")):
        doc = json.loads(path.read_text())
        out[path.parent.name] = (doc["best_x"], doc["history"]["best_so_far"])
    return out


def _timed(fn) -> float:
    start = time.perf_counter()
    fn()
    return time.perf_counter() - start


def _sample_cost(spec, population: int, rng: np.random.Generator) -> float:
    """Seconds per evaluation of one random in-bounds population of ``spec``'s objective."""
    objective = spec.objective_fn()
    bounds = objective.space.bounds
    x = bounds.low + rng.random((population, bounds.dims)) * bounds.span
    objective(x[:2])
    return _timed(lambda: objective(x)) / population


def _projection(rate: float, workers: int) -> dict:
    """Full study set on N machines like this one, each with ``workers`` workers processing
    ``rate`` efficiency/spline-A evaluations per second in total (measured, run by run)."""
    rng = np.random.default_rng(0)
    costs: dict[tuple, float] = {}
    runs = []
    for study in STUDIES:
        budget = DEFAULT_BUDGETS[study]
        for _, spec in plan(study, budget):
            key = (spec.objective, spec.parameterization)
            if key not in costs:
                costs[key] = _sample_cost(spec, budget.population, rng)
            runs.append((study, key, spec.population * spec.iterations))
    reference = costs[("efficiency", "spline-a")]
    # evaluations weighted by their cost relative to the measured efficiency/spline-A ones
    work = [evaluations * costs[key] / reference for _, key, evaluations in runs]
    per_study = defaultdict(float)
    for (study, _, _), w in zip(runs, work):
        per_study[study] += w / rate
    total = sum(work) / rate
    longest = max(work) / (rate / workers)   # one run occupies one worker
    return {
        "runs": len(runs), "evaluations": sum(e for _, _, e in runs),
        "relative_cost_per_evaluation": {f"{o}/{p}": c / reference for (o, p), c in costs.items()},
        "one_machine_seconds_per_study": dict(per_study),
        "one_machine_seconds": total, "longest_run_seconds": longest,
        "workers_per_machine": workers,
        "wall_seconds_by_machines": {str(n): max(total / n, longest) for n in MACHINES},
    }


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--budget", default="40x50", help="efficiency study budget POPxITERS")
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--numba-threads", type=int, default=1,
                   help="compiled-kernel threads in each worker (1: one worker per core "
                        "without oversubscribing; this process keeps its default)")
    p.add_argument("--out", default=str(Path(__file__).parent / "results" / "cluster.json"))
    args = p.parse_args()
    from distributed import LocalCluster

    budget = Budget.parse(args.budget)
    works = ("absolute",)
    load_before = os.getloadavg()
    _warm()
    figures: dict[str, float] = {}
    with tempfile.TemporaryDirectory() as tmp, LocalCluster(
            n_workers=args.workers, threads_per_worker=1, host="127.0.0.1",
            dashboard_address=None, processes=True,
            env={"NUMBA_NUM_THREADS": str(args.numba_threads)}) as local:
        client = cluster.connect(local.scheduler_address)
        client.run(_warm)
        roots = {name: Path(tmp) / name for name in ("one_process", "runs", "populations")}
        figures["one_process"] = _timed(lambda: run_study(
            "efficiency", roots["one_process"], budget, works=works, command="bench"))
        jobs = [(name, spec, directory) for name, spec, directory, _ in
                study_runs("efficiency", roots["runs"], budget, works=works)]
        with cluster.quiet():
            figures["cluster_runs"] = _timed(lambda: run_on_cluster(
                jobs, client, command="bench", timeout=cluster.DEFAULT_TIMEOUT))
        cluster.close(client)
        with DaskExecutor(local.scheduler_address) as executor:
            figures["cluster_populations"] = _timed(lambda: run_study(
                "efficiency", roots["populations"], budget, works=works, command="bench",
                executor=executor))
        identical = (_histories(roots["one_process"]) == _histories(roots["runs"])
                     == _histories(roots["populations"]))
    runs = len(jobs)
    evaluations = runs * budget.population * budget.iterations
    per_eval = figures["one_process"] / evaluations
    result = {
        "benchmark": "cluster", "swimmer_ros_version": __version__,
        "machine": {"cpus": os.cpu_count(), "python": platform.python_version(),
                    "load_before": load_before, "load_after": os.getloadavg()},
        "study": {"name": "efficiency", "work": "absolute", "runs": runs,
                  "population": budget.population, "iterations": budget.iterations,
                  "evaluations": evaluations},
        "local_cluster_workers": args.workers, "numba_threads_per_worker": args.numba_threads,
        "numba_threads_one_process": numba.config.NUMBA_NUM_THREADS,
        "wall_seconds": figures,
        "speedup_over_one_process": {k: figures["one_process"] / v for k, v in figures.items()},
        "bit_identical": identical,
        "one_process_seconds_per_run": figures["one_process"] / runs,
        "one_process_seconds_per_evaluation": per_eval,
        "full_study_set_projection": _projection(evaluations / figures["cluster_runs"],
                                                 args.workers),
    }
    for name, seconds in figures.items():
        print(f"{name:20s} {seconds:8.1f} s  ({figures['one_process'] / seconds:.2f}x one process)")
    print(f"bit-identical histories: {identical}; {per_eval * 1e3:.3f} ms per evaluation")
    projection = result["full_study_set_projection"]
    print(f"full study set: {projection['runs']} runs, {projection['evaluations']:.3g} evaluations, "
          f"{projection['one_machine_seconds'] / 3600:.2f} h on one machine like this, "
          f"longest run {projection['longest_run_seconds'] / 60:.1f} min")
    for n, seconds in projection["wall_seconds_by_machines"].items():
        print(f"  N = {n:>2s} machines x {args.workers} workers: {seconds / 3600:6.2f} h")
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(result, indent=1))
    print(f"wrote {args.out}")
    return 0 if identical else 1


if __name__ == "__main__":
    raise SystemExit(main())
