"""Halton and Hammersley: exact radical inverses, SciPy agreement, randomizations."""

from fractions import Fraction

import numpy as np
import pytest
from scipy.stats import qmc

import ldsample
from conftest import t_value_of_points

PRIMES = [2, 3, 5, 7, 11, 13, 17, 19, 23, 29]


def radical_inverse(n: int, b: int) -> Fraction:
    out, scale = Fraction(0), Fraction(1, b)
    while n:
        n, a = divmod(n, b)
        out += a * scale
        scale /= b
    return out


def test_radical_inverse_is_correctly_rounded():
    idx = list(range(300)) + [10**6 + 7, 2**31 - 1, 3**20 + 5]
    g = ldsample._core.Generator("halton", 10)
    for i in idx:
        row = g.fill(i, 1)[0]
        for j, b in enumerate(PRIMES):
            assert row[j] == float(radical_inverse(i, b)), (i, b)


def test_agrees_with_scipy_and_is_exact_where_scipy_is_not():
    ours = ldsample.points("halton", 5000, 20)
    theirs = qmc.Halton(20, scramble=False).random(5000)
    assert np.max(np.abs(ours - theirs)) < 1e-15
    # SciPy sums digit contributions in floating point; ours is one correctly rounded division
    rows, cols = np.nonzero(ours != theirs)
    for i, j in list(zip(rows, cols))[:200]:
        assert ours[i, j] == float(radical_inverse(int(i), PRIMES[j] if j < 10 else [31, 37, 41, 43, 47, 53, 59, 61, 67, 71][j - 10]))


def test_hammersley_golden_and_exact():
    p = ldsample.points("hammersley", 8, 3)
    for n, row in enumerate(p):
        assert row[0] == n / 8
        assert row[1] == float(radical_inverse(n, 2))
        assert row[2] == float(radical_inverse(n, 3))


def test_hammersley_is_a_0m2_net():
    for m in range(1, 11):
        assert t_value_of_points(ldsample.points("hammersley", 1 << m, 2), m) == 0


@pytest.mark.parametrize("scramble", ["digit-permutation", "owen"])
def test_scrambled_hammersley_is_still_a_net(scramble):
    for m in (4, 6, 8):
        p = ldsample.points("hammersley", 1 << m, 2, scramble=scramble, seed=3)
        assert t_value_of_points(p, m) == 0


@pytest.mark.parametrize("scramble", ["digit-permutation", "owen"])
def test_scrambled_halton_keeps_base_b_strata(scramble):
    p = ldsample.points("halton", 3**6, 3, scramble=scramble, seed=5)
    for j, b in enumerate([2, 3, 5]):
        k = 1
        while b ** (k + 1) <= len(p):
            k += 1
        # points may sit within an ulp of a cell boundary: decide the cell with a 1e-9 margin
        cells = np.floor(p[: b**k, j] * b**k + 1e-9).astype(int)
        assert np.array_equal(np.sort(cells), np.arange(b**k)), (j, b)


def test_owen_halton_is_random_per_seed_and_uniform():
    a = ldsample.points("halton", 4096, 4, scramble="owen", seed=1)
    b = ldsample.points("halton", 4096, 4, scramble="owen", seed=2)
    assert not np.array_equal(a, b)
    # mean of many independent scrambles of one point is close to 1/2 (unbiasedness)
    first = np.array([ldsample.points("halton", 2, 3, scramble="owen", seed=s)[1] for s in range(400)])
    assert np.all(np.abs(first.mean(axis=0) - 0.5) < 0.06)


def test_cranley_patterson_is_a_shift():
    a = ldsample.points("halton", 64, 3)
    b = ldsample.points("halton", 64, 3, scramble="cranley-patterson", seed=4)
    shift = (b[0] - a[0]) % 1.0
    assert np.allclose((a + shift) % 1.0, b, atol=1e-15)


def test_engine_continues_the_sequence():
    e = ldsample.Halton(5, scramble="digit-permutation", seed=8)
    a = np.vstack([e.random(10), e.random(7)])
    assert np.array_equal(a, ldsample.points("halton", 17, 5, scramble="digit-permutation", seed=8))


def test_scramble_true_is_digit_permutation():
    a = ldsample.Halton(3, seed=2).random(5)
    assert np.array_equal(a, ldsample.points("halton", 5, 3, scramble="digit-permutation", seed=2))


def test_thousand_dimensions():
    p = ldsample.points("halton", 100, 1000)
    assert p.shape == (100, 1000)
    assert p[1, 999] == 1 / 7919
