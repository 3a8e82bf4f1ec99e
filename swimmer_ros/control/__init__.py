"""Controllers of the swimmer (thesis Ch. 5.4), pure Python + numpy, no rclpy.

* :mod:`~swimmer_ros.control.angles`: angle wrapping and differences.
* :mod:`~swimmer_ros.control.filters`: step clock, rate limiter, low-pass,
  cycle-averaging speed filter, and the control errors.
* :mod:`~swimmer_ros.control.pid`: PID with limits, anti-windup, filtered derivative.
* :mod:`~swimmer_ros.control.speed`: speed controller of Fig. 5.8 (PID amplitude
  set point + frequency feedforward).
* :mod:`~swimmer_ros.control.navigator`: virtual-swimmer waypoint navigator with
  offset turning (Ch. 5.4.2).

Every block is step-based, ``update(..., t) -> output`` at explicit absolute
time ``t`` [s], deterministic, with ``reset()``, so ROS nodes and the
in-process simulator wrap the same objects.
"""
from swimmer_ros.control.angles import angle_difference, wrap_angle
from swimmer_ros.control.errors import ControlInputError, ControlParameterError, MissionError
from swimmer_ros.control.filters import CycleAverageFilter, LowPassFilter, RateLimiter
from swimmer_ros.control.navigator import Mission, Navigator, NavigatorGains, NavigatorOutput
from swimmer_ros.control.pid import Pid, PidGains, PidOutput
from swimmer_ros.control.speed import (
    CONTROLLERS,
    FeedforwardParams,
    FeedforwardSpeedController,
    FrequencyMap,
    SpeedCommand,
    SpeedControllerParams,
    ThesisSpeedController,
    make_speed_controller,
)

__all__ = [
    "CONTROLLERS",
    "FeedforwardParams",
    "FeedforwardSpeedController",
    "ControlInputError",
    "ControlParameterError",
    "CycleAverageFilter",
    "FrequencyMap",
    "LowPassFilter",
    "Mission",
    "MissionError",
    "Navigator",
    "NavigatorGains",
    "NavigatorOutput",
    "Pid",
    "PidGains",
    "PidOutput",
    "RateLimiter",
    "SpeedCommand",
    "SpeedControllerParams",
    "ThesisSpeedController",
    "make_speed_controller",
    "angle_difference",
    "wrap_angle",
]
