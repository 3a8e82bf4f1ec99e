"""Picklable objectives that misbehave on purpose, for the executor fault tests.

Kept apart from the test modules so a spawned worker imports only numpy to unpickle them.
"""
import os
import signal
import time
from pathlib import Path

import numpy as np


def quadratic(x: np.ndarray) -> np.ndarray:
    return -np.sum((x - 0.5) ** 2, axis=1)


class DieOnce:
    """Kills its worker process the first time it is called (``marker`` records that)."""

    def __init__(self, marker: str) -> None:
        self.marker = marker

    def __call__(self, x: np.ndarray) -> np.ndarray:
        if not Path(self.marker).exists():
            Path(self.marker).touch()
            os.kill(os.getpid(), signal.SIGKILL)
        return quadratic(x)


def die_always(x: np.ndarray) -> np.ndarray:
    os.kill(os.getpid(), signal.SIGKILL)
    return quadratic(x)


def hang(x: np.ndarray) -> np.ndarray:
    time.sleep(3600)
    return quadratic(x)


def warm_up() -> None:
    """Import and compile the physics in a worker before a test times anything."""
    from swimmer_ros.gait_optimization.objectives import EfficiencyObjective

    objective = EfficiencyObjective("spline-a", 0.1)
    objective(objective.space.bounds.low[None, :] + 0.5 * objective.space.bounds.span)
