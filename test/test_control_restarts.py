"""The controller nodes' state when simulated time runs backwards (plant restart, looping
replay): each loop restarts as if new, with no error and no silent period (no ROS)."""
from __future__ import annotations

import numpy as np
import pytest

from swimmer_ros.control.gait_generator import GaitGenerator, GaitGeneratorParams
from swimmer_ros.control.navigator import Mission, Navigator
from swimmer_ros.control.restarts import GaitLoop, NavigationLoop, SpeedLoop
from swimmer_ros.control.speed import SpeedControllerParams
from swimmer_ros.gaits.table import GaitTable

NJ = 9
TABLE = GaitTable(set_points=[0.0, 0.5, 1.0],
                  profiles=[np.full(NJ, 0.1), np.full(NJ, 0.2), np.full(NJ, 0.4)],
                  wavelengths=[1.3, 1.2, 1.3], anchor_speeds=[0.3, 0.6, 1.0],
                  feedforward_speeds=[0.0, 0.3, 0.6, 1.0],
                  feedforward_frequencies=[0.0, 0.8, 1.0, 1.0], frequency_limit=1.0)
TIMES = np.arange(0.0, 4.0, 0.05)


def _speed_run(loop: SpeedLoop, times: np.ndarray, goal: float = 0.5) -> list:
    return [loop.update(goal, t, 0.1 + 0.05 * t, 0.0, 0.0) for t in times]


@pytest.mark.parametrize("controller", ["feedforward", "thesis"])
def test_speed_loop_restarts_when_time_goes_back(controller):
    params = SpeedControllerParams(controller=controller)
    loop = SpeedLoop(TABLE, params, 5.0)
    before = _speed_run(loop, TIMES)
    assert before[-1].frequency > 0.0
    after = _speed_run(loop, TIMES[:10])          # the plant restarted at 0
    fresh = _speed_run(SpeedLoop(TABLE, params, 5.0), TIMES[:10])
    assert loop.restarts == 1
    assert [c.frequency for c in after] == [c.frequency for c in fresh]
    assert [c.set_point for c in after] == [c.set_point for c in fresh]


def test_a_restart_on_the_time_jump_callback_is_not_repeated_by_the_next_message():
    loop = SpeedLoop(TABLE, SpeedControllerParams(), 5.0)
    _speed_run(loop, TIMES)
    loop.restart()                                # the ROS time-jump callback
    after = _speed_run(loop, TIMES[:5])
    assert loop.restarts == 1
    fresh = _speed_run(SpeedLoop(TABLE, SpeedControllerParams(), 5.0), TIMES[:5])
    assert [c.frequency for c in after] == [c.frequency for c in fresh]


def test_retuning_keeps_the_frequency_the_swimmer_is_at():
    loop = SpeedLoop(TABLE, SpeedControllerParams(), 5.0)
    _speed_run(loop, TIMES)
    f = loop.frequency
    loop.retune(SpeedControllerParams(controller="thesis"))
    assert loop.frequency == f and loop.restarts == 0


def _mission() -> Navigator:
    return Navigator(Mission(np.array([[0.0, 0.0], [3.0, 0.0], [3.0, 3.0]]),
                             np.array([0.5, 0.5, 0.0]), 0.3))


def _nav_run(loop: NavigationLoop, times: np.ndarray) -> tuple[list, list]:
    outputs, reported = [], []
    for t in times:
        fb = loop.feedback(t, 0.3, 0.0, 0.0, 1.0)
        outputs.append(loop.update(0.3 * t, 0.0, fb, t))
        reported.append(loop.progress_due(t, 2.0))
    return outputs, reported


def test_navigation_progress_resumes_at_once_when_time_goes_back():
    loop = NavigationLoop(5.0)
    loop.start(_mission())
    _, reported = _nav_run(loop, TIMES)
    assert sum(reported) == 8                     # 2 Hz over 4 s
    outputs, reported = _nav_run(loop, TIMES[:10])
    assert loop.restarts == 1
    assert reported[0] and sum(reported) == 1     # not silent until t passes 4 s again
    fresh = NavigationLoop(5.0)
    fresh.start(_mission())
    expected, _ = _nav_run(fresh, TIMES[:10])
    assert [o.distance_to_go for o in outputs] == [o.distance_to_go for o in expected]


def test_navigation_restart_on_the_callback_reports_progress_at_once():
    loop = NavigationLoop(5.0)
    loop.start(_mission())
    _nav_run(loop, TIMES)
    loop.restart()
    assert loop.progress_due(0.0, 2.0)
    loop.start(None)                              # idle: a restart has no mission to reset
    loop.restart()
    assert loop.navigator is None


def _gait_loop() -> GaitLoop:
    return GaitLoop(lambda: GaitGenerator(TABLE, GaitGeneratorParams()))


def test_gait_loop_restarts_from_rest_when_time_goes_back():
    loop = _gait_loop()
    loop.command(0.0, set_point=0.5, frequency=1.0, offset=0.0)
    loop.command(10.0, set_point=0.5, frequency=1.0, offset=0.1)
    loop.published(10.0)
    assert loop.refresh_due(0.2, 0.1)             # before the last trajectory: refresh now
    loop.command(0.2, set_point=0.5, frequency=1.0, offset=0.0)
    fresh = GaitGenerator(TABLE, GaitGeneratorParams())
    fresh.command(0.2, set_point=0.5, frequency=1.0, offset=0.0)
    assert loop.restarts == 1
    times = np.linspace(0.2, 1.0, 9)
    assert np.array_equal(loop.generator.joints_at(times), fresh.joints_at(times))


def test_gait_refresh_schedule():
    loop = _gait_loop()
    assert loop.refresh_due(0.0, 0.1)
    loop.published(1.0)
    assert not loop.refresh_due(1.05, 0.1)
    assert loop.refresh_due(1.1, 0.1)
    loop.restart()
    assert loop.refresh_due(0.0, 0.1)
