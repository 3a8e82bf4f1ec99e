"""What every optimizer shares: bounds, the ask/tell cycle, history, checkpoints and the run driver.

Fitness is MAXIMIZED throughout, as in the thesis (Ch. 3.1 maximizes transport economy
minus a speed penalty). An objective is a vectorized callable ``(n, d) -> (n,)`` that
scores every row of a population independently of the others.
"""
from __future__ import annotations

import contextlib
import dataclasses
import math
import os
import pickle
import tempfile
from abc import ABC, abstractmethod
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np

from ..errors import check_range
from .errors import OptimizerParameterError

if TYPE_CHECKING:
    from .executors import Executor

Objective = Callable[[np.ndarray], np.ndarray]
"""Vectorized fitness: ``x (n, d)`` in parameter units -> ``fitness (n,)``, higher is better."""

_CHECKPOINT_FORMAT = 1
_HISTORY_KEYS = ("best_so_far", "iteration_best", "mean", "evaluations")


def check_option(owner: str, name: str, value: Any, low: float, high: float, *,
                 integer: bool = False, low_open: bool = False, high_open: bool = False) -> None:
    """Refuse ``value`` unless it is a real number (an integer if asked) within [low, high]."""
    kinds = (int, np.integer) if integer else (int, float, np.integer, np.floating)
    if isinstance(value, bool) or not isinstance(value, kinds):
        kind = "an integer" if integer else "a number"
        raise OptimizerParameterError(f"{owner}: {name}={value!r} must be {kind}")
    check_range(owner, name, int(value) if integer else float(value), low, high,
                low_open=low_open, high_open=high_open,
                error=OptimizerParameterError)


@dataclasses.dataclass(frozen=True, eq=False)
class Bounds:
    """Box constraints ``low[i] <= x[i] <= high[i]`` of a ``d``-parameter search space.

    ``low``, ``high``: (d,) in each parameter's own unit, stored read-only;
    ``names``: optional (d,) parameter names used in error messages and outputs.
    """

    low: np.ndarray
    high: np.ndarray
    names: tuple[str, ...] | None = None

    def __post_init__(self) -> None:
        low = np.array(self.low, dtype=float)
        high = np.array(self.high, dtype=float)
        if low.ndim != 1 or low.size == 0 or low.shape != high.shape:
            raise OptimizerParameterError(
                f"Bounds: low and high must be equal-length non-empty 1-D sequences, "
                f"got shapes {low.shape} and {high.shape}")
        names = None if self.names is None else tuple(self.names)
        if names is not None and (len(names) != low.size or len(set(names)) != len(names)
                                  or not all(isinstance(n, str) and n for n in names)):
            raise OptimizerParameterError(
                f"Bounds: names must be {low.size} distinct non-empty strings, got {names!r}")
        for i in range(low.size):
            label = names[i] if names else f"x[{i}]"
            if not (np.isfinite(low[i]) and np.isfinite(high[i]) and low[i] < high[i]):
                raise OptimizerParameterError(
                    f"Bounds: {label} needs finite low < high, got low={float(low[i])!r}, "
                    f"high={float(high[i])!r}")
        low.setflags(write=False)
        high.setflags(write=False)
        object.__setattr__(self, "low", low)
        object.__setattr__(self, "high", high)
        object.__setattr__(self, "names", names)

    @property
    def dims(self) -> int:
        """Number of parameters ``d``."""
        return self.low.size

    @property
    def span(self) -> np.ndarray:
        """``high - low``: (d,) width of each parameter's range."""
        return self.high - self.low


@dataclasses.dataclass(frozen=True)
class History:
    """Per-iteration record of a run; every array has one entry per completed iteration.

    ``best_so_far``: best fitness evaluated up to and including the iteration (non-decreasing);
    ``iteration_best``, ``mean``: best and mean fitness of that iteration's population;
    ``evaluations``: cumulative objective evaluations at the end of the iteration.
    """

    best_so_far: np.ndarray
    iteration_best: np.ndarray
    mean: np.ndarray
    evaluations: np.ndarray

    def as_dict(self) -> dict[str, list]:
        """Plain lists, ready for ``json.dump``."""
        return {key: getattr(self, key).tolist() for key in _HISTORY_KEYS}


@dataclasses.dataclass(frozen=True)
class OptimizationResult:
    """Outcome of a run: the best point found (``best_x``: (d,) parameter units), its fitness
    (maximized), and the history of every iteration so far."""

    algorithm: str
    seed: int
    best_x: np.ndarray
    best_fitness: float
    iterations: int
    evaluations: int
    history: History


class Optimizer(ABC):
    """Population optimizer driven by ask/tell; it MAXIMIZES fitness.

    ``ask()`` returns the (n, d) population to evaluate (the same array until ``tell``);
    ``tell(fitness)`` takes its (n,) fitness and advances one iteration. Subclasses set
    ``name`` and ``Options`` (a frozen dataclass of their options with defaults, validated
    in ``__post_init__``) and implement the operators in ``_propose``/``_update``.
    """

    name: ClassVar[str]
    Options: ClassVar[type]
    _registry: ClassVar[dict[str, type[Optimizer]]] = {}

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        if "name" in cls.__dict__:
            Optimizer._registry[cls.name] = cls

    def __init__(self, bounds: Bounds, *, population: int, seed: int | None = None,
                 **options: Any) -> None:
        """``population``: points per iteration (>= 2); ``seed``: non-negative integer, or None
        for fresh OS entropy (the value drawn is kept in ``seed`` so the run can be repeated)."""
        if not isinstance(bounds, Bounds):
            raise OptimizerParameterError(f"{self.name}: bounds must be a Bounds, got {bounds!r}")
        check_option(self.name, "population", population, 2, math.inf, integer=True)
        if seed is not None:
            check_option(self.name, "seed", seed, 0, math.inf, integer=True)
        self.bounds = bounds
        self.population = int(population)
        self.seed = int(np.random.SeedSequence(seed).entropy)
        self.options = _build_options(self.name, self.Options, options)
        self._rng = np.random.default_rng(self.seed)
        self._iteration = 0
        self._evaluations = 0
        self._best_x: np.ndarray | None = None
        self._best_fitness = -math.inf
        self._pending: np.ndarray | None = None
        self._last_fitness: np.ndarray | None = None
        self._history: dict[str, list] = {key: [] for key in _HISTORY_KEYS}

    # ---- the cycle -------------------------------------------------------------------
    def ask(self) -> np.ndarray:
        """The population to evaluate next: (n, d) in parameter units, inside ``bounds``."""
        if self._pending is None:
            self._pending = self._propose()
        return self._pending.copy()

    def tell(self, fitness: np.ndarray) -> None:
        """Report the (n,) fitness (higher is better) of the population from ``ask()``."""
        if self._pending is None:
            raise OptimizerParameterError(f"{self.name}: tell() needs a population from ask() first")
        f = np.asarray(fitness, dtype=float)
        if f.shape != (self.population,):
            raise OptimizerParameterError(
                f"{self.name}: fitness has shape {f.shape}, expected ({self.population},)")
        bad = np.flatnonzero(~np.isfinite(f))
        if bad.size:
            raise OptimizerParameterError(
                f"{self.name}: fitness[{bad[0]}]={float(f[bad[0]])!r} is not finite; the objective must "
                "return finite values (penalize infeasible points instead)")
        i = int(np.argmax(f))
        if f[i] > self._best_fitness:
            self._best_fitness = float(f[i])
            self._best_x = self._pending[i].copy()
        self._update(self._pending, f)
        self._last_fitness = f.copy()
        self._pending = None
        self._iteration += 1
        self._evaluations += f.size
        for key, value in zip(_HISTORY_KEYS, (self._best_fitness, float(f[i]), float(f.mean()),
                                              self._evaluations)):
            self._history[key].append(value)

    @abstractmethod
    def _propose(self) -> np.ndarray:
        """Next population, (n, d) inside bounds."""

    @abstractmethod
    def _update(self, x: np.ndarray, fitness: np.ndarray) -> None:
        """Advance the algorithm's state given population ``x`` (n, d) and its fitness (n,).
        ``best_x``/``best_fitness`` already include this population."""

    @abstractmethod
    def _get_state(self) -> dict[str, Any]:
        """Algorithm-specific state as fresh copies (nothing aliased to live arrays)."""

    @abstractmethod
    def _set_state(self, state: Mapping[str, Any]) -> None:
        """Restore what ``_get_state`` returned."""

    # ---- read-only progress ----------------------------------------------------------
    @property
    def iteration(self) -> int:
        """Completed iterations (``tell`` calls)."""
        return self._iteration

    @property
    def evaluations(self) -> int:
        """Objective evaluations told so far."""
        return self._evaluations

    @property
    def best_x(self) -> np.ndarray | None:
        """Best point evaluated so far, (d,), or None before the first ``tell``."""
        return None if self._best_x is None else self._best_x.copy()

    @property
    def best_fitness(self) -> float:
        """Fitness of ``best_x`` (-inf before the first ``tell``)."""
        return self._best_fitness

    @property
    def last_fitness(self) -> np.ndarray | None:
        """(n,) fitness of the latest iteration told in this session (None before it)."""
        return None if self._last_fitness is None else self._last_fitness.copy()

    @property
    def history(self) -> History:
        """Per-iteration history so far."""
        return History(**{key: np.array(self._history[key], dtype=int if key == "evaluations"
                                        else float) for key in _HISTORY_KEYS})

    def result(self) -> OptimizationResult:
        """Best point, its fitness and the history, after at least one iteration."""
        if self._best_x is None:
            raise OptimizerParameterError(f"{self.name}: no iteration has been completed yet")
        return OptimizationResult(self.name, self.seed, self.best_x, self._best_fitness,
                                  self._iteration, self._evaluations, self.history)

    # ---- checkpoints -----------------------------------------------------------------
    def _config(self) -> dict[str, Any]:
        return {"low": self.bounds.low.tolist(), "high": self.bounds.high.tolist(),
                "names": self.bounds.names, "population": self.population, "seed": self.seed,
                "options": dataclasses.asdict(self.options)}

    def state_dict(self) -> dict[str, Any]:
        """Everything needed to continue this run bit-identically (picklable, no live aliases)."""
        return {"format": _CHECKPOINT_FORMAT, "algorithm": self.name, "config": self._config(),
                "iteration": self._iteration, "evaluations": self._evaluations,
                "best_x": self.best_x, "best_fitness": self._best_fitness,
                "pending": None if self._pending is None else self._pending.copy(),
                "rng": self._rng.bit_generator.state,
                "history": {key: list(values) for key, values in self._history.items()},
                "algorithm_state": self._get_state()}

    def load_state_dict(self, state: Mapping[str, Any]) -> None:
        """Continue from ``state_dict()`` output of an optimizer configured exactly like this one."""
        if not isinstance(state, Mapping) or state.get("format") != _CHECKPOINT_FORMAT:
            raise OptimizerParameterError(
                f"{self.name}: not a format-{_CHECKPOINT_FORMAT} optimizer state")
        if state["algorithm"] != self.name:
            raise OptimizerParameterError(
                f"{self.name}: state belongs to algorithm {state['algorithm']!r}")
        mine = self._config()
        differ = sorted(key for key in mine if state["config"].get(key) != mine[key])
        if differ:
            raise OptimizerParameterError(
                f"{self.name}: state was saved with a different configuration ({', '.join(differ)})")
        self._iteration = state["iteration"]
        self._evaluations = state["evaluations"]
        self._best_x = None if state["best_x"] is None else np.array(state["best_x"])
        self._best_fitness = state["best_fitness"]
        self._pending = None if state["pending"] is None else np.array(state["pending"])
        self._rng.bit_generator.state = state["rng"]
        self._history = {key: list(state["history"][key]) for key in _HISTORY_KEYS}
        self._set_state(state["algorithm_state"])


def _build_options(owner: str, options_type: type, options: Mapping[str, Any]) -> Any:
    valid = [field.name for field in dataclasses.fields(options_type)]
    unknown = sorted(set(options) - set(valid))
    if unknown:
        raise OptimizerParameterError(
            f"{owner}: unknown option(s) {', '.join(unknown)}; valid options: "
            f"{', '.join(valid) or '(none)'}")
    return options_type(**options)


def available_optimizers() -> tuple[str, ...]:
    """Registered algorithm names, sorted."""
    return tuple(sorted(Optimizer._registry))


def make_optimizer(name: str, bounds: Bounds, *, population: int, seed: int | None = None,
                   **options: Any) -> Optimizer:
    """Build the optimizer registered as ``name`` (see ``available_optimizers()``)."""
    try:
        cls = Optimizer._registry[name]
    except KeyError:
        raise OptimizerParameterError(
            f"unknown optimizer {name!r}; valid names: {', '.join(available_optimizers())}") from None
    return cls(bounds, population=population, seed=seed, **options)


def save_checkpoint(optimizer: Optimizer, path: str | os.PathLike) -> None:
    """Write ``optimizer.state_dict()`` to ``path`` atomically (an interrupted write leaves the
    previous checkpoint intact)."""
    path = Path(path)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=path.name, suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as stream:
            pickle.dump(optimizer.state_dict(), stream, protocol=pickle.HIGHEST_PROTOCOL)
        os.replace(tmp, path)
    except BaseException:
        # A Ctrl-C or SIGTERM can land after the replace: the temporary name is then gone and
        # the checkpoint complete (CI saw FileNotFoundError replace the interrupt here).
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise


def load_checkpoint(path: str | os.PathLike) -> Optimizer:
    """Rebuild the optimizer saved by ``save_checkpoint``, ready to continue.

    The file is a pickle: load only checkpoints you wrote yourself."""
    with open(path, "rb") as stream:
        state = pickle.load(stream)
    if not isinstance(state, Mapping) or state.get("format") != _CHECKPOINT_FORMAT:
        raise OptimizerParameterError(f"{path}: not a format-{_CHECKPOINT_FORMAT} optimizer checkpoint")
    config = state["config"]
    optimizer = make_optimizer(state["algorithm"], Bounds(config["low"], config["high"], config["names"]),
                               population=config["population"], seed=config["seed"],
                               **config["options"])
    optimizer.load_state_dict(state)
    return optimizer


def run(optimizer: Optimizer, objective: Objective, iterations: int, *,
        max_evaluations: int | None = None, executor: Executor | None = None,
        callback: Callable[[Optimizer], None] | None = None) -> OptimizationResult:
    """Ask/evaluate/tell until ``optimizer.iteration == iterations`` and return the result.

    ``iterations`` counts from the start of the run, so a resumed optimizer does only the
    remainder. ``max_evaluations`` optionally stops earlier, before an iteration that would
    exceed that many evaluations in total. ``executor`` evaluates the population (None:
    ``objective(x)`` in this process). ``callback(optimizer)`` runs after every iteration,
    e.g. to update a progress bar or save a checkpoint. Fitness is maximized.
    """
    check_option("run", "iterations", iterations, 1, math.inf, integer=True)
    if max_evaluations is not None:
        check_option("run", "max_evaluations", max_evaluations, optimizer.population, math.inf,
                     integer=True)
    while optimizer.iteration < iterations and (
            max_evaluations is None
            or optimizer.evaluations + optimizer.population <= max_evaluations):
        x = optimizer.ask()
        optimizer.tell(objective(x) if executor is None else executor.evaluate(objective, x))
        if callback is not None:
            callback(optimizer)
    return optimizer.result()

