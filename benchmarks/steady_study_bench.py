"""Benchmark: committed study runs (run with the thesis's 1 % rule) redone with the periodic-orbit
solver, same spec and seed, and both optima scored with both solvers, so a difference can be
told apart into "the rule mis-scored today's optimum" and "the search found a better one".

    .venv/bin/python benchmarks/steady_study_bench.py --out-runs /tmp/steady_runs
        [--runs absolute_v0.20,absolute_v0.50,net_v0.40] [--out benchmarks/results/steady_study.json]

New runs go to --out-runs (outside git; a finished run there is reused, not redone); the
committed studies/ are only read. ``--runs all`` redoes the whole efficiency study (its 20
base runs, without the repeats *_rNN): the command that measures the study's < 10 min target
(the sum of the runs' compute seconds). ``--previous`` (default: the --out file as it was)
holds an earlier run of this benchmark, whose periodic optima each new one is compared with,
so a change to the solver shows what it does to the optima. Runs of the --out file that are
not redone are kept as they were; each redone row records the solver settings it ran with.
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
TARGET_STUDY_SECONDS = 600.0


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
    p.add_argument("--previous", default=None, metavar="JSON",
                   help="an earlier result of this benchmark (default: --out, if it exists)")
    args = p.parse_args()
    previous_path, out_path = Path(args.previous or args.out), Path(args.out)
    previous = json.loads(previous_path.read_text())["runs"] if previous_path.is_file() else {}
    kept = json.loads(out_path.read_text())["runs"] if out_path.is_file() else {}
    settings = SimSettings()
    names = ([d.name for d in sorted(STUDY.iterdir()) if (d / GAIT).is_file() and "_r" not in d.name]
             if args.runs == "all" else args.runs.split(","))
    rows = {}
    for name in names:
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
               "load_average_before": load,
               "solver": {"orbit_tol": settings.orbit_tol, "coarse_steps": settings.coarse_steps}}
        on_orbit = row["new"]["periodic"]["fitness"] / row["today"]["periodic"]["fitness"] - 1
        as_reported = row["new"]["periodic"]["fitness"] / row["today"]["thesis"]["fitness"] - 1
        row["new_vs_today_on_the_orbit"] = on_orbit
        row["new_vs_today_as_reported"] = as_reported
        if name in previous:
            row["previous_periodic"] = previous[name]["new"]["periodic"]
            row["previous_compute_seconds"] = previous[name]["new_compute_seconds"]
            row["new_vs_previous_periodic"] = (row["new"]["periodic"]["fitness"]
                                               / row["previous_periodic"]["fitness"] - 1)
        rows[name] = row
        t = row["today"]
        print(f"{name}: today's optimum {t['thesis']['fitness']:.6g} as reported (thesis rule, "
              f"V {t['thesis']['speed']:.5f}), {t['periodic']['fitness']:.6g} on its limit cycle "
              f"(V {t['periodic']['speed']:.5f}); new {row['new']['periodic']['fitness']:.6g} "
              f"(V {row['new']['periodic']['speed']:.5f}): {on_orbit:+.2%} on the orbit, "
              f"{as_reported:+.2%} vs as reported; {row['new_compute_seconds']:.0f} s"
              + (f"; {row['new_vs_previous_periodic']:+.3%} vs the previous periodic optimum "
                 f"({row['previous_compute_seconds']:.0f} s)" if name in previous else ""),
              flush=True)
    total = sum(r["new_compute_seconds"] for r in rows.values())
    summary = {"redone": list(rows), "compute_seconds": total, "target_seconds": TARGET_STUDY_SECONDS,
               "load_average_after": os.getloadavg()}
    changes = [r["new_vs_previous_periodic"] for r in rows.values() if "new_vs_previous_periodic" in r]
    if changes:
        summary["new_vs_previous_periodic"] = {"min": min(changes), "max": max(changes)}
        summary["previous_compute_seconds"] = sum(r["previous_compute_seconds"] for r in rows.values()
                                                  if "previous_compute_seconds" in r)
    print(f"{len(rows)} runs, {total:.0f} s of compute" + (
        f" (the previous run: {summary['previous_compute_seconds']:.0f} s; optima "
        f"{min(changes):+.3%} .. {max(changes):+.3%})" if changes else "")
        + (f"; study target < {TARGET_STUDY_SECONDS:.0f} s: "
           f"{'met' if total < TARGET_STUDY_SECONDS else 'missed'}" if args.runs == "all" else ""))
    out_path.write_text(json.dumps({"benchmark": "steady_study", "summary": summary,
                                    "runs": kept | rows}, indent=1) + "\n")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
