"""Warp benchmark: samples per second of each warp over 2^20 inputs, against a NumPy
implementation of the same formulas measured in the same run (ratio = NumPy time / ours).
Run: python bench/warps.py [--n-log2 20] [--repeats 5]
"""

from __future__ import annotations

import argparse
import os
import platform
import time

import numpy as np

import ldsample
from ldsample import warps

TRI = (np.array([0.3, -0.2, 1.0]), np.array([1.0, 0.4, 0.8]), np.array([-0.2, 0.9, 0.7]))


def np_disk(u):
    a, b = 2 * u[:, 0] - 1, 2 * u[:, 1] - 1
    m = a * a > b * b
    with np.errstate(divide="ignore", invalid="ignore"):
        r = np.where(m, a, b)
        phi = np.where(m, np.pi / 4 * (b / a), np.pi / 2 - np.pi / 4 * (a / b))
    phi = np.nan_to_num(phi)
    return np.stack([r * np.cos(phi), r * np.sin(phi)], 1)


def np_sphere(u):
    z = 1 - 2 * u[:, 0]
    r = np.sqrt(np.maximum(0, 1 - z * z))
    phi = 2 * np.pi * u[:, 1]
    return np.stack([r * np.cos(phi), r * np.sin(phi), z], 1)


def np_cosine(u):
    p = np_disk(u)
    return np.concatenate([p, np.sqrt(np.maximum(0, 1 - (p**2).sum(1)))[:, None]], 1)


def np_triangle(u):
    a, b, c = np.zeros(3), np.array([1.0, 0, 0]), np.array([0.3, 1, 0])
    su = np.sqrt(u[:, :1])
    return (1 - su) * a + su * (1 - u[:, 1:]) * b + su * u[:, 1:] * c


def _unit(v):
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def np_spherical_triangle(u):
    a, b, c = (_unit(v) for v in TRI)
    def ang(p, q, r):
        return np.arccos(np.clip(_unit(np.cross(p, q)) @ _unit(np.cross(p, r)), -1, 1))
    alpha, beta, gamma = ang(a, b, c), ang(b, c, a), ang(c, a, b)
    area = alpha + beta + gamma - np.pi
    cc = a @ b
    up = _unit(c - (c @ a) * a)
    ah = u[:, 0] * area
    s, t = np.sin(ah - alpha), np.cos(ah - alpha)
    uu, vv = t - np.cos(alpha), s + np.sin(alpha) * cc
    q = np.clip(((vv * t - uu * s) * np.cos(alpha) - vv) / ((vv * s + uu * t) * np.sin(alpha)), -1, 1)
    ch = q[:, None] * a + np.sqrt(1 - q * q)[:, None] * up
    z = 1 - u[:, 1] * (1 - ch @ b)
    w = _unit(ch - (ch @ b)[:, None] * b)
    return z[:, None] * b + np.sqrt(np.maximum(0, 1 - z * z))[:, None] * w


def best(fn, repeats):
    fn()
    t = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        t = min(t, time.perf_counter() - t0)
    return t


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--n-log2", type=int, default=20)
    ap.add_argument("--repeats", type=int, default=5)
    a = ap.parse_args()
    n = 1 << a.n_log2
    u = ldsample.points("random", n, 2, seed=1)
    print(f"# n = 2^{a.n_log2}; cores: {os.cpu_count()}; {platform.processor() or platform.machine()}; numpy {np.__version__}; best of {a.repeats}")
    print(f"{'warp':22s} {'ours Msamples/s':>16s} {'numpy Msamples/s':>17s} {'ratio':>7s} {'ours 1 thread':>14s}")
    cases = [
        ("concentric-disk", lambda: warps.concentric_disk(u), lambda: np_disk(u), lambda: warps.concentric_disk(u, workers=1)),
        ("uniform-sphere", lambda: warps.uniform_sphere(u), lambda: np_sphere(u), lambda: warps.uniform_sphere(u, workers=1)),
        ("cosine-hemisphere", lambda: warps.cosine_hemisphere(u), lambda: np_cosine(u), lambda: warps.cosine_hemisphere(u, workers=1)),
        ("triangle", lambda: warps.triangle(u, [0, 0, 0], [1, 0, 0], [0.3, 1, 0]), lambda: np_triangle(u),
         lambda: warps.triangle(u, [0, 0, 0], [1, 0, 0], [0.3, 1, 0], workers=1)),
        ("spherical-triangle", lambda: warps.spherical_triangle(u, *TRI), lambda: np_spherical_triangle(u),
         lambda: warps.spherical_triangle(u, *TRI, workers=1)),
    ]
    assert np.allclose(warps.spherical_triangle(u[:1000], *TRI), np_spherical_triangle(u[:1000]), atol=1e-9)
    assert np.allclose(warps.concentric_disk(u[:1000]), np_disk(u[:1000]), atol=1e-12)
    for name, ours, theirs, one in cases:
        t, tn, t1 = best(ours, a.repeats), best(theirs, a.repeats), best(one, a.repeats)
        print(f"{name:22s} {n / t / 1e6:16.1f} {n / tn / 1e6:17.1f} {tn / t:6.2f}x {n / t1 / 1e6:14.1f}")


if __name__ == "__main__":
    main()
