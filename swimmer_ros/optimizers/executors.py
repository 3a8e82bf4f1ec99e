"""Where a population's objective is evaluated: in this process, local worker processes, or Dask.

Every executor hands the objective contiguous blocks of rows, in order, and joins the
results in the same order. An objective that scores each row independently of the others
(as ``(n, d) -> (n,)`` objectives must) therefore gives bit-identical fitness on every
executor, and so bit-identical optimizer runs for the same seed. The objective must be
picklable for the process and Dask executors (a module-level function, or an instance of a
module-level class).
"""
from __future__ import annotations

import concurrent.futures
import math
import multiprocessing
import os
from abc import ABC, abstractmethod
from concurrent.futures.process import BrokenProcessPool
from types import TracebackType
from typing import TYPE_CHECKING, Any

import numpy as np

from . import cluster
from .base import Objective, check_option
from .cluster import DEFAULT_CONNECT_TIMEOUT, DEFAULT_TIMEOUT
from .errors import ClusterError, OptimizerParameterError

if TYPE_CHECKING:
    from typing import Self  # Python >= 3.11; only read by type checkers here


def split_population(x: np.ndarray, blocks: int) -> list[np.ndarray]:
    """At most ``blocks`` non-empty contiguous row blocks of ``x`` (n, d), sizes differing by <= 1."""
    return [block for block in np.array_split(x, max(1, min(blocks, len(x)))) if len(block)]


def _join(blocks: list[np.ndarray], results: list[Any]) -> np.ndarray:
    values = []
    for block, result in zip(blocks, results):
        result = np.asarray(result, dtype=float)
        if result.shape != (len(block),):
            raise OptimizerParameterError(
                f"objective returned shape {result.shape} for {len(block)} points; "
                f"it must return one fitness per row, shape ({len(block)},)")
        values.append(result)
    return np.concatenate(values)


class Executor(ABC):
    """Evaluates a vectorized objective over a population; use as a context manager."""

    @abstractmethod
    def evaluate(self, objective: Objective, x: np.ndarray) -> np.ndarray:
        """Fitness (n,) of the points ``x`` (n, d), in row order."""

    def close(self) -> None:  # noqa: B027 - optional hook, not abstract
        """Release workers or connections (no-op by default)."""

    def __enter__(self) -> Self:
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 traceback: TracebackType | None) -> None:
        self.close()


class SerialExecutor(Executor):
    """The whole population in one call, in this process."""

    def evaluate(self, objective: Objective, x: np.ndarray) -> np.ndarray:
        return _join([x], [objective(x)])


class ProcessExecutor(Executor):
    """``workers`` local processes (default: one per CPU), one contiguous block each.

    Workers start with ``start_method`` (default ``"spawn"``: safe when the parent runs
    threads, and the same on every platform), once, when the executor is created. A worker
    that dies (killed, out of memory) breaks the pool: the pool is replaced and the
    population retried once, as Dask retries a lost worker's tasks; a second loss, or
    ``timeout`` [s] without any block finishing, raises :class:`ClusterError`.
    """

    def __init__(self, workers: int | None = None, *, start_method: str = "spawn",
                 timeout: float = DEFAULT_TIMEOUT) -> None:
        workers = (os.cpu_count() or 1) if workers is None else workers
        check_option("ProcessExecutor", "workers", workers, 1, 1024, integer=True)
        check_option("ProcessExecutor", "timeout", timeout, 0.0, math.inf, low_open=True)
        methods = multiprocessing.get_all_start_methods()
        if start_method not in methods:
            raise OptimizerParameterError(
                f"ProcessExecutor: start_method={start_method!r}; valid: {', '.join(methods)}")
        self.workers = workers
        self.timeout = float(timeout)
        self._context = multiprocessing.get_context(start_method)
        self._pool = self._new_pool()

    def _new_pool(self) -> concurrent.futures.ProcessPoolExecutor:
        return concurrent.futures.ProcessPoolExecutor(self.workers, mp_context=self._context)

    def evaluate(self, objective: Objective, x: np.ndarray) -> np.ndarray:
        blocks = split_population(x, self.workers)
        try:
            return _join(blocks, self._map(objective, blocks))
        except BrokenProcessPool:
            self._replace_pool()
        try:
            return _join(blocks, self._map(objective, blocks))
        except BrokenProcessPool:
            self._replace_pool()
            raise ClusterError("a local worker process died twice evaluating the same population "
                               "(killed, or out of memory?)") from None

    def _map(self, objective: Objective, blocks: list[np.ndarray]) -> list[Any]:
        futures = [self._pool.submit(objective, block) for block in blocks]
        pending = set(futures)
        while pending:
            done, pending = concurrent.futures.wait(pending, timeout=self.timeout,
                                                    return_when=concurrent.futures.FIRST_COMPLETED)
            if not done:
                self._replace_pool()
                raise ClusterError(f"no local worker finished a block within {self.timeout:g} s "
                                   "(--timeout); the workers were stopped")
        return [future.result() for future in futures]

    def _replace_pool(self) -> None:
        # A hung or broken pool cannot be shut down gracefully: its processes are killed.
        processes = list((getattr(self._pool, "_processes", None) or {}).values())
        self._pool.shutdown(wait=False, cancel_futures=True)
        for process in processes:
            process.kill()
        self._pool = self._new_pool()

    def close(self) -> None:
        self._pool.shutdown(cancel_futures=True)


class DaskExecutor(Executor):
    """A Dask ``distributed`` cluster at ``scheduler_address`` (e.g. ``"tcp://host:8786"``).

    The population is cut into one contiguous block per worker thread the cluster has at
    the time of the call. Connecting gives up after ``connect_timeout`` [s]; evaluating
    after ``timeout`` [s] without any block finishing, or when the scheduler is lost
    (:class:`ClusterError`). A lost worker's blocks are recomputed by Dask on the others.
    Needs the ``cluster`` extra (``dask[distributed]``).
    """

    def __init__(self, scheduler_address: str, *, connect_timeout: float = DEFAULT_CONNECT_TIMEOUT,
                 timeout: float = DEFAULT_TIMEOUT) -> None:
        check_option("DaskExecutor", "connect_timeout", connect_timeout, 0.0, math.inf,
                     low_open=True)
        check_option("DaskExecutor", "timeout", timeout, 0.0, math.inf, low_open=True)
        self.scheduler_address = scheduler_address
        self.timeout = float(timeout)
        self._client = cluster.connect(scheduler_address, connect_timeout)

    def evaluate(self, objective: Objective, x: np.ndarray) -> np.ndarray:
        threads = cluster.thread_count(self._client, self.timeout)
        blocks = split_population(x, threads)
        futures = self._client.map(objective, blocks, pure=False)
        return _join(blocks, cluster.wait_for_results(self._client, futures, self.timeout))

    def close(self) -> None:
        cluster.close(self._client)
