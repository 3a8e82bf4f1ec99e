"""PID against a known first-order plant, and the Fig. 5.8 speed controller built on it."""
import math

import numpy as np
import pytest

from swimmer_ros.control.errors import ControlInputError, ControlParameterError
from swimmer_ros.control.pid import Pid, PidGains
from swimmer_ros.control.speed import (
    FrequencyMap,
    SpeedControllerParams,
    ThesisSpeedController,
)

DT = 0.01  # s


class FirstOrderPlant:
    """dv/dt = (K u - v) / tau, integrated exactly for u held over each step."""

    def __init__(self, gain: float = 1.0, tau: float = 0.5) -> None:
        self.gain, self.tau, self.v = gain, tau, 0.0

    def step(self, u: float, dt: float) -> float:
        self.v += (self.gain * u - self.v) * -math.expm1(-dt / self.tau)
        return self.v


class NaivePid:
    """Reference PID without anti-windup (same P, I and D-on-measurement, output clipped)."""

    def __init__(self, g: PidGains) -> None:
        self.g, self.integral, self.last = g, 0.0, None

    def update(self, setpoint: float, measurement: float, dt: float) -> float:
        error = setpoint - measurement
        self.integral += self.g.ki * error * dt if self.last is not None else 0.0
        d = 0.0 if self.last is None else -self.g.kd * (measurement - self.last) / dt
        self.last = measurement
        return min(max(self.g.kp * error + self.integral + d, self.g.output_min), self.g.output_max)


def run_pid(pid: Pid, setpoints, plant: FirstOrderPlant):
    """Close the loop; return arrays of times, outputs and plant speeds."""
    out, speeds = [], []
    for k, r in enumerate(setpoints):
        u = pid.update(r, plant.v, k * DT).value
        out.append(u)
        speeds.append(plant.step(u, DT))
    return np.array(out), np.array(speeds)


def test_step_response_reaches_set_point_with_zero_steady_state_error():
    # closed-loop poles -0.4 /s and -6.3 /s: 40 s leave e^-16 of the slow mode
    u, v = run_pid(Pid(), [0.5] * 4000, FirstOrderPlant())
    assert np.all((u >= 0.0) & (u <= 1.0))
    assert v[-1] == pytest.approx(0.5, abs=1e-6)
    assert u[-1] == pytest.approx(0.5, abs=1e-5)  # K u = v at steady state
    assert np.argmax(v > 0.45) * DT < 3.0


def test_without_integrator_a_steady_state_error_remains():
    gains = PidGains(ki=0.0)
    _, v = run_pid(Pid(gains), [0.5] * 2000, FirstOrderPlant())
    assert 0.5 - v[-1] == pytest.approx(0.5 / (1.0 + gains.kp), rel=1e-3)


def test_anti_windup_leaves_saturation_promptly_where_a_naive_pid_does_not():
    switch = 1000  # 10 s of an unreachable 1.5 m/s (the plant tops out at 1 m/s), then 0.3 m/s
    setpoints = [1.5] * switch + [0.3] * 3000
    u, v = run_pid(Pid(), setpoints, FirstOrderPlant())
    assert np.all(u[1:switch] == 1.0)
    leave = np.argmax(u[switch:] < 1.0) * DT
    assert leave <= DT
    assert v[-1] == pytest.approx(0.3, abs=1e-3)

    naive, plant = NaivePid(PidGains()), FirstOrderPlant()
    u_naive = []
    for r in setpoints:
        u_naive.append(naive.update(r, plant.v, DT))
        plant.step(u_naive[-1], DT)
    leave_naive = np.argmax(np.array(u_naive[switch:]) < 1.0) * DT
    assert leave_naive > 3.0
    assert leave_naive > 100 * max(leave, DT)


def test_integral_is_frozen_while_saturated():
    pid = Pid()
    for k in range(100):
        out = pid.update(2.0, 0.0, k * DT)
    assert out.saturated_high and out.value == 1.0 and pid.integral == 0.0


def test_derivative_is_on_measurement_so_set_point_steps_give_no_kick():
    pid = Pid(PidGains(kp=0.0, ki=0.0, kd=1.0, output_min=-10, output_max=10))
    pid.update(0.0, 0.2, 0.0)
    out = pid.update(5.0, 0.2, DT)
    assert out.derivative == 0.0 and out.value == 0.0


def test_derivative_filter_is_first_order_with_its_time_constant():
    tau, rate = 0.1, 0.5
    pid = Pid(PidGains(kp=0.0, ki=0.0, kd=1.0, derivative_time_constant=tau,
                       output_min=-10, output_max=10))
    for k in range(11):  # measurement ramp y = rate * t up to t = tau
        out = pid.update(0.0, rate * k * DT, k * DT)
    assert out.derivative == pytest.approx(-rate * (1.0 - math.exp(-1.0)), rel=1e-9)


def test_derivative_filter_attenuates_sample_to_sample_noise():
    def peak(tau: float) -> float:
        pid = Pid(PidGains(kp=0.0, ki=0.0, kd=0.1, derivative_time_constant=tau,
                           output_min=-100, output_max=100))
        noise = 0.01 * (-1.0) ** np.arange(500)
        return max(abs(pid.update(0.0, y, k * 0.001).derivative) for k, y in enumerate(noise))
    assert peak(0.0) == pytest.approx(0.1 * 0.02 / 0.001)
    assert peak(0.05) < 0.03 * peak(0.0)


def test_reset_replays_identically():
    pid = Pid()
    first = [pid.update(0.5, 0.1 * k, k * DT) for k in range(20)]
    pid.reset()
    assert [pid.update(0.5, 0.1 * k, k * DT) for k in range(20)] == first


@pytest.mark.parametrize("kwargs, message", [
    ({"kp": -1.0}, r"PidGains: kp=-1.0 s/m is outside \[0(\.0)?, inf\) s/m"),
    ({"ki": math.nan}, r"PidGains: ki=nan 1/m"),
    ({"kd": math.inf}, r"PidGains: kd=inf s\^2/m"),
    ({"output_min": 1.0, "output_max": 0.0}, r"PidGains: output_max=0.0 is outside \(1(\.0)?, inf\)"),
])
def test_bad_gains_are_refused_naming_field_value_and_range(kwargs, message):
    with pytest.raises(ControlParameterError, match=message):
        PidGains(**kwargs)


# --- speed controller (Fig. 5.8) -------------------------------------------------------------

TABLE = FrequencyMap(speeds=[0.0, 0.2, 0.5, 1.0], frequencies=[0.0, 0.4, 0.8, 1.0])


def test_frequency_map_interpolates_and_clips_at_its_maximum():
    assert TABLE.frequency(0.35) == pytest.approx(0.6)
    assert TABLE.frequency(2.0) == TABLE.max_frequency == 1.0
    assert TABLE.frequency(0.0) == 0.0


@pytest.mark.parametrize("speeds, frequencies, message", [
    ([0.1], [0.5], "at least 2"),
    ([0.1, 0.2], [0.5, 0.6, 0.7], "at least 2"),
    ([0.1, 0.1], [0.5, 0.6], r"speeds must be strictly increasing, but speeds\[0\]=0.1"),
    ([0.1, 0.2], [0.6, 0.5], r"frequencies must be non-decreasing, but frequencies\[0\]=0.6"),
    ([-0.1, 0.2], [0.5, 0.6], r"speeds\[0\]=-0.1 m/s is outside \[0(\.0)?, inf\)"),
    ([0.1, math.nan], [0.5, 0.6], r"speeds\[1\]=nan is not finite"),
])
def test_bad_frequency_maps_are_refused(speeds, frequencies, message):
    with pytest.raises(ControlParameterError, match=message):
        FrequencyMap(speeds, frequencies)


def _toy_swimmer_speed(frequency: float, set_point: float) -> float:
    """Steady speed [m/s]: at s = 0 exactly what TABLE promises, more with a larger amplitude."""
    return float(np.interp(frequency, TABLE.frequencies, TABLE.speeds)) * (1.0 + 0.8 * set_point)


def test_speed_step_bursts_the_amplitude_then_settles_on_the_feedforward_frequency():
    controller = ThesisSpeedController(TABLE, SpeedControllerParams(controller="thesis", frequency_rate=0.5))
    v, tau, commands = 0.0, 0.4, []
    for k in range(3000):
        cmd = controller.update(0.6, v, k * DT)
        commands.append(cmd)
        v += (_toy_swimmer_speed(cmd.frequency, cmd.set_point) - v) * -math.expm1(-DT / tau)
    assert commands[1].set_point == 1.0 and commands[1].set_point_saturated_high
    assert commands[1].frequency_rate_limited
    assert commands[100].frequency == pytest.approx(0.5, abs=1e-9)  # 0.5 Hz/s for 1 s
    last = commands[-1]
    assert last.frequency == last.feedforward_frequency == pytest.approx(TABLE.frequency(0.6))
    assert abs(last.error) < 1e-3
    assert last.set_point < 0.02  # back on the efficient profile
    assert not last.frequency_at_table_max


def test_speed_controller_refuses_negative_desired_speed_and_replays_after_reset():
    controller = ThesisSpeedController(TABLE)
    with pytest.raises(ControlInputError, match=r"desired_speed=-0.1 m/s is outside \[0, inf\)"):
        controller.update(-0.1, 0.0, 0.0)
    first = [controller.update(0.4, 0.01 * k, k * DT) for k in range(50)]
    controller.reset()
    assert [controller.update(0.4, 0.01 * k, k * DT) for k in range(50)] == first


def test_speed_controller_params_are_validated():
    with pytest.raises(ControlParameterError, match=r"frequency_rate=0.0 Hz/s is outside \(0(\.0)?, inf\)"):
        SpeedControllerParams(frequency_rate=0.0)
