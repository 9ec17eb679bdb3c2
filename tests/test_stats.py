"""Per-pixel discrepancy, spectra, t-values, minimum distance, spherical-cap discrepancy."""

import math

import numpy as np
import pytest

import ldsample
from conftest import t_value_of_points


def test_pixel_discrepancy_strategies():
    same = ldsample.pixel_discrepancy("sobol", 16, 4, 3, strategy="same")
    assert same["values"].shape == (3, 4)
    assert np.all(same["values"] == ldsample.discrepancy(ldsample.points("sobol", 16, 2)))
    seeded = ldsample.pixel_discrepancy("sobol", 16, 4, 3, scramble="owen", seed=5)
    v = seeded["values"]
    assert len(np.unique(v)) > 1 and seeded["max"] == v.max()
    # pixel (x, y) = (1, 2) is pixel index 2 * 4 + 1; its set is reproducible from its seed
    again = ldsample.pixel_discrepancy("sobol", 16, 4, 3, scramble="owen", seed=5, workers=1)
    assert np.array_equal(v, again["values"])
    stream = ldsample.pixel_discrepancy("halton", 16, 4, 3, strategy="stream", method="l2-star")
    block = ldsample.points("halton", 16 * 12, 2)[16 * 9 : 16 * 10]
    assert stream["values"][2, 1] == pytest.approx(ldsample.discrepancy(block, "l2-star", squared=True), rel=1e-15)
    with pytest.raises(ValueError, match="same, seed, stream"):
        ldsample.pixel_discrepancy("sobol", 16, 2, 2, strategy="tiles")


def test_periodogram_is_exact_and_symmetric():
    x = ldsample.points("random", 300, 2, seed=2)
    p = ldsample.periodogram(x, 16)
    k = np.arange(16) - 8
    for i, j in [(0, 0), (3, 11), (8, 9), (15, 1)]:
        f = np.exp(-2j * np.pi * (k[i] * x[:, 0] + k[j] * x[:, 1])).sum()
        assert p[i, j] == pytest.approx(abs(f) ** 2 / 300, rel=1e-9, abs=1e-9)
    assert p[8, 8] == pytest.approx(300)
    # white noise: radial mean near 1 and anisotropy about 0 dB averaged over sets
    sets = [ldsample.points("random", 256, 2, seed=s) for s in range(20)]
    r = ldsample.radial_spectrum(ldsample.periodogram(sets, 32))
    assert abs(r["mean"][4:].mean() - 1) < 0.1
    assert abs(np.nanmean(r["anisotropy_db"][4:]) - (-10 * math.log10(20))) < 1.5


def test_t_value_matches_counting():
    for name, n, d in [("sobol", 256, 2), ("sobol", 256, 3), ("gfsr-set", 256, 2), ("gfsr-set", 64, 2)]:
        w = ldsample.points(name, n, d, dtype="uint32")
        m = n.bit_length() - 1
        t = ldsample.t_value(w)
        if d == 2:
            assert t == t_value_of_points(w / 2.0**32, m)
    assert ldsample.t_value(ldsample.points("sobol", 256, 2, dtype="uint32")) == 0
    with pytest.raises(ValueError, match="not a digital net"):
        ldsample.t_value(ldsample.points("sobol", 256, 2, dtype="uint32", scramble="owen", seed=1))
    with pytest.raises(ValueError, match="uint32"):
        ldsample.t_value(np.zeros((4, 2)))


def test_min_distance():
    x = ldsample.points("lattice", 89, 2, g=55)
    d = ldsample.min_distance(x, normalized=False)
    brute = min(
        math.hypot(*(min(abs(a - b), 1 - abs(a - b)) for a, b in zip(x[i], x[j])))
        for i in range(89) for j in range(i + 1, 89)
    )
    assert d == pytest.approx(brute, rel=1e-15)
    assert 0.7 < ldsample.min_distance(x) <= 1.0  # Fibonacci lattices are nearly hexagonal


def test_cap_discrepancy():
    rng = np.random.default_rng(1)
    v = rng.normal(size=(500, 3))
    v /= np.linalg.norm(v, axis=1, keepdims=True)
    d2 = ldsample.cap_discrepancy(v, squared=True)
    dist = np.linalg.norm(v[:, None] - v[None], axis=-1).sum()
    assert d2 == pytest.approx(1 / 3 - dist / (4 * 500**2), rel=1e-9)
    assert d2 > 0
    with pytest.raises(ValueError, match="unit vectors"):
        ldsample.cap_discrepancy(v * 2)
