"""CMA-ES through the ``cma`` package, the modern baseline the thesis asks for (fitness maximized).

The search runs in coordinates normalized to [0, 1] per parameter, so that parameters with
very different ranges (beta in [0, 10] beside A in [0, 0.5] rad) get comparable step sizes;
``cma``'s ``BoundTransform`` keeps every sample inside [0, 1]. ``cma`` minimizes, so it is
told the negated fitness.

``restarts="ipop"`` (the default since the 2026-12-18 rerun of the studies) is IPOP-CMA-ES (Auger &
Hansen 2005, pycma's ``cma.fmin(..., restarts=k, incpopsize=2)``): when ``cma``'s own stopping
tests fire (bar its "creeping" test, ``_NOT_A_STALL``) or the strategy's best has not
improved for ``stall_iterations`` generations, and it has had that many generations (a
stall in a small feasible pocket amid the penalty trips none of ``cma``'s tests), a new
strategy starts at a fresh uniformly random point with ``incpopsize`` times the population.
The driver's population stays fixed: a generation of k x ``population`` points is asked in k
consecutive iterations and told to ``cma`` once all are in. ``restarts="none"`` is one
strategy for the whole run, its stopping tests not consulted (what the studies ran before:
one of the twenty algorithm-study runs stalled at 0.00026 m/J, docs/reproduction.md).
"""
from __future__ import annotations

import dataclasses
import math
import pickle
from collections.abc import Mapping
from typing import Any

import cma
import numpy as np

from .base import Bounds, Optimizer, check_option
from .errors import OptimizerParameterError

RESTARTS = ("none", "ipop")
# cma's "creeping" test (step size grown far beyond sigma0) is not a reason to restart here:
# on the 0.3 m/s 4-parameter problem it fired at iteration 160 of 300 at 2.547 m/J while the
# single strategy went on to 2.70 (seed 4001).
_NOT_A_STALL = frozenset({"tolupsigma"})


@dataclasses.dataclass(frozen=True)
class CMAESOptions:
    """``sigma0``: initial step size as a fraction of each parameter's range. 0.1: with 0.3 the
    step size outgrew the box on the efficiency problem and one seed never left its third
    iteration's best (0.036 against 0.91-0.93 with 0.1 or 0.15, 200 x 40, two seeds).
    ``restarts``: "ipop" (restarts) or "none" (one strategy; see the module docstring);
    ``incpopsize``: population factor per IPOP restart; ``stall_iterations``: generations
    without improvement of the strategy's best that count as a stall (IPOP only)."""

    sigma0: float = 0.1
    restarts: str = "ipop"
    incpopsize: int = 2
    stall_iterations: int = 30

    def __post_init__(self) -> None:
        check_option("cmaes", "sigma0", self.sigma0, 0.0, 1.0, low_open=True)
        if self.restarts not in RESTARTS:
            raise OptimizerParameterError(f"cmaes: restarts={self.restarts!r} is not one of "
                                          f"{', '.join(RESTARTS)}")
        check_option("cmaes", "incpopsize", self.incpopsize, 1, 16, integer=True)
        check_option("cmaes", "stall_iterations", self.stall_iterations, 1, math.inf,
                     integer=True)


class _StandardNormal:
    """``randn(*shape)`` for ``cma``'s ``randn`` option, drawing from a seeded Generator so
    that ``cma`` never uses numpy's global random state; pickles along with the strategy."""

    def __init__(self, rng: np.random.Generator) -> None:
        self.rng = rng

    def __call__(self, *shape: int) -> np.ndarray:
        return self.rng.standard_normal(shape)


class CMAES(Optimizer):
    """``cma.CMAEvolutionStrategy`` with population ``popsize = population`` (times
    ``incpopsize`` per IPOP restart), started at a uniformly random point of the box.
    Maximizes fitness."""

    name = "cmaes"
    Options = CMAESOptions

    def __init__(self, bounds: Bounds, *, population: int, seed: int | None = None,
                 **options: Any) -> None:
        super().__init__(bounds, population=population, seed=seed, **options)
        if bounds.dims < 2:
            raise OptimizerParameterError("cmaes: needs at least 2 parameters")
        self._randn = _StandardNormal(self._rng.spawn(1)[0])
        self.restarts = 0              # strategies started after the first
        self._start()

    def _start(self) -> None:
        """A new strategy at a random point, ``incpopsize**restarts`` times the population."""
        x0 = self._rng.random(self.bounds.dims)
        self._es = cma.CMAEvolutionStrategy(x0, self.options.sigma0, {
            "bounds": [0.0, 1.0], "popsize": self._chunks() * self.population,
            "randn": self._randn, "seed": math.nan, "verbose": -9, "verb_disp": 0, "verb_log": 0})
        self._generation: np.ndarray | None = None   # asked from cma, not yet told
        self._told: list[float] = []                 # negated fitness of its first rows
        self._es_best = -math.inf
        self._generations = 0
        self._since_improved = 0

    def _chunks(self) -> int:
        return self.options.incpopsize ** self.restarts if self.options.restarts == "ipop" else 1

    def _propose(self) -> np.ndarray:
        if self._generation is None:
            self._generation = np.array(self._es.ask())
        k = len(self._told)
        return self.bounds.low + self._generation[k:k + self.population] * self.bounds.span

    def _update(self, x: np.ndarray, fitness: np.ndarray) -> None:
        self._told.extend((-fitness).tolist())
        if len(self._told) < len(self._generation):
            return
        self._es.tell(list(self._generation), self._told)
        best = -min(self._told)
        self._generation, self._told = None, []
        if self.options.restarts == "none":
            return
        improved = best > self._es_best
        self._es_best = max(self._es_best, best)
        self._generations += 1
        self._since_improved = 0 if improved else self._since_improved + 1
        # Every strategy gets stall_iterations generations: a first generation that is all
        # failures (one constant fitness) trips cma's tolfun at once, and restarting there
        # cost seed 4004 at 0.3 m/s 6 % (2.548 against the single strategy's 2.712 m/J).
        stopped = set(self._es.stop()) - _NOT_A_STALL
        if self._generations >= self.options.stall_iterations and (
                stopped or self._since_improved >= self.options.stall_iterations):
            self.restarts += 1
            self._start()

    def _get_state(self) -> dict[str, Any]:
        # One pickle, so that the strategy and self._randn stay one object after loading.
        return {"es": pickle.dumps((self._es, self._randn), protocol=pickle.HIGHEST_PROTOCOL),
                "generation": None if self._generation is None else self._generation.copy(),
                "told": list(self._told), "restarts": self.restarts,
                "es_best": self._es_best, "generations": self._generations,
                "since_improved": self._since_improved}

    def _set_state(self, state: Mapping[str, Any]) -> None:
        self._es, self._randn = pickle.loads(state["es"])
        generation = state["generation"]
        self._generation = None if generation is None else np.array(generation)
        self._told = list(state["told"])
        self.restarts = state["restarts"]
        self._es_best = state["es_best"]
        self._generations = state["generations"]
        self._since_improved = state["since_improved"]
