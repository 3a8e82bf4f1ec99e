"""Objectives: the penalty subtracts (eqs. 3.2, 5.4), with the thesis's magnitude, and the
vectorised path scores a gait exactly as evaluating the gait object does."""
import numpy as np
import pytest

from swimmer_ros.errors import ParameterError
from swimmer_ros.optimization.objectives import (
    FAILED_FITNESS,
    AccelerationObjective,
    EfficiencyObjective,
    make_objective,
    shortfall_penalty,
)
from swimmer_ros.physics.evaluate import (
    STEADY_COLUMNS,
    maneuver_metrics,
    simulate,
    steady_state_dicts,
)

COL = {name: i for i, name in enumerate(STEADY_COLUMNS)}


def rows(*entries):
    """Steady-state rows from dicts of the columns that matter."""
    out = np.zeros((len(entries), len(STEADY_COLUMNS)))
    for i, entry in enumerate(entries):
        out[i, COL["converged"]] = 1.0
        for key, value in entry.items():
            out[i, COL[key]] = value
    return out


def test_shortfall_penalty_is_1e10_times_the_squared_shortfall_and_zero_above():
    assert shortfall_penalty(np.array([0.2]), 0.3)[0] == pytest.approx(1e10 * 0.1 ** 2)
    assert shortfall_penalty(np.array([0.3, 0.31, 2.0]), 0.3).tolist() == [0.0, 0.0, 0.0]


def test_efficiency_subtracts_the_penalty_below_the_desired_speed():
    objective = EfficiencyObjective("spline-a", 0.3)
    f = objective.fitness_from(rows({"speed": 0.35, "power_abs": 0.1, "power_net": 0.01},
                                    {"speed": 0.29, "power_abs": 0.1, "power_net": 0.01}))
    assert f[0] == pytest.approx(3.5)
    assert f[1] == pytest.approx(2.9 - 1e10 * 0.01 ** 2)
    assert f[1] < 0 < f[0]


def test_net_work_mode_divides_by_net_power():
    objective = EfficiencyObjective("spline-a", 0.3, work="net")
    f = objective.fitness_from(rows({"speed": 0.4, "power_abs": 0.1, "power_net": 0.02}))
    assert f[0] == pytest.approx(20.0)


@pytest.mark.parametrize("entry", [
    {"speed": 0.4, "power_abs": 0.1, "converged": 0.0},
    {"speed": 0.4, "power_abs": 0.0},
    {"speed": np.nan, "power_abs": 0.1},
    {"speed": 0.4, "power_abs": np.inf},
])
def test_failed_or_unsteady_simulations_get_the_finite_failure_fitness(entry):
    f = EfficiencyObjective("spline-a", 0.3).fitness_from(rows(entry))
    assert f[0] == FAILED_FITNESS and np.isfinite(f[0])
    assert FAILED_FITNESS < -1e10 * 1.0 ** 2  # below a swimmer at rest asked for 1 m/s


def test_acceleration_penalises_joint_power_above_10_w():
    objective = AccelerationObjective()
    f = objective.fitness_from([{"accel_avg": 0.7, "window_joint_power_peak": 9.9},
                                {"accel_avg": 0.7, "window_joint_power_peak": 12.0},
                                {"accel_avg": np.nan, "window_joint_power_peak": 1.0}])
    assert f[0] == pytest.approx(0.7)
    assert f[1] == pytest.approx(0.7 - 1e10 * 4.0)
    assert f[2] == FAILED_FITNESS


def test_efficiency_objective_matches_evaluating_the_gait_object():
    objective = EfficiencyObjective("spline-a", 0.05)
    x = np.array([[0.05, 0.1, 0.2, 0.35, 0.5, 1.2, 1.5], [0.1, 0.1, 0.3, 0.6, 0.9, 0.8, 1.0]])
    f = objective(x)
    for row, fitness in zip(x, f):
        steady = steady_state_dicts([objective.space.gait(row)])[0]
        assert steady["speed"] > 0.05
        assert fitness == pytest.approx(steady["te_abs"], rel=1e-12)


def test_acceleration_objective_matches_simulating_the_gait_object():
    objective = AccelerationObjective()
    x = np.array([[0.05, 0.1, 0.2, 0.35, 0.5, 1.3, 1.0]])
    metrics = maneuver_metrics(simulate([objective.space.gait(x[0])], 1.5)[0], 1.5)
    expected = metrics["accel_avg"] - 1e10 * max(metrics["window_joint_power_peak"] - 10, 0) ** 2
    assert objective(x)[0] == pytest.approx(expected, rel=1e-12)
    assert metrics["accel_avg"] > 0


def test_objectives_pickle_and_refuse_bad_settings():
    import pickle
    objective = EfficiencyObjective("exponential", 0.3)
    assert pickle.loads(pickle.dumps(objective)) == objective
    with pytest.raises(ParameterError, match="desired_speed"):
        EfficiencyObjective("spline-a", -0.1)
    with pytest.raises(ParameterError, match="work='recovery'"):
        EfficiencyObjective("spline-a", 0.3, work="recovery")
    with pytest.raises(ParameterError, match="needs a desired speed"):
        make_objective("efficiency", "spline-a")
    with pytest.raises(ParameterError, match="acceleration"):
        EfficiencyObjective("acceleration", 0.3)


@pytest.mark.parametrize("objective", [EfficiencyObjective("spline-a", 0.3),
                                       EfficiencyObjective("exponential", 0.3, work="net"),
                                       AccelerationObjective()])
def test_rows_score_the_same_whatever_block_they_come_in(objective):
    """What the executors rely on for bit-identical runs: fitness per row does not depend on
    how the population is split into blocks."""
    space = objective.space
    rng = np.random.default_rng(7)
    x = np.array(space.low) + rng.random((7, space.dims)) * (np.array(space.high) - np.array(space.low))
    whole = objective(x)
    assert np.all(np.isfinite(whole))
    np.testing.assert_array_equal(whole, np.concatenate([objective(x[:3]), objective(x[3:4]),
                                                         objective(x[4:])]))
