"""``swimmer study``: the thesis's optimisation studies, resumable, under one output folder."""
from __future__ import annotations

import argparse
import sys
import time

from swimmer_ros.cli._optimization import (
    add_execution_arguments,
    add_steady_argument,
    command_line,
    executor_from,
    progress_bar,
    sigterm_as_interrupt,
)
from swimmer_ros.errors import SwimmerError
from swimmer_ros.optimization.objectives import WORK_MODES
from swimmer_ros.optimization.studies import ALL_ORDER, DEFAULT_BUDGETS, STUDIES, Budget, run_study

NAME = "study"
HELP = ("Run the thesis's studies (algorithms, parameterisations, efficiency, acceleration, or "
        "all); finished runs are skipped and interrupted ones resumed.")


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("study", choices=[*STUDIES, "all"])
    p.add_argument("--out", required=True, metavar="DIR", help="output folder (OUT/<study>/<run>/)")
    p.add_argument("--budget", action="append", default=[], metavar="STUDY=POPxITERS[xRUNS]",
                   help="budget of one study, e.g. efficiency=200x600 or algorithms=100x300x10; "
                        "defaults: " + ", ".join(f"{k}={b.population}x{b.iterations}x{b.runs}"
                                                 for k, b in DEFAULT_BUDGETS.items()))
    p.add_argument("--work", choices=[*WORK_MODES, "both"], default="both",
                   help="efficiency study: which work mode(s) (default both)")
    p.add_argument("--seed", type=int, default=1, help="seed of a study's first run (k-th: +k)")
    add_steady_argument(p)
    add_execution_arguments(p)


def _budgets(items: list[str]) -> dict[str, Budget]:
    budgets = dict(DEFAULT_BUDGETS)
    for item in items:
        name, sep, text = item.partition("=")
        if not sep or name not in budgets:
            raise SwimmerError(f"--budget {item!r}: expected STUDY=POPxITERS[xRUNS] with STUDY one "
                               f"of {', '.join(STUDIES)}")
        budgets[name] = Budget.parse(text)
    return budgets


def _reporter(study: str):
    started = [time.perf_counter()]

    def report(name: str, doc: dict | None) -> None:
        if doc is None:
            print(f"{study}/{name}: already finished, skipped", flush=True)
        else:
            steady = doc["metrics"].get("steady")
            what = (f"steady speed {steady['speed']:.4f} m/s" if steady else
                    f"deceleration {doc['metrics']['maneuver']['decel_avg']:.4f} m/s^2")
            print(f"{study}/{name}: fitness {doc['best_fitness']:.6g}, {what}, "
                  f"{doc['provenance']['compute_seconds']:.0f} s compute, "
                  f"{time.perf_counter() - started[0]:.0f} s wall", flush=True)
        started[0] = time.perf_counter()

    return report


def _bars(study: str, budget: Budget, show: bool, closers: list):
    """Per-run progress-bar factory for run_study; each bar's close goes to ``closers``."""
    def progress(name: str):
        update, close = progress_bar(budget.iterations, f"{study}/{name}", show)
        closers.append(close)
        return update

    return progress


def run(args: argparse.Namespace) -> int:
    budgets = _budgets(args.budget)
    if args.seed < 0:
        raise SwimmerError(f"--seed={args.seed} must be >= 0")
    works = WORK_MODES if args.work == "both" else (args.work,)
    if args.study == "all":
        order = [(s, (w,) if w else works) for s, w in ALL_ORDER if w is None or w in works]
    else:
        order = [(args.study, works)]
    command = command_line()
    show = not args.no_progress and sys.stderr.isatty()
    closers: list = []
    with executor_from(args) as executor, sigterm_as_interrupt():
        try:
            for study, study_works in order:
                run_study(study, args.out, budgets[study], seed=args.seed, works=study_works,
                          steady=args.steady, command=command, executor=executor,
                          progress=_bars(study, budgets[study], show, closers),
                          report=_reporter(study))
        except KeyboardInterrupt:
            print("swimmer study: interrupted; checkpoint saved, run the same command again "
                  "to resume", file=sys.stderr)
            raise
        finally:
            for close in closers:
                close()
    return 0
