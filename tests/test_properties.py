"""Property tests: random access = sequential, thread-count independence, range, determinism."""

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import ldsample

SEQUENCES = [("sobol", "none"), ("sobol", "owen"), ("sobol", "lms"), ("sobol", "digital-shift"),
             ("halton", "none"), ("halton", "digit-permutation"), ("halton", "owen"),
             ("halton", "cranley-patterson"), ("random", "none"), ("ansi-rand", "none"),
             ("gfsr", "none"), ("lattice-sequence", "none"), ("lattice-sequence", "cranley-patterson")]


@settings(max_examples=40, deadline=None)
@given(case=st.sampled_from(SEQUENCES), start=st.integers(0, 5000), n=st.integers(1, 300),
       d=st.integers(1, 9), seed=st.integers(0, 2**64 - 1))
def test_random_access_equals_sequential(case, start, n, d, seed):
    name, scr = case
    if name == "ansi-rand":
        seed %= 2**32
    if name == "lattice-sequence":
        start %= 1 << 19
    g = ldsample._core.Generator(name, d, scr, seed)
    whole = g.fill(0, start + n)
    assert np.array_equal(g.fill(start, n), whole[start:])


@settings(max_examples=25, deadline=None)
@given(case=st.sampled_from(SEQUENCES + [("hammersley", "owen"), ("n-rooks", "none"), ("jittered", "none"),
                                         ("lattice", "cranley-patterson"), ("gfsr-set", "owen")]),
       seed=st.integers(0, 2**32 - 1), dtype=st.sampled_from(["float64", "float32"]))
def test_points_in_unit_cube(case, seed, dtype):
    name, scr = case
    p = ldsample.points(name, 256 if name == "gfsr-set" else 4096, 2, scramble=scr, seed=seed, dtype=dtype)
    assert p.dtype == dtype and np.all(p >= 0) and np.all(p < 1) and np.all(np.isfinite(p))


@pytest.mark.parametrize("name,scr", SEQUENCES + [("hammersley", "digit-permutation"), ("n-rooks", "none"), ("jittered", "none"),
                                                  ("lattice", "cranley-patterson"), ("gfsr-set", "owen")])
def test_same_bits_for_one_and_two_workers(name, scr):
    n = {"jittered": 256 * 256, "gfsr-set": 256}.get(name, 1 << 16)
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


@settings(max_examples=30, deadline=None)
@given(init=st.sampled_from(["lewis-payne", "fushimi-tezuka", "seeded"]), bits=st.sampled_from([32, 64]),
       preset=st.sampled_from(["lewis-payne", "r250", "m521"]), start=st.integers(0, 10**6), seed=st.integers(0, 2**32))
def test_gfsr_any_init_seeks_exactly(init, bits, preset, start, seed):
    g = ldsample._core.Generator("gfsr", 1, "none", seed, None, {"init": init, "bits": bits, "preset": preset})
    dt = "uint32" if bits == 32 else "uint64"
    w = g.fill(start, 1500, dt)[:, 0]
    p, q = {"lewis-payne": (98, 27), "r250": (250, 103), "m521": (521, 32)}[preset]
    i = np.arange(p, len(w))
    assert np.array_equal(w[i], w[i - p] ^ w[i - p + q])
    assert np.array_equal(g.fill(start + 700, 10, dt), g.fill(start, 710, dt)[700:])


@settings(max_examples=40, deadline=None)
@given(n=st.integers(2, 3000), g=st.integers(1, 2999))
def test_lattice_points_are_exact_rationals(n, g):
    from math import gcd

    g = g % n or 1
    if gcd(g, n) != 1:
        with pytest.raises(ValueError, match="coprime"):
            ldsample.points("lattice", n, 2, g=g)
        return
    p = ldsample.points("lattice", n, 2, g=g)
    k = np.arange(n)
    assert np.array_equal(p[:, 1], (k * g % n) / n)
