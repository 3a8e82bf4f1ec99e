"""The plant's refusal, counting, latency and reset logic (no ROS)."""
import numpy as np
import pytest

from swimmer_ros.control.trajectory import Trajectory, TrajectoryError
from swimmer_ros.errors import SimulationError
from swimmer_ros.physics.limits import THESIS_LIMITS
from swimmer_ros.physics.params import SwimmerParams
from swimmer_ros.sim.plant import PlantCore

PARAMS = SwimmerParams()
N = PARAMS.n_joints
MAX_LEAD = 10.0
HEAD = np.array([1.0, 2.0, 0.5, 0.0, 0.0, 0.0])


class FakeClock:
    def __init__(self) -> None:
        self.now = 0.0

    def __call__(self) -> float:
        return self.now


def _trajectory(start: float, angle: float = 0.3) -> Trajectory:
    times = np.array([0.1, 0.2, 0.3])
    return Trajectory(start, times, np.full((3, N), angle))


def _core(**kwargs) -> PlantCore:
    return PlantCore(PARAMS, HEAD, period=0.05, steps=10, **kwargs)


def test_a_followed_trajectory_bends_the_joints_and_time_advances():
    core = _core()
    core.accept(_trajectory(0.0), MAX_LEAD)
    for _ in range(8):
        sample, error = core.advance()
    assert error is None
    assert core.t == pytest.approx(0.4)
    assert np.allclose(sample.joints[0], 0.3, atol=1e-6)
    assert core.counters["trajectories"] == 1


@pytest.mark.parametrize("trajectory, reason", [(_trajectory(0.0, 2.5), "max_joint_angle"),
                                                (_trajectory(20.0), "max_lead")])
def test_refused_trajectories_are_counted_and_leave_the_motion_alone(trajectory, reason):
    core = _core()
    with pytest.raises(TrajectoryError, match=reason):
        core.accept(trajectory, MAX_LEAD)
    assert core.counters["refused"] == 1 and core.counters["trajectories"] == 0
    sample, _ = core.advance()
    assert np.allclose(sample.joints[0], 0.0)


def test_a_trajectory_a_full_period_old_is_late():
    core = _core()
    for _ in range(4):
        core.advance()
    core.accept(_trajectory(0.16), MAX_LEAD)    # 0.04 s old: on time
    core.accept(_trajectory(0.15), MAX_LEAD)    # 0.05 s old: one control period
    assert core.counters["late"] == 1


def test_latency_is_timed_from_the_odometry_it_answers():
    clock = FakeClock()
    core = _core(clock=clock)
    core.published("a")
    clock.now = 0.004
    core.published("b")
    core.accept(_trajectory(0.0), MAX_LEAD, key="a", arrival=0.010)
    core.accept(_trajectory(0.0), MAX_LEAD, key="unknown", arrival=0.011)
    assert core.latencies() == [pytest.approx(0.010)]


def test_reset_returns_to_the_initial_pose_at_rest_keeping_time():
    core = _core()
    core.accept(_trajectory(0.0, 1.0), MAX_LEAD)
    for _ in range(20):
        core.advance()
    moved = core.sample()
    core.reset()
    sample = core.sample()
    assert core.t == pytest.approx(1.0)
    assert not np.allclose(moved.joints[0], 0.0)
    assert np.allclose(sample.joints[0], 0.0)
    assert np.allclose(sample.head[:3], HEAD[:3])


def test_a_failed_simulation_holds_the_last_good_pose_at_rest_and_goes_on():
    """Joint rates of 1e6 rad/s make the integration fail (issue #12): the swimmer must not
    teleport to its initial pose; it holds the last good pose at rest, the clock runs on.
    Without joint limits: with them this trajectory is refused before it runs."""
    core = _core(limits=THESIS_LIMITS)
    core.accept(_trajectory(0.0), MAX_LEAD)
    for _ in range(6):
        good, _ = core.advance()
    n, t = N, core.t
    wild = Trajectory(t, np.array([0.05, 0.1]), np.array([np.full(n, 0.3), np.full(n, -0.3)]),
                      np.array([np.full(n, 1e6), np.full(n, -1e6)]),
                      np.array([np.full(n, 1e12), np.full(n, -1e12)]))
    core.accept(wild, MAX_LEAD)
    sample, error = core.advance()
    assert isinstance(error, SimulationError)
    assert core.counters["simulation_errors"] == 1
    assert sample.t == pytest.approx(t + 0.05)
    assert np.array_equal(sample.head[:3], good.head[:3])    # not HEAD: no teleport
    assert np.all(sample.head[3:] == 0.0)
    assert np.allclose(sample.joints[0], good.joints[0]) and np.all(sample.joints[1:] == 0.0)
    after, error = core.advance()
    assert error is None and after.t == pytest.approx(t + 0.1)
    assert np.allclose(after.head[:3], good.head[:3], atol=1e-9)   # held, at rest
    core.accept(_trajectory(core.t, 0.1), MAX_LEAD)                  # and a new trajectory moves it
    for _ in range(4):
        moved, error = core.advance()
    assert error is None and not np.allclose(moved.joints[0], good.joints[0])
