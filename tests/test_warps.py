"""Warps: chi-square goodness of fit, inverses, densities, stratification, robustness."""

import math

import numpy as np
import pytest
from scipy import stats

import ldsample
from ldsample import warps

TRI = ([0.3, -0.2, 1.0], [1.0, 0.4, 0.8], [-0.2, 0.9, 0.7])
RECT = ([-0.6, -0.4, 1.0], [1.1, 0.0, 0.0], [0.0, 0.9, 0.0], [0.0, 0.0, 0.0])
POLY = ([1.0, 0.0, 0.6], [0.5, 0.8, 0.9], [-0.6, 0.6, 0.8], [-0.4, -0.7, 1.0])
CASES = [
    (warps.concentric_disk, ()), (warps.uniform_sphere, ()), (warps.uniform_hemisphere, ()),
    (warps.cosine_hemisphere, ()), (warps.cone, (0.55,)), (warps.triangle, ([0, 0, 0], [1, 0, 0], [0.3, 1, 0])),
    (warps.spherical_triangle, TRI), (warps.spherical_rectangle, RECT), (warps.spherical_polygon, POLY),
]
IDS = [w.name for w, _ in CASES]


def _reference_points(w, args, n, rng):
    """Independent samples of the warp's target density (rejection / analytic), for the test."""
    if w.name == "concentric-disk":
        p = rng.uniform(-1, 1, (4 * n, 2))
        return p[(p**2).sum(1) < 1][:n]
    if w.name == "triangle":
        a, b, c = (np.array(v, float) for v in args)
        r = rng.random((4 * n, 2))
        r = r[r.sum(1) < 1][:n]
        return a + r[:, :1] * (b - a) + r[:, 1:] * (c - a)
    d = rng.normal(size=(60 * n, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    if w.name == "uniform-sphere":
        return d[:n]
    if w.name == "uniform-hemisphere":
        return d[d[:, 2] > 0][:n]
    if w.name == "cosine-hemisphere":
        d = d[d[:, 2] > 0]
        return d[rng.random(len(d)) < d[:, 2]][:n]
    if w.name == "cone":
        return d[d[:, 2] > args[0]][:n]
    # spherical polygons: inside every edge plane
    verts = [np.array(v, float) for v in (args if w.name != "spherical-rectangle" else
             [args[0], np.add(args[0], args[1]), np.add(np.add(args[0], args[1]), args[2]), np.add(args[0], args[2])])]
    o = np.zeros(3) if w.name != "spherical-rectangle" else np.array(args[3], float)
    vs = [(v - o) / np.linalg.norm(v - o) for v in verts]
    inside = np.ones(len(d), bool)
    centre = sum(vs)
    for i in range(len(vs)):
        nrm = np.cross(vs[i], vs[(i + 1) % len(vs)])
        nrm *= np.sign(nrm @ centre)
        inside &= d @ nrm > 0
    return d[inside][:n]


def _bins(p, k):
    """Bin indices of points over a k x k grid of the domain's bounding box (in a frame where
    that makes cells of comparable weight)."""
    lo, hi = p.min(0), p.max(0)
    q = (p - lo) / np.where(hi > lo, hi - lo, 1)
    cols = [c for c in range(p.shape[1]) if hi[c] > lo[c]][:2]
    i = np.minimum((q[:, cols[0]] * k).astype(int), k - 1)
    j = np.minimum((q[:, cols[1]] * k).astype(int), k - 1)
    return i * k + j


@pytest.mark.parametrize("w,args", CASES, ids=IDS)
def test_chi_square_goodness_of_fit(w, args):
    rng = np.random.default_rng(11)
    n = 40000
    u = ldsample.points("random", n, 2, seed=5)
    got = w(u, *args)
    ref = _reference_points(w, args, n, rng)
    both = np.vstack([got, ref])
    b = _bins(both, 8)
    c1 = np.bincount(b[:n], minlength=64)
    c2 = np.bincount(b[n:], minlength=64)
    keep = (c1 + c2) >= 20
    table = np.vstack([c1[keep], c2[keep]])
    p = stats.chi2_contingency(table)[1]
    assert p > 1e-3, f"{w.name}: p = {p}"


@pytest.mark.parametrize("w,args", [c for c in CASES if c[0].name != "spherical-polygon"], ids=IDS[:-1])
def test_inverse_and_stratification(w, args):
    u = ldsample.points("sobol", 4096, 2, scramble="owen", seed=2)
    assert np.abs(w.inverse(w(u, *args), *args) - u).max() < 1e-6
    # equal measure per input cell: reference points of the target density, mapped back, fill
    # a 4 x 4 grid of the unit square evenly
    ref = _reference_points(w, args, 20000, np.random.default_rng(3))
    cells = np.floor(w.inverse(ref, *args) * 4).clip(0, 3).astype(int)
    counts = np.bincount(cells[:, 0] * 4 + cells[:, 1], minlength=16)
    assert stats.chisquare(counts).pvalue > 1e-3, counts


@pytest.mark.parametrize("w,args", CASES, ids=IDS)
def test_pdf_integrates_to_one(w, args):
    ref = _reference_points(w, args, 4000, np.random.default_rng(4))
    if w.name == "cosine-hemisphere":
        d = ldsample.warps.uniform_hemisphere(ldsample.points("sobol", 1 << 14, 2, scramble="owen", seed=1))
        assert np.mean(w.pdf(d)) * 2 * math.pi == pytest.approx(1.0, abs=1e-3)
    else:
        assert w.pdf(ref, *args)[0] * w.measure(*args) == pytest.approx(1.0)


def test_measures_against_monte_carlo():
    # solid angles by the acceptance rate of uniform directions (an independent estimate)
    rng = np.random.default_rng(9)
    n = 3_000_000
    for w, args in CASES[6:]:
        m = len(_reference_points_raw(w, args, n, rng)) / n * 4 * math.pi
        assert w.measure(*args) == pytest.approx(m, rel=0.01), w.name


def _reference_points_raw(w, args, n, rng):
    d = rng.normal(size=(n, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    verts = [np.array(v, float) for v in (args if w.name != "spherical-rectangle" else
             [args[0], np.add(args[0], args[1]), np.add(np.add(args[0], args[1]), args[2]), np.add(args[0], args[2])])]
    o = np.zeros(3) if w.name != "spherical-rectangle" else np.array(args[3], float)
    vs = [(v - o) / np.linalg.norm(v - o) for v in verts]
    inside = np.ones(len(d), bool)
    for i in range(len(vs)):
        nrm = np.cross(vs[i], vs[(i + 1) % len(vs)])
        nrm *= np.sign(nrm @ sum(vs))
        inside &= d @ nrm > 0
    return d[inside]


def test_robust_on_degenerate_and_extreme_triangles():
    u = ldsample.points("sobol", 256, 2)
    for args in [([0, 0, 1], [1e-4, 0, 1], [0, 1e-4, 1]), ([0, 0, 1], [0, 0, 1], [0, 1, 0]),
                 ([1, 0, 1e-9], [-0.5, 0.866, 1e-9], [-0.5, -0.866, 1e-9])]:
        p = warps.spherical_triangle(u, *args)
        assert np.isfinite(p).all() and np.allclose(np.linalg.norm(p, axis=1), 1)
        assert np.isfinite(warps.spherical_triangle.inverse(p, *args)).all()
    with pytest.raises(ValueError, match="\\[0, 1\\]"):
        warps.uniform_sphere(np.array([[0.5, 1.5]]))
    with pytest.raises(ValueError, match="finite"):
        warps.spherical_triangle(u, [0, 0, np.nan], [1, 0, 0], [0, 1, 0])
    with pytest.raises(ValueError, match="perpendicular"):
        warps.spherical_rectangle(u, [0, 0, 1], [1, 0, 0], [1, 1, 0], [0, 0, 0])


def test_lambert_irradiance():
    verts = np.array([[-0.5, -0.5, 1.0], [0.5, -0.5, 1.0], [0.5, 0.5, 1.0], [-0.5, 0.5, 1.0]])
    e = warps.polygon_irradiance(verts, [0, 0, 0], [0, 0, 1])
    # a square of side 1 at height 1 seen from below its centre: E / L = 4 * atan(1/(2 sqrt(1.25)))/sqrt(1.25) / 2 ... check by MC
    d = ldsample.warps.spherical_polygon(ldsample.points("sobol", 1 << 16, 2, scramble="owen", seed=1), *verts)
    est = warps.spherical_polygon.measure(*verts) * np.mean(d[:, 2])
    assert est == pytest.approx(e, rel=1e-4)
