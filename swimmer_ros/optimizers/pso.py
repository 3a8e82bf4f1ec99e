"""Global-best particle swarm exactly as thesis Ch. 3.3 describes it (fitness maximized).

Velocity update (3.4), with ``rand()`` drawn afresh for every particle and dimension::

    v <- w v + C1 rand() (p_best - x) + C2 rand() (g_best - x),   w = 0.9, C1 = C2 = 1

then each component is limited to half of its parameter's range, and the position update
(3.5) ``x <- x + v`` is kept inside the bounds by damped reflection (Fig. 3.7).
"""
from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from typing import Any

import numpy as np

from .base import Bounds, Optimizer, OptimizerParameterError, check_option


@dataclasses.dataclass(frozen=True)
class PSOOptions:
    """``inertia`` w, ``c1`` (own best) and ``c2`` (global best) weights of (3.4);
    ``velocity_limit``: largest |v| per step as a fraction of each parameter's range;
    ``damping``: fraction of its speed a particle keeps when it bounces off a wall."""

    inertia: float = 0.9
    c1: float = 1.0
    c2: float = 1.0
    velocity_limit: float = 0.5
    damping: float = 0.5

    def __post_init__(self) -> None:
        check_option("pso", "inertia", self.inertia, 0.0, 1.0)
        check_option("pso", "c1", self.c1, 0.0, 4.0)
        check_option("pso", "c2", self.c2, 0.0, 4.0)
        # A limit of at most one full range guarantees one reflection lands inside the box.
        check_option("pso", "velocity_limit", self.velocity_limit, 0.0, 1.0, low_open=True)
        check_option("pso", "damping", self.damping, 0.0, 1.0)


def update_velocity(x: np.ndarray, v: np.ndarray, personal_best: np.ndarray,
                    global_best: np.ndarray, v_max: np.ndarray, options: PSOOptions,
                    rng: np.random.Generator) -> np.ndarray:
    """Velocity update (3.4), clamped to ``[-v_max, v_max]`` per dimension.

    ``x``, ``v``, ``personal_best``: (n, d); ``global_best``, ``v_max``: (d,); returns (n, d).
    """
    r1 = rng.random(x.shape)
    r2 = rng.random(x.shape)
    v = (options.inertia * v + options.c1 * r1 * (personal_best - x)
         + options.c2 * r2 * (global_best - x))
    return np.clip(v, -v_max, v_max)


def reflect(x: np.ndarray, v: np.ndarray, bounds: Bounds,
            damping: float) -> tuple[np.ndarray, np.ndarray]:
    """Damped reflection of particles that crossed a wall (thesis Fig. 3.7, after its ref. [68]).

    A component that overshoots a wall by ``s`` is put back at ``damping * s`` inside it (it
    finishes the step at the reduced speed) and its velocity becomes ``-damping * v``. The
    thesis does not give the fraction lost; this uses a fixed ``damping`` (default 0.5)
    rather than the random factor some references draw, so that runs stay easy to compare.
    Inside the box whenever |v| <= the parameter's range. ``x``, ``v``: (n, d); returns copies.
    """
    x = x.copy()
    v = v.copy()
    for wall, outside in ((bounds.high, x > bounds.high), (bounds.low, x < bounds.low)):
        wall = np.broadcast_to(wall, x.shape)
        x[outside] = wall[outside] - damping * (x[outside] - wall[outside])
        v[outside] *= -damping
    return x, v


class ParticleSwarm(Optimizer):
    """Global-best PSO of thesis Ch. 3.3; positions and velocities start uniform at random
    (velocities within the limit). Maximizes fitness."""

    name = "pso"
    Options = PSOOptions

    def __init__(self, bounds: Bounds, *, population: int, seed: int | None = None,
                 **options: Any) -> None:
        super().__init__(bounds, population=population, seed=seed, **options)
        shape = (self.population, bounds.dims)
        self._v_max = self.options.velocity_limit * bounds.span
        self._x = bounds.low + self._rng.random(shape) * bounds.span
        self._v = self._rng.uniform(-self._v_max, self._v_max, shape)
        self._p_best = self._x.copy()
        self._p_best_fitness = np.full(self.population, -np.inf)

    def start_from(self, points: np.ndarray) -> None:
        """Put known points (k, d), k <= population, inside the bounds, in place of the first
        k particles of the first population (their random velocities are kept)."""
        x = np.asarray(points, dtype=np.float64)
        if self._iteration or self._pending is not None:
            raise OptimizerParameterError("pso: start_from() only before the first population")
        if x.ndim != 2 or x.shape[1] != self.bounds.dims or not 0 < len(x) <= self.population:
            raise OptimizerParameterError(
                f"pso: start points have shape {x.shape}, expected (k, {self.bounds.dims}) with "
                f"1 <= k <= {self.population}")
        if not np.all((x >= self.bounds.low) & (x <= self.bounds.high)):
            raise OptimizerParameterError("pso: start points must lie inside the bounds")
        self._x[:len(x)] = x

    def _propose(self) -> np.ndarray:
        return self._x.copy()

    def _update(self, x: np.ndarray, fitness: np.ndarray) -> None:
        improved = fitness > self._p_best_fitness
        self._p_best[improved] = x[improved]
        self._p_best_fitness[improved] = fitness[improved]
        v = update_velocity(x, self._v, self._p_best, self._best_x, self._v_max, self.options,
                            self._rng)
        self._x, self._v = reflect(x + v, v, self.bounds, self.options.damping)

    def _get_state(self) -> dict[str, Any]:
        return {"x": self._x.copy(), "v": self._v.copy(), "p_best": self._p_best.copy(),
                "p_best_fitness": self._p_best_fitness.copy()}

    def _set_state(self, state: Mapping[str, Any]) -> None:
        self._x = np.array(state["x"])
        self._v = np.array(state["v"])
        self._p_best = np.array(state["p_best"])
        self._p_best_fitness = np.array(state["p_best_fitness"])
