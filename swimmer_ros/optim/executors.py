"""Where a population's objective is evaluated: in this process, local worker processes, or Dask.

Every executor hands the objective contiguous blocks of rows, in order, and joins the
results in the same order. An objective that scores each row independently of the others
(as ``(n, d) -> (n,)`` objectives must) therefore gives bit-identical fitness on every
executor, and so bit-identical optimiser runs for the same seed. The objective must be
picklable for the process and Dask executors (a module-level function, or an instance of a
module-level class).
"""
from __future__ import annotations

import concurrent.futures
import multiprocessing
import os
from abc import ABC, abstractmethod
from types import TracebackType
from typing import TYPE_CHECKING, Any

import numpy as np

from .base import Objective, OptimizerParameterError, check_option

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
    """Evaluates a vectorised objective over a population; use as a context manager."""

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
    threads, and the same on every platform), once, when the executor is created.
    """

    def __init__(self, workers: int | None = None, *, start_method: str = "spawn") -> None:
        workers = (os.cpu_count() or 1) if workers is None else workers
        check_option("ProcessExecutor", "workers", workers, 1, 1024, integer=True)
        methods = multiprocessing.get_all_start_methods()
        if start_method not in methods:
            raise OptimizerParameterError(
                f"ProcessExecutor: start_method={start_method!r}; valid: {', '.join(methods)}")
        self.workers = workers
        self._pool = concurrent.futures.ProcessPoolExecutor(
            workers, mp_context=multiprocessing.get_context(start_method))

    def evaluate(self, objective: Objective, x: np.ndarray) -> np.ndarray:
        blocks = split_population(x, self.workers)
        return _join(blocks, list(self._pool.map(objective, blocks)))

    def close(self) -> None:
        self._pool.shutdown(cancel_futures=True)


class DaskExecutor(Executor):
    """A Dask ``distributed`` cluster at ``scheduler_address`` (e.g. ``"tcp://host:8786"``).

    The population is cut into one contiguous block per worker thread the cluster has at
    the time of the call. Needs the ``cluster`` extra (``dask[distributed]``).
    """

    def __init__(self, scheduler_address: str) -> None:
        try:
            from distributed import Client
        except ImportError as error:
            raise ImportError(
                "DaskExecutor needs dask[distributed]: pip install 'swimmer_ros[cluster]'") from error
        self.scheduler_address = scheduler_address
        self._client = Client(scheduler_address)

    def evaluate(self, objective: Objective, x: np.ndarray) -> np.ndarray:
        blocks = split_population(x, max(1, sum(self._client.nthreads().values())))
        futures = self._client.map(objective, blocks, pure=False)
        return _join(blocks, self._client.gather(futures))

    def close(self) -> None:
        self._client.close()
