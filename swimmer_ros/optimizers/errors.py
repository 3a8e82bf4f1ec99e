"""Errors of the optimizers and the cluster that evaluates for them."""
from swimmer_ros.errors import ParameterError, SwimmerError


class OptimizerParameterError(ParameterError):
    """An optimizer was configured, driven or restored with a value it cannot accept."""


class ClusterError(SwimmerError, RuntimeError):
    """Workers or a scheduler were lost, refused, or made no progress within the timeout."""


class AddressError(SwimmerError, ValueError):
    """A scheduler address that cannot be an address."""
