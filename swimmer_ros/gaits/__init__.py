"""Gait families of the thesis (eqs. 2.6, 2.7, 4.1, 4.3-4.6, 5.1, 5.9) as validated objects."""
from swimmer_ros.gaits.coefficients import GaitCoefficients
from swimmer_ros.gaits.families import (
    GAIT_FAMILIES,
    Acceleration,
    Braking,
    Exponential,
    Flapping,
    Fourier,
    FourierWave,
    Gait,
    Serpenoid,
    SplineA,
    SplineAP,
    gait_from_dict,
)

__all__ = [
    "GAIT_FAMILIES", "Acceleration", "Braking", "Exponential", "Flapping", "Fourier", "FourierWave", "Gait",
    "GaitCoefficients", "Serpenoid", "SplineA", "SplineAP", "gait_from_dict",
]
