"""Warm starts for the periodic-orbit solver within an optimization run.

Between two iterations a particle moves little, so the limit cycle it had is an excellent
first guess for the one it has now. Rather than track particles (GA and CMA-ES have none),
each new point takes the limit cycle of the nearest point of the population evaluated
before it, measured in fractions of each parameter's range: for PSO that is, nearly
always, the same particle one iteration back.

A warm-started result depends on its guess within the solver's tolerance (``orbit_tol``), so
a run with warm starts is reproducible in one process but not bit-identical to the same run
resumed from a checkpoint or split across workers; see docs/physics.md.
"""
from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from swimmer_ros.physics.evaluate import N_CYCLE, STEADY_COLUMNS

_CONVERGED = STEADY_COLUMNS.index("converged")


class NearestCycles:
    """Limit cycles of the last population, handed to the nearest new points as first guesses.

    low, high (d,): the search box; radius: largest distance, in box-normalized units
    (Euclidean), at which a cycle is still offered as a guess.
    """

    def __init__(self, low: Sequence[float], high: Sequence[float], radius: float = 0.25) -> None:
        self._low = np.asarray(low, dtype=float)
        self._span = np.asarray(high, dtype=float) - self._low
        self._radius = radius
        self._points = np.empty((0, self._low.size))
        self._cycles = np.empty((0, N_CYCLE))

    def guess(self, x: np.ndarray) -> np.ndarray:
        """(n, N_CYCLE) first guesses for the points x (n, d); NaN rows where none is near."""
        out = np.full((len(x), N_CYCLE), np.nan)
        if len(self._points) == 0 or len(x) == 0:
            return out
        u = (np.asarray(x, dtype=float) - self._low) / self._span
        d2 = ((u[:, None, :] - self._points[None, :, :]) ** 2).sum(axis=2)
        nearest = d2.argmin(axis=1)
        near = d2[np.arange(len(x)), nearest] <= self._radius ** 2
        out[near] = self._cycles[nearest[near]]
        return out

    def keep(self, x: np.ndarray, rows: np.ndarray, cycles: np.ndarray) -> None:
        """Remember the converged limit cycles of the points x (n, d) just evaluated."""
        ok = rows[:, _CONVERGED] > 0
        self._points = (np.asarray(x, dtype=float)[ok] - self._low) / self._span
        self._cycles = np.asarray(cycles)[ok]
