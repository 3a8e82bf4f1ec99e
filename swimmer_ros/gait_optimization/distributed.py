"""Whole runs of a study on a Dask cluster, with the same checkpoints and resume as at home.

A population (~0.1 s of compute) is too fine a grain to ship across a network; a run is
not. Each task advances one run by ``CHECKPOINT_EVERY`` iterations from its optimizer
state (``runs.advance``) and hands the new state back, so this process writes every
checkpoint into the run directory exactly as a local run does, the workers need no shared
filesystem, and a lost worker costs at most one piece, which Dask recomputes elsewhere.
Every run is submitted at once; the scheduler keeps each worker thread busy. The results
are bit-identical to a local run: the state carries the random generator and the pending
population, and the objective is deterministic.
"""
from __future__ import annotations

import contextlib
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from swimmer_ros.gait_optimization.runs import CHECKPOINT_EVERY, RunProgress, RunSpec, advance
from swimmer_ros.optimizers import cluster

Job = tuple[str, RunSpec, Path]
"""(label for reports, the run's spec, its directory)"""


def _stop(progress: RunProgress) -> int:
    """The iteration the next piece of this run ends at: the next checkpoint, or the end."""
    done = progress.optimizer.iteration
    return min(progress.spec.iterations, (done // CHECKPOINT_EVERY + 1) * CHECKPOINT_EVERY)


def run_on_cluster(jobs: Sequence[Job], client: Any, *, command: str, timeout: float,
                   report: Callable[[str, dict], None] | None = None) -> None:
    """Run (or resume) every job on ``client``'s cluster; ``report(label, doc)`` is told each
    finished run. ``timeout`` [s]: longest wait for any piece to finish before a
    ClusterError (the checkpoints of every finished piece stay)."""
    running: dict[Any, tuple[str, RunProgress]] = {}

    def submit(label: str, progress: RunProgress) -> None:
        state = progress.optimizer.state_dict()
        future = client.submit(advance, progress.spec, state, _stop(progress), pure=False)
        running[future] = (label, progress)

    try:
        for label, spec, directory in jobs:
            progress = RunProgress(spec, directory, resume=True)
            if progress.optimizer.iteration >= spec.iterations:
                _finish(label, progress, command, report)
            else:
                submit(label, progress)
        while running:
            for future in cluster.first_completed(client, list(running), timeout):
                label, progress = running.pop(future)
                state, counts, seconds = cluster.wait_for_results(client, [future], timeout)[0]
                progress.optimizer.load_state_dict(state)
                for iteration in counts:
                    for reason, count in iteration.items():
                        progress.infeasible[reason].append(count)
                progress.seconds += seconds
                if progress.optimizer.iteration >= progress.spec.iterations:
                    _finish(label, progress, command, report)
                else:
                    progress.checkpoint()
                    submit(label, progress)
    finally:
        for future in running:
            with contextlib.suppress(Exception):
                future.cancel()


def _finish(label: str, progress: RunProgress, command: str,
            report: Callable[[str, dict], None] | None) -> None:
    doc = progress.finish(f"{command}  # run {label}")
    if report is not None:
        report(label, doc)
