"""Speed controller of the thesis' Fig. 5.8: PID amplitude set point plus frequency feedforward.

The speed error drives a PID whose output, limited to [0, 1], is the amplitude
set point s of the gait look-up table (0 = low-speed efficient profile,
1 = acceleration profile). In parallel the desired speed is mapped to the gait
frequency the optimiser found for it (:class:`FrequencyMap`), and that
feedforward goes through a rate limiter. The frequency therefore moves slowly
and sets the steady state, while the amplitude set point takes the initial
response: a speed step saturates s at 1 (acceleration gait), then s settles
back towards the efficient profile as the frequency catches up.

Feed the controller the cycle-averaged forward speed
(:class:`~swimmer_ros.control.filters.CycleAverageFilter` over the period of
the gait actually applied), not the raw speed, which oscillates within
every cycle.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from swimmer_ros.control.filters import (
    ControlInputError,
    ControlParameterError,
    RateLimiter,
    finite_array,
    require_finite,
)
from swimmer_ros.control.pid import Pid, PidGains
from swimmer_ros.errors import check_range

__all__ = ["FrequencyMap", "SpeedCommand", "SpeedController", "SpeedControllerParams"]


@dataclass(frozen=True, eq=False)
class FrequencyMap:
    """Feedforward table desired speed [m/s] -> gait frequency [Hz], interpolated linearly.

    ``speeds`` must be strictly increasing and >= 0, ``frequencies`` >= 0 and
    non-decreasing (a faster swimmer never undulates slower), with at least two
    entries each. Outside the table the frequency is held at its end values:
    above the last speed it is clipped at the table's maximum frequency, below
    the first it stays at the first frequency (start the table at (0, 0) for a
    zero speed command to stop the undulation).
    """

    speeds: np.ndarray
    """(k,) desired speeds [m/s]."""
    frequencies: np.ndarray
    """(k,) gait frequencies [Hz]."""

    def __post_init__(self) -> None:
        speeds = finite_array("FrequencyMap", "speeds", self.speeds, ndim=1)
        frequencies = finite_array("FrequencyMap", "frequencies", self.frequencies, ndim=1)
        object.__setattr__(self, "speeds", speeds)
        object.__setattr__(self, "frequencies", frequencies)
        if speeds.size < 2 or speeds.size != frequencies.size:
            raise ControlParameterError(
                f"FrequencyMap: needs at least 2 (speed, frequency) pairs of equal length, "
                f"got {speeds.size} speeds and {frequencies.size} frequencies")
        for name, values, unit in (("speeds", speeds, "m/s"), ("frequencies", frequencies, "Hz")):
            i = int(np.argmin(values))
            check_range("FrequencyMap", f"{name}[{i}]", float(values[i]), 0.0, math.inf, unit,
                        high_open=True, error=ControlParameterError)
        for name, values, strict in (("speeds", speeds, True), ("frequencies", frequencies, False)):
            steps = np.diff(values)
            bad = np.flatnonzero(steps <= 0.0 if strict else steps < 0.0)
            if bad.size:
                i = int(bad[0])
                order = "strictly increasing" if strict else "non-decreasing"
                raise ControlParameterError(
                    f"FrequencyMap: {name} must be {order}, but {name}[{i}]={float(values[i])!r} "
                    f"and {name}[{i + 1}]={float(values[i + 1])!r}")

    @property
    def max_frequency(self) -> float:
        """Largest frequency of the table [Hz]."""
        return float(self.frequencies[-1])

    def frequency(self, speed: float) -> float:
        """Return the feedforward frequency [Hz] for desired ``speed`` [m/s]."""
        return float(np.interp(speed, self.speeds, self.frequencies))


@dataclass(frozen=True)
class SpeedControllerParams:
    """Tuning of :class:`SpeedController`."""

    pid: PidGains = field(default_factory=PidGains)
    """Gains of the amplitude set-point PID (thesis values by default)."""
    frequency_rate: float = 0.5
    """Largest rate of change of the frequency command [Hz/s], in (0, inf). A tuning placeholder."""

    def __post_init__(self) -> None:
        if not isinstance(self.pid, PidGains):
            raise ControlParameterError(
                f"SpeedControllerParams: pid={self.pid!r} is not a PidGains")
        check_range("SpeedControllerParams", "frequency_rate", self.frequency_rate, 0.0, math.inf,
                    "Hz/s", low_open=True, high_open=True, error=ControlParameterError)


@dataclass(frozen=True)
class SpeedCommand:
    """Output of one :meth:`SpeedController.update`."""

    set_point: float
    """Amplitude set point s in [0, 1] for the gait look-up table."""
    frequency: float
    """Gait frequency command after the rate limiter [Hz]."""
    feedforward_frequency: float
    """Frequency the table gives for the desired speed, before rate limiting [Hz]."""
    error: float
    """Desired minus measured speed [m/s]."""
    set_point_saturated_low: bool
    """The PID asked for less than s = 0."""
    set_point_saturated_high: bool
    """The PID asked for more than s = 1."""
    frequency_rate_limited: bool
    """The frequency command is still ramping towards the feedforward value."""
    frequency_at_table_max: bool
    """The desired speed is at or beyond the table's last speed (frequency clipped)."""


class SpeedController:
    """Speed error -> PID -> amplitude set point; desired speed -> table -> rate limiter -> frequency.

    Step-based: ``update(desired_speed, speed, t) -> SpeedCommand`` with the
    cycle-averaged measured speed [m/s] at absolute time ``t`` [s]. The
    frequency command starts from the value given to :meth:`reset` (0 Hz, a
    body at rest, after construction).
    """

    def __init__(self, frequency_map: FrequencyMap,
                 params: SpeedControllerParams = SpeedControllerParams()) -> None:
        self.frequency_map = frequency_map
        self.params = params
        self._pid = Pid(params.pid)
        self._frequency = RateLimiter(params.frequency_rate)
        self.reset()

    def reset(self, frequency: float = 0.0) -> None:
        """Forget the PID state and restart the frequency ramp from ``frequency`` [Hz]."""
        check_range("SpeedController", "frequency", frequency, 0.0, self.frequency_map.max_frequency,
                    "Hz", error=ControlParameterError)
        self._pid.reset()
        self._frequency.reset(frequency)

    def update(self, desired_speed: float, speed: float, t: float) -> SpeedCommand:
        """The gait command for ``desired_speed`` [m/s, >= 0] given the measured ``speed`` [m/s]
        at ``t`` [s]."""
        desired_speed = require_finite("SpeedController", "desired_speed", desired_speed)
        if desired_speed < 0.0:
            raise ControlInputError(
                f"SpeedController: desired_speed={desired_speed!r} m/s is outside [0, inf) m/s")
        pid = self._pid.update(desired_speed, speed, t)
        feedforward = self.frequency_map.frequency(desired_speed)
        frequency = self._frequency.update(feedforward, t)
        return SpeedCommand(
            set_point=pid.value,
            frequency=frequency,
            feedforward_frequency=feedforward,
            error=pid.error,
            set_point_saturated_low=pid.saturated_low,
            set_point_saturated_high=pid.saturated_high,
            frequency_rate_limited=self._frequency.limiting,
            frequency_at_table_max=desired_speed >= float(self.frequency_map.speeds[-1]),
        )
