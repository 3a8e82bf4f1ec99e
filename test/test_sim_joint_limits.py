"""The plant's joint limits without ROS: the limits' validation, refusal of trajectories with
the joint and the numbers, saturation of what only the simulation shows, and defaults that
the committed gait table's gaits respect."""
import math
from dataclasses import replace

import numpy as np
import pytest

from swimmer_ros.control.gait_generator import GaitGenerator
from swimmer_ros.control.trajectory import Trajectory, TrajectoryError
from swimmer_ros.errors import ParameterError
from swimmer_ros.gaits.table import GaitTable
from swimmer_ros.physics.limits import THESIS_LIMITS, JointLimits
from swimmer_ros.physics.params import SwimmerParams
from swimmer_ros.resources import config_path
from swimmer_ros.sim.joint_limits import JointLimitError, check_trajectory
from swimmer_ros.sim.plant import PlantCore

PARAMS = SwimmerParams()
N = PARAMS.n_joints
NAMES = [f"joint_{j + 1}" for j in range(N)]
PERIOD, STEPS = 0.05, 10
TABLE = GaitTable.read_yaml(config_path("gait_table.yaml"))


class FakeClock:
    """The core's wall clock (latencies only): the limits must not depend on it."""

    def __init__(self) -> None:
        self.now = 100.0

    def __call__(self) -> float:
        return self.now


def _core(limits: JointLimits = JointLimits()) -> PlantCore:
    return PlantCore(PARAMS, np.zeros(6), PERIOD, STEPS, clock=FakeClock(), limits=limits,
                     joint_names=NAMES)


def _gait(set_point: float, frequency: float, brake: float = 0.0, duration: float = 12.0):
    """The table's gait as the gait generator makes it, and as one trajectory from rest."""
    generator = GaitGenerator(TABLE, swimmer=PARAMS)
    generator.command(0.0, set_point, frequency, 0.0, brake)
    return generator, Trajectory.from_motion(generator.joints_at, 0.0, duration, PERIOD)


def _run(core: PlantCore, until: float) -> list:
    samples = []
    while core.t < until - 1e-9:
        sample, error = core.advance()
        assert error is None
        samples.append(sample)
    return samples


# -- the limits -------------------------------------------------------------------------------

@pytest.mark.parametrize("name, value, message", [
    ("max_joint_velocity", -1.0, "JointLimits: max_joint_velocity=-1.0 rad/s is outside (0, "),
    ("max_joint_acceleration", 0.0, "max_joint_acceleration=0.0 rad/s^2 is outside (0, "),
    ("max_joint_effort", math.nan, "max_joint_effort=nan N m is outside (0, "),
    ("max_joint_power", "ten", "max_joint_power='ten' is not a number; give one in (0, "),
    ("max_joint_angle", 4.0, "max_joint_angle=4.0 rad is outside (0, 3.14159]"),
])
def test_a_bad_limit_names_the_field_the_value_and_the_range(name, value, message):
    with pytest.raises(ParameterError, match=message.replace("(", r"\(").replace("^", r"\^")):
        JointLimits(**{name: value})


def test_limits_build_from_a_mapping_and_inf_means_none():
    limits = JointLimits(**{"max_joint_velocity": 5, "max_joint_power": math.inf})
    assert limits.max_joint_velocity == 5.0 and isinstance(limits.max_joint_velocity, float)
    assert limits.max_joint_power == math.inf
    assert all(v == math.inf for v in vars(THESIS_LIMITS).values())
    assert JointLimits().max_joint_power == 10.0   # the thesis's servo (eq. 5.4)


def test_tightened_takes_the_smaller_limit_per_field_and_a_looser_one_changes_nothing():
    robot = JointLimits(max_joint_velocity=8.0, max_joint_power=5.0)
    run_time = replace(THESIS_LIMITS, max_joint_power=2.0, max_joint_velocity=50.0)
    tight = robot.tightened(run_time)
    assert tight == replace(robot, max_joint_power=2.0)   # 50 rad/s above 8: no effect
    assert robot.tightened(THESIS_LIMITS) == robot and THESIS_LIMITS.tightened(robot) == robot
    assert "max_joint_power=2 W" in tight.summary() and "max_joint_velocity=8 rad/s" in tight.summary()


# -- refused ----------------------------------------------------------------------------------

def _points(**given) -> Trajectory:
    times = np.array([0.05, 0.1, 0.15])
    positions = np.zeros((3, N))
    return Trajectory(0.0, times, given.pop("positions", positions), **given)


def _bad(values: np.ndarray, point: int, joint: int, value: float) -> np.ndarray:
    values = values.copy()
    values[point, joint] = value
    return values


@pytest.mark.parametrize("trajectory, reason, message", [
    (_points(positions=_bad(np.zeros((3, N)), 2, 4, -2.5)), "position",
     "joint_5: position -2.5 rad at point 2 (time_from_start 0.15 s) is beyond max_joint_angle=2 rad"),
    (_points(velocities=_bad(np.zeros((3, N)), 1, 0, 1e6)), "velocity",
     "joint_1: velocity 1e+06 rad/s at point 1 (time_from_start 0.1 s) is beyond "
     "max_joint_velocity=20 rad/s"),
    (_points(velocities=np.zeros((3, N)), accelerations=_bad(np.zeros((3, N)), 0, 8, 1e12)),
     "acceleration", "joint_9: acceleration 1e+12 rad/s^2 at point 0 (time_from_start 0.05 s) "
     "is beyond max_joint_acceleration=500 rad/s^2"),
    # issue #12: joints switching +-2 rad every 0.05 s moved the 1 m swimmer at 29.7 m/s
    (_points(positions=np.array([np.full(N, 2.0), np.full(N, -2.0), np.full(N, 2.0)])),
     "velocity", "joint_1: velocity -80 rad/s at the linear segment from point 0 to 1 "
     "(0.05 to 0.1 s) is beyond max_joint_velocity=20 rad/s"),
])
def test_a_trajectory_beyond_a_limit_is_refused_with_the_joint_and_the_numbers(
        trajectory, reason, message):
    core = _core()
    with pytest.raises(JointLimitError) as caught:
        core.accept(trajectory, max_lead=10.0)
    assert str(caught.value) == message and caught.value.reason == reason
    assert core.counters["refused"] == 1 and core.counters[f"refused_{reason}"] == 1
    assert core.counters["trajectories"] == 0
    sample, error = core.advance()   # the plant goes on, holding its pose
    assert error is None and np.allclose(sample.joints, 0.0)


def test_without_limits_nothing_is_refused():
    check_trajectory(_points(velocities=np.full((3, N), 1e6)), THESIS_LIMITS, NAMES)


def test_a_malformed_trajectory_is_still_refused_for_its_shape():
    core = _core()
    with pytest.raises(TrajectoryError, match="2 joints, expected 9"):
        core.accept(Trajectory(0.0, [0.1], np.full((1, 2), 9.0)), max_lead=10.0)
    assert core.counters["refused"] == 1 and core.counters["refused_position"] == 0


# -- saturated --------------------------------------------------------------------------------

def test_a_join_too_fast_for_the_limits_is_slowed_not_refused():
    """Each point is within the limits, but the join from rest to the first point, 0.01 s
    ahead, asks 100 rad/s: the plant runs it at the velocity limit and arrives later."""
    limits = replace(THESIS_LIMITS, max_joint_velocity=5.0)
    core = _core(limits)
    core.accept(Trajectory(0.0, [0.01, 1.0], np.full((2, N), 1.0)), max_lead=10.0)
    samples = _run(core, 0.4)
    rates = np.array([np.abs(s.joints[1]).max() for s in samples])
    assert rates.max() <= limits.max_joint_velocity * (1 + 1e-9)
    assert core.counters["saturated_velocity"] >= 5 and core.counters["limits_unmet"] == 0
    angles = np.array([s.joints[0, 0] for s in samples])
    assert np.all(np.diff(angles) >= 0) and angles[-1] == pytest.approx(1.0, abs=1e-6)
    # full rate it would be there after the first chunk; at 5 rad/s it takes > 0.2 s
    assert np.flatnonzero(angles > 0.999)[0] * PERIOD >= 0.2
    assert core.counters["trajectories"] == 1 and core.counters["refused"] == 0


@pytest.mark.parametrize("field, key", [("max_joint_power", "joint_power"),
                                        ("max_joint_effort", "torque")])
def test_power_and_effort_beyond_the_limit_slow_the_motion_to_it(field, key):
    """The acceleration gait from rest, with the limit at a third of its unlimited peak: every
    published sample stays within it, counted, and the swimmer is slower for it."""
    _, trajectory = _gait(1.0, TABLE.frequency_limit, duration=4.0)
    free = _core(THESIS_LIMITS)
    free.accept(trajectory, max_lead=10.0)
    unlimited = _run(free, 4.0)
    peak = max(np.abs(getattr(s, key)).max() for s in unlimited)
    limits = replace(THESIS_LIMITS, **{field: peak / 3})
    core = _core(limits)
    core.accept(trajectory, max_lead=10.0)
    limited = _run(core, 4.0)
    worst = max(np.abs(getattr(s, key)).max() for s in limited)
    assert worst <= peak / 3
    reason = field.removeprefix("max_joint_")
    assert core.counters[f"saturated_{reason}"] > 0 and core.counters["limits_unmet"] == 0
    assert limited[-1].com[0] < 0.9 * unlimited[-1].com[0]
    assert all(v == 0 for k, v in free.counters.items() if k.startswith("saturated_"))


def test_the_first_try_is_the_unlimited_motion_to_rounding():
    """Within the limits the plant runs exactly what it ran before limits existed."""
    _, trajectory = _gait(0.59, 1.0, duration=2.0)
    a, b = _core(THESIS_LIMITS), _core(JointLimits(max_joint_power=1e5, max_joint_effort=1e4))
    for core in (a, b):
        core.accept(trajectory, max_lead=10.0)
    for sa, sb in zip(_run(a, 2.0), _run(b, 2.0)):
        assert np.array_equal(sa.head, sb.head) and np.array_equal(sa.joints, sb.joints)


# -- the defaults and the committed gait table ------------------------------------------------

def _table_gaits():
    gaits = [pytest.param(sp, TABLE.feedforward(v), 0.0, id=f"anchor{k}")
             for k, (sp, v) in enumerate(zip(TABLE.set_points, TABLE.anchor_speeds))]
    return gaits + [pytest.param(0.0, TABLE.brake_frequency, 1.0, id="braking")]


@pytest.mark.parametrize("set_point, frequency, brake", _table_gaits())
def test_every_gait_of_the_committed_table_runs_steady_within_the_default_limits(
        set_point, frequency, brake):
    """Each gait of config/gait_table.yaml (the efficient anchors; set point 1 is the
    acceleration gait) and the braking gait, run through the plant without limits: over its
    last two periods every RK4 stage's joint motion and every sample's torque and power
    stay within the defaults, so with the defaults nothing is refused or saturated there."""
    generator, trajectory = _gait(set_point, frequency, brake)
    limits = JointLimits()
    check_trajectory(trajectory, limits, NAMES)                 # nothing refused
    end = trajectory.end
    steady = end - 2.0 / frequency
    core = _core(THESIS_LIMITS)
    core.accept(trajectory, max_lead=10.0)
    # not the sample at the trajectory's end, where the plant stops the joints and holds them
    samples = [s for s in _run(core, end) if steady < s.t < end - 1e-9]
    stages = steady + 0.5 * (PERIOD / STEPS) * np.arange(int(2 * (end - steady) / (PERIOD / STEPS)))
    q = generator.joints_at(stages)
    assert np.abs(q[:, 0]).max() <= limits.max_joint_angle
    assert np.abs(q[:, 1]).max() <= limits.max_joint_velocity
    assert np.abs(q[:, 2]).max() <= limits.max_joint_acceleration
    assert max(np.abs(s.torque).max() for s in samples) <= limits.max_joint_effort
    power = max(np.abs(s.joint_power).max() for s in samples)
    if set_point < 1.0 or brake:
        assert power <= limits.max_joint_power
    else:
        # The acceleration gait held its 10 W over the 1.5 s start it was optimized for;
        # held steady at ~1 m/s it needs a little more, and the plant slows it to 10 W.
        assert limits.max_joint_power < power < 1.1 * limits.max_joint_power
