"""Errors of the controllers: parameters, inputs, missions and trajectories refused."""
from swimmer_ros.errors import ParameterError, SwimmerError


class ControlParameterError(ParameterError):
    """A controller, filter or mission parameter is out of range."""


class ControlInputError(SwimmerError, ValueError):
    """A controller was given a non-finite input, or a time earlier than the previous one."""


class MissionError(ControlParameterError):
    """A mission's waypoints, speeds or tolerance are malformed."""


class TrajectoryError(SwimmerError, ValueError):
    """A joint trajectory is malformed, or has nothing left to execute."""
