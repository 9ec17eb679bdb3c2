"""random, ansi-rand, jittered, n-rooks, poisson-disk."""

import numpy as np
import pytest

import ldsample


def test_ansi_rand_golden():
    p = ldsample.points("ansi-rand", 10, 1, dtype="uint32").ravel().tolist()
    assert p == [16838, 5758, 10113, 17515, 31051, 5627, 23010, 7419, 16212, 4086]
    f = ldsample.points("ansi-rand", 3, 1).ravel()
    assert f.tolist() == [16838 / 32768, 5758 / 32768, 10113 / 32768]


def test_ansi_rand_reference_implementation():
    def c_rand(seed, count):
        nxt, out = seed, []
        for _ in range(count):
            nxt = (nxt * 1103515245 + 12345) % 2**32
            out.append((nxt // 65536) % 32768)
        return out
    got = ldsample.points("ansi-rand", 500, 2, seed=2024, dtype="uint32").ravel().tolist()
    assert got == c_rand(2024, 1000)


def test_random_is_seeded_uniform_and_random_access():
    a = ldsample.points("random", 1 << 16, 2, seed=3)
    assert np.array_equal(a, ldsample.points("random", 1 << 16, 2, seed=3))
    assert not np.array_equal(a, ldsample.points("random", 1 << 16, 2, seed=4))
    assert abs(a.mean() - 0.5) < 0.005
    e = ldsample.Random(2, seed=3).fast_forward(1000)
    assert np.array_equal(e.random(5), a[1000:1005])


def test_random_golden():
    w = ldsample.points("random", 2, 2, seed=0, dtype="uint64")
    assert w.tolist() == GOLDEN_RANDOM_SEED0


# PCG64 XSL-RR, seed expansion in rng.rs (Pcg64::new)
GOLDEN_RANDOM_SEED0 = [[12982725448801143835, 16381805265932018408], [5984628203931915506, 5553758051158346588]]


@pytest.mark.parametrize("n,d", [(16, 2), (64, 2), (27, 3), (256, 4)])
def test_jittered_one_point_per_cell(n, d):
    p = ldsample.points("jittered", n, d, seed=1)
    k = round(n ** (1 / d))
    cells = np.floor(p * k).astype(int)
    flat = sum(cells[:, j] * k**j for j in range(d))
    assert np.array_equal(np.sort(flat), np.arange(n))


def test_jittered_rejects_other_sizes_with_nearest():
    with pytest.raises(ValueError, match=r"49 \(7\^2\) and 64 \(8\^2\)"):
        ldsample.points("jittered", 50, 2)


@pytest.mark.parametrize("d", [1, 2, 5])
def test_n_rooks_one_per_row_and_column(d):
    n = 200
    p = ldsample.points("n-rooks", n, d, seed=2)
    for j in range(d):
        assert np.array_equal(np.sort(np.floor(p[:, j] * n).astype(int)), np.arange(n))


def min_distance(p):
    diff = p[:, None, :] - p[None, :, :]
    dist = np.sqrt((diff**2).sum(-1))
    dist[np.diag_indices(len(p))] = np.inf
    return dist.min()


@pytest.mark.parametrize("method,d", [("dart", 1), ("dart", 2), ("dart", 3), ("bridson", 2), ("bridson", 3)])
def test_poisson_disk_minimum_distance(method, d):
    r = 0.6 * 300 ** (-1 / d)
    p = ldsample.points("poisson-disk", 300, d, seed=5, method=method, radius=r)
    assert p.shape == (300, d)
    assert min_distance(p) >= r


def test_poisson_disk_default_radius_and_jamming_error():
    p = ldsample.points("poisson-disk", 256, 2, seed=1)
    assert min_distance(p) >= 0.7 / 16
    with pytest.raises(RuntimeError, match="placed only"):
        ldsample.points("poisson-disk", 100, 2, radius=0.2, max_attempts=20000)
    with pytest.raises(RuntimeError, match="admits only"):
        ldsample.points("poisson-disk", 1000, 2, radius=0.1, method="bridson")
