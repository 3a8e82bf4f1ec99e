"""CMA-ES through the ``cma`` package, the modern baseline the thesis asks for (fitness maximised).

The search runs in coordinates normalised to [0, 1] per parameter, so that parameters with
very different ranges (beta in [0, 10] beside A in [0, 0.5] rad) get comparable step sizes;
``cma``'s ``BoundTransform`` keeps every sample inside [0, 1]. ``cma`` minimises, so it is
told the negated fitness. Its stopping tests are not consulted: a run lasts the iterations
the driver asks for.
"""
from __future__ import annotations

import dataclasses
import math
import pickle
from collections.abc import Mapping
from typing import Any

import cma
import numpy as np

from .base import Bounds, Optimizer, OptimizerParameterError, check_option


@dataclasses.dataclass(frozen=True)
class CMAESOptions:
    """``sigma0``: initial step size as a fraction of each parameter's range. 0.1: with 0.3 the
    step size outgrew the box on the efficiency problem and one seed never left its third
    iteration's best (0.036 against 0.91-0.93 with 0.1 or 0.15, 200 x 40, two seeds)."""

    sigma0: float = 0.1

    def __post_init__(self) -> None:
        check_option("cmaes", "sigma0", self.sigma0, 0.0, 1.0, low_open=True)


class _StandardNormal:
    """``randn(*shape)`` for ``cma``'s ``randn`` option, drawing from a seeded Generator so
    that ``cma`` never uses numpy's global random state; pickles along with the strategy."""

    def __init__(self, rng: np.random.Generator) -> None:
        self.rng = rng

    def __call__(self, *shape: int) -> np.ndarray:
        return self.rng.standard_normal(shape)


class CMAES(Optimizer):
    """``cma.CMAEvolutionStrategy`` with population ``popsize = population``, started at a
    uniformly random point of the box. Maximises fitness."""

    name = "cmaes"
    Options = CMAESOptions

    def __init__(self, bounds: Bounds, *, population: int, seed: int | None = None,
                 **options: Any) -> None:
        super().__init__(bounds, population=population, seed=seed, **options)
        if bounds.dims < 2:
            raise OptimizerParameterError("cmaes: needs at least 2 parameters")
        x0 = self._rng.random(bounds.dims)
        self._es = cma.CMAEvolutionStrategy(x0, self.options.sigma0, {
            "bounds": [0.0, 1.0], "popsize": self.population,
            "randn": _StandardNormal(self._rng.spawn(1)[0]), "seed": math.nan,
            "verbose": -9, "verb_disp": 0, "verb_log": 0})
        self._asked: np.ndarray | None = None

    def _propose(self) -> np.ndarray:
        self._asked = np.array(self._es.ask())
        return self.bounds.low + self._asked * self.bounds.span

    def _update(self, x: np.ndarray, fitness: np.ndarray) -> None:
        self._es.tell(list(self._asked), (-fitness).tolist())
        self._asked = None

    def _get_state(self) -> dict[str, Any]:
        return {"es": pickle.dumps(self._es, protocol=pickle.HIGHEST_PROTOCOL),
                "asked": None if self._asked is None else self._asked.copy()}

    def _set_state(self, state: Mapping[str, Any]) -> None:
        self._es = pickle.loads(state["es"])
        self._asked = None if state["asked"] is None else np.array(state["asked"])
