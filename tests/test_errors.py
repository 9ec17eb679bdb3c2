"""Bad input gets a clear ValueError/TypeError naming the limit, never a panic or a wrong answer."""

import numpy as np
import pytest

import ldsample


@pytest.mark.parametrize(
    "call,exc,match",
    [
        (lambda: ldsample.points("sobol", -1, 2), ValueError, "n must be >= 0"),
        (lambda: ldsample.points("sobol", 4, 0), ValueError, "d must be >= 1"),
        (lambda: ldsample.points("sobol", 4, 21202), ValueError, "21201"),
        (lambda: ldsample.points("halton", 4, 100_001), ValueError, "100000"),
        (lambda: ldsample.points("nope", 4, 2), ValueError, "allowed: sobol, halton"),
        (lambda: ldsample.points("sobol", 4, 2, scramble="owenn"), ValueError, "allowed: none, digital-shift, owen, lms"),
        (lambda: ldsample.points("halton", 4, 2, scramble="lms"), ValueError, "digit-permutation"),
        (lambda: ldsample.points("sobol", 4, 2, seed=1.5), TypeError, "seed must be an integer"),
        (lambda: ldsample.points("sobol", 4, 2, seed="1"), TypeError, "seed must be an integer"),
        (lambda: ldsample.points("sobol", 4, 2, seed=-1), ValueError, "seed must be in"),
        (lambda: ldsample.points("sobol", 4, 2, seed=2**64), ValueError, "seed must be in"),
        (lambda: ldsample.points("sobol", 2.0, 2), TypeError, "n must be an integer"),
        (lambda: ldsample.points("sobol", True, 2), TypeError, "n must be an integer"),
        (lambda: ldsample.points("jittered", 10, 2), ValueError, "9 \\(3\\^2\\) and 16 \\(4\\^2\\)"),
        (lambda: ldsample.points("sobol", 4, 2, colour="red"), ValueError, "unknown parameter 'colour'; allowed: bits, shuffle"),
        (lambda: ldsample.points("sobol", 4, 2, bits=16), ValueError, "bits must be 32 or 64"),
        (lambda: ldsample.points("sobol", 4, 2, shuffle="maybe"), ValueError, "true or false"),
        (lambda: ldsample.points("halton", 4, 2, dtype="uint32"), ValueError, "not integer"),
        (lambda: ldsample.points("sobol", 4, 2, dtype="int8"), ValueError, "dtype must be one of"),
        (lambda: ldsample.points("sobol", 4, 2, workers=0), ValueError, "workers must be >= 1"),
        (lambda: ldsample.points("poisson-disk", 10, 2, radius=float("nan")), ValueError, "radius must be in \\(0, 1\\)"),
        (lambda: ldsample.points("poisson-disk", 10, 2, radius=2.0), ValueError, "radius must be in"),
        (lambda: ldsample.points("poisson-disk", 10, 7), ValueError, "allowed 1..=4"),
        (lambda: ldsample.points("poisson-disk", 10, 2, method="lloyd"), ValueError, "dart, bridson"),
        (lambda: ldsample.points("ansi-rand", 4, 1, seed=2**32), ValueError, "srand"),
        (lambda: ldsample.Sobol(2, bits=63), ValueError, "bits must be 32 or 64"),
        (lambda: ldsample.Sobol(2, scramble=3), TypeError, "scramble must be"),
    ],
)
def test_bad_input(call, exc, match):
    with pytest.raises(exc, match=match):
        call()


def test_output_beyond_memory_is_refused_before_allocating():
    with pytest.raises(ValueError, match="exceeds the memory limit"):
        ldsample.points("sobol", 2**40, 1000)
    with pytest.raises(ValueError, match="overflows|exceeds"):
        ldsample.points("random", 2**62, 2**20)


def test_memory_limit_is_configurable(monkeypatch):
    monkeypatch.setenv("LDSAMPLE_MAX_BYTES", str(1 << 20))
    with pytest.raises(ValueError, match="1.0 MiB"):
        ldsample.points("sobol", 1 << 20, 2)
    assert ldsample.points("sobol", 1 << 10, 2).shape == (1024, 2)


def test_point_set_rows_past_the_set_are_refused():
    g = ldsample._core.Generator("hammersley", 2, size=16)
    with pytest.raises(ValueError, match="only 16 exist"):
        g.fill(10, 10)


def test_zero_points_is_an_empty_array():
    p = ldsample.points("sobol", 0, 3)
    assert p.shape == (0, 3) and p.dtype == np.float64
    assert ldsample.Sobol(3).random(0).shape == (0, 3)
