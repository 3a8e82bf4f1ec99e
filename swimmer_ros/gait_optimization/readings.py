"""Readings of the thesis's model: the default and each documented alternative (docs/physics.md),
as named changes to ``SwimmerParams`` and to what the efficiency objective calls power.

| name | change | where the thesis leaves it open |
| --- | --- | --- |
| default | none: a_perp projected, lateral drag at the center, solid cylinder, C_M = 1, eq. 2.27 | |
| link_frame | ``accel_perp="link_frame"`` | eq. 2.18: which a_perp |
| strip | ``lateral_drag="strip"`` | eq. 2.18 vs the strip integral of eq. 2.22 |
| rod | ``inertia="rod"`` | link inertia not given |
| cm0 | ``moment_coefficient=0`` | C_M of eq. 2.22 not given |
| power_abs_total | power = cycle mean of abs(sum_j P_j) | an experiment, not eq. 2.27 |
"""
from __future__ import annotations

from swimmer_ros.errors import ParameterError
from swimmer_ros.physics.params import SwimmerParams

POWER_MEASURES = ("per_joint", "total")
"""Absolute-work power: eq. 2.27's sum over joints of |P_j| ("per_joint", the thesis's), or
|sum_j P_j| ("total": one drive that passes energy between joints; an experiment)."""

READINGS: dict[str, tuple[dict, str]] = {
    "default": ({}, "per_joint"),
    "link_frame": ({"accel_perp": "link_frame"}, "per_joint"),
    "strip": ({"lateral_drag": "strip"}, "per_joint"),
    "rod": ({"inertia": "rod"}, "per_joint"),
    "cm0": ({"moment_coefficient": 0.0}, "per_joint"),
    "power_abs_total": ({}, "total"),
}
EXPERIMENTS = ("power_abs_total",)
"""Readings that change the thesis's stated method, not an ambiguity of it: reported apart."""


def _known(name: str) -> tuple[dict, str]:
    if name not in READINGS:
        raise ParameterError(f"reading={name!r} is not one of {', '.join(READINGS)}")
    return READINGS[name]


def reading_params(name: str, params: SwimmerParams = SwimmerParams()) -> SwimmerParams:
    """``params`` under the reading ``name``."""
    changes = _known(name)[0]
    return params.replace(**changes) if changes else params


def reading_power(name: str) -> str:
    """The POWER_MEASURES entry of the reading ``name``."""
    return _known(name)[1]
