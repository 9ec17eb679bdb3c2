"""Discrepancy benchmark: ldsample against scipy.stats.qmc.discrepancy, measured in one run.

L2 kinds (d = 2, 3): time of each side, ratio (SciPy time / ours), and SciPy's relative
deviation from our value (ours is exact to ~1e-25, checked against Fraction oracles in the
tests), plus whether SciPy's 1- and 2-worker results agree. Exact star discrepancy (no peer has
one): time per size and the fitted growth exponent.
Run: python bench/discrepancy.py [--l2-max-log2 16] [--scipy-max-log2 14] [--star2-max-log2 20] [--star3-max-log2 13]
"""

from __future__ import annotations

import argparse
import math
import os
import platform
import time

import numpy as np

import ldsample

SCIPY = {"l2-star": "L2-star", "centered": "CD", "wraparound": "WD", "mixture": "MD"}


def timed(fn):
    t0 = time.perf_counter()
    v = fn()
    return v, time.perf_counter() - t0


def slope(ns, ts):
    ns, ts = np.log(np.asarray(ns, float)), np.log(np.asarray(ts, float))
    return float(np.polyfit(ns, ts, 1)[0]) if len(ns) > 1 else float("nan")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--l2-min-log2", type=int, default=10)
    ap.add_argument("--l2-max-log2", type=int, default=16)
    ap.add_argument("--scipy-max-log2", type=int, default=14, help="SciPy is O(n^2): skip it above this")
    ap.add_argument("--star2-max-log2", type=int, default=20)
    ap.add_argument("--star3-max-log2", type=int, default=13)
    a = ap.parse_args()
    import scipy
    from scipy.stats import qmc

    print(f"# cores: {os.cpu_count()}; {platform.processor() or platform.machine()}; numpy {np.__version__}, "
          f"scipy {scipy.__version__}, ldsample {ldsample.__version__}")
    print("## L2 discrepancies of Owen-scrambled Sobol points (seed 1)")
    print(f"{'method':11s} {'d':>2s} {'n':>8s} {'ours s':>9s} {'scipy s':>9s} {'ratio':>8s} {'scipy rel. dev':>15s} {'scipy 1 vs 2 workers':>21s}")
    for d in (2, 3):
        for k in range(a.l2_min_log2, a.l2_max_log2 + 1, 2):
            n = 1 << k
            x = ldsample.points("sobol", n, d, scramble="owen", seed=1)
            for m, sm in SCIPY.items():
                if d == 3 and k > 14 and m != "l2-star":
                    continue
                ours, t_ours = timed(lambda: ldsample.discrepancy(x, m))
                if k <= a.scipy_max_log2:
                    theirs, t_sc = timed(lambda: qmc.discrepancy(x, method=sm, workers=1))
                    theirs2 = qmc.discrepancy(x, method=sm, workers=2)
                    dev = abs(theirs - ours) / ours
                    agree = "equal" if theirs == theirs2 else f"differ by {abs(theirs - theirs2) / ours:.1e}"
                    print(f"{m:11s} {d:2d} {n:8d} {t_ours:9.4f} {t_sc:9.4f} {t_sc / t_ours:7.1f}x {dev:15.2e} {agree:>21s}")
                else:
                    print(f"{m:11s} {d:2d} {n:8d} {t_ours:9.4f} {'-':>9s} {'-':>8s} {'-':>15s} {'-':>21s}")
    x = ldsample.points("sobol", 1 << 20, 2, scramble="owen", seed=1)
    _, t = timed(lambda: ldsample.discrepancy(x, "l2-star"))
    print(f"l2-star     2  1048576 {t:9.4f}   (target <= 1 s)")

    print("## exact star discrepancy (Owen-scrambled Sobol, seed 1)")
    for d, top, lo in ((2, a.star2_max_log2, 10), (3, a.star3_max_log2, 8)):
        ns, ts = [], []
        for k in range(lo, top + 1):
            n = 1 << k
            x = ldsample.points("sobol", n, d, scramble="owen", seed=1)
            v, t = timed(lambda: ldsample.discrepancy(x))
            ns.append(n)
            ts.append(t)
            print(f"star d={d} n=2^{k:<2d} {t:9.4f} s   D* = {v:.6g}")
        fit = slope(ns[len(ns) // 2:], ts[len(ts) // 2:])
        print(f"star d={d}: fitted growth exponent (upper half of the sizes) {fit:.2f}")


if __name__ == "__main__":
    main()
