"""Errors of the physics: geometry and fluid parameters, simulations that cannot go on."""
from swimmer_ros.errors import ParameterError, SwimmerError


class GeometryParameterError(ParameterError):
    """Swimmer geometry or fluid coefficients out of range."""


class SimulationError(SwimmerError, RuntimeError):
    """The simulation could not proceed (non-finite state, no steady state)."""
