"""Gait generator: exact rates, continuity across commands, straight start, clipping."""
import math

import numpy as np
import pytest

from swimmer_ros.control.gait_generator import GaitGenerator
from swimmer_ros.gaits.table import GaitTable


@pytest.fixture
def table():
    nj = 9
    s = np.arange(1, nj + 1) / nj
    return GaitTable(set_points=[0.0, 0.5, 1.0],
                     profiles=np.vstack([0.05 + 0.4 * s ** 2, 0.1 + 0.3 * s, 0.3 + 0.2 * np.sin(3 * s)]),
                     wavelengths=[1.3, 1.1, 1.35], anchor_speeds=[0.4, 0.7, 1.0],
                     feedforward_speeds=[0.0, 0.4], feedforward_frequencies=[0.0, 1.0],
                     frequency_limit=1.0)


def _busy_generator(table):
    gen = GaitGenerator(table)
    gen.command(0.0, 0.2, 0.8, 0.0)
    gen.command(0.7, 0.9, 1.0, 0.1)   # mid-flight: every filter is moving
    return gen


def test_rates_are_exact_derivatives(table):
    gen = _busy_generator(table)
    eps = 1e-6
    for t in (0.75, 0.8, 1.0, 1.6, 3.0):
        q = gen.joints_at(t)
        dq = (gen.joints_at(t + eps) - gen.joints_at(t - eps)) / (2 * eps)
        np.testing.assert_allclose(dq[0], q[1], atol=2e-6)
        np.testing.assert_allclose(dq[1], q[2], atol=2e-4)


def test_starts_straight_and_at_rest(table):
    gen = GaitGenerator(table)
    gen.command(0.0, 0.0, 1.0, 0.0)
    np.testing.assert_array_equal(gen.joints_at(0.0)[:2], 0.0)
    assert np.abs(gen.joints_at(3.0)[0]).max() > 0.05


def test_commands_never_jump_the_body(table):
    gen = _busy_generator(table)
    t = 1.3
    before = gen.joints_at(t)
    gen.command(t, 0.0, 0.3, -0.2)     # everything changes at once
    after = gen.joints_at(t)
    np.testing.assert_allclose(after[:2], before[:2], atol=1e-12)
    assert np.abs(after[2]).max() < 200.0  # bounded acceleration jump [rad/s^2]
    assert gen.state_at(t).phase == pytest.approx(gen.state_at(t + 1e-9).phase, abs=1e-7)


def test_frequency_sets_the_phase_rate(table):
    gen = GaitGenerator(table)
    gen.command(0.0, 0.0, 0.5, 0.0)
    a, b = gen.state_at(10.0), gen.state_at(12.0)
    assert (b.phase - a.phase) == pytest.approx(2 * math.pi * 0.5 * 2.0, rel=1e-9)
    assert b.frequency == pytest.approx(0.5)


def test_offset_shifts_every_joint(table):
    gen = GaitGenerator(table)
    gen.command(0.0, 0.3, 0.7, 0.2)
    q = np.array([gen.joints_at(10.0 + k / 0.7 / 64)[0] for k in range(64)])   # one period
    np.testing.assert_allclose(q.mean(axis=0), 0.2, atol=0.02)


def test_out_of_range_commands_are_clipped_with_reasons(table):
    gen = GaitGenerator(table)
    res = gen.command(0.0, 1.5, 3.0, -1.0)
    assert res.applied.set_point == 1.0 and res.applied.frequency == 1.0
    assert res.applied.offset == -gen.params.max_offset
    assert len(res.reasons) == 3 and "frequency=3 is outside [0, 1]" in res.reasons[1]
    res = gen.command(1.0, float("nan"), 0.5, 0.0)
    assert res.applied.set_point == 1.0 and "not finite" in res.reasons[0]
    with pytest.raises(ValueError, match="before the previous command"):
        gen.command(0.5, 0.0, 0.0, 0.0)


def test_zero_frequency_straightens_the_body(table):
    gen = GaitGenerator(table)
    gen.command(0.0, 0.5, 1.0, 0.0)
    gen.command(5.0, 0.5, 0.0, 0.0)
    assert np.abs(gen.joints_at(10.0)[0]).max() < 1e-3


def test_motion_at_many_times_matches_one_at_a_time(table):
    gen = _busy_generator(table)
    times = np.linspace(0.7, 2.0, 14)
    np.testing.assert_allclose(gen.joints_at(times), np.array([gen.joints_at(t) for t in times]),
                               rtol=0, atol=1e-14)
    with pytest.raises(ValueError, match="before the last command"):
        gen.joints_at(np.array([0.1, 1.0]))


def test_plain_python_motion_matches_the_compiled_one(table):
    """The node's plain-Python kernel and the in-process loop's numba one are one source."""
    gens = []
    for compiled in (True, False):
        gen = GaitGenerator(table, compiled=compiled)
        gen.command(0.0, 0.2, 0.8, 0.0)
        gen.command(0.7, 0.9, 1.0, 0.1, 0.0)
        gens.append(gen)
    times = np.linspace(0.7, 3.0, 23)
    np.testing.assert_allclose(gens[0].joints_at(times), gens[1].joints_at(times), rtol=1e-12,
                               atol=1e-12)
    assert gens[0].state_at(2.0) == gens[1].state_at(2.0)
