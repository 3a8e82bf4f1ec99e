"""Planar angle helpers: wrapping to (-pi, pi] and the shortest signed difference."""
from __future__ import annotations

import math

import numpy as np

__all__ = ["angle_difference", "wrap_angle"]


def wrap_angle(angle: float | np.ndarray) -> float | np.ndarray:
    """Return ``angle`` [rad] wrapped to the half-open interval (-pi, pi] [rad].

    Works on scalars (returns ``float``) and arrays (returns an array of the same
    shape); -pi maps to +pi so every direction has exactly one representation.
    """
    wrapped = math.pi - np.mod(math.pi - np.asarray(angle, dtype=float), 2.0 * math.pi)
    # np.mod may round a tiny negative argument up to 2*pi itself, which would give -pi.
    wrapped = np.where(wrapped <= -math.pi, wrapped + 2.0 * math.pi, wrapped)
    return float(wrapped) if wrapped.ndim == 0 else wrapped


def angle_difference(a: float | np.ndarray, b: float | np.ndarray) -> float | np.ndarray:
    """Return the signed shortest rotation ``a - b`` [rad], wrapped to (-pi, pi] [rad].

    Positive when ``a`` lies counter-clockwise of ``b``: ``angle_difference(-3.1, 3.1)``
    is about +0.083, not -6.2.
    """
    return wrap_angle(np.asarray(a, dtype=float) - np.asarray(b, dtype=float))
