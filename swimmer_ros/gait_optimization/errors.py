"""Errors of the gait optimizations: parameterizations and run directories refused."""
from swimmer_ros.errors import SwimmerError


class ParameterizationError(SwimmerError, ValueError):
    """An unknown parameterization, or a vector or gait that does not fit one."""


class RunError(SwimmerError):
    """A run directory or specification that cannot be used as asked."""
