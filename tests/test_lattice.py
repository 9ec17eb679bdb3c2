"""Rank-1 lattices, Fibonacci lattices and the lattice sequence through the public API."""

import numpy as np
import pytest

import ldsample
from ldsample import _core


def test_points_lie_on_the_lattice():
    for n, g in [(64, 19), (256, 157), (1000, 383)]:
        p = ldsample.points("lattice", n, 2, g=g)
        k = np.arange(n)
        assert np.array_equal(p[:, 0], k / n)
        assert np.array_equal(p[:, 1], (k * g % n) / n)


def test_default_is_the_p2_optimum_and_criteria_differ():
    for n in (64, 256):
        best = ldsample.search_lattice(n, "p2", keep=1)[0]["g"]
        assert np.array_equal(ldsample.points("lattice", n, 2), ldsample.points("lattice", n, 2, g=best))
    star = ldsample.search_lattice(64, "star", keep=2)
    assert [r["g"] for r in star] == [29, 53]
    assert star[0]["value"] == pytest.approx(ldsample.discrepancy(ldsample.points("lattice", 64, 2, g=29)))
    assert ldsample.search_lattice(64, "zaremba", keep=1)[0]["value"] == 19
    assert ldsample.search_lattice(16, "distance", keep=1)[0]["g"] == 3


def test_korobov_and_cbc_vectors():
    p = ldsample.points("lattice", 64, 3, a=5)
    k = np.arange(64)
    assert np.array_equal(p[:, 2], (k * 25 % 64) / 64)
    z = ldsample.search_lattice(64, d=3, keep=1)[0]["z"]
    assert z == [1, 5, 25]
    cbc = ldsample.search_lattice(1021, d=6, method="cbc")[0]
    p = ldsample.points("lattice", 1021, 6, z=cbc["z"])
    assert np.array_equal(p[:, 5], (np.arange(1021) * cbc["z"][5] % 1021) / 1021)
    assert np.array_equal(ldsample.points("lattice", 1021, 6, method="cbc"), p)


def test_cranley_patterson_shift_is_a_shifted_lattice():
    a = ldsample.points("lattice", 64, 2, g=19, scramble="cranley-patterson", seed=2)
    b = ldsample.points("lattice", 64, 2, g=19)
    shift = (a[0] - b[0]) % 1.0
    assert np.allclose((a - shift) % 1.0, b, atol=1e-12)
    assert not np.array_equal(a, ldsample.points("lattice", 64, 2, g=19, scramble="cranley-patterson", seed=3))


def test_fibonacci():
    p = ldsample.points("fibonacci", 89, 2)
    assert np.array_equal(p, ldsample.points("lattice", 89, 2, g=55))
    with pytest.raises(ValueError, match="89, 144"):
        ldsample.points("fibonacci", 100, 2)


def test_lattice_sequence_is_extensible():
    z = [1, 182667, 213731, 255351]  # Kuo's vector, first components
    p = ldsample.points("lattice-sequence", 1 << 12, 4)
    for k in (3, 8, 12):
        n = 1 << k
        got = sorted(map(tuple, (p[:n] * n).astype(np.int64).tolist()))
        want = sorted(tuple(i * zj % n for zj in z) for i in range(n))
        assert got == want
    assert np.array_equal(ldsample.points("lattice-sequence", 16, 2, z=[1, 5], bits=4)[:, 1] * 16 % 1, np.zeros(16))


def test_lattice_sequence_matches_qmcpy():
    qp = pytest.importorskip("qmcpy")
    ours = ldsample.points("lattice-sequence", 1024, 5)
    theirs = qp.Lattice(5, randomize=False, order="RADICAL INVERSE", seed=7)(1024, warn=False)
    assert np.array_equal(ours, np.asarray(theirs).reshape(1024, 5))


@pytest.mark.parametrize(
    "kwargs,needle",
    [
        ({"n": 64, "d": 2, "g": 18}, "coprime"),
        ({"n": 64, "d": 2, "g": 64}, "allowed 1..64"),
        ({"n": 64, "d": 3, "z": [1, 5]}, "2 components"),
        ({"n": 64, "d": 3, "g": 5}, "for d = 3 give z or a"),
        ({"n": 64, "d": 2, "criterion": "best"}, "zaremba, p2, distance, star"),
        ({"n": 64, "d": 3, "criterion": "star"}, "2D searches"),
        ({"n": 64, "d": 2, "g": 5, "a": 3}, "at most one"),
    ],
)
def test_bad_lattice_parameters(kwargs, needle):
    n, d = kwargs.pop("n"), kwargs.pop("d")
    with pytest.raises(ValueError, match=needle):
        ldsample.points("lattice", n, d, **kwargs)


def test_search_guards():
    with pytest.raises(ValueError, match="above"):
        ldsample.search_lattice(1 << 14, "star")
    with pytest.raises(ValueError, match="2D-only"):
        ldsample.search_lattice(64, "zaremba", d=3)
