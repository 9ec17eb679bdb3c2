"""Regressions of the hostile-input review (issue 12): each failed before its fix."""

import subprocess
import sys
import time

import numpy as np
import pytest

import ldsample


@pytest.mark.parametrize("d", [30, 40, 3000])
def test_one_point_in_many_dimensions_is_refused_at_once(d):
    """d >= ~3000 killed the interpreter (stack overflow); d = 25..3000 never returned. Now the
    guard prices the (N + 1)^(d - 2) sweeps: one point is computed up to d = 27 and
    refused above."""
    t = time.perf_counter()
    with pytest.raises(ValueError, match="star-bound"):
        ldsample.discrepancy(np.full((1, d), 0.5))
    assert time.perf_counter() - t < 5


def test_the_cli_survives_a_point_in_3000_dimensions():
    r = subprocess.run([sys.executable, "-m", "ldsample.cli", "discrepancy", "-"], input=" ".join(["0.5"] * 3000),
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2, r.stderr
    assert "star-bound" in r.stderr and "Traceback" not in r.stderr


def test_gfsr_with_dependent_columns_is_refused():
    """delay = 0 made every bit column equal: points (0, 0) or (0.99.., 0.99..)."""
    with pytest.raises(ValueError, match="linearly dependent"):
        ldsample.points("gfsr", 4, 2, delay=0)
    with pytest.raises(ValueError, match="linearly dependent"):
        ldsample.points("gfsr", 4, 2, preset="lewis-payne", delay=0)


def test_a_huge_thread_count_is_a_clear_error_not_a_panic():
    """RAYON_NUM_THREADS=100000 spun for a minute, then printed a rayon panic and backtrace."""
    env = dict(__import__("os").environ, RAYON_NUM_THREADS="100000")
    r = subprocess.run([sys.executable, "-m", "ldsample.cli", "points", "lattice", "-n", "64"], env=env,
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2, (r.stdout, r.stderr)
    assert "RAYON_NUM_THREADS" in r.stderr and "panicked" not in r.stderr and "Traceback" not in r.stderr
    r = subprocess.run([sys.executable, "-m", "ldsample.cli", "reproduce", "--tiny", "--jobs", "100000", "--out", "/tmp/never"],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and "too many" in r.stderr and "panicked" not in r.stderr
    with pytest.raises(ValueError, match="too many"):
        ldsample.points("sobol", 4, 2, workers=100000)
