"""Gait optimizers: particle swarm and genetic algorithm as in the thesis (Ch. 3), and CMA-ES.

Every optimizer MAXIMIZES a vectorized objective ``(n, d) -> (n,)`` through ``ask``/``tell``
and is built by name::

    from swimmer_ros.optimizers import Bounds, make_optimizer, run
    opt = make_optimizer("pso", Bounds([0, 0, 0.2, 1], [10, 0.5, 3, 5]), population=100, seed=1)
    result = run(opt, objective, iterations=300)   # result.best_x, .best_fitness, .history
"""
from .base import (
    Bounds,
    History,
    Objective,
    OptimizationResult,
    Optimizer,
    available_optimizers,
    load_checkpoint,
    make_optimizer,
    run,
    save_checkpoint,
)
from .cmaes import CMAES, CMAESOptions
from .errors import ClusterError, OptimizerParameterError
from .executors import DaskExecutor, Executor, ProcessExecutor, SerialExecutor
from .ga import GAOptions, GeneticAlgorithm
from .pso import ParticleSwarm, PSOOptions

__all__ = [
    "CMAES", "Bounds", "CMAESOptions", "ClusterError", "DaskExecutor", "Executor", "GAOptions",
    "GeneticAlgorithm", "History", "Objective", "OptimizationResult", "Optimizer",
    "OptimizerParameterError", "PSOOptions", "ParticleSwarm", "ProcessExecutor",
    "SerialExecutor", "available_optimizers", "load_checkpoint", "make_optimizer", "run",
    "save_checkpoint",
]
