"""ldsample.scipy engines work where SciPy expects a QMCEngine."""

import numpy as np
from scipy import integrate
from scipy.stats import qmc

import ldsample
from ldsample.scipy import Halton, Sobol


def test_subclass_and_unscrambled_equality():
    e = Sobol(5, scramble=False)
    assert isinstance(e, qmc.QMCEngine)
    assert np.array_equal(e.random(64), qmc.Sobol(5, scramble=False).random(64))
    assert np.array_equal(e.random(64), qmc.Sobol(5, scramble=False).fast_forward(64).random(64))


def test_scale_discrepancy_and_reset():
    e = Halton(3, seed=1)
    p = e.random(128)
    assert qmc.scale(p, [0, 0, 0], [2, 3, 4]).shape == (128, 3)
    assert 0 < qmc.discrepancy(p) < 0.05
    e.reset()
    assert np.array_equal(e.random(128), p)
    e.reset().fast_forward(100)
    assert np.array_equal(e.random(28), p[100:])


def test_seed_and_rng_mean_the_same():
    a = Sobol(2, seed=0).random(8)
    b = Sobol(2, rng=0).random(8)
    assert np.array_equal(a, b)


def test_qmc_quad_accepts_our_engines():
    f = lambda x: np.prod(np.cos(x), axis=0)
    exact = np.sin(1.0) ** 3
    for engine in (Sobol(3, scramble="owen", seed=2), Halton(3, seed=2)):
        res = integrate.qmc_quad(f, [0, 0, 0], [1, 1, 1], n_estimates=8, n_points=1024, qrng=engine)
        assert abs(res.integral - exact) < 1e-3
        assert res.standard_error < 1e-3


def test_random_base2():
    e = Sobol(2, scramble=False)
    assert np.array_equal(e.random_base2(3), ldsample.points("sobol", 8, 2))
