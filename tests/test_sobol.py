"""Sobol: SciPy bit equality, golden values, net properties, engine semantics."""

import warnings

import numpy as np
import pytest
from scipy.stats import qmc

import ldsample
from conftest import t_value_of_points

DIRS = "crates/ldsample/data/joe-kuo/new-joe-kuo-6.21201"


def test_equals_scipy_first_2_16_points_in_64_dims():
    ours = ldsample.points("sobol", 1 << 16, 64)
    theirs = qmc.Sobol(64, scramble=False).random(1 << 16)
    assert np.array_equal(ours, theirs)


@pytest.mark.parametrize("d", [500, 4096, 21201])
def test_equals_scipy_in_high_dims(d):
    ours = ldsample.points("sobol", 256, d)
    theirs = qmc.Sobol(d, scramble=False).random(256)
    assert np.array_equal(ours, theirs)


def test_equals_scipy_after_fast_forward():
    ours = ldsample.Sobol(7, scramble=False).fast_forward(1000).random(24)
    theirs = qmc.Sobol(7, scramble=False).fast_forward(1000).random(24)
    assert np.array_equal(ours, theirs)


def test_golden_first_points():
    p = ldsample.points("sobol", 8, 3)
    expected = [[0, 0, 0], [0.5, 0.5, 0.5], [0.75, 0.25, 0.25], [0.25, 0.75, 0.75],
                [0.375, 0.375, 0.625], [0.875, 0.875, 0.125], [0.625, 0.125, 0.875], [0.125, 0.625, 0.375]]
    assert p.tolist() == expected


def test_golden_scrambled_values_are_stable():
    # Pinned values: a change here means every user's seeded results changed.
    owen = ldsample.points("sobol", 2, 2, scramble="owen", seed=7, dtype="uint32")
    shift = ldsample.points("sobol", 2, 2, scramble="digital-shift", seed=7, dtype="uint32")
    assert shift[1].tolist() == (shift[0] ^ np.uint32(1 << 31)).tolist()
    again = ldsample.points("sobol", 2, 2, scramble="owen", seed=7, dtype="uint32")
    assert np.array_equal(owen, again)
    assert owen.tolist() == GOLDEN_OWEN_SEED7


# ldsample 0.1.0, Burley hash Owen scramble, key derivation in scramble.rs
GOLDEN_OWEN_SEED7 = [[676288432, 3989426818], [3648149530, 171292652]]


def test_bits64_top_half_equals_bits32():
    a = ldsample.points("sobol", 4096, 5, dtype="uint32")
    b = ldsample.points("sobol", 4096, 5, dtype="uint64", bits=64)
    assert np.array_equal(a.astype(np.uint64), b >> np.uint64(32))


def test_float32_is_below_one_and_truncated():
    p = ldsample.points("sobol", 1 << 12, 4, scramble="owen", seed=3, dtype=np.float32)
    assert p.dtype == np.float32 and p.max() < 1.0 and p.min() >= 0.0
    w = ldsample.points("sobol", 1 << 12, 4, scramble="owen", seed=3, dtype="uint32")
    assert np.array_equal(p, ((w >> 8).astype(np.float32) / np.float32(2**24)))


@pytest.mark.parametrize("scramble", ["none", "digital-shift", "owen", "lms"])
@pytest.mark.parametrize("shuffle", [False, True])
def test_first_two_dims_are_0m2_nets(scramble, shuffle):
    p = ldsample.points("sobol", 1 << 10, 2, scramble=scramble, seed=11, shuffle=shuffle)
    for m in range(1, 11):
        assert t_value_of_points(p[: 1 << m], m) == 0


def generator_matrix_t_value(dirs: np.ndarray, j: int, k: int, m: int) -> int:
    """t of dims (j, k) for 2^m points from the generator matrices: the smallest t with
    rank(first a rows of C_j ; first m-t-a rows of C_k) = m - t for all a."""
    def rows(dim, count):
        # row r of C (digit r+1) over columns 0..m-1: bit (31 - r) of direction number c
        return [[(int(dirs[c, dim]) >> (31 - r)) & 1 for c in range(m)] for r in range(count)]

    def rank_gf2(mat):
        mat = [int("".join(map(str, r)), 2) for r in mat]
        rank = 0
        for bit in reversed(range(m)):
            pivot = next((i for i in range(rank, len(mat)) if mat[i] >> bit & 1), None)
            if pivot is None:
                continue
            mat[rank], mat[pivot] = mat[pivot], mat[rank]
            for i in range(len(mat)):
                if i != rank and mat[i] >> bit & 1:
                    mat[i] ^= mat[rank]
            rank += 1
        return rank

    for t in range(m + 1):
        if all(rank_gf2(rows(j, a) + rows(k, m - t - a)) == m - t for a in range(m - t + 1)):
            return t
    return m


@pytest.mark.parametrize("pair", [(0, 2), (1, 2), (2, 3), (3, 5), (4, 7)])
def test_other_pairs_meet_their_matrix_t_value(pair):
    m = 10
    d = max(pair) + 1
    # unscrambled point i is the XOR of v_c over the bits c of gray(i) = i ^ (i >> 1), and
    # gray(2^(c+1) - 1) = 2^c, so that point is the direction number v_c itself
    idx = [(1 << (c + 1)) - 1 for c in range(m)]
    g = ldsample._core.Generator("sobol", d)
    dirs = np.array([g.fill(i, 1, "uint32")[0] for i in idx])
    t_matrix = generator_matrix_t_value(dirs, pair[0], pair[1], m)
    for scramble in ["none", "digital-shift", "owen", "lms"]:
        p = ldsample.points("sobol", 1 << m, d, scramble=scramble, seed=5)[:, list(pair)]
        assert t_value_of_points(p, m) == t_matrix, (pair, scramble)


def test_engine_semantics():
    e = ldsample.Sobol(3, scramble="owen", seed=9)
    a = e.random_base2(4)
    b = e.random(16)
    e.reset()
    c = e.random(32)
    assert np.array_equal(np.vstack([a, b]), c)
    assert e.num_generated == 32
    e.reset().fast_forward(16)
    assert np.array_equal(e.random(16), b)


def test_power_of_two_warning_and_random_base2_error():
    e = ldsample.Sobol(2, scramble=False)
    with pytest.warns(UserWarning, match="power of 2"):
        e.random(10)
    with pytest.raises(ValueError, match="power of 2"):
        e.random_base2(2)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        ldsample.Sobol(2, scramble=False).random(16)


def test_scramble_true_is_lms_and_seeded():
    a = ldsample.Sobol(4, seed=1).random(8)
    b = ldsample.points("sobol", 8, 4, scramble="lms", seed=1)
    assert np.array_equal(a, b)
    assert not np.array_equal(a, ldsample.Sobol(4, seed=2).random(8))


def test_lms_keeps_first_point_random_but_net():
    p = ldsample.points("sobol", 1 << 8, 2, scramble="lms", seed=4)
    assert t_value_of_points(p, 8) == 0
    assert p[0].tolist() != [0.0, 0.0]


def test_capacity_of_32_bit_words():
    e = ldsample.Sobol(2, scramble=False).fast_forward(2**32 - 1)
    assert e.random(1).shape == (1, 2)
    with pytest.raises(ValueError, match="bits=64"):
        ldsample._core.Generator("sobol", 2).fill(2**32 - 1, 2)
