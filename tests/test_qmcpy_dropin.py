"""`ldsample.qmcpy`: QMCPy's stopping criteria and integrands run unchanged on our
distributions and reach their tolerance (Keister's exact value; the Asian option against
QMCPy's own estimate). Timings are in bench/qmcpy_cubature.py."""

import numpy as np
import pytest

qmcpy = pytest.importorskip("qmcpy")
import ldsample  # noqa: E402
import ldsample.qmcpy as lq  # noqa: E402

KEISTER_3D = qmcpy.Keister(qmcpy.DigitalNetB2(3)).get_exact_value(3)

CASES = [
    ("CubQMCNetG", lambda: lq.DigitalNetB2(3, seed=7)),
    ("CubQMCNetG", lambda: lq.DigitalNetB2(3, seed=8, randomize="DS")),
    ("CubQMCNetG", lambda: lq.DigitalNetB2(3, seed=9, randomize="NUS")),
    ("CubQMCLatticeG", lambda: lq.Lattice(3, seed=7)),
    ("CubQMCCLT", lambda: lq.DigitalNetB2(3, seed=7, replications=16, randomize="NUS")),
    ("CubQMCCLT", lambda: lq.Halton(3, seed=7, replications=16)),
    ("CubQMCCLT", lambda: lq.Lattice(3, seed=7, replications=16)),
]


@pytest.mark.parametrize("crit,dist", CASES, ids=[f"{c}-{i}" for i, (c, _) in enumerate(CASES)])
def test_keister_to_tolerance(crit, dist):
    tol = 1e-3
    sol, data = getattr(qmcpy, crit)(qmcpy.Keister(dist()), abs_tol=tol).integrate()
    assert abs(float(sol) - KEISTER_3D) < tol, (float(sol), data.n_total)


def test_asian_option_agrees_with_qmcpys_own_distribution():
    tol = 1e-3
    ours, _ = qmcpy.CubQMCNetG(qmcpy.FinancialOption(lq.DigitalNetB2(16, seed=7), option="ASIAN"), abs_tol=tol).integrate()
    theirs, _ = qmcpy.CubQMCNetG(qmcpy.FinancialOption(qmcpy.DigitalNetB2(16, seed=7), option="ASIAN"), abs_tol=tol).integrate()
    assert abs(float(ours) - float(theirs)) < 2 * tol


def test_radical_inverse_order_is_sobols_natural_order():
    """CubQMCNetG's Walsh estimate needs point i = the digital net's point of index i."""
    x = lq.DigitalNetB2(2, seed=1, randomize="DS").gen_samples(16)
    y = ldsample.points("sobol", 16, 2, scramble="digital-shift", seed=int(np.random.SeedSequence(1).spawn(1)[0].generate_state(1, np.uint64)[0]))
    assert sorted(map(tuple, x)) == sorted(map(tuple, y))  # the same net
    # natural order: the first 2^k points of every prefix are the (0, k, 2)-net's van der Corput prefix
    vdc = np.floor(x[:, 0] * 16).astype(int) ^ np.floor(x[0, 0] * 16).astype(int)
    assert list(vdc) == [int(f"{i:04b}"[::-1], 2) for i in range(16)]


def test_bad_options_are_clear_errors():
    with pytest.raises(ValueError, match="randomize must be one of"):
        lq.DigitalNetB2(2, randomize="OWEN2")
    with pytest.raises(ValueError, match="'SHIFT'"):
        lq.Lattice(2, randomize="NONE")
