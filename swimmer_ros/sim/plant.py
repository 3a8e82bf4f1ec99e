"""The simulated plant without ROS: the swimmer, the trajectory it follows, the refusal
of trajectories, the counters, the odometry -> trajectory latencies and the reset.

Simulated time starts at ``t0`` and only moves forward: a reset puts the swimmer back
at its initial pose, at rest, at the current time. A failed simulation step (the state
became non-finite) never teleports the swimmer: it holds the last good pose, at rest, with
the joints held where they were, from the end of the failed chunk (so the clock never
stalls or runs back), until a new trajectory moves it.
"""
from __future__ import annotations

import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from swimmer_ros.control.errors import TrajectoryError
from swimmer_ros.control.trajectory import Trajectory, TrajectoryFollower
from swimmer_ros.physics.errors import SimulationError
from swimmer_ros.physics.params import SwimmerParams
from swimmer_ros.physics.simulator import Swimmer, SwimmerSample

LATENCY_WINDOW = 4096   # latencies kept
_ODOM_KEPT = 64         # odometry send times kept for matching answers
COUNTERS = ("trajectories", "refused", "late", "simulation_errors")


@dataclass(frozen=True)
class Limits:
    """max_joint_angle [rad]: trajectories beyond it are refused; max_lead [s]: trajectories
    stamped further ahead of the plant clock are refused."""

    max_joint_angle: float
    max_lead: float


class PlantCore:
    """``advance() -> sample`` one publish period; ``accept(trajectory, ...)`` or a
    TrajectoryError naming the reason. ``clock``: wall seconds for the latencies."""

    def __init__(self, swimmer: SwimmerParams, head: np.ndarray, period: float, steps: int,
                 t0: float = 0.0, clock: Callable[[], float] = time.perf_counter) -> None:
        self._params = swimmer
        self._head = np.array(head, dtype=float)
        self.period = float(period)
        self.steps = int(steps)
        self._clock = clock
        self.counters = dict.fromkeys(COUNTERS, 0)
        self._odom_wall: dict[object, float] = {}
        self._odom_order: deque[object] = deque(maxlen=_ODOM_KEPT)
        self._latencies: deque[float] = deque(maxlen=LATENCY_WINDOW)
        self.reset(t0)

    @property
    def t(self) -> float:
        """Simulated time [s]."""
        return self.sim.t

    def reset(self, t0: float | None = None) -> None:
        """The swimmer at its initial pose, at rest, at ``t0`` [s] (default: now), following
        no trajectory."""
        self._hold(self._head, np.zeros(self._params.n_joints), self.t if t0 is None else t0)

    def _hold(self, head: np.ndarray, joints: np.ndarray, t0: float) -> None:
        """At rest from t0 [s]: head link pose ``head[:3]``, joint angles ``joints`` (n-1,)."""
        self.sim = Swimmer(self._params, head=np.r_[head[:3], 0.0, 0.0, 0.0], t0=t0)
        self.follower = TrajectoryFollower(self._params.n_joints, initial=joints)
        self._last_good = self.sample()

    def sample(self) -> SwimmerSample:
        return self.sim.sample(self.follower.sample)

    def advance(self) -> tuple[SwimmerSample, SimulationError | None]:
        """One publish period; on a simulation error the swimmer holds the last good sample's
        pose at rest from the period's end, and the error is returned beside that sample."""
        target = self.t + self.period
        try:
            sample = self.sim.advance(self.period / self.steps, self.steps, self.follower.sample)
        except SimulationError as exc:
            self.counters["simulation_errors"] += 1
            good = self._last_good
            self._hold(good.head, good.joints[0], target)
            return self._last_good, exc
        self._last_good = sample
        return sample, None

    def published(self, key: object) -> None:
        """An odometry with stamp ``key`` went out now (answers stamped with it are timed)."""
        if len(self._odom_order) == self._odom_order.maxlen:
            self._odom_wall.pop(self._odom_order[0], None)
        self._odom_order.append(key)
        self._odom_wall[key] = self._clock()

    def latencies(self) -> list[float]:
        """Odometry publish -> trajectory arrival [wall s], most recent ``LATENCY_WINDOW``."""
        return list(self._latencies)

    def accept(self, trajectory: Trajectory, limits: Limits, key: object = None,
               arrival: float | None = None) -> None:
        """Follow ``trajectory`` from now, or raise TrajectoryError (counted as refused).
        ``key``: the stamp it answers; ``arrival``: its arrival [wall s] (default: now)."""
        arrival = self._clock() if arrival is None else arrival
        now = self.t
        try:
            peak = float(np.abs(trajectory.positions).max())
            if peak > limits.max_joint_angle:
                raise TrajectoryError(f"a joint angle of {peak:.3g} rad exceeds max_joint_angle="
                                      f"{limits.max_joint_angle:g} rad")
            if trajectory.start > now + limits.max_lead:
                raise TrajectoryError(
                    f"stamp {trajectory.start:.3f} s is {trajectory.start - now:.3f} s ahead of the "
                    f"plant clock ({now:.3f} s, max_lead={limits.max_lead:g} s): are all nodes "
                    f"running with use_sim_time:=true?")
            self.follower.set_trajectory(trajectory, now)
        except TrajectoryError:
            self.counters["refused"] += 1
            raise
        self.counters["trajectories"] += 1
        if trajectory.start > 0.0 and now - trajectory.start >= self.period - 1e-9:
            self.counters["late"] += 1   # a full control period after its stamp
        sent = self._odom_wall.get(key)
        if sent is not None:
            self._latencies.append(arrival - sent)
