"""Joint-trajectory following as ``joint_trajectory_controller`` (ros2_controllers) does it, no rclpy.

A :class:`Trajectory` is what a ``trajectory_msgs/JointTrajectory`` holds: a
start time and points, each with a ``time_from_start`` and joint positions,
optionally velocities and accelerations. :class:`TrajectoryFollower` samples
it the way the controller's ``spline`` interpolation does:

* between two points the polynomial is **quintic** when both give positions,
  velocities and accelerations (continuous acceleration), **cubic** with
  positions and velocities (continuous velocity; accelerations are the
  cubic's), **linear** with positions only (velocity constant per segment,
  acceleration 0);
* after the last point its position is **held** (velocity and acceleration 0);
* a new trajectory **replaces** the old one from its start time (a start of 0
  means "now", as a zero ``header.stamp`` does): the old one is followed up to
  that time, points at or before it are dropped, and the state of the old
  trajectory at the switch is joined to the first remaining point with a
  segment of the same kind, so the motion stays as smooth as the points allow
  (the legacy controller's splice, which ros2_controllers keeps for the
  transition from the current state to the first point). A trajectory whose
  start lies ahead waits (only one waits; a newer one replaces it); one with
  no point after the switch is refused.

Times are absolute [s] in the clock of whoever calls ``sample``; angles [rad].
"""
from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from swimmer_ros.errors import SwimmerError

__all__ = ["Trajectory", "TrajectoryError", "TrajectoryFollower"]

_EPS = 1e-9  # s; points closer than this to the switch time count as already reached


class TrajectoryError(SwimmerError, ValueError):
    """A joint trajectory is malformed, or has nothing left to execute."""


def _matrix(name: str, values: object, k: int, n: int | None) -> np.ndarray:
    try:
        a = np.array(values, dtype=np.float64)
    except (TypeError, ValueError):
        raise TrajectoryError(f"Trajectory: {name} must be numbers") from None
    if a.ndim != 2 or a.shape[0] != k or (n is not None and a.shape[1] != n):
        want = f"({k}, {n if n is not None else 'n'})"
        raise TrajectoryError(f"Trajectory: {name} has shape {a.shape}, expected {want}")
    bad = np.argwhere(~np.isfinite(a))
    if bad.size:
        i, j = (int(v) for v in bad[0])
        raise TrajectoryError(f"Trajectory: {name}[{i}][{j}]={float(a[i, j])!r} is not finite")
    a.setflags(write=False)
    return a


@dataclass(frozen=True, eq=False)
class Trajectory:
    """start [s] absolute (0 = when received); times (k,) time_from_start [s], >= 0 and
    strictly increasing, k >= 1; positions (k, n) [rad]; velocities (k, n) [rad/s] or None;
    accelerations (k, n) [rad/s^2] or None (only with velocities)."""

    start: float
    times: np.ndarray
    positions: np.ndarray
    velocities: np.ndarray | None = None
    accelerations: np.ndarray | None = None

    def __post_init__(self) -> None:
        start = float(self.start)
        if not math.isfinite(start) or start < 0.0:
            raise TrajectoryError(f"Trajectory: start={self.start!r} s is outside [0, inf) s")
        object.__setattr__(self, "start", start)
        times = np.array(self.times, dtype=np.float64).ravel()
        if times.size == 0:
            raise TrajectoryError("Trajectory: no points (an empty trajectory has nothing to follow)")
        if not np.all(np.isfinite(times)) or times[0] < 0.0:
            raise TrajectoryError(f"Trajectory: time_from_start must be finite and >= 0, got "
                                  f"{times.tolist()[:4]}")
        steps = np.diff(times)
        if np.any(steps <= 0.0):
            i = int(np.flatnonzero(steps <= 0.0)[0])
            raise TrajectoryError(f"Trajectory: time_from_start must increase strictly, but point "
                                  f"{i + 1} ({times[i + 1]!r} s) is not after point {i} "
                                  f"({times[i]!r} s)")
        times.setflags(write=False)
        object.__setattr__(self, "times", times)
        k = times.size
        positions = _matrix("positions", self.positions, k, None)
        n = positions.shape[1]
        if n == 0:
            raise TrajectoryError("Trajectory: points have no joints")
        object.__setattr__(self, "positions", positions)
        if self.velocities is not None:
            object.__setattr__(self, "velocities", _matrix("velocities", self.velocities, k, n))
        if self.accelerations is not None:
            if self.velocities is None:
                raise TrajectoryError("Trajectory: accelerations need velocities as well")
            object.__setattr__(self, "accelerations",
                               _matrix("accelerations", self.accelerations, k, n))

    @property
    def n_joints(self) -> int:
        return int(self.positions.shape[1])

    @property
    def order(self) -> int:
        """Highest derivative given: 0 positions only (linear), 1 + velocities (cubic),
        2 + accelerations (quintic)."""
        return 2 if self.accelerations is not None else (1 if self.velocities is not None else 0)

    @property
    def end(self) -> float:
        """Absolute time of the last point [s] (for start 0: relative to the switch)."""
        return self.start + float(self.times[-1])

    @classmethod
    def from_motion(cls, motion: Callable[[np.ndarray], np.ndarray], start: float, horizon: float,
                    interval: float, include_start: bool = True) -> Trajectory:
        """Sample ``motion(times) -> (k, 3, n)`` (angles, rates, accelerations) at ``start + i * interval``
        for i = 0 (1 without ``include_start``) .. ceil(horizon / interval): a quintic
        trajectory covering ``horizon`` [s]. Without the point at the start, a follower
        joins its current state to the first point, as a controller does with the usual
        first point at time_from_start > 0."""
        if not (interval > 0.0 and horizon > 0.0):
            raise TrajectoryError(f"Trajectory.from_motion: interval={interval!r} s and "
                                  f"horizon={horizon!r} s must both be > 0")
        count = int(math.ceil(horizon / interval - 1e-9)) + 1
        times = interval * np.arange(0 if include_start else 1, count)
        q = np.asarray(motion(start + times))  # (k, 3, n)
        return cls(start, times, q[:, 0], q[:, 1], q[:, 2])


def _coefficients(order: int, T: float, p0, v0, a0, p1, v1, a1) -> np.ndarray:
    """(6, n) polynomial coefficients c_i of p(tau) = sum c_i tau^i over a segment of duration T."""
    c = np.zeros((6, p0.size))
    c[0] = p0
    if order == 0:
        c[1] = (p1 - p0) / T
    elif order == 1:
        c[1] = v0
        c[2] = (3.0 * (p1 - p0) - (2.0 * v0 + v1) * T) / T ** 2
        c[3] = (-2.0 * (p1 - p0) + (v0 + v1) * T) / T ** 3
    else:
        c[1] = v0
        c[2] = 0.5 * a0
        h = p1 - p0
        c[3] = (20.0 * h - (8.0 * v1 + 12.0 * v0) * T - (3.0 * a0 - a1) * T ** 2) / (2.0 * T ** 3)
        c[4] = (-30.0 * h + (14.0 * v1 + 16.0 * v0) * T + (3.0 * a0 - 2.0 * a1) * T ** 2) / (2.0 * T ** 4)
        c[5] = (12.0 * h - 6.0 * (v1 + v0) * T + (a1 - a0) * T ** 2) / (2.0 * T ** 5)
    return c


_D1 = np.array([1.0, 2.0, 3.0, 4.0, 5.0])
_D2 = np.array([2.0, 6.0, 12.0, 20.0])


class _Pieces:
    """Piecewise polynomials over knots (m+1,) [s], coefficients (m, 6, n); held after the end."""

    def __init__(self, knots: np.ndarray, coefficients: np.ndarray, hold: np.ndarray) -> None:
        self.knots = np.array(knots, dtype=np.float64)
        self.coefficients = coefficients
        self.hold = hold

    @property
    def end(self) -> float:
        return float(self.knots[-1]) if self.knots.size else -math.inf

    def sample(self, times: np.ndarray) -> np.ndarray:
        """(k, 3, n) positions, velocities, accelerations at the times (k,)."""
        out = np.zeros((times.size, 3, self.hold.size))
        if not self.knots.size:
            out[:, 0] = self.hold
            return out
        i = np.clip(np.searchsorted(self.knots, times, side="right") - 1, 0, self.knots.size - 2)
        tau = np.maximum(times - self.knots[i], 0.0)
        c = self.coefficients[i]                      # (k, 6, n)
        powers = tau[:, None] ** np.arange(6)         # (k, 6)
        out[:, 0] = np.einsum("kp,kpn->kn", powers, c)
        out[:, 1] = np.einsum("kp,kpn->kn", _D1 * powers[:, :5], c[:, 1:])
        out[:, 2] = np.einsum("kp,kpn->kn", _D2 * powers[:, :4], c[:, 2:])
        held = times > self.knots[-1]
        out[held] = 0.0
        out[held, 0] = self.hold
        return out


class TrajectoryFollower:
    """``follower.set_trajectory(trajectory, now)``; ``follower.sample(t) -> (3, n)``.

    Holds ``initial`` positions (n,) [rad] (zeros by default) until the first
    trajectory. ``sample`` must be called with non-decreasing times (a plant's
    integrator does); a waiting trajectory takes over when ``t`` reaches its start.
    """

    def __init__(self, n_joints: int, initial: np.ndarray | None = None) -> None:
        if n_joints < 1:
            raise TrajectoryError(f"TrajectoryFollower: n_joints={n_joints!r} must be >= 1")
        self.n_joints = int(n_joints)
        hold = np.zeros(n_joints) if initial is None else np.array(initial, dtype=np.float64)
        if hold.shape != (n_joints,) or not np.all(np.isfinite(hold)):
            raise TrajectoryError(f"TrajectoryFollower: initial positions must be {n_joints} finite "
                                  f"values, got {hold!r}")
        self._last_t = -math.inf
        self._hold(hold)

    def _hold(self, positions: np.ndarray) -> None:
        self._active = _Pieces(np.empty(0), np.empty((0, 6, self.n_joints)), positions.copy())
        self._pending: tuple[float, Trajectory] | None = None

    def reset(self, positions: np.ndarray | None = None) -> None:
        """Drop every trajectory and hold ``positions`` (n,) [rad] (default: where the motion is now)."""
        if positions is None:
            hold = self._active.sample(np.array([self._last_t]))[0, 0]
        else:
            hold = np.array(positions, dtype=np.float64)
            if hold.shape != (self.n_joints,) or not np.all(np.isfinite(hold)):
                raise TrajectoryError(f"TrajectoryFollower: hold positions must be {self.n_joints} "
                                      f"finite values, got {hold!r}")
        self._hold(hold)

    def delay(self, seconds: float) -> None:
        """Shift the current motion ``seconds`` later (what a slowed playback fell behind); a
        waiting trajectory keeps its start."""
        a = self._active
        self._active = _Pieces(a.knots + float(seconds), a.coefficients, a.hold)

    @property
    def end(self) -> float:
        """Time from which the current motion is a hold [s] (-inf while holding)."""
        pending = self._pending[1].end if self._pending else -math.inf
        return max(self._active.end, pending)

    @property
    def waiting(self) -> bool:
        """A trajectory is waiting for its start time."""
        return self._pending is not None

    def set_trajectory(self, trajectory: Trajectory, now: float) -> float:
        """Accept ``trajectory`` at time ``now`` [s]; return the time it takes over [s].

        Raises :class:`TrajectoryError` (and keeps the current motion) if its joint
        count differs or no point lies after the switch time.
        """
        if trajectory.n_joints != self.n_joints:
            raise TrajectoryError(f"TrajectoryFollower: trajectory has {trajectory.n_joints} "
                                  f"joints, expected {self.n_joints}")
        now = float(now)
        start = trajectory.start if trajectory.start > 0.0 else now
        switch = max(start, now)
        if start + float(trajectory.times[-1]) <= switch + _EPS:
            raise TrajectoryError(
                f"TrajectoryFollower: every point is at or before the switch time {switch:.6g} s "
                f"(last point at {start + float(trajectory.times[-1]):.6g} s); nothing to follow")
        if switch > now + _EPS:
            self._pending = (start, trajectory)
        else:
            self._pending = None
            self._splice(start, switch, trajectory)
        return switch

    def sample(self, t: float | np.ndarray) -> np.ndarray:
        """(3, n) positions [rad], velocities [rad/s], accelerations [rad/s^2] at ``t`` [s], or
        (k, 3, n) at an array of k non-decreasing times (a waiting trajectory takes over
        within them at its start)."""
        times = np.atleast_1d(np.asarray(t, dtype=np.float64))
        out = np.empty((times.size, 3, self.n_joints))
        if times.size == 0:
            return out
        done = 0
        if self._pending is not None and times[-1] >= self._pending[0] - _EPS:
            start, trajectory = self._pending
            done = int(np.searchsorted(times, start - _EPS, side="left"))
            out[:done] = self._active.sample(times[:done])
            self._pending = None
            self._splice(start, start, trajectory)
        out[done:] = self._active.sample(times[done:])
        self._last_t = max(self._last_t, float(times[-1]))
        return out if np.ndim(t) else out[0]

    def _splice(self, start: float, switch: float, trajectory: Trajectory) -> None:
        state = self._active.sample(np.array([switch]))[0]
        absolute = start + trajectory.times
        keep = np.flatnonzero(absolute > switch + _EPS)
        order = trajectory.order
        knots = np.concatenate(([switch], absolute[keep]))
        p = np.vstack([state[0], trajectory.positions[keep]])
        zeros = np.zeros_like(trajectory.positions[keep])
        v = np.vstack([state[1], trajectory.velocities[keep] if order >= 1 else zeros])
        a = np.vstack([state[2], trajectory.accelerations[keep] if order >= 2 else zeros])
        coefficients = np.array([
            _coefficients(order, knots[i + 1] - knots[i], p[i], v[i], a[i], p[i + 1], v[i + 1], a[i + 1])
            for i in range(knots.size - 1)])
        self._active = _Pieces(knots, coefficients, p[-1].copy())
