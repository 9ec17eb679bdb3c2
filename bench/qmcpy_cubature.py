"""QMCPy's adaptive cubature on ldsample's distributions vs QMCPy's own, in one run: Keister
(d = 3) and an arithmetic Asian call (d = 16), each criterion at its tolerance. Prints the
estimates, samples used, and seconds (best of 3, after a warm-up) with the ratio QMCPy / ours.

    python3 bench/qmcpy_cubature.py
"""

from __future__ import annotations

import time

import qmcpy

import ldsample.qmcpy as lq

# (criterion, problem, distribution class name, integrand from a distribution class, options)
CASES = [
    ("CubQMCNetG", "Keister d=3", "DigitalNetB2", lambda D: qmcpy.Keister(D(3, seed=7)), {"abs_tol": 1e-4}),
    ("CubQMCLatticeG", "Keister d=3", "Lattice", lambda D: qmcpy.Keister(D(3, seed=7)), {"abs_tol": 1e-4}),
    ("CubQMCNetG", "Asian call d=16", "DigitalNetB2", lambda D: qmcpy.FinancialOption(D(16, seed=7), option="ASIAN"), {"abs_tol": 1e-3}),
    ("CubQMCCLT", "Keister d=3, NUS x16", "DigitalNetB2", lambda D: qmcpy.Keister(D(3, seed=7, replications=16, randomize="NUS")), {"abs_tol": 1e-3}),
    ("CubQMCCLT", "Keister d=3, Halton x16", "Halton", lambda D: qmcpy.Keister(D(3, seed=7, replications=16)), {"abs_tol": 1e-3}),
]


def timed(crit: str, make, kw: dict) -> tuple[float, int, float]:
    best = float("inf")
    for _ in range(4):
        integrand = make()
        t = time.perf_counter()
        sol, data = getattr(qmcpy, crit)(integrand, **kw).integrate()
        best = min(best, time.perf_counter() - t)
    return float(sol), int(data.n_total), best


if __name__ == "__main__":
    print(f"{'criterion':16} {'problem':26} {'ours':>12} {'n':>7} {'s':>8} | {'QMCPy':>12} {'n':>7} {'s':>8} | ratio")
    for crit, name, cls, make, kw in CASES:
        o = timed(crit, lambda: make(getattr(lq, cls)), kw)
        q = timed(crit, lambda: make(getattr(qmcpy, cls)), kw)
        print(f"{crit:16} {name:26} {o[0]:12.6f} {o[1]:7d} {o[2]:8.4f} | {q[0]:12.6f} {q[1]:7d} {q[2]:8.4f} | {q[2] / o[2]:5.2f}x")
