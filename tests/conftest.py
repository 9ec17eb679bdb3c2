import numpy as np
import pytest


def net_counts(points: np.ndarray, bits: tuple[int, int]) -> np.ndarray:
    """Counts of 2D points in the elementary intervals [a 2^-b0, ...) x [c 2^-b1, ...)."""
    x = np.floor(points[:, 0] * 2.0 ** bits[0]).astype(np.int64)
    y = np.floor(points[:, 1] * 2.0 ** bits[1]).astype(np.int64)
    return np.bincount(x * (1 << bits[1]) + y, minlength=1 << (bits[0] + bits[1]))


def t_value_of_points(points: np.ndarray, m: int) -> int:
    """Smallest t such that every elementary interval of volume 2^(t-m) holds 2^t points."""
    for t in range(m + 1):
        ok = all(
            np.all(net_counts(points, (a, m - t - a)) == 1 << t) for a in range(m - t + 1)
        )
        if ok:
            return t
    return m


@pytest.fixture
def rng():
    return np.random.default_rng(12345)
