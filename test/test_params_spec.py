"""Parameters declared once on the core's dataclass fields: the generic validation refuses
every value outside a field's declared range with the owner, field, value, unit and range,
and facts two parameter sets share are one declaration."""
from __future__ import annotations

import dataclasses
import inspect
import math

import pytest

from swimmer_ros.control.feedback import FEEDBACK_MAX_PERIOD, SwimmerFeedback
from swimmer_ros.control.gait_generator import TURNING_OFFSET_LIMIT, GaitGeneratorParams
from swimmer_ros.control.navigator import ACCEPTANCE_RADIUS, Mission, NavigatorGains
from swimmer_ros.control.pid import PidGains
from swimmer_ros.control.speed import FeedforwardParams, SpeedControllerParams
from swimmer_ros.errors import ParameterError
from swimmer_ros.params_spec import Param, check_params, param, params_of, static_bounds
from swimmer_ros.physics.params import SwimmerParams

CORE = (SwimmerParams, PidGains, FeedforwardParams, SpeedControllerParams, NavigatorGains,
        GaitGeneratorParams)


def outside(p: Param) -> list[float]:
    """Values just beyond each fixed end of p's range (the end itself where it is open)."""
    values = []
    if isinstance(p.low, (int, float)) and math.isfinite(p.low):
        values.append(p.low if p.low_open else p.low - 1.0)
    if isinstance(p.high, (int, float)) and math.isfinite(p.high):
        values.append(p.high if p.high_open else p.high * 2.0 + 1.0)
    if p.low == -math.inf and p.low_open:
        values.append(-math.inf)
    if p.high == math.inf and p.high_open:
        values.append(math.inf)
    return values


CASES = [(cls, name, value) for cls in CORE for name, p in params_of(cls).items()
         if not p.moving for value in outside(p)]


def test_every_core_parameter_set_declares_its_fields():
    for cls in CORE:
        declared = set(params_of(cls))
        nested = {f.name for f in dataclasses.fields(cls)
                  if dataclasses.is_dataclass(getattr(cls(), f.name))}
        assert declared | nested == {f.name for f in dataclasses.fields(cls)}, cls


@pytest.mark.parametrize("cls, name, value", CASES,
                         ids=[f"{c.__name__}.{n}={v:g}" for c, n, v in CASES])
def test_a_value_outside_the_declared_range_is_refused_naming_it(cls, name, value):
    p = params_of(cls)[name]
    if _is_int(p.default):
        value = int(value) if math.isfinite(value) else value
    with pytest.raises(ParameterError) as err:
        cls(**{name: value})
    message = str(err.value)
    assert message.startswith(f"{cls.__name__}: {name}=") and p.range_text() in message
    assert message.endswith(f" {p.unit}" if p.unit else p.range_text())


def _is_int(value: object) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


@pytest.mark.parametrize("cls", CORE)
def test_the_defaults_pass_their_own_declaration(cls):
    instance = cls()
    for name, p in params_of(cls).items():
        p.check(cls.__name__, name, getattr(instance, name), dataclasses.asdict(instance))


def test_the_message_keeps_check_range_s_format():
    with pytest.raises(ParameterError, match=r"^PidGains: kp=-1.0 s/m is outside \[0, inf\) s/m$"):
        PidGains(kp=-1.0)
    with pytest.raises(ParameterError, match=r"^SwimmerParams: inertia='bar' is not one of "
                                             r"cylinder, rod$"):
        SwimmerParams(inertia="bar")
    with pytest.raises(ParameterError, match=r"^SwimmerParams: n_links=2.5 must be an integer$"):
        SwimmerParams(n_links=2.5)


def test_a_bound_naming_another_field_moves_with_it_and_is_checked_after_it():
    with pytest.raises(ParameterError, match=r"output_max=0.5 is outside \(0.8, inf\)"):
        PidGains(output_min=0.8, output_max=0.5)
    # a bad output_min is reported as itself, not through output_max's bound
    with pytest.raises(ParameterError, match=r"output_min=nan"):
        PidGains(output_min=math.nan)
    assert static_bounds(PidGains, "output_max") == (-math.inf, math.inf)


def test_a_chain_of_moving_bounds_resolves_to_the_last_fixed_one():
    @dataclasses.dataclass(frozen=True)
    class Rates:
        top: float = param(10.0, "top", "Hz", low=0.0, high=100.0)
        middle: float = param(5.0, "middle", "Hz", low=0.0, high="top")
        low: float = param(1.0, "low", "Hz", low=0.0, high="middle")

        def __post_init__(self):
            check_params(self)

    assert static_bounds(Rates, "low") == (0.0, 100.0)
    assert params_of(Rates)["low"].range_text() == "[0, middle]"
    with pytest.raises(ParameterError, match=r"Rates: low=6.0 Hz is outside \[0, 5\] Hz"):
        Rates(low=6.0)


def test_shared_facts_are_one_declaration():
    """The turning-offset limit, the acceptance radius and the feedback window each had
    two or three defaults that disagreed."""
    assert params_of(NavigatorGains)["gamma_max"] is TURNING_OFFSET_LIMIT
    assert params_of(GaitGeneratorParams)["max_offset"] is TURNING_OFFSET_LIMIT
    assert NavigatorGains().gamma_max == GaitGeneratorParams().max_offset
    assert params_of(Mission)["acceptance_radius"] is ACCEPTANCE_RADIUS
    assert Mission([[0.0, 0.0], [1.0, 0.0]], [0.3, 0.0]).acceptance_radius == \
        ACCEPTANCE_RADIUS.default
    window = inspect.signature(SwimmerFeedback).parameters["max_period"].default
    assert window == FEEDBACK_MAX_PERIOD.default
