"""Joint limits and steady-state classification: the peak joint angle is exact, one limit
serves the plant and evaluation, and diverged rows are told apart from results."""
import math

import numpy as np
import pytest

from swimmer_ros.errors import ParameterError
from swimmer_ros.gaits.families import Exponential, SplineA
from swimmer_ros.physics.evaluate import STEADY_COLUMNS, statuses, steady_state, steady_state_dicts
from swimmer_ros.physics.limits import (
    DIVERGED,
    JOINT_LIMIT,
    MAX_JOINT_ANGLE,
    STATUSES,
    STEADY,
    THESIS_LIMITS,
    JointLimits,
    diverged_rows,
    peak_joint_angles,
)
from swimmer_ros.physics.params import SwimmerParams
from swimmer_ros.robot.description import default_robot

PARAMS = SwimmerParams()


@pytest.mark.parametrize("gait", [Exponential(amplitude=0.01, exponent=4.0, offset=0.3),
                                  SplineA(nodes=(0.1, 0.3, 0.02, 0.6, 0.9), offset=-0.2)])
def test_the_peak_joint_angle_is_the_largest_sampled_angle(gait):
    coefs = gait.coefficients(PARAMS)
    times = np.linspace(0.0, gait.ramp_time + 3 * gait.period, 20001)
    sampled = max(np.abs(coefs.joints(t)[0]).max() for t in times)
    assert peak_joint_angles([coefs])[0] == pytest.approx(sampled, rel=1e-6)


def test_the_plant_and_evaluation_read_one_limit():
    plant = pytest.importorskip("swimmer_ros.nodes.plant")
    from rclpy.parameter import Parameter
    defaults = {spec.name: spec.default for spec in plant.parameter_specs()
                if not isinstance(spec.default, Parameter.Type)}   # those a file must give
    assert defaults["max_joint_angle"] == math.inf   # a tightening; the robot file's limit holds
    assert (plant.plant_config(defaults).joint_limits.max_joint_angle
            == default_robot().limits.max_joint_angle == JointLimits().max_joint_angle
            == MAX_JOINT_ANGLE)
    with pytest.raises(ParameterError, match="max_joint_angle=4.0 rad is outside"):
        plant.plant_config({**defaults, "max_joint_angle": 4.0})
    with pytest.raises(ParameterError, match="max_joint_angle=4.0 rad is outside"):
        JointLimits(4.0)


def test_gaits_beyond_the_limit_are_not_simulated_and_the_rest_are_unchanged():
    inside = Exponential(amplitude=0.001, exponent=7.0)
    beyond = Exponential(amplitude=0.334, exponent=9.03)   # in range, ~1000 rad at the tail
    rows = steady_state([inside, beyond, inside], PARAMS)
    assert statuses(rows, PARAMS).tolist() == [STEADY, JOINT_LIMIT, STEADY]
    assert np.array_equal(rows[0], steady_state([inside], PARAMS)[0], equal_nan=True)
    assert rows[1, STEADY_COLUMNS.index("cycles")] == 0 and np.isnan(rows[1, 0])
    refused = steady_state_dicts([beyond], PARAMS)[0]
    assert refused["status"] == "joint_limit" and refused["speed"] is None


def test_non_finite_or_absurd_rows_are_diverged():
    rows = np.ones((4, len(STEADY_COLUMNS)))
    rows[:, STEADY_COLUMNS.index("tail_amplitude")] = 0.2
    rows[1, STEADY_COLUMNS.index("speed")] = np.nan
    rows[2, STEADY_COLUMNS.index("tail_amplitude")] = -2e300
    rows[3, STEADY_COLUMNS.index("power_abs")] = np.inf
    assert diverged_rows(rows, STEADY_COLUMNS, PARAMS.body_length).tolist() == [
        False, True, True, True]
    assert [STATUSES[c] for c in statuses(rows, PARAMS)] == ["steady"] + ["diverged"] * 3
    assert DIVERGED == STATUSES.index("diverged")


def test_the_thesis_way_simulates_every_gait_its_bounds_allow():
    beyond = Exponential(amplitude=0.334, exponent=9.03)
    row = steady_state_dicts([beyond], PARAMS, limits=THESIS_LIMITS)[0]
    assert row["status"] != "joint_limit" and row["cycles"] > 0
