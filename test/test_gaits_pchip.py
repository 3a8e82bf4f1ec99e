"""The gait table's PCHIP against scipy's PchipInterpolator (it replaces it in the nodes)."""
import numpy as np
import pytest
from scipy.interpolate import PchipInterpolator

from swimmer_ros.gaits.pchip import evaluate, pchip_coefficients

RNG = np.random.default_rng(3)
CASES = {
    "two points": (np.array([0.0, 1.0]), RNG.uniform(0, 1, (2, 4))),
    "random": (np.sort(np.r_[0.0, RNG.uniform(0, 1, 6), 1.0]), RNG.uniform(0, 1, (8, 9))),
    "flat and turning": (np.array([0.0, 0.2, 0.5, 0.6, 1.0]),
                         np.array([[0.1, 0.3], [0.1, 0.5], [0.4, 0.2], [0.2, 0.2], [0.9, 0.1]])),
    "steep end": (np.array([0.0, 0.1, 1.0]), np.array([0.0, 1.0, 1.05])),   # 3 |m0| clamp
    "one-d": (np.array([0.0, 0.4, 0.7, 1.0]), np.array([1.3, 1.2, 1.25, 1.4])),
}


@pytest.mark.parametrize("name", CASES)
def test_matches_scipy_inside_and_beyond_the_ends(name):
    x, y = CASES[name]
    ref = PchipInterpolator(x, y, axis=0)
    c = pchip_coefficients(x, y)
    assert np.allclose(c, ref.c, rtol=1e-12, atol=1e-12)
    for s in np.linspace(-0.2, 1.2, 57):
        assert np.allclose(evaluate(x, c, s), ref(s), rtol=1e-12, atol=1e-12), s
