"""Monotone piecewise-cubic (PCHIP) interpolation as scipy's PchipInterpolator does it.

Written here, not imported, for a measured reason: scipy.interpolate adds ~50 MiB to every
process that loads it (46 -> 96 MiB for rclpy + numpy), and the gait generator and speed
controller nodes need only this one curve. Slopes follow Fritsch & Butland's weighted
harmonic mean with scipy's one-sided three-point ends, so results match scipy to rounding
(test_gait_table checks it). Coefficients use scipy's PPoly layout, highest power first.
"""
from __future__ import annotations

import numpy as np


def _edge_slope(h0: float, h1: float, m0: np.ndarray, m1: np.ndarray) -> np.ndarray:
    """One-sided three-point slope at an end, kept in the data's direction and <= 3 |m0|."""
    d = ((2.0 * h0 + h1) * m0 - h0 * m1) / (h0 + h1)
    d = np.where(np.sign(d) != np.sign(m0), 0.0, d)
    return np.where((np.sign(m0) != np.sign(m1)) & (np.abs(d) > 3.0 * np.abs(m0)), 3.0 * m0, d)


def pchip_coefficients(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """x (m+1,) strictly increasing, y (m+1, ...) -> coefficients (4, m, ...) of each piece
    in (s - x_i)."""
    x = np.asarray(x, dtype=np.float64)
    y = np.asarray(y, dtype=np.float64)
    h = np.diff(x).reshape((-1,) + (1,) * (y.ndim - 1))
    m = np.diff(y, axis=0) / h                                 # (m, ...) secant slopes
    d = np.empty_like(y)
    if x.size == 2:
        d[:] = m[0]
    else:
        w1, w2 = 2.0 * h[1:] + h[:-1], h[1:] + 2.0 * h[:-1]
        flat = (np.sign(m[1:]) != np.sign(m[:-1])) | (m[1:] == 0.0) | (m[:-1] == 0.0)
        with np.errstate(divide="ignore", invalid="ignore"):
            d[1:-1] = np.where(flat, 0.0, (w1 + w2) / (w1 / m[:-1] + w2 / m[1:]))
        d[0] = _edge_slope(h[0], h[1], m[0], m[1])
        d[-1] = _edge_slope(h[-1], h[-2], m[-1], m[-2])
    t = (d[:-1] + d[1:] - 2.0 * m) / h
    return np.stack([t / h, (m - d[:-1]) / h - t, d[:-1], y[:-1]])


def evaluate(x: np.ndarray, c: np.ndarray, s: float) -> np.ndarray:
    """The curve at s (the end pieces extrapolate), shape c.shape[2:]."""
    i = min(max(int(np.searchsorted(x, s, side="right")) - 1, 0), x.size - 2)
    u = s - x[i]
    return ((c[0, i] * u + c[1, i]) * u + c[2, i]) * u + c[3, i]
