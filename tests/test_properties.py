"""Property tests: random access = sequential, thread-count independence, range, determinism."""

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import ldsample

SEQUENCES = [("sobol", "none"), ("sobol", "owen"), ("sobol", "lms"), ("sobol", "digital-shift"),
             ("halton", "none"), ("halton", "digit-permutation"), ("halton", "owen"),
             ("halton", "cranley-patterson"), ("random", "none"), ("ansi-rand", "none")]


@settings(max_examples=40, deadline=None)
@given(case=st.sampled_from(SEQUENCES), start=st.integers(0, 5000), n=st.integers(1, 300),
       d=st.integers(1, 9), seed=st.integers(0, 2**64 - 1))
def test_random_access_equals_sequential(case, start, n, d, seed):
    name, scr = case
    if name == "ansi-rand":
        seed %= 2**32
    g = ldsample._core.Generator(name, d, scr, seed)
    whole = g.fill(0, start + n)
    assert np.array_equal(g.fill(start, n), whole[start:])


@settings(max_examples=25, deadline=None)
@given(case=st.sampled_from(SEQUENCES + [("hammersley", "owen"), ("n-rooks", "none"), ("jittered", "none")]),
       seed=st.integers(0, 2**32 - 1), dtype=st.sampled_from(["float64", "float32"]))
def test_points_in_unit_cube(case, seed, dtype):
    name, scr = case
    p = ldsample.points(name, 4096, 2, scramble=scr, seed=seed, dtype=dtype)
    assert p.dtype == dtype and np.all(p >= 0) and np.all(p < 1) and np.all(np.isfinite(p))


@pytest.mark.parametrize("name,scr", SEQUENCES + [("hammersley", "digit-permutation"), ("n-rooks", "none"), ("jittered", "none")])
def test_same_bits_for_one_and_two_workers(name, scr):
    n = 1 << 16 if name != "jittered" else 256 * 256
    a = ldsample.points(name, n, 2, scramble=scr, seed=77, workers=1)
    b = ldsample.points(name, n, 2, scramble=scr, seed=77, workers=2)
    c = ldsample.points(name, n, 2, scramble=scr, seed=77)
    assert np.array_equal(a.view(np.uint64), b.view(np.uint64))
    assert np.array_equal(a.view(np.uint64), c.view(np.uint64))


def test_shuffle_permutes_an_aligned_block():
    plain = ldsample.points("sobol", 1 << 12, 2, scramble="none", dtype="uint32")
    shuffled = ldsample.points("sobol", 1 << 8, 2, scramble="none", shuffle=True, seed=3, dtype="uint32")
    # the first 2^8 shuffled points are an aligned block of 2^8 points of the sequence (in
    # another order); which block depends on the seed, and may lie past the first 2^12
    keys = {tuple(r) for r in plain.tolist()}
    hit = [tuple(r) in keys for r in shuffled.tolist()]
    assert all(hit) or not any(hit)
    assert len({tuple(r) for r in shuffled.tolist()}) == 256
