"""The per-sample core: every generator answers one coordinate by random access
(`Generator.value`, `Generator.word`), equal bit for bit to its bulk fill, at any index up to
the last valid one; reseeding equals building with the seed."""

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import ldsample
from ldsample import _core

SIZES = {"fibonacci": 89, "jittered": 64, "gfsr-set": 64}
CASES = [(g["name"], s) for g in ldsample.catalogue() for s in g["randomizations"]]


def build(name, scramble, d, seed=5):
    n = SIZES.get(name, 1000)
    if name == "jittered":
        d = 2
    if name == "fibonacci":
        d = 2
    return _core.Generator(name, d, scramble, seed, n, {}), n


@pytest.mark.parametrize("name,scramble", CASES, ids=[f"{n}-{s}" for n, s in CASES])
@settings(max_examples=25, deadline=None)
@given(data=st.data())
def test_value_equals_fill(name, scramble, data):
    g, n = build(name, scramble, 3)
    last = min(g.capacity, 1 << 62) - 1
    index = data.draw(st.one_of(st.integers(0, min(last, n - 1)), st.just(last), st.integers(0, last)))
    dim = data.draw(st.integers(0, g.d - 1))
    row = g.fill(index, 1)
    assert g.value(index, dim) == row[0, dim]
    if ldsample.catalogue()[[c["name"] for c in ldsample.catalogue()].index(name)]["integer"]:
        for dtype in ("uint32", "uint64"):
            try:
                w = g.fill(index, 1, dtype)
            except ValueError:
                continue
            assert g.word(index, dim) == int(w[0, dim])


def test_value_outside_the_stream_is_an_error():
    g, n = build("hammersley", "owen", 2)
    with pytest.raises(ValueError, match="point 1000 does not exist"):
        g.value(n, 0)
    with pytest.raises(ValueError, match="dimension 2 does not exist"):
        g.value(0, 2)
    with pytest.raises(ValueError, match="not available"):
        build("halton", "none", 2)[0].word(0, 0)


@pytest.mark.parametrize("name,scramble", [c for c in CASES if c[1] != "none"])
def test_reseeded_equals_a_fresh_build(name, scramble):
    g, n = build(name, scramble, 2, seed=1)
    r = g.reseeded(99)
    if r is None:
        pytest.skip(f"{name} {scramble}: the construction itself is seeded")
    fresh, _ = build(name, scramble, 2, seed=99)
    assert np.array_equal(r.fill(0, 50), fresh.fill(0, 50))
