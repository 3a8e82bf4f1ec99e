"""Benchmark: committed study runs (run with the thesis's 1 % rule) redone with the periodic-orbit
solver, same spec and seed, and both optima scored with both solvers, so a difference can be
told apart into "the rule mis-scored today's optimum" and "the search found a better one".

    .venv/bin/python benchmarks/steady_study_bench.py --out-runs /tmp/steady_runs
        [--runs absolute_v0.20,absolute_v0.50,net_v0.40] [--out benchmarks/results/steady_study.json]

New runs go to --out-runs (outside git; a finished run there is reused, not redone); the
committed studies/ are only read.
"""
from __future__ import annotations

import argparse
import json
import os
from dataclasses import replace
from pathlib import Path

import yaml

from swimmer_ros.gait_optimization.runs import GAIT, SPEC, RunSpec, optimize
from swimmer_ros.gait_optimization.studies import run_finished
from swimmer_ros.gaits.families import gait_from_dict
from swimmer_ros.physics.evaluate import STEADY_MODES, SimSettings

STUDY = Path(__file__).resolve().parent.parent / "studies" / "efficiency"


def _scores(spec: RunSpec, gait_doc: dict) -> dict:
    """Fitness and speed of one gait under each steady-state solver."""
    out = {}
    for steady in STEADY_MODES:
        objective = replace(spec.objective_fn(), settings=SimSettings(steady=steady))
        rows = objective.details(objective.space.vector(gait_from_dict(gait_doc))[None, :])
        out[steady] = {"fitness": float(objective.fitness_from(rows)[0]), "speed": float(rows[0, 0])}
    return out


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--runs", default="absolute_v0.20,absolute_v0.50,net_v0.40")
    p.add_argument("--out-runs", required=True, metavar="DIR")
    p.add_argument("--out", default=str(Path(__file__).parent / "results" / "steady_study.json"))
    args = p.parse_args()
    rows = {}
    for name in args.runs.split(","):
        old_dir = STUDY / name
        old = yaml.safe_load((old_dir / GAIT).read_text())
        spec = replace(RunSpec.from_dict(json.loads((old_dir / SPEC).read_text())), steady="periodic")
        new_dir = Path(args.out_runs) / name
        load = os.getloadavg()
        if not run_finished(new_dir, spec):
            optimize(spec, new_dir, command="benchmarks/steady_study_bench.py", resume=True)
        new = yaml.safe_load((new_dir / GAIT).read_text())
        row = {"today": _scores(spec, old["gait"]), "new": _scores(spec, new["gait"]),
               "today_compute_seconds": old["provenance"]["compute_seconds"],
               "new_compute_seconds": new["provenance"]["compute_seconds"],
               "load_average_before": load}
        on_orbit = row["new"]["periodic"]["fitness"] / row["today"]["periodic"]["fitness"] - 1
        as_reported = row["new"]["periodic"]["fitness"] / row["today"]["thesis"]["fitness"] - 1
        row["new_vs_today_on_the_orbit"] = on_orbit
        row["new_vs_today_as_reported"] = as_reported
        rows[name] = row
        t = row["today"]
        print(f"{name}: today's optimum {t['thesis']['fitness']:.6g} as reported (thesis rule, "
              f"V {t['thesis']['speed']:.5f}), {t['periodic']['fitness']:.6g} on its limit cycle "
              f"(V {t['periodic']['speed']:.5f}); new {row['new']['periodic']['fitness']:.6g} "
              f"(V {row['new']['periodic']['speed']:.5f}): {on_orbit:+.2%} on the orbit, "
              f"{as_reported:+.2%} vs as reported; {row['new_compute_seconds']:.0f} s", flush=True)
    Path(args.out).write_text(json.dumps({"benchmark": "steady_study", "runs": rows}, indent=1) + "\n")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
