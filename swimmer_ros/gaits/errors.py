"""Errors of the gaits: parameters and gait tables out of range."""
from swimmer_ros.errors import ParameterError


class GaitParameterError(ParameterError):
    """Gait parameters out of range."""


class GaitTableError(ParameterError):
    """A gait table is malformed or out of bounds."""
