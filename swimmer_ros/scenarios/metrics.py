"""Metrics of a run from plain arrays, so in-process runs and recorded ROS runs compare alike.

Speeds are cycle-averaged [m/s]; times [s]; power is sum_j |P_j| [W].
"""
from __future__ import annotations

import math

import numpy as np

SETTLING_BAND = 0.05   # +-5 % of the set speed


def _first_time(t: np.ndarray, mask: np.ndarray) -> float:
    idx = np.flatnonzero(mask)
    return float(t[idx[0]]) if idx.size else math.nan


def energy_per_metre(t: np.ndarray, power_abs: np.ndarray, x: np.ndarray, y: np.ndarray) -> float:
    """Absolute joint work per distance swum along the path [J/m]."""
    distance = float(np.sum(np.hypot(np.diff(x), np.diff(y))))
    return float(np.trapezoid(power_abs, t) / distance) if distance > 0 else math.inf


def step_metrics(t: np.ndarray, speed: np.ndarray, set_speed: float, power_abs: np.ndarray,
                 x: np.ndarray, y: np.ndarray, steady_window: float = 5.0) -> dict:
    """Response to a speed step from rest at t[0] to ``set_speed``.

    rise_time: 10 % to 90 % of the set speed; time_to_set_speed: first reaching it;
    overshoot [%]; settling_time: from which on the speed stays within +-5 %
    (nan if it never does); steady_state_error: mean error over the last
    ``steady_window`` seconds; energy_per_metre [J/m].
    """
    t10 = _first_time(t, speed >= 0.1 * set_speed)
    t90 = _first_time(t, speed >= 0.9 * set_speed)
    outside = np.abs(speed - set_speed) > SETTLING_BAND * set_speed
    last_out = np.flatnonzero(outside)
    if not last_out.size:
        settling = float(t[0])
    elif last_out[-1] == t.size - 1:
        settling = math.nan
    else:
        settling = float(t[last_out[-1] + 1])
    tail = t >= t[-1] - steady_window
    return {
        "set_speed": float(set_speed),
        "rise_time": t90 - t10,
        "time_to_set_speed": _first_time(t, speed >= set_speed),
        "overshoot_percent": float(max(0.0, (speed.max() - set_speed) / set_speed * 100.0)),
        "settling_time": settling,
        "steady_state_error": float(np.mean(speed[tail] - set_speed)),
        "energy_per_metre": energy_per_metre(t, power_abs, x, y),
    }


def mission_metrics(t: np.ndarray, x: np.ndarray, y: np.ndarray, speed: np.ndarray,
                    desired: np.ndarray, cross_track: np.ndarray, complete: np.ndarray,
                    power_abs: np.ndarray) -> dict:
    """completed, time_to_complete [s], cross-track error mean |.| and max |.| [m], speed
    tracking RMS error [m/s] (after the first 5 s), path length [m], energy_per_metre [J/m]."""
    done = np.flatnonzero(complete > 0)
    after = t >= t[0] + 5.0
    err = speed[after] - desired[after]
    return {
        "completed": bool(done.size),
        "time_to_complete": float(t[done[0]]) if done.size else math.nan,
        "cross_track_mean": float(np.nanmean(np.abs(cross_track))),
        "cross_track_max": float(np.nanmax(np.abs(cross_track))),
        "speed_rms_error": float(np.sqrt(np.mean(err ** 2))) if err.size else math.nan,
        "path_length": float(np.sum(np.hypot(np.diff(x), np.diff(y)))),
        "energy_per_metre": energy_per_metre(t, power_abs, x, y),
    }
