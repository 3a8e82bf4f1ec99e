"""PID controller with output limits, conditional-integration anti-windup and a filtered derivative.

Design choices:

* Anti-windup by **conditional integration** (clamping): the integral is frozen
  while the output is saturated and the error would drive it further into the
  limit. The amplitude set point sits on a limit for much of every maneuver
  (s = 1 through each acceleration burst, s = 0 when coasting down), so the
  integrator must not wind up there; clamping keeps it exactly where it was
  when saturation began, needs no extra tuning constant (back-calculation
  needs a tracking time constant T_t that interacts with K_I and the sample
  time). When the error changes sign the output leaves saturation on the
  very next step.
* An optional clamp ``integral_limit`` bounds the integral term itself, for loops where
  the integrator may only trim (the feedforward speed controller: it must never hold a
  brake in steady state).
* Derivative **on the measurement** (-K_D dy/dt), not on the error: the set
  point arrives as steps (speed steps, per-waypoint speeds), and d(error)/dt
  would turn each into a spike of the set point. For a constant set point
  both are the same.
* The derivative is low-pass filtered with time constant
  ``derivative_time_constant`` (exact first-order discretization, see
  :class:`~swimmer_ros.control.filters.LowPassFilter`), which bounds its
  gain at high frequency to K_D / tau.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from swimmer_ros.control.errors import ControlParameterError
from swimmer_ros.control.filters import LowPassFilter, StepClock, require_finite
from swimmer_ros.params_spec import check_params, param

__all__ = ["Pid", "PidGains", "PidOutput"]


@dataclass(frozen=True)
class PidGains:
    """Gains and limits of :class:`Pid`; units are for the speed loop (error in m/s, output unitless).

    Defaults are the thesis' speed-controller gains (Ch. 5.4.1):
    K_P = 3 s/m, K_I = 1.5 /m, K_D = 0.1 s^2/m, output limited to [0, 1].
    """

    kp: float = param(3.0, "proportional gain K_P", "s/m", low=0.0, high=math.inf,
                      high_open=True)
    ki: float = param(1.5, "integral gain K_I", "1/m", low=0.0, high=math.inf, high_open=True)
    kd: float = param(0.1, "derivative gain K_D", "s^2/m", low=0.0, high=math.inf,
                      high_open=True)
    derivative_time_constant: float = param(
        0.05, "time constant of the derivative's first-order filter (0: unfiltered)", "s",
        low=0.0, high=math.inf, high_open=True)
    output_min: float = param(0.0, "lower output limit", low=-math.inf, high=math.inf,
                              low_open=True, high_open=True)
    output_max: float = param(1.0, "upper output limit", low="output_min", high=math.inf,
                              low_open=True, high_open=True)
    integral_limit: float = param(math.inf, "bound on the integral term's magnitude [output "
                                  "units] (inf: none)", low=0.0, high=math.inf, low_open=True)

    def __post_init__(self) -> None:
        check_params(self, ControlParameterError)


@dataclass(frozen=True)
class PidOutput:
    """One PID step: the limited output and its parts (before limiting)."""

    value: float
    """Output, within [output_min, output_max]."""
    error: float
    """Set point minus measurement [m/s for the speed loop]."""
    proportional: float
    """K_P * error."""
    integral: float
    """Integral term (state after this step)."""
    derivative: float
    """Filtered -K_D * d(measurement)/dt."""
    saturated_low: bool
    """The unlimited output was below output_min."""
    saturated_high: bool
    """The unlimited output was above output_max."""


class Pid:
    """Step-based PID: ``update(setpoint, measurement, t) -> PidOutput``, deterministic, with ``reset()``.

    Integration is rectangular with the current error over the elapsed step;
    the first update after construction or :meth:`reset` only initializes
    (integral 0, derivative 0). A zero step updates the proportional term only.
    """

    def __init__(self, gains: PidGains = PidGains()) -> None:
        self.gains = gains
        self._clock = StepClock("Pid")
        self._derivative = LowPassFilter(gains.derivative_time_constant)
        self.reset()

    @property
    def integral(self) -> float:
        """Current integral term [output units]."""
        return self._integral

    def reset(self) -> None:
        """Forget integral, derivative and time."""
        self._integral = 0.0
        self._last_measurement: float | None = None
        self._raw_derivative = 0.0
        self._derivative.reset()
        self._clock.reset()

    def update(self, setpoint: float, measurement: float, t: float) -> PidOutput:
        """Advance to time ``t`` [s] and return the output for ``setpoint`` and ``measurement``."""
        g = self.gains
        setpoint = require_finite("Pid", "setpoint", setpoint)
        measurement = require_finite("Pid", "measurement", measurement)
        dt = self._clock.step(t)
        error = setpoint - measurement
        proportional = g.kp * error
        if dt > 0.0:
            self._raw_derivative = -g.kd * (measurement - self._last_measurement) / dt
        derivative = self._derivative.update(self._raw_derivative, t)
        self._last_measurement = measurement

        unlimited = proportional + self._integral + derivative
        pushing_up = g.ki * error > 0.0
        pushing_down = g.ki * error < 0.0
        frozen = (unlimited >= g.output_max and pushing_up) or (unlimited <= g.output_min and pushing_down)
        if dt > 0.0 and not frozen:
            self._integral = min(max(self._integral + g.ki * error * dt, -g.integral_limit),
                                 g.integral_limit)
            unlimited = proportional + self._integral + derivative
        return PidOutput(
            value=min(max(unlimited, g.output_min), g.output_max),
            error=error,
            proportional=proportional,
            integral=self._integral,
            derivative=derivative,
            saturated_low=unlimited < g.output_min,
            saturated_high=unlimited > g.output_max,
        )
