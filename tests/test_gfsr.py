"""GFSR sequences and full-period GFSR sets through the public API."""

import numpy as np
import pytest
from conftest import t_value_of_points

import ldsample
from ldsample import _core


def brute_star(p: np.ndarray) -> float:
    """O(n^3) star discrepancy over the critical grid (NumPy broadcasting)."""
    n = len(p)
    xs = np.unique(np.append(p[:, 0], 1.0))
    ys = np.unique(np.append(p[:, 1], 1.0))
    le = (p[:, 0][None, None, :] <= xs[:, None, None]) & (p[:, 1][None, None, :] <= ys[None, :, None])
    lt = (p[:, 0][None, None, :] < xs[:, None, None]) & (p[:, 1][None, None, :] < ys[None, :, None])
    vol = xs[:, None] * ys[None, :]
    return float(max((le.sum(-1) / n - vol).max(), (vol - lt.sum(-1) / n).max()))


def test_default_is_deterministic_and_seeds_change_the_fill():
    a = ldsample.points("gfsr", 1000, 2)
    assert np.array_equal(a, ldsample.points("gfsr", 1000, 2))
    b = ldsample.points("gfsr", 1000, 2, seed=1)
    assert np.array_equal(b, ldsample.points("gfsr", 1000, 2, seed=1))
    assert not np.array_equal(a, b)
    assert ((a >= 0) & (a < 1)).all()


@pytest.mark.parametrize("bits,dtype", [(32, "uint32"), (64, "uint64")])
def test_words_obey_the_recurrence_and_tuples_do_not_overlap(bits, dtype):
    for preset, p, q in [("m521", 521, 32), ("r250", 250, 103)]:
        w = ldsample.points("gfsr", 30000, 1, dtype=dtype, bits=bits, preset=preset)[:, 0]
        i = np.arange(p, len(w))
        assert np.array_equal(w[i], w[i - p] ^ w[i - p + q])
        t = ldsample.points("gfsr", 10000, 3, dtype=dtype, bits=bits, preset=preset)
        assert np.array_equal(t.ravel(), w[:30000])


def test_seeking_equals_running():
    g = _core.Generator("gfsr", 3, "none", None, None, {"preset": "m1279"})
    whole = g.fill(0, 300000)
    for start in (1, 426, 1279, 123457):
        assert np.array_equal(g.fill(start, 1000), whole[start : start + 1000])
    assert np.array_equal(g.fill(0, 300000, workers=1), g.fill(0, 300000, workers=2))


def test_lookup_table_mode_equals_the_recurrence():
    direct = ldsample.points("gfsr", 4096, 2, seed=3)
    table = ldsample.points("gfsr", 4096, 2, seed=3, table=4096)
    assert np.array_equal(direct, table)
    g = _core.Generator("gfsr", 2, "none", 3, None, {"table": 4096})
    assert g.capacity == 4096
    with pytest.raises(ValueError, match="only 4096 exist"):
        g.fill(4000, 200)


def test_k_distribution():
    ft = _core.Generator("gfsr", 1, "none", None, None, {"preset": "lewis-payne", "init": "fushimi-tezuka"})
    assert ft.k_distribution(32) == 3  # floor(98 / 32)
    ft8 = _core.Generator("gfsr", 1, "none", None, None, {"preset": "lewis-payne", "init": "fushimi-tezuka", "resolution": 8})
    assert ft8.k_distribution(8) == 12
    lp = _core.Generator("gfsr", 1, "none", None, None, {"preset": "lewis-payne"})
    assert 0 <= lp.k_distribution(32) <= 3
    seeded = _core.Generator("gfsr", 1, "none", 5, None, {"init": "seeded"})
    with pytest.raises(ValueError, match="seeded"):
        seeded.k_distribution(8)


@pytest.mark.parametrize(
    "params,needle",
    [
        ({"p": 98, "q": 28}, "not a primitive trinomial"),
        ({"p": 98}, "go together"),
        ({"preset": "r251"}, "r250"),
        ({"bits": 16}, "32 or 64"),
        ({"init": "fushimi-tezuka", "k": 99}, "p / 32"),
        ({"init": "nope"}, "lewis-payne, fushimi-tezuka, seeded"),
        ({"p": 1280, "q": 3}, "cannot be certified|not a primitive"),
    ],
)
def test_bad_gfsr_parameters(params, needle):
    with pytest.raises(ValueError, match=needle):
        ldsample.points("gfsr", 4, 2, **params)


# NOTES 1.5.4: exhaustive-search optima for the full-period GFSR pair sets
NOTES_STAR = {16: 0.1250, 64: 0.04297, 256: 0.01282}


@pytest.mark.parametrize("n", [16, 64, 256])
def test_gfsr_set_presets(n):
    p = ldsample.points("gfsr-set", n, 2)
    assert len(np.unique(p, axis=0)) == n
    assert (p * n == np.floor(p * n)).all()  # on the 2^-m grid
    exact = ldsample.discrepancy(p)
    assert exact == pytest.approx(NOTES_STAR[n], abs=5e-6)
    if n <= 64:
        assert exact == pytest.approx(brute_star(p), abs=1e-15)
    m = n.bit_length() - 1
    t = t_value_of_points(p, m)
    # the digital-net quality survives Owen scrambling and digital shifts
    for scr in ("owen", "digital-shift"):
        assert t_value_of_points(ldsample.points("gfsr-set", n, 2, scramble=scr, seed=4), m) == t


def test_gfsr_set_parameters():
    tw = ldsample.points("gfsr-set", 64, 2, poly=0b1100111, decimation=22)
    assert ldsample.discrepancy(tw) == pytest.approx(0.04297, abs=5e-6)
    with pytest.raises(ValueError, match="search gfsr -n 128"):
        ldsample.points("gfsr-set", 128, 2)
    with pytest.raises(ValueError, match="power of two"):
        ldsample.points("gfsr-set", 100, 2)
    with pytest.raises(ValueError, match="degree 4"):
        ldsample.points("gfsr-set", 64, 2, poly=19, delay=2)
    with pytest.raises(ValueError, match="not primitive"):
        ldsample.points("gfsr-set", 16, 2, poly=0b11111, delay=2)
    with pytest.raises(ValueError, match="coprime"):
        ldsample.points("gfsr-set", 64, 2, poly=67, decimation=21)


def test_search_gfsr_returns_the_presets():
    assert ldsample.search_gfsr(64, keep=1)[0] | {} == {
        "n": 64, "poly": 67, "poly_text": "x^6 + x + 1", "star": 0.04296875, "delay": 20,
    }
    taus = ldsample.search_gfsr(16, mode="tausworthe", keep=3)
    assert taus[0]["star"] == 0.125
