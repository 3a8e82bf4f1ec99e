"""The thesis's custom genetic algorithm (Ch. 3.2), fitness maximized.

Each parameter is its own binary chromosome (thesis: 7 bits for the exponent beta, 6 each
for amplitude, wavelength and period, so pass ``bits=(7, 6, 6, 6)`` for the (beta, A,
lambda, T) ordering; 8 bits each by default). One generation:

1. rank-based roulette selection of ceil(n/2) couples, never an individual with itself;
2. one crossover point inside every chromosome, giving two children per couple;
3. bit-flip mutation of the children (3 % per bit);
4. after the children are evaluated, the top 5 % of the parents (the elite) carry over and
   the lowest-fitness children are dropped to keep n individuals.

Points are always on the encoding grid, whose end points are the bounds.
"""
from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from .base import Bounds, Optimizer, check_option
from .errors import OptimizerParameterError


@dataclasses.dataclass(frozen=True)
class GAOptions:
    """``bits``: bits per parameter, one int for all or one per parameter (2..30);
    ``elitism``: fraction of the population carried over unchanged (rounded up);
    ``mutation_rate``: probability that any child bit flips."""

    bits: int | tuple[int, ...] = 8
    elitism: float = 0.05
    mutation_rate: float = 0.03

    def __post_init__(self) -> None:
        if isinstance(self.bits, Sequence):
            object.__setattr__(self, "bits", tuple(self.bits))
        for i, b in enumerate(self.bits if isinstance(self.bits, tuple) else (self.bits,)):
            check_option("ga", f"bits[{i}]", b, 2, 30, integer=True)
        check_option("ga", "elitism", self.elitism, 0.0, 0.5)
        check_option("ga", "mutation_rate", self.mutation_rate, 0.0, 0.5)


def _layout(n_bits: Sequence[int]) -> tuple[np.ndarray, np.ndarray]:
    """Per bit: which chromosome it belongs to and its position inside it, each (total,)."""
    chromosome = np.repeat(np.arange(len(n_bits)), n_bits)
    position = np.concatenate([np.arange(b) for b in n_bits])
    return chromosome, position


def decode(genomes: np.ndarray, n_bits: Sequence[int], bounds: Bounds) -> np.ndarray:
    """Genomes (n, sum(n_bits)) of 0/1, most significant bit first -> points (n, d).

    Code k of a b-bit chromosome maps linearly onto ``low + k / (2**b - 1) * (high - low)``.
    """
    chromosome, position = _layout(n_bits)
    n_bits = np.asarray(n_bits)
    starts = np.concatenate([[0], np.cumsum(n_bits)[:-1]])
    codes = np.add.reduceat(genomes * 2.0 ** (n_bits[chromosome] - 1 - position), starts, axis=1)
    return bounds.low + codes / (2.0 ** n_bits - 1) * bounds.span


def encode(x: np.ndarray, n_bits: Sequence[int], bounds: Bounds) -> np.ndarray:
    """Points (n, d) -> genomes (n, sum(n_bits)) of the nearest grid codes (inverse of ``decode``)."""
    chromosome, position = _layout(n_bits)
    n_bits = np.asarray(n_bits)
    levels = 2 ** n_bits - 1
    codes = np.clip(np.rint((x - bounds.low) / bounds.span * levels), 0, levels).astype(np.int64)
    shifts = n_bits[chromosome] - 1 - position
    return ((codes[:, chromosome] >> shifts) & 1).astype(np.uint8)


def select_couples(fitness: np.ndarray, n_couples: int, rng: np.random.Generator) -> np.ndarray:
    """Rank-based roulette: (n_couples, 2) indices of distinct parents.

    The worst individual gets one share of the wheel, the best n shares (ties ranked by
    index); the second parent of each couple is spun on the wheel without the first.
    Integer arithmetic throughout, so the draw is exact.
    """
    n = fitness.size
    ranks = np.empty(n, dtype=np.int64)
    ranks[np.argsort(fitness, kind="stable")] = np.arange(1, n + 1)
    cumulative = np.cumsum(ranks)
    first = np.searchsorted(cumulative, rng.integers(0, cumulative[-1], n_couples), side="right")
    # Remove the first parent's segment from each couple's wheel and spin again.
    without = cumulative - ranks[first, None] * (np.arange(n) >= first[:, None])
    spin = rng.integers(0, cumulative[-1] - ranks[first])
    second = (without <= spin[:, None]).sum(axis=1)
    return np.column_stack([first, second])


def crossover(a: np.ndarray, b: np.ndarray, n_bits: Sequence[int],
              rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """One cut per chromosome, at 1..b-1 bits from its start; children swap the tails.

    ``a``, ``b``: (m, total) parent genomes; returns the two (m, total) child arrays.
    """
    chromosome, position = _layout(n_bits)
    cuts = rng.integers(1, np.asarray(n_bits), size=(a.shape[0], len(n_bits)))
    head = position < cuts[:, chromosome]
    return np.where(head, a, b), np.where(head, b, a)


def mutate(genomes: np.ndarray, rate: float, rng: np.random.Generator) -> np.ndarray:
    """Flip every bit independently with probability ``rate``; returns a new array."""
    return genomes ^ (rng.random(genomes.shape) < rate).astype(genomes.dtype)


def _copy(a: np.ndarray | None) -> np.ndarray | None:
    return None if a is None else np.array(a)


class GeneticAlgorithm(Optimizer):
    """The thesis's GA (Ch. 3.2); ``ask()`` gives the children to evaluate. Maximizes fitness."""

    name = "ga"
    Options = GAOptions

    def __init__(self, bounds: Bounds, *, population: int, seed: int | None = None,
                 **options: Any) -> None:
        super().__init__(bounds, population=population, seed=seed, **options)
        bits = self.options.bits
        self._n_bits = bits if isinstance(bits, tuple) else (bits,) * bounds.dims
        if len(self._n_bits) != bounds.dims:
            raise OptimizerParameterError(
                f"ga: bits has {len(self._n_bits)} entries for {bounds.dims} parameters")
        # elitism <= 0.5 leaves room for children; round() absorbs 0.05 * 100 = 5.000...01.
        self._n_elite = math.ceil(round(self.options.elitism * self.population, 9))
        self._children = self._rng.integers(0, 2, (self.population, sum(self._n_bits)),
                                            dtype=np.uint8)
        self._genomes: np.ndarray | None = None
        self._fitness: np.ndarray | None = None

    @property
    def population_fitness(self) -> np.ndarray | None:
        """Fitness (n,) of the current parents (elite plus surviving children), or None
        before the first ``tell``."""
        return _copy(self._fitness)

    def _propose(self) -> np.ndarray:
        return decode(self._children, self._n_bits, self.bounds)

    def _update(self, x: np.ndarray, fitness: np.ndarray) -> None:
        if self._genomes is None:
            self._genomes, self._fitness = self._children, fitness.copy()
        else:
            elite = np.argsort(-self._fitness, kind="stable")[:self._n_elite]
            kept = np.argsort(-fitness, kind="stable")[:self.population - self._n_elite]
            self._genomes = np.concatenate([self._genomes[elite], self._children[kept]])
            self._fitness = np.concatenate([self._fitness[elite], fitness[kept]])
        couples = select_couples(self._fitness, math.ceil(self.population / 2), self._rng)
        first, second = crossover(self._genomes[couples[:, 0]], self._genomes[couples[:, 1]],
                                  self._n_bits, self._rng)
        children = np.concatenate([first, second])[:self.population]
        self._children = mutate(children, self.options.mutation_rate, self._rng)

    def _get_state(self) -> dict[str, Any]:
        return {"children": self._children.copy(), "genomes": _copy(self._genomes),
                "fitness": _copy(self._fitness)}

    def _set_state(self, state: Mapping[str, Any]) -> None:
        self._children = np.array(state["children"])
        self._genomes = _copy(state["genomes"])
        self._fitness = _copy(state["fitness"])
