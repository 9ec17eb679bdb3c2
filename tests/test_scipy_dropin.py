"""`ldsample.scipy` as a drop-in for `scipy.stats.qmc`: SciPy's own QMC test suite, run with
our module substituted (tests/scipy_qmc_plugin.py), passes except the tests that compare with
SciPy's scrambled random streams, which no other stream can reproduce."""

import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

scipy = pytest.importorskip("scipy")
from scipy.stats import qmc  # noqa: E402

import ldsample  # noqa: E402
import ldsample.scipy as lq  # noqa: E402

SUITE = Path(scipy.__file__).parent / "stats" / "tests" / "test_qmc.py"

# each compares our scrambled points with values SciPy's own random scrambles produced
STREAM_SPECIFIC = {
    "TestHalton::test_sample[Scrambled]": "SciPy's reference values of its own random digit permutations",
    "TestHalton::test_workers": "compares with the same SciPy-scrambled reference as test_sample[Scrambled]",
    "TestSobol::test_sample[Scrambled]": "SciPy's reference values of its own LMS + shift draws",
    "TestNormalQMC::test_NormalQMCSeeded": "its second half feeds our scrambled Sobol' to MultivariateNormalQMC "
                                           "and compares with SciPy's scrambled values",
    "TestUtils::test_geometric_discrepancy": "its last case measures a LatinHypercube sample of SciPy's random stream "
                                             "against that sample's value (the exact cases before it pass)",
}


@pytest.mark.skipif(not SUITE.exists(), reason="this SciPy ships without its tests")
def test_scipys_own_qmc_suite_passes_on_ldsample_scipy():
    env = dict(os.environ, PYTHONPATH=str(Path(__file__).parent) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    r = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "scipy_qmc_plugin", "-p", "no:cacheprovider",
                        "-W", "ignore::DeprecationWarning", str(SUITE), "-rf"],
                       capture_output=True, text=True, env=env, timeout=600, cwd=Path(__file__).parent)
    failed = set(re.findall(r"FAILED \S*test_qmc\.py::(\S+)", r.stdout))
    assert failed <= set(STREAM_SPECIFIC), (failed - set(STREAM_SPECIFIC), r.stdout[-3000:])
    passed = int(re.search(r"(\d+) passed", r.stdout).group(1))
    assert passed >= 150, r.stdout[-500:]


def test_the_substitution_really_happens():
    """The plugin must put our classes in place, or the suite would test SciPy against itself."""
    assert lq.Sobol is not qmc.Sobol and lq.discrepancy is not qmc.discrepancy
    assert issubclass(lq.Sobol, qmc.QMCEngine) and set(lq.__all__) == set(qmc.__all__)


@pytest.mark.parametrize("bits,d", [(2, 2), (3, 2), (5, 5), (30, 5), (31, 5), (33, 5), (64, 5)])
def test_unscrambled_sobol_equals_scipys_for_any_bits(bits, d):
    # (SciPy's bits = 1 in d = 5 fails inside its own initialisation; ours has no such limit)
    n = min(2**bits, 256)
    ours = lq.Sobol(d, scramble=False, bits=bits).random(n)
    theirs = qmc.Sobol(d, scramble=False, bits=bits).random(n)
    assert np.array_equal(ours, theirs)


@pytest.mark.parametrize("method", ["CD", "WD", "MD", "L2-star"])
def test_discrepancy_agrees_with_scipy(method):
    x = np.random.default_rng(5).random((300, 4))
    assert lq.discrepancy(x, method=method) == pytest.approx(qmc.discrepancy(x, method=method), rel=1e-9)


def test_iterative_and_update_match_the_full_value():
    x = np.random.default_rng(6).random((200, 3))
    init = lq.discrepancy(x[:-1], iterative=True)
    assert init == pytest.approx(qmc.discrepancy(x[:-1], iterative=True), rel=1e-9)
    assert lq.update_discrepancy(x[-1], x[:-1], init) == pytest.approx(lq.discrepancy(x), rel=1e-12)
    # SciPy's iterative form for every method (WD's may be negative: its constant single sum
    # keeps the normalisation by n), and the same aliases in ldsample.discrepancy
    for method in ("CD", "WD", "MD", "L2-star"):
        want = qmc.discrepancy(x, iterative=True, method=method)
        assert lq.discrepancy(x, iterative=True, method=method) == pytest.approx(want, rel=1e-9)
        assert ldsample.discrepancy(x, method, iterative=True) == pytest.approx(want, rel=1e-9)


@pytest.mark.parametrize("scramble", [True, False])
def test_latin_hypercube_of_strength_two(scramble):
    p, d = 7, 8
    x = lq.LatinHypercube(d, strength=2, scramble=scramble, rng=3).random(p * p)
    for j in range(d):
        assert sorted((x[:, j] * p * p).astype(int)) == list(range(p * p))
        for k in range(j):
            assert len({(int(a * p), int(b * p)) for a, b in x[:, [j, k]]}) == p * p
    again = lq.LatinHypercube(d, strength=2, scramble=scramble, rng=3)
    assert np.array_equal(again.random(p * p), x)
    assert np.array_equal(again.reset().random(p * p), x)  # reset: the same sets again, as SciPy


def test_n_rooks_parameters_in_the_core():
    x = ldsample_points("n-rooks", 25, 6, seed=1, strength=2, centered=True)
    assert np.allclose(np.sort(x, axis=0), ((np.arange(25) + 0.5) / 25)[:, None])
    with pytest.raises(ValueError, match="too small for d"):
        ldsample_points("n-rooks", 25, 7, seed=1, strength=2)
    with pytest.raises(ValueError, match="not a valid strength"):
        ldsample_points("n-rooks", 25, 2, seed=1, strength=3)


def ldsample_points(*args, **kw):
    import ldsample

    return ldsample.points(*args, **kw)
