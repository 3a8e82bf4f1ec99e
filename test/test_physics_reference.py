"""The reduced 3-unknown kernel against the thesis's literal 6n-3 force-balance system."""
import itertools

import numpy as np
import pytest

from swimmer_ros.gaits import Exponential
from swimmer_ros.physics import _kernel, reference
from swimmer_ros.physics.evaluate import SimSettings, steady_state_dicts
from swimmer_ros.physics.params import SwimmerParams

MODES = list(itertools.product(("projected", "link_frame"), ("center", "strip"), ("cylinder", "rod")))


def _kernel_solution(state, q, params):
    W = np.empty((params.n_links, _kernel.N_WORK))
    G = _kernel.geometry_array(params.n_links)
    pa = params.as_kernel_array()
    u = np.array(_kernel.head_accelerations(state, q, pa, G))
    _kernel.link_state(state, G, pa, W)
    torque = np.empty(params.n_joints)
    rec = np.empty((1, _kernel.N_REC))
    _kernel.loads(state, q, pa, W, u, torque, rec, 0)
    return u, torque, rec[0]


@pytest.mark.parametrize("n_links", [2, 3, 10])
@pytest.mark.parametrize("accel_perp,lateral,inertia", MODES)
def test_reduced_solve_equals_full_system(n_links, accel_perp, lateral, inertia):
    params = SwimmerParams(n_links=n_links, accel_perp=accel_perp, lateral_drag=lateral,
                           inertia=inertia)
    rng = np.random.default_rng(n_links)
    for _ in range(5):
        state = rng.normal(size=6)
        q = rng.normal(size=(3, n_links - 1))
        u, torque, rec = _kernel_solution(state, q, params)
        full = reference.full_system(state, q, params)
        np.testing.assert_allclose(u[:2], full["acc"][0], rtol=1e-9, atol=1e-11)
        assert u[2] == pytest.approx(full["thdd"][0], rel=1e-9, abs=1e-11)
        np.testing.assert_allclose(torque, full["torque"], rtol=1e-9, atol=1e-11)
        # The head balance left over by the tail-to-head recursion closes.
        assert rec[_kernel.R_RESF] < 1e-10 and abs(rec[_kernel.R_REST]) < 1e-10


@pytest.mark.parametrize("accel_perp,lateral,inertia", MODES)
def test_reduced_solve_equals_full_system_for_unlike_links(accel_perp, lateral, inertia):
    """Per-link lengths, diameters and densities: the kernel and the literal system still agree."""
    rng = np.random.default_rng(11)
    params = SwimmerParams(n_links=5, link_length=tuple(rng.uniform(0.05, 0.2, 5)),
                           major_diameter=tuple(rng.uniform(0.03, 0.12, 5)),
                           minor_diameter=tuple(rng.uniform(0.02, 0.06, 5)),
                           body_density=tuple(rng.uniform(800.0, 1300.0, 5)),
                           accel_perp=accel_perp, lateral_drag=lateral, inertia=inertia)
    for _ in range(5):
        state = rng.normal(size=6)
        q = rng.normal(size=(3, 4))
        u, torque, rec = _kernel_solution(state, q, params)
        full = reference.full_system(state, q, params)
        np.testing.assert_allclose(u[:2], full["acc"][0], rtol=1e-9, atol=1e-11)
        assert u[2] == pytest.approx(full["thdd"][0], rel=1e-9, abs=1e-11)
        np.testing.assert_allclose(torque, full["torque"], rtol=1e-9, atol=1e-11)
        assert rec[_kernel.R_RESF] < 1e-10 and abs(rec[_kernel.R_REST]) < 1e-10
        com = reference._center_of_mass(state, q, params)
        np.testing.assert_allclose(rec[[_kernel.R_COMX, _kernel.R_COMY]], com, rtol=1e-12,
                                   atol=1e-12)


def test_model_options_change_the_answer():
    """Each documented alternative is a real alternative (else the option is dead)."""
    state = np.array([0.0, 0.0, 0.2, 0.4, 0.1, 0.5])
    q = np.random.default_rng(0).normal(size=(3, 9))
    base = _kernel_solution(state, q, SwimmerParams())[0]
    for change in ({"accel_perp": "link_frame"}, {"lateral_drag": "strip"}, {"inertia": "rod"},
                   {"moment_coefficient": 0.5}):
        other = _kernel_solution(state, q, SwimmerParams().replace(**change))[0]
        assert np.abs(other - base).max() > 1e-6, change


def test_steady_state_matches_literal_rk45_method():
    gait = Exponential(period=1.0, amplitude=0.001, exponent=7.0, wavelength=1.0)
    ref = reference.steady_state_reference(gait.coefficients(SwimmerParams()), rtol=1e-8, atol=1e-10)
    fast = steady_state_dicts([gait], settings=SimSettings(steady="thesis"))[0]
    assert fast["cycles"] == ref["cycles"]
    assert fast["speed"] == pytest.approx(ref["speed"], rel=1e-3)
    assert fast["power_abs"] == pytest.approx(ref["power_abs"], rel=5e-3)
    assert fast["power_net"] == pytest.approx(ref["power_net"], rel=5e-3)


def test_strip_integrals_against_quadrature():
    from scipy.integrate import quad
    h = 0.05
    rng = np.random.default_rng(7)
    cases = [(0.3, 0.0), (0.0, 2.0), (-0.02, 3.0), (0.02, -3.0), (0.1, 2.0), (-0.1, -2.0)]
    cases += [tuple(rng.normal(size=2) * (0.2, 4.0)) for _ in range(20)]
    for u, w in cases:
        def f(x, u=u, w=w):
            return (u + w * x) * abs(u + w * x)

        def xf(x, f=f):
            return x * f(x)

        points = [-u / w] if w else None
        i0, i1 = _kernel._strip_drag(u, w, h)
        assert i0 == pytest.approx(quad(f, -h, h, points=points)[0], abs=1e-13)
        assert i1 == pytest.approx(quad(xf, -h, h, points=points)[0], abs=1e-13)
        moments = _kernel._abs_moments(u, w, h)
        for k in range(3):
            exact = quad(lambda x, k=k, u=u, w=w: abs(u + w * x) * x ** k, -h, h,
                         points=points)[0]
            assert moments[k] == pytest.approx(exact, abs=1e-13)
