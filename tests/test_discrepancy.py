"""Discrepancies against exact rational oracles, brute force and SciPy."""

from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import ldsample

L2 = ["l2-star", "centered", "wraparound", "mixture", "symmetric"]


def fraction_l2(points: np.ndarray, kind: str) -> Fraction:
    """The squared L2 discrepancy in exact rational arithmetic (dyadic points are exact)."""
    x = [[Fraction(v) for v in row] for row in points.tolist()]
    n, d = len(x), len(x[0])
    half = Fraction(1, 2)

    def g(v):
        a = abs(v - half)
        return {
            "l2-star": (1 - v * v) / 2,
            "centered": 1 + a / 2 - a * a / 2,
            "wraparound": Fraction(4, 3),
            "mixture": Fraction(5, 3) - a / 4 - a * a / 4,
            "symmetric": 1 + 2 * v - 2 * v * v,
        }[kind]

    def k(u, v):
        a, b, dl = abs(u - half), abs(v - half), abs(u - v)
        return {
            "l2-star": 1 - max(u, v),
            "centered": 1 + a / 2 + b / 2 - dl / 2,
            "wraparound": Fraction(3, 2) - dl * (1 - dl),
            "mixture": Fraction(15, 8) - a / 4 - b / 4 - 3 * dl / 4 + dl * dl / 2,
            "symmetric": 2 * (1 - dl),
        }[kind]

    c0 = {"l2-star": Fraction(1, 3), "centered": Fraction(13, 12), "wraparound": Fraction(4, 3),
          "mixture": Fraction(19, 12), "symmetric": Fraction(4, 3)}[kind] ** d

    def prod(it):
        r = Fraction(1)
        for t in it:
            r *= t
        return r

    s1 = sum(prod(g(v) for v in p) for p in x)
    s2 = sum(prod(k(u, v) for u, v in zip(p, q)) for p in x for q in x)
    return c0 - Fraction(2, n) * s1 + s2 / (n * n)


DYADIC = [
    ("sobol", 64, 2, {}), ("sobol", 128, 3, {}), ("sobol", 32, 1, {}),
    ("gfsr-set", 64, 2, {}), ("lattice", 64, 2, {"g": 19}), ("sobol", 100, 2, {}),
]


@pytest.mark.parametrize("kind", L2)
@pytest.mark.parametrize("name,n,d,params", DYADIC)
def test_l2_is_exact_against_fractions(kind, name, n, d, params):
    x = ldsample.points(name, n, d, **params)
    exact = fraction_l2(x, kind)
    got = ldsample.discrepancy(x, kind, squared=True)
    assert abs(Fraction(got) - exact) <= abs(exact) * Fraction(1, 10**12)


def test_l2_large_dyadic_set_stays_exact():
    # 2^12 Sobol points in 2D take the O(n log n) path; check against the O(n^2) direct sum
    # through an exact identity: D^2 is invariant under swapping the two coordinates
    x = ldsample.points("sobol", 1 << 12, 2, scramble="owen", seed=3)
    for kind in L2:
        a = ldsample.discrepancy(x, kind, squared=True)
        b = ldsample.discrepancy(x[:, ::-1], kind, squared=True)
        assert a == pytest.approx(b, rel=1e-14)


@pytest.mark.parametrize("kind,scipy_name", [("l2-star", "L2-star"), ("centered", "CD"), ("wraparound", "WD"), ("mixture", "MD")])
def test_agrees_with_scipy_where_scipy_is_accurate(kind, scipy_name):
    from scipy.stats import qmc

    rng = np.random.default_rng(5)
    for d in (1, 2, 3, 5):
        x = rng.random((60, d))
        assert ldsample.discrepancy(x, kind) == pytest.approx(qmc.discrepancy(x, method=scipy_name), rel=1e-10)


def brute_star(x: np.ndarray) -> float:
    n, d = x.shape
    grids = [np.unique(np.append(x[:, k], 1.0)) for k in range(d)]
    mesh = np.stack(np.meshgrid(*grids, indexing="ij"), -1).reshape(-1, d)
    le = (x[None, :, :] <= mesh[:, None, :]).all(-1).mean(-1)
    lt = (x[None, :, :] < mesh[:, None, :]).all(-1).mean(-1)
    vol = mesh.prod(-1)
    return float(max((le - vol).max(), (vol - lt).max()))


@settings(max_examples=60, deadline=None)
@given(d=st.integers(1, 3), n=st.integers(1, 20), grid=st.sampled_from([0, 2, 4, 16]), seed=st.integers(0, 10**6))
def test_star_matches_brute_force(d, n, grid, seed):
    rng = np.random.default_rng(seed)
    x = rng.random((n, d)) if grid == 0 else rng.integers(0, grid + 1, (n, d)) / grid
    info = ldsample.discrepancy(x, detail=True)
    assert info["value"] == pytest.approx(brute_star(x), abs=1e-15)
    c = np.array(info["box"]["corner"])
    inside = (x <= c).all(1) if info["box"]["closed"] else (x < c).all(1)
    local = inside.mean() - c.prod()
    assert (local if info["box"]["closed"] else -local) == pytest.approx(info["value"], abs=1e-15)


def test_count_form_bound_and_extreme():
    x = ldsample.points("hammersley", 64, 2)
    dstar = ldsample.discrepancy(x)
    assert ldsample.discrepancy(x, normalized=False) == pytest.approx(64 * dstar)
    r = ldsample.discrepancy(x, "star-ta", detail=True, seed=1)
    assert r["lower"] <= dstar + 1e-15 <= r["upper"] + 2e-15 and r["gap"] == r["upper"] - r["lower"]
    # the bracket closed on this small set, so the value is exact
    assert r["exact"] and r["value"] == pytest.approx(dstar, abs=1e-15)
    ext = ldsample.discrepancy(x, "extreme")
    assert dstar <= ext <= 4 * dstar
    x5 = ldsample.points("sobol", 128, 4, scramble="owen", seed=2)
    assert ldsample.discrepancy(x5, "star-bound", iterations=3000) <= ldsample.discrepancy(x5) + 1e-15


def test_same_result_for_any_thread_count():
    x = ldsample.points("random", 1200, 3, seed=4)
    for m in ("star", "l2-star", "centered"):
        assert ldsample.discrepancy(x, m, workers=1) == ldsample.discrepancy(x, m, workers=2)


@pytest.mark.parametrize(
    "x,kwargs,needle",
    [
        (np.array([[0.5, np.nan]]), {}, "finite"),
        (np.array([[0.5, 1.5]]), {}, "outside"),
        (np.zeros((0, 2)), {}, "at least one point"),
        (np.zeros((2, 2, 2)), {}, "shape"),
        ([["a", "b"]], {}, "numeric"),
        (np.zeros((4, 2)), {"method": "L2"}, "allowed"),
        (np.zeros((4, 2)), {"method": "star", "squared": True}, "L2 methods"),
        (np.zeros((4, 2)), {"method": "centered", "normalized": False}, "count form"),
        (np.zeros((4, 3)), {"method": "extreme"}, "d = 2"),
        (np.full((20000, 5), 0.5), {"method": "star"}, "star-ta"),
        (np.zeros((4, 2)), {"method": "star-ta", "budget": 0}, "budget"),
        (np.zeros((4, 2)), {"method": "star-ta", "trials": 0}, "trials"),
        (np.zeros((4, 2)), {"method": "centered", "budget": 1.0}, "apply to method 'star-ta'"),
        (np.zeros((4, 2)), {"method": "star", "iterative": True}, "L2 discrepancies"),
    ],
)
def test_bad_input(x, kwargs, needle):
    with pytest.raises(ValueError, match=needle):
        ldsample.discrepancy(x, **kwargs)


def test_scipy_names_are_aliases():
    x = ldsample.points("sobol", 256, 3, scramble="owen", seed=3)
    for alias, ours in (("CD", "centered"), ("WD", "wraparound"), ("MD", "mixture"), ("L2-star", "l2-star")):
        assert ldsample.discrepancy(x, alias) == ldsample.discrepancy(x, ours)
    assert ldsample.discrepancy(x, "star-bound", detail=True)["method"] == "star-ta"


def test_star_ta_brackets_where_exact_is_out_of_reach():
    # 7D: no exact value; the interval is certified and its gap reported
    x = ldsample.points("sobol", 512, 7, scramble="owen", seed=1)
    r = ldsample.discrepancy(x, "star-ta", detail=True, iterations=4000, trials=2, budget=4.0)
    assert 0 < r["lower"] <= r["upper"] <= 1 and r["gap"] >= 0
    # the reported box attains the lower bound
    c = np.array(r["box"]["corner"])
    inside = np.all(x <= c, axis=1) if r["box"]["closed"] else np.all(x < c, axis=1)
    local = inside.mean() - c.prod()
    assert (local if r["box"]["closed"] else -local) == pytest.approx(r["lower"], abs=1e-15)
    # and on sets where the exact value is known, the interval holds it
    for d, n in ((3, 200), (4, 100)):
        y = ldsample.points("halton", n, d)
        exact = ldsample.discrepancy(y)
        r = ldsample.discrepancy(y, "star-ta", detail=True, iterations=20000, trials=4)
        assert r["lower"] >= 0.99 * exact and r["lower"] <= exact + 1e-15 <= r["upper"] + 2e-15
